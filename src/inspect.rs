//! Reads emitted files back with naga's front ends (WGSL, SPIR-V, GLSL; HLSL through glslang's
//! SPIR-V) and counts what each entry point really binds: the evidence that a planned variant is
//! minimal in every language, not only in reflection.json.

use std::collections::BTreeMap;
use std::path::Path;

use naga::valid::ModuleInfo;

use crate::error::{Error, Result};
use crate::gpu::{Language, Reflection};

/// What one entry point of one language binds.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct EntryBindings {
    /// (group, binding) of every resource the entry point reads (GLSL: slot numbers).
    pub bindings: Vec<(u32, u32)>,
    /// Members of the uniform block it reads (0 when it reads none).
    pub uniform_members: usize,
}

fn parse_error(path: &Path, what: &str, e: impl std::fmt::Display) -> Error {
    Error::Backend { variant: path.display().to_string(), target: "inspect", message: format!("{what}: {e}") }
}

fn entry_bindings(module: &naga::Module, info: &ModuleInfo, entry: &str) -> Option<EntryBindings> {
    let index = module.entry_points.iter().position(|e| e.name == entry)?;
    let ep_info = info.get_entry_point(index);
    let mut out = EntryBindings::default();
    for (handle, var) in module.global_variables.iter() {
        if ep_info[handle].is_empty() {
            continue;
        }
        let binding = var.binding.map(|b| (b.group, b.binding));
        if let Some(b) = binding {
            out.bindings.push(b);
        } else if var.space == naga::AddressSpace::Handle {
            out.bindings.push((u32::MAX, u32::MAX)); // GLSL ES style: bound by name
        }
        if var.space == naga::AddressSpace::Uniform {
            out.uniform_members = struct_members(module, var.ty);
        }
    }
    out.bindings.sort();
    Some(out)
}

/// Members of a uniform block's struct. SPIR-V front ends see the block wrapped in a struct
/// of one member (naga's SPIR-V writer and glslang both wrap it), so look through that.
fn struct_members(module: &naga::Module, ty: naga::Handle<naga::Type>) -> usize {
    match &module.types[ty].inner {
        naga::TypeInner::Struct { members, .. } => match members.as_slice() {
            [only] if matches!(module.types[only.ty].inner, naga::TypeInner::Struct { .. }) => {
                struct_members(module, only.ty)
            }
            // naga's HLSL pads structs to WGSL's layout (`_pad1_0`, `_end_pad_0`): not knobs.
            _ => members.iter().filter(|m| !is_padding(m.name.as_deref().unwrap_or(""))).count(),
        },
        _ => 0,
    }
}

fn is_padding(name: &str) -> bool {
    name.starts_with("_pad") || name.starts_with("_end_pad")
}

fn validate(module: &naga::Module, path: &Path) -> Result<ModuleInfo> {
    naga::valid::Validator::new(naga::valid::ValidationFlags::empty(), naga::valid::Capabilities::all())
        .validate(module)
        .map_err(|e| parse_error(path, "validation", e.into_inner()))
}

fn from_spirv(path: &Path, bytes: &[u8]) -> Result<naga::Module> {
    let options = naga::front::spv::Options::default();
    naga::front::spv::parse_u8_slice(bytes, &options).map_err(|e| parse_error(path, "SPIR-V", e))
}

