//! GLSL: the emitted GLSL 450 files (one per entry point) through wgpu's GL backend with GLSL
//! passthrough, on llvmpipe via EGL. Their `layout(binding)` numbers are wgpu-GL's slots.
//! GLSL ES 3.00 cannot carry binding layouts: `gles.rs` runs those files, binding by name.

use std::borrow::Cow;
use std::collections::HashMap;
use std::path::Path;

use super::{Gpu, Reflection, Shaders};
use crate::error::{Error, Result};

pub fn load(gpu: &Gpu, dir: &Path, layout: &Reflection) -> Result<Shaders> {
    let mut modules = HashMap::new();
    for ep in &layout.entry_points {
        let file = layout
            .files
            .glsl
            .get(&ep.name)
            .ok_or_else(|| Error::Gpu(format!("reflection lists no GLSL file for entry point {}", ep.name)))?;
        let path = dir.join(file);
        let text = std::fs::read_to_string(&path).map_err(|e| Error::io(&path, e))?;
        let entry =
            [wgpu::PassthroughShaderEntryPoint { name: Cow::Owned(ep.name.clone()), workgroup_size: (0, 0, 0) }];
        let module = gpu.checked(&format!("{}", path.display()), || unsafe {
            // Safety: the text passed glslangValidator in the test suite.
            gpu.device.create_shader_module_passthrough(wgpu::ShaderModuleDescriptorPassthrough {
                label: path.to_str(),
                entry_points: Cow::Owned(entry.to_vec()),
                glsl: Some(Cow::Owned(text)),
                ..Default::default()
            })
        })?;
        modules.insert(ep.name.clone(), (module, ep.name.clone()));
    }
    Ok(Shaders { modules })
}
