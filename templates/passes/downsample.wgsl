// Half or quarter resolution, step 1: the AO pass runs on a reduced G-buffer made here, one
// texel per DOWNSAMPLE x DOWNSAMPLE block of full texels (2x2 at Half, 4x4 at Quarter). Each
// reduced texel takes ONE of the 2x2 texels at its block's middle (at Half the whole block),
// never an average (an average of two surfaces is a third one that does not exist): the nearest
// on even checkerboard cells and the farthest on odd ones, so both sides of a silhouette survive.
// Sky only when all four are sky. At Quarter the middle four are the texels nearest the centre
// the depth is moved to, and 4 loads instead of 16 (the pass ran on one core of lavapipe).

// Candidate i of reduced texel h, row by row (clamped to the G-buffer at its last row and
// column).
fn block_texel(h: vec2<i32>, i: i32) -> vec2<i32> {
    let middle = DOWNSAMPLE * h + DOWNSAMPLE / 2 - 1;
    return min(middle + vec2<i32>(i & 1, i >> 1u), gbuffer_size() - 1);
}

// The candidate reduced texel h takes (0 when all four are sky).
fn downsample_choice(h: vec2<i32>) -> i32 {
    let nearest = ((h.x + h.y) & 1) == 0;
    var best = 0;
    var best_depth = load_depth(block_texel(h, 0));
    for (var i = 1; i < 4; i++) {
        let d = load_depth(block_texel(h, i));
        let closer = select(nearer(best_depth, d), nearer(d, best_depth), nearest);
        if !is_sky(d) && (is_sky(best_depth) || closer) {
            best = i;
            best_depth = d;
        }
    }
    return best;
}

// The depth the reduced texel's centre would see on the chosen texel's tangent plane: the AO
// pass rebuilds positions at reduced texel centres, and the chosen texel's own centre is up to
// DOWNSAMPLE / 2 full pixels away, which on a floor seen edge-on is a depth step that reads as
// occlusion. g keeps the choice, so the passes after it take the same texel without loading
// the candidates again.
@fragment
fn downsample_depth(@builtin(position) frag_coord: vec4<f32>) -> @location(0) vec2<f32> {
    let h = pixel_of(frag_coord);
    let choice = downsample_choice(h);
    let t = block_texel(h, choice);
    let d = load_depth(t);
    if is_sky(d) {
        return vec2<f32>(SKY_DEPTH, f32(choice));
    }
    let size = vec2<f32>(gbuffer_size());
    let p = view_position(vec2<f32>(t) + 0.5, d, size);
    // The reduced texel's centre: the middle of its block.
    let q = tangent_plane_point(vec2<f32>(DOWNSAMPLE * h + DOWNSAMPLE / 2), size, p, load_normal(t));
    let moved = depth_of_point(q);
    // Grazing planes can throw the point far away, behind the camera or into the sky: keep the
    // measured depth then.
    let sane = depth_in_view(moved) && distance(q, p) <= 0.5 * abs(p.z);
    return vec2<f32>(select(d, moved, sane), f32(choice));
}

// The reduced depth and the choice, written by downsample_depth.
@group(0) @binding(5) var reduced_depth_tex: texture_2d<f32>;

// The full texel downsample_depth chose for reduced texel h.
fn downsample_source(h: vec2<i32>) -> vec2<i32> {
    return block_texel(h, i32(textureLoad(reduced_depth_tex, h, 0).g));
}

// The chosen texel's normal texel as stored (no normal decoding reads w) and in w the view-space
// z of the reduced depth here, 0 for sky (every visible point has z < 0): the upsample reads each
// reduced texel's z instead of unprojecting its depth once for every full pixel that blends it.
@fragment
fn downsample_normal(@builtin(position) frag_coord: vec4<f32>) -> @location(0) vec4<f32> {
    let h = pixel_of(frag_coord);
    var texel = normal_texel(downsample_source(h));
    let hd = textureLoad(reduced_depth_tex, h, 0).r;
    let reduced_size = vec2<f32>(textureDimensions(reduced_depth_tex));
    texel.w = view_z_or_sky(h, hd, reduced_size);
    return texel;
}
