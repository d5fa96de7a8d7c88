//! Builds reflection.json (the model is `crate::reflection`) from a composed variant: the pass
//! graph's passes and textures, the bindings naga says each entry point reads, the uniform block
//! layout and the files of every target.

use std::collections::BTreeMap;

use super::layout::{stage_suffix, Binding, BindingKind, Layout};
use super::OutputFile;
use crate::compose::Composed;
use crate::error::Result;
use crate::graph::PassGraph;
use crate::graph::{Format, SizeClass};
use crate::reflection::{
    self, Conventions, Files, HlslBinding, Host, HostBindGroup, HostDraw, HostInputs, HostResolutions, HostTargets,
    HostUniforms, Pass, PassRead, Precision, Reflection, Results, SpirvBinding, TargetPrecision, Texture, TextureRole,
    WebGpuBinding, WgslBinding,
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
            target_size: graph.texture(p.writes).map_or(SizeClass::Full, |t| t.resolution),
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
            role: if graph.is_target(t.name) { TextureRole::Target } else { TextureRole::Input },
            meaning: t.meaning.to_owned(),
        })
        .collect()
}

fn webgpu(b: &Binding, uniform_size: u32) -> WebGpuBinding {
    let texture = b.kind == BindingKind::Texture;
    let some = |v: &str| Some(v.to_owned());
    WebGpuBinding {
        ty: if texture { "texture" } else { "buffer" }.to_owned(),
        visibility: vec![reflection::WEBGPU_VISIBILITY.to_owned()],
        sample_type: texture.then(|| reflection::WEBGPU_SAMPLE_TYPE.to_owned()),
        view_dimension: texture.then(|| reflection::WEBGPU_VIEW_DIMENSION.to_owned()),
        multisampled: texture.then_some(false),
        buffer_type: if texture { None } else { some("uniform") },
        min_binding_size: (!texture).then_some(uniform_size),
    }
}

