// No multi-bounce: the light is the visibility, and the visibility output one channel (R32Float).
alias VisibilityTexel = f32;

fn bounced(visibility: f32, px: vec2<i32>) -> vec3<f32> {
    return vec3<f32>(visibility);
}

fn pack_visibility(light: vec3<f32>, visibility: f32) -> VisibilityTexel {
    return light.r;
}
