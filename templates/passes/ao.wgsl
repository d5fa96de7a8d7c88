// The AO pass: occlusion (and one-bounce light with bleed, or the bent normal) for every pixel.
@fragment
fn ao(@builtin(position) frag_coord: vec4<f32>) -> @location(0) AoTexel {
    let px = pixel_of(frag_coord);
    let size = gbuffer_size();
    let depth = load_depth(px);
    // Sky pixels are unoccluded and bleed nothing.
    if is_sky(depth) {
        return sky_texel();
    }
    let p = view_position(vec2<f32>(px) + 0.5, depth, vec2<f32>(size));
    let n = load_normal(px);
    let g = gather(px, size, p, n);
    // Formulas with intensity > 1 can exceed 1; the clamp keeps AO a fraction.
    return pack_ao(Gathered(clamp(g.occlusion, aofloat(0.0), aofloat(1.0)), max(g.bleed, vec3<f32>(0.0)), g.bent),
                   p.z);
}