/// The host section: the facts the lists leave to convention, each with its doc.
fn host(inputs: &Inputs, layout: &Layout) -> Host {
    let group = layout.bindings.first().map_or(0, |b| b.group);
    Host {
        doc: "How a host runs this variant: upload the textures whose role is input (textures[].format, or any \
              of textures[].accepts), create every target at its resolution, fill the uniform block, then run \
              passes[] in order, each one render pass that draws into `writes` with the textures of `reads` \
              bound. Every part below says what it fixes."
            .to_owned(),
        inputs: HostInputs {
            depth: inputs.depth,
            normals: inputs.normals,
            origin: inputs.origin,
            ndc_y: inputs.ndc_y,
            sky_depth: inputs.depth.sky_value(),
            doc: "The input convention (as a variant file's `inputs` writes it; conventions says it in words). \
                  origin: where texel row 0 of every texture, inputs and targets alike, lies: TopLeft = the top \
                  of the image (WebGPU, Vulkan, D3D, Metal framebuffers), BottomLeft = the bottom (OpenGL); an \
                  image stored top row first (EXR, PNG) is uploaded flipped for BottomLeft and the targets are \
                  read back flipped. ndc_y: which way NDC +y points on screen in the projection proj (Up or \
                  Down). The shaders read the pixel they shade from @builtin(position) and every texture with \
                  textureLoad (no sampler, no filtering). sky_depth: the depth value that marks sky (no surface)."
                .to_owned(),
        },
        uniforms: HostUniforms {
            byte_order: "little_endian".to_owned(),
            matrix_layout: "column_major".to_owned(),
            doc: "uniform_block: one uniform buffer of uniform_block.size bytes, each field at its byte offset \
                  (WGSL's uniform layout), f32 little-endian; a mat4x4<f32> is 16 f32 column-major (column 0 \
                  first). Knobs (fields with a default) take the default unless the host sets them within [min, \
                  max]; the matrices have no default and are always set (their doc says what each maps between)."
                .to_owned(),
        },
        bind_group: HostBindGroup {
            group,
            every_binding_in_every_pass: true,
            unused_texture: Format::R32float,
            doc: "Every binding lives in this one bind group. Each pass's pipeline layout holds one bind group \
                  layout with every entry of bindings[] (bindings[].wgsl.binding, bindings[].webgpu as its \
                  GPUBindGroupLayoutEntry type), not only those the pass reads: texture bindings the pass does not \
                  read (not in passes[].reads) are bound to a stand-in such as a 1x1 texture of unused_texture's \
                  format. (Vulkan hosts of the SPIR-V: the descriptor numbers are these binding numbers.)"
                .to_owned(),
        },
        targets: HostTargets {
            load_op: "load".to_owned(),
            store_op: "store".to_owned(),
            blend: "none".to_owned(),
            doc: "Each pass has one color attachment, its `writes` texture (usage render-attachment and \
                  texture-binding, format textures[].format), loaded and stored, no blending, write mask all; the \
                  viewport is the whole target. The triangle covers every texel, so what the target held never \
                  shows: a clear would only cost a write of the whole target (Unreal's ENoAction and Unity's \
                  DontCare do the same)."
                .to_owned(),
        },
        draw: HostDraw {
            topology: "triangle-list".to_owned(),
            vertex_count: reflection::FULLSCREEN_VERTICES,
            instance_count: 1,
            vertex_buffers: 0,
            cull_mode: "none".to_owned(),
            doc: "Each pass draws one full-screen triangle: draw(vertex_count = 3, instance_count = 1) with no \
                  vertex buffer and no index buffer; the vertex entry point (passes[].vertex) makes the positions \
                  from @builtin(vertex_index). No depth or stencil attachment, no multisampling."
                .to_owned(),
        },
        resolutions: HostResolutions {
            full: SizeClass::Full.describe(),
            half: SizeClass::Half.describe(),
            quarter: SizeClass::Quarter.describe(),
            divisors: SizeClass::ALL
                .into_iter()
                // The name textures[].resolution gives the class (its serde name).
                .map(|c| {
                    let (dx, dy) = c.divisors();
                    (serde_json::to_value(c).expect("a unit variant").as_str().unwrap_or_default().to_owned(), [dx, dy])
                })
                .collect(),
            doc: "The size of a texture (textures[].resolution) and of a pass's target (passes[].target_size) \
                  for a G-buffer of w x h texels: full is w x h; half and quarter round up ((w + 1) / 2 and \
                  (w + 3) / 4 in integers), so a half texel covers a 2x2 block of the G-buffer and a quarter \
                  texel a 4x4 one, the last one partly when w or h is not a multiple; the *_half_width classes \
                  halve full, half and quarter along x again (the box blur's row sums, two texels of a row to a \
                  texel): ceil(w / dx) x ceil(h / dy) with [dx, dy] from divisors."
                .to_owned(),
        },
    }
}

fn binding(
    c: &Composed,
    b: &Binding,
    es_names: &BTreeMap<((u32, u32), String), String>,
    uniform_size: u32,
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
        webgpu: webgpu(b, uniform_size),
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
    let inputs = c.variant.ao.map(|ao| ao.inputs).unwrap_or_default();
    let uniform_size = layout.uniform_block.as_ref().map_or(0, |u| u.size);
    Ok(Reflection {
        schema_version: reflection::SCHEMA_VERSION,
        variant: c.name.clone(),
        choices: c.variant.clone(),
        conventions: conventions(&inputs),
        entry_points: layout.entry_points.clone(),
        textures: textures(&graph),
        bindings: layout.bindings.iter().map(|b| binding(c, b, &es_names, uniform_size)).collect::<Result<_>>()?,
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
        host: host(&inputs, layout),
    })
}

pub fn write(c: &Composed, layout: &Layout, files: &[OutputFile]) -> Result<OutputFile> {
    Ok(OutputFile::new(reflection::FILE.to_owned(), build(c, layout, files)?.to_json().into_bytes()))
}
