//! The command line as a user meets it, through the built binary:
//! - a copy of the binary alone in a folder runs `generate` from another empty folder (the
//!   templates and presets are built in);
//! - a GPU command without XDG_RUNTIME_DIR prints no Mesa complaint about it;
//! - every command and flag has help text;
//! - `list knobs`, `list presets` and `list choices` show the knob table, the presets and the
//!   choices (each value of which a variant file accepts);
//! - `generate --targets` writes only the outputs named, and reflection.json lists only those;
//! - `render --target` refuses the outputs it cannot run with exit 2, writing nothing;
//! - progress bars appear on a terminal (with the time left) and never in a pipe.

use crate::common::{describe, ssaogen};
use std::collections::BTreeSet;
use std::path::{Path, PathBuf};
use std::process::Command;

use clap::CommandFactory;

const BIN: &str = env!("CARGO_BIN_EXE_ssaogen");
const ROOT: &str = env!("CARGO_MANIFEST_DIR");

fn temp_dir(what: &str) -> tempfile::TempDir {
    tempfile::Builder::new()
        .prefix(&format!("command-line-{what}-"))
        .tempdir_in(env!("CARGO_TARGET_TMPDIR"))
        .expect("create a temp dir under target/")
}

/// Files under `dir`, relative to it.
fn files(dir: &Path) -> BTreeSet<PathBuf> {
    fn walk(root: &Path, dir: &Path, out: &mut BTreeSet<PathBuf>) {
        for entry in std::fs::read_dir(dir).unwrap_or_else(|e| panic!("{}: {e}", dir.display())) {
            let path = entry.unwrap().path();
            if path.is_dir() {
                walk(root, &path, out);
            } else {
                out.insert(path.strip_prefix(root).unwrap().to_owned());
            }
        }
    }
    let mut out = BTreeSet::new();
    walk(dir, dir, &mut out);
    out
}

#[test]
fn a_copied_binary_generates_with_nothing_else_present() {
    let bin_dir = temp_dir("bin");
    let work = temp_dir("work");
    let copy = bin_dir.path().join("ssaogen");
    std::fs::copy(BIN, &copy).unwrap();
    // No checkout beside it, another current folder, and an environment of PATH alone.
    let out = Command::new(&copy)
        .arg("generate")
        .current_dir(work.path())
        .env_clear()
        .env("PATH", "/usr/bin:/bin")
        .output()
        .expect("run the copied binary");
    assert_eq!(out.status.code(), Some(0), "{}", describe(&["generate"], &out));
    let written = files(work.path());
    let presets = ssaogen::variant::preset_names(&ssaogen::assets::Source::presets()).unwrap();
    assert!(presets.len() >= 12, "{presets:?}");
    for name in &presets {
        for file in [format!("{name}.wgsl"), format!("{name}.spv"), "reflection.json".to_owned()] {
            let path = Path::new("generated").join(name).join(&file);
            assert!(written.contains(&path), "{} was not written; wrote {written:?}", path.display());
        }
    }
    // The same bytes as the checkout's committed generated/ (built-in = the checkout's files).
    for name in &presets {
        let file = Path::new(name).join(format!("{name}.wgsl"));
        let ours = std::fs::read(work.path().join("generated").join(&file)).unwrap();
        let committed = std::fs::read(Path::new(ROOT).join("generated").join(&file)).unwrap();
        assert!(ours == committed, "{} differs from the committed one", file.display());
    }
    assert_eq!(files(bin_dir.path()), BTreeSet::from([PathBuf::from("ssaogen")]), "wrote beside the binary");
}

#[test]
fn gpu_commands_without_xdg_runtime_dir_print_no_complaint() {
    let dir = temp_dir("xdg");
    let scene = Path::new(ROOT).join("scenes/sphere_on_plane.ron");
    // `all` runs Vulkan (lavapipe) and GL through EGL (llvmpipe), where Mesa's loaders look for
    // the runtime dir; a relative path is as unusable as none.
    for value in [None, Some("relative/dir")] {
        let args = ["render", "--scene", scene.to_str().unwrap(), "--variant", "low", "--size", "16x16"];
        let args = [&args[..], &["--target", "all", "--out", "out"]].concat();
        let mut command = Command::new(BIN);
        command.args(&args).current_dir(dir.path()).env_remove("XDG_RUNTIME_DIR");
        if let Some(value) = value {
            command.env("XDG_RUNTIME_DIR", value);
        }
        let out = command.output().unwrap();
        assert_eq!(out.status.code(), Some(0), "{value:?}: {}", describe(&args, &out));
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert!(!stderr.contains("XDG_RUNTIME_DIR"), "{value:?}: {}", describe(&args, &out));
        std::fs::remove_dir_all(dir.path().join("out")).unwrap();
    }
}

