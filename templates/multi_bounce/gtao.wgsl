// Multi-bounce (Jimenez et al. 2016, "Practical Real-Time Strategies for Accurate Indirect
// Occlusion", section 5): light bouncing between nearby surfaces of albedo a brightens what
// one bounce leaves, fitted per channel as max(v, ((v * a' + b') * v + c') * v). The albedo is
// an input (linear rgb). The visibility output is RGBA32Float: rgb = per channel, a = without.
@group(0) @binding(7) var albedo_tex: texture_2d<f32>;

alias VisibilityTexel = vec4<f32>;

fn bounced(visibility: f32, px: vec2<i32>) -> vec3<f32> {
    let albedo = clamp(textureLoad(albedo_tex, px, 0).rgb, vec3<f32>(0.0), vec3<f32>(1.0));
    let a = 2.0404 * albedo - 0.3324;
    let b = -4.7951 * albedo + 0.6417;
    let c = 2.7552 * albedo + 0.6903;
    let v = vec3<f32>(visibility);
    // The fit reaches 1.0001 at v = 1 with albedo 1; more light than arrives is none.
    return min(max(v, ((v * a + b) * v + c) * v), vec3<f32>(1.0));
}

fn pack_visibility(light: vec3<f32>, visibility: f32) -> VisibilityTexel {
    return vec4<f32>(light, visibility);
}
