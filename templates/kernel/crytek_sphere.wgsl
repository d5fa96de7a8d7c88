// Crytek's sphere kernel (the 2017 SSAO talk): kernel_point(i) holds the seed's 8 vectors normalize(c_i) at
// lengths (i + 1) / 8, scaled here by the radius, rotated about the view axis by the noise.
fn gather(px: vec2<i32>, size: vec2<i32>, p: vec3<f32>, n: vec3<f32>) -> Gathered {
    let rot = noise_rotation(px);
    let sizef = vec2<f32>(size);
    var sum = nothing_gathered();
    for (var i = 0u; i < KERNEL_TAPS; i++) {
        let v = kernel_point(i) * params.radius;
        let k = p + vec3<f32>(rotate2(v.xy, rot), v.z);
        let at = project_to_pixel(k, sizef);
        if at.z > 0.0 {
            sum = add_gathered(sum, tap(at.xy, size, p, n, k));
        }
    }
    return scale_gathered(sum, 1.0 / f32(KERNEL_TAPS));
}
