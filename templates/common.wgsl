// ssaogen common code: bindings, G-buffer access, view-space reconstruction and projection.
// Every other template builds on these functions. The `Params` struct and the constant
// tables (kernel_point, axis_at, noise_rotation_at) are generated per variant by src/compose/tables.rs.
//
// How depth and normals are stored is the variant's `inputs` choice: templates/input/ defines
// is_sky, view_position, depth_of_point, load_normal and their kin for each
// convention. Inputs are read with textureLoad only (no samplers), which keeps naga's HLSL free
// of its sampler heap and ports cleanly to Unity and Unreal.

@group(0) @binding(0) var<uniform> params: Params;
@group(0) @binding(1) var depth_tex: texture_2d<f32>;
@group(0) @binding(2) var normal_tex: texture_2d<f32>;
@group(0) @binding(3) var color_tex: texture_2d<f32>;
@group(0) @binding(4) var ao_tex: texture_2d<f32>;

// The view ray through a pixel-space point as two points on it (depths RAY_NEAR_DEPTH and
// RAY_FAR_DEPTH), so orthographic rays work too; differences of two are how a ray moves.
struct ViewRay {
    a: vec3<f32>,
    b: vec3<f32>,
}

// What a sample or a pass contributes: occlusion in [0, 1], one-bounce light and, with bent
// normals, a sum of unoccluded directions (view space; zero where none was found). `aofloat` is
// the variant's AO precision (f32, or f16 with `precision: F16`), set in the generated part.
// Convert f32 values to it with `aofloat(x)` and back with `ao_f32(x)`: the composer turns both
// into `(x)` in f32 variants and `ao_f32` into `f32` in f16 ones (compose::lower_precision).
struct Gathered {
    occlusion: aofloat,
    bleed: vec3<f32>,
    bent: vec3<f32>,
}

// A pixel's noise for the slice kernels (noise/*.wgsl): the turn of its slices (cos, sin) and the
// jitter of its steps in [0, 1).
struct SliceNoise {
    rotation: vec2<f32>,
    jitter: f32,
}

// A blur tap read from an AO texture (texel/*.wgsl load_ao_tap): weight 0 for sky.
struct AoTap {
    ao: Gathered,
    weight: f32,
}

fn nothing_gathered() -> Gathered {
    return Gathered(aofloat(0.0), vec3<f32>(0.0), vec3<f32>(0.0));
}

// v turned by the angle whose (cos, sin) is rot: how the noise turns a kernel's directions.
fn rotate2(v: vec2<f32>, rot: vec2<f32>) -> vec2<f32> {
    return vec2<f32>(rot.x * v.x - rot.y * v.y, rot.y * v.x + rot.x * v.y);
}

fn pixel_of(frag_coord: vec4<f32>) -> vec2<i32> {
    return vec2<i32>(floor(frag_coord.xy));
}

fn gbuffer_size() -> vec2<i32> {
    return vec2<i32>(textureDimensions(depth_tex));
}

fn in_image(px: vec2<i32>, size: vec2<i32>) -> bool {
    return all(px >= vec2<i32>(0)) && all(px < size);
}

// The texel whose surface a sample at a pixel-space point meets: the one it falls in, or off
// screen the nearest edge texel, whose surface continues past the edge. A clamp-to-edge depth
// sampler does the same in XeGTAO and LearnOpenGL's SSAO; the horizon, bitmask and DepthCompare
// samples then meet the edge texel's tangent plane along their own ray, so an open plane stays
// open past the edge (the Seed and Mendez formulas take the edge texel's centre, as a sampler would).
// Counting off-screen samples as unoccluded left the Cornell box's corners open (gtao-low-half:
// RMSE 0.365 against 0.223 at radius 2). Call it with a finite position only (sample_is_finite).
fn sample_texel(pixel: vec2<f32>, size: vec2<i32>) -> vec2<i32> {
    return vec2<i32>(clamp(floor(pixel), vec2<f32>(0.0), vec2<f32>(size - 1)));
}

