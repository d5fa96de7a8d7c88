// LearnOpenGL / Chapman: the tap occludes when the scene surface there lies in front of the
// kernel point by more than the bias (view z grows toward the camera), weighted by the range
// check smoothstep(0, 1, radius / |p.z - s.z|).
fn formula_term(p: vec3<f32>, n: vec3<f32>, k: vec3<f32>, s: vec3<f32>) -> aofloat {
    let occluded = select(0.0, 1.0, s.z >= k.z + params.bias);
    let dz = abs(p.z - s.z);
    // dz <= radius is fully in range; testing first keeps radius / 0 out.
    let in_range = select(smoothstep(0.0, 1.0, params.radius / dz), 1.0, dz <= params.radius);
    return aofloat(occluded * in_range);
}

// The tap's scene point: where the kernel point's own view ray meets the tap texel's surface.
// Grazing angles: the texel centre can sit half a pixel off that ray, and on a floor seen
// edge-on half a pixel is a large depth step that reads as false occlusion.
fn scene_point(pixel: vec2<f32>, size: vec2<i32>, texel_centre: vec3<f32>, t: vec2<i32>) -> vec3<f32> {
    return surface_at(pixel, vec2<f32>(size), texel_centre, load_normal(t));
}
