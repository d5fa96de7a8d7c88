//! The outputs an engine consumes, on the real drivers, each against what it must equal: the AO
//! alone (`output: Visibility`) against the factor the composite multiplies the color by,
//! multi-bounce against the GTAO paper's fit computed here, bent normals against the
//! ray-traced reference's bent normal, and the reduced AO texels that carry their view z against
//! the reduced normal texture they stand in for (and, for the edge-aware denoiser, the z the depth
//! gives).

use crate::common;

use common::invariants;
use ssaogen::gpu::{self, Language, Rendered};
use ssaogen::metrics;
use ssaogen::reference;
use ssaogen::render::{self, Emitted, Gpus};
use ssaogen::scene::{GBuffer, Scene};
use ssaogen::variant::{
    matrix, Ao, AoTexel, Bleed, Blur, Count, KnobId, Luminance, Method, MultiBounce, Named, Noise, Output, Params,
    Resolution, Variant,
};

/// Scenes with creases, a box and sky.
const SCENES: [&str; 3] = ["scenes/crease_corner.ron", "scenes/cornell.ron", "scenes/hard/sky.ron"];
/// Small enough for every method on every scene; large enough for the radii to span pixels; odd, so
/// that the reduced textures (49, 25) and the box blur's half-width row sums end in a half pair.
const SIZE: u32 = 97;

fn named(ao: Ao) -> Named {
    let variant = Variant { ao: Some(ao), params: Params::default() };
    Named { name: matrix::matrix_name(&variant), variant }
}

struct Bench {
    ctx: ssaogen::context::Context,
    gpus: Gpus,
    scratch: tempfile::TempDir,
    scenes: Vec<(Scene, GBuffer)>,
}

impl Bench {
    fn new(scenes: &[&str]) -> Bench {
        let scenes = scenes
            .iter()
            .map(|p| {
                let scene = Scene::load(&common::root().join(p)).unwrap_or_else(|e| panic!("{e}"));
                let g = GBuffer::render_at(&scene, SIZE, SIZE);
                (scene, g)
            })
            .collect();
        Bench {
            ctx: common::context(),
            gpus: Gpus::software(),
            scratch: render::scratch_dir("outputs").unwrap(),
            scenes,
        }
    }

    /// Renders `named` in WGSL on every scene, checking the invariants of each render.
    fn run(&self, named: &Named, failures: &mut Vec<String>) -> Vec<Rendered> {
        let gpu = self.gpus.get(Language::Wgsl.api()).unwrap_or_else(|e| panic!("{e}"));
        let emitted = Emitted::write(&self.ctx.composer, named, self.scratch.path()).unwrap_or_else(|e| panic!("{e}"));
        let shaders = Language::Wgsl.load(gpu, &emitted.dir, &emitted.layout).unwrap_or_else(|e| panic!("{e}"));
        self.scenes
            .iter()
            .map(|(scene, g)| {
                let inputs = render::inputs(scene, g, Default::default());
                let r =
                    gpu::run(gpu, &shaders, &emitted.layout, &inputs).unwrap_or_else(|e| panic!("{}: {e}", named.name));
                let label = format!("{}/{}", named.name, common::stem(&scene.path));
                let bleed = invariants::bleed_bound(&named.variant, &scene.desc.knobs, g);
                failures.extend(invariants::check(&label, g, &r, bleed));
                r
            })
            .collect()
    }
}

