// The upsample's taps for the AO texel that stores its view-space z (texel/occlusion_view_z.wgsl):
// one load for both.
fn upsample_source(h: vec2<i32>) -> UpsampleSource {
    let texel = textureLoad(ao_tex, h, 0);
    return UpsampleSource(texel.g, occlusion_of(texel));
}
