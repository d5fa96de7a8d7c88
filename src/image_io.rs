//! Image files: 8-bit PNG for viewing and 32-bit float OpenEXR for comparing (exact values;
//! NaN and Inf stay visible). Every write goes through a temporary file and a rename.

use std::path::Path;

use exr::prelude::*;

use crate::error::{Error, Result};

fn tmp_path(path: &Path) -> std::path::PathBuf {
    let mut name = path.file_name().unwrap_or_default().to_os_string();
    name.push(format!(".tmp{}", std::process::id()));
    path.with_file_name(name)
}

fn finish(path: &Path, tmp: &Path, result: std::result::Result<(), String>) -> Result<()> {
    let result = result.and_then(|()| std::fs::rename(tmp, path).map_err(|e| e.to_string()));
    result.map_err(|message| {
        let _ = std::fs::remove_file(tmp);
        Error::io(path, std::io::Error::other(message))
    })
}

/// sRGB encoding of a linear value, clamped to [0, 1]; NaN shows as 0.
pub fn linear_to_srgb(v: f32) -> f32 {
    let v = if v.is_finite() { v.clamp(0.0, 1.0) } else { 0.0 };
    if v <= 0.003_130_8 {
        v * 12.92
    } else {
        1.055 * v.powf(1.0 / 2.4) - 0.055
    }
}

fn to_byte(v: f32) -> u8 {
    (if v.is_finite() { v.clamp(0.0, 1.0) } else { 0.0 } * 255.0 + 0.5) as u8
}

fn write_png(path: &Path, width: u32, height: u32, color: png::ColorType, bytes: &[u8]) -> Result<()> {
    let tmp = tmp_path(path);
    let result = (|| -> std::result::Result<(), String> {
        let file = std::fs::File::create(&tmp).map_err(|e| e.to_string())?;
        let mut encoder = png::Encoder::new(std::io::BufWriter::new(file), width, height);
        encoder.set_color(color);
        encoder.set_depth(png::BitDepth::Eight);
        let mut writer = encoder.write_header().map_err(|e| e.to_string())?;
        writer.write_image_data(bytes).map_err(|e| e.to_string())?;
        writer.finish().map_err(|e| e.to_string())
    })();
    finish(path, &tmp, result)
}

/// A [0, 1] value per pixel as 8-bit gray, written as is (AO is not a color).
pub fn write_png_gray(path: &Path, width: u32, height: u32, values: &[f32]) -> Result<()> {
    let bytes: Vec<u8> = values.iter().map(|&v| to_byte(v)).collect();
    write_png(path, width, height, png::ColorType::Grayscale, &bytes)
}

/// Linear RGB as 8-bit sRGB.
pub fn write_png_srgb(path: &Path, width: u32, height: u32, pixels: &[[f32; 4]]) -> Result<()> {
    let bytes: Vec<u8> = pixels.iter().flat_map(|p| [0, 1, 2].map(|c| to_byte(linear_to_srgb(p[c])))).collect();
    write_png(path, width, height, png::ColorType::Rgb, &bytes)
}

/// RGB already in display range (normals mapped to [0, 1], say) as 8-bit, without sRGB encoding.
pub fn write_png_rgb(path: &Path, width: u32, height: u32, pixels: &[[f32; 4]]) -> Result<()> {
    let bytes: Vec<u8> = pixels.iter().flat_map(|p| [0, 1, 2].map(|c| to_byte(p[c]))).collect();
    write_png(path, width, height, png::ColorType::Rgb, &bytes)
}

/// Named 32-bit float channels, in the order given.
pub fn write_exr_channels(path: &Path, width: u32, height: u32, channels: Vec<(&str, Vec<f32>)>) -> Result<()> {
    let tmp = tmp_path(path);
    let list: SmallVec<[AnyChannel<FlatSamples>; 4]> =
        channels.into_iter().map(|(name, values)| AnyChannel::new(name, FlatSamples::F32(values))).collect();
    let layer = Layer::new(
        (width as usize, height as usize),
        LayerAttributes::default(),
        Encoding::SMALL_LOSSLESS,
        AnyChannels::sort(list),
    );
    let result = Image::from_layer(layer).write().to_file(&tmp).map_err(|e| e.to_string());
    finish(path, &tmp, result)
}

/// One 32-bit float channel ("Y").
pub fn write_exr_gray(path: &Path, width: u32, height: u32, values: &[f32]) -> Result<()> {
    write_exr_channels(path, width, height, vec![("Y", values.to_vec())])
}

/// Four 32-bit float channels (R, G, B, A).
pub fn write_exr_rgba(path: &Path, width: u32, height: u32, pixels: &[[f32; 4]]) -> Result<()> {
    let channel = |c: usize| pixels.iter().map(|p| p[c]).collect::<Vec<f32>>();
    write_exr_channels(
        path,
        width,
        height,
        vec![("R", channel(0)), ("G", channel(1)), ("B", channel(2)), ("A", channel(3))],
    )
}

/// Reads the named 32-bit channels of the first layer: (width, height, one Vec per name).
pub fn read_exr_channels(path: &Path, names: &[&str]) -> Result<(u32, u32, Vec<Vec<f32>>)> {
    let image =
        read_first_flat_layer_from_file(path).map_err(|e| Error::io(path, std::io::Error::other(e.to_string())))?;
    let layer = image.layer_data;
    let size = layer.size;
    let mut out = Vec::new();
    for name in names {
        let channel = layer
            .channel_data
            .list
            .iter()
            .find(|c| c.name == Text::from(*name))
            .ok_or_else(|| Error::io(path, std::io::Error::other(format!("no channel {name}"))))?;
        out.push(channel.sample_data.values_as_f32().collect());
    }
    Ok((size.0 as u32, size.1 as u32, out))
}

pub fn read_exr_gray(path: &Path) -> Result<(u32, u32, Vec<f32>)> {
    let (w, h, mut c) = read_exr_channels(path, &["Y"])?;
    Ok((w, h, c.remove(0)))
}

pub fn read_exr_rgba(path: &Path) -> Result<(u32, u32, Vec<[f32; 4]>)> {
    let (w, h, c) = read_exr_channels(path, &["R", "G", "B", "A"])?;
    let pixels = (0..c[0].len()).map(|i| [c[0][i], c[1][i], c[2][i], c[3][i]]).collect();
    Ok((w, h, pixels))
}
