//! Shared by the integration tests: the crate's folders, golden images, and the G-buffer of a
//! scene file.

#![allow(dead_code)]

use std::path::{Path, PathBuf};

pub mod invariants;

/// A message for every language whose AO or final color is outside the budget
/// (ssaogen::render::LANGUAGE_MAX_ABS and friends, with what they were measured on), and for an
/// f16 variant whose f32 runs are further from its f16 runs than the f16 budget.
pub fn disagreements(case: &str, agreement: &ssaogen::render::Agreement) -> Vec<String> {
    agreement.outside_budget().into_iter().map(|line| format!("{case}: {line}")).collect()
}

/// The CLI context tests compose with. SSAOGEN_TEST_TEMPLATES names another templates folder,
/// to check that a test fails when a guard is removed from a copy.
pub fn context() -> ssaogen::context::Context {
    ssaogen::context::Context::new(std::env::var_os("SSAOGEN_TEST_TEMPLATES").map(PathBuf::from), None)
}

pub fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

/// Files in `dir` with extension `ext`, sorted: tests iterate data folders, so adding a file
/// adds a case.
pub fn files(dir: &Path, ext: &str) -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = std::fs::read_dir(dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == ext))
        .collect();
    v.sort();
    v
}

pub fn stem(path: &Path) -> String {
    path.file_stem().and_then(|s| s.to_str()).unwrap_or_default().to_owned()
}

/// A proptest runner on a fixed seed, so CI cannot fail on a commit that did not cause it:
/// `SSAOGEN_PROPTEST_SEED=<u64>` replays another seed, `=random` draws one (a longer
/// exploration outside CI). The seed is printed either way.
#[allow(dead_code)]
pub fn proptest_runner(config: proptest::test_runner::Config) -> proptest::test_runner::TestRunner {
    use proptest::test_runner::{RngAlgorithm, TestRng, TestRunner};
    const CI_SEED: u64 = 0x55a0_9e4e_0000_0013;
    let seed = match std::env::var("SSAOGEN_PROPTEST_SEED").ok().as_deref() {
        None => CI_SEED,
        Some("random") => {
            std::time::SystemTime::now().duration_since(std::time::UNIX_EPOCH).map_or(CI_SEED, |d| d.as_nanos() as u64)
        }
        Some(text) => text.parse().unwrap_or_else(|_| panic!("SSAOGEN_PROPTEST_SEED={text}: not a u64 or `random`")),
    };
    println!("proptest seed {seed} (SSAOGEN_PROPTEST_SEED={seed} replays it)");
    let mut bytes = [0u8; 32];
    for (i, chunk) in bytes.chunks_mut(8).enumerate() {
        chunk.copy_from_slice(&seed.wrapping_add(i as u64).to_le_bytes());
    }
    TestRunner::new_with_rng(config, TestRng::from_seed(RngAlgorithm::ChaCha, &bytes))
}

/// Copies a folder tree (a templates copy to edit, say).
pub fn copy_dir(from: &Path, to: &Path) {
    std::fs::create_dir_all(to).unwrap();
    for entry in std::fs::read_dir(from).unwrap() {
        let entry = entry.unwrap();
        let target = to.join(entry.file_name());
        if entry.path().is_dir() {
            copy_dir(&entry.path(), &target);
        } else {
            std::fs::copy(entry.path(), &target).unwrap();
        }
    }
}

/// Runs the built binary in `dir`.
pub fn ssaogen(dir: &Path, args: &[&str]) -> std::process::Output {
    std::process::Command::new(env!("CARGO_BIN_EXE_ssaogen"))
        .args(args)
        .current_dir(dir)
        .output()
        .expect("run the ssaogen binary")
}

/// A run's command line, exit code, stdout and stderr, for a failure message.
pub fn describe(args: &[&str], out: &std::process::Output) -> String {
    format!(
        "ssaogen {}: exit {:?}\n--- stdout\n{}--- stderr\n{}",
        args.join(" "),
        out.status.code(),
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    )
}