#[test]
fn every_command_and_flag_has_help_text() {
    fn walk(command: &clap::Command, path: &str, missing: &mut Vec<String>, seen: &mut usize) {
        if command.get_about().is_none() && command.get_name() != "help" {
            missing.push(format!("command `{path}`"));
        }
        for arg in command.get_arguments() {
            *seen += 1;
            if arg.get_help().is_none() {
                missing.push(format!("`{path}` argument `{}`", arg.get_id()));
            }
        }
        for sub in command.get_subcommands() {
            walk(sub, &format!("{path} {}", sub.get_name()), missing, seen);
        }
    }
    let mut command = ssaogen::args::Args::command();
    command.build();
    let (mut missing, mut seen) = (Vec::new(), 0);
    walk(&command, "ssaogen", &mut missing, &mut seen);
    assert!(missing.is_empty(), "no help text: {missing:#?}");
    // The walk reached the flags the issue names.
    let find = |sub: &str, arg: &str| {
        let sub = command.find_subcommand(sub).unwrap_or_else(|| panic!("no `{sub}`"));
        sub.get_arguments().any(|a| a.get_id() == arg)
    };
    assert!(find("render", "scene") && find("render", "out") && find("gbuffer", "size") && find("list", "help"));
    assert!(seen > 40, "only {seen} arguments walked");
}

#[test]
fn list_knobs_shows_the_knob_table() {
    let out = ssaogen(Path::new(ROOT), &["list", "knobs"]);
    assert_eq!(out.status.code(), Some(0), "{}", describe(&["list", "knobs"], &out));
    let stdout = String::from_utf8_lossy(&out.stdout);
    let lines: Vec<&str> = stdout.lines().collect();
    assert_eq!(lines.len(), 1 + ssaogen::variant::KNOBS.len(), "a header and one line per knob:\n{stdout}");
    for (k, line) in ssaogen::variant::KNOBS.iter().zip(&lines[1..]) {
        let fields: Vec<&str> = line.split_whitespace().collect();
        assert_eq!(fields[0], k.name, "{line}");
        assert_eq!(fields[1].parse::<f32>().ok(), Some(k.default), "{line}");
        assert_eq!(fields[2..5], [k.min.to_string().as_str(), "..=", k.max.to_string().as_str()], "{line}");
        assert!(line.ends_with(k.doc), "{line}");
    }
}

/// Every value `list choices` prints for a stage or an input is one a variant file accepts.
#[test]
fn list_choices_values_are_accepted_in_a_variant_file() {
    let out = ssaogen(Path::new(ROOT), &["list", "choices"]);
    assert_eq!(out.status.code(), Some(0), "{}", describe(&["list", "choices"], &out));
    let stdout = String::from_utf8_lossy(&out.stdout);
    let mut checked = 0;
    for line in stdout.lines() {
        // `field: A | B` for the stages, `  X = A | B` for the inputs.
        let (field, values) = if let Some((k, v)) = line.trim().split_once(" = ") {
            let field = match k {
                "D" => "depth",
                "N" => "normals",
                "O" => "origin",
                "Y" => "ndc_y",
                _ => continue,
            };
            (format!("inputs: ({field}: {{}})"), v)
        } else if let Some((k, v)) = line.split_once(':').filter(|(k, _)| !k.starts_with(' ') && k != &"ao (required)")
        {
            if !v.contains('|') {
                continue;
            }
            (format!("{k}: {{}}"), v)
        } else {
            continue;
        };
        for value in values.split('|').map(str::trim) {
            let text = format!("(ao: Horizon(slices: 2, steps: 2), {})", field.replace("{}", value));
            if let Err(e) = ssaogen::variant::Variant::from_ron(&text, Path::new("listed.ron")) {
                panic!("`list choices` offers `{value}` but {text} is refused: {e}");
            }
            checked += 1;
        }
    }
    assert!(checked >= 25, "only {checked} values checked:\n{stdout}");
}

