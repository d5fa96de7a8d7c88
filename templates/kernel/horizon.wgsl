// Horizon-based AO (GTAO: Jimenez et al. 2016, in XeGTAO's formulation). SLICES screen-space
// directions cross the pixel (kernel/slices.wgsl); along each, STEPS depth samples per side find
// the highest horizon, and formula/gtao.wgsl integrates the visible arc between the two horizons
// in closed form (bent_normal/ its mean direction). Angles, weights and sums are aofloat;
// positions and deltas f32.

// One side's sample: the cosine of its elevation seen from the centre, faded toward the
// tangent plane (`low`) with distance, and its one-bounce light.
struct HorizonSample {
    cos_h: aofloat,
    bleed: vec3<f32>,
}

// `ray` passes through `pixel`.
fn horizon_sample(
    pixel: vec2<f32>, ray: ViewRay, size: vec2<i32>, p: vec3<f32>, n: vec3<f32>, view_vec: vec3<f32>,
    low: aofloat, falloff_mul: f32, falloff_add: f32,
) -> HorizonSample {
    // A sample that says nothing leaves the horizon at `low` (selects: see slice_hit).
    let hit = slice_hit(pixel, ray, size, p);
    let weight = clamp(hit.dist * falloff_mul + falloff_add, 0.0, 1.0);
    let cos_h = mix(low, aofloat(clamp(dot(hit.delta / hit.dist, view_vec), -1.0, 1.0)), aofloat(weight));
    let bleed = bleed_term(p, n, hit.s, hit.t) * weight;
    return HorizonSample(select(low, cos_h, hit.seen), select(vec3<f32>(0.0), bleed, hit.seen));
}

// The sums over the slices.
struct SliceSums {
    visibility: aofloat,
    // What the same slices see with no occluder, which normalises the visibility.
    unoccluded: aofloat,
    bleed: vec3<f32>,
    bent: vec3<f32>,
}

// What the steps of one slice read.
struct SliceAt {
    d: SliceDirection,
    low_cos0: aofloat,
    low_cos1: aofloat,
}

// The highest horizon on each side so far, and the light the samples bounced.
struct StepSums {
    cos0: aofloat,
    cos1: aofloat,
    bleed: vec3<f32>,
}

fn gather(px: vec2<i32>, size: vec2<i32>, p: vec3<f32>, n: vec3<f32>) -> Gathered {
    let g = slice_setup(px, size, p, n);
    if !slices_reach(g) {
        // Nothing occludes: every direction above the surface is open.
        return Gathered(aofloat(0.0), vec3<f32>(0.0), n);
    }
    let sums = each_slice(g, SliceSums(aofloat(0.0), aofloat(0.0), vec3<f32>(0.0), vec3<f32>(0.0)));
    let visibility = final_visibility(sums.visibility / sums.unoccluded);
    let samples = f32(2u * SLICES * STEPS);
    return Gathered(aofloat(1.0) - visibility, sums.bleed / samples, sums.bent);
}

fn slice_sums(g: SliceSetup, slice: u32, acc: SliceSums) -> SliceSums {
    let d = slice_direction(g, slice);
    let frame = slice_frame(g.n, g.view_vec, d.ortho_dir);
    // The bleed sum runs on through the steps, in the order of the samples.
    let h = each_step(g, slice, SliceAt(d, frame.low_cos0, frame.low_cos1),
                      StepSums(frame.low_cos0, frame.low_cos1, acc.bleed));
    return SliceSums(
        acc.visibility + slice_visibility(frame, h.cos0, h.cos1),
        acc.unoccluded + slice_unoccluded(frame),
        h.bleed,
        acc.bent + slice_bent_normal(frame, h.cos0, h.cos1, d.ortho_dir, g.view_vec),
    );
}

fn step_sums(g: SliceSetup, slice: u32, at: SliceAt, step: u32, acc: StepSums) -> StepSums {
    let s = step_distance(g, slice, step);
    let offset = at.d.omega * s;
    let a = horizon_sample(g.centre + offset, sample_ray(g, at.d, s), g.size, g.p, g.n, g.view_vec, at.low_cos0,
                           g.falloff_mul, g.falloff_add);
    let b = horizon_sample(g.centre - offset, sample_ray(g, at.d, -s), g.size, g.p, g.n, g.view_vec, at.low_cos1,
                           g.falloff_mul, g.falloff_add);
    return StepSums(max(acc.cos0, a.cos_h), max(acc.cos1, b.cos_h), acc.bleed + (a.bleed + b.bleed));
}
