// blur/box4x4.wgsl's 4x4 mean in two passes, for the AO texels whose blurred value is occlusion
// alone (Ao::blur_by_rows): blur_rows sums each texel's row of 4 (offsets -2..1), blur sums 4 of
// those sums down the column and divides by the geometry count. 8 loads a pixel and the centre's
// instead of 16 and the centre's: on lavapipe (gtao-low, terrain at 256x256, both blurs in one
// run) 0.57 + 0.71 ms against 1.82. The sums are those of the 2D loop, added in another order.

@group(0) @binding(9) var ao_rows_tex: texture_2d<f32>;

// r = the occlusion summed over the row's geometry taps in the image, g = how many there are.
@fragment
fn blur_rows(@builtin(position) frag_coord: vec4<f32>) -> @location(0) vec2<f32> {
    let px = pixel_of(frag_coord);
    let size = gbuffer_size();
    var occlusion = aofloat(0.0);
    var count = 0.0;
    for (var x = -2; x < 2; x++) {
        // Off the image: the edge texel, weighted zero (a weight, not a branch: see box4x4.wgsl).
        let t = px + vec2<i32>(x, 0);
        let inside = select(0.0, 1.0, in_image(t, size));
        let tap = load_ao_tap(clamp(t, vec2<i32>(0), size - 1));
        occlusion += tap.ao.occlusion * aofloat(inside);
        count += tap.weight * inside;
    }
    return vec2<f32>(ao_f32(occlusion), count);
}

@fragment
fn blur(@builtin(position) frag_coord: vec4<f32>) -> @location(0) AoTexel {
    let px = pixel_of(frag_coord);
    let size = gbuffer_size();
    // The centre's own AO texel says whether it is sky, and holds the view z it keeps.
    if load_ao_tap(px).weight == 0.0 {
        return sky_texel();
    }
    var occlusion = aofloat(0.0);
    var count = 0.0;
    for (var y = -2; y < 2; y++) {
        let t = px + vec2<i32>(0, y);
        let inside = select(0.0, 1.0, in_image(t, size));
        let row = textureLoad(ao_rows_tex, clamp(t, vec2<i32>(0), size - 1), 0);
        occlusion += aofloat(row.r * inside);
        count += row.g * inside;
    }
    // count >= 1: the centre itself is in the image and not sky.
    let mean = Gathered(occlusion * aofloat(1.0 / count), vec3<f32>(0.0), vec3<f32>(0.0));
    return pack_ao(mean, texel_view_z(px));
}
