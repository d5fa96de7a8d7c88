//! Reading a run's targets back: one buffer per pass target, copied after the passes, mapped,
//! unpadded, and sorted into the results reflection.json names (AO before and after the blur,
//! bleed, final color), plus the pass timestamps.

use std::borrow::Cow;
use std::collections::BTreeMap;

use super::run::texture_format;
use super::{Gpu, Rendered};
use crate::error::{Error, Result};
use crate::graph::Format;
use crate::reflection::Reflection;

/// Bytes per texel of an uncompressed color format, as wgpu knows it.
pub fn texel_size(format: wgpu::TextureFormat) -> u32 {
    format.block_copy_size(None).expect("a color format has a block size")
}

/// Texels given as `channels` f32 channels each, stored in `format` the way a GPU stores them
/// (round to nearest, unorm clamped to [0, 1]): what an engine's render target of that format
/// holds. Float data already in the format's layout (the canonical inputs) is used as it is.
pub fn encode_texels(format: wgpu::TextureFormat, data: &[f32], channels: usize) -> Cow<'_, [u8]> {
    use wgpu::TextureFormat as F;
    match (format, channels) {
        (F::R32Float, 1) | (F::Rgba32Float, 4) => return Cow::Borrowed(bytemuck::cast_slice(data)),
        _ => {}
    }
    let texels =
        data.chunks_exact(channels).map(|c| std::array::from_fn::<f32, 4, _>(|k| c.get(k).copied().unwrap_or(0.0)));
    let unorm = |x: f32, max: f32| (x.clamp(0.0, 1.0) * max).round() as u32;
    let half = |x: f32| half::f16::from_f32(x).to_le_bytes();
    let mut out = Vec::with_capacity(data.len() / channels * texel_size(format) as usize);
    for t in texels {
        match format {
            F::R32Float => out.extend(t[0].to_le_bytes()),
            F::Rg32Float => t[..2].iter().for_each(|&c| out.extend(c.to_le_bytes())),
            F::R16Float => out.extend(half(t[0])),
            F::Rgba16Float => t.iter().for_each(|&c| out.extend(half(c))),
            F::Rg16Float => t[..2].iter().for_each(|&c| out.extend(half(c))),
            F::Rgba8Unorm => out.extend(t.map(|c| unorm(c, 255.0) as u8)),
            F::Rgba8Snorm => out.extend(t.map(|c| ((c.clamp(-1.0, 1.0) * 127.0).round() as i8) as u8)),
            F::Rg8Unorm => out.extend([unorm(t[0], 255.0) as u8, unorm(t[1], 255.0) as u8]),
            F::Rgb10a2Unorm => {
                let bits = unorm(t[0], 1023.0)
                    | unorm(t[1], 1023.0) << 10
                    | unorm(t[2], 1023.0) << 20
                    | unorm(t[3], 3.0) << 30;
                out.extend(bits.to_le_bytes());
            }
            _ => t.iter().for_each(|&c| out.extend(c.to_le_bytes())),
        }
    }
    Cow::Owned(out)
}

fn padded_row(width: u32, format: wgpu::TextureFormat) -> u32 {
    let row = width * texel_size(format);
    row.div_ceil(wgpu::COPY_BYTES_PER_ROW_ALIGNMENT) * wgpu::COPY_BYTES_PER_ROW_ALIGNMENT
}

/// A pass target on its way back: its name, format, padded row, size and buffer.
pub(super) struct Target {
    name: String,
    format: wgpu::TextureFormat,
    row: u32,
    size: (u32, u32),
    buffer: wgpu::Buffer,
}

/// Encodes a copy of every pass's target into a buffer of its own.
pub(super) fn copy_targets(
    gpu: &Gpu,
    encoder: &mut wgpu::CommandEncoder,
    layout: &Reflection,
    textures: &BTreeMap<String, wgpu::Texture>,
    (w, h): (u32, u32),
) -> Result<Vec<Target>> {
    let mut targets = Vec::new();
    for pass in &layout.passes {
        let format = texture_format(layout, &pass.writes)?;
        let size = layout.texture_size(&pass.writes, w, h)?;
        let (buffer, row) = copy_to_buffer(gpu, encoder, &pass.writes, &textures[&pass.writes], format, size);
        targets.push(Target { name: pass.writes.clone(), format, row, size, buffer });
    }
    Ok(targets)
}