// False for NaN and infinite sample positions (degenerate inputs): such samples count as
// unoccluded.
fn sample_is_finite(pixel: vec2<f32>) -> bool {
    return all(abs(pixel) < vec2<f32>(1e30));
}

// The stored depth of a pixel, in the variant's depth convention (templates/input/depth_*.wgsl).
fn load_depth(px: vec2<i32>) -> f32 {
    return textureLoad(depth_tex, px, 0).r;
}

// The NDC z the projection gives a view-space point.
fn ndc_z_of_point(q: vec3<f32>) -> f32 {
    let clip = params.proj * vec4<f32>(q, 1.0);
    return clip.z / clip.w;
}

// View-space position of a pixel-space point (pixel centres at +0.5) at an NDC z, through the
// inverse projection: perspective and orthographic alike. NDC_Y_SIGN (generated from `origin`
// and `ndc_y`) is 1 when NDC y grows up the pixel rows of a top-left image, else -1.
fn unproject(pixel: vec2<f32>, ndc_z: f32, size: vec2<f32>) -> vec3<f32> {
    let ndc = vec2<f32>(pixel.x / size.x * 2.0 - 1.0, NDC_Y_SIGN * (1.0 - pixel.y / size.y * 2.0));
    let h = params.inv_proj * vec4<f32>(ndc, ndc_z, 1.0);
    return h.xyz / h.w;
}

// A unit normal (the contract for float input) is used as stored; any other is renormalised,
// and a zero-length (or NaN) one falls back to facing the camera. Renormalised, a unit normal's
// last bits followed how the compiler rounded dot(n, n) (fused or not): GLSL and SPIR-V on Mesa
// differed in 2.5% of the pixels, and every tap built on n inherited it (issue 12). 1e-6 is 8
// f32 ulps of 1.
fn unit_normal(n: vec3<f32>) -> vec3<f32> {
    let len2 = dot(n, n);
    if !(len2 > 1e-12) {
        return vec3<f32>(0.0, 0.0, 1.0);
    }
    if abs(len2 - 1.0) <= 1e-6 {
        return n;
    }
    return n * inverseSqrt(len2);
}

// Pixel-space position (x, y) of a view-space point; z is 1 when the point lies in front of
// the camera and 0 when it does not (its projection would be meaningless).
fn project_to_pixel(p: vec3<f32>, size: vec2<f32>) -> vec3<f32> {
    let clip = params.proj * vec4<f32>(p, 1.0);
    // Points on or behind the camera plane: w <= 0 would divide by zero or mirror the tap.
    if !(clip.w > 1e-30) {
        return vec3<f32>(0.0, 0.0, 0.0);
    }
    let ndc = clip.xy / clip.w;
    return vec3<f32>((ndc.x * 0.5 + 0.5) * size.x, (0.5 - NDC_Y_SIGN * ndc.y * 0.5) * size.y, 1.0);
}

// Pixels per view-space unit at p: a world radius projects smaller far away (Mendez, gamedev.net r2753).
fn pixels_per_unit(p: vec3<f32>, size: vec2<f32>) -> f32 {
    let w = (params.proj * vec4<f32>(p, 1.0)).w;
    return 0.5 * size.y * abs(params.proj[1][1]) / max(w, 1e-30);
}

// Where the view ray through a pixel-space point meets the tangent plane (p, n): the kernel
// point of a screen-space tap. Built from two depths so orthographic rays work too.
fn tangent_plane_point(pixel: vec2<f32>, size: vec2<f32>, p: vec3<f32>, n: vec3<f32>) -> vec3<f32> {
    return ray_meets_plane(view_position(pixel, RAY_NEAR_DEPTH, size), view_position(pixel, RAY_FAR_DEPTH, size), p, n);
}

