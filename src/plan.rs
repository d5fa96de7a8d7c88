//! Planning: from a requested variant, keep only the effects a scene calls for. A scene may
//! state its effects; otherwise each effect is measured on the scene's own G-buffer: the
//! planner renders the variant with and without the effect (WGSL on lavapipe) and drops it only
//! when the final color moves by at most 1/255 anywhere. The G-buffer statistics printed with
//! each decision say why the effect does or does not matter here.

use std::path::Path;

use indicatif::ProgressBar;
use serde::Serialize;

use crate::compose::Composer;
use crate::error::Result;
use crate::gpu::{Language, Rendered};
use crate::graph::AO_PASS;
use crate::reference;
use crate::render::{self, Emitted, Gpus};
use crate::scene::{GBuffer, Scene};
use crate::variant::{self, Ao, Bleed, Blur, Count, KnobId, Luminance, Method, Named, Params, Variant};

/// The largest final-color change a dropped effect may cause: one 8-bit display step.
pub const MAX_CHANGE: f32 = 1.0 / 255.0;

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Effect {
    Ao,
    Blur,
    Bleed,
    Luminance,
}

impl Effect {
    /// Order of consideration: the cheap add-ons first, AO (which takes the rest with it) last.
    pub const ALL: [Effect; 4] = [Effect::Bleed, Effect::Luminance, Effect::Blur, Effect::Ao];

    pub fn name(self) -> &'static str {
        match self {
            Effect::Ao => "ao",
            Effect::Blur => "blur",
            Effect::Bleed => "bleed",
            Effect::Luminance => "luminance",
        }
    }

    pub fn present(self, v: &Variant) -> bool {
        match self {
            Effect::Ao => v.ao.is_some(),
            Effect::Blur => v.ao.is_some_and(|ao| ao.blur != Blur::Off),
            Effect::Bleed => v.ao.is_some_and(|ao| ao.bleed != Bleed::Off),
            Effect::Luminance => v.ao.is_some_and(|ao| ao.luminance != Luminance::Off),
        }
    }

    /// The variant without this effect (without AO, nothing else remains).
    pub fn drop_from(self, v: &Variant) -> Variant {
        let mut out = v.clone();
        match (self, &mut out.ao) {
            (Effect::Ao, ao) => *ao = None,
            (_, None) => {}
            (Effect::Blur, Some(ao)) => ao.blur = Blur::Off,
            (Effect::Bleed, Some(ao)) => ao.bleed = Bleed::Off,
            (Effect::Luminance, Some(ao)) => ao.luminance = Luminance::Off,
        }
        keep_used_knobs(out)
    }

    /// The variant with this effect, using the default choice when the variant lacks it. A
    /// variant without AO gets the horizon method at its default counts (the method of the
    /// GTAO presets) and no other stage.
    pub fn add_to(self, v: &Variant) -> Variant {
        let mut out = v.clone();
        match (self, &mut out.ao) {
            (Effect::Ao, None) => {
                out.ao = Some(Ao::plain(Method::Horizon {
                    slices: Count::default(),
                    steps: Count::default(),
                    bent_normals: false,
                }))
            }
            (Effect::Blur, Some(ao)) if ao.blur == Blur::Off => ao.blur = Blur::Bilateral13,
            (Effect::Bleed, Some(ao)) if ao.bleed == Bleed::Off => ao.bleed = Bleed::OneBounce,
            (Effect::Luminance, Some(ao)) if ao.luminance == Luminance::Off => ao.luminance = Luminance::Modulate,
            _ => {}
        }
        out
    }
}

/// Clears knob values that no remaining stage reads (a variant file may not set those).
fn keep_used_knobs(mut v: Variant) -> Variant {
    let used = v.knobs();
    let mut params = Params::default();
    for (id, value) in v.params.set_values() {
        if let (Some(value), true) = (value, used.contains(&id)) {
            params.set(id, value);
        }
    }
    v.params = params;
    v
}

#[derive(Debug, Clone, Serialize)]
pub struct Decision {
    pub effect: Effect,
    pub kept: bool,
    pub reason: String,
    /// Largest final-color change from dropping the effect, where it was measured.
    pub change: Option<f32>,
}

