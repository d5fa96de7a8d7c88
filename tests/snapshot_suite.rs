//! `ssaogen snapshot`, through the binary: the project's own goldens (tests/golden/suite.ron)
//! pass through it; a suite made from nothing goes through test, review, accept and reject as the
//! README describes; bad input (tests/snapshot_suite/bad/*.ron) exits 2 with the file and field
//! and writes nothing.

use crate::common;

use std::path::Path;

use serde::Deserialize;

fn run(dir: &Path, args: &[&str]) -> (Option<i32>, String, String) {
    let out = common::ssaogen(dir, args);
    (
        out.status.code(),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

/// Every file under `dir`, relative, sorted, with its bytes.
fn tree(dir: &Path) -> Vec<(String, Vec<u8>)> {
    let mut out = Vec::new();
    let mut stack = vec![dir.to_owned()];
    while let Some(d) = stack.pop() {
        for entry in std::fs::read_dir(&d).unwrap() {
            let path = entry.unwrap().path();
            if path.is_dir() {
                stack.push(path);
            } else {
                let rel = path.strip_prefix(dir).unwrap().to_string_lossy().into_owned();
                out.push((rel, std::fs::read(&path).unwrap()));
            }
        }
    }
    out.sort();
    out
}

#[test]
fn the_projects_goldens_pass_through_snapshot_test() {
    let report = tempfile::tempdir().unwrap();
    let report_dir = report.path().join("report");
    let goldens = common::root().join("tests/golden");
    let before = tree(&goldens);
    let args = ["snapshot", "test", "--suite", "tests/golden/suite.ron", "--report", report_dir.to_str().unwrap()];
    let (code, stdout, stderr) = run(common::root(), &args);
    assert_eq!(code, Some(0), "stdout:\n{stdout}\nstderr:\n{stderr}");
    let presets = std::fs::read_dir(common::root().join("presets")).unwrap().count();
    let scenes = common::files(&common::root().join("scenes"), "ron").len();
    let cases = presets * scenes;
    assert!(stdout.contains(&format!("{cases} cases, {cases} passed")), "{stdout}");
    assert_eq!(tree(&goldens), before, "a passing run changed tests/golden/");
    let junit = std::fs::read_to_string(report_dir.join("junit.xml")).unwrap();
    assert!(junit.contains(&format!("tests=\"{cases}\" failures=\"0\"")), "{junit}");
}

#[test]
fn a_suite_goes_from_nothing_to_ci_and_settles_changes_one_case_at_a_time() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path();
    let ok = |args: &[&str], want: i32| {
        let (code, stdout, stderr) = run(dir, args);
        assert_eq!(code, Some(want), "{args:?}\nstdout:\n{stdout}\nstderr:\n{stderr}");
        stdout
    };
    std::fs::write(dir.join("mine.ron"), "(ao: Horizon(slices: 2, steps: 2), blur: Box4x4)").unwrap();
    ok(&["snapshot", "init", "mine.ron", "low"], 0);
    // init replaces nothing.
    let (code, _, stderr) = run(dir, &["snapshot", "init", "low"]);
    assert_eq!(code, Some(2), "{stderr}");
    let suite = std::fs::read_to_string(dir.join("snapshots.ron")).unwrap();
    std::fs::write(dir.join("snapshots.ron"), suite.replace("(128, 128)", "(32, 32)")).unwrap();

    let first = ok(&["snapshot", "test"], 1);
    assert!(first.contains("4 cases, 0 passed, 4 new"), "{first}");
    let case = "cornell/mine/wgsl";
    let golden = dir.join("golden").join(case);
    assert!(golden.join("ao.new.exr").is_file() && golden.join("pending.json").is_file());
    let report = std::fs::read_to_string(dir.join("snapshot-report/report.html")).unwrap();
    assert!(report.contains(case) && report.contains("data:image/png;base64,"), "report lacks the case's images");
    let junit = std::fs::read_to_string(dir.join("snapshot-report/junit.xml")).unwrap();
    assert!(junit.contains("failures=\"4\""), "{junit}");

    ok(&["snapshot", "accept", "--all"], 0);
    assert!(golden.join("ao.exr").is_file() && !golden.join("pending.json").exists());
    let passed = ok(&["snapshot", "test"], 0);
    assert!(passed.contains("4 cases, 4 passed"), "{passed}");
    let goldens_before = tree(&dir.join("golden"));

    // A knob change shows as changed in the cases of that variant only, with a difference picture.
    std::fs::write(dir.join("mine.ron"), "(ao: Horizon(slices: 2, steps: 2), blur: Box4x4, params: (radius: 0.7))")
        .unwrap();
    let changed = ok(&["snapshot", "test"], 1);
    assert!(changed.contains(&format!("Changed {case}")) && !changed.contains("/low/"), "{changed}");
    assert!(golden.join("ao.diff.png").is_file());
    // Rejecting keeps every golden; reviewing accepts the one answered `a` and leaves the other.
    ok(&["snapshot", "reject", case], 0);
    let after_reject: Vec<_> = tree(&dir.join("golden"))
        .into_iter()
        .filter(|(p, _)| !p.contains(".new.") && !p.contains(".diff.") && !p.ends_with("pending.json"))
        .collect();
    assert_eq!(after_reject, goldens_before, "reject changed a golden");
    ok(&["snapshot", "test"], 1);
    let review = {
        use std::io::Write;
        let mut child = std::process::Command::new(env!("CARGO_BIN_EXE_ssaogen"))
            .args(["snapshot", "review"])
            .current_dir(dir)
            .stdin(std::process::Stdio::piped())
            .stdout(std::process::Stdio::piped())
            .spawn()
            .unwrap();
        child.stdin.take().unwrap().write_all(b"a\ns\n").unwrap();
        let out = child.wait_with_output().unwrap();
        assert!(out.status.success());
        String::from_utf8_lossy(&out.stdout).into_owned()
    };
    assert!(review.contains("1 accepted, 0 rejected, 1 left pending"), "{review}");
    let last = ok(&["snapshot", "test"], 1);
    assert!(last.contains("3 passed, 1 new or changed"), "{last}");
    // A name that is not pending is bad input.
    let (code, _, stderr) = run(dir, &["snapshot", "accept", "cornell/low/wgsl"]);
    assert_eq!(code, Some(2), "{stderr}");
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct BadCase {
    /// The suite file's text.
    suite: String,
    /// Whether the goldens folder `golden` exists (default yes).
    #[serde(default = "yes")]
    goldens: bool,
    /// Files written first (path under the case folder, text).
    #[serde(default)]
    write: Vec<(String, String)>,
    /// Run the suite at this size and accept it all first.
    #[serde(default)]
    accepted_at: Option<(u32, u32)>,
    /// What stderr starts with after `error: `; [DIR] is the case folder.
    starts_with: String,
    contains: String,
}

fn yes() -> bool {
    true
}

#[test]
fn bad_suites_exit_2_with_the_file_and_field_and_write_nothing() {
    let files = common::files(&common::root().join("tests/snapshot_suite/bad"), "ron");
    assert!(files.len() >= 8, "tests/snapshot_suite/bad lost cases: {files:?}");
    let mut problems = Vec::new();
    for file in files {
        let name = common::stem(&file);
        let case: BadCase =
            ron::from_str(&std::fs::read_to_string(&file).unwrap()).unwrap_or_else(|e| panic!("{name}: {e}"));
        let tmp = tempfile::tempdir().unwrap();
        let dir = tmp.path();
        std::fs::create_dir_all(dir.join("scenes")).unwrap();
        std::fs::copy(common::root().join("scenes/cornell.ron"), dir.join("scenes/cornell.ron")).unwrap();
        if case.goldens {
            std::fs::create_dir_all(dir.join("golden")).unwrap();
        }
        if let Some((w, h)) = case.accepted_at {
            let first = case.suite.replace("size: (24, 24)", &format!("size: ({w}, {h})"));
            std::fs::write(dir.join("snapshots.ron"), first).unwrap();
            assert_eq!(run(dir, &["snapshot", "test"]).0, Some(1), "{name}: first run");
            assert_eq!(run(dir, &["snapshot", "accept", "--all"]).0, Some(0), "{name}: accept");
            std::fs::remove_dir_all(dir.join("snapshot-report")).unwrap();
        }
        for (path, text) in &case.write {
            let path = dir.join(path);
            std::fs::create_dir_all(path.parent().unwrap()).unwrap();
            std::fs::write(path, text).unwrap();
        }
        std::fs::write(dir.join("snapshots.ron"), &case.suite).unwrap();
        let before = tree(dir);
        let (code, stdout, stderr) = run(dir, &["snapshot", "test"]);
        let first = stderr.lines().next().unwrap_or("").replace(&dir.display().to_string(), "[DIR]");
        // The suite is named relative to the folder it runs in.
        let first = first
            .replace("error: snapshots.ron", "error: [DIR]/snapshots.ron")
            .replace("error: golden/", "error: [DIR]/golden/")
            .replace("error: nowhere", "error: [DIR]/nowhere");
        if code != Some(2) {
            problems.push(format!("{name}: exit {code:?}, want 2\nstdout:\n{stdout}\nstderr:\n{stderr}"));
        }
        if !first.starts_with(&format!("error: {}", case.starts_with)) || !stderr.contains(&case.contains) {
            problems.push(format!(
                "{name}: stderr should start with `error: {}` and contain `{}`, got:\n{first}",
                case.starts_with, case.contains
            ));
        }
        if stderr.contains("panicked") {
            problems.push(format!("{name}: panicked:\n{stderr}"));
        }
        if tree(dir) != before {
            problems.push(format!("{name}: files changed on bad input"));
        }
    }
    assert!(problems.is_empty(), "{}", problems.join("\n\n"));
}
