//! Dawn, Chrome's WebGPU implementation, runs the WGSL: hosts/dawn/host.py (Python, dawn-python,
//! reading only the variant folder's reflection.json and WGSL and a G-buffer folder's
//! gbuffer.json and EXR files) against wgpu's run of the same files on the same folder, within
//! the language budget (render::LANGUAGE_MAX_ABS / LANGUAGE_MEAN_ABS). Both run the WGSL at the
//! precision reflection.json states (f16 too: Dawn gets the shader-f16 feature), so the budget is
//! the one for two languages at the same precision. Fails (never skips) without the host's
//! virtual environment, which scripts/test.sh makes.

use crate::common;

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};

use ssaogen::gpu::{Api, Language, Rendered};
use ssaogen::hosts::dawn;
use ssaogen::render::{self, Emitted, Gpus, LanguageDiff, LANGUAGE_MAX_ABS, LANGUAGE_MEAN_ABS};
use ssaogen::variant::{matrix, Named, Output, Precision};

fn run(args: &[&str]) {
    let out = common::ssaogen(common::root(), args);
    assert!(out.status.success(), "{}", common::describe(args, &out));
}

/// The matrix sample the WGSL tests run (matrix::sampled(), 330 variants, and outputs()) is
/// too slow through a second host within the suite's budget on 2 cores; this takes, in order,
/// for each method and each of full and reduced (half or quarter, as sampled() alternates them)
/// resolution x precision one variant of sampled(), its blur cycling with both (so each blur
/// meets each pair) and its noise, bleed and luminance spread over the full-f32 cells; then every
/// third of outputs() (each output x multi-bounce pair, bent normals in both outputs). 52
/// variants; the coverage is asserted below.
fn sample() -> Vec<Named> {
    let sampled = matrix::sampled();
    let pairs = [(true, Precision::F32), (false, Precision::F32), (true, Precision::F16), (false, Precision::F16)];
    let mut out = Vec::new();
    for (m, method) in matrix::methods().into_iter().enumerate() {
        for (p, &(full, precision)) in pairs.iter().enumerate() {
            let blur = matrix::BLURS[(m + p) % matrix::BLURS.len()];
            let cells: Vec<&Named> = sampled
                .iter()
                .filter(|n| {
                    let ao = n.variant.ao.unwrap();
                    ao.method == method
                        && ao.resolution.is_full() == full
                        && ao.precision == precision
                        && ao.blur == blur
                })
                .collect();
            assert!(!cells.is_empty(), "sampled() has no {method:?} full {full} {precision:?} {blur:?}");
            out.push(cells[(m * 3 + p) % cells.len()].clone());
        }
    }
    // Every third output variant, and every bent-normal one (which the step could miss).
    let outputs = matrix::outputs().into_iter().enumerate();
    out.extend(outputs.filter(|(i, n)| i % 3 == 0 || n.variant.ao.unwrap().method.bent_normals()).map(|(_, n)| n));
    out
}

