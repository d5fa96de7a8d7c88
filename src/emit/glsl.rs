//! GLSL back end: one file per entry point, in GLSL 450 core (binding = the wgpu-GL slot) and
//! GLSL ES 3.00 (no binding layouts; bind by the names in reflection.json).

use naga::back::glsl;

use super::{backend_error, layout::stage_suffix, Layout, OutputFile};
use crate::compose::Composed;
use crate::error::Result;

#[derive(Debug, Clone)]
pub struct Options {
    /// (version, file suffix) pairs to write.
    pub versions: Vec<(glsl::Version, &'static str)>,
    pub flags: glsl::WriterFlags,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            versions: vec![
                (glsl::Version::Desktop(450), "glsl"),
                (glsl::Version::Embedded { version: 300, is_webgl: false }, "es.glsl"),
            ],
            flags: glsl::WriterFlags::ADJUST_COORDINATE_SPACE,
        }
    }
}

pub fn write(c: &Composed, layout: &Layout, options: &Options) -> Result<Vec<OutputFile>> {
    let mut files = Vec::new();
    for ep in &c.module.entry_points {
        let mut binding_map = glsl::BindingMap::default();
        for b in &layout.bindings {
            let rb = naga::ResourceBinding { group: b.group, binding: b.binding };
            binding_map.insert(rb, b.gl_slot as u8);
        }
        for (version, suffix) in &options.versions {
            let naga_options = glsl::Options {
                version: *version,
                writer_flags: options.flags,
                binding_map: binding_map.clone(),
                zero_initialize_workgroup_memory: true,
            };
            let pipeline_options =
                glsl::PipelineOptions { shader_stage: ep.stage, entry_point: ep.name.clone(), multiview: None };
            let mut text = String::new();
            let mut writer = glsl::Writer::new(
                &mut text,
                &c.module,
                &c.info,
                &naga_options,
                &pipeline_options,
                naga::proc::BoundsCheckPolicies::default(),
            )
            .map_err(|e| backend_error(c, "glsl", e))?;
            writer.write().map_err(|e| backend_error(c, "glsl", e))?;
            let name = format!("{}.{}.{suffix}", ep.name, stage_suffix(ep.stage));
            files.push(OutputFile::new(name, text.into_bytes()));
        }
    }
    Ok(files)
}