/// Entry point name -> what it binds, for one language of an emitted variant in `dir`.
pub fn bindings(language: Language, dir: &Path, layout: &Reflection) -> Result<BTreeMap<String, EntryBindings>> {
    let mut out = BTreeMap::new();
    match language {
        Language::Wgsl => {
            let path = dir.join(&layout.files.wgsl);
            let text = std::fs::read_to_string(&path).map_err(|e| Error::io(&path, e))?;
            let module = naga::front::wgsl::parse_str(&text).map_err(|e| parse_error(&path, "WGSL", e))?;
            let info = validate(&module, &path)?;
            for ep in &layout.entry_points {
                out.insert(ep.name.clone(), entry_bindings(&module, &info, &ep.name).unwrap_or_default());
            }
        }
        Language::Spirv => {
            let path = dir.join(&layout.files.spirv);
            let bytes = std::fs::read(&path).map_err(|e| Error::io(&path, e))?;
            let module = from_spirv(&path, &bytes)?;
            let info = validate(&module, &path)?;
            for ep in &layout.entry_points {
                out.insert(ep.name.clone(), entry_bindings(&module, &info, &ep.name).unwrap_or_default());
            }
        }
        Language::Hlsl => {
            let path = dir.join(&layout.files.hlsl);
            let scratch = crate::render::scratch_dir("inspect-hlsl")?;
            let entries = crate::gpu::hlsl::glslang_entry_points(&path, layout)?;
            let spirv = crate::tools::compile_hlsl_entry_points(&path, &entries, scratch.path())?;
            for (ep, spv) in layout.entry_points.iter().zip(spirv) {
                let bytes = std::fs::read(&spv).map_err(|e| Error::io(&spv, e))?;
                let module = from_spirv(&spv, &bytes)?;
                let info = validate(&module, &spv)?;
                out.insert(ep.name.clone(), entry_bindings(&module, &info, &ep.name).unwrap_or_default());
            }
        }
        Language::Glsl | Language::GlslEs => {
            let files = if language == Language::Glsl { &layout.files.glsl } else { &layout.files.glsl_es };
            for ep in &layout.entry_points {
                let file = files.get(&ep.name).cloned().unwrap_or_default();
                let path = dir.join(file);
                let text = std::fs::read_to_string(&path).map_err(|e| Error::io(&path, e))?;
                out.insert(ep.name.clone(), glsl_bindings(&text));
            }
        }
    }
    Ok(out)
}

/// naga's GLSL declares only the globals its one entry point uses, so the declarations are the
/// evidence: each `uniform` line is a binding (slot from `layout(binding = N)`; u32::MAX in
/// GLSL ES 3.00, which binds by name), and the Params
/// struct's members are the uniform block. (naga's own GLSL front end cannot read combined
/// `sampler2D` declarations back.)
pub fn glsl_bindings(text: &str) -> EntryBindings {
    let mut out = EntryBindings::default();
    let mut in_params = false;
    let mut members = 0;
    let mut block = false;
    for line in text.lines() {
        let line = line.trim();
        // The header comment (emit::header) talks about the uniform block too.
        if line.starts_with("//") {
            continue;
        }
        if line.starts_with("struct Params") {
            in_params = true;
            continue;
        }
        if in_params {
            if line.starts_with('}') {
                in_params = false;
            } else if line.ends_with(';') {
                members += 1;
            }
            continue;
        }
        if line.contains(" uniform ") || line.starts_with("uniform ") {
            let slot = line
                .split("binding = ")
                .nth(1)
                .and_then(|rest| rest.split(|c: char| !c.is_ascii_digit()).next())
                .and_then(|n| n.parse().ok())
                .unwrap_or(u32::MAX);
            out.bindings.push((0, slot));
            block |= line.contains("Params_block");
        }
    }
    if block {
        out.uniform_members = members;
    }
    out.bindings.sort();
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn glsl_comments_are_not_bindings() {
        let text = "#version 450 core\n// Passes, bindings and the uniform block: reflection.json.\n\
                    struct Params {\n    float radius;\n};\n\
                    layout(std140, binding = 0) uniform Params_block_0Fragment { Params _group_0_binding_0_fs; };\n\
                    layout(binding = 1) uniform sampler2D _group_0_binding_1_fs;\n";
        let b = glsl_bindings(text);
        assert_eq!(b.bindings, vec![(0, 0), (0, 1)]);
        assert_eq!(b.uniform_members, 1);
    }
}
