//! WGSL: the emitted .wgsl through ShaderSource::Wgsl on Vulkan. One module, every entry point.

use std::borrow::Cow;
use std::path::Path;

use super::{Gpu, Reflection, Shaders};
use crate::error::{Error, Result};

pub fn load(gpu: &Gpu, dir: &Path, layout: &Reflection) -> Result<Shaders> {
    let path = dir.join(&layout.files.wgsl);
    let text = std::fs::read_to_string(&path).map_err(|e| Error::io(&path, e))?;
    let module = gpu.checked(&format!("{}", path.display()), || {
        gpu.device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some(&layout.variant),
            source: wgpu::ShaderSource::Wgsl(Cow::Owned(text)),
        })
    })?;
    Ok(Shaders::one_module(module, layout))
}
