//! GLSL back end: one file per entry point, in GLSL 450 core (binding = the wgpu-GL slot) and
//! GLSL ES 3.00 (no binding layouts; bind by the names in reflection.json, read off naga's own
//! reflection of the ES files by [`es_names`]).

use std::collections::BTreeMap;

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
        for (version, suffix) in &options.versions {
            let (text, _) = write_one(c, layout, ep, *version, options.flags)?;
            let name = format!("{}.{}.{suffix}", ep.name, stage_suffix(ep.stage));
            files.push(OutputFile::new(name, text.into_bytes()));
        }
    }
    Ok(files)
}

/// One entry point's file in one GLSL version, with naga's reflection of it.
fn write_one(
    c: &Composed,
    layout: &Layout,
    ep: &naga::EntryPoint,
    version: glsl::Version,
    flags: glsl::WriterFlags,
) -> Result<(String, glsl::ReflectionInfo)> {
    let mut binding_map = glsl::BindingMap::default();
    for b in &layout.bindings {
        let rb = naga::ResourceBinding { group: b.group, binding: b.binding };
        binding_map.insert(rb, b.gl_slot as u8);
    }
    let naga_options =
        glsl::Options { version, writer_flags: flags, binding_map, zero_initialize_workgroup_memory: true };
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
    let info = writer.write().map_err(|e| backend_error(c, "glsl", e))?;
    Ok((text, info))
}

/// What a GLSL ES 3.00 host binds by name, per (group, binding) and entry point: the sampler
/// uniform's name, or a uniform buffer's block name (what glGetUniformBlockIndex takes; the
/// instance name inside the block is not a GL name). Read off naga's reflection of the ES file
/// written from the f32 twin, as the ES files are.
pub fn es_names(c: &Composed, layout: &Layout) -> Result<BTreeMap<((u32, u32), String), String>> {
    let c = c.for_f16_support(false);
    let es = glsl::Version::Embedded { version: 300, is_webgl: false };
    let mut names = BTreeMap::new();
    for ep in &c.module.entry_points {
        let (_, info) = write_one(c, layout, ep, es, Options::default().flags)?;
        let textures = info.texture_mapping.iter().map(|(name, m)| (m.texture, name));
        for (handle, name) in textures.chain(info.uniforms.iter().map(|(h, n)| (*h, n))) {
            if let Some(rb) = c.module.global_variables[handle].binding {
                names.insert(((rb.group, rb.binding), ep.name.clone()), name.clone());
            }
        }
    }
    Ok(names)
}
