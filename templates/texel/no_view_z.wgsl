// For AO texels that do not store their view-space z (all but texel/occlusion_view_z.wgsl): the
// blurs hand pack_ao a z it ignores.
fn texel_view_z(px: vec2<i32>) -> f32 {
    return 0.0;
}
