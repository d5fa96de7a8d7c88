//! SPIR-V back end: one SPIR-V 1.0 module with every entry point, set = group, binding = binding.

use super::{backend_error, Layout, OutputFile};
use crate::compose::Composed;
use crate::error::Result;

#[derive(Debug, Clone)]
pub struct Options {
    pub lang_version: (u8, u8),
    /// Set explicitly: naga's default adds DEBUG in debug builds, which changes the bytes.
    pub flags: naga::back::spv::WriterFlags,
}

impl Default for Options {
    fn default() -> Self {
        use naga::back::spv::WriterFlags as F;
        Options { lang_version: (1, 0), flags: F::ADJUST_COORDINATE_SPACE | F::LABEL_VARYINGS | F::CLAMP_FRAG_DEPTH }
    }
}

pub fn write(c: &Composed, _layout: &Layout, options: &Options) -> Result<Vec<OutputFile>> {
    let naga_options = naga::back::spv::Options {
        lang_version: options.lang_version,
        flags: options.flags,
        // set = group and binding = binding, as written in the WGSL.
        fake_missing_bindings: true,
        // f16 is only used in function-local math: no 16-bit stage inputs or outputs, and
        // lavapipe (like many drivers) lacks storageInputOutput16.
        use_storage_input_output_16: false,
        ..Default::default()
    };
    let words = naga::back::spv::write_vec(&c.module, &c.info, &naga_options, None)
        .map_err(|e| backend_error(c, "spirv", e))?;
    let bytes = words.iter().flat_map(|w| w.to_le_bytes()).collect();
    Ok(vec![OutputFile::new(format!("{}.spv", c.name), bytes)])
}