/// At half and quarter resolution a variant without bleed stores each AO texel's view z for the
/// upsample; with bleed the upsample reads the z in the reduced normal texture's w, which
/// downsample_normal fills from the same reduced G-buffer. The occlusion is the same, so both
/// must upsample it alike: a z 2% off moves the upsampled AO by up to 0.11 here.
#[test]
fn reduced_texels_with_their_view_z_upsample_as_the_reduced_normals_do() {
    let bench = Bench::new(&SCENES);
    let mut failures = Vec::new();
    let taps = matrix::methods()[0];
    let cases = [taps, matrix::HORIZON, matrix::BITMASK]
        .into_iter()
        .flat_map(|m| [(m, Blur::Box4x4, Resolution::Half), (m, Blur::Box4x4, Resolution::Quarter)])
        .chain([(matrix::HORIZON, Blur::Bilateral13, Resolution::Half)]);
    for (method, blur, resolution) in cases {
        let view_z = named(Ao { blur, resolution, ..Ao::plain(method) });
        let reduced_normals = named(Ao { bleed: Bleed::OneBounce, ..view_z.variant.ao.unwrap() });
        assert_eq!(view_z.variant.ao.unwrap().ao_texel(), AoTexel::OcclusionWithViewZ, "{}", view_z.name);
        // The box blur adds the same taps in two passes here and in one in the bleed twin.
        same_occlusion_as_the_bleed_twin(&bench, &view_z, &reduced_normals, 1e-6, &mut failures);
    }
    assert!(failures.is_empty(), "{} failures:\n{}", failures.len(), failures.join("\n"));
}

/// Without bleed the box blur runs in two passes (row sums, then column sums); the bleed twin
/// keeps the one-pass 4x4 loop. The same taps and weights added in another order: the blurred
/// occlusion must agree to rounding, at full resolution (the sky-flag texel) as at half
/// (reduced_texels_with_their_view_z_upsample_as_the_reduced_normals_do).
#[test]
fn two_pass_box_blur_is_the_one_pass_mean() {
    let bench = Bench::new(&SCENES);
    let mut failures = Vec::new();
    for method in [matrix::methods()[0], matrix::HORIZON, matrix::BITMASK] {
        let two_pass = named(Ao { blur: Blur::Box4x4, ..Ao::plain(method) });
        let one_pass = named(Ao { bleed: Bleed::OneBounce, ..two_pass.variant.ao.unwrap() });
        assert!(two_pass.variant.ao.unwrap().blur_by_rows(), "{}", two_pass.name);
        assert!(!one_pass.variant.ao.unwrap().blur_by_rows(), "{}", one_pass.name);
        same_occlusion_as_the_bleed_twin(&bench, &two_pass, &one_pass, 1e-6, &mut failures);
    }
    assert!(failures.is_empty(), "{} failures:\n{}", failures.len(), failures.join("\n"));
}

/// The edge-aware denoiser weighs its taps by their view z: stored in the AO texel without bleed
/// (at full resolution too), computed from the depth with it (texel/no_view_z.wgsl's view_z_at,
/// the AO pass's own expression). Both must weigh alike, at full and reduced resolution.
#[test]
fn edge_aware_denoiser_weighs_stored_and_computed_view_z_alike() {
    let bench = Bench::new(&SCENES);
    let mut failures = Vec::new();
    for method in [matrix::methods()[0], matrix::HORIZON, matrix::BITMASK] {
        for resolution in [Resolution::Full, Resolution::Half] {
            let ao = Ao { noise: Noise::HilbertR2, blur: Blur::EdgeAware3x3, resolution, ..Ao::plain(method) };
            let stored = named(ao);
            let computed = named(Ao { bleed: Bleed::OneBounce, ..ao });
            assert_eq!(ao.ao_texel(), AoTexel::OcclusionWithViewZ, "{}", stored.name);
            same_occlusion_as_the_bleed_twin(&bench, &stored, &computed, 1e-6, &mut failures);
        }
    }
    assert!(failures.is_empty(), "{} failures:\n{}", failures.len(), failures.join("\n"));
}

/// `a` and its bleed twin `b`: the AO pass's occlusion identical, the final AO within `budget`.
fn same_occlusion_as_the_bleed_twin(bench: &Bench, a: &Named, b: &Named, budget: f32, failures: &mut Vec<String>) {
    let runs_a = bench.run(a, failures);
    let runs_b = bench.run(b, failures);
    for (((scene, _), ra), rb) in bench.scenes.iter().zip(&runs_a).zip(&runs_b) {
        let label = format!("{}/{}", a.name, common::stem(&scene.path));
        if ra.ao_raw != rb.ao_raw {
            failures.push(format!("{label}: the AO pass's occlusion differs from the bleed variant's"));
        }
        let worst = ra.ao.iter().zip(&rb.ao).map(|(x, y)| (x - y).abs()).fold(0.0f32, f32::max);
        if !(worst <= budget) {
            failures.push(format!("{label}: final AO {worst:e} from the bleed variant's"));
        }
    }
}

