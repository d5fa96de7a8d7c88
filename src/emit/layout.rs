//! What every back end and reflection.json share: the bound resources, which entry point reads
//! which, the GL slot numbers, and the uniform block layout, all read off the naga module.

use naga::{AddressSpace, ImageClass, ShaderStage, TypeInner};
use serde::Serialize;

use crate::compose::Composed;
pub use crate::reflection::{BindingKind, EntryPoint, UniformBlock, UniformField};

#[derive(Debug, Clone, Serialize)]
pub struct Binding {
    pub name: String,
    pub kind: BindingKind,
    pub group: u32,
    pub binding: u32,
    /// Entry points that read this binding.
    pub used_by: Vec<String>,
    /// GL texture unit or uniform-buffer binding. wgpu-GL numbers each class from 0 over the
    /// pipeline layout's entries, and every pass's layout holds all of the module's bindings.
    pub gl_slot: u32,
}

#[derive(Debug, Clone)]
pub struct Layout {
    pub entry_points: Vec<EntryPoint>,
    pub bindings: Vec<Binding>,
    pub uniform_block: Option<UniformBlock>,
}

pub fn stage_name(stage: ShaderStage) -> &'static str {
    match stage {
        ShaderStage::Vertex => "vertex",
        ShaderStage::Fragment => "fragment",
        ShaderStage::Compute => "compute",
        _ => "other",
    }
}

/// Short stage name used in GLSL file names.
pub fn stage_suffix(stage: ShaderStage) -> &'static str {
    match stage {
        ShaderStage::Vertex => "vert",
        ShaderStage::Fragment => "frag",
        ShaderStage::Compute => "comp",
        _ => "other",
    }
}

impl Layout {
    pub fn of(c: &Composed) -> Layout {
        let module = &c.module;
        let entry_points = module
            .entry_points
            .iter()
            .map(|ep| EntryPoint { name: ep.name.clone(), stage: stage_name(ep.stage).to_owned() })
            .collect();
        let mut bindings = Vec::new();
        let mut uniform_block = None;
        for (handle, var) in module.global_variables.iter() {
            let Some(rb) = var.binding else { continue };
            let kind = match (&var.space, &module.types[var.ty].inner) {
                (AddressSpace::Uniform, _) => BindingKind::UniformBuffer,
                (_, TypeInner::Image { class: ImageClass::Sampled { .. }, .. }) => BindingKind::Texture,
                _ => continue,
            };
            if kind == BindingKind::UniformBuffer {
                uniform_block = Some(uniform_block_of(c, var.ty));
            }
            let used_by = module
                .entry_points
                .iter()
                .enumerate()
                .filter(|(i, _)| !c.info.get_entry_point(*i)[handle].is_empty())
                .map(|(_, ep)| ep.name.clone())
                .collect();
            bindings.push(Binding {
                name: var.name.clone().unwrap_or_default(),
                kind,
                group: rb.group,
                binding: rb.binding,
                used_by,
                gl_slot: 0,
            });
        }
        bindings.sort_by_key(|b| (b.group, b.binding));
        // wgpu-GL gives each class its own counter, over the layout's entries in binding order.
        let mut counters = [0u32; 2];
        for b in bindings.iter_mut() {
            let counter = &mut counters[b.kind as usize];
            b.gl_slot = *counter;
            *counter += 1;
        }
        Layout { entry_points, bindings, uniform_block }
    }
}

fn uniform_block_of(c: &Composed, ty: naga::Handle<naga::Type>) -> UniformBlock {
    let module = &c.module;
    let ty = &module.types[ty];
    let TypeInner::Struct { members, span } = &ty.inner else {
        return UniformBlock { name: ty.name.clone().unwrap_or_default(), size: 0, fields: vec![] };
    };
    let knobs = c.variant.knobs();
    let fields = members
        .iter()
        .map(|m| {
            let name = m.name.clone().unwrap_or_default();
            let knob = knobs.iter().find(|k| k.info().name == name);
            UniformField {
                ty: type_name(module, m.ty),
                offset: m.offset,
                size: module.types[m.ty].inner.size(module.to_ctx()),
                default: knob.map(|k| c.variant.knob(*k)),
                min: knob.map(|k| k.info().min),
                max: knob.map(|k| k.info().max),
                doc: knob
                    .map(|k| k.info().doc.to_owned())
                    .or_else(|| crate::reflection::matrix_doc(&name).map(str::to_owned)),
                name,
            }
        })
        .collect();
    UniformBlock { name: ty.name.clone().unwrap_or_default(), size: *span, fields }
}

/// The WGSL spelling of the few types a uniform block holds.
fn type_name(module: &naga::Module, ty: naga::Handle<naga::Type>) -> String {
    match module.types[ty].inner {
        TypeInner::Scalar(s) => scalar_name(s).to_owned(),
        TypeInner::Vector { size, scalar } => format!("vec{}<{}>", size as u8, scalar_name(scalar)),
        TypeInner::Matrix { columns, rows, scalar } => {
            format!("mat{}x{}<{}>", columns as u8, rows as u8, scalar_name(scalar))
        }
        _ => "unknown".to_owned(),
    }
}

fn scalar_name(s: naga::Scalar) -> &'static str {
    match (s.kind, s.width) {
        (naga::ScalarKind::Float, 4) => "f32",
        (naga::ScalarKind::Float, 2) => "f16",
        (naga::ScalarKind::Sint, 4) => "i32",
        (naga::ScalarKind::Uint, 4) => "u32",
        (naga::ScalarKind::Bool, _) => "bool",
        _ => "unknown",
    }
}
