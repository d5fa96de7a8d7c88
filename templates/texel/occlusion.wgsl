// The AO textures hold occlusion only (R32Float): no blur that would read a sky flag
// (texel/occlusion_sky_flag.wgsl) follows.
alias AoTexel = f32;

fn pack_ao(g: Gathered, view_z: f32) -> AoTexel {
    return ao_f32(g.occlusion);
}

fn load_ao(px: vec2<i32>) -> Gathered {
    return Gathered(aofloat(textureLoad(ao_tex, px, 0).r), vec3<f32>(0.0), vec3<f32>(0.0));
}
