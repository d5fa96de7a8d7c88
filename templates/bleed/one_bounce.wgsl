// One bounce of indirect light (Simple SSAO, in the 2017 SSAO talk): each tap adds its lit color, weighted by how its
// normal faces the pixel, how straight above the pixel it is, and how near.

fn bleed_term(p: vec3<f32>, n: vec3<f32>, s: vec3<f32>, t: vec2<i32>) -> vec3<f32> {
    let diff = s - p;
    let d = length(diff);
    // Tiny radius: a tap on the centre texel has no direction (normalize(0) is NaN).
    if !(d > 1e-30) {
        return vec3<f32>(0.0);
    }
    let v = diff / d;
    let fv = max(0.0, dot(n, v));
    let nv = max(0.0, dot(load_normal(t), -v));
    let falloff = 1.0 + pow(d * params.bleed_distance_scale, params.bleed_falloff);
    // Depth cliff: a background 1000x farther would weigh 1000x; the area ratio is capped at 4.
    let area_ratio = clamp(s.z / p.z, 0.0, 4.0);
    let color = textureLoad(color_tex, t, 0).rgb;
    return color * (area_ratio * fv * nv / falloff * params.bleed_strength);
}
