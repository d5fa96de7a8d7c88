// The upsample's taps for AO texels that do not store their surface: the reduced normal
// texture's normal and view-space z (downsample_normal, 0 for sky), and the AO texel, two loads.
@group(0) @binding(6) var reduced_normal_tex: texture_2d<f32>;

fn upsample_source(h: vec2<i32>) -> UpsampleSource {
    let reduced_texel = textureLoad(reduced_normal_tex, h, 0);
    return UpsampleSource(reduced_texel.w, decode_normal(reduced_texel), load_ao(h));
}
