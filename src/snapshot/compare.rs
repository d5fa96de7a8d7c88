//! One image against its golden: the differences a tolerance limits, and the heat map shown in
//! the report.

use serde::{Deserialize, Serialize};

use super::suite::Tolerance;
use crate::image_io::linear_to_srgb;

/// What differs between a render and its golden (values: occlusion, or rgba channels).
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct Metrics {
    pub max_abs: f32,
    pub mean_abs: f32,
    /// The share of values over the tolerance's `over.threshold` (0 without one).
    pub over_fraction: f32,
    /// Mean FLIP error of the two 8-bit pictures (NVIDIA's ꟻLIP, Andersson et al. 2020).
    pub flip_mean: f32,
    /// Values where exactly one side is NaN or infinite.
    pub nonfinite: usize,
}

impl Metrics {
    /// `actual` against `golden` (same length), `channels` per pixel, `w` x `h`.
    pub fn of(actual: &[f32], golden: &[f32], channels: usize, (w, h): (u32, u32), t: &Tolerance) -> Metrics {
        let d = crate::metrics::diff(actual, golden);
        let threshold = t.over.map_or(f32::INFINITY, |o| o.threshold);
        let over = actual.iter().zip(golden).filter(|(a, b)| !((*a - *b).abs() <= threshold)).count();
        Metrics {
            max_abs: d.max_abs,
            mean_abs: d.mean_abs,
            over_fraction: if t.over.is_some() { over as f32 / actual.len().max(1) as f32 } else { 0.0 },
            flip_mean: flip_mean(actual, golden, channels, w, h),
            nonfinite: d.nonfinite_mismatch,
        }
    }

    /// The limits of `t` this breaks, in words; empty when it holds.
    pub fn breaks(&self, t: &Tolerance) -> Vec<String> {
        let mut out = Vec::new();
        if self.nonfinite > 0 {
            out.push(format!("{} non-finite mismatches", self.nonfinite));
        }
        if !(self.max_abs <= t.max_abs) {
            out.push(format!("max |diff| {:.3e} > {:.3e}", self.max_abs, t.max_abs));
        }
        if !(self.mean_abs <= t.mean_abs) {
            out.push(format!("mean |diff| {:.3e} > {:.3e}", self.mean_abs, t.mean_abs));
        }
        if let Some(o) = t.over.filter(|o| !(self.over_fraction <= o.fraction)) {
            out.push(format!(
                "{:.2}% of values over {:.3e} > {:.2}%",
                self.over_fraction * 100.0,
                o.threshold,
                o.fraction * 100.0
            ));
        }
        if let Some(f) = t.flip_mean.filter(|f| !(self.flip_mean <= *f)) {
            out.push(format!("FLIP mean {:.4} > {f:.4}", self.flip_mean));
        }
        out
    }
}

/// The picture a value set shows: visibility for one channel (1 - occlusion), sRGB color for
/// four, as 8-bit RGB.
pub fn picture(values: &[f32], channels: usize) -> Vec<u8> {
    let byte = |v: f32| (v.clamp(0.0, 1.0) * 255.0 + 0.5) as u8;
    match channels {
        1 => values.iter().flat_map(|&o| [byte(1.0 - o); 3]).collect(),
        _ => values.chunks(channels).flat_map(|c| [0, 1, 2].map(|k| byte(linear_to_srgb(c[k])))).collect(),
    }
}

fn flip_mean(actual: &[f32], golden: &[f32], channels: usize, w: u32, h: u32) -> f32 {
    let reference = nv_flip::FlipImageRgb8::with_data(w, h, &picture(golden, channels));
    let test = nv_flip::FlipImageRgb8::with_data(w, h, &picture(actual, channels));
    let error = nv_flip::flip(reference, test, nv_flip::DEFAULT_PIXELS_PER_DEGREE);
    nv_flip::FlipPool::from_image(&error).mean()
}

/// A heat map of the largest channel difference per pixel, x16 and clamped, as gray values.
pub fn heat_map(actual: &[f32], golden: &[f32], channels: usize) -> Vec<f32> {
    actual
        .chunks(channels)
        .zip(golden.chunks(channels))
        .map(|(a, b)| (a.iter().zip(b).map(|(x, y)| (x - y).abs()).fold(0.0, f32::max) * 16.0).min(1.0))
        .collect()
}
