// The bent normal of one slice: the cosine-weighted mean direction of the visible arc between
// the horizons, in closed form (XeGTAO, XeGTAO.hlsli, after Jimenez et al. 2016), weighted by
// the projected normal's length like the visibility. t0 runs along the slice direction and t1
// toward the viewer. XeGTAO turns (t0, t1) into view space by the rotation from -z to the view
// vector; the slice plane's own axes (the view vector and ortho_dir) are exact for every pixel.
fn slice_bent_normal(f: SliceFrame, horizon_cos0: aofloat, horizon_cos1: aofloat, ortho_dir: vec3<f32>, view_vec: vec3<f32>) -> vec3<f32> {
    let h0 = -acos(clamp(ao_f32(horizon_cos1), -1.0, 1.0));
    let h1 = acos(clamp(ao_f32(horizon_cos0), -1.0, 1.0));
    let n = ao_f32(f.n);
    let t0 = (6.0 * sin(h0 - n) - sin(3.0 * h0 - n) + 6.0 * sin(h1 - n) - sin(3.0 * h1 - n) + 16.0 * sin(n)
        - 3.0 * (sin(h0 + n) + sin(h1 + n))) / 12.0;
    let t1 = (-cos(3.0 * h0 - n) - cos(3.0 * h1 - n) + 8.0 * cos(n) - 3.0 * (cos(h0 + n) + cos(h1 + n))) / 12.0;
    let along = ortho_dir / max(length(ortho_dir), 1e-20);
    return (along * t0 + view_vec * t1) * ao_f32(f.projected_length);
}
