// No luminance modulation: the light factor is the visibility.
fn light_factor(visibility: vec3<f32>, color: vec3<f32>) -> vec3<f32> {
    return visibility;
}
