//! SPIR-V: the emitted .spv bytes, untouched, through create_shader_module_passthrough on
//! Vulkan (ShaderSource::SpirV would re-parse them through naga and test naga, not our bytes).

use std::borrow::Cow;
use std::path::Path;

use super::{Gpu, Reflection, Shaders};
use crate::error::{Error, Result};

pub fn load(gpu: &Gpu, dir: &Path, layout: &Reflection) -> Result<Shaders> {
    let path = dir.join(&layout.files.spirv);
    let bytes = std::fs::read(&path).map_err(|e| Error::io(&path, e))?;
    let module = passthrough(gpu, &path, &bytes, layout.entry_points.iter().map(|e| e.name.as_str()))?;
    Ok(Shaders::one_module(module, layout))
}

/// A Vulkan passthrough module from SPIR-V bytes with the given entry points.
pub fn passthrough<'a>(
    gpu: &Gpu,
    path: &Path,
    bytes: &[u8],
    entry_points: impl Iterator<Item = &'a str>,
) -> Result<wgpu::ShaderModule> {
    if bytes.len() % 4 != 0 || bytes.len() < 20 {
        return Err(Error::Gpu(format!("{}: not a SPIR-V module ({} bytes)", path.display(), bytes.len())));
    }
    let words: Vec<u32> = bytes.chunks_exact(4).map(|c| u32::from_le_bytes([c[0], c[1], c[2], c[3]])).collect();
    let entry_points: Vec<wgpu::PassthroughShaderEntryPoint> = entry_points
        .map(|name| wgpu::PassthroughShaderEntryPoint { name: Cow::Owned(name.to_owned()), workgroup_size: (0, 0, 0) })
        .collect();
    gpu.checked(&format!("{}", path.display()), || unsafe {
        // Safety: the bytes passed spirv-val in the test suite; wgpu hands them to the driver.
        gpu.device.create_shader_module_passthrough(wgpu::ShaderModuleDescriptorPassthrough {
            label: path.to_str(),
            entry_points: Cow::Owned(entry_points),
            spirv: Some(Cow::Owned(words)),
            ..Default::default()
        })
    })
}
