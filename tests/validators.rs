//! Every emitted file goes through the real validators: tint (.wgsl), spirv-val (.spv),
//! glslangValidator (every .glsl, GLSL 450 and ES 3.00) and glslang's HLSL front end (every entry
//! point of the .hlsl: glslc in batches, glslangValidator for each file of a batch that fails).
//! First for every preset, then for every variant of matrix::sampled (the full 3168 are
//! composed, naga-validated and schema-checked in tests/reflection_schema.rs).
//!
//! The work is data-driven: the files to check are whatever the emitter wrote, the GLSL stage
//! comes from the file name (`<entry>.<stage>.glsl` / `<entry>.<stage>.es.glsl`) and the HLSL entry
//! points come from reflection.json. All validator runs go through rayon on every core, and all
//! failures are collected and reported together before the test fails. A validator that is not
//! installed fails the test with its install hint; nothing is ever skipped.

use std::collections::{BTreeMap, BTreeSet, HashSet};
use std::path::{Path, PathBuf};

use rayon::prelude::*;

use ssaogen::context::Context;
use ssaogen::emit;
use ssaogen::tools::{self, Tool};
use ssaogen::variant::{matrix, Named};

/// Methods (3 per-tap kernels x 3 per-tap formulas, the horizon and the bitmask methods) x noises
/// x blurs x bleeds x luminances x resolutions x precisions = 11 * 3 * 4 * 2 * 2 * 3 * 2.
const MATRIX_SIZE: usize = 3168;

const TOOLS: [Tool; 4] = [Tool::Tint, Tool::Glslang, Tool::Glslc, Tool::SpirvVal];

fn require_tools() {
    for tool in TOOLS {
        if let Err(e) = tool.require() {
            panic!("{e}");
        }
    }
}

fn temp_dir(what: &str) -> tempfile::TempDir {
    tempfile::Builder::new()
        .prefix(&format!("{what}-"))
        .tempdir_in(env!("CARGO_TARGET_TMPDIR"))
        .expect("create a temp dir under target/")
}

/// One validator run over one emitted file.
#[derive(Debug)]
enum Check {
    Wgsl(PathBuf),
    Spirv(PathBuf),
    Glsl { file: PathBuf, stage: String },
    Hlsl { file: PathBuf, entry: String, stage: String, out: PathBuf },
}

impl Check {
    fn run(&self) -> Result<(), String> {
        let result = match self {
            Check::Wgsl(file) => tools::check_wgsl(file),
            Check::Spirv(file) => tools::check_spirv(file),
            Check::Glsl { file, stage } => tools::check_glsl(file, stage),
            Check::Hlsl { file, entry, stage, out } => tools::compile_hlsl(file, entry, stage, out),
        };
        result.map_err(|e| match self {
            Check::Hlsl { entry, stage, .. } => {
                format!("[HLSL entry point `{entry}`, -S {stage}] {e}")
            }
            _ => e.to_string(),
        })
    }
}

/// GLSL files per glslangValidator process. glslang's start-up (its built-in symbol tables,
/// about 0.15 s for GLSL 450) dwarfs checking one file (a few ms), so GLSL files of one stage and
/// version are checked in batches; any batch that fails is rerun file by file.
const GLSL_BATCH: usize = 24;

/// HLSL files per glslc process, all for one entry point and stage (see tools::compile_hlsl_files).
const HLSL_BATCH: usize = 24;

/// What one worker runs: one check, or a batch of GLSL files of one stage and version, or of HLSL
/// files for one entry point and stage (compiled into `dir`, then moved to each check's `out`).
enum Job {
    One(Check),
    GlslBatch { stage: String, files: Vec<PathBuf> },
    HlslBatch { entry: String, stage: String, dir: PathBuf, checks: Vec<(PathBuf, PathBuf)> },
}

