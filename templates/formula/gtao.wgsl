// GTAO's visibility integral (Jimenez et al. 2016; XeGTAO's formulation and tuned defaults):
// per slice, the cosine-weighted arc between the horizons h0 <= n <= h1 about the normal's
// angle n in the slice plane, weighted by the projected normal's length.

const HALF_PI: f32 = 1.5707963267948966;

// The normal seen in one slice: its angle n from the view vector, the tangent-plane horizons
// (the lowest a horizon can be) and the projected length.
struct SliceFrame {
    n: aofloat,
    cos_n: aofloat,
    projected_length: aofloat,
    low_cos0: aofloat,
    low_cos1: aofloat,
}

fn slice_frame(normal: vec3<f32>, view_vec: vec3<f32>, ortho_dir: vec3<f32>) -> SliceFrame {
    let axis_raw = cross(ortho_dir, view_vec);
    let axis_len = length(axis_raw);
    // A slice direction along the view ray (only at absurd fields of view) has no plane:
    // treat the normal as lying in it.
    let axis = select(vec3<f32>(0.0), axis_raw / axis_len, axis_len > 1e-12);
    let projected = normal - axis * dot(normal, axis);
    let len = length(projected);
    // Degenerate normals (along the slice axis): no angle; the length weight then keeps the
    // slice's say small.
    let cos_n = select(1.0, clamp(dot(projected, view_vec) / len, 0.0, 1.0), len > 1e-6);
    let sign_n = select(-1.0, 1.0, dot(ortho_dir, projected) >= 0.0);
    let n = sign_n * acos(cos_n);
    return SliceFrame(
        aofloat(n),
        aofloat(cos_n),
        // XeGTAO nudges the length toward 1 against over-darkening on steep slopes.
        aofloat(mix(len, 1.0, 0.05)),
        aofloat(cos(n + HALF_PI)),
        aofloat(cos(n - HALF_PI)),
    );
}

fn arc_integral(h: aofloat, f: SliceFrame) -> aofloat {
    return (f.cos_n + aofloat(2.0) * h * sin(f.n) - cos(aofloat(2.0) * h - f.n)) * aofloat(0.25);
}

fn slice_visibility(f: SliceFrame, horizon_cos0: aofloat, horizon_cos1: aofloat) -> aofloat {
    // acos of a value a rounding step outside [-1, 1] is NaN.
    let h0 = -acos(clamp(horizon_cos1, aofloat(-1.0), aofloat(1.0)));
    let h1 = acos(clamp(horizon_cos0, aofloat(-1.0), aofloat(1.0)));
    return f.projected_length * (arc_integral(h0, f) + arc_integral(h1, f));
}

// XeGTAO's final shaping: visibility^final_value_power, never below 0.03. `v` arrives
// normalised by what the same slices see with no occluder (kernel/horizon.wgsl): a few slices'
// estimate of an open surface scatters around 1, and clamping the part above 1 turned flat
// ground gray (mean occlusion 0.01-0.014 on the flat hard cases, up to 0.06).
fn final_visibility(v: aofloat) -> aofloat {
    let shaped = pow(clamp(v, aofloat(0.0), aofloat(1.0)), aofloat(params.final_value_power));
    return max(aofloat(0.03), shaped);
}
