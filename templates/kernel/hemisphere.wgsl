// Normal-oriented hemisphere (the 2017 SSAO talk; Chapman, LearnOpenGL): kernel_point(i) holds KERNEL_TAPS points
// with z >= 0 at lengths lerp(0.1, 1, ((i + 1) / N)^2), placed in a tangent frame about n and
// rotated about n by the noise.
fn gather(px: vec2<i32>, size: vec2<i32>, p: vec3<f32>, n: vec3<f32>) -> Gathered {
    // Duff et al. 2017 orthonormal basis: no normal direction is degenerate.
    let sign = select(-1.0, 1.0, n.z >= 0.0);
    let a = -1.0 / (sign + n.z);
    let b = n.x * n.y * a;
    let t0 = vec3<f32>(1.0 + sign * n.x * n.x * a, sign * b, -sign * n.x);
    let b0 = vec3<f32>(b, sign + n.y * n.y * a, -n.y);
    let rot = noise_rotation(px);
    let t = t0 * rot.x + b0 * rot.y;
    let bt = b0 * rot.x - t0 * rot.y;
    let sizef = vec2<f32>(size);
    var sum = nothing_gathered();
    for (var i = 0u; i < KERNEL_TAPS; i++) {
        let v = kernel_point(i) * params.radius;
        let k = p + t * v.x + bt * v.y + n * v.z;
        let at = project_to_pixel(k, sizef);
        if at.z > 0.0 {
            sum = add_gathered(sum, tap(at.xy, size, p, n, k));
        }
    }
    return scale_gathered(sum, 1.0 / f32(KERNEL_TAPS));
}
