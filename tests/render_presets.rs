//! Every preset, as committed in generated/, runs on every scene in scenes/*.ron in all four
//! languages (WGSL, SPIR-V and HLSL on lavapipe, GLSL on llvmpipe's GL). The languages must agree
//! with each other; the WGSL renders' golden images are a snapshot suite
//! (tests/golden/suite.ron, run by tests/snapshot_suite.rs).

use crate::common;

use ssaogen::gpu::Language;
use ssaogen::render::{self, Agreement, Emitted, Gpus};
use ssaogen::scene::{GBuffer, Scene};

#[test]
fn presets_agree_across_languages_and_match_goldens() {
    let gpus = Gpus::software();
    let root = common::root();
    let mut failures = Vec::new();
    let mut report = String::new();
    for scene_path in common::files(&root.join("scenes"), "ron") {
        let scene = Scene::load(&scene_path).unwrap_or_else(|e| panic!("{e}"));
        let g = GBuffer::render(&scene);
        let inputs = render::inputs(&scene, &g, Default::default());
        for preset in common::files(&root.join("presets"), "ron") {
            let name = common::stem(&preset);
            let emitted = Emitted::from_dir(&root.join("generated").join(&name))
                .unwrap_or_else(|e| panic!("{e} (run `cargo run -- generate`)"));
            let results = render::run_languages(&gpus, &emitted, &inputs, &Language::ALL)
                .unwrap_or_else(|e| panic!("{}: {e}", scene_path.display()));
            let agreement = Agreement::of(&results, &emitted.layout).expect("four results");
            let case = format!("{}/{name}", common::stem(&scene_path));
            let gap = agreement
                .precision_gap
                .as_ref()
                .map(|g| format!(", f32 vs f16: AO max {:.2e} mean {:.2e}", g.ao.max_abs, g.ao.mean_abs))
                .unwrap_or_default();
            report.push_str(&format!(
                "{case} on {}: AO max diff {:.2e}, color max diff {:.2e}{gap}\n",
                results[0].1.adapter,
                agreement.max_ao(),
                agreement.max_color()
            ));
            failures.extend(common::disagreements(&case, &agreement));
            let (_, wgsl) = &results[0];
            assert!(
                wgsl.adapter.contains("llvmpipe") || std::env::var("SSAOGEN_ADAPTER").is_ok(),
                "expected lavapipe, ran on {}",
                wgsl.adapter
            );
        }
    }
    println!("{report}");
    assert!(failures.is_empty(), "{} failures:\n{}", failures.len(), failures.join("\n"));
}
