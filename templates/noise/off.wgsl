// No noise: every pixel uses the kernel as it is (rotation by 0).
fn noise_rotation(px: vec2<i32>) -> vec2<f32> {
    return vec2<f32>(1.0, 0.0);
}
