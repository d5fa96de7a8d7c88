//! HLSL: the emitted .hlsl compiled by glslang's HLSL front end (through glslc, every entry point
//! in one process) to SPIR-V, one module per entry point, then passthrough on Vulkan. There is no DXC on Debian 12.

use std::collections::HashMap;
use std::path::Path;

use super::{spirv::passthrough, Gpu, Reflection, Shaders};
use crate::error::{Error, Result};

pub fn load(gpu: &Gpu, dir: &Path, layout: &Reflection) -> Result<Shaders> {
    let path = dir.join(&layout.files.hlsl);
    let scratch = super::scratch_dir("hlsl")?;
    let entries: Vec<(&str, &str)> =
        layout.entry_points.iter().map(|ep| (ep.name.as_str(), glslang_stage(&ep.stage))).collect();
    let spirv = crate::tools::compile_hlsl_entry_points(&path, &entries, scratch.path())?;
    let mut modules = HashMap::new();
    for (ep, out) in layout.entry_points.iter().zip(spirv) {
        let bytes = std::fs::read(&out).map_err(|e| Error::io(&out, e))?;
        let module = passthrough(gpu, &out, &bytes, std::iter::once(ep.name.as_str()))?;
        modules.insert(ep.name.clone(), (module, ep.name.clone()));
    }
    Ok(Shaders { modules })
}

/// glslang's name for a reflection.json stage (the emitted modules have vertex and fragment ones).
pub fn glslang_stage(stage: &str) -> &'static str {
    if stage == "vertex" {
        "vert"
    } else {
        "frag"
    }
}
