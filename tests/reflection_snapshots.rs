//! One insta snapshot of reflection.json per preset: `reflection@<preset>.ron`. A new preset file
//! adds a snapshot (new snapshots fail until reviewed: `cargo insta review`, or
//! `INSTA_UPDATE=always cargo test --test reflection_snapshots` and read the .snap files).

use ssaogen::cli::Context;
use ssaogen::emit;

#[test]
fn reflection() {
    let ctx = Context::new(None, None);
    insta::glob!("../presets", "*.ron", |path| {
        let name = path
            .file_stem()
            .and_then(|s| s.to_str())
            .expect("preset file name");
        let named = ctx
            .variants(&[name.to_owned()])
            .unwrap_or_else(|e| panic!("{e}"))
            .remove(0);
        let composed = ctx
            .composer
            .compose(&named)
            .unwrap_or_else(|e| panic!("{e}"));
        let files = emit::emit(&composed).unwrap_or_else(|e| panic!("{e}"));
        let reflection = files
            .iter()
            .find(|f| f.name == "reflection.json")
            .expect("emit writes reflection.json");
        let text = std::str::from_utf8(&reflection.bytes).expect("reflection.json is UTF-8");
        // Parse it too, so a snapshot of broken JSON can never be accepted.
        serde_json::from_str::<serde_json::Value>(text).expect("reflection.json is valid JSON");
        insta::assert_snapshot!(text);
    });
}
