// With bleed the AO textures are RGBA32Float: rgb = one-bounce light, a = occlusion.
alias AoTexel = vec4<f32>;

fn pack_ao(g: Gathered, view_z: f32) -> AoTexel {
    return vec4<f32>(g.bleed, ao_f32(g.occlusion));
}

fn load_ao(px: vec2<i32>) -> Gathered {
    let texel = textureLoad(ao_tex, px, 0);
    return Gathered(aofloat(texel.a), texel.rgb, vec3<f32>(0.0));
}
