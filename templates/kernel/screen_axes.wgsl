// Simple SSAO's screen-space axes (as the 2017 SSAO talk shows it): the pixel picks one of 9 axes from a 3x3
// pattern (axis_at(i): xy = direction, z = minimum length), expands it to 4 directions (0, 90, 180,
// 270 degrees) and takes AXIS_STEPS uniform taps along each half-axis, out to the radius
// projected at the pixel's depth.
fn gather(px: vec2<i32>, size: vec2<i32>, p: vec3<f32>, n: vec3<f32>) -> Gathered {
    let axis = axis_at(u32(px.y % 3) * 3u + u32(px.x % 3));
    let rot = noise_rotation(px);
    let sizef = vec2<f32>(size);
    let radius_px = params.radius * pixels_per_unit(p, sizef);
    let centre = vec2<f32>(px) + 0.5;
    var dir = rotate2(axis.xy, rot);
    var sum = nothing_gathered();
    for (var side = 0u; side < 4u; side++) {
        for (var step = 0u; step < AXIS_STEPS; step++) {
            let along = mix(axis.z, 1.0, f32(step + 1u) / f32(AXIS_STEPS));
            let at = centre + dir * (along * radius_px);
            let k = tangent_plane_point(at, sizef, p, n);
            sum = add_gathered(sum, tap(at, size, p, n, k));
        }
        dir = vec2<f32>(-dir.y, dir.x);
    }
    return scale_gathered(sum, 1.0 / f32(4u * AXIS_STEPS));
}
