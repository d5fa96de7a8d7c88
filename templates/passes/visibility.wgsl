// The last pass of `output: Visibility`: the AO alone, as an engine applies it to its indirect
// light (the light factor the composite would multiply the color by, before any bleed).
@fragment
fn visibility(@builtin(position) frag_coord: vec4<f32>) -> @location(0) VisibilityTexel {
    let px = pixel_of(frag_coord);
    let color = textureLoad(color_tex, px, 0);
    let g = load_ao(px);
    let visibility = 1.0 - clamp(ao_f32(g.occlusion), 0.0, 1.0);
    return pack_visibility(light_factor(bounced(visibility, px), color.rgb), visibility);
}
