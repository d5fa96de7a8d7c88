//! reflection.json: everything an engine needs to bind a variant's shaders without reading
//! them: entry points, bindings per target, the uniform block layout and the pass order.
//! The schema is schemas/reflection.schema.json; bump SCHEMA_VERSION when it changes.

use std::collections::BTreeMap;

use serde::Serialize;

use super::layout::{stage_suffix, Binding, BindingKind, EntryPoint, Layout, UniformBlock};
use super::OutputFile;
use crate::compose::Composed;
use crate::graph::{Format, PassGraph, SizeClass};
use crate::variant::{Precision, Variant};

pub const SCHEMA_VERSION: u32 = 2;

#[derive(Debug, Serialize)]
pub struct Reflection<'a> {
    pub schema_version: u32,
    pub variant: &'a str,
    pub choices: &'a crate::variant::Variant,
    pub conventions: Conventions,
    pub entry_points: &'a [EntryPoint],
    pub textures: Vec<Texture>,
    pub bindings: Vec<BindingReflection>,
    pub uniform_block: Option<&'a UniformBlock>,
    pub passes: Vec<Pass>,
    pub precision: PrecisionReflection,
    pub files: Files,
}

#[derive(Debug, Serialize)]
pub struct PrecisionReflection {
    pub requested: &'static str,
    /// What each target really carries, and how.
    pub targets: BTreeMap<&'static str, TargetPrecision>,
}

#[derive(Debug, Serialize)]
pub struct TargetPrecision {
    /// "f32", "f16", or "half" (HLSL's `half`: 16-bit or 32-bit depending on the compiler).
    pub ao_math: &'static str,
    pub note: &'static str,
}

fn precision(v: &Variant) -> PrecisionReflection {
    let f16 = v.precision == Precision::F16;
    let targets = super::Target::ALL
        .into_iter()
        .map(|t| {
            let (ao_math, note) = if f16 { t.f16_support() } else { ("f32", "f32 throughout") };
            (t.name(), TargetPrecision { ao_math, note })
        })
        .collect();
    PrecisionReflection { requested: if f16 { "f16" } else { "f32" }, targets }
}

#[derive(Debug, Serialize)]
pub struct Conventions {
    pub depth: &'static str,
    pub sky: &'static str,
    pub normal: &'static str,
    pub view_space: &'static str,
    pub ao: &'static str,
}

#[derive(Debug, Serialize)]
pub struct Texture {
    pub name: &'static str,
    pub format: Format,
    pub resolution: SizeClass,
    pub meaning: &'static str,
}

#[derive(Debug, Serialize)]
pub struct BindingReflection {
    pub name: String,
    pub kind: BindingKind,
    pub used_by: Vec<String>,
    pub wgsl: WgslBinding,
    pub spirv: SpirvBinding,
    pub hlsl: HlslBinding,
    /// GL texture unit or uniform-buffer binding (GLSL 450 `layout(binding)`).
    pub gl_slot: u32,
    /// The name naga's GLSL gives the global, per entry point; GLSL ES 3.00 binds by name.
    pub gl_name: BTreeMap<String, String>,
}

#[derive(Debug, Serialize)]
pub struct WgslBinding {
    pub group: u32,
    pub binding: u32,
}

#[derive(Debug, Serialize)]
pub struct SpirvBinding {
    pub set: u32,
    pub binding: u32,
}

#[derive(Debug, Serialize)]
pub struct HlslBinding {
    pub register: String,
    pub space: u32,
}

#[derive(Debug, Serialize)]
pub struct Pass {
    pub name: &'static str,
    pub vertex: &'static str,
    pub fragment: &'static str,
    /// (binding, texture bound to it) for every texture the pass reads.
    pub reads: Vec<PassRead>,
    pub writes: &'static str,
}

#[derive(Debug, Serialize)]
pub struct PassRead {
    pub binding: String,
    pub texture: &'static str,
}

#[derive(Debug, Serialize)]
pub struct Files {
    pub wgsl: String,
    pub hlsl: String,
    pub spirv: String,
    /// entry point -> file, GLSL 450 core.
    pub glsl: BTreeMap<String, String>,
    /// entry point -> file, GLSL ES 3.00.
    pub glsl_es: BTreeMap<String, String>,
}

