// The composite pass: AO multiplied into the color (as in the 2017 SSAO talk), plus the bleed.
@fragment
fn composite(@builtin(position) frag_coord: vec4<f32>) -> @location(0) vec4<f32> {
    let px = pixel_of(frag_coord);
    let color = textureLoad(color_tex, px, 0);
    let g = load_ao(px);
    let occlusion = clamp(ao_f32(g.occlusion), 0.0, 1.0);
    let light = light_factor(bounced(1.0 - occlusion, px), color.rgb);
    return vec4<f32>(color.rgb * light + g.bleed, color.a);
}
