//! What one texel fetch costs on the adapter, by how a shader reads it: `textureLoad` from a
//! sampled texture (what ssaogen's passes use: no sampler, so naga's HLSL needs no sampler heap
//! in the Unity and Unreal ports), `textureSampleLevel` through a nearest sampler (XeGTAO's and
//! Bevy's depth reads), and `textureLoad` from a read-only storage texture (an RWTexture2D in
//! naga's HLSL, and no storage images in GLSL ES 3.0). Each entry is one pass over the image, 16, 1
//! or 0 fetches per pixel at scattered offsets, either a full-screen fragment pass (ssaogen's
//! passes) or a compute pass of 8x8 workgroups writing a storage texture (XeGTAO's and Bevy's).
//! All entries run in rotating order round after round, so that a change of load falls on every
//! entry alike:
//!
//!     cargo bench --bench texture_fetch [-- [--size 256] [--rounds 60] [--tile]]
//!
//! `--tile` runs, instead, `textureLoad` from a sampled texture in a compute pass as above and in
//! one whose workgroup first loads every texel its pixels read into workgroup memory (its 8x8
//! pixels, 6 texels to the left and above and 3 to the right and below: 17 x 17 = 289 loads for
//! 64 pixels, as XeGTAO's prefilter shares its depths) and then reads them from there. A run of
//! its own: on lavapipe, with the tile's passes in the rotation the fragment passes' times
//! scatter (1.9 to 3.3 ms for 16 loads against 1.73 without).
//!
//! Printed per entry: the host wall clock per submit (median and 95% bootstrap interval); per
//! pass kind and read path the cost of one fetch per pixel, (16 fetches - 1 fetch) / 15; and per
//! pass kind the pass with no fetch (what it costs to run a pixel and write it; with the tile, its
//! loads too). No timing is asserted: a loaded machine only prints higher figures.

use ssaogen::bench;
use ssaogen::gpu::{self, Api, Gpu};

const SHADER: &str = "
DECLARATIONS
@vertex
fn vs(@builtin(vertex_index) i: u32) -> @builtin(position) vec4<f32> {
    let uv = vec2<f32>(f32((i << 1u) & 2u), f32(i & 2u));
    return vec4<f32>(uv * 2.0 - 1.0, 0.0, 1.0);
}
fn work(px: vec2<i32>, size: vec2<i32>) -> f32 {
    var sum = 0.0;
    for (var y = -2; y < END; y++) {
        for (var x = -2; x < END; x++) {
            let t = clamp(px + vec2<i32>(x * 3, y * 3), vec2<i32>(0), size - 1);
            sum += dot(FETCH, vec4<f32>(1.0));
        }
    }
    return sum;
}
ENTRY
";

/// The entry point that calls `work`, by pass kind.
const FRAGMENT_ENTRY: &str = "
@fragment
fn main(@builtin(position) c: vec4<f32>) -> @location(0) f32 {
    return work(vec2<i32>(c.xy), vec2<i32>(textureDimensions(src)));
}
";
const COMPUTE_ENTRY: &str = "
@group(0) @binding(2) var dst: texture_storage_2d<r32float, write>;
TILE_DECLARATIONS
@compute @workgroup_size(8, 8)
fn main(
    @builtin(global_invocation_id) id: vec3<u32>,
    @builtin(local_invocation_index) index: u32,
    @builtin(workgroup_id) group: vec3<u32>,
) {
    let size = vec2<i32>(textureDimensions(src));
    TILE_LOADS
    let px = vec2<i32>(id.xy);
    if any(px >= size) {
        return;
    }
    textureStore(dst, px, vec4<f32>(work(px, size)));
}
";

