//! Image error metrics, over f32 images of the same size.

use serde::Serialize;

#[derive(Debug, Clone, Copy, Default, Serialize, PartialEq)]
pub struct Diff {
    pub max_abs: f32,
    pub mean_abs: f32,
    pub rmse: f32,
    /// Pixels (or channels) where either side is NaN/Inf while the other is not, or where
    /// both are non-finite but differ.
    pub nonfinite_mismatch: usize,
    pub count: usize,
}

/// Per-value differences between two images (a NaN on both sides counts as equal).
pub fn diff(a: &[f32], b: &[f32]) -> Diff {
    assert_eq!(a.len(), b.len(), "images of different sizes");
    let mut d = Diff { count: a.len(), ..Default::default() };
    let mut sum = 0.0f64;
    let mut sum2 = 0.0f64;
    for (&x, &y) in a.iter().zip(b) {
        if !(x.is_finite() && y.is_finite()) {
            let same = (x.is_nan() && y.is_nan()) || x == y;
            if !same {
                d.nonfinite_mismatch += 1;
            }
            continue;
        }
        let e = (x - y).abs();
        d.max_abs = d.max_abs.max(e);
        sum += e as f64;
        sum2 += (e as f64) * (e as f64);
    }
    if d.count > 0 {
        d.mean_abs = (sum / d.count as f64) as f32;
        d.rmse = (sum2 / d.count as f64).sqrt() as f32;
    }
    d
}

pub fn diff_rgba(a: &[[f32; 4]], b: &[[f32; 4]]) -> Diff {
    diff(bytemuck::cast_slice(a), bytemuck::cast_slice(b))
}
