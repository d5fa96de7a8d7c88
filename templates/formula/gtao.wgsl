// GTAO's visibility integral (Jimenez et al. 2016; XeGTAO's formulation and tuned defaults):
// per slice, the cosine-weighted arc between the horizons h0 <= n <= h1 about the normal's
// angle n in the slice plane, weighted by the projected normal's length.

// The normal seen in one slice: its angle n from the view vector, the tangent-plane horizons
// (the lowest a horizon can be), the projected length, and each side's arc up to the tangent
// plane in closed form (low_arc0 on the side of horizon_cos0).
struct SliceFrame {
    n: aofloat,
    cos_n: aofloat,
    sin_n: aofloat,
    projected_length: aofloat,
    low_cos0: aofloat,
    low_cos1: aofloat,
    low_arc0: aofloat,
    low_arc1: aofloat,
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
    // The tangent plane's horizons cos(n +- pi/2) are -+sin(n), and each side's arc up to them
    // is arc_integral(n +- pi/2) = (cos_n + (2n +- pi) sin(n) + cos(n)) / 4: one sine and one
    // cosine per slice instead of two cosines, two arc cosines and two more cosines for the
    // unoccluded normalisation (3% to 9% of the AO pass on lavapipe, by preset). cos(n) is not cos_n: acos is approximate on some drivers (Mesa 22.3's by up to
    // 1.6e-4, its sin and cos by 7e-8), so every term is a function of the same n, as in
    // arc_integral: an arc ending a rounding step above the tangent plane then matches the
    // closed form (the arc is stationary there) and open planes stay open. With cos_n or a
    // sin(n) from cos_n instead, open planes read up to 4.5e-5 (tests/hard_cases.rs).
    let sin_n = sin(n);
    let cos_of_n = cos(n);
    return SliceFrame(
        aofloat(n), aofloat(cos_n), aofloat(sin_n),
        // XeGTAO nudges the length toward 1 against over-darkening on steep slopes.
        aofloat(mix(len, 1.0, 0.05)),
        aofloat(-sin_n), aofloat(sin_n),
        aofloat((cos_n + (2.0 * n + PI) * sin_n + cos_of_n) * 0.25),
        aofloat((cos_n + (2.0 * n - PI) * sin_n + cos_of_n) * 0.25),
    );
}

fn arc_integral(h: aofloat, f: SliceFrame) -> aofloat {
    return (f.cos_n + aofloat(2.0) * h * f.sin_n - cos(aofloat(2.0) * h - f.n)) * aofloat(0.25);
}

// One side's arc: up to its horizon, or, where no sample rose above the tangent plane (the
// horizon still at its starting value: the walk's max never lowers it), the closed form that
// the unoccluded normalisation sums too, so that an open plane's visibility is exactly 1.
fn side_visibility(horizon_cos: aofloat, low_cos: aofloat, low_arc: aofloat, side: aofloat, f: SliceFrame) -> aofloat {
    // acos of a value a rounding step outside [-1, 1] is NaN.
    let h = side * acos(clamp(horizon_cos, aofloat(-1.0), aofloat(1.0)));
    return select(arc_integral(h, f), low_arc, horizon_cos <= low_cos);
}

fn slice_visibility(f: SliceFrame, horizon_cos0: aofloat, horizon_cos1: aofloat) -> aofloat {
    return f.projected_length * (side_visibility(horizon_cos0, f.low_cos0, f.low_arc0, aofloat(1.0), f)
        + side_visibility(horizon_cos1, f.low_cos1, f.low_arc1, aofloat(-1.0), f));
}

// What the slice sees with no occluder: both sides open down to the tangent plane.
fn slice_unoccluded(f: SliceFrame) -> aofloat {
    return f.projected_length * (f.low_arc0 + f.low_arc1);
}

// XeGTAO's final shaping: visibility^final_value_power, never below 0.03. `v` arrives
// normalised by what the same slices see with no occluder (kernel/horizon.wgsl): a few slices'
// estimate of an open surface scatters around 1, and clamping the part above 1 turned flat
// ground gray (mean occlusion 0.01-0.014 on the flat hard cases, up to 0.06).
fn final_visibility(v: aofloat) -> aofloat {
    let shaped = pow(clamp(v, aofloat(0.0), aofloat(1.0)), aofloat(params.final_value_power));
    return max(aofloat(0.03), shaped);
}
