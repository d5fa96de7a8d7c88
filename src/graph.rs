//! The pass graph: the passes a variant runs, in order, each with its entry points, the texture
//! it writes and the texture behind each binding it may read, and every texture with its format
//! and size class. Built from the Variant in one function, [`PassGraph::of`]; compose (which
//! entry points must exist), reflection.json (and through it the runner) and the engine ports
//! read it, and none of them decides passes or textures on its own.

use serde::{Deserialize, Serialize};

use crate::variant::{
    AoTexel, Bleed, Blur, Depth, Encoding, MultiBounce, Normals, Output, Prefilter, Resolution, Variant,
};

/// The vertex entry point every pass runs (a full-screen triangle).
pub const VERTEX_ENTRY: &str = "fullscreen";

/// A texture's size relative to the G-buffer.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum SizeClass {
    /// The G-buffer's width x height.
    Full,
    /// ceil(width / 2) x ceil(height / 2).
    Half,
    /// ceil(width / 4) x ceil(height / 4).
    Quarter,
    /// ceil(width / 2) x height: Full with a texel for every two along a row (the box blur's
    /// row sums, two pixels to a texel).
    FullHalfWidth,
    /// ceil(width / 4) x ceil(height / 2): Half's row pairs.
    HalfHalfWidth,
    /// ceil(width / 8) x ceil(height / 4): Quarter's row pairs.
    QuarterHalfWidth,
}

impl SizeClass {
    pub const ALL: [SizeClass; 6] = [
        SizeClass::Full,
        SizeClass::Half,
        SizeClass::Quarter,
        SizeClass::FullHalfWidth,
        SizeClass::HalfHalfWidth,
        SizeClass::QuarterHalfWidth,
    ];

    /// G-buffer texels per texel along x and along y; sizes round up.
    pub fn divisors(self) -> (u32, u32) {
        match self {
            SizeClass::Full => (1, 1),
            SizeClass::Half => (2, 2),
            SizeClass::Quarter => (4, 4),
            SizeClass::FullHalfWidth => (2, 1),
            SizeClass::HalfHalfWidth => (4, 2),
            SizeClass::QuarterHalfWidth => (8, 4),
        }
    }

    /// The class with one texel for every two of this one's along a row.
    pub fn half_width(self) -> SizeClass {
        match self {
            SizeClass::Full => SizeClass::FullHalfWidth,
            SizeClass::Half => SizeClass::HalfHalfWidth,
            SizeClass::Quarter => SizeClass::QuarterHalfWidth,
            halved => unreachable!("{halved:?} is halved already"),
        }
    }

    pub fn of(self, width: u32, height: u32) -> (u32, u32) {
        let (dx, dy) = self.divisors();
        (width.div_ceil(dx), height.div_ceil(dy))
    }
}

pub use crate::format::Format;

impl SizeClass {
    /// How an engine sizes a target of this class from the G-buffer's `w` and `h` (C-like).
    pub fn expression(self, w: &str, h: &str) -> String {
        let axis = |v: &str, d: u32| if d == 1 { v.to_owned() } else { format!("({v} + {}) / {d}", d - 1) };
        let (dx, dy) = self.divisors();
        format!("{}, {}", axis(w, dx), axis(h, dy))
    }

    /// The size in words, for the engine files (w x h is the G-buffer's size).
    pub fn describe(self) -> String {
        let axis = |v: &str, d: u32| if d == 1 { v.to_owned() } else { format!("ceil({v} / {d})") };
        let (dx, dy) = self.divisors();
        format!("{} x {}", axis("w", dx), axis("h", dy))
    }
}

#[derive(Debug, Clone, PartialEq)]
pub struct Texture {
    pub name: &'static str,
    /// The format ssaogen's runner creates it with: the first of `accepts`.
    pub format: Format,
    /// Every format the shaders read correctly (an input may come in any of them; a pass's
    /// target is written in its one format).
    pub accepts: Vec<Format>,
    pub resolution: SizeClass,
    pub meaning: &'static str,
}

