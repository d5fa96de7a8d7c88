// The upsample's taps for AO texels that do not store their view-space z: the reduced normal
// texture's w (downsample_normal: the reduced depth's view-space z, 0 for sky), and the AO
// texel, two loads.
@group(0) @binding(6) var reduced_normal_tex: texture_2d<f32>;

fn upsample_source(h: vec2<i32>) -> UpsampleSource {
    return UpsampleSource(textureLoad(reduced_normal_tex, h, 0).w, load_ao(h));
}