/// What the compute entry adds to hold its workgroup's texels in workgroup memory (`--tile`):
/// `work`'s fetches reach 6 texels back and 3 forward (offsets -6, -3, 0, 3), so the tile is
/// 6 + 8 + 3 = 17 texels wide, loaded by the workgroup's 64 invocations before the barrier.
const TILE_DECLARATIONS: &str = "
var<workgroup> tile: array<vec4<f32>, 289>;
var<private> tile_origin: vec2<i32>;
fn from_tile(t: vec2<i32>) -> vec4<f32> {
    let i = t - tile_origin;
    return tile[i.y * 17 + i.x];
}
";
const TILE_LOADS: &str = "
    tile_origin = vec2<i32>(group.xy) * 8 - 6;
    for (var i = i32(index); i < 289; i += 64) {
        let t = clamp(tile_origin + vec2<i32>(i % 17, i / 17), vec2<i32>(0), size - 1);
        tile[i] = textureLoad(src, t, 0);
    }
    workgroupBarrier();
";

/// 8x8 workgroups, as XeGTAO's and Bevy's passes have.
const WORKGROUP: u32 = 8;

#[derive(Clone, Copy, PartialEq)]
enum Kind {
    Fragment,
    Compute,
    /// Compute, reading a workgroup tile (`--tile`): only with `textureLoad` from a sampled texture.
    ComputeTile,
}

const KINDS: [(Kind, &str); 2] = [(Kind::Fragment, "fragment"), (Kind::Compute, "compute")];
const TILE_KINDS: [(Kind, &str); 2] = [(Kind::Compute, "compute"), (Kind::ComputeTile, "compute, tile")];

struct Path {
    name: &'static str,
    declarations: &'static str,
    fetch: &'static str,
    storage: bool,
    sampler: bool,
}

