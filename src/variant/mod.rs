//! A variant is data: a RON file naming one choice per stage plus the knob values.
//! Structural choices (method, noise, blur, bleed, luminance, resolution, precision, prefilter) become code;
//! knobs become fields of one uniform block. The types admit only choices that go together: a
//! variant with no AO has no stages, and a per-tap kernel always comes with a per-tap formula
//! while the horizon and bitmask methods have their own integrals. `file.rs` holds the RON form.

mod file;
pub mod inputs;
pub mod knobs;
pub mod matrix;
mod names;
pub mod profiles;

use std::path::Path;

use serde::{Deserialize, Deserializer, Serialize};

pub use inputs::{Depth, Encoding, Inputs, NdcY, Normals, Origin};
pub use knobs::{KnobId, KnobInfo, Params, KNOBS};
pub use names::*;
pub use profiles::{Profile, ProfileInfo, PROFILES};

use crate::error::Result;

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(into = "file::VariantFile", try_from = "file::VariantFile")]
pub struct Variant {
    /// None (`ao: Off` in a file): no AO at all, the composite pass passes the color through
    /// (the planner's choice for scenes with nothing to occlude).
    pub ao: Option<Ao>,
    pub params: Params,
}

/// The AO pass and the stages around it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct Ao {
    /// How the engine's depth and normals are stored (`inputs` in a file, or the profile's).
    pub inputs: Inputs,
    /// The engine profile the inputs come from (`profile` in a file), if any.
    pub profile: Option<Profile>,
    pub method: Method,
    pub noise: Noise,
    pub blur: Blur,
    pub bleed: Bleed,
    pub luminance: Luminance,
    /// Full: AO at the G-buffer's resolution. Half (Quarter): AO at half (a quarter of the)
    /// width and height from a depth-aware downsample, brought back by a depth-aware upsample
    /// pass.
    pub resolution: Resolution,
    /// Precision of the AO math (positions and sample deltas always stay f32).
    pub precision: Precision,
    /// What the last pass writes: the composited color, or the AO alone for an engine to apply.
    pub output: Output,
    /// The GTAO paper's multi-bounce fit, which brightens the visibility by the albedo (an input
    /// texture then).
    pub multi_bounce: MultiBounce,
    /// Whether a pass before the AO pass stores each texel's plane, so that the horizon and
    /// bitmask samples read one texel instead of the depth and normal.
    pub prefilter: Prefilter,
}

/// How the AO pass estimates occlusion.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub enum Method {
    /// A kernel of sample points, each judged by a per-tap formula (kernel/tap.wgsl).
    Taps { kernel: Kernel, formula: Formula },
    /// Horizon-based (GTAO, Jimenez et al. 2016, as XeGTAO formulates it): `slices` screen-space
    /// directions through the pixel, `steps` depth samples on each side of each, the highest
    /// horizon per side integrated in closed form (the cosine-weighted visibility integral over
    /// the two horizon angles, weighted by the projected normal length).
    Horizon {
        #[serde(default)]
        slices: HorizonCount,
        #[serde(default)]
        steps: HorizonCount,
        /// Also the bent normal (the mean unoccluded direction, XeGTAO's closed form per slice),
        /// carried with the occlusion through the blur and upsample.
        #[serde(default)]
        bent_normals: bool,
    },
    /// Visibility bitmask (Therrien, Levesque and Gilet 2023, "Screen Space Indirect Lighting
    /// with Visibility Bitmask", arXiv:2301.11376): the horizon method's slices and samples, but
    /// each sample is a slab from its surface point to `thickness` behind it, and each slice keeps
    /// the union of its slabs' angular ranges in 32 sectors instead of one horizon per side, so
    /// that light passes behind thin objects (templates/kernel/bitmask.wgsl). No bent normal: the
    /// field does not exist for this method.
    Bitmask {
        #[serde(default)]
        slices: BitmaskCount,
        #[serde(default)]
        steps: BitmaskCount,
    },
}

/// The counts of the structural choices, with their ranges and defaults.
pub type HemisphereSamples = Count<1, 64, 16>;
pub type AxisSteps = Count<1, 8, 4>;
pub type HorizonCount = Count<1, 16, 2>;
pub type BitmaskCount = Count<1, 16, 2>;

#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Resolution {
    #[default]
    Full,
    Half,
    Quarter,
}

impl Resolution {
    pub fn is_full(&self) -> bool {
        *self == Resolution::Full
    }
}

/// The float type of the AO math: cosines, weights, horizon angles and the sums. Sample deltas
/// and reconstructed positions stay f32 (dot(v, v) of a sample delta overflows f16 at silhouettes, as mobile ports report).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Precision {
    #[default]
    F32,
    F16,
}

impl Precision {
    pub fn is_f32(&self) -> bool {
        *self == Precision::F32
    }
}