#[derive(Debug, Clone)]
pub struct Plan {
    pub requested: Named,
    pub planned: Named,
    pub decisions: Vec<Decision>,
}

/// What the G-buffer says about each effect, for the reasons printed beside each decision.
struct SceneStats {
    max_chroma: f32,
    max_luminance: f32,
    geometry_pixels: usize,
}

impl SceneStats {
    fn measure(g: &GBuffer) -> SceneStats {
        let mut s = SceneStats { max_chroma: 0.0, max_luminance: 0.0, geometry_pixels: 0 };
        for i in 0..g.depth.len() {
            if g.is_sky(i) {
                continue;
            }
            s.geometry_pixels += 1;
            let a = g.albedo[i];
            let chroma = a[0].max(a[1]).max(a[2]) - a[0].min(a[1]).min(a[2]);
            s.max_chroma = s.max_chroma.max(chroma);
            let c = g.color[i];
            s.max_luminance = s.max_luminance.max(0.299 * c[0] + 0.587 * c[1] + 0.114 * c[2]);
        }
        s
    }
}

fn max_change(a: &Rendered, b: &Rendered) -> (f32, usize) {
    let mut worst = (0.0f32, 0usize);
    for (i, (x, y)) in a.final_color.iter().zip(&b.final_color).enumerate() {
        let d =
            (0..3).map(|c| (x[c] - y[c]).abs()).fold(0.0f32, |m, v| if v.is_nan() { f32::INFINITY } else { m.max(v) });
        if d > worst.0 {
            worst = (d, i);
        }
    }
    worst
}

/// Renders a variant in WGSL on the scene.
fn render_wgsl(
    composer: &Composer,
    gpus: &Gpus,
    scene: &Scene,
    g: &GBuffer,
    named: &Named,
    scratch: &Path,
) -> Result<Rendered> {
    let emitted = Emitted::write(composer, named, scratch)?;
    let encoded = render::encode_for(scene, g, &named.variant);
    let inputs = render::scene_inputs(scene, g, encoded.as_ref(), Default::default());
    let mut results = render::run_languages(gpus, &emitted, &inputs, &[Language::Wgsl])?;
    let mut rendered = results.remove(0).1;
    if render::rows_bottom_first(&named.variant) {
        render::rows_top_first(&mut rendered);
    }
    Ok(rendered)
}

