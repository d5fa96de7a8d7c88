// Half or quarter resolution, last step: the reduced AO back at full resolution. Each pixel
// blends its 4 nearest reduced texels with bilinear weights times depth similarity, so AO does
// not leak across silhouettes; with no similar neighbour it takes those nearest in depth. No
// normal weight: a dot(n, n_reduced)^8 factor moved RMSE by 0.7% or less on the bench's nine
// scene-radius conditions and on four more scenes (better on some, worse on others) and cost a
// fifth of this pass on lavapipe (the pixel's normal load and an octahedral decode per tap);
// where normals part and depths agree (a crease), the AO on both sides is continuous anyway.

// What a reduced texel says (texel/occlusion_view_z.wgsl, or texel/upsample_reduced_normal.wgsl
// from the reduced normal texture): its view-space z (0 for sky) and AO.
struct UpsampleSource {
    z: f32,
    ao: Gathered,
}

// Relative view-depth difference at which a reduced texel stops counting.
const UPSAMPLE_DEPTH_TOLERANCE: f32 = 0.05;
// The weight the fallback (the texels nearest in depth) always has, so the blend turns into it
// smoothly as the others' weights run out. Every weight is continuous in the depths: a switch
// (below a total weight, to the single nearest texel) was a jump wherever two texels of one
// plane tied, and a last-bit depth difference moved AO by 0.06 at a depth cliff.
const UPSAMPLE_FALLBACK_WEIGHT: f32 = 1e-4;

// One of the 4 reduced texels a pixel blends: its relative depth difference (3.4e38 for sky),
// bilinear weight, AO and blend weight.
struct UpsampleTap {
    dz: f32,
    bilinear: f32,
    ao: Gathered,
    w: f32,
}

// The reduced texel at base + o (clamped to the reduced size) for a pixel at view-space z; f is
// the pixel's position between the texel centres.
fn upsample_tap(base: vec2<i32>, o: vec2<i32>, reduced_size: vec2<i32>, f: vec2<f32>, z: f32) -> UpsampleTap {
    let h = clamp(base + o, vec2<i32>(0), reduced_size - 1);
    let source = upsample_source(h);
    let bilinear = mix(1.0 - f.x, f.x, f32(o.x)) * mix(1.0 - f.y, f.y, f32(o.y));
    if source.z == 0.0 {
        return UpsampleTap(3.4e38, bilinear, nothing_gathered(), 0.0);
    }
    let dz = abs(source.z - z) / max(abs(z), 1e-30);
    let w_depth = max(0.0, 1.0 - dz / UPSAMPLE_DEPTH_TOLERANCE);
    return UpsampleTap(dz, bilinear, source.ao, bilinear * w_depth);
}

// A tap's weight in the fallback: by its bilinear weight, fading out over the depth tolerance
// past the nearest in depth (ties between texels of one plane blend instead of one winning).
fn fallback_weight(t: UpsampleTap, dz_min: f32) -> f32 {
    let near = max(0.0, 1.0 - (t.dz - dz_min) / UPSAMPLE_DEPTH_TOLERANCE);
    return select(0.0, t.bilinear * near, t.dz < 3.4e38);
}

@fragment
fn upsample(@builtin(position) frag_coord: vec4<f32>) -> @location(0) AoTexel {
    let px = pixel_of(frag_coord);
    let size = gbuffer_size();
    let depth = load_depth(px);
    if is_sky(depth) {
        return sky_texel();
    }
    let z = view_position(vec2<f32>(px) + 0.5, depth, vec2<f32>(size)).z;
    // Reduced texel h has its centre at full-resolution pixel coordinate DOWNSAMPLE * (h + 0.5).
    let at = (vec2<f32>(px) + 0.5) / f32(DOWNSAMPLE) - 0.5;
    let base = vec2<i32>(floor(at));
    let f = at - floor(at);
    let reduced_size = vec2<i32>(textureDimensions(ao_tex));
    let t0 = upsample_tap(base, vec2<i32>(0, 0), reduced_size, f, z);
    let t1 = upsample_tap(base, vec2<i32>(1, 0), reduced_size, f, z);
    let t2 = upsample_tap(base, vec2<i32>(0, 1), reduced_size, f, z);
    let t3 = upsample_tap(base, vec2<i32>(1, 1), reduced_size, f, z);
    let dz_min = min(min(t0.dz, t1.dz), min(t2.dz, t3.dz));
    // All four reduced texels are sky: this pixel has no neighbour to borrow from.
    if !(dz_min < 3.4e38) {
        return pack_ao(nothing_gathered(), z);
    }
    let k0 = fallback_weight(t0, dz_min);
    let k1 = fallback_weight(t1, dz_min);
    let k2 = fallback_weight(t2, dz_min);
    let k3 = fallback_weight(t3, dz_min);
    // The fallback's UPSAMPLE_FALLBACK_WEIGHT shared out over the taps' own weights: one weighted
    // mean, its numerator and denominator summed alike.
    let share = UPSAMPLE_FALLBACK_WEIGHT / (k0 + k1 + k2 + k3);
    let w0 = t0.w + share * k0;
    let w1 = t1.w + share * k1;
    let w2 = t2.w + share * k2;
    let w3 = t3.w + share * k3;
    // Normalised in f32 before they scale the taps: with precision F16 a fallback weight
    // (UPSAMPLE_FALLBACK_WEIGHT / 4 and less) would be an f16 subnormal, which a driver may flush.
    let inv = 1.0 / ((w0 + w1) + (w2 + w3));
    let mean = add_gathered(add_gathered(scale_gathered(t0.ao, w0 * inv), scale_gathered(t1.ao, w1 * inv)),
                            add_gathered(scale_gathered(t2.ao, w2 * inv), scale_gathered(t3.ao, w3 * inv)));
    // A mean of fractions is a fraction: the clamp only takes off the rounding (1.0000001 where
    // all four taps are 1).
    return pack_ao(Gathered(clamp(mean.occlusion, aofloat(0.0), aofloat(1.0)), mean.bleed, mean.bent), z);
}
