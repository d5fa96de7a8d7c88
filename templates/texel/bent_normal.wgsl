// With bent normals the AO textures are RGBA32Float: rgb = the bent normal (unit, view space;
// zero for sky), a = occlusion. The blur and upsample average the unit vectors and pack_ao
// normalises the mean again.
alias AoTexel = vec4<f32>;

fn pack_ao(g: Gathered, view_z: f32) -> AoTexel {
    let len = length(g.bent);
    let bent = select(vec3<f32>(0.0), g.bent / len, len > 1e-20);
    return vec4<f32>(bent, ao_f32(g.occlusion));
}

fn load_ao(px: vec2<i32>) -> Gathered {
    let texel = textureLoad(ao_tex, px, 0);
    return Gathered(aofloat(texel.a), vec3<f32>(0.0), texel.rgb);
}