/// Plans the smallest variant `scene` calls for, from `requested`. Without stated effects it
/// renders the requested variant and one candidate per effect it has (and traces a coarse
/// reference to say why AO stays), ticking `bar` once for each of those steps.
pub fn plan(
    composer: &Composer,
    gpus: &Gpus,
    scene: &Scene,
    g: &GBuffer,
    requested: &Named,
    bar: &ProgressBar,
) -> Result<Plan> {
    let scene_name = scene.path.file_stem().map(|s| s.to_string_lossy()).unwrap_or_default();
    let planned_name = variant::derived_name(&format!("{}-for-{scene_name}", requested.name));
    let mut decisions = Vec::new();
    let mut current = requested.variant.clone();

    if let Some(stated) = scene.desc.effects {
        for effect in Effect::ALL {
            let wanted = match effect {
                Effect::Ao => stated.ao,
                Effect::Blur => stated.blur,
                Effect::Bleed => stated.bleed,
                Effect::Luminance => stated.luminance,
            };
            if !wanted && effect.present(&current) {
                current = effect.drop_from(&current);
            }
        }
        for effect in [Effect::Ao, Effect::Blur, Effect::Bleed, Effect::Luminance] {
            let wanted = match effect {
                Effect::Ao => stated.ao,
                Effect::Blur => stated.blur,
                Effect::Bleed => stated.bleed,
                Effect::Luminance => stated.luminance,
            };
            if wanted && !effect.present(&current) && (effect == Effect::Ao || current.ao.is_some()) {
                current = effect.add_to(&current);
            }
            decisions.push(Decision {
                effect,
                kept: effect.present(&current),
                reason: format!("stated by the scene ({}: {wanted})", effect.name()),
                change: None,
            });
        }
        let planned = Named { name: planned_name, variant: current };
        return Ok(Plan { requested: requested.clone(), planned, decisions });
    }

    let stats = SceneStats::measure(g);
    let present = Effect::ALL.iter().filter(|e| e.present(&current)).count();
    bar.set_length((1 + present + usize::from(Effect::Ao.present(&current))) as u64);
    bar.reset();
    bar.set_message(format!("plan: {}", requested.name));
    let scratch = render::scratch_dir("plan")?;
    let full = render_wgsl(composer, gpus, scene, g, requested, scratch.path())?;
    bar.inc(1);
    let radius = render::knob_on(scene, &requested.variant, KnobId::radius);
    for effect in Effect::ALL {
        if !effect.present(&current) {
            decisions.push(Decision {
                effect,
                kept: false,
                reason: "not in the requested variant".to_owned(),
                change: None,
            });
            continue;
        }
        let why = match effect {
            Effect::Bleed => format!("albedo chroma up to {:.3} (0 = gray scene)", stats.max_chroma),
            Effect::Luminance => format!(
                "brightest pixel luminance {:.3} x amount {:.2}",
                stats.max_luminance,
                current.knob(KnobId::luminance_amount)
            ),
            Effect::Blur => format!("noise {:?} to remove", current.ao.map(|ao| ao.noise).unwrap_or_default()),
            Effect::Ao => {
                bar.set_message("plan: reference");
                let truth = reference::reference_ao(scene, g, Some(radius), 16, reference::DEFAULT_SEED);
                bar.inc(1);
                let max = truth.iter().copied().fold(0.0f32, f32::max);
                format!(
                    "ray-traced occlusion within radius {radius}: max {max:.3} over {} geometry pixels",
                    stats.geometry_pixels
                )
            }
        };
        let candidate =
            Named { name: format!("{planned_name}-without-{}", effect.name()), variant: effect.drop_from(&current) };
        bar.set_message(format!("plan: without {}", effect.name()));
        let rendered = render_wgsl(composer, gpus, scene, g, &candidate, scratch.path())?;
        bar.inc(1);
        let (change, at) = max_change(&rendered, &full);
        let (x, y) = (at as u32 % g.width, at as u32 / g.width);
        let kept = change > MAX_CHANGE;
        let reason = if kept {
            format!("{why}; dropping it changes the final color by {change:.4} at pixel ({x}, {y}) > 1/255")
        } else {
            current = candidate.variant;
            format!("{why}; dropping it changes the final color by at most {change:.2e} <= 1/255")
        };
        decisions.push(Decision { effect, kept, reason, change: Some(change) });
    }
    decisions.sort_by_key(|d| {
        [Effect::Ao, Effect::Blur, Effect::Bleed, Effect::Luminance].iter().position(|e| *e == d.effect)
    });
    let planned = Named { name: planned_name, variant: current };
    Ok(Plan { requested: requested.clone(), planned, decisions })
}

/// Size and cost of one variant, for the before/after comparison.
#[derive(Debug, Clone, Serialize)]
pub struct Figures {
    pub name: String,
    pub entry_points: usize,
    pub bindings: usize,
    /// Bindings the AO pass reads (0 without an AO pass).
    pub ao_pass_bindings: usize,
    pub uniform_fields: usize,
    pub uniform_bytes: u32,
    /// GPU time of all passes (WGSL on lavapipe), over `runs` runs.
    pub min_ns: u64,
    pub median_ns: u64,
    pub runs: usize,
}

/// Counts read back from one language's emitted files (see `inspect`).
#[derive(Debug, Clone, Serialize)]
pub struct LanguageCounts {
    pub language: String,
    pub entry_points: usize,
    /// Bindings the ao entry point reads (0 without an AO pass).
    pub ao_pass_bindings: usize,
    /// Uniform-block members any entry point reads.
    pub uniform_members: usize,
}

fn counts(language: Language, emitted: &Emitted) -> Result<LanguageCounts> {
    let per_entry = crate::inspect::bindings(language, &emitted.dir, &emitted.layout)?;
    Ok(LanguageCounts {
        language: language.name().to_owned(),
        entry_points: per_entry.len(),
        ao_pass_bindings: per_entry.get(AO_PASS).map_or(0, |e| e.bindings.len()),
        uniform_members: per_entry.values().map(|e| e.uniform_members).max().unwrap_or(0),
    })
}

