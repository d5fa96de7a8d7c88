// Luminance modulation (Simple SSAO, in the 2017 SSAO talk): highlights are not darkened by AO.
fn light_factor(visibility: vec3<f32>, color: vec3<f32>) -> vec3<f32> {
    let luminance = dot(color, vec3<f32>(0.299, 0.587, 0.114));
    // HDR colors have luminance > 1; the clamp keeps the factor within [visibility, 1].
    return mix(visibility, vec3<f32>(1.0), clamp(luminance * params.luminance_amount, 0.0, 1.0));
}
