//! Templates -> one WGSL source with a line map back to the template files -> one naga module,
//! validated with every flag, compacted, and validated again.

mod line_map;
pub mod tables;

pub use line_map::LineMap;
use line_map::{template_error, unlocated_parse_error, Segment};

use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex};

use naga::valid::{Capabilities, ModuleInfo, ValidationFlags, Validator};

use crate::assets::Source;
use crate::error::{Error, Result};
use crate::graph::{PassGraph, VERTEX_ENTRY};
use crate::variant::{
    Ao, AoTexel, Bleed, Blur, Depth, Encoding, Formula, Inputs, Kernel, Luminance, Method, MultiBounce, Named, Noise,
    Normals, Output, Precision, Prefilter, Variant,
};

/// The name the generated part of the source goes by in error messages.
pub const GENERATED: &str = "<generated: src/compose/tables.rs>";

/// A template file and the stage that needs it.
#[derive(Debug, Clone)]
pub struct TemplateRef {
    pub path: &'static str,
    pub needed_by: &'static str,
}

/// The template files of a variant, in the order they are concatenated. This is where each
/// structural choice becomes code.
pub fn template_files(v: &Variant) -> Vec<TemplateRef> {
    let t = |path, needed_by| TemplateRef { path, needed_by };
    let mut files = vec![t("common.wgsl", "every variant")];
    let Some(v) = &v.ao else {
        // common.wgsl builds on the input functions; compaction drops what composite_color
        // does not read.
        files.extend(input_files(&Inputs::default()));
        files.push(t("passes/fullscreen.wgsl", "every variant"));
        files.push(t("passes/composite_color.wgsl", "ao: Off"));
        return files;
    };
    files.extend(input_files(&v.inputs));
    files.push(match v.noise {
        Noise::Off => t("noise/off.wgsl", "noise: Off"),
        Noise::Rotation4x4 => t("noise/rotation4x4.wgsl", "noise: Rotation4x4"),
        Noise::HilbertR2 => t("noise/hilbert_r2.wgsl", "noise: HilbertR2"),
    });
    match v.method {
        Method::Taps { kernel, formula } => {
            files.push(match formula {
                Formula::Seed => t("formula/seed.wgsl", "formula: Seed"),
                Formula::Mendez => t("formula/mendez.wgsl", "formula: Mendez"),
                Formula::DepthCompare => t("formula/depth_compare.wgsl", "formula: DepthCompare"),
            });
            files.push(t("kernel/tap.wgsl", "ao: Taps"));
            files.push(match kernel {
                Kernel::CrytekSphere => t("kernel/crytek_sphere.wgsl", "kernel: CrytekSphere"),
                Kernel::Hemisphere { .. } => t("kernel/hemisphere.wgsl", "kernel: Hemisphere"),
                Kernel::ScreenAxes { .. } => t("kernel/screen_axes.wgsl", "kernel: ScreenAxes"),
            });
        }
        Method::Horizon { bent_normals, .. } => {
            files.push(t("formula/gtao.wgsl", "ao: Horizon"));
            files.push(match bent_normals {
                false => t("bent_normal/off.wgsl", "ao: Horizon"),
                true => t("bent_normal/horizon.wgsl", "ao: Horizon(bent_normals: true)"),
            });
            files.push(slice_surface(v.prefilter));
            files.push(t("kernel/slices.wgsl", "ao: Horizon or Bitmask"));
            files.push(t("kernel/horizon.wgsl", "ao: Horizon"));
        }
        Method::Bitmask { .. } => {
            files.push(t("formula/bitmask.wgsl", "ao: Bitmask"));
            files.push(slice_surface(v.prefilter));
            files.push(t("kernel/slices.wgsl", "ao: Horizon or Bitmask"));
            files.push(t("kernel/bitmask.wgsl", "ao: Bitmask"));
        }
    }
    files.push(match v.bleed {
        Bleed::Off => t("bleed/off.wgsl", "bleed: Off"),
        Bleed::OneBounce => t("bleed/one_bounce.wgsl", "bleed: OneBounce"),
    });
    // What the AO textures carry besides occlusion.
    let texel = v.ao_texel();
    files.push(match texel {
        AoTexel::Bleed => t("texel/bleed.wgsl", "bleed: OneBounce"),
        AoTexel::BentNormal => t("texel/bent_normal.wgsl", "ao: Horizon(bent_normals: true)"),
        AoTexel::OcclusionWithSkyFlag => t("texel/occlusion_sky_flag.wgsl", "bleed: Off with blur: Box4x4"),
        AoTexel::OcclusionWithViewZ => {
            t("texel/occlusion_view_z.wgsl", "bleed: Off at resolution: Half or Quarter, or with blur: EdgeAware3x3")
        }
        AoTexel::Occlusion => t("texel/occlusion.wgsl", "bleed: Off"),
    });
    let with_view_z = texel == AoTexel::OcclusionWithViewZ;
    // Texels without a sky flag tell a blur tap's sky by the depth.
    if texel != AoTexel::OcclusionWithSkyFlag && !with_view_z {
        files.push(t("texel/sky_by_depth.wgsl", "AO texels without a sky flag"));
    }
    if !with_view_z {
        files.push(t("texel/no_view_z.wgsl", "AO texels without their view-space z"));
    }
    if !v.resolution.is_full() {
        files.push(match with_view_z {
            true => t("texel/upsample_view_z.wgsl", "resolution: Half or Quarter without bleed or bent normals"),
            false => t("texel/upsample_reduced_normal.wgsl", "resolution: Half or Quarter with bleed or bent normals"),
        });
    }
    files.push(match v.luminance {
        Luminance::Off => t("luminance/off.wgsl", "luminance: Off"),
        Luminance::Modulate => t("luminance/modulate.wgsl", "luminance: Modulate"),
    });
    files.push(match v.multi_bounce {
        MultiBounce::Off => t("multi_bounce/off.wgsl", "multi_bounce: Off"),
        MultiBounce::Gtao => t("multi_bounce/gtao.wgsl", "multi_bounce: Gtao"),
    });
    files.push(t("passes/fullscreen.wgsl", "every variant"));
    if !v.resolution.is_full() {
        files.push(t("passes/downsample.wgsl", "resolution: Half or Quarter"));
        if v.bleed == Bleed::OneBounce {
            files.push(t("passes/downsample_color.wgsl", "resolution: Half or Quarter with bleed: OneBounce"));
        }
    }
    if v.prefilter == Prefilter::Planes {
        files.push(t("passes/prefilter_planes.wgsl", "prefilter: Planes"));
    }
    files.push(t("passes/ao.wgsl", "every variant"));
    match v.blur {
        Blur::Off => {}
        Blur::Box4x4 => {
            files.push(t("blur/image_tap.wgsl", "blur: Box4x4"));
            files.push(if v.blur_by_rows() {
                t("blur/box4x4_rows.wgsl", "blur: Box4x4 without bleed or bent normals")
            } else {
                t("blur/box4x4.wgsl", "blur: Box4x4 with bleed or bent normals")
            });
        }
        Blur::Bilateral13 => files.push(t("blur/bilateral13.wgsl", "blur: Bilateral13")),
        Blur::EdgeAware3x3 => files.push(t("blur/edge_aware3x3.wgsl", "blur: EdgeAware3x3")),
    }
    if !v.resolution.is_full() {
        files.push(t("passes/upsample.wgsl", "resolution: Half or Quarter"));
    }
    files.push(match v.output {
        Output::Composite => t("passes/composite.wgsl", "output: Composite"),
        Output::Visibility => t("passes/visibility.wgsl", "output: Visibility"),
    });
    files
}