#[test]
fn the_sample_covers_every_choice() {
    let s = sample();
    let seen = |f: &dyn Fn(&Named) -> String| s.iter().map(f).collect::<BTreeSet<String>>();
    let ao = |n: &Named| n.variant.ao.unwrap();
    let expect = |name: &str, got: BTreeSet<String>, want: Vec<String>| {
        let want: BTreeSet<String> = want.into_iter().collect();
        assert!(want.is_subset(&got), "the Dawn sample misses a {name}: has {got:?}, wants {want:?}");
    };
    expect(
        "method",
        seen(&|n| format!("{:?}", ao(n).method)),
        matrix::methods().iter().map(|m| format!("{m:?}")).collect(),
    );
    expect("blur", seen(&|n| format!("{:?}", ao(n).blur)), matrix::BLURS.iter().map(|b| format!("{b:?}")).collect());
    expect("noise", seen(&|n| format!("{:?}", ao(n).noise)), matrix::NOISES.iter().map(|b| format!("{b:?}")).collect());
    expect("bleed", seen(&|n| format!("{:?}", ao(n).bleed)), matrix::BLEEDS.iter().map(|b| format!("{b:?}")).collect());
    expect(
        "luminance",
        seen(&|n| format!("{:?}", ao(n).luminance)),
        matrix::LUMINANCES.iter().map(|b| format!("{b:?}")).collect(),
    );
    let methods = matrix::methods();
    let pairs: BTreeSet<String> = s
        .iter()
        .filter(|n| methods.contains(&ao(n).method))
        .map(|n| format!("{:?} {:?} {:?}", ao(n).method, ao(n).resolution.is_full(), ao(n).precision))
        .collect();
    assert_eq!(pairs.len(), methods.len() * 4, "every method at full and reduced resolution x precision");
    let resolutions = seen(&|n| format!("{:?} {:?}", ao(n).resolution, ao(n).precision));
    assert_eq!(resolutions.len(), matrix::RESOLUTIONS.len() * matrix::PRECISIONS.len(), "{resolutions:?}");
    let outputs = seen(&|n| format!("{:?} {:?}", ao(n).output, ao(n).multi_bounce));
    assert_eq!(outputs.len(), matrix::OUTPUTS.len() * matrix::MULTI_BOUNCES.len(), "{outputs:?}");
    let bent = seen(&|n| format!("{:?}", (ao(n).method.bent_normals(), ao(n).output)));
    for output in [Output::Composite, Output::Visibility] {
        assert!(bent.contains(&format!("{:?}", (true, output))), "no bent normals with {output:?}: {bent:?}");
    }
    let unique: BTreeSet<&str> = s.iter().map(|n| n.name.as_str()).collect();
    assert_eq!(unique.len(), s.len(), "the sample repeats a variant");
}

/// wgpu's WGSL run of `dir` on the folder, as `render --gbuffer` runs it (rows top first).
fn wgpu_run(gpus: &Gpus, dir: &Path, descriptor: &Path) -> Rendered {
    let folder = ssaogen::gbuffer_folder::Folder::load(descriptor).unwrap_or_else(|e| panic!("{e}"));
    let layout = ssaogen::gpu::Reflection::load(dir).unwrap();
    let knobs = folder.knobs_for(&layout.choices, &layout.variant).unwrap_or_else(|e| panic!("{e}"));
    let gpu = gpus.get(Api::Vulkan).unwrap_or_else(|e| panic!("{e}"));
    let mut r = ssaogen::gpu::run_dir(gpu, Language::Wgsl, dir, &folder.run_inputs(knobs))
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()));
    if folder.inputs.origin == ssaogen::variant::Origin::BottomLeft {
        render::rows_top_first(&mut r);
    }
    // The host writes visibility (1 - occlusion) and the reader turns it back: the same two f32
    // steps here, so that equal results stay bit for bit equal.
    r.ao = render::visibility(&render::visibility(&r.ao));
    r.ao_raw = render::visibility(&render::visibility(&r.ao_raw));
    r
}

