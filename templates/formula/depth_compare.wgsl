// LearnOpenGL / Chapman: the tap occludes when the scene surface there lies in front of the
// kernel point by more than the bias (view z grows toward the camera), weighted by the range
// check smoothstep(0, 1, radius / |p.z - s.z|).
fn formula_term(p: vec3<f32>, n: vec3<f32>, k: vec3<f32>, s: vec3<f32>) -> f32 {
    let occluded = select(0.0, 1.0, s.z >= k.z + params.bias);
    let dz = abs(p.z - s.z);
    // dz <= radius is fully in range; testing first keeps radius / 0 out.
    let in_range = select(smoothstep(0.0, 1.0, params.radius / dz), 1.0, dz <= params.radius);
    return occluded * in_range;
}
