// XeGTAO's spatial noise (Intel 2021, github.com/GameTechDev/XeGTAO, vaGTAO.hlsl): each pixel's
// index along a Hilbert curve over a 64x64 tile drives the R2 sequence (Roberts 2018,
// extremelearning.com.au/unreasonable-effectiveness-of-quasirandom-sequences), so that any few
// neighbouring pixels hold well spread values: a 3x3 denoiser (blur/edge_aware3x3.wgsl) averages
// them out where the 4x4 rotation tile needs a 4x4 box. No temporal index (no TAA here).

// XeGTAO's HilbertIndex, its branches as selects (one path for every pixel). The loop counts
// levels instead of halving `level` (the same values): on lavapipe the AO pass of gtao-low took
// 3.95 and 3.94 ms against 4.03 and 4.05 (Cornell box, r 0.5, 256x256, GPU timestamps, two runs
// each way), likely because Mesa's loop analysis finds this trip count and unrolls it.
fn hilbert_index(px: vec2<i32>) -> u32 {
    var x = u32(px.x & 63);
    var y = u32(px.y & 63);
    var index = 0u;
    for (var i = 0u; i < 6u; i++) {
        let level = 32u >> i;
        let rx = select(0u, 1u, (x & level) != 0u);
        let ry = select(0u, 1u, (y & level) != 0u);
        index += level * level * ((3u * rx) ^ ry);
        // In the lower quadrants the curve turns: mirrored where x is in the right half, then
        // transposed.
        let turn = ry == 0u;
        let mirror = turn && rx == 1u;
        let mx = select(x, 63u - x, mirror);
        let my = select(y, 63u - y, mirror);
        x = select(mx, my, turn);
        y = select(my, mx, turn);
    }
    return index;
}

// Two numbers in [0, 1) per pixel: R2's two coordinates at the pixel's Hilbert index.
fn hilbert_r2(px: vec2<i32>) -> vec2<f32> {
    return fract(vec2<f32>(0.5) + f32(hilbert_index(px)) * vec2<f32>(0.7548776662466927, 0.5698402909980532));
}

// The first number turns the kernel within the turn after which it repeats (NOISE_PERIOD, from
// src/compose/tables.rs): slice k's angle becomes (k + noise) / SLICES * PI, as in XeGTAO.
fn rotation_by(fraction: f32) -> vec2<f32> {
    let angle = (fraction - 0.5) * NOISE_PERIOD;
    return vec2<f32>(cos(angle), sin(angle));
}

fn noise_rotation(px: vec2<i32>) -> vec2<f32> {
    return rotation_by(hilbert_r2(px).x);
}

// The second jitters the steps (XeGTAO's noiseSample): one Hilbert index for both.
fn slice_noise(px: vec2<i32>) -> SliceNoise {
    let r2 = hilbert_r2(px);
    return SliceNoise(rotation_by(r2.x), r2.y);
}