/// Where the horizon and bitmask samples find their texel's plane: the G-buffer, or the planes
/// the prefilter pass stored.
fn slice_surface(prefilter: Prefilter) -> TemplateRef {
    match prefilter {
        Prefilter::Off => TemplateRef { path: "surface/gbuffer.wgsl", needed_by: "ao: Horizon or Bitmask" },
        Prefilter::Planes => TemplateRef { path: "surface/planes.wgsl", needed_by: "prefilter: Planes" },
    }
}

/// The templates that read the G-buffer in the variant's input conventions.
fn input_files(inputs: &Inputs) -> Vec<TemplateRef> {
    let t = |path, needed_by| TemplateRef { path, needed_by };
    let mut files = vec![match inputs.depth {
        Depth::ReversedZ => t("input/depth_reversed_z.wgsl", "inputs.depth: ReversedZ"),
        Depth::Standard => t("input/depth_standard.wgsl", "inputs.depth: Standard"),
        Depth::OpenGl => t("input/depth_open_gl.wgsl", "inputs.depth: OpenGl"),
        Depth::Linear => t("input/depth_linear.wgsl", "inputs.depth: Linear"),
    }];
    let (space, encoding) = match inputs.normals {
        Normals::Reconstructed => {
            files.push(t("input/normals_reconstructed.wgsl", "inputs.normals: Reconstructed"));
            return files;
        }
        Normals::View(e) => (t("input/normals_view.wgsl", "inputs.normals: View"), e),
        Normals::World(e) => (t("input/normals_world.wgsl", "inputs.normals: World"), e),
    };
    files.push(t("input/normals_texture.wgsl", "inputs.normals: View or World"));
    files.push(space);
    files.push(match encoding {
        Encoding::Float => t("input/normals_float.wgsl", "normal encoding Float"),
        Encoding::Unorm => t("input/normals_unorm.wgsl", "normal encoding Unorm"),
        Encoding::Octahedral => t("input/normals_octahedral.wgsl", "normal encoding Octahedral"),
    });
    files
}