#[derive(Debug, Clone, Serialize)]
pub struct Verification {
    pub adapter: String,
    /// Per language: the largest final-color difference between the full and planned variant.
    pub max_difference: Vec<(String, f32)>,
    /// Per language, read back from the emitted files: (full, planned).
    pub counts: Vec<(LanguageCounts, LanguageCounts)>,
    pub full: Figures,
    pub planned: Figures,
}

impl Verification {
    pub fn worst(&self) -> f32 {
        self.max_difference.iter().map(|(_, d)| *d).fold(0.0, f32::max)
    }
}

fn figures(
    gpus: &Gpus,
    emitted: &Emitted,
    inputs: &crate::gpu::Inputs,
    runs: usize,
    bar: &ProgressBar,
) -> Result<Figures> {
    let layout = &emitted.layout;
    let gpu = gpus.get(Language::Wgsl.api())?;
    let shaders = Language::Wgsl.load(gpu, &emitted.dir, layout)?;
    bar.set_message(format!("verify: time {}", emitted.name));
    let mut totals = Vec::with_capacity(runs);
    for _ in 0..runs {
        let r = crate::gpu::run(gpu, &shaders, layout, inputs)?;
        totals.push(r.pass_ns.iter().map(|(_, ns)| ns).sum::<u64>());
        bar.inc(1);
    }
    totals.sort();
    let block = layout.uniform_block.as_ref();
    Ok(Figures {
        name: emitted.name.clone(),
        entry_points: layout.entry_points.len(),
        bindings: layout.bindings.len(),
        ao_pass_bindings: layout.bindings.iter().filter(|b| b.used_by.iter().any(|u| u == AO_PASS)).count(),
        uniform_fields: block.map_or(0, |b| b.fields.len()),
        uniform_bytes: block.map_or(0, |b| b.size),
        min_ns: totals.first().copied().unwrap_or(0),
        median_ns: totals.get(totals.len() / 2).copied().unwrap_or(0),
        runs,
    })
}

/// Renders the requested and the planned variant in all five languages and compares them,
/// ticking `bar` per step of each render (see [`render::run_languages_with_progress`]), per
/// language whose files are read back, and per timed run.
pub fn verify(
    composer: &Composer,
    gpus: &Gpus,
    scene: &Scene,
    g: &GBuffer,
    plan: &Plan,
    runs: usize,
    bar: &ProgressBar,
) -> Result<Verification> {
    let scratch = render::scratch_dir("plan-verify")?;
    let full = Emitted::write(composer, &plan.requested, scratch.path())?;
    let planned = Emitted::write(composer, &plan.planned, scratch.path())?;
    let languages = Language::ALL;
    let steps = render::language_steps(&full, &languages) + render::language_steps(&planned, &languages);
    bar.set_length((steps + languages.len() + 2 * runs) as u64);
    bar.reset();
    // The planner keeps the inputs: both variants read the same encoding.
    let encoded = render::encode_for(scene, g, &plan.requested.variant);
    let inputs = render::scene_inputs(scene, g, encoded.as_ref(), Default::default());
    let a = render::run_languages_with_progress(gpus, &full, &inputs, &languages, bar)?;
    let b = render::run_languages_with_progress(gpus, &planned, &inputs, &languages, bar)?;
    let max_difference =
        a.iter().zip(&b).map(|((language, x), (_, y))| (language.name().to_owned(), max_change(x, y).0)).collect();
    bar.set_message("verify: read back");
    let counts = languages
        .iter()
        .map(|&l| {
            let both = (counts(l, &full)?, counts(l, &planned)?);
            bar.inc(1);
            Ok(both)
        })
        .collect::<Result<Vec<_>>>()?;
    let verification = Verification {
        adapter: a[0].1.adapter.clone(),
        max_difference,
        counts,
        full: figures(gpus, &full, &inputs, runs, bar)?,
        planned: figures(gpus, &planned, &inputs, runs, bar)?,
    };
    Ok(verification)
}
