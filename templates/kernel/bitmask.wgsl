// Visibility bitmask AO (Therrien, Levesque and Gilet 2023, "Screen Space Indirect Lighting with
// Visibility Bitmask", arXiv:2301.11376; Bevy's VBAO, crates/bevy_pbr/src/ssao/ssao.wgsl). The
// slices and samples of kernel/horizon.wgsl (kernel/slices.wgsl: XeGTAO's directions, step
// positions, jitter and falloff, each sample rebuilt on the slice line from its texel's tangent
// plane), but no
// horizon: each sample is a slab from its surface point to `thickness` behind it along the view
// vector, covering the directions between its front and its back, and a slice keeps the union
// of its slabs in 32 sectors (formula/bitmask.wgsl), so light passes behind a thin object and
// under an overhang where a horizon would close the whole arc below it. Occlusion is the
// weighted share of covered sectors. Sector shares and sums are aofloat; positions, deltas and
// angles f32.

// One sample's slab: the sector positions of its ends (lo <= hi, in [0, 1]), its weight (the
// falloff with distance; 0: no sample) and its one-bounce light.
struct Slab {
    lo: f32,
    hi: f32,
    weight: f32,
    bleed: vec3<f32>,
}

fn no_slab() -> Slab {
    return Slab(0.0, 0.0, 0.0, vec3<f32>(0.0));
}

// `ray` passes through `pixel`.
fn bitmask_slab(
    pixel: vec2<f32>, ray: ViewRay, size: vec2<i32>, p: vec3<f32>, n: vec3<f32>, view_vec: vec3<f32>,
    ortho_unit: vec3<f32>, side: f32, slice: BitmaskSlice, falloff_mul: f32, falloff_add: f32,
) -> Slab {
    let hit = slice_hit(pixel, ray, size, p);
    // A struct has no select: one branch, once the sample is read.
    if !hit.seen {
        return no_slab();
    }
    let s = hit.s;
    let t = hit.t;
    let delta = hit.delta;
    let weight = clamp(hit.dist * falloff_mul + falloff_add, 0.0, 1.0);
    // The slab's back: `thickness` farther from the camera along the centre's view vector, as
    // the paper and Bevy place it.
    let front = bitmask_position(delta, view_vec, ortho_unit, side, slice);
    let back = bitmask_position(delta - view_vec * params.thickness, view_vec, ortho_unit, side, slice);
    return Slab(min(front, back), max(front, back), weight, bleed_term(p, n, s, t) * weight);
}

// The sums over the slices: occlusion weighted by each slice's weight, and the weights.
struct SliceSums {
    occluded: aofloat,
    total: aofloat,
    bleed: vec3<f32>,
}

// What the steps of one slice read.
struct SliceAt {
    d: SliceDirection,
    ortho_unit: vec3<f32>,
    slice: BitmaskSlice,
}

// The share of each sector the slabs cover so far (formula/bitmask.wgsl), and the light the
// samples bounced.
struct StepSums {
    cover: Sectors,
    bleed: vec3<f32>,
}

fn gather(px: vec2<i32>, size: vec2<i32>, p: vec3<f32>, n: vec3<f32>) -> Gathered {
    let g = slice_setup(px, size, p, n);
    if !slices_reach(g) {
        return Gathered(aofloat(0.0), vec3<f32>(0.0), vec3<f32>(0.0));
    }
    let sums = each_slice(g, SliceSums(aofloat(0.0), aofloat(0.0), vec3<f32>(0.0)));
    let samples = f32(2u * SLICES * STEPS);
    return Gathered(sums.occluded / sums.total, sums.bleed / samples, vec3<f32>(0.0));
}

fn slice_sums(g: SliceSetup, slice: u32, acc: SliceSums) -> SliceSums {
    let d = slice_direction(g, slice);
    let ortho_unit = d.ortho_dir / max(length(d.ortho_dir), 1e-20);
    let frame = bitmask_slice(g.n, g.view_vec, d.ortho_dir);
    // The bleed sum runs on through the steps, in the order of the samples.
    let steps = each_step(g, slice, SliceAt(d, ortho_unit, frame), StepSums(no_cover(), acc.bleed));
    return SliceSums(
        acc.occluded + frame.weight * covered_share(steps.cover),
        acc.total + frame.weight,
        steps.bleed,
    );
}

// Side +1 along +omega (+ortho_dir in view space), then side -1.
fn step_sums(g: SliceSetup, slice: u32, at: SliceAt, step: u32, acc: StepSums) -> StepSums {
    let s = step_distance(g, slice, step);
    let a = bitmask_slab(g.centre + at.d.omega * s, sample_ray(g, at.d, s), g.size, g.p, g.n, g.view_vec,
                         at.ortho_unit, 1.0, at.slice, g.falloff_mul, g.falloff_add);
    let b = bitmask_slab(g.centre + at.d.omega * -s, sample_ray(g, at.d, -s), g.size, g.p, g.n, g.view_vec,
                         at.ortho_unit, -1.0, at.slice, g.falloff_mul, g.falloff_add);
    let cover = cover_slab(cover_slab(acc.cover, a.lo, a.hi, a.weight), b.lo, b.hi, b.weight);
    return StepSums(cover, acc.bleed + a.bleed + b.bleed);
}
