// blur/box4x4.wgsl's 4x4 mean in two passes, for the AO texels whose blurred value is occlusion
// alone (Ao::blur_by_rows): blur_rows sums each texel's row of 4 (offsets -2..1), blur sums 4 of
// those sums down the column and divides by the geometry count: 2.5 + 4 loads a pixel (and the
// centre's where the texel keeps its view z) instead of 16 and the centre's. On lavapipe
// (gtao-low, terrain at 256x256, both blurs in one run) 0.57 + 0.71 ms against 1.82 with a row
// sum per texel; two to a texel took the rows pass from 0.85 to 0.63 ms. The sums are those of
// the 2D loop, added in another order.

@group(0) @binding(9) var ao_rows_tex: texture_2d<f32>;

// Two AO texels to a texel (ao_rows is half as wide): texel i holds the row sums of x = 2i in rg
// and of x = 2i + 1 in ba, from the 5 texels 2i - 2 ..= 2i + 2 (5 loads for two sums, not 8, and
// half the fragments). r (b) = the occlusion summed over the row's geometry taps in the image, g
// (a) = how many there are, negative when the AO texel itself (offset 0) is sky: the column pass
// reads its centre's sky flag from its centre row instead of loading the centre's AO texel
// (count 0 is all sky).
@fragment
fn blur_rows(@builtin(position) frag_coord: vec4<f32>) -> @location(0) vec4<f32> {
    let texel = pixel_of(frag_coord);
    let size = gbuffer_size();
    let even_px = vec2<i32>(2 * texel.x, texel.y);
    let t0 = image_tap(even_px + vec2<i32>(-2, 0), size);
    let t1 = image_tap(even_px + vec2<i32>(-1, 0), size);
    let t2 = image_tap(even_px, size);
    let t3 = image_tap(even_px + vec2<i32>(1, 0), size);
    let t4 = image_tap(even_px + vec2<i32>(2, 0), size);
    // Each sum from offset -2 up, as a loop over one row of 4 adds them.
    let even = vec2<f32>(ao_f32(((t0.ao.occlusion + t1.ao.occlusion) + t2.ao.occlusion) + t3.ao.occlusion),
                         ((t0.weight + t1.weight) + t2.weight) + t3.weight);
    let odd = vec2<f32>(ao_f32(((t1.ao.occlusion + t2.ao.occlusion) + t3.ao.occlusion) + t4.ao.occlusion),
                        ((t1.weight + t2.weight) + t3.weight) + t4.weight);
    return vec4<f32>(even.x, select(-even.y, even.y, t2.weight > 0.0), odd.x, select(-odd.y, odd.y, t3.weight > 0.0));
}

// The row sum of AO texel px: its half of its ao_rows texel (occlusion, signed count).
fn row_sum(px: vec2<i32>) -> vec2<f32> {
    let pair = textureLoad(ao_rows_tex, vec2<i32>(px.x >> 1u, px.y), 0);
    return select(pair.xy, pair.zw, (px.x & 1) == 1);
}

// A row sum above or below the centre: occlusion and geometry count, zero off the image (as
// image_tap weighs an AO texel).
fn column_tap(px: vec2<i32>, dy: i32, size: vec2<i32>) -> vec2<f32> {
    let t = px + vec2<i32>(0, dy);
    let row = row_sum(clamp(t, vec2<i32>(0), size - 1));
    return vec2<f32>(row.x, abs(row.y)) * select(0.0, 1.0, in_image(t, size));
}

@fragment
fn blur(@builtin(position) frag_coord: vec4<f32>) -> @location(0) AoTexel {
    let px = pixel_of(frag_coord);
    let size = gbuffer_size();
    let centre = row_sum(px);
    if !(centre.y > 0.0) {
        return sky_texel();
    }
    let r0 = column_tap(px, -2, size);
    let r1 = column_tap(px, -1, size);
    let r3 = column_tap(px, 1, size);
    // Rows -2..1 in order; count >= 1: the centre itself is in the image and not sky.
    let occlusion = aofloat(r0.x) + aofloat(r1.x) + aofloat(centre.x) + aofloat(r3.x);
    let count = r0.y + r1.y + centre.y + r3.y;
    let sum = Gathered(occlusion, vec3<f32>(0.0), vec3<f32>(0.0));
    return pack_ao(scale_gathered(sum, 1.0 / count), texel_view_z(px));
}
