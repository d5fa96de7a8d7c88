// For AO texels without a sky flag (texel/occlusion.wgsl, bleed.wgsl, bent_normal.wgsl): sky is
// written as nothing gathered, and a blur tap tells sky by the depth.
fn sky_texel() -> AoTexel {
    return pack_ao(nothing_gathered(), 0.0);
}

// A blur tap: its AO (zero for sky) and its weight, 1 for geometry and 0 for sky.
fn load_ao_tap(px: vec2<i32>) -> AoTap {
    return AoTap(load_ao(px), select(0.0, 1.0, !is_sky(load_depth(px))));
}
