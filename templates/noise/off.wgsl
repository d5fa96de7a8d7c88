// No noise: every pixel uses the kernel as it is (rotation by 0).
fn noise_rotation(px: vec2<i32>) -> vec2<f32> {
    return vec2<f32>(1.0, 0.0);
}

// No noise: every pixel starts its steps at the same offset.
fn slice_noise(px: vec2<i32>) -> SliceNoise {
    return SliceNoise(noise_rotation(px), 0.5);
}