/// A variant turned into one validated, compacted naga module.
#[derive(Debug, Clone)]
pub struct Composed {
    pub name: String,
    pub variant: Variant,
    pub source: String,
    pub line_map: LineMap,
    pub module: naga::Module,
    pub info: ModuleInfo,
    /// For `precision: F16`: the same variant composed in f32, for the languages that cannot
    /// carry f16 (emit::Target::carries_f16).
    pub f32_twin: Option<Box<Composed>>,
}

impl Composed {
    /// The composition a target is written from: the f32 twin where the target cannot carry f16.
    pub fn for_f16_support(&self, carries_f16: bool) -> &Composed {
        match &self.f32_twin {
            Some(twin) if !carries_f16 => twin,
            _ => self,
        }
    }
}

/// Reads templates from one source (built in, or a folder), once each, and composes variants
/// from them.
#[derive(Debug)]
pub struct Composer {
    source: Source,
    cache: Mutex<HashMap<&'static str, Arc<str>>>,
}

/// The templates folder of the checkout: the one build.rs builds into the binary
/// ([`Source::templates`]), for tests that copy and edit it.
pub fn templates_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("templates")
}

impl Composer {
    /// A composer on `source`: a folder (`PathBuf`) or [`Source::templates`].
    pub fn new(source: impl Into<Source>) -> Self {
        Composer { source: source.into(), cache: Mutex::new(HashMap::new()) }
    }

    /// A composer on the templates built into the binary.
    pub fn built_in() -> Self {
        Composer::new(Source::templates())
    }

    /// Where the templates come from.
    pub fn templates(&self) -> &Source {
        &self.source
    }

    fn template(&self, t: &TemplateRef) -> Result<Arc<str>> {
        if let Some(text) = self.cache.lock().expect("template cache poisoned").get(t.path) {
            return Ok(text.clone());
        }
        let text: Arc<str> = match self.source.read_text(t.path, "template") {
            Ok(text) => text.into(),
            Err(e) if e.not_found => {
                // A missing folder is not a missing template.
                self.source.check("templates folder")?;
                return Err(Error::MissingTemplate {
                    path: self.source.path(t.path),
                    needed_by: t.needed_by.to_owned(),
                });
            }
            Err(e) => return Err(e.into()),
        };
        self.cache.lock().expect("template cache poisoned").insert(t.path, text.clone());
        Ok(text)
    }

