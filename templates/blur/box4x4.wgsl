// The blur of the 2017 SSAO talk: each pixel becomes the mean of the 4x4 block around it (offsets -2..1), the size
// of the noise tile. Sky pixels stay unoccluded and sky taps are left out of the mean: a tap's
// weight comes from load_ao_tap (for the bleed and bent-normal texels, which use this one-pass
// blur, from the depth: texel/sky_by_depth.wgsl). Variants whose blurred texel is occlusion alone
// run the same mean in two passes (blur/box4x4_rows.wgsl), weighted by their texels' sky flag.
@fragment
fn blur(@builtin(position) frag_coord: vec4<f32>) -> @location(0) AoTexel {
    let px = pixel_of(frag_coord);
    let size = gbuffer_size();
    // The centre's own AO texel says whether it is sky: no depth load.
    if load_ao_tap(px).weight == 0.0 {
        return sky_texel();
    }
    var sum = nothing_gathered();
    var count = 0.0;
    for (var y = -2; y < 2; y++) {
        for (var x = -2; x < 2; x++) {
            let tap = image_tap(px + vec2<i32>(x, y), size);
            sum = add_gathered(sum, tap.ao);
            count += tap.weight;
        }
    }
    // count >= 1: the centre itself is in the image and not sky.
    return pack_ao(scale_gathered(sum, 1.0 / count), texel_view_z(px));
}
