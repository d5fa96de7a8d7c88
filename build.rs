//! Builds templates/ and presets/ into the binary, so that a copied or `cargo install`ed ssaogen
//! runs without its checkout (src/assets.rs reads them; `--templates` and `--presets` still read
//! folders). Writes `$OUT_DIR/assets.rs`: one `(path, include_str!(file))` pair per file, sorted
//! by path. `include_str!` makes rustc rebuild when a file changes; `rerun-if-changed` on the
//! folders makes Cargo rerun this script when a file is added or removed (the `include_dir`
//! crate misses added files: github.com/Michael-F-Bryan/include_dir/issues/120).

use std::path::{Path, PathBuf};

/// Files under `dir` as (path relative to `root` with `/` separators, absolute path); hidden
/// files (editor backups, `.DS_Store`) are left out.
fn walk(root: &Path, dir: &Path, out: &mut Vec<(String, PathBuf)>) {
    let entries = std::fs::read_dir(dir).unwrap_or_else(|e| panic!("{}: {e}", dir.display()));
    for entry in entries {
        let path = entry.unwrap_or_else(|e| panic!("{}: {e}", dir.display())).path();
        if path.file_name().is_some_and(|n| n.to_string_lossy().starts_with('.')) {
            continue;
        }
        if path.is_dir() {
            walk(root, &path, out);
        } else {
            let rel = path.strip_prefix(root).expect("under root");
            let rel: Vec<String> = rel.components().map(|c| c.as_os_str().to_string_lossy().into_owned()).collect();
            out.push((rel.join("/"), path.canonicalize().unwrap_or_else(|e| panic!("{}: {e}", path.display()))));
        }
    }
}

fn main() {
    let manifest = PathBuf::from(std::env::var_os("CARGO_MANIFEST_DIR").expect("cargo sets CARGO_MANIFEST_DIR"));
    let mut code = String::from("// Written by build.rs: the files of templates/ and presets/.\n");
    for (name, folder) in [("TEMPLATES", "templates"), ("PRESETS", "presets")] {
        println!("cargo:rerun-if-changed={folder}");
        let root = manifest.join(folder);
        let mut files = Vec::new();
        walk(&root, &root, &mut files);
        files.sort();
        code.push_str(&format!("pub static {name}: &[(&str, &str)] = &[\n"));
        for (rel, path) in files {
            code.push_str(&format!("    ({rel:?}, include_str!({:?})),\n", path.display().to_string()));
        }
        code.push_str("];\n");
    }
    // The scenes `snapshot init` writes for a new suite: the top-level scene files that need no
    // mesh file, so that they stand alone.
    println!("cargo:rerun-if-changed=scenes");
    let scenes = manifest.join("scenes");
    let mut files = Vec::new();
    for entry in std::fs::read_dir(&scenes).unwrap_or_else(|e| panic!("{}: {e}", scenes.display())) {
        let path = entry.unwrap_or_else(|e| panic!("{}: {e}", scenes.display())).path();
        let text =
            if path.extension().is_some_and(|e| e == "ron") { std::fs::read_to_string(&path).ok() } else { None };
        if text.is_some_and(|t| !t.contains("Mesh(")) {
            let name = path.file_name().expect("a file").to_string_lossy().into_owned();
            files.push((name, path.canonicalize().unwrap_or_else(|e| panic!("{}: {e}", path.display()))));
        }
    }
    files.sort();
    code.push_str("pub static SCENES: &[(&str, &str)] = &[\n");
    for (rel, path) in files {
        code.push_str(&format!("    ({rel:?}, include_str!({:?})),\n", path.display().to_string()));
    }
    code.push_str("];\n");
    println!("cargo:rerun-if-changed=build.rs");
    let out = PathBuf::from(std::env::var_os("OUT_DIR").expect("cargo sets OUT_DIR")).join("assets.rs");
    std::fs::write(&out, code).unwrap_or_else(|e| panic!("{}: {e}", out.display()));
}