/// Where a per-tap method takes its samples.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub enum Kernel {
    /// Crytek's 8 vectors (the 2017 SSAO talk, from CryEngine's AmbientOcclusion.cfx), lengths radius * (1..=8) / 8, a full sphere.
    CrytekSphere,
    /// Normal-oriented hemisphere (the 2017 SSAO talk; John Chapman, "SSAO Tutorial", 2013), `samples` points with Chapman's
    /// lerp(0.1, 1, (i / samples)^2) length scaling.
    Hemisphere {
        #[serde(default)]
        samples: HemisphereSamples,
    },
    /// Simple SSAO's screen-space axes (the 2017 SSAO talk; Mendez, "A Simple and Practical Approach to SSAO", gamedev.net r2753): one of 9 axes per pixel (3x3 pattern), each
    /// expanded to 4 directions, `steps` uniform taps per half-axis: 4 * steps taps.
    ScreenAxes {
        #[serde(default)]
        steps: AxisSteps,
    },
}

#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Noise {
    #[default]
    Off,
    /// A 4x4 tiled pattern of 16 rotation angles about the view axis / normal.
    Rotation4x4,
    /// XeGTAO's spatial noise: a 64x64 Hilbert curve driving the R2 sequence, spread over any
    /// 3x3 neighbourhood (for blur: EdgeAware3x3).
    HilbertR2,
}

/// How one tap's occlusion is decided (the 2017 SSAO talk; Mendez, gamedev.net r2753; LearnOpenGL, "SSAO").
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Formula {
    /// max(0, dot(N, V)) * 1 / (1 + d).
    Seed,
    /// max(0, dot(N, V) - bias) * 1 / (1 + d * distance_scale) * intensity.
    Mendez,
    /// LearnOpenGL: (sample_depth >= kernel_point.z + bias) * smoothstep(0, 1, radius / |dz|).
    DepthCompare,
}

#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Blur {
    #[default]
    Off,
    /// Mean of the 4x4 block around the pixel (the 2017 SSAO talk).
    Box4x4,
    /// 13-tap cross, weights 4, 3, 2, 1, with normal and depth thresholds (Simple SSAO, as the 2017 SSAO talk shows it).
    Bilateral13,
    /// XeGTAO's denoiser: the 3x3 neighbourhood weighted by depth edges (Intel 2021).
    EdgeAware3x3,
}

#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Bleed {
    #[default]
    Off,
    /// One bounce of the samples' lit color (Simple SSAO, as the 2017 SSAO talk shows it).
    OneBounce,
}

#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Luminance {
    #[default]
    Off,
    /// Bright pixels keep their light: lerp(1 - ao, 1, luminance * amount) (Simple SSAO, as the 2017 SSAO talk shows it).
    Modulate,
}

/// What the last pass writes.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Output {
    /// The color with the AO applied: color * light + bleed (the 2017 SSAO talk's composite).
    #[default]
    Composite,
    /// The AO alone, as engines apply it to their indirect light: r = visibility (1 - occlusion,
    /// after luminance modulation), rgb per channel with multi-bounce.
    Visibility,
}

#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum MultiBounce {
    #[default]
    Off,
    /// Jimenez et al. 2016 ("Practical Real-Time Strategies for Accurate Indirect Occlusion"),
    /// the cubic fit of multi-bounce visibility from visibility and albedo, per channel.
    Gtao,
}

#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Prefilter {
    /// Each horizon or bitmask sample reads the depth and normal and rebuilds its texel's plane.
    #[default]
    Off,
    /// A `prefilter_planes` pass stores each texel's plane (normal and offset) once, and each
    /// sample reads that one texel (XeGTAO, Intel 2021, github.com/GameTechDev/XeGTAO, prepares
    /// the AO pass's inputs in a prefilter-depths pass the same way). Horizon and bitmask only:
    /// a per-tap kernel reads no per-sample plane.
    Planes,
}

impl Prefilter {
    pub fn is_off(&self) -> bool {
        *self == Prefilter::Off
    }
}

/// A structural count, range-checked while parsing: MIN..=MAX, DEFAULT when omitted.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize)]
#[serde(transparent)]
pub struct Count<const MIN: u32, const MAX: u32, const DEFAULT: u32>(pub u32);

impl<const MIN: u32, const MAX: u32, const DEFAULT: u32> Count<MIN, MAX, DEFAULT> {
    /// `MIN..=MAX, default DEFAULT`, as `ssaogen list choices` prints it.
    pub fn range() -> String {
        format!("{MIN}..={MAX}, default {DEFAULT}")
    }
}

impl<const MIN: u32, const MAX: u32, const DEFAULT: u32> Default for Count<MIN, MAX, DEFAULT> {
    fn default() -> Self {
        Count(DEFAULT)
    }
}