#[test]
fn list_presets_names_each_with_its_comment_and_choices() {
    let out = ssaogen(Path::new(ROOT), &["list", "presets"]);
    assert_eq!(out.status.code(), Some(0), "{}", describe(&["list", "presets"], &out));
    let stdout = String::from_utf8_lossy(&out.stdout);
    let presets = ssaogen::variant::load_presets(&ssaogen::assets::Source::presets()).unwrap();
    for named in &presets {
        let text =
            std::fs::read_to_string(Path::new(ROOT).join("presets").join(format!("{}.ron", named.name))).unwrap();
        let line = stdout.lines().find(|l| l.split_whitespace().next() == Some(&named.name)).unwrap_or_else(|| {
            panic!("`{}` is not listed:\n{stdout}", named.name);
        });
        let about = line[named.name.len()..].trim();
        // The comment's first line, or as much of it as its first sentence.
        match text.lines().next().and_then(|l| l.strip_prefix("//")).map(str::trim) {
            Some(first) => assert!(
                about.starts_with(first) || first.starts_with(about.trim_end_matches('.')),
                "`{}`: `{about}` does not start as its comment does (`{first}`)",
                named.name
            ),
            None => assert_eq!(about, "(no comment)", "{}", named.name),
        }
        assert!(stdout.contains(&ssaogen::emit::header::one_line_ron(&named.variant)), "{}", named.name);
    }
    // From a --presets folder: that folder's presets only.
    let dir = temp_dir("presets");
    std::fs::copy(Path::new(ROOT).join("presets/low.ron"), dir.path().join("mine.ron")).unwrap();
    let args = ["--presets", dir.path().to_str().unwrap(), "list", "presets"];
    let out = ssaogen(Path::new(ROOT), &args);
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert_eq!(out.status.code(), Some(0), "{}", describe(&args, &out));
    assert!(stdout.lines().any(|l| l.starts_with("mine ")) && !stdout.contains("gtao-high"), "{stdout}");
}

#[test]
fn generate_targets_writes_only_the_outputs_named() {
    let dir = temp_dir("targets");
    // Unity without HLSL: the port still has naga's HLSL, the .hlsl file is not written.
    let cases: [(&str, &[&str]); 3] = [
        ("unity", &["unity/Low.shader", "unity/LowFeature.cs", "unity/README.md"]),
        (
            "glsl-es,wgsl",
            &[
                "low.wgsl",
                "ao.frag.es.glsl",
                "blur_rows.frag.es.glsl",
                "blur.frag.es.glsl",
                "composite.frag.es.glsl",
                "fullscreen.vert.es.glsl",
            ],
        ),
        (
            "spirv,hlsl,glsl,unreal",
            &[
                "low.spv",
                "low.hlsl",
                "ao.frag.glsl",
                "blur_rows.frag.glsl",
                "blur.frag.glsl",
                "composite.frag.glsl",
                "fullscreen.vert.glsl",
                "unreal/SsaogenLow.uplugin",
                "unreal/Shaders/Low.usf",
                "unreal/Shaders/LowEngine.usf",
                "unreal/Source/SsaogenLow/SsaogenLow.Build.cs",
                "unreal/Source/SsaogenLow/Public/LowShaders.h",
                "unreal/Source/SsaogenLow/Private/SsaogenLowModule.cpp",
                "unreal/Source/SsaogenLow/Private/LowViewExtension.h",
                "unreal/Source/SsaogenLow/Private/LowViewExtension.cpp",
            ],
        ),
    ];
    for (targets, expected) in cases {
        let out_dir = dir.path().join(targets.replace(',', "_"));
        let args = ["generate", "low", "--targets", targets, "--out", out_dir.to_str().unwrap()];
        let out = ssaogen(Path::new(ROOT), &args);
        assert_eq!(out.status.code(), Some(0), "{}", describe(&args, &out));
        let mut want: BTreeSet<PathBuf> = expected.iter().map(|f| Path::new("low").join(f)).collect();
        want.insert(Path::new("low").join("reflection.json"));
        want.insert(Path::new("low").join(ssaogen::emit::MANIFEST));
        assert_eq!(files(&out_dir), want, "--targets {targets}");
        // reflection.json names exactly the language files written.
        let text = std::fs::read_to_string(out_dir.join("low/reflection.json")).unwrap();
        let r: serde_json::Value = serde_json::from_str(&text).unwrap();
        let mut listed: BTreeSet<String> = BTreeSet::new();
        for (key, value) in r["files"].as_object().unwrap() {
            match value {
                serde_json::Value::String(f) => listed.insert(f.clone()),
                serde_json::Value::Object(m) => {
                    listed.extend(m.values().map(|f| f.as_str().unwrap().to_owned()));
                    true
                }
                other => panic!("files.{key}: {other}"),
            };
        }
        let languages: BTreeSet<String> = expected.iter().filter(|f| !f.contains('/')).map(|f| f.to_string()).collect();
        assert_eq!(listed, languages, "--targets {targets}: reflection.json files");
    }
    // An unknown name: clap's error (exit 2), nothing written.
    let bad = dir.path().join("bad");
    let args = ["generate", "low", "--targets", "wgsl,metal", "--out", bad.to_str().unwrap()];
    let out = ssaogen(Path::new(ROOT), &args);
    assert_eq!(out.status.code(), Some(2), "{}", describe(&args, &out));
    assert!(String::from_utf8_lossy(&out.stderr).contains("metal"), "{}", describe(&args, &out));
    assert!(!bad.exists());
}

