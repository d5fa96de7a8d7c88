//! HLSL: the emitted .hlsl compiled by glslang's HLSL front end to SPIR-V (one module per entry
//! point), then passthrough on Vulkan. There is no DXC on Debian 12.

use std::collections::HashMap;
use std::path::Path;

use super::{spirv::passthrough, Gpu, RunLayout, Shaders};
use crate::error::{Error, Result};

pub fn load(gpu: &Gpu, dir: &Path, layout: &RunLayout) -> Result<Shaders> {
    let path = dir.join(&layout.files.hlsl);
    let scratch = scratch_dir(&layout.variant)?;
    let mut modules = HashMap::new();
    for ep in &layout.entry_points {
        let stage = if ep.stage == "vertex" { "vert" } else { "frag" };
        let out = scratch.join(format!("{}.{stage}.spv", ep.name));
        crate::tools::compile_hlsl(&path, &ep.name, stage, &out)?;
        let bytes = std::fs::read(&out).map_err(|e| Error::io(&out, e))?;
        let module = passthrough(gpu, &out, &bytes, std::iter::once(ep.name.as_str()))?;
        modules.insert(ep.name.clone(), (module, ep.name.clone()));
    }
    let _ = std::fs::remove_dir_all(&scratch);
    Ok(Shaders { modules })
}

/// A private folder for glslang's output, unique per process and variant.
fn scratch_dir(variant: &str) -> Result<std::path::PathBuf> {
    static COUNTER: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(0);
    let n = COUNTER.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    let dir = std::env::temp_dir().join(format!("ssaogen-hlsl-{}-{n}-{variant}", std::process::id()));
    std::fs::create_dir_all(&dir).map_err(|e| Error::io(&dir, e))?;
    Ok(dir)
}