impl<'de, const MIN: u32, const MAX: u32, const DEFAULT: u32> Deserialize<'de> for Count<MIN, MAX, DEFAULT> {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        let value = i64::deserialize(deserializer)?;
        if (MIN as i64..=MAX as i64).contains(&value) {
            Ok(Count(value as u32))
        } else {
            Err(serde::de::Error::custom(format!(
                "count {value} is out of range: allowed {MIN}..={MAX} (default {DEFAULT})"
            )))
        }
    }
}

impl Kernel {
    /// Taps per pixel.
    pub fn taps(&self) -> u32 {
        match *self {
            Kernel::CrytekSphere => 8,
            Kernel::Hemisphere { samples } => samples.0,
            Kernel::ScreenAxes { steps } => 4 * steps.0,
        }
    }
}

impl Method {
    /// Depth samples per pixel in the AO pass.
    pub fn taps(&self) -> u32 {
        match *self {
            Method::Taps { kernel, .. } => kernel.taps(),
            Method::Horizon { slices, steps, .. } => 2 * slices.0 * steps.0,
            Method::Bitmask { slices, steps } => 2 * slices.0 * steps.0,
        }
    }
    /// Whether the AO carries a bent normal (only the horizon method computes one).
    pub fn bent_normals(&self) -> bool {
        matches!(self, Method::Horizon { bent_normals: true, .. })
    }
    /// Whether the method orients itself by the normal (needs the normal buffer): all but
    /// Crytek's sphere, which samples the whole sphere.
    pub fn reads_normals(&self) -> bool {
        !matches!(self, Method::Taps { kernel: Kernel::CrytekSphere, .. })
    }
    /// The kernel as the reports label it: `Hemisphere(16)`, `Horizon(2x2)`.
    pub fn kernel_label(&self) -> String {
        match *self {
            Method::Taps { kernel: Kernel::CrytekSphere, .. } => "CrytekSphere".into(),
            Method::Taps { kernel: Kernel::Hemisphere { samples }, .. } => format!("Hemisphere({})", samples.0),
            Method::Taps { kernel: Kernel::ScreenAxes { steps }, .. } => format!("ScreenAxes({})", steps.0),
            Method::Horizon { slices, steps, .. } => format!("Horizon({}x{})", slices.0, steps.0),
            Method::Bitmask { slices, steps } => format!("Bitmask({}x{})", slices.0, steps.0),
        }
    }
    /// The occlusion formula as the reports label it; the horizon method's is GTAO's integral,
    /// the bitmask method's the share of occluded sectors (VBAO, as Bevy names it).
    pub fn formula_label(&self) -> &'static str {
        match self {
            Method::Taps { formula: Formula::Seed, .. } => "Seed",
            Method::Taps { formula: Formula::Mendez, .. } => "Mendez",
            Method::Taps { formula: Formula::DepthCompare, .. } => "DepthCompare",
            Method::Horizon { .. } => "Gtao",
            Method::Bitmask { .. } => "Vbao",
        }
    }
}

/// What the AO textures carry besides occlusion: one fact for the texel template
/// (compose) and the texture format (graph).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum AoTexel {
    /// Occlusion alone (R32Float).
    Occlusion,
    /// Occlusion and a geometry flag for the box blur, which then reads no depth (RG32Float).
    OcclusionWithSkyFlag,
    /// At half and quarter resolution, and with the edge-aware denoiser: occlusion and the
    /// texel's view-space z (0 for sky), so that an upsample or denoiser tap reads one texel,
    /// not the depth too (RG32Float).
    OcclusionWithViewZ,
    /// One-bounce light and occlusion (RGBA32Float).
    Bleed,
    /// The bent normal and occlusion (RGBA32Float).
    BentNormal,
}

impl Ao {
    /// The AO textures' layout (Ao::conflict keeps bleed and bent normals apart). The sky flag
    /// costs 4 bytes a texel, so only the blur that reads it (Box4x4) gets it. At half and
    /// quarter resolution, and with EdgeAware3x3 at any, occlusion alone travels with its
    /// view-space z: the upsample's four taps then load 4 texels instead of 8, the denoiser's 13
    /// no depth (the z doubles as the sky flag).
    pub fn ao_texel(&self) -> AoTexel {
        match (self.bleed, self.method.bent_normals(), self.blur) {
            (Bleed::OneBounce, _, _) => AoTexel::Bleed,
            (Bleed::Off, true, _) => AoTexel::BentNormal,
            (Bleed::Off, false, _) if !self.resolution.is_full() => AoTexel::OcclusionWithViewZ,
            (Bleed::Off, false, Blur::EdgeAware3x3) => AoTexel::OcclusionWithViewZ,
            (Bleed::Off, false, Blur::Box4x4) => AoTexel::OcclusionWithSkyFlag,
            (Bleed::Off, false, _) => AoTexel::Occlusion,
        }
    }

