// At half and quarter resolution without bleed or bent normals, and at full resolution with the
// edge-aware denoiser (blur: EdgeAware3x3), the AO textures are RG32Float:
// r = occlusion (as in every one-channel and two-channel AO texel), g = the texel's view-space z
// (0 for sky, which every visible point's z < 0 leaves free). An upsample tap then reads one
// texel where it would read the reduced normal texture and the AO texture: on lavapipe that took
// the upsample from 1.66 to 1.36 ms (quarter resolution, 256x256; 1.56 to 1.30 at half; measured
// when the texel also held the normal, for a normal weight since dropped). z doubles as the box
// blur's sky flag.
alias AoTexel = vec2<f32>;

fn pack_ao(g: Gathered, view_z: f32) -> AoTexel {
    return vec2<f32>(ao_f32(g.occlusion), view_z);
}

// Sky: unoccluded, z = 0.
fn sky_texel() -> AoTexel {
    return vec2<f32>(0.0);
}

fn occlusion_of(texel: vec4<f32>) -> Gathered {
    return Gathered(aofloat(texel.r), vec3<f32>(0.0), vec3<f32>(0.0));
}

fn load_ao(px: vec2<i32>) -> Gathered {
    return occlusion_of(textureLoad(ao_tex, px, 0));
}

// A blur tap: its AO (zero for sky) and its weight, 1 for geometry and 0 for sky.
fn load_ao_tap(px: vec2<i32>) -> AoTap {
    let texel = textureLoad(ao_tex, px, 0);
    return AoTap(occlusion_of(texel), select(0.0, 1.0, texel.g != 0.0));
}

// A texel's view z (0 for sky), for a blur that weighs its taps by depth.
fn view_z_at(px: vec2<i32>) -> f32 {
    return textureLoad(ao_tex, px, 0).g;
}

// What a blur keeps of its centre.
fn texel_view_z(px: vec2<i32>) -> f32 {
    return view_z_at(px);
}
