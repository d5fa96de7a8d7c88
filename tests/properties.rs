//! Property tests: random valid variants (every structural choice, counts and knob values drawn
//! over their whole allowed ranges, ends included) on random small scenes (a few spheres and
//! boxes, a random perspective or orthographic camera), rendered at 32x32 in WGSL on lavapipe.
//! Every render must pass the same checks as the hard cases (tests/common/invariants.rs).
//! Failing seeds are kept in proptest-regressions/properties.txt and replayed first.

use crate::common;

use std::cell::Cell;
use std::collections::BTreeMap;
use std::path::Path;
use std::time::Instant;

use proptest::prelude::*;
use proptest::test_runner::{Config, FileFailurePersistence, TestCaseError};

use common::invariants;
use ssaogen::gpu::{self, Language};
use ssaogen::render::{self, Emitted, Gpus};
use ssaogen::scene::{Camera, Degenerate, GBuffer, Light, Object, Scene, SceneDesc};
use ssaogen::variant::{KnobId, Named, Variant, KNOBS};

/// Enough cases to cover every structural pair many times over; ~0.07 s each on 2 cores.
const CASES: u32 = 500;

/// A knob value: either end of its range, its default, uniform over the range, or log-uniform
/// (so that 1e-4..1e4 ranges see every decade).
fn knob_value(id: KnobId) -> BoxedStrategy<f32> {
    let info = id.info();
    let (lo, hi) = (info.min, info.max);
    let log_lo = if lo > 0.0 { lo.ln() } else { (1e-6f32).ln() };
    prop_oneof![
        1 => Just(lo),
        1 => Just(hi),
        1 => Just(info.default),
        3 => lo..=hi,
        3 => (log_lo..=hi.ln()).prop_map(move |l| l.exp().clamp(lo, hi)),
    ]
    .boxed()
}

fn count(min: u32, max: u32) -> BoxedStrategy<u32> {
    prop_oneof![1 => Just(min), 1 => Just(max), 3 => min..=max].boxed()
}

/// A variant as RON text, parsed like a user's file; then random values for the knobs it reads.
fn variant() -> impl Strategy<Value = Variant> {
    let pick = |xs: &'static [&'static str]| proptest::sample::select(xs);
    // The method: a per-tap kernel with a per-tap formula, the horizon or the bitmask method.
    let tap_kernel = prop_oneof![
        Just("CrytekSphere".to_owned()),
        count(1, 64).prop_map(|n| format!("Hemisphere(samples: {n})")),
        count(1, 8).prop_map(|n| format!("ScreenAxes(steps: {n})")),
    ];
    let method = prop_oneof![
        3 => (tap_kernel, pick(&["Seed", "Mendez", "DepthCompare"]))
            .prop_map(|(kernel, formula)| format!("Taps(kernel: {kernel}, formula: {formula})")),
        1 => (count(1, 16), count(1, 16)).prop_map(|(s, t)| format!("Horizon(slices: {s}, steps: {t})")),
        1 => (count(1, 16), count(1, 16)).prop_map(|(s, t)| format!("Bitmask(slices: {s}, steps: {t})")),
    ];
    (
        method,
        pick(&["Off", "Rotation4x4", "HilbertR2"]),
        pick(&["Off", "Box4x4", "Bilateral13", "EdgeAware3x3"]),
        pick(&["Off", "OneBounce"]),
        pick(&["Off", "Modulate"]),
        pick(&["Full", "Half"]),
        pick(&["F32", "F16"]),
    )
        .prop_flat_map(|(method, noise, blur, bleed, luminance, resolution, precision)| {
            let text = format!(
                "(ao: {method}, noise: {noise}, blur: {blur}, bleed: {bleed}, \
                 luminance: {luminance}, resolution: {resolution}, precision: {precision})"
            );
            let base = Variant::from_ron(&text, Path::new("random.ron")).unwrap_or_else(|e| panic!("{e}"));
            let knobs: Vec<KnobId> = base.knobs();
            let values: Vec<BoxedStrategy<f32>> = knobs.iter().map(|&k| knob_value(k)).collect();
            (Just(base), Just(knobs), values)
        })
        .prop_map(|(mut v, knobs, values)| {
            for (k, x) in knobs.into_iter().zip(values) {
                v.params.set(k, x);
            }
            v
        })
}

