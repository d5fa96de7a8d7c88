//! What each engine profile costs in GPU time against the canonical inputs: the same preset, the
//! same scene, the G-buffer encoded as the profile stores it (scene/convention.rs).
//!
//!     cargo run --release --example profile_cost [-- --scene FILE --size WxH --rounds N]
//!
//! Every round times every variant once, in turn (round-robin, after a warm-up round), so a
//! change of load during the run falls on all of them alike. Printed per variant: the median
//! GPU time of the AO passes (every pass but the composite) over the rounds, the spread between
//! the quartiles, and the ratio to the canonical variant's median. The canonical variant runs
//! twice (`canonical` and `canonical-again`): how far its twin lands from it is the run's noise.

use std::collections::BTreeMap;
use std::path::PathBuf;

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
        let mut prepared = Vec::new();
        for (label, named, profile) in &cases {
            let emitted = Emitted::write(&ctx.composer, named, scratch.path()).unwrap_or_else(|e| panic!("{e}"));
            let inputs = profile.map(|p| p.info().inputs).unwrap_or_default();
            let far = profile.map_or(Far::Finite, |p| Far::of(p.info()));
            let encoded = convention::encode(&g, scene.camera(), &inputs, far, 1.0);
            let shaders = Language::Wgsl.load(gpu, &emitted.dir, &emitted.layout).unwrap_or_else(|e| panic!("{e}"));
            prepared.push((label.clone(), emitted, encoded, shaders));
        }
        let mut times: BTreeMap<String, Vec<u64>> = BTreeMap::new();
        for round in 0..=rounds {
            for (label, emitted, encoded, shaders) in &prepared {
                let inputs = render::convention_inputs(&scene, encoded, BTreeMap::new());
                let (_, runs) = gpu::run_repeated(gpu, shaders, &emitted.layout, &inputs, 1)
                    .unwrap_or_else(|e| panic!("{label}: {e}"));
                // The last pass writes the final color (or the visibility) and is no AO cost;
                // without timestamps, the whole run's wall time.
                let output = emitted.layout.results.output();
                let composite = emitted.layout.passes.iter().find(|p| Some(p.writes.as_str()) == output);
                let ao_ns: u64 = if runs[0].pass_ns.is_empty() {
                    runs[0].wall_ns
                } else {
                    let is_composite = |pass: &str| composite.is_some_and(|c| c.name == pass);
                    runs[0].pass_ns.iter().filter(|(pass, _)| !is_composite(pass)).map(|(_, ns)| ns).sum()
                };
                if round > 0 {
                    times.entry(label.clone()).or_default().push(ao_ns);
                }
            }
        }
        let quartiles = |label: &str| {
            let mut v = times[label].clone();
            v.sort_unstable();
            let at = |q: f64| v[((v.len() - 1) as f64 * q).round() as usize] as f64 / 1e6;
            (at(0.25), at(0.5), at(0.75))
        };
        let (_, canonical, _) = quartiles("canonical");
        println!("{preset}: AO passes, median ms [quartiles], ratio to canonical");
        for (label, ..) in &prepared {
            let (q1, median, q3) = quartiles(label);
            println!("  {label:16} {median:8.2} [{q1:.2}, {q3:.2}]  x{:.3}", median / canonical);
        }
    }
}