#[derive(Debug, Clone, PartialEq)]
pub struct Pass {
    /// The pass's name, which is also its fragment entry point.
    pub name: &'static str,
    pub vertex: &'static str,
    pub fragment: &'static str,
    /// (binding, texture) for every texture binding the pass's code may read; which ones it
    /// really reads is naga's to say (emit::layout).
    pub binds: Vec<(&'static str, &'static str)>,
    pub writes: &'static str,
}

#[derive(Debug, Clone, PartialEq)]
pub struct PassGraph {
    /// Inputs first (the G-buffer), then every pass's target in pass order.
    pub textures: Vec<Texture>,
    pub passes: Vec<Pass>,
    /// The AO the composite applies, and the AO pass's own output (None without AO).
    pub ao: Option<&'static str>,
    pub ao_raw: Option<&'static str>,
    /// The composited color (`output: Composite`).
    pub final_color: Option<&'static str>,
    /// The AO alone (`output: Visibility`).
    pub visibility: Option<&'static str>,
    /// The AO texture whose rgb holds the one-bounce light (`bleed: OneBounce`).
    pub bleed: Option<&'static str>,
    /// The AO texture whose rgb holds the bent normal (`bent_normals: true`).
    pub bent_normal: Option<&'static str>,
}

/// The pass that computes AO (the one whose cost and bindings the planner and bench report).
pub const AO_PASS: &str = "ao";

/// The texture bindings of the templates: the G-buffer at the pass's resolution, the reduced
/// (half or quarter size) G-buffer for the downsample's second pass and the upsample, and the AO
/// a pass reads.
pub const BIND_DEPTH: &str = "depth_tex";
pub const BIND_NORMAL: &str = "normal_tex";
pub const BIND_COLOR: &str = "color_tex";
pub const BIND_REDUCED_DEPTH: &str = "reduced_depth_tex";
pub const BIND_REDUCED_NORMAL: &str = "reduced_normal_tex";
pub const BIND_AO: &str = "ao_tex";
pub const BIND_ALBEDO: &str = "albedo_tex";
/// The row sums of the box blur's first pass (`Ao::blur_by_rows`).
pub const BIND_AO_ROWS: &str = "ao_rows_tex";
/// The texel planes `prefilter: Planes` stores for the AO pass's samples.
pub const BIND_PLANES: &str = "planes_tex";

/// The G-buffer textures a host uploads, by the name the graph gives them.
pub const INPUT_DEPTH: &str = "depth";
pub const INPUT_NORMAL: &str = "normal";
pub const INPUT_COLOR: &str = "color";
pub const INPUT_ALBEDO: &str = "albedo";

/// The G-buffer the downsample writes at half or quarter resolution: the AO pass and the blur
/// read it through the full-size bindings, so their code does not change.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ReducedGbuffer {
    pub size: SizeClass,
    pub depth: &'static str,
    pub normal: &'static str,
    pub color: &'static str,
}

impl ReducedGbuffer {
    /// None at full resolution.
    pub fn of(resolution: Resolution) -> Option<ReducedGbuffer> {
        match resolution {
            Resolution::Full => None,
            Resolution::Half => Some(ReducedGbuffer {
                size: SizeClass::Half,
                depth: "depth_half",
                normal: "normal_half",
                color: "color_half",
            }),
            Resolution::Quarter => Some(ReducedGbuffer {
                size: SizeClass::Quarter,
                depth: "depth_quarter",
                normal: "normal_quarter",
                color: "color_quarter",
            }),
        }
    }

