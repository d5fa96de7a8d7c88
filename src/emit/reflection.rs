//! Builds reflection.json (the model is `crate::reflection`) from a composed variant: the pass
//! graph's passes and textures, the bindings naga says each entry point reads, the uniform block
//! layout and the files of every target.

use std::collections::BTreeMap;

use super::layout::{stage_suffix, Binding, BindingKind, Layout};
use super::OutputFile;
use crate::compose::Composed;
use crate::error::Result;
use crate::graph::PassGraph;
use crate::reflection::{
    self, Conventions, Files, HlslBinding, Pass, PassRead, Precision, Reflection, Results, SpirvBinding,
    TargetPrecision, Texture, WgslBinding,
};
use crate::variant::{self, Inputs, NdcY, Origin, Variant};

fn precision(v: &Variant) -> Precision {
    let f16 = v.precision() == variant::Precision::F16;
    let targets = super::Target::ALL
        .into_iter()
        .map(|t| {
            let (ao_math, note) = if f16 { t.f16_support() } else { ("f32", "f32 throughout") };
            (t.name().to_owned(), TargetPrecision { ao_math: ao_math.to_owned(), note: note.to_owned() })
        })
        .collect();
    Precision { requested: if f16 { "f16" } else { "f32" }.to_owned(), targets }
}

/// What the inputs and outputs mean, in words, for a variant's input conventions.
pub(crate) fn conventions(inputs: &Inputs) -> Conventions {
    let rows = match inputs.origin {
        Origin::TopLeft => "texel row 0 is the top of the image",
        Origin::BottomLeft => "texel row 0 is the bottom of the image",
    };
    let ndc = match inputs.ndc_y {
        NdcY::Up => "NDC y points up the screen",
        NdcY::Down => "NDC y points down the screen",
    };
    Conventions {
        depth: inputs.depth.convention().to_owned(),
        sky: inputs.depth.sky().to_owned(),
        normal: inputs.normals.convention().to_owned(),
        view_space: format!("right-handed, camera looks down -Z; position from inv_proj; {rows}; {ndc}"),
        ao: "occlusion in [0, 1], 0 = unoccluded; visibility = light_factor(1 - occlusion); final = color * visibility + bleed".to_owned(),
    }
}

/// Each pass of the graph with the texture bindings naga says its fragment entry point reads.
pub fn passes(graph: &PassGraph, layout: &Layout) -> Vec<Pass> {
    graph
        .passes
        .iter()
        .map(|p| Pass {
            name: p.name.to_owned(),
            vertex: p.vertex.to_owned(),
            fragment: p.fragment.to_owned(),
            reads: layout
                .bindings
                .iter()
                .filter(|b| b.kind == BindingKind::Texture && b.used_by.iter().any(|u| u == p.name))
                .map(|b| PassRead {
                    binding: b.name.clone(),
                    // emit::check_bindings refused any binding a pass reads that the graph does not bind.
                    texture: graph.bound(p.name, &b.name).unwrap_or("unknown").to_owned(),
                })
                .collect(),
            writes: p.writes.to_owned(),
        })
        .collect()
}

fn textures(graph: &PassGraph) -> Vec<Texture> {
    graph
        .textures
        .iter()
        .map(|t| Texture {
            name: t.name.to_owned(),
            format: t.format,
            accepts: t.accepts.clone(),
            resolution: t.resolution,
            meaning: t.meaning.to_owned(),
        })
        .collect()
}

fn binding(
    c: &Composed,
    b: &Binding,
    es_names: &BTreeMap<((u32, u32), String), String>,
) -> Result<reflection::Binding> {
    let class = match b.kind {
        BindingKind::UniformBuffer => 'b',
        BindingKind::Texture => 't',
    };
    let gl_name = b
        .used_by
        .iter()
        .map(|ep| match es_names.get(&((b.group, b.binding), ep.clone())) {
            Some(name) => Ok((ep.clone(), name.clone())),
            None => Err(super::backend_error(c, "glsl", format!("naga's GLSL ES {ep} names no binding {}", b.name))),
        })
        .collect::<Result<_>>()?;
    Ok(reflection::Binding {
        name: b.name.clone(),
        kind: b.kind,
        used_by: b.used_by.clone(),
        wgsl: WgslBinding { group: b.group, binding: b.binding },
        spirv: SpirvBinding { set: b.group, binding: b.binding },
        hlsl: HlslBinding { register: format!("{class}{}", b.binding), space: b.group },
        gl_slot: b.gl_slot,
        gl_name,
    })
}

pub fn build(c: &Composed, layout: &Layout, files: &[OutputFile]) -> Result<Reflection> {
    let es_names = super::glsl::es_names(c, layout)?;
    let find =
        |suffix: &str| files.iter().find(|f| f.name.ends_with(suffix)).map(|f| f.name.clone()).unwrap_or_default();
    let graph = PassGraph::of(&c.variant);
    let mut glsl = BTreeMap::new();
    let mut glsl_es = BTreeMap::new();
    // Only the files written (`generate --targets` may leave languages out).
    let written = |name: String| files.iter().any(|f| f.name == name).then_some(name);
    for ep in &c.module.entry_points {
        let stem = format!("{}.{}", ep.name, stage_suffix(ep.stage));
        if let Some(file) = written(format!("{stem}.glsl")) {
            glsl.insert(ep.name.clone(), file);
        }
        if let Some(file) = written(format!("{stem}.es.glsl")) {
            glsl_es.insert(ep.name.clone(), file);
        }
    }
    Ok(Reflection {
        schema_version: reflection::SCHEMA_VERSION,
        variant: c.name.clone(),
        choices: c.variant.clone(),
        conventions: conventions(&c.variant.ao.map(|ao| ao.inputs).unwrap_or_default()),
        entry_points: layout.entry_points.clone(),
        textures: textures(&graph),
        bindings: layout.bindings.iter().map(|b| binding(c, b, &es_names)).collect::<Result<_>>()?,
        uniform_block: layout.uniform_block.clone(),
        passes: passes(&graph, layout),
        results: Results {
            ao: graph.ao.map(str::to_owned),
            ao_raw: graph.ao_raw.map(str::to_owned),
            final_color: graph.final_color.map(str::to_owned),
            visibility: graph.visibility.map(str::to_owned),
            bleed: graph.bleed.map(str::to_owned),
            bent_normal: graph.bent_normal.map(str::to_owned),
        },
        precision: precision(&c.variant),
        files: Files { wgsl: find(".wgsl"), hlsl: find(".hlsl"), spirv: find(".spv"), glsl, glsl_es },
    })
}

pub fn write(c: &Composed, layout: &Layout, files: &[OutputFile]) -> Result<OutputFile> {
    Ok(OutputFile::new(reflection::FILE.to_owned(), build(c, layout, files)?.to_json().into_bytes()))
}
