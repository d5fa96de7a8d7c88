// Simple SSAO's blur (as the 2017 SSAO talk shows it): the centre plus 3 taps up, down, left and right, weights
// 4, 3, 2, 1 by distance. A tap counts only when its normal and its view depth are close to
// the centre's (blur_normal_threshold, blur_depth_threshold relative to the centre's depth).
@fragment
fn blur(@builtin(position) frag_coord: vec4<f32>) -> @location(0) AoTexel {
    let px = pixel_of(frag_coord);
    let size = gbuffer_size();
    let sizef = vec2<f32>(size);
    let depth = load_depth(px);
    if is_sky(depth) {
        return sky_texel();
    }
    let z = view_position(vec2<f32>(px) + 0.5, depth, sizef).z;
    let n = load_normal(px);
    var sum = scale_gathered(load_ao(px), 4.0);
    var weight = 4.0;
    var dir = vec2<i32>(1, 0);
    for (var side = 0; side < 4; side++) {
        for (var dist = 1; dist <= 3; dist++) {
            let t = px + dir * dist;
            if in_image(t, size) {
                let tap_depth = load_depth(t);
                let tap_z = view_position(vec2<f32>(t) + 0.5, tap_depth, sizef).z;
                let close_depth = abs(tap_z - z) <= params.blur_depth_threshold * abs(z);
                let close_normal = 1.0 - dot(load_normal(t), n) <= params.blur_normal_threshold;
                if !is_sky(tap_depth) && close_depth && close_normal {
                    let w = f32(4 - dist);
                    sum = add_gathered(sum, scale_gathered(load_ao(t), w));
                    weight += w;
                }
            }
        }
        dir = vec2<i32>(-dir.y, dir.x);
    }
    // z is the view z the AO pass stored for this texel (the same expression): no reload.
    return pack_ao(scale_gathered(sum, 1.0 / weight), z);
}
