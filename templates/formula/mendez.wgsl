// Mendez, "A Simple and Practical Approach to SSAO" (gamedev.net r2753):
// max(0, dot(N, V) - bias) * 1 / (1 + d * scale) * intensity.
fn formula_term(p: vec3<f32>, n: vec3<f32>, k: vec3<f32>, s: vec3<f32>) -> f32 {
    let diff = s - p;
    let d = length(diff);
    // Tiny radius: a tap on the centre texel gives diff = 0, and normalize(0) is NaN.
    if !(d > 1e-30) {
        return 0.0;
    }
    let facing = max(0.0, dot(n, diff / d) - params.bias);
    return facing / (1.0 + d * params.distance_scale) * params.intensity;
}

// The tap's scene point: the texel centre, where its depth was measured.
fn scene_point(pixel: vec2<f32>, size: vec2<i32>, texel_centre: vec3<f32>, t: vec2<i32>) -> vec3<f32> {
    return texel_centre;
}
