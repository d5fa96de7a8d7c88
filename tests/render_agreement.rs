//! `ssaogen render --target all` is a check: it exits 1 and names the languages when they
//! disagree beyond the budget (ssaogen::render::LANGUAGE_MAX_ABS), 0 when they agree.
//!
//! The disagreement is a real one, not an injected number: issue 12's, on the irregular rock of
//! scenes/hard/rock_512.ron, rendered with a copy of templates/ that puts back the three lines the
//! fix changed (the tap's surface point reached from the near plane instead of from the kernel
//! point, DepthCompare's hard step, the renormalised unit normal). On Mesa 22.3.6 one tap of
//! `medium` then ties with the bias to the last bit and flips between GLSL (450 and ES) and WGSL.

use crate::common;

use std::path::Path;
use std::process::Command;

const BIN: &str = env!("CARGO_BIN_EXE_ssaogen");

/// The lines the fix of issue 12 changed: (file, line now, line before).
const BEFORE_THE_FIX: [(&str, &str, &str); 3] = [
    (
        "common.wgsl",
        "    let on_ray = k + dir * (dot(texel_centre - k, texel_normal) / denom);",
        "    let on_ray = view_position(pixel, 1.0, size) + dir * (dot(texel_centre - view_position(pixel, 1.0, size), texel_normal) / denom);",
    ),
    (
        "formula/depth_compare.wgsl",
        "    let occluded = clamp((s.z - k.z - params.bias) / ramp, 0.0, 1.0);",
        "    let occluded = select(0.0, 1.0, s.z >= k.z + params.bias);",
    ),
    ("common.wgsl", "    if abs(len2 - 1.0) <= 1e-6 {", "    if false {"),
];

/// Runs `render --target all` on the scene; returns the exit code and stdout + stderr.
fn render_all(templates: Option<&Path>, out: &Path) -> (Option<i32>, String) {
    let mut cmd = Command::new(BIN);
    if let Some(t) = templates {
        cmd.arg("--templates").arg(t);
    }
    let run = cmd
        .args(["render", "--variant", "medium", "--target", "all", "--scene"])
        .arg(common::root().join("scenes/hard/rock_512.ron"))
        .arg("--out")
        .arg(out)
        .output()
        .unwrap();
    let output = String::from_utf8_lossy(&run.stdout).into_owned() + &String::from_utf8_lossy(&run.stderr);
    (run.status.code(), output)
}

#[test]
fn render_all_exits_1_and_names_the_languages_that_disagree() {
    let tmp = tempfile::Builder::new().prefix("render-agreement-").tempdir_in(env!("CARGO_TARGET_TMPDIR")).unwrap();
    let before = tmp.path().join("templates-before-the-fix");
    common::copy_dir(&common::root().join("templates"), &before);
    for (file, now, then) in BEFORE_THE_FIX {
        let path = before.join(file);
        let text = std::fs::read_to_string(&path).unwrap();
        assert_eq!(text.matches(now).count(), 1, "{file} no longer holds `{now}`: update this test");
        std::fs::write(&path, text.replace(now, then)).unwrap();
    }

    let (code, stdout) = render_all(Some(&before), &tmp.path().join("before"));
    assert_eq!(code, Some(1), "{stdout}");
    // Both GLSL files go through Mesa's GLSL compiler, so the tap flips in both.
    let failed: Vec<&str> = stdout.lines().filter(|l| l.starts_with("FAILED: ")).collect();
    assert_eq!(failed.len(), 2, "{stdout}");
    for (line, language) in failed.iter().zip(["glsl", "glsl-es"]) {
        let expected =
            format!("FAILED: {language} disagrees with wgsl beyond the budget (max 1e-3, mean 1e-6): AO max |diff| ");
        assert!(line.starts_with(&expected), "{stdout}");
    }
    // The images are still written, one set per language, to look at the difference.
    for language in ["wgsl", "spirv", "hlsl", "glsl", "glsl-es"] {
        assert!(tmp.path().join("before").join(language).join("visibility.exr").is_file(), "{language}");
    }

    let (code, stdout) = render_all(None, &tmp.path().join("after"));
    assert_eq!(code, Some(0), "{stdout}");
    assert!(!stdout.contains("FAILED"), "{stdout}");
    // Four languages and Dawn (the test command installs its host), each against wgpu's WGSL.
    assert_eq!(stdout.lines().filter(|l| l.contains(" vs wgsl: AO max |diff| ")).count(), 5, "{stdout}");
    assert!(stdout.contains("\ndawn vs wgsl: "), "{stdout}");
}