/// Encodes a copy of `texture`'s first (w, h) texels into a new mappable buffer; returns it
/// with its padded row length.
fn copy_to_buffer(
    gpu: &Gpu,
    encoder: &mut wgpu::CommandEncoder,
    label: &str,
    texture: &wgpu::Texture,
    format: wgpu::TextureFormat,
    (w, h): (u32, u32),
) -> (wgpu::Buffer, u32) {
    let row = padded_row(w, format);
    let buffer = gpu.device.create_buffer(&wgpu::BufferDescriptor {
        label: Some(label),
        size: (row * h) as u64,
        usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
        mapped_at_creation: false,
    });
    encoder.copy_texture_to_buffer(
        texture.as_image_copy(),
        wgpu::TexelCopyBufferInfo {
            buffer: &buffer,
            layout: wgpu::TexelCopyBufferLayout { offset: 0, bytes_per_row: Some(row), rows_per_image: Some(h) },
        },
        wgpu::Extent3d { width: w, height: h, depth_or_array_layers: 1 },
    );
    (buffer, row)
}

/// Maps the copied targets (after the submit) and sorts them into the results.
pub(super) fn rendered(
    gpu: &Gpu,
    layout: &Reflection,
    targets: Vec<Target>,
    (w, h): (u32, u32),
    pass_ns: Vec<(String, u64)>,
) -> Result<Rendered> {
    let mut images: BTreeMap<String, Vec<[f32; 4]>> = BTreeMap::new();
    let mut sizes: BTreeMap<String, (u32, u32)> = BTreeMap::new();
    for Target { name, format, row, size: (tw, th), buffer } in &targets {
        sizes.insert(name.clone(), (*tw, *th));
        let bytes = map_read(gpu, buffer)?;
        let texel = texel_size(*format) as usize;
        let mut image = Vec::with_capacity((tw * th) as usize);
        for y in 0..*th as usize {
            let start = y * *row as usize;
            let line: &[f32] = bytemuck::cast_slice(&bytes[start..start + *tw as usize * texel]);
            // Targets are f32 per channel; the channels a format lacks read 0.
            let channels = texel / 4;
            image
                .extend(line.chunks_exact(channels).map(|c| std::array::from_fn(|k| c.get(k).copied().unwrap_or(0.0))));
        }
        images.insert(name.clone(), image);
    }
    results(layout, &images, &sizes, (w, h), gpu.adapter_name.clone(), pass_ns)
}

/// Every pass target read back (rgba per texel; one-channel formats in r, zeros elsewhere), by
/// texture name, sorted into the results reflection.json names. Every runner ends here.
pub(super) fn results(
    layout: &Reflection,
    images: &BTreeMap<String, Vec<[f32; 4]>>,
    sizes: &BTreeMap<String, (u32, u32)>,
    (w, h): (u32, u32),
    adapter: String,
    pass_ns: Vec<(String, u64)>,
) -> Result<Rendered> {
    let n = (w * h) as usize;
    // A variant without AO (`ao: Off`) has no AO texture: its occlusion reads back as 0. An rgba
    // AO texture holds occlusion in a (rgb = bounce light or the bent normal), the others in r.
    let results = &layout.results;
    let rgba = match &results.ao {
        Some(ao) => layout.texture(ao)?.format == Format::Rgba32float,
        None => false,
    };
    let occlusion_of =
        |img: &Vec<[f32; 4]>| -> Vec<f32> { img.iter().map(|t| if rgba { t[3] } else { t[0] }).collect() };
    let rgb_of = |name: &Option<String>| -> Vec<[f32; 3]> {
        match name.as_ref().and_then(|n| images.get(n)) {
            Some(img) => img.iter().map(|t| [t[0], t[1], t[2]]).collect(),
            None => vec![[0.0; 3]; n],
        }
    };
    let no_ao = vec![[0.0f32; 4]; n];
    let image = |name: &Option<String>| name.as_ref().and_then(|n| images.get(n)).unwrap_or(&no_ao);
    let ao_image = image(&results.ao);
    let output = results.output().ok_or_else(|| Error::Gpu("reflection names no final color or visibility".into()))?;
    let final_color = images.get(output).ok_or_else(|| Error::Gpu(format!("no pass writes the output `{output}`")))?;
    Ok(Rendered {
        width: w,
        height: h,
        adapter,
        ao_raw: occlusion_of(image(&results.ao_raw)),
        ao_raw_size: results.ao_raw.as_deref().and_then(|n| sizes.get(n)).copied().unwrap_or((w, h)),
        ao: occlusion_of(ao_image),
        bleed: rgb_of(&results.bleed),
        bent_normal: rgb_of(&results.bent_normal),
        has_bent_normal: results.bent_normal.is_some(),
        visibility_output: results.visibility.is_some(),
        final_color: final_color.clone(),
        pass_ns,
    })
}

