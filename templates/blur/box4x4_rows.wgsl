// blur/box4x4.wgsl's 4x4 mean in two passes, for the AO texels whose blurred value is occlusion
// alone (Ao::blur_by_rows): blur_rows sums each texel's row of 4 (offsets -2..1), blur sums 4 of
// those sums down the column and divides by the geometry count. 8 loads a pixel (and the centre's
// where the texel keeps its view z) instead of 16 and the centre's: on lavapipe (gtao-low,
// terrain at 256x256, both blurs in one run) 0.57 + 0.71 ms against 1.82. The sums are those of
// the 2D loop, added in another order.

@group(0) @binding(9) var ao_rows_tex: texture_2d<f32>;

// r = the occlusion summed over the row's geometry taps in the image, g = how many there are,
// negative when the row's own texel (offset 0) is sky: the column pass reads its centre's sky
// flag from its centre row instead of loading the centre's AO texel (count 0 is all sky).
@fragment
fn blur_rows(@builtin(position) frag_coord: vec4<f32>) -> @location(0) vec2<f32> {
    let px = pixel_of(frag_coord);
    let size = gbuffer_size();
    var occlusion = aofloat(0.0);
    var count = 0.0;
    var centre = 0.0;
    for (var x = -2; x < 2; x++) {
        // Off the image: the edge texel, weighted zero (a weight, not a branch: see box4x4.wgsl).
        let t = px + vec2<i32>(x, 0);
        let inside = select(0.0, 1.0, in_image(t, size));
        let tap = load_ao_tap(clamp(t, vec2<i32>(0), size - 1));
        occlusion += tap.ao.occlusion * aofloat(inside);
        count += tap.weight * inside;
        centre = select(centre, tap.weight, x == 0);
    }
    return vec2<f32>(ao_f32(occlusion), select(-count, count, centre > 0.0));
}

// A row sum above or below the centre: occlusion and geometry count, zero off the image.
fn column_tap(px: vec2<i32>, dy: i32, size: vec2<i32>) -> vec2<f32> {
    let t = px + vec2<i32>(0, dy);
    let row = textureLoad(ao_rows_tex, clamp(t, vec2<i32>(0), size - 1), 0);
    return vec2<f32>(row.r, abs(row.g)) * select(0.0, 1.0, in_image(t, size));
}

@fragment
fn blur(@builtin(position) frag_coord: vec4<f32>) -> @location(0) AoTexel {
    let px = pixel_of(frag_coord);
    let size = gbuffer_size();
    let centre = textureLoad(ao_rows_tex, px, 0);
    if !(centre.g > 0.0) {
        return sky_texel();
    }
    let r0 = column_tap(px, -2, size);
    let r1 = column_tap(px, -1, size);
    let r3 = column_tap(px, 1, size);
    // Rows -2..1 in order; count >= 1: the centre itself is in the image and not sky.
    let occlusion = aofloat(r0.x) + aofloat(r1.x) + aofloat(centre.r) + aofloat(r3.x);
    let count = r0.y + r1.y + centre.g + r3.y;
    let mean = Gathered(occlusion * aofloat(1.0 / count), vec3<f32>(0.0), vec3<f32>(0.0));
    return pack_ao(mean, texel_view_z(px));
}