/// The GTAO paper's multi-bounce fit, clamped to 1 as the shader does.
fn multi_bounce(visibility: f32, albedo: f32) -> f32 {
    let albedo = albedo.clamp(0.0, 1.0);
    let (a, b, c) = (2.0404 * albedo - 0.3324, -4.7951 * albedo + 0.6417, 2.7552 * albedo + 0.6903);
    (((visibility * a + b) * visibility + c) * visibility).max(visibility).min(1.0)
}

/// Every method (the horizon method with bent normals too), luminance off and on.
fn methods() -> Vec<(Method, Luminance)> {
    let bent = Method::Horizon { slices: Count(2), steps: Count(2), bent_normals: true };
    let methods = matrix::methods().into_iter().chain([bent]);
    methods.enumerate().map(|(i, m)| (m, matrix::LUMINANCES[i % 2])).collect()
}

#[test]
fn visibility_output_is_what_the_composite_multiplies_the_color_by() {
    let bench = Bench::new(&SCENES);
    let mut failures = Vec::new();
    for (method, luminance) in methods() {
        let composite = named(Ao { blur: Blur::Box4x4, luminance, ..Ao::plain(method) });
        let visibility = named(Ao { output: Output::Visibility, ..composite.variant.ao.unwrap() });
        let with_color = bench.run(&composite, &mut failures);
        let alone = bench.run(&visibility, &mut failures);
        for (((scene, g), c), v) in bench.scenes.iter().zip(&with_color).zip(&alone) {
            let label = format!("{}/{}", visibility.name, common::stem(&scene.path));
            if c.ao != v.ao || c.bent_normal != v.bent_normal {
                failures.push(format!("{label}: the AO passes differ from the composite's"));
            }
            let worst = (0..g.color.len())
                .flat_map(|i| (0..3).map(move |k| (i, k)))
                .map(|(i, k)| (c.final_color[i][k] - g.color[i][k] * v.final_color[i][0]).abs())
                .fold(0.0f32, f32::max);
            if !(worst <= 1e-6) {
                failures.push(format!("{label}: color * visibility is {worst:e} from the composite"));
            }
        }
    }
    assert!(failures.is_empty(), "{} failures:\n{}", failures.len(), failures.join("\n"));
}

#[test]
fn multi_bounce_follows_the_gtao_fit_per_channel() {
    let bench = Bench::new(&SCENES);
    let mut failures = Vec::new();
    for (method, luminance) in methods() {
        // The fit is of the visibility, before luminance modulation changes it.
        let luminance = if luminance == Luminance::Modulate { Luminance::Off } else { luminance };
        let plain = Ao { output: Output::Visibility, noise: Noise::Rotation4x4, luminance, ..Ao::plain(method) };
        let bounced = named(Ao { multi_bounce: MultiBounce::Gtao, ..plain });
        let composite = named(Ao { output: Output::Composite, ..bounced.variant.ao.unwrap() });
        let without = bench.run(&named(plain), &mut failures);
        let with = bench.run(&bounced, &mut failures);
        let colored = bench.run(&composite, &mut failures);
        for ((((scene, g), w), b), c) in bench.scenes.iter().zip(&without).zip(&with).zip(&colored) {
            let label = format!("{}/{}", bounced.name, common::stem(&scene.path));
            let (mut fit, mut alpha, mut color) = (0.0f32, 0.0f32, 0.0f32);
            for i in 0..g.color.len() {
                let v = w.final_color[i][0];
                alpha = alpha.max((b.final_color[i][3] - v).abs());
                for k in 0..3 {
                    let expected = multi_bounce(v, g.albedo[i][k]);
                    fit = fit.max((b.final_color[i][k] - expected).abs());
                    color = color.max((c.final_color[i][k] - g.color[i][k] * expected).abs());
                }
            }
            // f32 evaluation order of the cubic: a few ulps of values below 1.
            if !(fit <= 1e-5 && alpha == 0.0 && color <= 1e-5) {
                failures.push(format!(
                    "{label}: max |output - fit| {fit:e}, |alpha - visibility| {alpha:e}, |composite - color * fit| {color:e}"
                ));
            }
        }
    }
    assert!(failures.is_empty(), "{} failures:\n{}", failures.len(), failures.join("\n"));
}

