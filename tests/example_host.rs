//! examples/host.rs, the host a user can copy (wgpu, serde and an EXR crate, nothing of ssaogen's
//! own), runs every preset and variants of every output and of a bottom-left profile on a
//! G-buffer folder, and gives what `ssaogen render --gbuffer` gives, value for value within the
//! language budget. `cargo test` builds the example; the test fails when it is not built.

use crate::common;

use std::path::{Path, PathBuf};

use ssaogen::image_io;
use ssaogen::render::{LANGUAGE_MAX_ABS, LANGUAGE_MEAN_ABS};

fn host_binary() -> PathBuf {
    let bin = Path::new(env!("CARGO_BIN_EXE_ssaogen")).parent().unwrap().join("examples/host");
    assert!(
        bin.is_file(),
        "{} is not built: `cargo build --release --example host` (cargo test builds it)",
        bin.display()
    );
    bin
}

fn ok(cmd: &mut std::process::Command) {
    let out = cmd.output().unwrap();
    assert!(
        out.status.success(),
        "{cmd:?}\n{}\n{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
}

#[test]
fn the_example_host_renders_what_ssaogen_renders() {
    let host = host_binary();
    let tmp = tempfile::tempdir().unwrap();
    let root = common::root();
    // (G-buffer convention flags, variants): the presets on the canonical inputs, and variants
    // of the other outputs and of a profile whose rows run bottom first.
    let extra = tmp.path().join("variants");
    std::fs::create_dir_all(&extra).unwrap();
    let write = |name: &str, text: &str| {
        let path = extra.join(name);
        std::fs::write(&path, text).unwrap();
        path.to_string_lossy().into_owned()
    };
    let visibility = write(
        "vis-mb.ron",
        "(ao: Horizon(slices: 2, steps: 2, bent_normals: true), blur: Box4x4, output: Visibility, multi_bounce: Gtao)",
    );
    let unity_gl =
        write("unity-gl.ron", "(profile: UnityUrpOpenGl, ao: Horizon(slices: 2, steps: 2), resolution: Half)");
    let presets: Vec<String> = common::files(&root.join("presets"), "ron").iter().map(|p| common::stem(p)).collect();
    let runs: Vec<(Vec<&str>, Vec<String>)> =
        vec![(vec![], [presets, vec![visibility]].concat()), (vec!["--profile", "UnityUrpOpenGl"], vec![unity_gl])];
    let ssaogen = env!("CARGO_BIN_EXE_ssaogen");
    let mut failures = Vec::new();
    for (k, (flags, variants)) in runs.iter().enumerate() {
        let frames = tmp.path().join(format!("frames-{k}"));
        let mut args = vec![
            "gbuffer",
            "--scene",
            "scenes/cornell.ron",
            "--size",
            "48x40",
            "--exr",
            "--out",
            frames.to_str().unwrap(),
        ];
        args.extend(flags.iter().copied());
        ok(std::process::Command::new(ssaogen).current_dir(root).args(&args));
        for variant in variants {
            let name = common::stem(Path::new(variant));
            let generated = tmp.path().join("generated");
            ok(std::process::Command::new(ssaogen).current_dir(root).args([
                "generate",
                variant,
                "--targets",
                "wgsl",
                "--out",
                generated.to_str().unwrap(),
            ]));
            let ours = tmp.path().join(format!("ours-{k}-{name}"));
            let theirs = tmp.path().join(format!("host-{k}-{name}"));
            let descriptor = frames.join("gbuffer.ron");
            ok(std::process::Command::new(ssaogen).current_dir(root).args([
                "render",
                "--gbuffer",
                descriptor.to_str().unwrap(),
                "--variant",
                variant,
                "--out",
                ours.to_str().unwrap(),
            ]));
            ok(std::process::Command::new(&host).current_dir(root).args([
                generated.join(&name).as_os_str(),
                frames.as_os_str(),
                theirs.as_os_str(),
            ]));
            let last = if ours.join("final.exr").exists() { "final.exr" } else { "visibility_output.exr" };
            let pairs = [
                (
                    image_io::read_exr_gray(&ours.join("visibility.exr")).unwrap().2,
                    image_io::read_exr_rgba(&theirs.join("visibility.exr"))
                        .unwrap()
                        .2
                        .iter()
                        .map(|p| p[0])
                        .collect::<Vec<f32>>(),
                ),
                (
                    bytemuck::cast_slice(&image_io::read_exr_rgba(&ours.join(last)).unwrap().2).to_vec(),
                    bytemuck::cast_slice(&image_io::read_exr_rgba(&theirs.join("final.exr")).unwrap().2).to_vec(),
                ),
            ];
            for (image, (a, b)) in ["visibility", "output"].iter().zip(pairs) {
                let d = ssaogen::metrics::diff(&a, &b);
                if a.len() != b.len()
                    || d.nonfinite_mismatch > 0
                    || !(d.max_abs <= LANGUAGE_MAX_ABS)
                    || !(d.mean_abs <= LANGUAGE_MEAN_ABS)
                {
                    failures.push(format!(
                        "{name} {image}: max {:.2e} mean {:.2e} ({} values against {})",
                        d.max_abs,
                        d.mean_abs,
                        b.len(),
                        a.len()
                    ));
                }
            }
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
