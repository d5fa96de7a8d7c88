//! `ssaogen plan` on the scenes in tests/plan/*.ron (one case per file): the planner keeps and
//! drops what each case expects, a measured drop moves the final color by at most 1/255 in all
//! five languages, and the planned module really is smaller in every language (read back from
//! the emitted files with naga and glslang).

use crate::common;

use serde::Deserialize;
use ssaogen::context::Context;
use ssaogen::gpu::Language;
use ssaogen::plan::{self, Effect};
use ssaogen::render::{self, Emitted, Gpus};
use ssaogen::scene::{GBuffer, Scene};

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct Case {
    scene: String,
    variant: String,
    kept: Vec<String>,
    dropped: Vec<String>,
}

fn effect_named(name: &str) -> Effect {
    *Effect::ALL.iter().find(|e| e.name() == name).unwrap_or_else(|| panic!("unknown effect {name}"))
}

#[test]
fn planner_cases() {
    let ctx = Context::new(None, None);
    let gpus = Gpus::software();
    let mut failures = Vec::new();
    for case_path in common::files(&common::root().join("tests/plan"), "ron") {
        let case: Case = ron::from_str(&std::fs::read_to_string(&case_path).unwrap())
            .unwrap_or_else(|e| panic!("{}: {e}", case_path.display()));
        let name = common::stem(&case_path);
        let scene = Scene::load(&common::root().join(&case.scene)).unwrap_or_else(|e| panic!("{e}"));
        let g = GBuffer::render(&scene);
        let requested = ssaogen::variant::resolve(&ctx.presets, &case.variant).unwrap();
        let p = plan::plan(&ctx.composer, &gpus, &scene, &g, &requested, &ssaogen::progress::none())
            .unwrap_or_else(|e| panic!("{name}: {e}"));
        for d in &p.decisions {
            println!("{name}: {} {}: {}", d.effect.name(), if d.kept { "kept" } else { "dropped" }, d.reason);
        }
        // What `plan --out` writes must load again as the same variant.
        let text = p.planned.variant.to_ron();
        match ssaogen::variant::Variant::from_ron(&text, std::path::Path::new("planned.ron")) {
            Ok(v) if v == p.planned.variant => {}
            Ok(v) => failures.push(format!("{name}: planned variant reloads as {v:?}")),
            Err(e) => failures.push(format!("{name}: planned variant does not load again: {e}\n{text}")),
        }
        for (list, want_kept) in [(&case.kept, true), (&case.dropped, false)] {
            for e in list {
                let effect = effect_named(e);
                if effect.present(&p.planned.variant) != want_kept {
                    failures.push(format!("{name}: expected {e} {}", if want_kept { "kept" } else { "dropped" }));
                }
            }
        }

        let v = plan::verify(&ctx.composer, &gpus, &scene, &g, &p, 1, &ssaogen::progress::none())
            .unwrap_or_else(|e| panic!("{name}: {e}"));
        let measured_drop = p.decisions.iter().any(|d| !d.kept && d.change.is_some());
        if measured_drop && v.worst() > plan::MAX_CHANGE {
            failures.push(format!("{name}: planned differs from requested by {:?} > 1/255", v.max_difference));
        }

        // Minimal in every language: what each language's files bind matches the planned
        // reflection, which holds only what the kept effects read.
        let scratch = render::scratch_dir("plan-test").unwrap();
        let planned = Emitted::write(&ctx.composer, &p.planned, scratch.path()).unwrap();
        let layout = &planned.layout;
        let reads = |binding: &str, entry: &str| {
            layout.bindings.iter().any(|b| b.name == binding && b.used_by.iter().any(|u| u == entry))
        };
        let has_entry = |entry: &str| layout.entry_points.iter().any(|e| e.name == entry);
        let v2 = &p.planned.variant;
        if !Effect::Bleed.present(v2) && !Effect::Luminance.present(v2) && reads("color_tex", "ao") {
            failures.push(format!("{name}: ao pass still binds the color texture"));
        }
        if !Effect::Blur.present(v2) && (has_entry("blur") || has_entry("blur_rows")) {
            failures.push(format!("{name}: a blur entry point left in"));
        }
        if !Effect::Ao.present(v2) && (has_entry("ao") || layout.bindings.len() != 1) {
            failures.push(format!(
                "{name}: without AO the module should bind only the color: {:?}",
                layout.bindings.iter().map(|b| &b.name).collect::<Vec<_>>()
            ));
        }
        let fields: Vec<&str> =
            layout.uniform_block.iter().flat_map(|b| b.fields.iter().map(|f| f.name.as_str())).collect();
        for knob in requested.variant.knobs() {
            let name_k = knob.info().name;
            if !p.planned.variant.knobs().contains(&knob) && fields.contains(&name_k) {
                failures.push(format!("{name}: uniform `{name_k}` of a dropped effect is still in the block"));
            }
        }
        for language in Language::ALL {
            let per_entry = ssaogen::inspect::bindings(language, &planned.dir, layout).unwrap();
            let entries: Vec<&String> = per_entry.keys().collect();
            let want: Vec<&String> = {
                let mut w: Vec<&String> = layout.entry_points.iter().map(|e| &e.name).collect();
                w.sort();
                w
            };
            if entries != want {
                failures.push(format!("{name}: {} has entry points {entries:?}, reflection {want:?}", language.name()));
            }
            for (entry, found) in &per_entry {
                let expected = layout.bindings.iter().filter(|b| b.used_by.contains(entry)).count();
                if found.bindings.len() != expected {
                    failures.push(format!(
                        "{name}: {} {entry} binds {} resources, reflection says {expected}",
                        language.name(),
                        found.bindings.len()
                    ));
                }
                let reads_uniforms = layout
                    .bindings
                    .iter()
                    .any(|b| b.kind == ssaogen::reflection::BindingKind::UniformBuffer && b.used_by.contains(entry));
                if reads_uniforms && found.uniform_members != fields.len() {
                    failures.push(format!(
                        "{name}: {} {entry} uniform block has {} members, reflection {}",
                        language.name(),
                        found.uniform_members,
                        fields.len()
                    ));
                }
            }
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
