// For AO texels that do not store their view-space z (all but texel/occlusion_view_z.wgsl).

// The blurs hand pack_ao a z it ignores.
fn texel_view_z(px: vec2<i32>) -> f32 {
    return 0.0;
}

// A blur that weighs its taps by depth (blur/edge_aware3x3.wgsl) computes each one's z from the
// depth, 0 for sky as in the texels that store it.
fn view_z_at(px: vec2<i32>) -> f32 {
    return view_z_or_sky(px, load_depth(px), vec2<f32>(gbuffer_size()));
}