/// Batches where the tools allow them; `root` holds the HLSL batches' folders.
fn jobs(checks: Vec<Check>, root: &Path) -> Vec<Job> {
    let mut jobs = Vec::new();
    let mut glsl: BTreeMap<(String, bool), Vec<PathBuf>> = BTreeMap::new();
    let mut hlsl: BTreeMap<(String, String), Vec<(PathBuf, PathBuf)>> = BTreeMap::new();
    for check in checks {
        match check {
            Check::Glsl { file, stage } => {
                let es = file.to_string_lossy().ends_with(".es.glsl");
                glsl.entry((stage, es)).or_default().push(file);
            }
            Check::Hlsl { file, entry, stage, out } => hlsl.entry((entry, stage)).or_default().push((file, out)),
            other => jobs.push(Job::One(other)),
        }
    }
    for ((stage, _), files) in glsl {
        for chunk in files.chunks(GLSL_BATCH) {
            jobs.push(Job::GlslBatch { stage: stage.clone(), files: chunk.to_vec() });
        }
    }
    for ((entry, stage), checks) in hlsl {
        for (k, chunk) in checks.chunks(HLSL_BATCH).enumerate() {
            let dir = root.join(format!("hlsl-batch-{entry}.{stage}.{k}"));
            std::fs::create_dir_all(&dir).expect("create an HLSL batch folder");
            jobs.push(Job::HlslBatch { entry: entry.clone(), stage: stage.clone(), dir, checks: chunk.to_vec() });
        }
    }
    jobs
}

impl Job {
    /// The failures, each naming the file and carrying the tool's output.
    fn run(&self) -> Vec<String> {
        match self {
            Job::One(check) => check.run().err().into_iter().collect(),
            Job::GlslBatch { stage, files } => {
                let refs: Vec<&Path> = files.iter().map(PathBuf::as_path).collect();
                let Err(batch_error) = tools::check_glsl_files(&refs, stage) else {
                    return Vec::new();
                };
                let single = files.iter().map(|file| Check::Glsl { file: file.clone(), stage: stage.clone() });
                culprits(single, &format!("glslangValidator -S {stage}"), files.len(), &batch_error)
            }
            Job::HlslBatch { entry, stage, dir, checks } => {
                let refs: Vec<&Path> = checks.iter().map(|(file, _)| file.as_path()).collect();
                if let Err(batch_error) = tools::compile_hlsl_files(&refs, entry, stage, dir) {
                    let single = checks.iter().map(|(file, out)| Check::Hlsl {
                        file: file.clone(),
                        entry: entry.clone(),
                        stage: stage.clone(),
                        out: out.clone(),
                    });
                    return culprits(single, &format!("glslc -fentry-point={entry}"), checks.len(), &batch_error);
                }
                checks
                    .iter()
                    .filter_map(|(file, out)| {
                        let stem = file.file_stem().expect("an HLSL file name").to_string_lossy();
                        let spv = dir.join(format!("{stem}.spv"));
                        std::fs::rename(&spv, out).err().map(|e| format!("{}: {e}", spv.display()))
                    })
                    .collect()
            }
        }
    }
}

/// After a batch failed: each file's own check (glslangValidator, one process per file) names
/// the culprits. A batch that fails while every file passes alone is a failure too.
fn culprits(single: impl Iterator<Item = Check>, batch: &str, files: usize, error: &ssaogen::Error) -> Vec<String> {
    let failures: Vec<String> = single.filter_map(|c| c.run().err()).collect();
    if failures.is_empty() {
        vec![format!("{batch} failed on a batch of {files} files although each passes alone:\n{error}")]
    } else {
        failures
    }
}

/// (entry point, stage, is ES) from `<entry>.<stage>.glsl` or `<entry>.<stage>.es.glsl`.
fn parse_glsl_name(name: &str) -> Option<(String, String, bool)> {
    let (stem, es) = match name.strip_suffix(".es.glsl") {
        Some(stem) => (stem, true),
        None => (name.strip_suffix(".glsl")?, false),
    };
    let (entry, stage) = stem.rsplit_once('.')?;
    Some((entry.to_owned(), stage.to_owned(), es))
}

/// Whether a file of a variant's output is one this test validates (or reflection.json, which
/// drives it). Anything else (say, engine integration files in subfolders) is listed in the
/// summary as not covered by a validator here.
fn validated_here(name: &str) -> bool {
    name == "reflection.json"
        || (!name.contains('/') && [".wgsl", ".spv", ".hlsl", ".glsl"].iter().any(|e| name.ends_with(e)))
}

