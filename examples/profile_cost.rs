//! What each engine profile costs in GPU time against the canonical inputs: the same preset, the
//! same scene, the G-buffer encoded as the profile stores it (scene/convention.rs).
//!
//!     cargo run --release --example profile_cost [-- --scene FILE --size WxH --rounds N]
//!
//! Every round times every variant once, in turn (round-robin, after a warm-up round), so a
//! change of load during the run falls on all of them alike; the scheduler and the statistics
//! are `ssaogen bench`'s own (`bench::interleave`, `bench::bootstrap_median`). Printed per
//! variant: the median GPU time of the AO passes (every pass but the composite) over the
//! rounds, its 95% bootstrap interval, and the ratio to the canonical variant's median. The canonical variant runs
//! twice (`canonical` and `canonical-again`): how far its twin lands from it is the run's noise.

use std::collections::BTreeMap;
use std::path::PathBuf;

use ssaogen::bench::{self, Schedule};
use ssaogen::context::Context;
use ssaogen::gpu::{self, Language};
use ssaogen::render::{self, Emitted, Gpus};
use ssaogen::scene::convention::{self, Far};
use ssaogen::scene::{parse_size, GBuffer, Scene};
use ssaogen::variant::{self, Named, Profile, PROFILES};

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let flag = |name: &str| args.iter().position(|a| a == name).and_then(|i| args.get(i + 1)).cloned();
    let scene_path = PathBuf::from(flag("--scene").unwrap_or_else(|| "scenes/cornell.ron".into()));
    let rounds: usize = flag("--rounds").map_or(15, |r| r.parse().expect("--rounds N"));
    let presets: Vec<String> = flag("--presets")
        .map_or(vec!["gtao-high".into(), "seed-simple".into()], |p| p.split(',').map(str::to_owned).collect());
    let scene = Scene::load(&scene_path).unwrap_or_else(|e| panic!("{e}"));
    let (w, h) = flag("--size").map_or(scene.size(), |s| parse_size(&s).unwrap_or_else(|e| panic!("{e}")));
    let g = GBuffer::render_at(&scene, w, h);
    let ctx = Context::new(None, None);
    let gpus = Gpus::software();
    let gpu = gpus.get(Language::Wgsl.api()).unwrap_or_else(|e| panic!("{e}"));
    let scratch = render::scratch_dir("profile-cost").unwrap();
    println!("{} at {w}x{h} on {}, {rounds} rounds (WGSL)", scene_path.display(), gpu.adapter_name);
    for preset in presets {
        let base = variant::load_preset(&ctx.presets, &preset).unwrap_or_else(|e| panic!("{e}"));
        // (label, variant, profile); the canonical one twice, as the noise control.
        let mut cases: Vec<(String, Named, Option<Profile>)> =
            vec![("canonical".into(), base.clone(), None), ("canonical-again".into(), base.clone(), None)];
        for p in PROFILES {
            let mut named = base.clone();
            named.name = format!("{}-{:?}", base.name, p.profile);
            let ao = named.variant.ao.as_mut().expect("presets have AO");
            ao.inputs = p.inputs;
            ao.profile = Some(p.profile);
            cases.push((format!("{:?}", p.profile), named, Some(p.profile)));
        }
        // Pipelines built once per case; the rounds alternate between them (bench's scheduler).
        let mut prepared = Vec::new();
        for (_, named, profile) in &cases {
            let emitted = Emitted::write(&ctx.composer, named, scratch.path()).unwrap_or_else(|e| panic!("{e}"));
            let inputs = profile.map(|p| p.info().inputs).unwrap_or_default();
            let far = profile.map_or(Far::Finite, |p| Far::of(p.info()));
            let encoded = convention::encode(&g, scene.camera(), &inputs, far, 1.0);
            let shaders = Language::Wgsl.load(gpu, &emitted.dir, &emitted.layout).unwrap_or_else(|e| panic!("{e}"));
            let inputs = render::convention_inputs(&scene, &encoded, BTreeMap::new());
            let none = indicatif::ProgressBar::hidden();
            prepared
                .push(gpu::prepare(gpu, &shaders, &emitted.layout, &inputs, &none).unwrap_or_else(|e| panic!("{e}")));
        }
        // Exactly `rounds` timed rounds, after one warm-up.
        let schedule =
            Schedule { warmup_rounds: 1, min_rounds: rounds, max_rounds: rounds, max_seconds: 0.0, target_ci: 0.0 };
        // The AO passes: every pass but the composite (without timestamps, the whole run).
        let ao = |i: usize, run: &gpu::RunTiming| bench::timing::ao_ns(run, &|p| prepared[i].layout().is_ao_work(p));
        let measured = bench::interleave(
            prepared.len(),
            &schedule,
            |i| gpu::time_prepared(gpu, &prepared[i]),
            |i, run| ao(i, run),
            |_| {},
        )
        .unwrap_or_else(|e| panic!("{e}"));
        let stat = |i: usize| {
            let ns: Vec<u64> = measured.samples[i].iter().map(|r| ao(i, r)).collect();
            bench::bootstrap_median(&ns, bench::BOOTSTRAP_RESAMPLES, bench::BOOTSTRAP_SEED)
        };
        let canonical = stat(0);
        println!("{preset}: AO passes, median ms [95% bootstrap interval], ratio to canonical");
        for (i, (label, ..)) in cases.iter().enumerate() {
            let s = stat(i);
            let overlap = if s.overlaps(&canonical) { "" } else { "  (intervals apart)" };
            let ratio = s.median_ns as f64 / canonical.median_ns.max(1) as f64;
            println!("  {label:16} {}  x{ratio:.3}{overlap}", bench::interval_ms(&s));
        }
    }
}