    /// The composed WGSL of a variant and its line map, before naga sees it.
    pub fn source(&self, variant: &Variant) -> Result<(String, LineMap)> {
        let mut source = String::new();
        let mut map = LineMap::default();
        let mut push = |file: String, text: &str, written: &str| {
            let first_line = source.lines().count() as u32 + 1;
            source.push_str(text);
            if !text.ends_with('\n') {
                source.push('\n');
            }
            let lines = source.lines().count() as u32 + 1 - first_line;
            map.segments.push(Segment { file, first_line, lines });
            map.written.extend(written.lines().map(str::to_owned));
        };
        let generated = tables::generated_wgsl(variant);
        push(GENERATED.to_owned(), &generated, &generated);
        for t in template_files(variant) {
            let text = self.template(&t)?;
            let lowered = lower_precision(&text, variant.precision());
            push(self.source.path(t.path).display().to_string(), &lowered, &text);
        }
        Ok((source, map))
    }

    /// Composes, validates, compacts and validates again (and composes the f32 twin of an f16
    /// variant).
    pub fn compose(&self, named: &Named) -> Result<Composed> {
        let mut composed = self.compose_one(named)?;
        if let Some(ao) = named.variant.ao.filter(|ao| ao.precision == Precision::F16) {
            let twin = Named {
                name: named.name.clone(),
                variant: Variant { ao: Some(Ao { precision: Precision::F32, ..ao }), ..named.variant.clone() },
            };
            composed.f32_twin = Some(Box::new(self.compose_one(&twin)?));
        }
        Ok(composed)
    }

    fn compose_one(&self, named: &Named) -> Result<Composed> {
        // A file refuses these at the field; a variant built in code gets the same words.
        if let Some(conflict) = named.variant.ao.and_then(|ao| ao.conflict()) {
            return Err(Error::Variant { path: named.name.clone().into(), message: conflict.message.to_owned() });
        }
        let (source, line_map) = self.source(&named.variant)?;
        let mut module = naga::front::wgsl::parse_str(&source).map_err(|e| {
            let labels: Vec<(naga::Span, String)> = e.labels().map(|(span, label)| (span, label.to_owned())).collect();
            match e.location(&source) {
                Some(location) => {
                    let mut error = template_error(&source, &line_map, Some(location), e.message(), &labels);
                    if let Error::Template { detail, .. } = &mut error {
                        e.notes().for_each(|note| detail.push_str(&format!("  note: {note}\n")));
                    }
                    error
                }
                // Without a position the note is all there is (the parser's own reason).
                None => {
                    let notes: Vec<&str> = e.notes().collect();
                    let message = format!("{} ({})", e.message(), notes.join("; "));
                    unlocated_parse_error(&source, &line_map, &message)
                }
            }
        })?;
        check_entry_points(&module, &named.variant, &source, &line_map)?;
        let precision = named.variant.precision();
        let info = validate(&module, precision, &source, &line_map)?;
        drop(info);
        naga::compact::compact(&mut module, naga::compact::KeepUnused::No);
        renumber_bindings(&mut module);
        let info = validate(&module, precision, &source, &line_map)?;
        Ok(Composed {
            name: named.name.clone(),
            variant: named.variant.clone(),
            source,
            line_map,
            module,
            info,
            f32_twin: None,
        })
    }
}

/// The two precision conversions of the templates, `aofloat(x)` (f32 -> AO float) and
/// `ao_f32(x)` (back). In an f32 variant both are identities that naga would keep as casts in
/// every language (`f32(f32(..))` noise in the output), so they become `(x)`; in an f16 variant
/// `ao_f32` becomes `f32`. Lines do not move, so the line map still holds.
fn lower_precision(text: &str, precision: Precision) -> String {
    let (to_ao, to_f32) = match precision {
        Precision::F32 => ("(", "("),
        Precision::F16 => ("aofloat(", "f32("),
    };
    let text = replace_call(text, "aofloat(", to_ao);
    replace_call(&text, "ao_f32(", to_f32)
}

/// Replaces `name(` where `name` starts a word.
fn replace_call(text: &str, call: &str, with: &str) -> String {
    let mut out = String::with_capacity(text.len());
    let mut rest = text;
    while let Some(at) = rest.find(call) {
        let word_start = !rest[..at].ends_with(|c: char| c.is_alphanumeric() || c == '_');
        out.push_str(&rest[..at]);
        out.push_str(if word_start { with } else { call });
        rest = &rest[at + call.len()..];
    }
    out.push_str(rest);
    out
}

