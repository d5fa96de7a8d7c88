//! HLSL back end: one file with every entry point; register = binding, space = group.
//! Inputs are read with Load(), so naga's sampler heap never appears.

use naga::back::hlsl;

use super::{backend_error, Layout, OutputFile};
use crate::compose::Composed;
use crate::error::Result;

#[derive(Debug, Clone)]
pub struct Options {
    pub shader_model: hlsl::ShaderModel,
}

impl Default for Options {
    fn default() -> Self {
        Options { shader_model: hlsl::ShaderModel::V5_1 }
    }
}

pub fn write(c: &Composed, layout: &Layout, options: &Options) -> Result<Vec<OutputFile>> {
    let mut naga_options =
        hlsl::Options { shader_model: options.shader_model, fake_missing_bindings: false, ..Default::default() };
    for b in &layout.bindings {
        naga_options.binding_map.insert(
            naga::ResourceBinding { group: b.group, binding: b.binding },
            hlsl::BindTarget { space: b.group as u8, register: b.binding, ..Default::default() },
        );
    }
    let pipeline_options = hlsl::PipelineOptions { entry_point: None };
    let mut text = String::new();
    let mut writer = hlsl::Writer::new(&mut text, &naga_options, &pipeline_options);
    writer.write(&c.module, &c.info, None).map_err(|e| backend_error(c, "hlsl", e))?;
    Ok(vec![OutputFile::new(format!("{}.hlsl", c.name), text.into_bytes())])
}
