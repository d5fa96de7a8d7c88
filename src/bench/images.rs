//! The bench's images: visibility and error heat maps, shrunk to the page's pixel budget and
//! inlined as base64 PNG data URIs.

use base64::Engine as _;

use crate::error::{Error, Result};

/// Errors at or above this show as white in the heat maps.
pub const HEAT_MAX: f32 = 0.5;

/// The smallest integer shrink factor that keeps `images` images of `w` x `h` under `budget`
/// pixels in all.
pub fn image_scale(w: u32, h: u32, images: usize, budget: usize) -> u32 {
    let mut f = 1u32;
    while f < w.max(h) && (w.div_ceil(f) as usize) * (h.div_ceil(f) as usize) * images > budget {
        f += 1;
    }
    f
}

/// Box-filters by `f`: each output pixel is the mean of the block's pixels where `mask` holds
/// (None where none does).
fn shrink(values: &[f32], mask: Option<&[bool]>, w: u32, h: u32, f: u32) -> (u32, u32, Vec<Option<f32>>) {
    let (ow, oh) = (w.div_ceil(f), h.div_ceil(f));
    let mut out = Vec::with_capacity((ow * oh) as usize);
    for oy in 0..oh {
        for ox in 0..ow {
            let (mut sum, mut count) = (0.0f64, 0u32);
            for y in oy * f..((oy + 1) * f).min(h) {
                for x in ox * f..((ox + 1) * f).min(w) {
                    let i = (y * w + x) as usize;
                    if mask.is_none_or(|m| m[i]) {
                        let v = values[i];
                        // NaN shows as the worst value, like in the error figures.
                        sum += if v.is_finite() { v as f64 } else { f64::INFINITY };
                        count += 1;
                    }
                }
            }
            out.push((count > 0).then(|| (sum / count as f64) as f32));
        }
    }
    (ow, oh, out)
}

pub(crate) fn png_data_uri(w: u32, h: u32, color: png::ColorType, bytes: &[u8]) -> Result<String> {
    let mut encoded = Vec::new();
    {
        let mut encoder = png::Encoder::new(&mut encoded, w, h);
        encoder.set_color(color);
        encoder.set_depth(png::BitDepth::Eight);
        let mut writer =
            encoder.write_header().map_err(|e| Error::io("report image", std::io::Error::other(e.to_string())))?;
        writer.write_image_data(bytes).map_err(|e| Error::io("report image", std::io::Error::other(e.to_string())))?;
    }
    Ok(format!("data:image/png;base64,{}", base64::engine::general_purpose::STANDARD.encode(&encoded)))
}

fn byte(v: f32) -> u8 {
    (if v.is_finite() { v.clamp(0.0, 1.0) } else { 0.0 } * 255.0 + 0.5) as u8
}

/// Occlusion shown as visibility, 1 - occlusion (white = unoccluded, so sky is white); a
/// non-finite value shows black.
pub fn visibility_png(occlusion: &[f32], w: u32, h: u32, f: u32) -> Result<String> {
    let (ow, oh, v) = shrink(occlusion, None, w, h, f);
    let bytes: Vec<u8> = v.iter().map(|o| byte(1.0 - o.unwrap_or(0.0))).collect();
    png_data_uri(ow, oh, png::ColorType::Grayscale, &bytes)
}

/// |actual - reference| over the mask, black -> red -> yellow -> white at [`HEAT_MAX`]; pixels
/// outside the mask (sky) are slate blue.
pub fn heat_map_png(actual: &[f32], reference: &[f32], mask: &[bool], w: u32, h: u32, f: u32) -> Result<String> {
    let err: Vec<f32> = actual
        .iter()
        .zip(reference)
        .map(|(&a, &r)| if a.is_finite() { (a - r).abs() } else { f32::INFINITY })
        .collect();
    let (ow, oh, v) = shrink(&err, Some(mask), w, h, f);
    let bytes: Vec<u8> = v.iter().flat_map(|e| heat_color(*e)).collect();
    png_data_uri(ow, oh, png::ColorType::Rgb, &bytes)
}

pub fn heat_color(e: Option<f32>) -> [u8; 3] {
    let Some(e) = e else { return [0x33, 0x44, 0x5c] };
    let t = if e.is_finite() { (e / HEAT_MAX).clamp(0.0, 1.0) } else { 1.0 };
    let c = |x: f32| byte(x.clamp(0.0, 1.0));
    [c(3.0 * t), c(3.0 * t - 1.0), c(3.0 * t - 2.0)]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn image_scale_fits_budget() {
        assert_eq!(image_scale(64, 64, 7, 1 << 20), 1);
        let f = image_scale(512, 512, 217, 8 << 20);
        assert!(512u32.div_ceil(f).pow(2) as usize * 217 <= 8 << 20 && f > 1);
    }

    #[test]
    fn shrink_averages_masked_pixels() {
        let v = [0.0, 1.0, 0.5, 9.0];
        let (w, h, out) = shrink(&v, Some(&[true, true, true, false]), 2, 2, 2);
        assert_eq!((w, h), (1, 1));
        assert!((out[0].unwrap() - 0.5).abs() < 1e-6);
        let (_, _, none) = shrink(&v, Some(&[false; 4]), 2, 2, 2);
        assert_eq!(none, vec![None]);
    }

    #[test]
    fn heat_ramp_ends() {
        assert_eq!(heat_color(Some(0.0)), [0, 0, 0]);
        assert_eq!(heat_color(Some(HEAT_MAX)), [255, 255, 255]);
        assert_eq!(heat_color(Some(f32::NAN)), [255, 255, 255]);
    }
}
