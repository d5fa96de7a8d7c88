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

/// Error of an image against a reference over a mask, for values in [0, 1].
#[derive(Debug, Clone, Copy, Default, Serialize, PartialEq)]
pub struct ErrorStats {
    pub rmse: f64,
    /// Mean absolute error.
    pub mae: f64,
    /// Mean signed error, actual - reference (over finite pixels): < 0 means too little
    /// occlusion on average.
    pub bias: f64,
    pub max: f64,
    /// 10 log10(peak^2 / MSE) with peak 1.0; infinite (null in JSON) for an exact match.
    pub psnr_db: f64,
    /// Pixels compared (the mask's true entries).
    pub pixels: usize,
    /// Compared pixels whose value was NaN or infinite; each counts as an error of 1.0.
    pub nonfinite: usize,
}

/// PSNR in dB of a mean squared error for the given peak value.
pub fn psnr(mse: f64, peak: f64) -> f64 {
    10.0 * (peak * peak / mse).log10()
}

/// Nearest-neighbour upscale of a `from` sized image to `to` (for comparing a half-resolution
/// AO pass's raw output with a full-resolution reference).
pub fn upscale_nearest(image: &[f32], from: (u32, u32), to: (u32, u32)) -> Vec<f32> {
    if from == to {
        return image.to_vec();
    }
    let mut out = Vec::with_capacity((to.0 * to.1) as usize);
    for y in 0..to.1 {
        let sy = (y as u64 * from.1 as u64 / to.1 as u64) as u32;
        for x in 0..to.0 {
            let sx = (x as u64 * from.0 as u64 / to.0 as u64) as u32;
            out.push(image[(sy * from.0 + sx) as usize]);
        }
    }
    out
}

/// RMSE, MAE, max and PSNR (peak 1.0) of `actual` against `reference` where `mask` is true.
/// A non-finite value is the worst a [0, 1] quantity can be off by, 1.0, so a NaN can only
/// make a result look worse. An empty mask gives all zeros and `pixels == 0`.
pub fn masked_error(actual: &[f32], reference: &[f32], mask: &[bool]) -> ErrorStats {
    assert!(actual.len() == reference.len() && actual.len() == mask.len(), "images of different sizes");
    let mut s = ErrorStats::default();
    let (mut sum, mut sum2, mut signed) = (0.0f64, 0.0f64, 0.0f64);
    for ((&a, &r), &m) in actual.iter().zip(reference).zip(mask) {
        if !m {
            continue;
        }
        s.pixels += 1;
        let e = if a.is_finite() && r.is_finite() {
            signed += a as f64 - r as f64;
            (a as f64 - r as f64).abs()
        } else {
            s.nonfinite += 1;
            1.0
        };
        s.max = s.max.max(e);
        sum += e;
        sum2 += e * e;
    }
    if s.pixels > 0 {
        let mse = sum2 / s.pixels as f64;
        s.mae = sum / s.pixels as f64;
        let finite = s.pixels - s.nonfinite;
        s.bias = if finite > 0 { signed / finite as f64 } else { 0.0 };
        s.rmse = mse.sqrt();
        s.psnr_db = psnr(mse, 1.0);
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn masked_error_ignores_unmasked_pixels() {
        let actual = [0.5, 0.0, 1.0, 9.0];
        let reference = [0.0, 0.0, 0.5, 0.0];
        let mask = [true, true, true, false];
        let s = masked_error(&actual, &reference, &mask);
        assert_eq!(s.pixels, 3);
        assert!((s.mae - 1.0 / 3.0).abs() < 1e-12);
        assert!((s.rmse - (0.5f64 / 3.0).sqrt()).abs() < 1e-12);
        assert_eq!(s.max, 0.5);
        assert!((s.bias - 1.0 / 3.0).abs() < 1e-12);
        assert!((s.psnr_db - 10.0 * (3.0f64 / 0.5).log10()).abs() < 1e-12);
    }

    #[test]
    fn masked_error_counts_nan_as_worst() {
        let s = masked_error(&[f32::NAN, 0.0], &[0.0, 0.0], &[true, true]);
        assert_eq!((s.nonfinite, s.max), (1, 1.0));
        assert!((s.rmse - 0.5f64.sqrt()).abs() < 1e-12);
        let exact = masked_error(&[0.25], &[0.25], &[true]);
        assert_eq!(exact.rmse, 0.0);
        assert!(exact.psnr_db.is_infinite());
    }
}

/// Angles between unit vectors and their references over a mask, in degrees.
#[derive(Debug, Clone, Copy, Default, Serialize, PartialEq)]
pub struct AngleStats {
    pub mean_degrees: f64,
    /// The 95th percentile (nearest rank).
    pub p95_degrees: f64,
    pub pixels: usize,
    /// Compared pixels where either vector was zero or not finite; each counts as 180 degrees.
    pub undefined: usize,
}

/// The angle between `actual` and `reference` (each normalised here) where `mask` is true.
pub fn masked_angle_error(actual: &[[f32; 3]], reference: &[[f32; 3]], mask: &[bool]) -> AngleStats {
    assert!(actual.len() == reference.len() && actual.len() == mask.len(), "images of different sizes");
    let mut angles = Vec::new();
    let mut undefined = 0;
    for ((a, r), &m) in actual.iter().zip(reference).zip(mask) {
        if !m {
            continue;
        }
        let (a, r) = (glam::DVec3::from(a.map(f64::from)), glam::DVec3::from(r.map(f64::from)));
        match (a.try_normalize(), r.try_normalize()) {
            (Some(a), Some(r)) => angles.push(a.dot(r).clamp(-1.0, 1.0).acos().to_degrees()),
            _ => {
                undefined += 1;
                angles.push(180.0);
            }
        }
    }
    if angles.is_empty() {
        return AngleStats::default();
    }
    let mean_degrees = angles.iter().sum::<f64>() / angles.len() as f64;
    angles.sort_by(f64::total_cmp);
    let rank = ((0.95 * angles.len() as f64).ceil() as usize).clamp(1, angles.len());
    AngleStats { mean_degrees, p95_degrees: angles[rank - 1], pixels: angles.len(), undefined }
}
