// With blur: Box4x4 the AO textures hold occlusion and a geometry flag (RG32Float): r =
// occlusion, g = 1 where the pixel has geometry and 0 for sky, so the box blur weighs its taps
// without loading the depth.
alias AoTexel = vec2<f32>;

fn pack_ao(g: Gathered, view_z: f32) -> AoTexel {
    return vec2<f32>(ao_f32(g.occlusion), 1.0);
}

// Sky: unoccluded, and left out of the box blur's mean.
fn sky_texel() -> AoTexel {
    return vec2<f32>(0.0);
}

fn load_ao(px: vec2<i32>) -> Gathered {
    return Gathered(aofloat(textureLoad(ao_tex, px, 0).r), vec3<f32>(0.0), vec3<f32>(0.0));
}

// A blur tap: its AO (zero for sky) and its weight, 1 for geometry and 0 for sky.
fn load_ao_tap(px: vec2<i32>) -> AoTap {
    let texel = textureLoad(ao_tex, px, 0);
    return AoTap(Gathered(aofloat(texel.r), vec3<f32>(0.0), vec3<f32>(0.0)), texel.g);
}