/// Composes and emits one variant in memory and writes its files into `root/<name>/`. Returns
/// the folder and the files no validator here covers.
fn emit_variant(root: &Path, named: &Named, ctx: &Context) -> Result<(PathBuf, Vec<String>), String> {
    let composed = ctx.composer.compose(named).map_err(|e| format!("{}: compose: {e}", named.name))?;
    let files = emit::emit(&composed).map_err(|e| format!("{}: emit: {e}", named.name))?;
    let dir = root.join(&named.name);
    std::fs::create_dir_all(&dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    for file in &files {
        let path = dir.join(&file.name);
        if let Some(parent) = path.parent() {
            std::fs::create_dir_all(parent).map_err(|e| format!("{}: {e}", parent.display()))?;
        }
        std::fs::write(&path, &file.bytes).map_err(|e| format!("{}: {e}", path.display()))?;
    }
    let uncovered = files.iter().filter(|f| !validated_here(&f.name)).map(|f| f.name.clone()).collect();
    Ok((dir, uncovered))
}

/// Every validator run a variant's folder needs, read off the files that are there and
/// reflection.json. Structural problems (no .wgsl, a GLSL file for an entry point that
/// reflection.json does not list, ...) are errors too.
fn checks_for(dir: &Path) -> Result<Vec<Check>, Vec<String>> {
    let mut problems = Vec::new();
    let mut checks = Vec::new();
    let mut names: Vec<String> = std::fs::read_dir(dir)
        .map_err(|e| vec![format!("{}: {e}", dir.display())])?
        .filter(|entry| entry.as_ref().map_or(true, |e| e.path().is_file()))
        .map(|entry| entry.expect("read_dir entry").file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();

    let reflection_path = dir.join("reflection.json");
    let reflection: serde_json::Value = std::fs::read_to_string(&reflection_path)
        .map_err(|e| e.to_string())
        .and_then(|text| serde_json::from_str(&text).map_err(|e| e.to_string()))
        .map_err(|e| vec![format!("{}: {e}", reflection_path.display())])?;
    let mut entry_points = Vec::new();
    match reflection["entry_points"].as_array() {
        Some(list) if !list.is_empty() => {
            for ep in list {
                match (ep["name"].as_str(), ep["stage"].as_str().and_then(tools::glslang_stage)) {
                    (Some(name), Some(stage)) => entry_points.push((name.to_owned(), stage.to_owned())),
                    _ => problems.push(format!("{}: bad entry point {ep}", reflection_path.display())),
                }
            }
        }
        _ => problems.push(format!("{}: no entry_points", reflection_path.display())),
    }

    let with_ext = |ext: &str| names.iter().filter(|n| n.ends_with(ext)).cloned().collect::<Vec<_>>();
    let mut one = |ext: &str| {
        let found = with_ext(ext);
        if found.len() != 1 {
            problems.push(format!("{}: expected exactly one *{ext}, found {found:?}", dir.display()));
        }
        found.into_iter().next().map(|n| dir.join(n))
    };
    let wgsl = one(".wgsl");
    let spv = one(".spv");
    let hlsl = one(".hlsl");
    if let Some(file) = wgsl {
        checks.push(Check::Wgsl(file));
    }
    if let Some(file) = spv {
        checks.push(Check::Spirv(file));
    }

    let mut glsl_seen = BTreeSet::new();
    for name in with_ext(".glsl") {
        match parse_glsl_name(&name) {
            Some((entry, stage, es)) if matches!(stage.as_str(), "vert" | "frag" | "comp") => {
                glsl_seen.insert((entry, stage.clone(), es));
                checks.push(Check::Glsl { file: dir.join(&name), stage });
            }
            _ => problems.push(format!(
                "{}: GLSL file name is not <entry>.<vert|frag|comp>[.es].glsl",
                dir.join(&name).display()
            )),
        }
    }
    let glsl_expected: BTreeSet<(String, String, bool)> =
        entry_points.iter().flat_map(|(e, s)| [(e.clone(), s.clone(), false), (e.clone(), s.clone(), true)]).collect();
    if glsl_seen != glsl_expected {
        problems.push(format!(
            "{}: GLSL files {glsl_seen:?} do not match reflection.json's entry points (expected {glsl_expected:?})",
            dir.display()
        ));
    }

    if let Some(file) = hlsl {
        let out_dir = dir.join("hlsl-spirv");
        std::fs::create_dir_all(&out_dir).expect("create hlsl output dir");
        for (entry, stage) in &entry_points {
            let out = out_dir.join(format!("{entry}.{stage}.spv"));
            checks.push(Check::Hlsl { file: file.clone(), entry: entry.clone(), stage: stage.clone(), out });
        }
    }
    if problems.is_empty() {
        Ok(checks)
    } else {
        Err(problems)
    }
}

/// Emits every variant into a fresh temp dir, runs every validator over every file in parallel
/// and fails with all problems at once. Returns the number of validator runs.
fn validate_all(what: &str, variants: &[Named]) -> usize {
    require_tools();
    assert!(!variants.is_empty(), "{what}: no variants to validate");
    let root = temp_dir(what);
    let ctx = Context::new(None, None);

    let prepared: Vec<Result<(Vec<Check>, Vec<String>), Vec<String>>> = variants
        .par_iter()
        .map(|named| {
            let (dir, uncovered) = emit_variant(root.path(), named, &ctx).map_err(|e| vec![e])?;
            Ok((checks_for(&dir)?, uncovered))
        })
        .collect();
    let mut failures: Vec<String> = Vec::new();
    let mut checks = Vec::new();
    let mut uncovered: BTreeMap<String, usize> = BTreeMap::new();
    for p in prepared {
        match p {
            Ok((c, u)) => {
                checks.extend(c);
                for name in u {
                    let kind = match name.rsplit_once('.') {
                        Some((_, ext)) => format!("*.{ext}"),
                        None => name,
                    };
                    *uncovered.entry(kind).or_default() += 1;
                }
            }
            Err(problems) => failures.extend(problems),
        }
    }
    if !uncovered.is_empty() {
        eprintln!("{what}: emitted files no validator here covers: {uncovered:?}");
    }
    let runs = checks.len();
    let rejected: Vec<String> = jobs(checks, root.path()).par_iter().flat_map(Job::run).collect();
    failures.extend(rejected);

    if failures.is_empty() {
        eprintln!("{what}: {} variants, {runs} validator runs, all passed", variants.len());
        runs
    } else {
        // Keep the files so the failures can be reproduced by hand.
        let kept = root.keep();
        panic!(
            "{what}: {} problem(s) in {} variants ({runs} validator runs); files kept in {}\n\n{}",
            failures.len(),
            variants.len(),
            kept.display(),
            failures.join("\n\n")
        );
    }
}

#[test]
fn every_preset_passes_every_validator() {
    let ctx = Context::new(None, None);
    let presets = ctx.variants(&[]).unwrap_or_else(|e| panic!("loading presets: {e}"));
    let runs = validate_all("presets", &presets);
    // wgsl + spv + 2 GLSL per entry point + 1 HLSL per entry point; at least 3 entry points.
    assert!(runs >= presets.len() * (2 + 3 * 3), "only {runs} validator runs");
}

/// The matrix is the whole product of the choices, each variant once, and each one a file a
/// user could write: its RON text reads back as the same variant.
#[test]
fn matrix_has_every_combination_once_and_each_reads_back_from_ron() {
    let all = matrix::full();
    assert_eq!(all.len(), MATRIX_SIZE, "the matrix should have {MATRIX_SIZE} variants");
    let mut names = HashSet::new();
    let mut choices = HashSet::new();
    let mut problems = Vec::new();
    for n in &all {
        if !names.insert(n.name.clone()) {
            problems.push(format!("duplicate matrix name {}", n.name));
        }
        let ao = n.variant.ao.expect("every matrix variant has AO");
        choices.insert(ao);
        let text = n.variant.to_ron();
        match ssaogen::variant::Variant::from_ron(&text, std::path::Path::new("matrix.ron")) {
            Ok(back) if back == n.variant => {}
            Ok(back) => problems.push(format!("{}: reads back as {back:?}", n.name)),
            Err(e) => problems.push(format!("{}: its own RON is refused: {e}\n{text}", n.name)),
        }
    }
    assert_eq!(choices.len(), MATRIX_SIZE, "two matrix variants make the same choices");
    // The conventions and outputs too: every name a folder name (`matrix --out` writes them
    // all), none twice, each reading back from its RON.
    for n in matrix::conventions().into_iter().chain(matrix::outputs()) {
        if !matches!(ssaogen::variant::Variant::from_ron(&n.variant.to_ron(), std::path::Path::new("m.ron")), Ok(back) if back == n.variant)
        {
            problems.push(format!("{}: does not read back from its RON", n.name));
        }
        if let Err(e) = ssaogen::variant::check_name(&n.name) {
            problems.push(format!("{}: {e}", n.name));
        }
        if !names.insert(n.name.clone()) {
            problems.push(format!("duplicate matrix name {}", n.name));
        }
    }
    for n in &all {
        if let Err(e) = ssaogen::variant::check_name(&n.name) {
            problems.push(format!("{}: {e}", n.name));
        }
    }
    assert!(problems.is_empty(), "{}", problems.join("\n"));
}

/// matrix::sampled stands in for the full matrix where a variant costs a driver compile: it
/// must hold every stage combination at full resolution in f32 but the noise, which it cycles
/// (matrix::cycled_noise) so that every method meets every noise with every blur, run the
/// presets' path (HilbertR2 with EdgeAware3x3, no bleed) at every resolution x precision pair,
/// and give every value of every other choice at least once at each other resolution x precision pair. The plane prefilter,
/// which the full matrix leaves out, must run with the horizon and the bitmask method at every
/// resolution x precision pair, each such variant a cell of the full matrix but for it.
#[test]
fn sampled_matrix_covers_every_choice_at_every_resolution_and_precision() {
    use ssaogen::variant::{Precision, Prefilter, Resolution};
    let accepted = matrix::full();
    let sampled = matrix::sampled();
    let names: HashSet<&str> = sampled.iter().map(|n| n.name.as_str()).collect();
    assert_eq!(names.len(), sampled.len(), "sampled() repeats a variant");
    let base = |v: &ssaogen::variant::Variant| v.resolution() == Resolution::Full && v.precision() == Precision::F32;
    let mut problems = Vec::new();
    let ao = |v: &ssaogen::variant::Variant| v.ao.expect("every matrix variant has AO");
    // Every method x blur x bleed x luminance at full resolution in f32, counted independently of
    // cycled_noise.
    let full_cells: HashSet<String> = sampled
        .iter()
        .filter(|s| base(&s.variant) && ao(&s.variant).prefilter == Prefilter::Off)
        .map(|s| {
            let a = ao(&s.variant);
            format!("{:?} {:?} {:?} {:?}", a.method, a.blur, a.bleed, a.luminance)
        })
        .collect();
    let expected = matrix::methods().len() * matrix::BLURS.len() * matrix::BLEEDS.len() * matrix::LUMINANCES.len();
    if full_cells.len() != expected {
        problems.push(format!("{} of the {expected} full-resolution f32 stage combinations", full_cells.len()));
    }
    // The presets' own path (XeGTAO's noise and denoiser, z in the AO texel: no bleed) with both
    // slice methods at every resolution x precision pair.
    for resolution in matrix::RESOLUTIONS {
        for precision in matrix::PRECISIONS {
            for method in [matrix::HORIZON, matrix::BITMASK] {
                let met = sampled.iter().map(|s| ao(&s.variant)).any(|a| {
                    a.method == method
                        && a.noise == ssaogen::variant::Noise::HilbertR2
                        && a.blur == ssaogen::variant::Blur::EdgeAware3x3
                        && a.bleed == ssaogen::variant::Bleed::Off
                        && a.resolution == resolution
                        && a.precision == precision
                });
                if !met {
                    problems.push(format!("{method:?} never runs HilbertR2 with EdgeAware3x3 without bleed at {resolution:?} {precision:?}"));
                }
            }
        }
    }
    for method in matrix::methods() {
        for blur in matrix::BLURS {
            for noise in matrix::NOISES {
                let met = sampled
                    .iter()
                    .filter(|s| base(&s.variant))
                    .map(|s| ao(&s.variant))
                    .any(|a| a.method == method && a.blur == blur && a.noise == noise);
                if !met {
                    problems.push(format!("{method:?} with {blur:?} never meets {noise:?} at full resolution in f32"));
                }
            }
        }
    }
    for s in &sampled {
        let mut cell = s.variant.clone();
        if let Some(ao) = cell.ao.as_mut() {
            ao.prefilter = Prefilter::Off;
        }
        if !accepted.iter().any(|a| a.name == matrix::matrix_name(&cell) && a.variant == cell) {
            problems.push(format!("{} is not a variant of the full matrix (but for the prefilter)", s.name));
        }
    }
    for resolution in matrix::RESOLUTIONS {
        for precision in matrix::PRECISIONS {
            for method in [matrix::HORIZON, matrix::BITMASK] {
                let planes = sampled.iter().filter_map(|s| s.variant.ao).any(|ao| {
                    ao.prefilter == Prefilter::Planes
                        && ao.method == method
                        && ao.resolution == resolution
                        && ao.precision == precision
                });
                if !planes {
                    problems
                        .push(format!("prefilter Planes never runs with {method:?} at {resolution:?} {precision:?}"));
                }
            }
        }
    }
    let choice_values = |v: &ssaogen::variant::Variant| -> Vec<String> {
        let ao = v.ao.expect("every matrix variant has AO");
        vec![
            format!("method {:?}", ao.method),
            format!("noise {:?}", ao.noise),
            format!("blur {:?}", ao.blur),
            format!("bleed {:?}", ao.bleed),
            format!("luminance {:?}", ao.luminance),
        ]
    };
    let every_value: BTreeSet<String> = accepted.iter().flat_map(|a| choice_values(&a.variant)).collect();
    for resolution in matrix::RESOLUTIONS {
        for precision in matrix::PRECISIONS {
            let seen: BTreeSet<String> = sampled
                .iter()
                .filter(|s| s.variant.resolution() == resolution && s.variant.precision() == precision)
                .flat_map(|s| choice_values(&s.variant))
                .collect();
            for value in every_value.difference(&seen) {
                problems.push(format!("{value} never runs at {resolution:?} {precision:?}"));
            }
        }
    }
    assert!(problems.is_empty(), "{}", problems.join("\n"));
}

#[test]
fn sampled_matrix_passes_every_validator() {
    let accepted = matrix::sampled();
    let runs = validate_all("matrix", &accepted);
    assert!(runs >= accepted.len() * (2 + 3 * 3), "only {runs} validator runs");
}

/// Each input convention once (matrix::conventions_sampled), with the methods and stages cycled.
#[test]
fn every_input_convention_passes_every_validator() {
    let conventions = matrix::conventions_sampled();
    assert_eq!(conventions.len(), matrix::input_conventions().len() - 1);
    let runs = validate_all("conventions", &conventions);
    assert!(runs >= conventions.len() * (2 + 3 * 3), "only {runs} validator runs");
}

/// Every output choice (the AO alone, multi-bounce, bent normals) with every method.
#[test]
fn every_output_passes_every_validator() {
    let outputs = matrix::outputs();
    let runs = validate_all("outputs", &outputs);
    assert!(runs >= outputs.len() * (2 + 3 * 3), "only {runs} validator runs");
}

/// The gate itself must be able to fail: each validator rejects a broken file of its language.
#[test]
fn validators_reject_broken_files() {
    require_tools();
    let dir = temp_dir("broken");
    let write = |name: &str, bytes: &[u8]| {
        let path = dir.path().join(name);
        std::fs::write(&path, bytes).unwrap();
        path
    };
    let wgsl = write("bad.wgsl", b"@fragment fn main() -> @location(0) vec4<f32> { return 1; }\n");
    let glsl = write("bad.frag.glsl", b"#version 450\nvoid main() { undeclared = 1.0; }\n");
    let es =
        write("bad.frag.es.glsl", b"#version 300 es\nprecision highp float;\nout vec4 c;\nvoid main() { c = 1; }\n");
    let spv = write("bad.spv", &[0x03, 0x02, 0x23, 0x07, 0, 0, 0, 0]);
    let hlsl = write("bad.hlsl", b"float4 main() : SV_Target { return undeclared; }\n");
    let out = dir.path().join("bad-hlsl.spv");

    let mut accepted = Vec::new();
    let mut expect_rejected = |what: &str, result: ssaogen::Result<()>| match result {
        Err(ssaogen::Error::Rejected { .. }) => {}
        other => accepted.push(format!("{what}: expected Rejected, got {other:?}")),
    };
    expect_rejected("tint", tools::check_wgsl(&wgsl));
    expect_rejected("glslang 450", tools::check_glsl(&glsl, "frag"));
    expect_rejected("glslang es", tools::check_glsl(&es, "frag"));
    let good =
        write("good.frag.glsl", b"#version 450\nlayout(location = 0) out vec4 c;\nvoid main() { c = vec4(1.0); }\n");
    assert!(tools::check_glsl(&good, "frag").is_ok(), "a valid GLSL file is rejected");
    assert!(tools::check_glsl_files(&[&good, &good], "frag").is_ok(), "a valid GLSL batch is rejected");
    expect_rejected("glslang batch", tools::check_glsl_files(&[&good, &glsl, &good], "frag"));
    expect_rejected("glslang batch, es", tools::check_glsl_files(&[&good, &es], "frag"));
    expect_rejected("spirv-val", tools::check_spirv(&spv));
    expect_rejected("glslang hlsl", tools::compile_hlsl(&hlsl, "main", "frag", &out));
    expect_rejected("hlsl wrong entry", tools::compile_hlsl(&hlsl, "no_such_entry", "frag", &out));
    let good_hlsl = write("good.hlsl", b"float4 main() : SV_Target { return 1.0; }\n");
    let other_hlsl = write("other.hlsl", b"float4 main() : SV_Target { return 0.5; }\n");
    let batch = dir.path().join("hlsl-batch");
    std::fs::create_dir_all(&batch).unwrap();
    assert!(
        tools::compile_hlsl_files(&[&good_hlsl, &other_hlsl], "main", "frag", &batch).is_ok(),
        "a valid HLSL batch is rejected"
    );
    assert!(batch.join("good.spv").is_file() && batch.join("other.spv").is_file(), "an HLSL batch wrote no SPIR-V");
    expect_rejected("glslc batch", tools::compile_hlsl_files(&[&good_hlsl, &hlsl], "main", "frag", &batch));
    // glslc only warns of a missing entry point: -Werror must make it a rejection.
    expect_rejected("glslc wrong entry", tools::compile_hlsl_files(&[&good_hlsl], "no_such_entry", "frag", &batch));
    let module = write(
        "module.hlsl",
        b"float4 ao() : SV_Target { return 1.0; }\nfloat4 lit(uint i : SV_VertexID) : SV_Position { return 0.5; }\n",
    );
    let entries = dir.path().join("entries");
    std::fs::create_dir_all(&entries).unwrap();
    let spirv = tools::compile_hlsl_entry_points(&module, &[("ao", "frag"), ("lit", "vert")], &entries)
        .unwrap_or_else(|e| panic!("a module's two entry points are rejected: {e}"));
    for spv in &spirv {
        assert!(tools::check_spirv(spv).is_ok(), "{} is no valid SPIR-V", spv.display());
    }
    expect_rejected(
        "glslc module, wrong entry",
        tools::compile_hlsl_entry_points(&module, &[("ao", "frag"), ("no_such_entry", "frag")], &entries).map(|_| ()),
    );
    assert!(accepted.is_empty(), "{}", accepted.join("\n"));
}

#[test]
fn glsl_file_names_parse() {
    assert_eq!(parse_glsl_name("ao.frag.glsl"), Some(("ao".into(), "frag".into(), false)));
    assert_eq!(parse_glsl_name("fullscreen.vert.es.glsl"), Some(("fullscreen".into(), "vert".into(), true)));
    assert_eq!(parse_glsl_name("ao.glsl"), None);
    assert_eq!(parse_glsl_name("ao.frag.hlsl"), None);
}
