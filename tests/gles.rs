//! GLSL ES 3.00 binds by name (src/gpu/gles.rs): reflection.json's `gl_name`s are all the GLES
//! runner knows of the bindings, and binding point 0 and texture unit 0 stay empty, so nothing
//! works by GL's defaults. A wrong name must therefore move the render out of the language budget
//! or fail naming the name; the names as emitted render within budget (tests/render_presets.rs).

use crate::common;

use ssaogen::gpu::Language;
use ssaogen::metrics;
use ssaogen::render::{self, Emitted, Gpus, LANGUAGE_MAX_ABS};
use ssaogen::scene::{GBuffer, Scene};

const VARIANT: &str = "gtao-high";

/// (the edit, its (entry point, binding, gl_name) changes, the error it gives: None = it renders,
/// and its AO is out of budget against the names as emitted).
const EDITS: &[(&str, &[(&str, &str, &str)], Option<&str>)] = &[
    (
        "depth and normal samplers swapped",
        &[("ao", "depth_tex", "_group_0_binding_2_fs"), ("ao", "normal_tex", "_group_0_binding_1_fs")],
        None,
    ),
    (
        "the block's instance name (what gl_name held before)",
        &[("ao", "params", "_group_0_binding_0_fs")],
        Some("gl_name `_group_0_binding_0_fs` (params in ao) is not a uniform"),
    ),
    (
        "a misspelt sampler",
        &[("composite", "color_tex", "_group_0_binding_3")],
        Some("gl_name `_group_0_binding_3` (color_tex in composite) is not a uniform"),
    ),
];

#[test]
fn glsl_es_binds_by_the_names_in_reflection_json() {
    let gpus = Gpus::software();
    let scene = Scene::load(&common::root().join("scenes/sphere_on_plane.ron")).unwrap_or_else(|e| panic!("{e}"));
    let g = GBuffer::render(&scene);
    let inputs = render::inputs(&scene, &g, Default::default());
    let tmp = tempfile::Builder::new().prefix("gles-names-").tempdir_in(env!("CARGO_TARGET_TMPDIR")).unwrap();
    let dir = tmp.path().join(VARIANT);
    common::copy_dir(&common::root().join("generated").join(VARIANT), &dir);
    let json = std::fs::read_to_string(dir.join("reflection.json")).unwrap();
    let run = || {
        let emitted = Emitted::from_dir(&dir).unwrap_or_else(|e| panic!("{e}"));
        render::run_language(&gpus, Language::GlslEs, &emitted, &inputs, &ssaogen::progress::none())
    };
    let truth = run().unwrap_or_else(|e| panic!("{e}"));
    assert!(truth.adapter.contains("llvmpipe") && truth.adapter.contains("GLES"), "ran on {}", truth.adapter);
    let mut failures = Vec::new();
    for (what, changes, error) in EDITS {
        let mut r: serde_json::Value = serde_json::from_str(&json).unwrap();
        for (entry, binding, name) in *changes {
            let b = r["bindings"].as_array_mut().unwrap().iter_mut().find(|b| b["name"] == *binding).unwrap();
            assert!(b["gl_name"].get(*entry).is_some(), "{what}: {binding} is not used by {entry}");
            b["gl_name"][*entry] = (*name).into();
        }
        std::fs::write(dir.join("reflection.json"), serde_json::to_string_pretty(&r).unwrap()).unwrap();
        match (run(), error) {
            (Ok(rendered), None) => {
                let d = metrics::diff(&rendered.ao, &truth.ao);
                if d.max_abs <= LANGUAGE_MAX_ABS {
                    failures.push(format!("{what}: renders like the emitted names (AO max diff {:.2e})", d.max_abs));
                }
            }
            (Err(e), Some(expected)) if e.to_string().contains(expected) => {}
            (Ok(_), Some(expected)) => failures.push(format!("{what}: rendered, expected an error with `{expected}`")),
            (Err(e), _) => failures.push(format!("{what}: {e}")),
        }
    }
    assert!(failures.is_empty(), "{} failures:\n{}", failures.len(), failures.join("\n"));
}
