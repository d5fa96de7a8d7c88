// At half and quarter resolution without bleed or bent normals the AO textures are RGBA32Float:
// r = the texel's view-space z (0 for sky, which every visible point's z < 0 leaves free), gb =
// its unit view-space normal folded onto the octahedron (Cigolle et al., "A Survey of Efficient
// Representations for Independent Unit Vectors", JCGT 2014), a = occlusion. An upsample tap then
// reads one texel where it read the reduced normal texture and the AO texture: on lavapipe that
// took the upsample from 1.66 to 1.36 ms (quarter resolution, 256x256; 1.56 to 1.30 at half).
// z doubles as the box blur's sky flag.
alias AoTexel = vec4<f32>;

fn octahedral_fold(n: vec3<f32>) -> vec2<f32> {
    let p = n.xy / (abs(n.x) + abs(n.y) + abs(n.z));
    let sign_p = select(vec2<f32>(-1.0), vec2<f32>(1.0), p >= vec2<f32>(0.0));
    return select((1.0 - abs(p.yx)) * sign_p, p, n.z >= 0.0);
}

fn pack_ao(g: Gathered, surface: TexelSurface) -> AoTexel {
    return vec4<f32>(surface.z, octahedral_fold(surface.n), ao_f32(g.occlusion));
}

// Sky: unoccluded, z = 0.
fn sky_texel() -> AoTexel {
    return vec4<f32>(0.0);
}

// A stored texel's occlusion, and its surface.
fn occlusion_of(texel: vec4<f32>) -> Gathered {
    return Gathered(aofloat(texel.a), vec3<f32>(0.0), vec3<f32>(0.0));
}

fn surface_of(texel: vec4<f32>) -> TexelSurface {
    return TexelSurface(texel.r, normalize(octahedral_unfold(texel.gb)));
}

fn load_ao(px: vec2<i32>) -> Gathered {
    return occlusion_of(textureLoad(ao_tex, px, 0));
}

// A blur tap: its AO (zero for sky) and its weight, 1 for geometry and 0 for sky.
fn load_ao_tap(px: vec2<i32>) -> AoTap {
    let texel = textureLoad(ao_tex, px, 0);
    return AoTap(occlusion_of(texel), select(0.0, 1.0, texel.r != 0.0));
}

// What a blur keeps of its centre.
fn texel_surface(px: vec2<i32>) -> TexelSurface {
    return surface_of(textureLoad(ao_tex, px, 0));
}

fn upsample_source(h: vec2<i32>) -> UpsampleSource {
    let texel = textureLoad(ao_tex, h, 0);
    let surface = surface_of(texel);
    return UpsampleSource(surface.z, surface.n, occlusion_of(texel));
}
