// The blur of the 2017 SSAO talk: each pixel becomes the mean of the 4x4 block around it (offsets -2..1), the size
// of the noise tile. Sky pixels stay unoccluded and sky taps are left out of the mean.
@fragment
fn blur(@builtin(position) frag_coord: vec4<f32>) -> @location(0) AoTexel {
    let px = pixel_of(frag_coord);
    let size = gbuffer_size();
    if is_sky(load_depth(px)) {
        return pack_ao(nothing_gathered());
    }
    var sum = nothing_gathered();
    var count = 0.0;
    for (var y = -2; y < 2; y++) {
        for (var x = -2; x < 2; x++) {
            let t = px + vec2<i32>(x, y);
            if in_image(t, size) && !is_sky(load_depth(t)) {
                sum = add_gathered(sum, load_ao(t));
                count += 1.0;
            }
        }
    }
    // count >= 1: the centre itself is in the image and not sky.
    return pack_ao(scale_gathered(sum, 1.0 / count));
}
