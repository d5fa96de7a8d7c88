// LearnOpenGL / Chapman: the tap occludes when the scene surface there lies in front of the
// kernel point by more than the bias (view z grows toward the camera), weighted by the range
// check smoothstep(0, 1, radius / |p.z - s.z|).
//
// "In front by more than the bias" is a ramp, not a step: from 0 at the bias to 1 at the bias plus
// 2^-14 of the kernel point's distance. Compilers may fuse and reorder float math (GLSL and SPIR-V
// on Mesa do), so s.z - k.z differs between languages by a few ulps; a step turned a tie to the
// last bit into a whole tap (1/16 of a pixel's AO, spread by the blur) between languages
// (issue 12). 2^-14 is 512 to 1024 f32 ulps there, over 100 times that noise, and 0.3 mm at 5 m
// (1% of the default bias).
fn formula_term(p: vec3<f32>, n: vec3<f32>, k: vec3<f32>, s: vec3<f32>) -> aofloat {
    let ramp = max(abs(k.z) * 0.00006103515625, 1e-30);
    let occluded = clamp((s.z - k.z - params.bias) / ramp, 0.0, 1.0);
    let dz = abs(p.z - s.z);
    // dz <= radius is fully in range; testing first keeps radius / 0 out.
    let in_range = select(smoothstep(0.0, 1.0, params.radius / dz), 1.0, dz <= params.radius);
    return aofloat(occluded * in_range);
}

// The tap's scene point: where the kernel point's own view ray meets the tap texel's surface.
// Grazing angles: the texel centre can sit half a pixel off that ray, and on a floor seen
// edge-on half a pixel is a large depth step that reads as false occlusion.
// w = 0 where the texel's plane does not cross the tap's ray near the texel (see surface_at).
fn scene_point(pixel: vec2<f32>, size: vec2<i32>, k: vec3<f32>, texel_centre: vec3<f32>, t: vec2<i32>) -> vec4<f32> {
    return surface_at(pixel, vec2<f32>(size), k, texel_centre, load_normal(t));
}
