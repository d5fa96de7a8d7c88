// Normal encoding Octahedral: the unit vector folded onto the octahedron and flattened to xy in
// [-1, 1], stored as xy * 0.5 + 0.5 (Cigolle et al., "A Survey of Efficient Representations for
// Independent Unit Vectors", JCGT 2014).
fn decode_texel(texel: vec4<f32>) -> vec3<f32> {
    let e = texel.xy * 2.0 - 1.0;
    // Unfolded, not normalised: decode_normal normalises.
    let n = vec3<f32>(e, 1.0 - abs(e.x) - abs(e.y));
    let t = max(-n.z, 0.0);
    return vec3<f32>(n.x + select(t, -t, n.x >= 0.0), n.y + select(t, -t, n.y >= 0.0), n.z);
}