// A ray grazes a plane when dot(dir, n) is at most GRAZING * |dir| (n unit): the cosine of the
// angle between the ray and the plane's normal. One rule for every ray/plane meeting.
const GRAZING: f32 = 1e-6;

// Where the view ray through the points a and b (RAY_NEAR_DEPTH, RAY_FAR_DEPTH) meets the plane (p, n).
fn ray_meets_plane(a: vec3<f32>, b: vec3<f32>, p: vec3<f32>, n: vec3<f32>) -> vec3<f32> {
    let dir = b - a;
    let denom = dot(dir, n);
    // Grazing rays (nearly parallel to the plane): keep the tap at the centre's depth. Selects,
    // not branches (see slice_hit, kernel/slices.wgsl).
    let grazing = !(abs(denom) > GRAZING * length(dir));
    return select(a + dir * (dot(p - a, n) / denom), vec3<f32>(a.xy * (p.z / a.z), p.z), grazing);
}

// The scene point a tap sees: where its view ray (through the pixel-space point `pixel`, which
// falls inside texel t or, off screen, past the edge beside it (sample_texel), and through the
// kernel point k) meets t's tangent plane (t's centre and
// normal), w = 1. Exact for planar surfaces, where the texel centre alone is up to half a pixel
// of depth slope off. The step is taken from k, a radius from the surface, not from the near
// plane 10-100 times farther: its rounding, which compilers do differently (fused or not), then
// stays at the few ulps of k instead of ~100.
// w = 0 (xyz the texel centre) where the plane meets the ray only far from the texel, behind the
// camera, or not at all: the texel then says nothing about that ray. That happens at grazing
// planes, and where one pixel spans tens of degrees (a field of view near 180, an 8192x1 image):
// comparing depths along the tap's ray and its texel centre's, that far apart, read an open floor
// as 30% occluded.
fn surface_at(pixel: vec2<f32>, size: vec2<f32>, k: vec3<f32>, texel_centre: vec3<f32>, texel_normal: vec3<f32>) -> vec4<f32> {
    let dir = view_position(pixel, RAY_FAR_DEPTH, size) - view_position(pixel, RAY_NEAR_DEPTH, size);
    let denom = dot(dir, texel_normal);
    let on_ray = k + dir * (dot(texel_centre - k, texel_normal) / denom);
    if !(abs(denom) > GRAZING * length(dir) && distance(on_ray, texel_centre) <= abs(texel_centre.z)) {
        return vec4<f32>(texel_centre, 0.0);
    }
    return vec4<f32>(on_ray, 1.0);
}

// For the horizon kernel's samples: where the view ray through a (depth 1) and b (depth 0.5)
// meets a texel's tangent plane, w = 1; w = 0 (xyz the texel centre) where that is far from the
// texel: the texel says nothing about that ray (see surface_at).
fn surface_on_ray(a: vec3<f32>, b: vec3<f32>, texel_centre: vec3<f32>, texel_normal: vec3<f32>) -> vec4<f32> {
    let on_ray = ray_meets_plane(a, b, texel_centre, texel_normal);
    let near = distance(on_ray, texel_centre) <= abs(texel_centre.z);
    return select(vec4<f32>(texel_centre, 0.0), vec4<f32>(on_ray, 1.0), near);
}

fn add_gathered(a: Gathered, b: Gathered) -> Gathered {
    return Gathered(a.occlusion + b.occlusion, a.bleed + b.bleed, a.bent + b.bent);
}

fn scale_gathered(a: Gathered, s: f32) -> Gathered {
    return Gathered(a.occlusion * aofloat(s), a.bleed * s, a.bent * s);
}

// The view-space z of texel px at depth `depth` in an image of `size` texels, 0 for sky (every
// visible point has z < 0): how the AO texels and the reduced normal texture's w store it.
fn view_z_or_sky(px: vec2<i32>, depth: f32, size: vec2<f32>) -> f32 {
    return select(view_position(vec2<f32>(px) + 0.5, depth, size).z, 0.0, is_sky(depth));
}
