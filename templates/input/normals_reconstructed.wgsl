// inputs.normals: Reconstructed. No normal texture: the normal is the cross product of the
// position differences to one horizontal and one vertical neighbour, taking on each axis the
// neighbour whose view depth is closer to the pixel's, so a silhouette's far side does not bend
// the near side's normal (as Unity URP's SSAO and XeGTAO reconstruct them). At a border or next
// to the sky the other neighbour is used; with neither, the normal faces the camera.

// The neighbour chosen so far on one axis: its position difference and view-depth distance.
struct Neighbour {
    delta: vec3<f32>,
    dz: f32,
}

// The neighbour at px + side * step when it is in the image, not sky and closer in view depth
// than `best`. Called once per side, not looped: a loop here sits in every horizon sample, and
// with the samples unrolled the GLSL and HLSL forms of it sent LLVM's loop analysis on lavapipe
// and llvmpipe into minutes of compiling.
fn closer_neighbour(px: vec2<i32>, step: vec2<i32>, side: i32, p: vec3<f32>, size: vec2<i32>, best: Neighbour) -> Neighbour {
    let t = px + side * step;
    if !in_image(t, size) {
        return best;
    }
    let d = load_depth(t);
    if is_sky(d) {
        return best;
    }
    let q = view_position(vec2<f32>(t) + 0.5, d, vec2<f32>(size));
    let dz = abs(q.z - p.z);
    if dz < best.dz {
        // Always the difference in the +step direction.
        return Neighbour((q - p) * f32(side), dz);
    }
    return best;
}

fn neighbour_delta(px: vec2<i32>, step: vec2<i32>, p: vec3<f32>, size: vec2<i32>) -> vec3<f32> {
    let before = closer_neighbour(px, step, -1, p, size, Neighbour(vec3<f32>(0.0), 3.4e38));
    return closer_neighbour(px, step, 1, p, size, before).delta;
}

fn reconstruct_normal(px: vec2<i32>) -> vec3<f32> {
    let size = gbuffer_size();
    let sizef = vec2<f32>(size);
    let centre = vec2<f32>(px) + 0.5;
    let p = view_position(centre, load_depth(px), sizef);
    let n = cross(neighbour_delta(px, vec2<i32>(1, 0), p, size), neighbour_delta(px, vec2<i32>(0, 1), p, size));
    // Towards the camera, along the pixel's view ray (perspective and orthographic alike).
    let to_camera = view_position(centre, RAY_NEAR_DEPTH, sizef) - view_position(centre, RAY_FAR_DEPTH, sizef);
    let facing = select(n, -n, dot(n, to_camera) < 0.0);
    return unit_normal(facing);
}

fn load_normal(px: vec2<i32>) -> vec3<f32> {
    return reconstruct_normal(px);
}

// The reduced (half or quarter size) normal texture holds the reconstructed view normal as a
// float.
fn decode_normal(texel: vec4<f32>) -> vec3<f32> {
    return texel.xyz;
}

fn normal_texel(px: vec2<i32>) -> vec4<f32> {
    return vec4<f32>(reconstruct_normal(px), 0.0);
}
