//! The sampled permutation matrix (matrix::sampled: every stage combination, and every kernel
//! and blur at each other resolution x precision) and every output choice (matrix::outputs)
//! render in WGSL on lavapipe on one small scene: every variant composes, its pipelines build,
//! and its output is finite with AO in [0, 1].

use crate::common;

use ssaogen::context::Context;
use ssaogen::gpu::Language;
use ssaogen::render::{self, Emitted, Gpus};
use ssaogen::scene::{GBuffer, Scene};
use ssaogen::variant::matrix;

#[test]
fn sampled_matrix_renders_in_wgsl() {
    let ctx = Context::new(None, None);
    let scene = Scene::load(&common::root().join("scenes/cornell.ron")).unwrap_or_else(|e| panic!("{e}"));
    let g = GBuffer::render_at(&scene, 64, 64);
    let inputs = render::inputs(&scene, &g, Default::default());
    let scratch = render::scratch_dir("matrix-test").unwrap();
    let gpus = Gpus::software();
    let variants = [matrix::sampled(), matrix::outputs()].concat();
    let mut failures = Vec::new();
    for named in &variants {
        let emitted = Emitted::write(&ctx.composer, named, scratch.path()).unwrap_or_else(|e| panic!("{e}"));
        match render::run_languages(&gpus, &emitted, &inputs, &[Language::Wgsl]) {
            Err(e) => failures.push(format!("{}: {e}", named.name)),
            Ok(results) => {
                let r = &results[0].1;
                let bad_ao = r.ao_raw.iter().chain(&r.ao).filter(|v| !(0.0..=1.0).contains(*v)).count();
                let bad_color = r.final_color.iter().flatten().filter(|v| !v.is_finite() || **v < 0.0).count();
                if bad_ao + bad_color > 0 {
                    failures.push(format!(
                        "{}: {bad_ao} AO values outside [0, 1], {bad_color} bad color values",
                        named.name
                    ));
                }
            }
        }
        let _ = std::fs::remove_dir_all(&emitted.dir);
    }
    assert!(failures.is_empty(), "{} of {} variants failed:\n{}", failures.len(), variants.len(), failures.join("\n"));
}
