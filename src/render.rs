//! Rendering a variant on a scene: the exact CPU G-buffer in, every requested language run on
//! its driver, the results compared with each other and written as PNG and OpenEXR.

use std::cell::OnceCell;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use crate::compose::Composer;
use crate::emit;
use crate::error::{Error, Result};
use crate::gpu::{self, Api, Gpu, Inputs, Language, Rendered, Reflection};
use crate::image_io;
use crate::metrics::{self, Diff};
use crate::scene::{GBuffer, Scene};
use crate::variant::Named;

/// One device per API, created on first use, on the adapter asked for by name.
pub struct Gpus {
    vulkan: OnceCell<Result<Gpu, String>>,
    gl: OnceCell<Result<Gpu, String>>,
    adapter: Option<String>,
}

impl Default for Gpus {
    /// The adapter `SSAOGEN_ADAPTER` names, else the system's default.
    fn default() -> Self {
        Gpus::named(std::env::var(gpu::ADAPTER_VAR).ok())
    }
}

impl Gpus {
    /// Devices on the adapter whose name contains `adapter`, or the default adapter.
    pub fn named(adapter: Option<String>) -> Self {
        Gpus { vulkan: OnceCell::new(), gl: OnceCell::new(), adapter }
    }

    /// Mesa's software drivers, lavapipe and llvmpipe, by name: what the test suite runs on,
    /// whatever GPU the machine has.
    pub fn software() -> Self {
        Gpus::named(Some(gpu::SOFTWARE_ADAPTER.to_owned()))
    }

    pub fn get(&self, api: Api) -> Result<&Gpu> {
        let cell = match api {
            Api::Vulkan => &self.vulkan,
            Api::Gl => &self.gl,
        };
        cell.get_or_init(|| Gpu::new(api, self.adapter.as_deref()).map_err(|e| e.to_string()))
            .as_ref()
            .map_err(|e| Error::Gpu(e.clone()))
    }
}

/// A variant's emitted files in a folder of their own.
pub struct Emitted {
    pub name: String,
    pub dir: PathBuf,
    pub layout: Reflection,
}

impl Emitted {
    /// Files already on disk, e.g. generated/<variant>/.
    pub fn from_dir(dir: &Path) -> Result<Emitted> {
        let layout = Reflection::load(dir)?;
        Ok(Emitted { name: layout.variant.clone(), dir: dir.to_owned(), layout })
    }

    /// Composes and emits a variant into `root/<name>/`.
    pub fn write(composer: &Composer, named: &Named, root: &Path) -> Result<Emitted> {
        let composed = composer.compose(named)?;
        let files = emit::emit(&composed)?;
        let dir = root.join(&named.name);
        emit::write_dir(&dir, &files)?;
        Emitted::from_dir(&dir)
    }
}

/// A fresh scratch folder of its own under the system temp dir, removed when dropped (a name
/// that is new each time, so an existing folder is never reused or removed).
pub fn scratch_dir(what: &str) -> Result<tempfile::TempDir> {
    tempfile::Builder::new()
        .prefix(&format!("ssaogen-{what}-"))
        .tempdir()
        .map_err(|e| Error::io(std::env::temp_dir(), e))
}

/// The run inputs of a scene: its G-buffer, its projection, and its knob overrides
/// (`knobs` in the scene file), with `knobs` given here winning over both.
pub fn inputs<'a>(scene: &Scene, gbuffer: &'a GBuffer, knobs: BTreeMap<String, f32>) -> Inputs<'a> {
    let mut merged = scene.desc.knobs.clone();
    merged.extend(knobs);
    Inputs {
        width: gbuffer.width,
        height: gbuffer.height,
        depth: &gbuffer.depth,
        normal: &gbuffer.normal,
        color: &gbuffer.color,
        projection: scene.desc.camera.projection(gbuffer.width, gbuffer.height),
        knobs: merged,
    }
}

/// Runs one emitted variant in each language.
pub fn run_languages(
    gpus: &Gpus,
    emitted: &Emitted,
    inputs: &Inputs,
    languages: &[Language],
) -> Result<Vec<(Language, Rendered)>> {
    languages
        .iter()
        .map(|&language| {
            let gpu = gpus.get(language.api())?;
            let shaders = language.load(gpu, &emitted.dir, &emitted.layout)?;
            let rendered = gpu::run(gpu, &shaders, &emitted.layout, inputs).map_err(|e| {
                Error::Gpu(format!("{} in {}: {e}", emitted.name, language.name()))
            })?;
            Ok((language, rendered))
        })
        .collect()
}

