// Mendez, "A Simple and Practical Approach to SSAO" (gamedev.net r2753):
// max(0, dot(N, V) - bias) * 1 / (1 + d * scale) * intensity.
fn formula_term(p: vec3<f32>, n: vec3<f32>, k: vec3<f32>, s: vec3<f32>) -> aofloat {
    let diff = s - p;
    let d = length(diff);
    // Tiny radius: a tap on the centre texel gives diff = 0, and normalize(0) is NaN.
    if !(d > 1e-30) {
        return aofloat(0.0);
    }
    // Positions and distances stay f32 (they can be huge); the term itself is in [0, intensity].
    let facing = max(0.0, dot(n, diff / d) - params.bias);
    return aofloat(facing / (1.0 + d * params.distance_scale) * params.intensity);
}

// The tap's scene point: the texel centre, where its depth was measured (w = 1: always known).
fn scene_point(pixel: vec2<f32>, size: vec2<i32>, k: vec3<f32>, texel_centre: vec3<f32>, t: vec2<i32>) -> vec4<f32> {
    return vec4<f32>(texel_centre, 1.0);
}
