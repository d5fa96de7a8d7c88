// XeGTAO's denoiser (Intel 2021, github.com/GameTechDev/XeGTAO, XeGTAO.hlsli: XeGTAO_CalculateEdges
// and XeGTAO_Denoise, its one final pass as vaGTAO runs it by default): the centre with weight
// DenoiseBlurBeta, its 4 neighbours weighted by how far AO may flow across the depth between them
// (1 on one surface, 0 across an edge, made symmetric), and the 4 diagonals through those edges.
// It pairs with XeGTAO's Hilbert-R2 noise (noise/hilbert_r2.wgsl), whose 3x3 neighbourhoods are
// well spread. Two departures, both for this pipeline: the edges come from the AO texels' view z
// in this pass (XeGTAO's AO pass stores them, 2 bits each: these are unquantised), and sky taps
// and taps off the image weigh nothing, as in the box blur (XeGTAO's clamp sampler repeats the
// edge texel). Each tap's sky comes from its z: one load a tap where the texel holds z.

const DENOISE_BLUR_BETA: f32 = 1.2;
const DENOISE_DIAGONAL_WEIGHT: f32 = 0.425;
// With 3 or 4 edges some AO leaks in from the neighbours anyway (XeGTAO: less aliasing).
const DENOISE_LEAK_THRESHOLD: f32 = 2.5;
const DENOISE_LEAK_STRENGTH: f32 = 0.5;

// XeGTAO_CalculateEdges for the view z c and its left, right, top and bottom neighbours': each
// difference is taken against the surface's slope where that is smaller, and counts against
// 1.1% of the distance. z = 0 is sky: no AO flows to or from it, and a sky neighbour gives no
// slope (0 is the camera plane here, where XeGTAO's sky is far away: sky, c, 2c would pass for a
// ramp). Selects, not branches: a sky centre's division by 0 yields NaN that they discard.
fn depth_edges(c: f32, l: f32, r: f32, t: f32, b: f32) -> vec4<f32> {
    let around = vec4<f32>(l, r, t, b);
    let sky = around == vec4<f32>(0.0);
    let d = around - c;
    let slope_lr = select((d.y - d.x) * 0.5, 0.0, sky.x || sky.y);
    let slope_tb = select((d.w - d.z) * 0.5, 0.0, sky.z || sky.w);
    let along = min(abs(d), abs(d + vec4<f32>(slope_lr, -slope_lr, slope_tb, -slope_tb)));
    let edges = saturate(vec4<f32>(1.25) - along / (abs(c) * 0.011));
    return select(select(edges, vec4<f32>(0.0), sky), vec4<f32>(0.0), c == 0.0);
}

// The view z at px + offset, the edge texel's off the image (XeGTAO's clamp sampler).
fn z_at(px: vec2<i32>, offset: vec2<i32>, size: vec2<i32>) -> f32 {
    return view_z_at(clamp(px + offset, vec2<i32>(0), size - 1));
}

// A neighbour's weight: w where it is in the image and not sky (its z, loaded already), else 0.
fn tap_weight(px: vec2<i32>, offset: vec2<i32>, size: vec2<i32>, z: f32, w: f32) -> f32 {
    return select(0.0, w, in_image(px + offset, size) && z != 0.0);
}

@fragment
fn blur(@builtin(position) frag_coord: vec4<f32>) -> @location(0) AoTexel {
    let px = pixel_of(frag_coord);
    let size = gbuffer_size();
    let c = view_z_at(px);
    if c == 0.0 {
        return sky_texel();
    }
    // The 13 view z of the diamond of radius 2: each neighbour's own edges need its neighbours.
    let l = z_at(px, vec2<i32>(-1, 0), size);
    let r = z_at(px, vec2<i32>(1, 0), size);
    let t = z_at(px, vec2<i32>(0, -1), size);
    let b = z_at(px, vec2<i32>(0, 1), size);
    let tl = z_at(px, vec2<i32>(-1, -1), size);
    let tr = z_at(px, vec2<i32>(1, -1), size);
    let bl = z_at(px, vec2<i32>(-1, 1), size);
    let br = z_at(px, vec2<i32>(1, 1), size);
    let edges_l = depth_edges(l, z_at(px, vec2<i32>(-2, 0), size), c, tl, bl);
    let edges_r = depth_edges(r, c, z_at(px, vec2<i32>(2, 0), size), tr, br);
    let edges_t = depth_edges(t, tl, tr, z_at(px, vec2<i32>(0, -2), size), c);
    let edges_b = depth_edges(b, bl, br, c, z_at(px, vec2<i32>(0, 2), size));
    // Symmetric: the centre's edge toward a neighbour times the neighbour's toward the centre.
    var edges = depth_edges(c, l, r, t, b) * vec4<f32>(edges_l.y, edges_r.x, edges_t.w, edges_b.z);
    let edginess = saturate(4.0 - DENOISE_LEAK_THRESHOLD - dot(edges, vec4<f32>(1.0)))
        / (4.0 - DENOISE_LEAK_THRESHOLD) * DENOISE_LEAK_STRENGTH;
    edges = saturate(edges + edginess);
    let offsets = array<vec2<i32>, 8>(
        vec2<i32>(-1, 0), vec2<i32>(1, 0), vec2<i32>(0, -1), vec2<i32>(0, 1),
        vec2<i32>(-1, -1), vec2<i32>(1, -1), vec2<i32>(-1, 1), vec2<i32>(1, 1),
    );
    let weights = array<f32, 8>(
        tap_weight(px, offsets[0], size, l, edges.x),
        tap_weight(px, offsets[1], size, r, edges.y),
        tap_weight(px, offsets[2], size, t, edges.z),
        tap_weight(px, offsets[3], size, b, edges.w),
        tap_weight(px, offsets[4], size, tl, DENOISE_DIAGONAL_WEIGHT * (edges.x * edges_l.z + edges.z * edges_t.x)),
        tap_weight(px, offsets[5], size, tr, DENOISE_DIAGONAL_WEIGHT * (edges.z * edges_t.y + edges.y * edges_r.z)),
        tap_weight(px, offsets[6], size, bl, DENOISE_DIAGONAL_WEIGHT * (edges.w * edges_b.x + edges.x * edges_l.w)),
        tap_weight(px, offsets[7], size, br, DENOISE_DIAGONAL_WEIGHT * (edges.y * edges_r.w + edges.w * edges_b.y)),
    );
    var total = DENOISE_BLUR_BETA;
    for (var i = 0; i < 8; i++) {
        total += weights[i];
    }
    // Normalised in f32 before the AO is scaled (total >= DENOISE_BLUR_BETA), so that f16 variants
    // sum fractions of one, not weights up to 8.6.
    let inv = 1.0 / total;
    var sum = scale_gathered(load_ao(px), DENOISE_BLUR_BETA * inv);
    for (var i = 0; i < 8; i++) {
        let tap = clamp(px + offsets[i], vec2<i32>(0), size - 1);
        sum = add_gathered(sum, scale_gathered(load_ao(tap), weights[i] * inv));
    }
    return pack_ao(sum, c);
}
