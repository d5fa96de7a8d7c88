// Shared by the horizon and bitmask kernels: XeGTAO's slices (Intel 2021,
// github.com/GameTechDev/XeGTAO). SLICES screen-space directions cross the pixel, each walked by
// STEPS samples per side. The walk is unrolled: the generated part (src/compose/tables.rs) calls
// the kernel's slice_sums once per slice and step_sums once per step with constant indices
// (each_slice, each_step), so every slice's angle and every step's position fold to constants.
// On lavapipe a loop left rolled cost 25% to 40% of the AO pass (NIR unrolls a loop only when its
// body is small, and a slice of samples is not). Past UNROLL_BUDGET the slices stay a loop, and
// so do their steps past SLICE_LOOP_STEP_BUDGET (compile time); the bitmask's walk is a loop
// (tables.rs, `Unroll`).

const PI: f32 = 3.141592653589793;
// XeGTAO: a sample nearer than 1.3 px would only see the centre texel.
const PIXEL_TOO_CLOSE: f32 = 1.3;

// What every slice and step of one pixel reads.
struct SliceSetup {
    centre: vec2<f32>,
    size: vec2<i32>,
    p: vec3<f32>,
    n: vec3<f32>,
    // Toward the camera along the pixel's ray (orthographic cameras too).
    view_vec: vec3<f32>,
    // The pixel's ray, and how it moves per pixel in x and y.
    ray0: ViewRay,
    ray_dx: ViewRay,
    ray_dy: ViewRay,
    falloff_mul: f32,
    falloff_add: f32,
    // The radius in pixels, and the nearest step (PIXEL_TOO_CLOSE) as a fraction of it.
    radius_px: f32,
    min_s: f32,
    noise: SliceNoise,
}

fn slice_setup(px: vec2<i32>, size: vec2<i32>, p: vec3<f32>, n: vec3<f32>) -> SliceSetup {
    let sizef = vec2<f32>(size);
    let centre = vec2<f32>(px) + 0.5;
    // Ray points move affinely with the pixel at a fixed depth (inv_proj's w depends on depth
    // only, for perspective and orthographic projections alike), so one pixel's differences
    // give every sample's ray without a matrix product per sample.
    let ray0 = ViewRay(view_position(centre, RAY_NEAR_DEPTH, sizef), view_position(centre, RAY_FAR_DEPTH, sizef));
    let ray_dx = ViewRay(view_position(centre + vec2<f32>(1.0, 0.0), RAY_NEAR_DEPTH, sizef) - ray0.a,
                         view_position(centre + vec2<f32>(1.0, 0.0), RAY_FAR_DEPTH, sizef) - ray0.b);
    let ray_dy = ViewRay(view_position(centre + vec2<f32>(0.0, 1.0), RAY_NEAR_DEPTH, sizef) - ray0.a,
                         view_position(centre + vec2<f32>(0.0, 1.0), RAY_FAR_DEPTH, sizef) - ray0.b);
    let effect_radius = params.radius * params.radius_multiplier;
    let falloff_range = params.falloff_range * effect_radius;
    let falloff_from = effect_radius * (1.0 - params.falloff_range);
    let radius_px = effect_radius * pixels_per_unit(p, sizef);
    return SliceSetup(
        centre, size, p, n, normalize(ray0.a - ray0.b), ray0, ray_dx, ray_dy,
        -1.0 / falloff_range, falloff_from / falloff_range + 1.0,
        radius_px, PIXEL_TOO_CLOSE / radius_px, slice_noise(px),
    );
}

// Nothing to search when the radius projects to less than a pixel (or overflows).
fn slices_reach(g: SliceSetup) -> bool {
    return g.radius_px >= PIXEL_TOO_CLOSE && g.radius_px < 1e30;
}

// One slice's direction.
struct SliceDirection {
    // Pixel space, radius_px long.
    omega: vec2<f32>,
    // The direction made orthogonal to the view vector.
    ortho_dir: vec3<f32>,
    // How the sample's ray moves per unit of s along +omega.
    ray_step: ViewRay,
}

fn slice_direction(g: SliceSetup, slice: u32) -> SliceDirection {
    let phi = (f32(slice) + 0.5) / f32(SLICES) * PI;
    let base = vec2<f32>(cos(phi), sin(phi));
    // Turned by the noise; pixel rows run down the image (ROWS_DOWN = 1) or, with bottom-left
    // origin, up it (-1).
    let dir = rotate2(base, g.noise.rotation);
    let omega = vec2<f32>(dir.x, -ROWS_DOWN * dir.y) * g.radius_px;
    let direction_vec = vec3<f32>(dir, 0.0);
    let ortho_dir = direction_vec - dot(direction_vec, g.view_vec) * g.view_vec;
    let ray_step = ViewRay(g.ray_dx.a * omega.x + g.ray_dy.a * omega.y, g.ray_dx.b * omega.x + g.ray_dy.b * omega.y);
    return SliceDirection(omega, ortho_dir, ray_step);
}

// How far along omega a step's samples lie (a fraction of the radius): XeGTAO's distribution
// and per-step jitter, the golden ratio walking the noise through the steps. No snapping to
// texel centres (XeGTAO snaps): the kernels rebuild the surface point on the slice line from
// the texel's tangent plane (slice_surface).
fn step_distance(g: SliceSetup, slice: u32, step: u32) -> f32 {
    let step_noise = fract(g.noise.jitter + f32(slice + step * STEPS) * 0.6180339887498949);
    return pow((f32(step) + step_noise) / f32(STEPS), params.sample_distribution_power) + g.min_s;
}

// The ray through the sample at s along omega (negative s: the other side).
fn sample_ray(g: SliceSetup, d: SliceDirection, s: f32) -> ViewRay {
    return ViewRay(g.ray0.a + d.ray_step.a * s, g.ray0.b + d.ray_step.b * s);
}

// What a slice sample at the pixel-space point `pixel` meets (`ray` passes through it), seen
// from the centre p: its texel, the surface point s, s - p and its length, and whether the
// sample says anything (`seen`). Every case is a select, not an early return: llvmpipe runs both
// sides of a branch anyway, and the branches cost the gtao-low AO pass 3% to 4% (lavapipe, one
// run each way; on a GPU a warp whose samples all miss no longer skips the normal load). What a
// missed sample computes (infinite or NaN) must not be used unless `seen`.
struct SliceHit {
    t: vec2<i32>,
    s: vec3<f32>,
    delta: vec3<f32>,
    dist: f32,
    seen: bool,
}

fn slice_hit(pixel: vec2<f32>, ray: ViewRay, size: vec2<i32>, p: vec3<f32>) -> SliceHit {
    // NaN positions: nothing; off screen: the edge texel's surface (sample_texel).
    let finite = sample_is_finite(pixel);
    let t = sample_texel(select(vec2<f32>(0.0), pixel, finite), size);
    // The surface point on the slice itself, not at the texel centre: a centre off the slice
    // line sees the plane from a little aside, which reads as a horizon above the tangent.
    let on_ray = slice_surface(t, pixel, ray, size);
    let s = on_ray.xyz;
    let delta = s - p;
    let dist = length(delta);
    // Sky, or the texel cannot tell what the slice ray meets (a pixel spanning tens of degrees,
    // a ray far past the screen edge): nothing there. A sample on the centre texel has no
    // direction (tiny radii).
    let seen = finite && on_ray.w != 0.0 && dist > 1e-30 * max(1.0, abs(p.z));
    return SliceHit(t, s, delta, dist, seen);
}
