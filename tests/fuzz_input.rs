//! Bad input fuzzing: seeded random mutations (byte flips, deletions, duplications, numbers
//! replaced by huge, tiny, NaN, infinite or negative values, field and variant renames) of every
//! committed variant (presets/*.ron) and scene (scenes/*.ron, scenes/hard/*.ron). Each mutation
//! must end in success or a clear error that names the file, never a panic: thousands through
//! the library (Variant::from_ron then compose + emit; Scene::parse then a small G-buffer), and a
//! smaller number through the binary, where an error must exit 2 and nothing may panic.
//!
//! Mutated text stays UTF-8 (byte flips touch the low 7 bits, other damage goes through
//! from_utf8_lossy), so the mutations exercise the parsers rather than the UTF-8 check (a file
//! that is not UTF-8 is bad input too: Variant::load reports it with exit 2).

use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Instant;

use ssaogen::compose::Composer;
use ssaogen::emit;
use ssaogen::rng::SplitMix64;
use ssaogen::scene::{GBuffer, Scene};
use ssaogen::variant::{Named, Variant};

const BIN: &str = env!("CARGO_BIN_EXE_ssaogen");
const ROOT: &str = env!("CARGO_MANIFEST_DIR");
const SEED: u64 = 0xf022_1a9e_5eed_0001;

const LIBRARY_MUTATIONS_PER_FILE: usize = 400;
const BINARY_MUTATIONS_PER_KIND: usize = 150;

/// Values that break parsers and validators: out of every range, non-finite, negative zero,
/// subnormal, beyond f32 and u32.
const NASTY_NUMBERS: &[&str] = &[
    "1e39",
    "-1e39",
    "NaN",
    "inf",
    "-inf",
    "-1",
    "-0",
    "0",
    "0.0",
    "1e-45",
    "3.4e38",
    "1e308",
    "-1e308",
    "99999999999999999999",
    "-2147483649",
    "4294967296",
    "8193",
    "1e4",
    "1e-4",
    "65",
    "1e-30",
];

/// Field and variant names to rename to, and what to rename: typos of every name come free.
const NAMES: &[&str] = &[
    "kernel",
    "noise",
    "formula",
    "blur",
    "bleed",
    "luminance",
    "params",
    "radius",
    "bias",
    "intensity",
    "samples",
    "steps",
    "camera",
    "size",
    "objects",
    "lights",
    "ambient",
    "background",
    "knobs",
    "degenerate",
    "position",
    "target",
    "up",
    "fov_y_degrees",
    "near",
    "far",
    "view_height",
    "center",
    "min",
    "max",
    "normal",
    "point",
    "albedo",
    "Sphere",
    "Box",
    "Plane",
    "Disk",
    "Bowl",
    "Mesh",
    "Perspective",
    "Orthographic",
    "CrytekSphere",
    "Hemisphere",
    "ScreenAxes",
    "Rotation4x4",
    "HilbertR2",
    "DepthCompare",
    "Mendez",
    "Seed",
    "OneBounce",
    "Bilateral13",
    "EdgeAware3x3",
    "Box4x4",
    "Modulate",
    "Off",
    "Some",
    "None",
    "zero_normals_every",
    "near_depth_every",
];

fn files(dir: &Path) -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = std::fs::read_dir(dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "ron"))
        .collect();
    v.sort();
    v
}

struct Rng(SplitMix64);

impl Rng {
    fn below(&mut self, n: usize) -> usize {
        (self.0.next_u64() % n.max(1) as u64) as usize
    }
    fn pick<'a, T>(&mut self, xs: &'a [T]) -> &'a T {
        &xs[self.below(xs.len())]
    }
}

/// Byte ranges of number literals (digits with sign, point, exponent) and of identifiers.
fn tokens(text: &[u8], number: bool) -> Vec<(usize, usize)> {
    let mut out = Vec::new();
    let mut i = 0;
    while i < text.len() {
        let c = text[i];
        let starts = if number {
            c.is_ascii_digit() || (c == b'-' && text.get(i + 1).is_some_and(u8::is_ascii_digit))
        } else {
            c.is_ascii_alphabetic() || c == b'_'
        };
        if starts && (i == 0 || !(text[i - 1].is_ascii_alphanumeric() || text[i - 1] == b'_')) {
            let start = i;
            i += 1;
            while i < text.len() {
                let c = text[i];
                let more = if number {
                    c.is_ascii_digit()
                        || c == b'.'
                        || c == b'e'
                        || c == b'E'
                        || ((c == b'-' || c == b'+') && matches!(text[i - 1], b'e' | b'E'))
                } else {
                    c.is_ascii_alphanumeric() || c == b'_'
                };
                if !more {
                    break;
                }
                i += 1;
            }
            out.push((start, i));
        } else {
            i += 1;
        }
    }
    out
}

