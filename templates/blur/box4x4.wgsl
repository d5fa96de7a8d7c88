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
            // Taps off the image load the edge and count zero: a weight, not a branch, which
            // llvmpipe would run both sides of (the blur 5% to 10% cheaper there). Sky taps add
            // zeros too, so the sum is the one over geometry taps in the image, bit for bit.
            let t = px + vec2<i32>(x, y);
            let inside = select(0.0, 1.0, in_image(t, size));
            let tap = load_ao_tap(clamp(t, vec2<i32>(0), size - 1));
            sum = add_gathered(sum, scale_gathered(tap.ao, inside));
            count += tap.weight * inside;
        }
    }
    // count >= 1: the centre itself is in the image and not sky.
    return pack_ao(scale_gathered(sum, 1.0 / count), texel_view_z(px));
}
