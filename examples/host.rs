//! A host you can copy: runs any `generated/<variant>/` on a G-buffer folder with wgpu, knowing
//! nothing of ssaogen but its files. Everything comes from the variant's reflection.json (the
//! textures, bindings, uniform layout, passes and results) and the folder's gbuffer.json (the
//! input files and the matrices), as an engine would read them. Only wgpu, serde and an EXR
//! crate are used.
//!
//!     ssaogen gbuffer --scene scenes/cornell.ron --exr --out frames/cornell
//!     cargo run --release --example host -- generated/gtao-high frames/cornell out/gtao-high
//!
//! writes out/gtao-high/visibility.exr (1 - occlusion) and final.exr (what the last pass writes:
//! the color, or the visibility with `output: Visibility`).

use std::collections::BTreeMap;
use std::path::Path;

use exr::prelude::f16;
use serde::Deserialize;

#[derive(Deserialize)]
struct Reflection {
    schema_version: u32,
    choices: serde_json::Value,
    textures: Vec<Texture>,
    bindings: Vec<Binding>,
    uniform_block: Option<UniformBlock>,
    passes: Vec<Pass>,
    results: Results,
    files: Files,
    host: Host,
}
#[derive(Deserialize)]
struct Texture {
    name: String,
    format: String,
    role: String,
    resolution: String,
}
#[derive(Deserialize)]
struct Binding {
    name: String,
    kind: String,
    wgsl: Slot,
}
#[derive(Deserialize)]
struct Slot {
    binding: u32,
}
#[derive(Deserialize)]
struct UniformBlock {
    size: u64,
    fields: Vec<Field>,
}
#[derive(Deserialize)]
struct Field {
    name: String,
    offset: usize,
    default: Option<f32>,
}
#[derive(Deserialize)]
struct Pass {
    vertex: String,
    fragment: String,
    reads: Vec<Read>,
    writes: String,
}
#[derive(Deserialize)]
struct Read {
    binding: String,
    texture: String,
}
#[derive(Deserialize)]
struct Results {
    ao: Option<String>,
    final_color: Option<String>,
    visibility: Option<String>,
}
#[derive(Deserialize)]
struct Files {
    wgsl: String,
}
#[derive(Deserialize)]
struct Host {
    inputs: HostInputs,
    targets: Targets,
    resolutions: Resolutions,
}
#[derive(Deserialize)]
struct Resolutions {
    /// G-buffer texels per texel along x and along y, by textures[].resolution; sizes round up.
    divisors: BTreeMap<String, [u32; 2]>,
}
#[derive(Deserialize)]
struct HostInputs {
    origin: String,
}
#[derive(Deserialize)]
struct Targets {
    /// "load": the triangle covers every texel, so the target is neither cleared nor read.
    load_op: String,
}

/// gbuffer.json: the input files and the uniform values, resolved.
#[derive(Deserialize)]
struct Frame {
    width: u32,
    height: u32,
    textures: BTreeMap<String, FrameTexture>,
    uniforms: BTreeMap<String, serde_json::Value>,
}
#[derive(Deserialize)]
struct FrameTexture {
    file: String,
    channels: Vec<String>,
    fill: [f32; 4],
}

fn fail(message: String) -> ! {
    eprintln!("error: {message}");
    std::process::exit(2)
}

fn read_json<T: serde::de::DeserializeOwned>(path: &Path) -> T {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| fail(format!("{}: {e}", path.display())));
    serde_json::from_str(&text).unwrap_or_else(|e| fail(format!("{}: {e}", path.display())))
}

/// An input texture as rgba f32 texels in texture row order.
fn load_input(dir: &Path, t: &FrameTexture, (w, h): (u32, u32), bottom_first: bool) -> Vec<[f32; 4]> {
    let path = dir.join(&t.file);
    let image = exr::prelude::read_first_flat_layer_from_file(&path)
        .unwrap_or_else(|e| fail(format!("{}: {e}", path.display())));
    let channel =
        |name: &str| image.layer_data.channel_data.list.iter().find(|c| c.name == exr::prelude::Text::from(name));
    let mut texels = vec![t.fill; (w * h) as usize];
    for (k, name) in t.channels.iter().enumerate() {
        let c = channel(name).unwrap_or_else(|| fail(format!("{}: no channel {name}", path.display())));
        for (i, v) in c.sample_data.values_as_f32().enumerate() {
            texels[i][k] = v;
        }
    }
    if bottom_first {
        let row = w as usize;
        texels = texels.chunks(row).rev().flatten().copied().collect();
    }
    texels
}