    /// The reduced texture a pass reads through a G-buffer binding, if there is one.
    pub fn through(&self, binding: &str) -> Option<&'static str> {
        match binding {
            BIND_DEPTH => Some(self.depth),
            BIND_NORMAL => Some(self.normal),
            BIND_COLOR => Some(self.color),
            _ => None,
        }
    }

    /// Whether a pass reading `texture` through `binding` reads a reduced G-buffer texture
    /// (of any resolution) through a full-size binding.
    pub fn read_through(binding: &str, texture: &str) -> bool {
        [Resolution::Half, Resolution::Quarter]
            .into_iter()
            .filter_map(ReducedGbuffer::of)
            .any(|r| r.through(binding) == Some(texture))
    }
}

impl PassGraph {
    pub fn of(v: &Variant) -> PassGraph {
        let tex =
            |name, format, resolution, meaning| Texture { name, format, accepts: vec![format], resolution, meaning };
        let color = tex(INPUT_COLOR, Format::Rgba32float, SizeClass::Full, "linear lit color");
        let Some(v) = &v.ao else {
            let composite = pass("composite", "final", vec![(BIND_COLOR, INPUT_COLOR)]);
            let final_ = tex("final", Format::Rgba32float, SizeClass::Full, "color, unchanged");
            return PassGraph {
                textures: vec![color, final_],
                passes: vec![composite],
                ao: None,
                ao_raw: None,
                final_color: Some("final"),
                visibility: None,
                bleed: None,
                bent_normal: None,
            };
        };
        let reduced = ReducedGbuffer::of(v.resolution);
        let bleed = v.bleed == Bleed::OneBounce;
        let (ao_format, ao_meaning) = match v.ao_texel() {
            AoTexel::Bleed => (Format::Rgba32float, "rgb = one-bounce light, a = occlusion"),
            AoTexel::BentNormal => (
                Format::Rgba32float,
                "rgb = bent normal (unit, view space: right-handed, y up, +z toward the camera; zero for sky), a = occlusion",
            ),
            AoTexel::OcclusionWithSkyFlag => (
                Format::Rg32float,
                "r = occlusion, g = 1 where the pixel has geometry and 0 for sky (the box blur's weight, so it reads no depth)",
            ),
            AoTexel::OcclusionWithViewZ => (
                Format::Rg32float,
                "r = occlusion, g = the texel's view-space z (0 for sky), for the passes after it that weigh by depth",
            ),
            AoTexel::Occlusion => (Format::R32float, "r = occlusion"),
        };
        let ao_size = reduced.map_or(SizeClass::Full, |r| r.size);
        let input = |name, accepts: Vec<Format>, meaning| Texture {
            name,
            format: accepts[0],
            accepts,
            resolution: SizeClass::Full,
            meaning,
        };
        let mut textures = vec![input(INPUT_DEPTH, depth_formats(v.inputs.depth), v.inputs.depth.meaning())];
        let mut normal_texture = normal_input(v.inputs.normals);
        // A profile's engine format goes first: the one the runner then uses.
        if let (Some((accepts, _)), Some(format)) =
            (normal_texture.as_mut(), v.profile.and_then(|p| p.info().normal_format))
        {
            accepts.retain(|f| *f != format);
            accepts.insert(0, format);
        }
        if let Some((accepts, meaning)) = normal_texture.clone() {
            textures.push(input(INPUT_NORMAL, accepts, meaning));
        }
        textures.push(color);
        let multi_bounce = v.multi_bounce == MultiBounce::Gtao;
        if multi_bounce {
            let formats = vec![Format::Rgba32float, Format::Rgba16float, Format::Rgba8unorm];
            textures.push(input(INPUT_ALBEDO, formats, "linear albedo rgb (unorm formats: not an sRGB view)"));
        }
        let mut passes = Vec::new();
        let (depth, normal, color) =
            reduced.map_or((INPUT_DEPTH, INPUT_NORMAL, INPUT_COLOR), |r| (r.depth, r.normal, r.color));
        // Reconstructed normals have no normal texture at full resolution; at half and quarter
        // resolution the downsample writes them for the upsample.
        let reads_normals = normal_texture.is_some();
        let gbuffer = || {
            let normal = (reads_normals || reduced.is_some()).then_some((BIND_NORMAL, normal));
            [(BIND_DEPTH, depth)].into_iter().chain(normal).chain([(BIND_COLOR, color)]).collect::<Vec<_>>()
        };
        let full_normal = reads_normals.then_some((BIND_NORMAL, INPUT_NORMAL));
        let full_gbuffer: Vec<(&'static str, &'static str)> =
            [(BIND_DEPTH, INPUT_DEPTH)].into_iter().chain(full_normal).chain([(BIND_COLOR, INPUT_COLOR)]).collect();
        if let Some(r) = reduced {
            textures.push(tex(
                r.depth,
                Format::Rg32float,
                r.size,
                "r = the depth of one of the 2x2 G-buffer texels at the middle of each block (the block is 2x2 at \
                 half, 4x4 at quarter resolution; checkerboard nearest/farthest), moved to the block's centre on \
                 its tangent plane; g = which of the four, 0 to 3 row by row (the later downsample passes take the \
                 same texel)",
            ));
            textures.push(tex(
                r.normal,
                Format::Rgba32float,
                r.size,
                "the normal texel of the texel the reduced depth chose; w = the reduced depth's view-space z there \
                 (0 for sky), for the upsample",
            ));
            passes.push(pass("downsample_depth", r.depth, full_gbuffer.clone()));
            let with_choice = [full_gbuffer.clone(), vec![(BIND_REDUCED_DEPTH, r.depth)]].concat();
            passes.push(pass("downsample_normal", r.normal, with_choice.clone()));
            if bleed {
                textures.push(tex(
                    r.color,
                    Format::Rgba32float,
                    r.size,
                    "the color of the texel the reduced depth chose",
                ));
                passes.push(pass("downsample_color", r.color, with_choice));
            }
        }
        let mut ao_binds = gbuffer();
        if v.prefilter == Prefilter::Planes {
            // At the AO pass's size, from the G-buffer it reads (the reduced one at half or quarter
            // resolution), so a sample's texel indexes both alike.
            textures.push(tex(
                "planes",
                Format::Rgba32float,
                ao_size,
                "each texel's plane: xyz = unit view-space normal, w = dot(normal, texel centre); all zero for sky \
                 and for unsafe texels (a view ray through the texel grazes the plane or meets it more than \
                 |centre.z| from the centre)",
            ));
            passes.push(pass("prefilter_planes", "planes", gbuffer()));
            ao_binds.push((BIND_PLANES, "planes"));
        }
        textures.push(tex("ao_raw", ao_format, ao_size, ao_meaning));
        passes.push(pass(AO_PASS, "ao_raw", ao_binds));
        let mut ao = "ao_raw";
        if v.blur != Blur::Off {
            let mut binds = [gbuffer(), vec![(BIND_AO, ao)]].concat();
            if v.blur_by_rows() {
                textures.push(tex(
                    "ao_rows",
                    Format::Rgba32float,
                    ao_size.half_width(),
                    "the box blur's first half, two AO texels to a texel (x = 2i and 2i + 1 at texel i): for each, the \
                     occlusion summed over its row's 4 texels at offsets -2..1 that have geometry and lie in the image \
                     (r, b) and how many they are (g, a), negative when the AO texel itself is sky (the column pass \
                     reads its centre's sky flag there)",
                ));
                passes.push(pass("blur_rows", "ao_rows", binds.clone()));
                binds.push((BIND_AO_ROWS, "ao_rows"));
            }
            textures.push(tex("ao_blurred", ao_format, ao_size, ao_meaning));
            passes.push(pass("blur", "ao_blurred", binds));
            ao = "ao_blurred";
        }
        if let Some(r) = reduced {
            textures.push(tex("ao_full", ao_format, SizeClass::Full, ao_meaning));
            // A texel with its view z says what the reduced normal texture's w would.
            let reduced_normal =
                (v.ao_texel() != AoTexel::OcclusionWithViewZ).then_some((BIND_REDUCED_NORMAL, r.normal));
            let binds = [full_gbuffer.clone(), reduced_normal.into_iter().collect(), vec![(BIND_AO, ao)]].concat();
            passes.push(pass("upsample", "ao_full", binds));
            ao = "ao_full";
        }
        let albedo = multi_bounce.then_some((BIND_ALBEDO, INPUT_ALBEDO));
        let binds = [full_gbuffer, vec![(BIND_AO, ao)], albedo.into_iter().collect()].concat();
        let (last, format, meaning) = match (v.output, multi_bounce) {
            (Output::Composite, _) => ("final", Format::Rgba32float, "color * light + bleed"),
            (Output::Visibility, false) => (
                "visibility",
                Format::R32float,
                "r = visibility: the light factor, 1 - occlusion (after luminance modulation)",
            ),
            (Output::Visibility, true) => (
                "visibility",
                Format::Rgba32float,
                "rgb = multi-bounce visibility per channel (after luminance modulation), a = 1 - occlusion",
            ),
        };
        textures.push(tex(last, format, SizeClass::Full, meaning));
        let pass_name = match v.output {
            Output::Composite => "composite",
            Output::Visibility => "visibility",
        };
        passes.push(pass(pass_name, last, binds));
        PassGraph {
            textures,
            passes,
            ao: Some(ao),
            ao_raw: Some("ao_raw"),
            final_color: (v.output == Output::Composite).then_some(last),
            visibility: (v.output == Output::Visibility).then_some(last),
            bleed: bleed.then_some(ao),
            bent_normal: (v.ao_texel() == AoTexel::BentNormal).then_some(ao),
        }
    }

