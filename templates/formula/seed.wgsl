// The seed's formula (from the 2017 SSAO talk): max(0, dot(N, V)) * 1 / (1 + d).
fn formula_term(p: vec3<f32>, n: vec3<f32>, k: vec3<f32>, s: vec3<f32>) -> aofloat {
    let diff = s - p;
    let d = length(diff);
    // Tiny radius: a tap on the centre texel gives diff = 0, and normalize(0) is NaN.
    if !(d > 1e-30) {
        return aofloat(0.0);
    }
    // Positions and distances stay f32 (they can be huge); the term itself is in [0, 1].
    return aofloat(max(0.0, dot(n, diff / d)) / (1.0 + d));
}

// The tap's scene point: the texel centre, where its depth was measured (w = 1: always known).
fn scene_point(pixel: vec2<f32>, size: vec2<i32>, k: vec3<f32>, texel_centre: vec3<f32>, t: vec2<i32>) -> vec4<f32> {
    return vec4<f32>(texel_centre, 1.0);
}