/// Every (variant folder, descriptor) through both hosts; one line per case outside the budget.
fn compare(cases: &[(String, PathBuf, PathBuf)]) -> Vec<String> {
    let jobs: Vec<(&Path, &Path)> = cases.iter().map(|(_, v, d)| (v.as_path(), d.parent().unwrap())).collect();
    let started = std::time::Instant::now();
    let from_dawn = dawn::run_batch(&jobs).unwrap_or_else(|e| panic!("{e}"));
    let dawn_seconds = started.elapsed().as_secs_f32();
    let gpus = Gpus::software();
    let mut failures = Vec::new();
    let (mut worst_max, mut worst_mean, mut identical) = (0.0f32, 0.0f32, 0);
    for ((name, dir, descriptor), d) in cases.iter().zip(&from_dawn) {
        let w = wgpu_run(&gpus, dir, descriptor);
        assert_eq!((d.width, d.height, d.ao_raw_size), (w.width, w.height, w.ao_raw_size), "{name}: sizes");
        assert!(d.adapter.contains("llvmpipe"), "{name}: Dawn ran on `{}`, not lavapipe", d.adapter);
        let diff = LanguageDiff::of(Language::Wgsl, d, Language::Wgsl, &w);
        let parts = [&diff.ao, &diff.ao_rgb, &diff.color];
        worst_max = parts.iter().map(|p| p.max_abs).fold(worst_max, f32::max);
        worst_mean = parts.iter().map(|p| p.mean_abs).fold(worst_mean, f32::max);
        let bits = |a: &[f32], b: &[f32]| a.iter().zip(b).all(|(x, y)| x.to_bits() == y.to_bits());
        if bits(&d.ao, &w.ao) && bits(bytemuck::cast_slice(&d.final_color), bytemuck::cast_slice(&w.final_color)) {
            identical += 1;
        }
        if !diff.within(LANGUAGE_MAX_ABS, LANGUAGE_MEAN_ABS) {
            failures.push(format!("{name}: Dawn vs wgpu beyond the language budget: {}", diff.figures()));
        }
    }
    println!(
        "Dawn vs wgpu, {} runs (Dawn {dawn_seconds:.1} s): worst max |diff| {worst_max:.3e}, worst mean {worst_mean:.3e}; \
         {identical} bit-identical in AO and output",
        cases.len()
    );
    failures
}

/// Every committed preset folder (generated/, as a user takes it) and the sample above, on one
/// canonical G-buffer folder that `gbuffer --exr` writes.
#[test]
fn dawn_runs_every_preset_and_the_matrix_sample_as_wgpu_does() {
    let tmp = tempfile::Builder::new().prefix("dawn-host-").tempdir_in(env!("CARGO_TARGET_TMPDIR")).unwrap();
    let folder = tmp.path().join("folder");
    run(&["gbuffer", "--scene", "scenes/cornell.ron", "--size", "64x64", "--exr", "--out", folder.to_str().unwrap()]);
    let descriptor = folder.join("gbuffer.ron");
    let mut cases = Vec::new();
    let mut presets = 0;
    for entry in std::fs::read_dir(common::root().join("generated")).unwrap() {
        let dir = entry.unwrap().path();
        if dir.join("reflection.json").is_file() {
            cases.push((common::stem(&dir), dir, descriptor.clone()));
            presets += 1;
        }
    }
    assert!(presets >= 12, "generated/ lost presets: {presets}");
    let ctx = common::context();
    let emitted = tmp.path().join("variants");
    for named in sample() {
        let e = Emitted::write(&ctx.composer, &named, &emitted).unwrap_or_else(|e| panic!("{}: {e}", named.name));
        cases.push((named.name.clone(), e.dir, descriptor.clone()));
    }
    cases.sort_by(|a, b| a.0.cmp(&b.0));
    let failures = compare(&cases);
    assert!(failures.is_empty(), "{} failures:\n{}", failures.len(), failures.join("\n"));
}

/// The input conventions: each tests/gbuffer_folders/*.ron case (profiles, linear depth,
/// octahedral and reconstructed normals, bottom-left rows) written by `gbuffer --exr` and run
/// through both hosts; Dawn knows the convention from reflection.json and gbuffer.json only.
#[test]
fn dawn_runs_every_input_convention_as_wgpu_does() {
    let tmp = tempfile::Builder::new().prefix("dawn-conventions-").tempdir_in(env!("CARGO_TARGET_TMPDIR")).unwrap();
    let ctx = common::context();
    let files = common::files(&common::root().join("tests/gbuffer_folders"), "ron");
    assert!(files.len() >= 5, "tests/gbuffer_folders/ lost cases: {files:?}");
    let mut cases = Vec::new();
    let mut origins = BTreeSet::new();
    for file in files {
        let name = common::stem(&file);
        let options = ron::Options::default().with_default_extension(ron::extensions::Extensions::IMPLICIT_SOME);
        let case: crate::gbuffer_folders::Case = options.from_str(&std::fs::read_to_string(&file).unwrap()).unwrap();
        let at = |p: &str| tmp.path().join(&name).join(p);
        std::fs::create_dir_all(at("")).unwrap();
        std::fs::write(at("variant.ron"), &case.variant).unwrap();
        let folder = at("folder");
        let variant_file = at("variant.ron").to_str().unwrap().to_owned();
        let extra: Vec<String> = case.gbuffer.iter().map(|a| a.replace("[VARIANT]", &variant_file)).collect();
        let mut write =
            vec!["gbuffer", "--scene", &case.scene, "--size", &case.size, "--exr", "--out", folder.to_str().unwrap()];
        write.extend(extra.iter().map(String::as_str));
        run(&write);
        let variant = ssaogen::variant::Variant::from_ron(&case.variant, &file).unwrap();
        origins.insert(format!("{:?}", variant.ao.unwrap().inputs.origin));
        let named = Named { name: name.clone(), variant };
        let e = Emitted::write(&ctx.composer, &named, &at("variant")).unwrap_or_else(|e| panic!("{name}: {e}"));
        cases.push((name, e.dir, folder.join("gbuffer.ron")));
    }
    assert_eq!(origins.len(), 2, "the cases cover both origins: {origins:?}");
    let failures = compare(&cases);
    assert!(failures.is_empty(), "{} failures:\n{}", failures.len(), failures.join("\n"));
}