/// Numbers the bindings that survive compaction 0, 1, 2, .. in template order, so a variant
/// without (say) the color texture has no hole. Engines read the numbers from reflection.json;
/// wgpu's Vulkan back end needs them dense for passthrough SPIR-V (see gpu::pass_bindings).
fn renumber_bindings(module: &mut naga::Module) {
    let mut bound: Vec<(u32, u32, naga::Handle<naga::GlobalVariable>)> =
        module.global_variables.iter().filter_map(|(h, g)| g.binding.map(|b| (b.group, b.binding, h))).collect();
    bound.sort();
    let mut next = std::collections::BTreeMap::<u32, u32>::new();
    for (group, _, handle) in bound {
        let n = next.entry(group).or_insert(0);
        module.global_variables[handle].binding = Some(naga::ResourceBinding { group, binding: *n });
        *n += 1;
    }
}

/// The one validator configuration: every check on, and no optional capability but f16 for
/// `precision: F16`.
pub fn validator(precision: Precision) -> Validator {
    let capabilities = match precision {
        Precision::F32 => Capabilities::empty(),
        Precision::F16 => Capabilities::SHADER_FLOAT16,
    };
    Validator::new(ValidationFlags::all(), capabilities)
}

fn validate(module: &naga::Module, precision: Precision, source: &str, map: &LineMap) -> Result<ModuleInfo> {
    validator(precision).validate(module).map_err(|e| {
        let mut message = e.as_inner().to_string();
        let mut cause = std::error::Error::source(e.as_inner());
        while let Some(c) = cause {
            message.push_str(": ");
            message.push_str(&c.to_string());
            cause = c.source();
        }
        let labels: Vec<(naga::Span, String)> = e.spans().cloned().collect();
        // naga lists spans outermost first (the function, then the expression): the last
        // defined one is the line to blame.
        let innermost = labels.iter().rev().find(|(span, _)| span.is_defined());
        let location = innermost.map(|(span, _)| span.location(source)).or_else(|| e.location(source));
        template_error(source, map, location, &message, &labels)
    })
}

/// Every pass's entry points exist with their stages; an entry point no pass runs (a renamed
/// one, say) is refused too, so reflection.json never names a function that is not there.
fn check_entry_points(module: &naga::Module, v: &Variant, source: &str, map: &LineMap) -> Result<()> {
    let graph = PassGraph::of(v);
    let mut wanted: Vec<(&str, naga::ShaderStage)> = vec![(VERTEX_ENTRY, naga::ShaderStage::Vertex)];
    wanted.extend(graph.passes.iter().map(|p| (p.fragment, naga::ShaderStage::Fragment)));
    let stage_name = |s: naga::ShaderStage| format!("{s:?}").to_lowercase();
    let missing: Vec<String> = wanted
        .iter()
        .filter(|(name, stage)| !module.entry_points.iter().any(|ep| ep.name == *name && ep.stage == *stage))
        .map(|(name, stage)| format!("`{name}` ({})", stage_name(*stage)))
        .collect();
    let extra = module.entry_points.iter().find(|ep| !wanted.iter().any(|(name, _)| ep.name == *name));
    if missing.is_empty() && extra.is_none() {
        return Ok(());
    }
    let need =
        if missing.is_empty() { String::new() } else { format!("this variant's passes need {}", missing.join(", ")) };
    match extra {
        Some(ep) => {
            let message = format!(
                "entry point `{}` is not a pass of this variant{}",
                ep.name,
                if need.is_empty() { String::new() } else { format!("; {need}") }
            );
            // naga keeps no span for the `fn` line: its first statement is the nearest.
            let location = ep
                .function
                .body
                .span_iter()
                .map(|(_, span)| *span)
                .find(|s| s.is_defined())
                .map(|s| s.location(source));
            Err(template_error(source, map, location, &message, &[]))
        }
        None => {
            let files: Vec<&str> = map
                .segments
                .iter()
                .map(|s| s.file.as_str())
                .filter(|f| f.contains("passes/") || f.contains("blur/"))
                .collect();
            Err(Error::Template {
                location: files.first().map_or("<composed>".to_owned(), |f| f.to_string()),
                message: format!("{need} (defined by the pass templates: {})", files.join(", ")),
                detail: String::new(),
            })
        }
    }
}
