// The composite pass of a variant without AO (`ao: Off`): the scene has nothing to occlude, so
// the color passes through and no other input is bound.
@fragment
fn composite(@builtin(position) frag_coord: vec4<f32>) -> @location(0) vec4<f32> {
    return textureLoad(color_tex, pixel_of(frag_coord), 0);
}
