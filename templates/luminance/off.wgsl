// No luminance modulation: the light factor is the visibility.
fn light_factor(occlusion: f32, color: vec3<f32>) -> f32 {
    return 1.0 - occlusion;
}
