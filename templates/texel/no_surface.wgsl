// For AO texels that do not store their surface (all but texel/occlusion_surface.wgsl): the
// blurs hand pack_ao a surface it ignores.
fn texel_surface(px: vec2<i32>) -> TexelSurface {
    return TexelSurface(0.0, vec3<f32>(0.0));
}
