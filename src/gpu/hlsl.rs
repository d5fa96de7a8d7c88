//! HLSL: the emitted .hlsl compiled by glslang's HLSL front end (through glslc, every entry point
//! in one process) to SPIR-V, one module per entry point, then passthrough on Vulkan. There is no
//! DXC on Debian 12.

use std::collections::HashMap;
use std::path::Path;

use super::{spirv::passthrough, Gpu, Reflection, Shaders};
use crate::error::{Error, Result};

pub fn load(gpu: &Gpu, dir: &Path, layout: &Reflection) -> Result<Shaders> {
    let path = dir.join(&layout.files.hlsl);
    let scratch = super::scratch_dir("hlsl")?;
    let spirv = crate::tools::compile_hlsl_entry_points(&path, &glslang_entry_points(&path, layout)?, scratch.path())?;
    let mut modules = HashMap::new();
    for (ep, out) in layout.entry_points.iter().zip(spirv) {
        let bytes = std::fs::read(&out).map_err(|e| Error::io(&out, e))?;
        let module = passthrough(gpu, &out, &bytes, std::iter::once(ep.name.as_str()))?;
        modules.insert(ep.name.clone(), (module, ep.name.clone()));
    }
    Ok(Shaders { modules })
}

/// Each entry point of `layout` with glslang's name for its stage, for the HLSL file at `path`.
pub fn glslang_entry_points<'a>(path: &Path, layout: &'a Reflection) -> Result<Vec<(&'a str, &'static str)>> {
    let stage = |name: &str, stage: &str| {
        crate::tools::glslang_stage(stage).ok_or_else(|| Error::Rejected {
            tool: crate::tools::Tool::Glslc.binary(),
            path: path.to_owned(),
            output: format!("entry point `{name}` has stage `{stage}`, which glslang has no name for"),
        })
    };
    layout.entry_points.iter().map(|ep| Ok((ep.name.as_str(), stage(&ep.name, &ep.stage)?))).collect()
}
