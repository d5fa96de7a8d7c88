// The surface a horizon or bitmask sample meets (prefilter: Off): its texel's plane rebuilt from
// the G-buffer, the depth's texel centre and the normal. xyz = where the slice ray through a
// (RAY_NEAR_DEPTH) and b (RAY_FAR_DEPTH) meets it, w = 1; w = 0 for sky or where the texel says
// nothing about that ray (surface_on_ray). `ray` passes through the pixel-space point `pixel`, in
// texel t or, off screen, past the edge beside it (sample_texel).
fn slice_surface(t: vec2<i32>, pixel: vec2<f32>, ray: ViewRay, size: vec2<i32>) -> vec4<f32> {
    let d = load_depth(t);
    let texel_centre = view_position(vec2<f32>(t) + 0.5, d, vec2<f32>(size));
    let n = load_normal(t);
    // Sky: w = 0 (a select, as in slice_hit; the sky's centre may be infinite).
    return select(surface_on_ray(ray.a, ray.b, texel_centre, n), vec4<f32>(0.0), is_sky(d));
}