fn unit_dir() -> impl Strategy<Value = [f32; 3]> {
    // Elevation kept off the poles so `up = +Y` is never parallel to the view direction.
    (0.0f32..std::f32::consts::TAU, -1.45f32..1.45)
        .prop_map(|(az, el)| [el.cos() * az.cos(), el.sin(), el.cos() * az.sin()])
}

fn color() -> impl Strategy<Value = [f32; 3]> {
    [0.0f32..=1.0, 0.0f32..=1.0, 0.0f32..=1.0]
}

/// A few spheres and boxes around a target the camera looks at, sized relative to the
/// camera's distance so that they are usually (not always) in view.
fn scene() -> impl Strategy<Value = SceneDesc> {
    let camera = (
        any::<bool>(),
        unit_dir(),
        -1.0f32..=2.0, // log10 of the camera's distance to the target
        -3.0f32..=0.0, // log10 of near as a fraction of that distance
        0.3f32..=6.0,  // log10 of far / distance
        prop_oneof![Just(1.0f32), Just(179.0), 1.0f32..179.0],
        0.1f32..=3.0, // orthographic view height, in units of the distance
    );
    let object =
        (0u8..3, [-1.0f32..=1.0, -1.0f32..=1.0, -1.0f32..=1.0], [0.02f32..=1.0, 0.02f32..=1.0, 0.02f32..=1.0], color());
    let degenerate = proptest::option::weighted(0.2, (0u32..=20, 0u32..=20));
    (camera, proptest::collection::vec(object, 1..=4), any::<bool>(), unit_dir(), degenerate).prop_map(
        |((ortho, dir, log_dist, log_near, log_far, fov, height), objects, floor, light, degenerate)| {
            let dist = 10f32.powf(log_dist);
            let position = dir.map(|c| c * dist);
            let near = dist * 10f32.powf(log_near) * 0.5;
            let far = dist * 10f32.powf(log_far);
            let camera = if ortho {
                Camera::Orthographic { position, target: [0.0; 3], up: [0.0, 1.0, 0.0], view_height: height * dist, near, far }
            } else {
                Camera::Perspective { position, target: [0.0; 3], up: [0.0, 1.0, 0.0], fov_y_degrees: fov, near, far }
            };
            let scale = 0.5 * dist;
            let mut objs: Vec<Object> = objects
                .into_iter()
                .map(|(kind, at, size, albedo)| {
                    let center = at.map(|c| c * scale);
                    let half = size.map(|s| s * scale * 0.5);
                    match kind {
                        0 => Object::Sphere { center, radius: half[0], albedo },
                        _ => Object::Box {
                            min: [center[0] - half[0], center[1] - half[1], center[2] - half[2]],
                            max: [center[0] + half[0], center[1] + half[1], center[2] + half[2]],
                            albedo,
                        },
                    }
                })
                .collect();
            if floor {
                objs.push(Object::Plane { point: [0.0, -0.5 * scale, 0.0], normal: [0.0, 1.0, 0.0], albedo: [0.8; 3] });
            }
            let desc = format!(
                "(camera: Perspective(position: (0, 1, 5), target: (0, 0, 0)), size: (32, 32), lights: [Directional(direction: ({}, {}, {}), intensity: 2)])",
                -light[0], -light[1].abs() - 0.1, -light[2]
            );
            let mut desc: SceneDesc = Scene::parse(&desc, Path::new("random.ron")).unwrap().desc;
            desc.camera = camera;
            desc.objects = objs;
            desc.degenerate = degenerate.map(|(z, n)| Degenerate { zero_normals_every: z, near_depth_every: n });
            desc
        },
    )
}