const PATHS: [Path; 3] = [
    Path {
        name: "textureLoad, sampled texture",
        declarations: "@group(0) @binding(0) var src: texture_2d<f32>;",
        fetch: "textureLoad(src, t, 0)",
        storage: false,
        sampler: false,
    },
    Path {
        name: "textureSampleLevel, nearest sampler",
        declarations: "@group(0) @binding(0) var src: texture_2d<f32>;\n@group(0) @binding(1) var nearest: sampler;",
        fetch: "textureSampleLevel(src, nearest, (vec2<f32>(t) + 0.5) / vec2<f32>(size), 0.0)",
        storage: false,
        sampler: true,
    },
    Path {
        name: "textureLoad, read-only storage texture",
        declarations: "@group(0) @binding(0) var src: texture_storage_2d<rgba32float, read>;",
        fetch: "textureLoad(src, t)",
        storage: true,
        sampler: false,
    },
];

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let flag = |name: &str| args.iter().position(|a| a == name).and_then(|i| args.get(i + 1)).cloned();
    let size: u32 = flag("--size").map_or(256, |v| v.parse().expect("--size N"));
    let rounds: usize = flag("--rounds").map_or(60, |v| v.parse().expect("--rounds N")).max(2);
    let tile = args.iter().any(|a| a == "--tile");
    let kinds = if tile { TILE_KINDS } else { KINDS };
    let gpu = Gpu::new(Api::Vulkan, Some(gpu::SOFTWARE_ADAPTER)).expect("lavapipe (mesa-vulkan-drivers)");
    let device = &gpu.device;
    let extent = wgpu::Extent3d { width: size, height: size, depth_or_array_layers: 1 };
    let texture = |format, usage| {
        device.create_texture(&wgpu::TextureDescriptor {
            label: None,
            size: extent,
            mip_level_count: 1,
            sample_count: 1,
            dimension: wgpu::TextureDimension::D2,
            format,
            usage,
            view_formats: &[],
        })
    };
    let usage = wgpu::TextureUsages::TEXTURE_BINDING | wgpu::TextureUsages::STORAGE_BINDING;
    let source = texture(wgpu::TextureFormat::Rgba32Float, usage).create_view(&Default::default());
    let target = texture(
        wgpu::TextureFormat::R32Float,
        wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::STORAGE_BINDING,
    )
    .create_view(&Default::default());
    let nearest = device.create_sampler(&Default::default());
    let mut entries = Vec::new();
    for (fetches, end) in [(16, "2"), (1, "-1"), (0, "-2")] {
        for &(kind, kind_name) in &kinds {
            for path in PATHS.iter().filter(|p| !tile || !(p.sampler || p.storage)) {
                let pipeline = Pipeline::new(device, path, kind, end);
                let mut bindings =
                    vec![wgpu::BindGroupEntry { binding: 0, resource: wgpu::BindingResource::TextureView(&source) }];
                if path.sampler {
                    bindings
                        .push(wgpu::BindGroupEntry { binding: 1, resource: wgpu::BindingResource::Sampler(&nearest) });
                }
                if kind != Kind::Fragment {
                    bindings.push(wgpu::BindGroupEntry {
                        binding: 2,
                        resource: wgpu::BindingResource::TextureView(&target),
                    });
                }
                let group = device.create_bind_group(&wgpu::BindGroupDescriptor {
                    label: None,
                    layout: &pipeline.group_layout,
                    entries: &bindings,
                });
                entries.push((kind_name, path.name, fetches, pipeline, group));
            }
        }
    }
    let mut walls: Vec<Vec<u64>> = vec![Vec::new(); entries.len()];
    // Round 0 warms up.
    for round in 0..=rounds {
        for k in 0..entries.len() {
            let i = (k + round) % entries.len();
            let (_, _, _, pipeline, group) = &entries[i];
            let mut encoder = device.create_command_encoder(&Default::default());
            match &pipeline.kind {
                PipelineKind::Render(render) => {
                    let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
                        label: None,
                        color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                            view: &target,
                            depth_slice: None,
                            resolve_target: None,
                            ops: wgpu::Operations { load: wgpu::LoadOp::Load, store: wgpu::StoreOp::Store },
                        })],
                        depth_stencil_attachment: None,
                        timestamp_writes: None,
                        occlusion_query_set: None,
                        multiview_mask: None,
                    });
                    pass.set_pipeline(render);
                    pass.set_bind_group(0, group, &[]);
                    pass.draw(0..3, 0..1);
                }
                PipelineKind::Compute(compute) => {
                    let mut pass = encoder.begin_compute_pass(&Default::default());
                    pass.set_pipeline(compute);
                    pass.set_bind_group(0, group, &[]);
                    let groups = size.div_ceil(WORKGROUP);
                    pass.dispatch_workgroups(groups, groups, 1);
                }
            }
            let start = std::time::Instant::now();
            gpu.queue.submit([encoder.finish()]);
            device.poll(wgpu::PollType::wait_indefinitely()).expect("the queue finishes");
            if round > 0 {
                walls[i].push(start.elapsed().as_nanos() as u64);
            }
        }
    }
    let ms = |ns: u64| ns as f64 / 1e6;
    let medians: Vec<f64> = walls
        .iter()
        .zip(&entries)
        .map(|(w, (kind, name, fetches, _, _))| {
            let t = bench::bootstrap_median(w, bench::BOOTSTRAP_RESAMPLES, bench::BOOTSTRAP_SEED);
            println!(
                "{kind:<14} {name:<40} {fetches:>2} per pixel  {:.3} ms [{:.3}, {:.3}]",
                ms(t.median_ns),
                ms(t.lo_ns),
                ms(t.hi_ns)
            );
            ms(t.median_ns)
        })
        .collect();
    let median = |kind: &str, name: &str, fetches: u32| {
        let i = entries.iter().position(|e| (e.0, e.1, e.2) == (kind, name, fetches)).expect("an entry");
        medians[i]
    };
    println!("{size}x{size} rgba32float, {rounds} rounds, host wall clock per submit; one fetch per pixel:");
    for (kind, name, _, _, _) in entries.iter().filter(|e| e.2 == 16) {
        println!("  {kind:<14} {name:<40} {:.3} ms", (median(kind, name, 16) - median(kind, name, 1)) / 15.0);
    }
    println!("the pass with no fetch:");
    for &(_, kind_name) in &kinds {
        println!("  {kind_name:<14} {:.3} ms", median(kind_name, PATHS[0].name, 0));
    }
}

enum PipelineKind {
    Render(wgpu::RenderPipeline),
    Compute(wgpu::ComputePipeline),
}