/// Bad input is exit 2 naming the file, before Dawn starts: a folder without gbuffer.json, a
/// reflection.json of another schema, a folder whose convention the variant does not read.
#[test]
fn the_host_refuses_bad_input() {
    let tmp = tempfile::Builder::new().prefix("dawn-bad-").tempdir_in(env!("CARGO_TARGET_TMPDIR")).unwrap();
    let at = |p: &str| tmp.path().join(p);
    let folder = at("folder");
    run(&["gbuffer", "--scene", "scenes/cornell.ron", "--size", "16x16", "--exr", "--out", folder.to_str().unwrap()]);
    common::copy_dir(&common::root().join("generated/low"), &at("old-schema"));
    let text = std::fs::read_to_string(at("old-schema/reflection.json")).unwrap();
    let version = format!("\"schema_version\": {}", ssaogen::reflection::SCHEMA_VERSION);
    assert!(text.contains(&version));
    std::fs::write(at("old-schema/reflection.json"), text.replace(&version, "\"schema_version\": 5")).unwrap();
    let ctx = common::context();
    let unity = ssaogen::variant::Variant::from_ron(
        "(profile: UnityUrp, ao: Horizon(slices: 2, steps: 2))",
        Path::new("u.ron"),
    )
    .unwrap();
    let named = Named { name: "unity".to_owned(), variant: unity };
    let unity_dir = Emitted::write(&ctx.composer, &named, &at("variants")).unwrap().dir;
    let low = common::root().join("generated/low");
    let cases: [(&Path, &Path, &str); 3] = [
        (&low, tmp.path(), "gbuffer.json"),
        (&at("old-schema"), &folder, "schema 5"),
        (&unity_dir, &folder, "holds inputs"),
    ];
    let python = dawn::python().unwrap_or_else(|e| panic!("{e}"));
    for (variant, gbuffer, says) in cases {
        let out = std::process::Command::new(&python)
            .arg(dawn::script())
            .args([variant, gbuffer, &at("out")])
            .output()
            .unwrap();
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{}: {stderr}", variant.display());
        assert!(stderr.contains(says), "{}: says `{stderr}`, not `{says}`", variant.display());
        assert!(!at("out").exists(), "{}: wrote output on bad input", variant.display());
    }
}

#[test]
fn render_all_hands_dawn_the_scenes_own_knobs() {
    // tiny_radius sets `radius` itself; before gbuffer.json carried it, Dawn rendered with the
    // preset's radius and `render --target all` failed (AO 0.68 apart).
    let out = tempfile::tempdir().unwrap();
    let dir = out.path().join("tiny");
    let dir = dir.to_str().unwrap();
    run(&[
        "render",
        "--scene",
        "scenes/hard/tiny_radius.ron",
        "--variant",
        "gtao-high",
        "--target",
        "all",
        "--out",
        dir,
    ]);
}
