// No color bleeding: taps gather no light.
fn bleed_term(p: vec3<f32>, n: vec3<f32>, s: vec3<f32>, t: vec2<i32>) -> vec3<f32> {
    return vec3<f32>(0.0);
}