/// (wgpu format, bytes of one texel from rgba f32) for the formats reflection.json names.
fn format(name: &str) -> (wgpu::TextureFormat, fn(&[f32; 4], &mut Vec<u8>)) {
    use wgpu::TextureFormat as F;
    match name {
        "r32float" => (F::R32Float, |t, b| b.extend(t[0].to_le_bytes())),
        "rg32float" => (F::Rg32Float, |t, b| t[..2].iter().for_each(|v| b.extend(v.to_le_bytes()))),
        "rgba32float" => (F::Rgba32Float, |t, b| t.iter().for_each(|v| b.extend(v.to_le_bytes()))),
        "r16float" => (F::R16Float, |t, b| b.extend(f16::from_f32(t[0]).to_le_bytes())),
        "rg16float" => (F::Rg16Float, |t, b| t[..2].iter().for_each(|v| b.extend(f16::from_f32(*v).to_le_bytes()))),
        "rgba16float" => (F::Rgba16Float, |t, b| t.iter().for_each(|v| b.extend(f16::from_f32(*v).to_le_bytes()))),
        "rgba8unorm" => (F::Rgba8Unorm, |t, b| b.extend(t.map(|v| (v.clamp(0.0, 1.0) * 255.0).round() as u8))),
        "rg8unorm" => (F::Rg8Unorm, |t, b| b.extend(t[..2].iter().map(|v| (v.clamp(0.0, 1.0) * 255.0).round() as u8))),
        "rgba8snorm" => (F::Rgba8Snorm, |t, b| b.extend(t.map(|v| (v.clamp(-1.0, 1.0) * 127.0).round() as i8 as u8))),
        "rgb10a2unorm" => (F::Rgb10a2Unorm, |t, b| {
            let q = |v: f32, max: f32| (v.clamp(0.0, 1.0) * max).round() as u32;
            b.extend(
                (q(t[0], 1023.0) | q(t[1], 1023.0) << 10 | q(t[2], 1023.0) << 20 | q(t[3], 3.0) << 30).to_le_bytes(),
            )
        }),
        other => fail(format!("texture format {other} is not one this host knows")),
    }
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let [variant, frame_dir, out] = args.as_slice() else {
        fail("usage: host <generated/variant folder> <G-buffer folder> <out folder>".to_owned())
    };
    let (variant, frame_dir, out) = (Path::new(variant), Path::new(frame_dir), Path::new(out));
    let r: Reflection = read_json(&variant.join("reflection.json"));
    if r.schema_version != 10 {
        fail(format!("reflection.json schema {} (this host reads 10)", r.schema_version));
    }
    let frame: Frame = read_json(&frame_dir.join("gbuffer.json"));
    let (w, h) = (frame.width, frame.height);
    let size_of = |t: &Texture| {
        let Some(&[dx, dy]) = r.host.resolutions.divisors.get(&t.resolution) else {
            fail(format!("texture {}: resolution {:?} is not in host.resolutions.divisors", t.name, t.resolution))
        };
        (w.div_ceil(dx), h.div_ceil(dy))
    };

    let instance = wgpu::Instance::new(wgpu::InstanceDescriptor::new_without_display_handle_from_env());
    let adapter = pollster::block_on(instance.request_adapter(&wgpu::RequestAdapterOptions::default()))
        .unwrap_or_else(|e| fail(format!("no adapter: {e}")));
    // f16 variants' WGSL enables f16.
    let f16 = r.choices.get("precision").and_then(|p| p.as_str()) == Some("F16");
    let features = if f16 { wgpu::Features::SHADER_F16 } else { wgpu::Features::empty() };
    let (device, queue) = pollster::block_on(
        adapter.request_device(&wgpu::DeviceDescriptor { required_features: features, ..Default::default() }),
    )
    .unwrap_or_else(|e| fail(format!("no device: {e}")));

    // Inputs uploaded, targets created.
    let bottom_first = r.host.inputs.origin == "BottomLeft";
    let mut textures: BTreeMap<String, (wgpu::Texture, (u32, u32), wgpu::TextureFormat)> = BTreeMap::new();
    for t in &r.textures {
        let (format, encode) = format(&t.format);
        let size = size_of(t);
        let input = t.role == "input";
        let usage = wgpu::TextureUsages::TEXTURE_BINDING
            | if input {
                wgpu::TextureUsages::COPY_DST
            } else {
                wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::COPY_SRC
            };
        let extent = wgpu::Extent3d { width: size.0, height: size.1, depth_or_array_layers: 1 };
        let texture = device.create_texture(&wgpu::TextureDescriptor {
            label: Some(&t.name),
            size: extent,
            mip_level_count: 1,
            sample_count: 1,
            dimension: wgpu::TextureDimension::D2,
            format,
            usage,
            view_formats: &[],
        });
        if input {
            let source = frame.textures.get(&t.name).unwrap_or_else(|| fail(format!("gbuffer.json has no {}", t.name)));
            let mut bytes = Vec::new();
            load_input(frame_dir, source, (w, h), bottom_first).iter().for_each(|texel| encode(texel, &mut bytes));
            let row = bytes.len() as u32 / h;
            let layout = wgpu::TexelCopyBufferLayout { offset: 0, bytes_per_row: Some(row), rows_per_image: Some(h) };
            queue.write_texture(texture.as_image_copy(), &bytes, layout, extent);
        }
        textures.insert(t.name.clone(), (texture, size, format));
    }

    // The uniform block: the matrices from gbuffer.json, every knob its default unless the frame sets it.
    let block = r.uniform_block.as_ref();
    let mut data = vec![0u8; block.map_or(16, |b| b.size as usize)];
    for f in block.map_or(&[][..], |b| &b.fields[..]) {
        let values: Vec<f32> = match (frame.uniforms.get(&f.name), f.default) {
            (Some(v), _) => serde_json::from_value::<Vec<f32>>(v.clone())
                .or_else(|_| serde_json::from_value::<f32>(v.clone()).map(|x| vec![x]))
                .unwrap_or_else(|e| fail(format!("gbuffer.json uniforms.{}: {e}", f.name))),
            (None, Some(d)) => vec![d],
            (None, None) => fail(format!("gbuffer.json sets no {}, which has no default", f.name)),
        };
        for (k, v) in values.iter().enumerate() {
            data[f.offset + 4 * k..f.offset + 4 * k + 4].copy_from_slice(&v.to_le_bytes());
        }
    }
    let uniforms = device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("params"),
        size: data.len() as u64,
        usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
        mapped_at_creation: false,
    });
    queue.write_buffer(&uniforms, 0, &data);

    // One bind group layout with every binding; textures a pass does not read get a stand-in.
    let entries: Vec<wgpu::BindGroupLayoutEntry> = r
        .bindings
        .iter()
        .map(|b| wgpu::BindGroupLayoutEntry {
            binding: b.wgsl.binding,
            visibility: wgpu::ShaderStages::FRAGMENT,
            ty: match b.kind.as_str() {
                "uniform_buffer" => wgpu::BindingType::Buffer {
                    ty: wgpu::BufferBindingType::Uniform,
                    has_dynamic_offset: false,
                    min_binding_size: None,
                },
                _ => wgpu::BindingType::Texture {
                    sample_type: wgpu::TextureSampleType::Float { filterable: false },
                    view_dimension: wgpu::TextureViewDimension::D2,
                    multisampled: false,
                },
            },
            count: None,
        })
        .collect();
    let layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor { label: None, entries: &entries });
    let pipeline_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
        label: None,
        bind_group_layouts: &[Some(&layout)],
        immediate_size: 0,
    });
    let stand_in = device.create_texture(&wgpu::TextureDescriptor {
        label: Some("stand-in"),
        size: wgpu::Extent3d { width: 1, height: 1, depth_or_array_layers: 1 },
        mip_level_count: 1,
        sample_count: 1,
        dimension: wgpu::TextureDimension::D2,
        format: wgpu::TextureFormat::R32Float,
        usage: wgpu::TextureUsages::TEXTURE_BINDING,
        view_formats: &[],
    });
    let wgsl =
        std::fs::read_to_string(variant.join(&r.files.wgsl)).unwrap_or_else(|e| fail(format!("{}: {e}", r.files.wgsl)));
    let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
        label: None,
        source: wgpu::ShaderSource::Wgsl(wgsl.into()),
    });

    let mut encoder = device.create_command_encoder(&Default::default());
    if r.host.targets.load_op != "load" {
        fail(format!("host.targets.load_op {:?}: this host knows \"load\"", r.host.targets.load_op));
    }
    for pass in &r.passes {
        let (target, _, target_format) = &textures[&pass.writes];
        let views: Vec<(u32, wgpu::TextureView)> = r
            .bindings
            .iter()
            .filter(|b| b.kind != "uniform_buffer")
            .map(|b| {
                let bound =
                    pass.reads.iter().find(|read| read.binding == b.name).map(|read| &textures[&read.texture].0);
                (b.wgsl.binding, bound.unwrap_or(&stand_in).create_view(&Default::default()))
            })
            .collect();
        let mut group_entries: Vec<wgpu::BindGroupEntry> = views
            .iter()
            .map(|(binding, view)| wgpu::BindGroupEntry {
                binding: *binding,
                resource: wgpu::BindingResource::TextureView(view),
            })
            .collect();
        for b in r.bindings.iter().filter(|b| b.kind == "uniform_buffer") {
            group_entries
                .push(wgpu::BindGroupEntry { binding: b.wgsl.binding, resource: uniforms.as_entire_binding() });
        }
        let group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: None,
            layout: &layout,
            entries: &group_entries,
        });
        let pipeline = device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
            label: Some(&pass.fragment),
            layout: Some(&pipeline_layout),
            vertex: wgpu::VertexState {
                module: &module,
                entry_point: Some(&pass.vertex),
                compilation_options: Default::default(),
                buffers: &[],
            },
            fragment: Some(wgpu::FragmentState {
                module: &module,
                entry_point: Some(&pass.fragment),
                compilation_options: Default::default(),
                targets: &[Some((*target_format).into())],
            }),
            primitive: Default::default(),
            depth_stencil: None,
            multisample: Default::default(),
            multiview_mask: None,
            cache: None,
        });
        let view = target.create_view(&Default::default());
        let mut rp = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
            label: Some(&pass.fragment),
            color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                view: &view,
                depth_slice: None,
                resolve_target: None,
                ops: wgpu::Operations { load: wgpu::LoadOp::Load, store: wgpu::StoreOp::Store },
            })],
            ..Default::default()
        });
        rp.set_pipeline(&pipeline);
        rp.set_bind_group(0, &group, &[]);
        rp.draw(0..3, 0..1);
    }

    // Read back the AO and the last pass's output, rows top first, as EXR.
    let output = r
        .results
        .final_color
        .as_ref()
        .or(r.results.visibility.as_ref())
        .unwrap_or_else(|| fail("reflection.json names no output".to_owned()));
    let mut wanted = vec![("final.exr", output.clone(), false)];
    if let Some(ao) = &r.results.ao {
        wanted.push(("visibility.exr", ao.clone(), true));
    }
    let mut copies = Vec::new();
    for (file, name, _) in &wanted {
        let (tex, (tw, th), fmt) = &textures[name];
        let texel = fmt.block_copy_size(None).expect("a color format");
        let row = (tw * texel).div_ceil(wgpu::COPY_BYTES_PER_ROW_ALIGNMENT) * wgpu::COPY_BYTES_PER_ROW_ALIGNMENT;
        let buffer = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some(file),
            size: (row * th) as u64,
            usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
            mapped_at_creation: false,
        });
        encoder.copy_texture_to_buffer(
            tex.as_image_copy(),
            wgpu::TexelCopyBufferInfo {
                buffer: &buffer,
                layout: wgpu::TexelCopyBufferLayout { offset: 0, bytes_per_row: Some(row), rows_per_image: Some(*th) },
            },
            wgpu::Extent3d { width: *tw, height: *th, depth_or_array_layers: 1 },
        );
        copies.push((buffer, row, texel));
    }
    queue.submit([encoder.finish()]);
    std::fs::create_dir_all(out).unwrap_or_else(|e| fail(format!("{}: {e}", out.display())));
    for ((file, name, visibility), (buffer, row, texel)) in wanted.iter().zip(&copies) {
        let (_, (tw, th), _) = &textures[name];
        buffer.slice(..).map_async(wgpu::MapMode::Read, |r| r.expect("map"));
        device.poll(wgpu::PollType::wait_indefinitely()).expect("poll");
        let bytes = buffer.slice(..).get_mapped_range().expect("mapped").to_vec();
        // The targets are r32float, rg32float or rgba32float; occlusion is r, or a when the AO texture
        // is rgba.
        let mut pixels: Vec<[f32; 4]> = Vec::new();
        for y in 0..*th as usize {
            let line = &bytes[y * *row as usize..][..(*tw * texel) as usize];
            let floats: Vec<f32> = line.chunks_exact(4).map(|c| f32::from_le_bytes([c[0], c[1], c[2], c[3]])).collect();
            pixels.extend(floats.chunks(*texel as usize / 4).map(|c| {
                if *visibility {
                    let v = 1.0 - if c.len() == 4 { c[3] } else { c[0] };
                    [v, v, v, 1.0]
                } else {
                    [c[0], *c.get(1).unwrap_or(&0.0), *c.get(2).unwrap_or(&0.0), *c.get(3).unwrap_or(&0.0)]
                }
            }));
        }
        if bottom_first {
            pixels = pixels.chunks(*tw as usize).rev().flatten().copied().collect();
        }
        let path = out.join(file);
        exr::prelude::write_rgba_file(&path, *tw as usize, *th as usize, |x, y| {
            let p = pixels[y * *tw as usize + x];
            (p[0], p[1], p[2], p[3])
        })
        .unwrap_or_else(|e| fail(format!("{}: {e}", path.display())));
    }
    println!("{} on {} -> {}", variant.display(), adapter.get_info().name, out.display());
}
