// One triangle that covers the viewport. Fragment shaders use @builtin(position) and no
// varyings, so GL's bottom-left window origin cannot flip what they read.
@vertex
fn fullscreen(@builtin(vertex_index) index: u32) -> @builtin(position) vec4<f32> {
    let corner = vec2<f32>(f32((index << 1u) & 2u), f32(index & 2u));
    return vec4<f32>(corner * 2.0 - 1.0, 0.0, 1.0);
}
