//! Hosts that are not ssaogen's runner: programs of their own that run the emitted files from
//! a variant folder and a G-buffer folder alone, and so test that reflection.json and
//! gbuffer.json say enough. Their results come back as [`crate::gpu::Rendered`] for the same
//! comparisons as the languages.

pub mod dawn;