    /// What the last pass writes: the final color or the visibility.
    pub fn output(&self) -> &'static str {
        self.passes.last().expect("every graph has a last pass").writes
    }

    pub fn texture(&self, name: &str) -> Option<&Texture> {
        self.textures.iter().find(|t| t.name == name)
    }

    /// Whether a texture is written by a pass (rather than handed in as the G-buffer).
    pub fn is_target(&self, name: &str) -> bool {
        self.passes.iter().any(|p| p.writes == name)
    }

    /// The texture behind `binding` while `pass` runs, if the pass may read it.
    pub fn bound(&self, pass: &str, binding: &str) -> Option<&'static str> {
        let pass = self.passes.iter().find(|p| p.name == pass)?;
        pass.binds.iter().find(|(b, _)| *b == binding).map(|(_, t)| *t)
    }
}

fn pass(name: &'static str, writes: &'static str, binds: Vec<(&'static str, &'static str)>) -> Pass {
    Pass { name, vertex: VERTEX_ENTRY, fragment: name, binds, writes }
}

/// The formats a depth input may have: 16-bit floats hold a linear depth well enough, not a
/// device depth (whose precision is all near one end of [0, 1]).
fn depth_formats(depth: Depth) -> Vec<Format> {
    match depth {
        Depth::Linear => vec![Format::R32float, Format::R16float],
        _ => vec![Format::R32float],
    }
}

/// The normal texture's formats and meaning, or None when normals are reconstructed.
fn normal_input(normals: Normals) -> Option<(Vec<Format>, &'static str)> {
    let encoding = match normals {
        Normals::Reconstructed => return None,
        Normals::View(e) | Normals::World(e) => e,
    };
    let formats = match encoding {
        Encoding::Float => vec![Format::Rgba32float, Format::Rgba16float, Format::Rgba8snorm],
        Encoding::Unorm => vec![Format::Rgba8unorm, Format::Rgb10a2unorm, Format::Rgba16float],
        Encoding::Octahedral => vec![Format::Rg16float, Format::Rg8unorm, Format::Rgba8unorm],
    };
    Some((formats, normals.meaning()))
}