/// How far each language's AO and final color are from the first language run at the same
/// precision, and how far the f32 runs of an f16 variant are from its f16 runs.
#[derive(Debug, Clone)]
pub struct Agreement {
    pub per_language: Vec<LanguageDiff>,
    /// For f16 variants whose languages split (GLSL and glslang's HLSL compute in f32): the
    /// first f32 run against the first f16 run. This is what f16 costs, not a language bug.
    pub precision_gap: Option<LanguageDiff>,
}

#[derive(Debug, Clone)]
pub struct LanguageDiff {
    pub language: Language,
    pub against: Language,
    pub ao: Diff,
    pub color: Diff,
}

impl LanguageDiff {
    fn of(language: Language, r: &Rendered, against: Language, a: &Rendered) -> LanguageDiff {
        LanguageDiff {
            language,
            against,
            ao: metrics::diff(&r.ao, &a.ao),
            color: metrics::diff_rgba(&r.final_color, &a.final_color),
        }
    }
}

impl Agreement {
    /// `layout` says which languages run f16 (reflection.json `precision`).
    pub fn of(results: &[(Language, Rendered)], layout: &gpu::Reflection) -> Option<Agreement> {
        results.first()?;
        let f16 = |l: Language| layout.runs_f16(l.name());
        let first_of = |want: bool| results.iter().find(|(l, _)| f16(*l) == want);
        let per_language = results
            .iter()
            .filter_map(|(language, r)| {
                let (against, a) = first_of(f16(*language))?;
                (against != language).then(|| LanguageDiff::of(*language, r, *against, a))
            })
            .collect();
        let precision_gap = match (first_of(true), first_of(false)) {
            (Some((l16, r16)), Some((l32, r32))) => Some(LanguageDiff::of(*l32, r32, *l16, r16)),
            _ => None,
        };
        Some(Agreement { per_language, precision_gap })
    }

    pub fn max_ao(&self) -> f32 {
        self.per_language.iter().map(|d| d.ao.max_abs).fold(0.0, f32::max)
    }

    pub fn max_color(&self) -> f32 {
        self.per_language.iter().map(|d| d.color.max_abs).fold(0.0, f32::max)
    }
}

impl std::fmt::Display for LanguageDiff {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "{} vs {}: AO max |diff| {:.3e} (mean {:.3e}), final color max |diff| {:.3e}",
            self.language.name(),
            self.against.name(),
            self.ao.max_abs,
            self.ao.mean_abs,
            self.color.max_abs
        )
    }
}

impl std::fmt::Display for Agreement {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        for d in &self.per_language {
            writeln!(f, "{d}")?;
        }
        if let Some(gap) = &self.precision_gap {
            writeln!(f, "f32 vs f16 (what f16 costs): {gap}")?;
        }
        Ok(())
    }
}

/// ao.png/.exr (occlusion after the blur), ao_raw.exr, final.png/.exr into `dir`.
pub fn write_rendered(dir: &Path, r: &Rendered) -> Result<()> {
    std::fs::create_dir_all(dir).map_err(|e| Error::io(dir, e))?;
    let (w, h) = (r.width, r.height);
    image_io::write_png_gray(&dir.join("ao.png"), w, h, &r.ao)?;
    image_io::write_exr_gray(&dir.join("ao.exr"), w, h, &r.ao)?;
    let (rw, rh) = r.ao_raw_size;
    image_io::write_exr_gray(&dir.join("ao_raw.exr"), rw, rh, &r.ao_raw)?;
    image_io::write_png_srgb(&dir.join("final.png"), w, h, &r.final_color)?;
    image_io::write_exr_rgba(&dir.join("final.exr"), w, h, &r.final_color)?;
    Ok(())
}

/// depth.png, normals.png, albedo.png and color.png of a G-buffer.
pub fn write_gbuffer_previews(dir: &Path, g: &GBuffer) -> Result<()> {
    g.write_previews(dir)
}

/// A knob's value on a scene: the scene's override, else the variant's value.
pub fn knob_on(scene: &Scene, variant: &crate::variant::Variant, id: crate::variant::KnobId) -> f32 {
    scene.desc.knobs.get(id.info().name).copied().unwrap_or_else(|| variant.knob(id))
}