/// Nanoseconds per pass from a resolved timestamp buffer.
/// Nanoseconds per pass, named by `names` in order (two timestamps each).
pub fn pass_ns(gpu: &Gpu, names: &[String], buffer: &wgpu::Buffer) -> Result<Vec<(String, u64)>> {
    let bytes = map_read(gpu, buffer)?;
    let stamps: &[u64] = bytemuck::cast_slice(&bytes);
    let period = gpu.queue.get_timestamp_period() as f64;
    Ok(names
        .iter()
        .enumerate()
        .map(|(i, name)| {
            let ticks = stamps[2 * i + 1].saturating_sub(stamps[2 * i]);
            (name.clone(), (ticks as f64 * period) as u64)
        })
        .collect())
}

/// Submits `encoder` with a copy of `texture` (R32Float, R32Uint or R16Float, first mip) after
/// it and returns its texels as f32, rows top first.
pub fn read_back_r(gpu: &Gpu, mut encoder: wgpu::CommandEncoder, texture: &wgpu::Texture) -> Result<Vec<f32>> {
    let format = texture.format();
    let (w, h) = (texture.width(), texture.height());
    let (buffer, row) = copy_to_buffer(gpu, &mut encoder, "read back", texture, format, (w, h));
    gpu.checked("submit", || gpu.queue.submit([encoder.finish()]))?;
    let bytes = map_read(gpu, &buffer)?;
    let texel = texel_size(format) as usize;
    let mut out = Vec::with_capacity((w * h) as usize);
    for y in 0..h as usize {
        let line = &bytes[y * row as usize..][..w as usize * texel];
        match format {
            wgpu::TextureFormat::R32Float => out.extend(bytemuck::cast_slice::<u8, f32>(line)),
            wgpu::TextureFormat::R32Uint => {
                out.extend(line.chunks_exact(4).map(|c| u32::from_le_bytes([c[0], c[1], c[2], c[3]]) as f32))
            }
            wgpu::TextureFormat::R16Float => {
                out.extend(line.chunks_exact(2).map(|c| half::f16::from_le_bytes([c[0], c[1]]).to_f32()))
            }
            other => return Err(Error::Gpu(format!("cannot read back {other:?} as one float channel"))),
        }
    }
    Ok(out)
}

fn map_read(gpu: &Gpu, buffer: &wgpu::Buffer) -> Result<Vec<u8>> {
    let slice = buffer.slice(..);
    let (tx, rx) = std::sync::mpsc::channel();
    slice.map_async(wgpu::MapMode::Read, move |r| {
        let _ = tx.send(r);
    });
    gpu.device.poll(wgpu::PollType::wait_indefinitely()).map_err(|e| Error::Gpu(format!("poll: {e}")))?;
    rx.recv().map_err(|e| Error::Gpu(format!("map: {e}")))?.map_err(|e| Error::Gpu(format!("map: {e}")))?;
    let bytes = slice.get_mapped_range().map_err(|e| Error::Gpu(format!("map: {e}")))?.to_vec();
    buffer.unmap();
    Ok(bytes)
}