/// One entry's pipeline: `path`'s fetches in a pass of `kind`, the loops running to `end`.
struct Pipeline {
    group_layout: wgpu::BindGroupLayout,
    kind: PipelineKind,
}

impl Pipeline {
    fn new(device: &wgpu::Device, path: &Path, kind: Kind, end: &str) -> Pipeline {
        let visibility = match kind {
            Kind::Fragment => wgpu::ShaderStages::FRAGMENT,
            Kind::Compute | Kind::ComputeTile => wgpu::ShaderStages::COMPUTE,
        };
        let texture_entry = wgpu::BindGroupLayoutEntry {
            binding: 0,
            visibility,
            ty: if path.storage {
                wgpu::BindingType::StorageTexture {
                    access: wgpu::StorageTextureAccess::ReadOnly,
                    format: wgpu::TextureFormat::Rgba32Float,
                    view_dimension: wgpu::TextureViewDimension::D2,
                }
            } else {
                wgpu::BindingType::Texture {
                    sample_type: wgpu::TextureSampleType::Float { filterable: false },
                    view_dimension: wgpu::TextureViewDimension::D2,
                    multisampled: false,
                }
            },
            count: None,
        };
        let sampler_entry = wgpu::BindGroupLayoutEntry {
            binding: 1,
            visibility,
            ty: wgpu::BindingType::Sampler(wgpu::SamplerBindingType::NonFiltering),
            count: None,
        };
        let output_entry = wgpu::BindGroupLayoutEntry {
            binding: 2,
            visibility,
            ty: wgpu::BindingType::StorageTexture {
                access: wgpu::StorageTextureAccess::WriteOnly,
                format: wgpu::TextureFormat::R32Float,
                view_dimension: wgpu::TextureViewDimension::D2,
            },
            count: None,
        };
        let layout_entries: Vec<_> = [
            Some(texture_entry),
            path.sampler.then_some(sampler_entry),
            (kind != Kind::Fragment).then_some(output_entry),
        ]
        .into_iter()
        .flatten()
        .collect();
        let group_layout =
            device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor { label: None, entries: &layout_entries });
        let layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: None,
            bind_group_layouts: &[Some(&group_layout)],
            immediate_size: 0,
        });
        let entry = match kind {
            Kind::Fragment => FRAGMENT_ENTRY.to_string(),
            Kind::Compute => COMPUTE_ENTRY.replace("TILE_DECLARATIONS", "").replace("TILE_LOADS", ""),
            Kind::ComputeTile => {
                COMPUTE_ENTRY.replace("TILE_DECLARATIONS", TILE_DECLARATIONS).replace("TILE_LOADS", TILE_LOADS)
            }
        };
        let fetch = if kind == Kind::ComputeTile { "from_tile(t)" } else { path.fetch };
        let text = SHADER
            .replace("DECLARATIONS", path.declarations)
            .replace("FETCH", fetch)
            .replace("END", end)
            .replace("ENTRY", &entry);
        let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: None,
            source: wgpu::ShaderSource::Wgsl(text.into()),
        });
        let kind = match kind {
            Kind::Fragment => PipelineKind::Render(device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
                label: None,
                layout: Some(&layout),
                vertex: wgpu::VertexState {
                    module: &module,
                    entry_point: Some("vs"),
                    compilation_options: Default::default(),
                    buffers: &[],
                },
                primitive: Default::default(),
                depth_stencil: None,
                multisample: Default::default(),
                fragment: Some(wgpu::FragmentState {
                    module: &module,
                    entry_point: Some("main"),
                    compilation_options: Default::default(),
                    targets: &[Some(wgpu::TextureFormat::R32Float.into())],
                }),
                multiview_mask: None,
                cache: None,
            })),
            Kind::Compute | Kind::ComputeTile => {
                PipelineKind::Compute(device.create_compute_pipeline(&wgpu::ComputePipelineDescriptor {
                    label: None,
                    layout: Some(&layout),
                    module: &module,
                    entry_point: Some("main"),
                    compilation_options: Default::default(),
                    cache: None,
                }))
            }
        };
        Pipeline { group_layout, kind }
    }
}