    /// Whether the box blur runs in two passes, rows and then columns (2.5 + 4 texel loads a
    /// pixel, and the centre's at reduced resolution, instead of 16 and the centre's): where its
    /// texel's blurred value is occlusion alone, so that a row sums into two channels
    /// (occlusion and the geometry count, two rows to an rgba texel). Bleed and bent normals
    /// keep the one-pass blur.
    pub fn blur_by_rows(&self) -> bool {
        self.blur == Blur::Box4x4
            && matches!(self.ao_texel(), AoTexel::OcclusionWithSkyFlag | AoTexel::OcclusionWithViewZ)
    }

    /// A method with every other stage off, at full resolution in f32.
    pub fn plain(method: Method) -> Ao {
        Ao {
            inputs: Inputs::default(),
            profile: None,
            method,
            noise: Noise::Off,
            blur: Blur::Off,
            bleed: Bleed::Off,
            luminance: Luminance::Off,
            resolution: Resolution::Full,
            precision: Precision::F32,
            output: Output::Composite,
            multi_bounce: MultiBounce::Off,
            prefilter: Prefilter::Off,
        }
    }

    /// Why these choices cannot go together, if they cannot: the one pair the types admit that
    /// the AO texture cannot carry (its rgb holds either the bleed or the bent normal).
    pub fn conflict(&self) -> Option<Conflict> {
        if self.method.bent_normals() && self.bleed == Bleed::OneBounce {
            return Some(Conflict {
                field: "bleed",
                message: "bent normals and `bleed: OneBounce` both need the AO texture's rgb: turn one of them off",
            });
        }
        if self.prefilter == Prefilter::Planes && matches!(self.method, Method::Taps { .. }) {
            return Some(Conflict {
                field: "prefilter",
                message: "`prefilter: Planes` serves the horizon and bitmask samples: a `Taps` method reads no \
                          per-sample plane (use `ao: Horizon(..)` or `ao: Bitmask(..)`, or remove `prefilter`)",
            });
        }
        None
    }
}

/// Two choices that cannot go together: the field a file is refused at, and why.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Conflict {
    pub field: &'static str,
    pub message: &'static str,
}

impl Variant {
    /// The knobs this variant's stages read, in table order.
    pub fn knobs(&self) -> Vec<KnobId> {
        use KnobId::*;
        let Some(ao) = &self.ao else { return Vec::new() };
        let mut used = vec![radius];
        match ao.method {
            Method::Taps { formula: Formula::Seed, .. } => {}
            Method::Taps { formula: Formula::Mendez, .. } => used.extend([bias, intensity, distance_scale]),
            Method::Taps { formula: Formula::DepthCompare, .. } => used.push(bias),
            Method::Horizon { .. } => {
                used.extend([radius_multiplier, falloff_range, sample_distribution_power, final_value_power])
            }
            // The horizon method's search radius, falloff and step positions (so both place the
            // same samples), and the slab thickness; no final power (Bevy's VBAO applies none).
            Method::Bitmask { .. } => {
                used.extend([radius_multiplier, falloff_range, sample_distribution_power, thickness])
            }
        }
        if ao.blur == Blur::Bilateral13 {
            used.extend([blur_depth_threshold, blur_normal_threshold]);
        }
        if ao.bleed == Bleed::OneBounce {
            used.extend([bleed_strength, bleed_distance_scale, bleed_falloff]);
        }
        if ao.luminance == Luminance::Modulate {
            used.push(luminance_amount);
        }
        if ao.inputs.depth == Depth::Linear {
            used.push(depth_scale);
        }
        used.sort();
        used
    }

    /// The value of a knob: what the file set, else the table default.
    pub fn knob(&self, id: KnobId) -> f32 {
        self.params.set_values().into_iter().find(|(k, _)| *k == id).and_then(|(_, v)| v).unwrap_or(id.info().default)
    }

    /// The precision of the AO math (f32 without AO).
    pub fn precision(&self) -> Precision {
        self.ao.map_or(Precision::F32, |ao| ao.precision)
    }

    /// The resolution of the AO pass (full without AO).
    pub fn resolution(&self) -> Resolution {
        self.ao.map_or(Resolution::Full, |ao| ao.resolution)
    }

    /// Parses a variant from RON text; `path` is only used in messages.
    pub fn from_ron(text: &str, path: &Path) -> Result<Variant> {
        file::parse(text, path)
    }

    pub fn load(path: &Path) -> Result<Variant> {
        // A variant file that cannot be read is bad input (exit 2), like one that cannot parse.
        let text = crate::input::read_text(path, "variant file", crate::input::MAX_TEXT_BYTES)?;
        Variant::from_ron(&text, path)
    }

    pub fn to_ron(&self) -> String {
        file::to_ron(self)
    }
}