fn splice(text: &mut Vec<u8>, (start, end): (usize, usize), with: &[u8]) {
    text.splice(start..end, with.iter().copied());
}

/// One to three random mutations of `text`; returns the new text and what was done.
fn mutate(rng: &mut Rng, text: &[u8]) -> (Vec<u8>, String) {
    let mut t = text.to_vec();
    let mut what = Vec::new();
    for _ in 0..1 + rng.below(3) {
        let len = t.len().max(1);
        match rng.below(6) {
            0 => {
                let i = rng.below(len).min(t.len().saturating_sub(1));
                if let Some(b) = t.get_mut(i) {
                    *b ^= 1 << rng.below(7);
                    what.push(format!("flip byte {i}"));
                }
            }
            1 => {
                let i = rng.below(len);
                let n = 1 + rng.below(16);
                let end = (i + n).min(t.len());
                t.drain(i.min(end)..end);
                what.push(format!("delete {i}..{end}"));
            }
            2 => {
                let i = rng.below(len).min(t.len());
                let end = (i + 1 + rng.below(32)).min(t.len());
                let copy = t[i..end].to_vec();
                splice(&mut t, (end, end), &copy);
                what.push(format!("duplicate {i}..{end}"));
            }
            3 | 4 => {
                let numbers = tokens(&t, true);
                if !numbers.is_empty() {
                    let at = *rng.pick(&numbers);
                    let with = *rng.pick(NASTY_NUMBERS);
                    what.push(format!("number at {} -> {with}", at.0));
                    splice(&mut t, at, with.as_bytes());
                }
            }
            _ => {
                let names = tokens(&t, false);
                if !names.is_empty() {
                    let at = *rng.pick(&names);
                    let old = String::from_utf8_lossy(&t[at.0..at.1]).into_owned();
                    let with = match rng.below(3) {
                        0 => rng.pick(NAMES).to_string(),
                        1 => format!("{old}x"),
                        _ => old[..old.len() - 1].to_owned(),
                    };
                    what.push(format!("rename {old} -> {with}"));
                    splice(&mut t, at, with.as_bytes());
                }
            }
        }
    }
    (t, what.join(", "))
}

/// Runs `f`, turning a panic into its message.
fn no_panic<T>(f: impl FnOnce() -> T) -> Result<T, String> {
    catch_unwind(AssertUnwindSafe(f)).map_err(|p| {
        p.downcast_ref::<String>()
            .cloned()
            .or_else(|| p.downcast_ref::<&str>().map(|s| s.to_string()))
            .unwrap_or_default()
    })
}

fn sources(kind: &str) -> Vec<PathBuf> {
    let root = Path::new(ROOT);
    match kind {
        "variant" => files(&root.join("presets")),
        _ => [files(&root.join("scenes")), files(&root.join("scenes/hard"))].concat(),
    }
}