#[test]
fn random_variants_on_random_scenes_stay_finite_and_in_range() {
    let start = Instant::now();
    let ctx = common::context();
    let gpus = Gpus::software();
    let gpu = gpus.get(Language::Wgsl.api()).unwrap_or_else(|e| panic!("{e}"));
    let scratch = render::scratch_dir("properties").unwrap();
    let config = Config {
        cases: CASES,
        max_shrink_iters: 256,
        // Seeds found against a modified templates copy go elsewhere: they are no regressions
        // of the shipped templates (the useful ones are copied over by hand, with a comment).
        failure_persistence: Some(Box::new(FileFailurePersistence::Direct(
            match std::env::var_os("SSAOGEN_TEST_TEMPLATES") {
                None => "proptest-regressions/properties.txt",
                Some(_) => "target/proptest-guard-experiments.txt",
            },
        ))),
        ..Config::default()
    };
    if std::env::var_os("SSAOGEN_TEST_TEMPLATES").is_some()
        && !Path::new("target/proptest-guard-experiments.txt").exists()
    {
        // Start from the committed seeds, so that each guard's own seed is replayed.
        let _ = std::fs::copy("proptest-regressions/properties.txt", "target/proptest-guard-experiments.txt");
    }
    let mut runner = common::proptest_runner(config);
    let (runs, sky_only) = (Cell::new(0u32), Cell::new(0u32));
    let result = runner.run(&(variant(), scene()), |(variant, desc)| {
        runs.set(runs.get() + 1);
        let scene = Scene::from_desc(desc, Path::new("random.ron")).map_err(|e| TestCaseError::fail(e.to_string()))?;
        let named = Named { name: "random".to_owned(), variant };
        let emitted =
            Emitted::write(&ctx.composer, &named, scratch.path()).map_err(|e| TestCaseError::fail(e.to_string()))?;
        let shaders =
            Language::Wgsl.load(gpu, &emitted.dir, &emitted.layout).map_err(|e| TestCaseError::fail(e.to_string()))?;
        let g = GBuffer::render_at(&scene, 32, 32);
        if (0..g.depth.len()).all(|i| g.is_sky(i)) {
            sky_only.set(sky_only.get() + 1);
        }
        let inputs = render::inputs(&scene, &g, BTreeMap::new());
        let r = gpu::run(gpu, &shaders, &emitted.layout, &inputs).map_err(|e| TestCaseError::fail(e.to_string()))?;
        let bleed = invariants::bleed_bound(&named.variant, &BTreeMap::new(), &g);
        let failures = invariants::check("random", &g, &r, bleed);
        prop_assert!(failures.is_empty(), "{}\nvariant:\n{}", failures.join("\n"), named.variant.to_ron());
        Ok(())
    });
    let (runs, sky_only) = (runs.get(), sky_only.get());
    println!(
        "{runs} cases ({sky_only} all sky) in {:.1} s; knobs drawn over {} ranges",
        start.elapsed().as_secs_f64(),
        KNOBS.len()
    );
    if let Err(e) = result {
        panic!("{e}");
    }
    assert!(sky_only * 2 < runs, "most random scenes should show geometry: {sky_only} of {runs} were all sky");
}

/// The scene strategy keeps producing valid scenes (a bug there would hide behind fail()).
#[test]
fn random_scenes_are_valid() {
    let mut runner = common::proptest_runner(Config { cases: 200, failure_persistence: None, ..Config::default() });
    runner
        .run(&scene(), |desc| {
            let light = matches!(desc.lights.first(), Some(Light::Directional { .. }));
            prop_assert!(light);
            Scene::from_desc(desc, Path::new("random.ron")).map(|_| ()).map_err(|e| TestCaseError::fail(e.to_string()))
        })
        .unwrap_or_else(|e| panic!("{e}"));
}
