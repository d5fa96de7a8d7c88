//! `ssaogen generate` through the built binary: the committed generated/ tree is fresh, output is
//! deterministic, and `--check` reports modified and stale files with exit code 1.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

const BIN: &str = env!("CARGO_BIN_EXE_ssaogen");
const ROOT: &str = env!("CARGO_MANIFEST_DIR");

fn ssaogen(args: &[&str]) -> Output {
    Command::new(BIN).args(args).current_dir(ROOT).output().expect("run the ssaogen binary")
}

fn describe(output: &Output) -> String {
    format!(
        "exit {:?}\n--- stdout\n{}\n--- stderr\n{}",
        output.status.code(),
        String::from_utf8_lossy(&output.stdout),
        String::from_utf8_lossy(&output.stderr)
    )
}

fn temp_dir(what: &str) -> tempfile::TempDir {
    tempfile::Builder::new()
        .prefix(&format!("{what}-"))
        .tempdir_in(env!("CARGO_TARGET_TMPDIR"))
        .expect("create a temp dir under target/")
}

/// Every file under `dir`, by path relative to it, with its bytes.
fn tree(dir: &Path) -> BTreeMap<PathBuf, Vec<u8>> {
    fn walk(root: &Path, dir: &Path, out: &mut BTreeMap<PathBuf, Vec<u8>>) {
        for entry in std::fs::read_dir(dir).unwrap_or_else(|e| panic!("{}: {e}", dir.display())) {
            let path = entry.unwrap().path();
            if path.is_dir() {
                walk(root, &path, out);
            } else {
                let bytes = std::fs::read(&path).unwrap();
                out.insert(path.strip_prefix(root).unwrap().to_owned(), bytes);
            }
        }
    }
    let mut out = BTreeMap::new();
    walk(dir, dir, &mut out);
    out
}

fn generate_into(dir: &Path) {
    let out = ssaogen(&["generate", "--out", dir.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(0), "generate --out {}: {}", dir.display(), describe(&out));
}

/// The committed generated/ must be what the current templates and presets produce.
#[test]
fn committed_generated_tree_is_fresh() {
    assert!(
        Path::new(ROOT).join("generated").is_dir(),
        "generated/ is missing: run `cargo run --release -- generate` and commit it"
    );
    let out = ssaogen(&["generate", "--check"]);
    assert_eq!(
        out.status.code(),
        Some(0),
        "generated/ is stale: run `cargo run --release -- generate` and commit the result\n{}",
        describe(&out)
    );
    assert!(String::from_utf8_lossy(&out.stdout).contains("up to date"), "{}", describe(&out));
}

#[test]
fn generate_twice_gives_byte_identical_trees() {
    let a = temp_dir("generate-a");
    let b = temp_dir("generate-b");
    generate_into(a.path());
    generate_into(b.path());
    let (ta, tb) = (tree(a.path()), tree(b.path()));
    assert!(!ta.is_empty(), "generate wrote nothing");
    assert_eq!(ta.keys().collect::<Vec<_>>(), tb.keys().collect::<Vec<_>>(), "the two runs wrote different file lists");
    let differ: Vec<_> = ta.iter().filter(|(p, bytes)| tb[*p] != **bytes).map(|(p, _)| p).collect();
    assert!(differ.is_empty(), "files differ between two runs: {differ:?}");
    // And a second run into the same folder changes nothing.
    let again = ssaogen(&["generate", "--out", a.path().to_str().unwrap()]);
    assert!(String::from_utf8_lossy(&again.stdout).contains(", 0 changed"), "{}", describe(&again));
    assert_eq!(tree(a.path()), ta);
}

#[test]
fn check_lists_modified_stale_and_missing_files_and_exits_1() {
    let dir = temp_dir("generate-check");
    let out_dir = dir.path().join("out");
    generate_into(&out_dir);
    let fresh = ssaogen(&["generate", "--check", "--out", out_dir.to_str().unwrap()]);
    assert_eq!(fresh.status.code(), Some(0), "a just-generated tree must pass --check: {}", describe(&fresh));

    let modified = out_dir.join("high").join("high.wgsl");
    let mut text = std::fs::read(&modified).expect("generate writes high/high.wgsl");
    text.extend_from_slice(b"// edited by hand\n");
    std::fs::write(&modified, &text).unwrap();
    // A file an earlier version wrote (its manifest lists it) that no variant produces now.
    let stale = out_dir.join("low").join("left-over.glsl");
    std::fs::write(&stale, "// a file no variant produces\n").unwrap();
    let manifest = out_dir.join("low").join(ssaogen::emit::MANIFEST);
    let text = std::fs::read_to_string(&manifest).unwrap();
    std::fs::write(&manifest, text.replacen("\"files\": [", "\"files\": [\n    \"left-over.glsl\",", 1)).unwrap();
    let missing = out_dir.join("medium").join("reflection.json");
    std::fs::remove_file(&missing).unwrap();
    let before = tree(&out_dir);

    let out = ssaogen(&["generate", "--check", "--out", out_dir.to_str().unwrap()]);
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert_eq!(out.status.code(), Some(1), "{}", describe(&out));
    for (kind, path) in [("modified", &modified), ("stale", &stale), ("added", &missing)] {
        let line = format!("{kind:<8} {}", path.display());
        assert!(stdout.lines().any(|l| l == line), "--check should list `{line}`\n{}", describe(&out));
    }
    let listed = stdout.lines().filter(|l| ["modified ", "stale ", "added "].iter().any(|k| l.starts_with(k))).count();
    // The three, and the manifest that no longer lists left-over.glsl.
    assert_eq!(listed, 4, "--check should list exactly the three changes and the manifest\n{}", describe(&out));
    assert!(stdout.contains("4 of "), "{}", describe(&out));
    assert_eq!(tree(&out_dir), before, "--check must not write anything");
}
