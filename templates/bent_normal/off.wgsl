// No bent normal: slices add no direction.
fn slice_bent_normal(f: SliceFrame, horizon_cos0: aofloat, horizon_cos1: aofloat, ortho_dir: vec3<f32>, view_vec: vec3<f32>) -> vec3<f32> {
    return vec3<f32>(0.0);
}
