// No color bleeding: the AO target holds occlusion only (an R32Float target).
alias AoTexel = f32;

fn bleed_term(p: vec3<f32>, n: vec3<f32>, s: vec3<f32>, t: vec2<i32>) -> vec3<f32> {
    return vec3<f32>(0.0);
}

fn pack_ao(g: Gathered) -> AoTexel {
    return ao_f32(g.occlusion);
}

fn load_ao(px: vec2<i32>) -> Gathered {
    return Gathered(aofloat(textureLoad(ao_tex, px, 0).r), vec3<f32>(0.0));
}
