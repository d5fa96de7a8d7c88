// Normal encoding Octahedral: the unit vector folded onto the octahedron and flattened to xy in
// [-1, 1], stored as xy * 0.5 + 0.5 (Cigolle et al., "A Survey of Efficient Representations for
// Independent Unit Vectors", JCGT 2014).
fn decode_texel(texel: vec4<f32>) -> vec3<f32> {
    return octahedral_unfold(texel.xy * 2.0 - 1.0);
}
