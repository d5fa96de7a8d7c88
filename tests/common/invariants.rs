//! What every render must satisfy, whatever the variant, scene or language: finite values, AO a
//! fraction, the final color inside what the composite can produce, and sky left alone.

use std::collections::BTreeMap;

use ssaogen::gpu::Rendered;
use ssaogen::scene::GBuffer;
use ssaogen::variant::{Bleed, KnobId, Variant};

/// The knob value a render used: the scene's override, else the variant's own value.
pub fn knob_value(variant: &Variant, scene_knobs: &BTreeMap<String, f32>, id: KnobId) -> f32 {
    scene_knobs.get(id.info().name).copied().unwrap_or_else(|| variant.knob(id))
}

/// The most bleed one pixel can receive, per channel.
///
/// From templates/bleed/one_bounce.wgsl, one tap adds
/// `tap_color * area_ratio * fv * nv / falloff * bleed_strength` with area_ratio clamped to
/// [0, 4], fv and nv = max(0, dot of unit vectors) in [0, 1], falloff = 1 + pow(>= 0) >= 1.
/// So one tap adds at most 4 * bleed_strength * tap_color. The AO pass averages over the taps
/// (taps that add nothing still count in the divisor) and the blurs take weighted means, which
/// cannot exceed the largest term. Taps never read sky texels, so the largest tap color is the
/// largest color of a non-sky pixel: bound_c = 4 * bleed_strength * max over non-sky of color_c.
pub fn bleed_bound(variant: &Variant, scene_knobs: &BTreeMap<String, f32>, g: &GBuffer) -> [f32; 3] {
    if !variant.ao.is_some_and(|ao| ao.bleed == Bleed::OneBounce) {
        return [0.0; 3];
    }
    let strength = knob_value(variant, scene_knobs, KnobId::bleed_strength);
    let mut max = [0.0f32; 3];
    for (i, c) in g.color.iter().enumerate() {
        if !g.is_sky(i) {
            for k in 0..3 {
                max[k] = max[k].max(c[k]);
            }
        }
    }
    max.map(|m| 4.0 * strength * m)
}

/// Failures of one render, at most a few examples per kind plus counts.
pub fn check(case: &str, g: &GBuffer, r: &Rendered, bleed: [f32; 3]) -> Vec<String> {
    let n = g.depth.len();
    assert_eq!((r.width, r.height), (g.width, g.height), "{case}: render size");
    let mut kinds: BTreeMap<&'static str, (usize, String)> = BTreeMap::new();
    let mut fail = |kind: &'static str, detail: String| {
        let e = kinds.entry(kind).or_insert((0, detail));
        e.0 += 1;
    };
    // The raw AO has the AO pass's own size (half the G-buffer's at half resolution).
    let (raw_w, raw_h) = r.ao_raw_size;
    assert_eq!(r.ao_raw.len(), (raw_w * raw_h) as usize, "{case}: raw AO size");
    for (i, &v) in r.ao_raw.iter().enumerate() {
        let at = format!("({}, {}) ao_raw = {v:e}", i as u32 % raw_w, i as u32 / raw_w);
        if !v.is_finite() {
            fail("non-finite AO", at);
        } else if !(0.0..=1.0).contains(&v) {
            fail("AO outside [0, 1]", at);
        }
    }
    let full_raw = r.ao_raw_size == (g.width, g.height);
    for i in 0..n {
        let (x, y) = (i as u32 % g.width, i as u32 / g.width);
        let at = |what: &str, v: f32| format!("({x}, {y}) {what} = {v:e}");
        let v = r.ao[i];
        if !v.is_finite() {
            fail("non-finite AO", at("ao", v));
        } else if !(0.0..=1.0).contains(&v) {
            fail("AO outside [0, 1]", at("ao", v));
        }
        if r.has_bent_normal {
            let b = r.bent_normal[i];
            let len = (b[0] * b[0] + b[1] * b[1] + b[2] * b[2]).sqrt();
            let unit = (len - 1.0).abs() <= 1e-3;
            if !len.is_finite() || (g.is_sky(i) && len != 0.0) || (!g.is_sky(i) && !unit) {
                fail("bent normal neither unit nor (for sky) zero", at("|bent normal|", len));
            }
        }
        let color = g.color[i];
        let out = r.final_color[i];
        if r.visibility_output {
            // The light factor: at least the visibility (luminance and multi-bounce only raise
            // it), at most 1; 1 for sky.
            let open = 1.0 - r.ao[i];
            let channels = if out[3] == 0.0 { 1 } else { 3 };
            for k in 0..channels {
                let v = out[k];
                if !v.is_finite() || v < open - 1e-6 || v > 1.0 + 1e-6 {
                    fail("visibility output outside [1 - ao, 1]", at(&format!("visibility[{k}] (1 - ao {open:e})"), v));
                }
            }
            if g.is_sky(i) && out[0] != 1.0 {
                fail("sky pixel's visibility != 1", at("visibility", out[0]));
            }
        }
        for k in 0..3 {
            let b = r.bleed[i][k];
            if !b.is_finite() || b < 0.0 || b > bleed[k] * (1.0 + 1e-5) + 1e-6 {
                fail("bleed outside [0, bound]", at(&format!("bleed[{k}] (bound {:e})", bleed[k]), b));
            }
            if r.visibility_output {
                continue;
            }
            let v = out[k];
            let hi = color[k] + bleed[k];
            if !v.is_finite() {
                fail("non-finite final color", at(&format!("final[{k}]"), v));
            } else if v < 0.0 || v > hi * (1.0 + 1e-5) + 1e-6 {
                fail("final color outside [0, color + bleed bound]", at(&format!("final[{k}] (max {hi:e})"), v));
            }
        }
        if !r.visibility_output && out[3] != color[3] {
            fail("final alpha != input alpha", at("final[3]", out[3]));
        }
        if g.is_sky(i) {
            let raw = if full_raw { r.ao_raw[i] } else { 0.0 };
            if raw != 0.0 || r.ao[i] != 0.0 {
                fail("sky pixel occluded", at("ao_raw, ao", raw.max(r.ao[i])));
            }
            if !r.visibility_output && out != color {
                fail("sky pixel's final color != input color", format!("({x}, {y}) {out:?} vs {color:?}"));
            }
        }
    }
    kinds.into_iter().map(|(kind, (count, first))| format!("{case}: {kind}: {count} values, first {first}")).collect()
}