pub fn passes(graph: &PassGraph, layout: &Layout) -> Vec<Pass> {
    graph
        .passes
        .iter()
        .map(|p| Pass {
            name: p.name,
            vertex: p.vertex,
            fragment: p.fragment,
            reads: layout
                .bindings
                .iter()
                .filter(|b| b.kind == BindingKind::Texture && b.used_by.iter().any(|u| u == p.name))
                .map(|b| PassRead {
                    binding: b.name.clone(),
                    // compose checked that every binding a pass reads is in the graph.
                    texture: graph.bound(p.name, &b.name).unwrap_or("unknown"),
                })
                .collect(),
            writes: p.writes,
        })
        .collect()
}

fn textures(graph: &PassGraph) -> Vec<Texture> {
    graph
        .textures
        .iter()
        .map(|t| Texture { name: t.name, format: t.format, resolution: t.resolution, meaning: t.meaning })
        .collect()
}

fn binding_reflection(c: &Composed, b: &Binding) -> BindingReflection {
    let class = match b.kind {
        BindingKind::UniformBuffer => 'b',
        BindingKind::Texture => 't',
    };
    let stage_of = |ep: &str| {
        c.module.entry_points.iter().find(|e| e.name == ep).map(|e| stage_suffix(e.stage))
    };
    let gl_name = b
        .used_by
        .iter()
        .map(|ep| {
            let stage = match stage_of(ep) {
                Some("vert") => "vs",
                Some("frag") => "fs",
                _ => "cs",
            };
            (ep.clone(), format!("_group_{}_binding_{}_{stage}", b.group, b.binding))
        })
        .collect();
    BindingReflection {
        name: b.name.clone(),
        kind: b.kind,
        used_by: b.used_by.clone(),
        wgsl: WgslBinding { group: b.group, binding: b.binding },
        spirv: SpirvBinding { set: b.group, binding: b.binding },
        hlsl: HlslBinding { register: format!("{class}{}", b.binding), space: b.group },
        gl_slot: b.gl_slot,
        gl_name,
    }
}

pub fn build<'a>(c: &'a Composed, layout: &'a Layout, files: &[OutputFile]) -> Reflection<'a> {
    let find = |suffix: &str| {
        files.iter().find(|f| f.name.ends_with(suffix)).map(|f| f.name.clone()).unwrap_or_default()
    };
    let graph = PassGraph::of(&c.variant);
    let mut glsl = BTreeMap::new();
    let mut glsl_es = BTreeMap::new();
    for ep in &c.module.entry_points {
        let stem = format!("{}.{}", ep.name, stage_suffix(ep.stage));
        glsl.insert(ep.name.clone(), format!("{stem}.glsl"));
        glsl_es.insert(ep.name.clone(), format!("{stem}.es.glsl"));
    }
    Reflection {
        schema_version: SCHEMA_VERSION,
        variant: &c.name,
        choices: &c.variant,
        conventions: Conventions {
            depth: "reversed-Z: depth = clip.z / clip.w of a projection built with near and far \
                    swapped, 1 at the near plane, 0 at the far plane; read with textureLoad",
            sky: "depth 0 (the clear value) marks sky: unoccluded, bleeds nothing",
            normal: "unit view-space normal facing the camera; zero-length means unknown",
            view_space: "right-handed, camera looks down -Z; position from inv_proj",
            ao: "occlusion in [0, 1], 0 = unoccluded; final = color * light_factor + bleed",
        },
        entry_points: &layout.entry_points,
        textures: textures(&graph),
        bindings: layout.bindings.iter().map(|b| binding_reflection(c, b)).collect(),
        uniform_block: layout.uniform_block.as_ref(),
        passes: passes(&graph, layout),
        precision: precision(&c.variant),
        files: Files { wgsl: find(".wgsl"), hlsl: find(".hlsl"), spirv: find(".spv"), glsl, glsl_es },
    }
}

pub fn write(c: &Composed, layout: &Layout, files: &[OutputFile]) -> OutputFile {
    let reflection = build(c, layout, files);
    let mut text = serde_json::to_string_pretty(&reflection).expect("reflection serializes");
    text.push('\n');
    OutputFile::new("reflection.json".to_owned(), text.into_bytes())
}