#[test]
fn render_refuses_outputs_it_cannot_run() {
    let dir = temp_dir("render-target");
    let scene = Path::new(ROOT).join("scenes/sphere_on_plane.ron");
    for target in ["unity", "unreal", "metal"] {
        let args =
            ["render", "--scene", scene.to_str().unwrap(), "--variant", "low", "--target", target, "--out", "out"];
        let out = ssaogen(dir.path(), &args);
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{}", describe(&args, &out));
        let first = stderr.lines().next().unwrap_or("");
        assert!(
            first.starts_with("error: --target: ") && first.contains(&format!("`{target}`")),
            "{}",
            describe(&args, &out)
        );
        assert!(first.contains("wgsl, spirv, hlsl, glsl, glsl-es or all"), "{}", describe(&args, &out));
        assert!(!dir.path().join("out").exists(), "{target}: wrote its --out");
    }
}

/// On a terminal (util-linux `script` gives the command one) `bench` shows a bar for the G-buffer
/// and per reference trace, ticking per row, with the time left; in a pipe there is none.
#[test]
fn progress_shows_on_a_terminal_only() {
    let dir = temp_dir("progress");
    let scene = Path::new(ROOT).join("scenes/sphere_on_plane.ron");
    let cache = dir.path().join("cache");
    let args = [
        BIN,
        "bench",
        "--scene",
        scene.to_str().unwrap(),
        "--variants",
        "low",
        "--size",
        "48x40",
        "--spp",
        "4",
        "--runs",
        "1",
        "--max-seconds",
        "0",
        "--cache",
        cache.to_str().unwrap(),
    ];
    let command = |out: &str| [&args[..], &["--out", out]].concat().join(" ");
    let tty = Command::new("script")
        .args(["-qec", &command("tty"), "/dev/null"])
        .env("TERM", "xterm")
        .current_dir(dir.path())
        .output()
        .expect("run util-linux `script`");
    let shown = String::from_utf8_lossy(&tty.stdout);
    assert_eq!(tty.status.code(), Some(0), "{shown}");
    // 40 rows: the G-buffer and reference bars count rows, not a single step.
    let drawn = |what: &str| shown.split(['\r', '\n']).any(|l| l.contains(what) && l.contains("/40"));
    assert!(drawn("reference r=0.5") && drawn("G-buffer"), "no row-counting bars:\n{shown}");
    assert!(shown.contains("left:"), "no time left shown:\n{shown}");

    std::fs::remove_dir_all(&cache).unwrap();
    let piped = Command::new("sh").args(["-c", &command("pipe")]).current_dir(dir.path()).output().unwrap();
    let stderr = String::from_utf8_lossy(&piped.stderr);
    assert_eq!(piped.status.code(), Some(0), "{stderr}");
    assert!(
        !stderr.contains("left:") && !stderr.contains("reference r=") && !stderr.contains("G-buffer"),
        "a bar in a pipe:\n{stderr}"
    );
}