#[test]
fn mutated_inputs_never_panic_the_library() {
    let start = Instant::now();
    let composer = Composer::new(ssaogen::compose::templates_dir());
    let mut rng = Rng(SplitMix64(SEED));
    let mut failures = Vec::new();
    let (mut ok, mut rejected) = ([0usize; 2], [0usize; 2]);
    // A panic's default message would flood the output; the failures list says what happened.
    let hook = std::panic::take_hook();
    std::panic::set_hook(Box::new(|_| {}));
    for (k, kind) in ["variant", "scene"].into_iter().enumerate() {
        for file in sources(kind) {
            let original = std::fs::read(&file).unwrap();
            for _ in 0..LIBRARY_MUTATIONS_PER_FILE {
                let (bytes, what) = mutate(&mut rng, &original);
                let text = String::from_utf8_lossy(&bytes).into_owned();
                let label = file.display().to_string();
                let outcome = no_panic(|| -> Result<(), String> {
                    if kind == "variant" {
                        let variant = Variant::from_ron(&text, &file).map_err(|e| e.to_string())?;
                        // Whatever parses must compose and emit: a failure there is ours, not the user's.
                        let named = Named { name: "fuzz".to_owned(), variant };
                        let composed =
                            composer.compose(&named).map_err(|e| format!("BUG: parsed but does not compose: {e}"))?;
                        emit::emit(&composed).map_err(|e| format!("BUG: composed but does not emit: {e}"))?;
                    } else {
                        let scene = Scene::parse(&text, &file).map_err(|e| e.to_string())?;
                        GBuffer::render_at(&scene, 8, 8);
                    }
                    Ok(())
                });
                match outcome {
                    Err(panic) => failures.push(format!("{label} ({what}): panicked: {panic}\n{text}")),
                    Ok(Ok(())) => ok[k] += 1,
                    Ok(Err(e)) if e.starts_with("BUG") || !e.starts_with(&label) => {
                        failures.push(format!("{label} ({what}): unclear error (must start with the file): {e}"))
                    }
                    Ok(Err(_)) => rejected[k] += 1,
                }
            }
        }
    }
    std::panic::set_hook(hook);
    println!(
        "library: variants {} ok / {} rejected, scenes {} ok / {} rejected, in {:.1} s",
        ok[0],
        rejected[0],
        ok[1],
        rejected[1],
        start.elapsed().as_secs_f64()
    );
    assert!(failures.is_empty(), "{} failures:\n{}", failures.len(), failures.join("\n\n"));
    // The mutations must reach both outcomes, or they test nothing.
    for k in 0..2 {
        assert!(ok[k] > 0 && rejected[k] > ok[k] / 4, "outcomes: ok {ok:?}, rejected {rejected:?}");
    }
}

#[test]
fn mutated_inputs_exit_0_or_2_from_the_binary() {
    let start = Instant::now();
    let dir = tempfile::Builder::new().prefix("fuzz-input-").tempdir_in(env!("CARGO_TARGET_TMPDIR")).unwrap();
    // Scenes load meshes relative to their own folder.
    std::fs::create_dir_all(dir.path().join("meshes")).unwrap();
    std::fs::copy(Path::new(ROOT).join("scenes/meshes/torus_knot.obj"), dir.path().join("meshes/torus_knot.obj"))
        .unwrap();
    let mut rng = Rng(SplitMix64(SEED ^ 0xb1));
    let mut failures = Vec::new();
    let mut codes = std::collections::BTreeMap::new();
    for kind in ["variant", "scene"] {
        let sources = sources(kind);
        for i in 0..BINARY_MUTATIONS_PER_KIND {
            let file = &sources[i % sources.len()];
            let (bytes, what) = mutate(&mut rng, &std::fs::read(file).unwrap());
            let input = dir.path().join(format!("{kind}{i}.ron"));
            std::fs::write(&input, String::from_utf8_lossy(&bytes).as_bytes()).unwrap();
            let out = dir.path().join(format!("out-{kind}{i}"));
            let mut cmd = Command::new(BIN);
            // --size keeps every G-buffer tiny; the file's own size is still parsed and checked.
            match kind {
                "variant" => cmd.arg("generate").arg(&input).arg("--out").arg(&out),
                _ => cmd.arg("gbuffer").arg("--scene").arg(&input).arg("--out").arg(&out).args(["--size", "16x16"]),
            };
            let output = cmd.output().expect("run ssaogen");
            let stderr = String::from_utf8_lossy(&output.stderr);
            let code = output.status.code();
            *codes.entry((kind, code)).or_insert(0) += 1;
            let case = format!("{kind} from {} ({what})", file.display());
            if stderr.contains("panicked") || code == Some(101) {
                failures.push(format!("{case}: panicked:\n{stderr}"));
            } else if code == Some(2) {
                if !stderr.starts_with(&format!("error: {}", input.display())) {
                    failures.push(format!("{case}: exit 2 but the error does not start with the file:\n{stderr}"));
                }
            } else if code != Some(0) {
                failures.push(format!("{case}: exit {code:?}, want 0 or 2:\n{stderr}"));
            }
        }
    }
    println!("binary: exit codes {codes:?} in {:.1} s", start.elapsed().as_secs_f64());
    assert!(failures.is_empty(), "{} failures:\n{}", failures.len(), failures.join("\n\n"));
}