#[test]
fn bent_normals_lean_toward_the_open_directions_of_the_reference() {
    // The reference bent normal is the mean unoccluded direction of the reference's rays. Where
    // geometry occludes, GTAO's bent normal must be nearer to it than the plain normal is (what
    // an engine without bent normals uses).
    let bench = Bench::new(&SCENES[..2]);
    let mut failures = Vec::new();
    let mut report = String::new();
    let bent = named(Ao {
        noise: Noise::Rotation4x4,
        blur: Blur::Box4x4,
        output: Output::Visibility,
        ..Ao::plain(Method::Horizon { slices: Count(3), steps: Count(3), bent_normals: true })
    });
    let renders = bench.run(&bent, &mut failures);
    for ((scene, g), r) in bench.scenes.iter().zip(&renders) {
        let radius = render::knob_on(scene, &bent.variant, KnobId::radius);
        let truth = reference::reference_bent_normals(scene, g, Some(radius), 256, reference::DEFAULT_SEED);
        let mask: Vec<bool> = (0..g.depth.len()).map(|i| !g.is_sky(i)).collect();
        let normals: Vec<[f32; 3]> = g.normal.iter().map(|n| [n[0], n[1], n[2]]).collect();
        let error = metrics::masked_angle_error(&r.bent_normal, &truth, &mask);
        let plain = metrics::masked_angle_error(&normals, &truth, &mask);
        let name = common::stem(&scene.path);
        report.push_str(&format!(
            "{name}: bent normal {:.2} deg mean ({:.2} p95), plain normal {:.2} deg mean\n",
            error.mean_degrees, error.p95_degrees, plain.mean_degrees
        ));
        if error.undefined > 0 || !(error.mean_degrees < plain.mean_degrees) {
            failures.push(format!(
                "{name}: bent normal {:.2} deg from the reference, the plain normal {:.2} ({} undefined)",
                error.mean_degrees, plain.mean_degrees, error.undefined
            ));
        }
    }
    println!("bent normals against the reference (256 rays per pixel, {SIZE}x{SIZE}):\n{report}");
    assert!(failures.is_empty(), "{} failures:\n{}", failures.len(), failures.join("\n"));
}

#[test]
fn outputs_run_and_agree_in_every_language() {
    // One variant per output choice and method family: the AO alone, multi-bounce through both
    // outputs, and bent normals at half resolution through the blur and upsample.
    let bench = Bench::new(&SCENES[2..]);
    let (scene, g) = &bench.scenes[0];
    let inputs = render::inputs(scene, g, Default::default());
    let variants: Vec<Named> =
        matrix::outputs().into_iter().enumerate().filter(|(i, _)| i % 4 == 0).map(|(_, n)| n).collect();
    assert!(variants.iter().any(|n| n.variant.ao.unwrap().method.bent_normals()), "no bent normals in the sample");
    let mut failures = Vec::new();
    for named in &variants {
        let emitted =
            Emitted::write(&bench.ctx.composer, named, bench.scratch.path()).unwrap_or_else(|e| panic!("{e}"));
        let results = render::run_languages(&bench.gpus, &emitted, &inputs, &Language::ALL)
            .unwrap_or_else(|e| panic!("{}: {e}", named.name));
        let bleed = invariants::bleed_bound(&named.variant, &scene.desc.knobs, g);
        for (language, r) in &results {
            failures.extend(invariants::check(&format!("{} ({})", named.name, language.name()), g, r, bleed));
        }
        let agreement = render::Agreement::of(&results, &emitted.layout).expect("five results");
        failures.extend(common::disagreements(&named.name, &agreement));
    }
    assert!(failures.is_empty(), "{} failures:\n{}", failures.len(), failures.join("\n"));
}
