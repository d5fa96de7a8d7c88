//! The input conventions of a variant: how the engine's depth and normals are stored and which
//! way its pixels and NDC y run. They are structural choices like the stages: each becomes code
//! through a template in `templates/input/`, and the canonical one (reversed-Z device depth,
//! unit view-space normals as floats, top-left origin, NDC y up) is the default.

use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Inputs {
    #[serde(default)]
    pub depth: Depth,
    #[serde(default)]
    pub normals: Normals,
    #[serde(default)]
    pub origin: Origin,
    #[serde(default)]
    pub ndc_y: NdcY,
}

impl Inputs {
    pub fn is_canonical(&self) -> bool {
        *self == Inputs::default()
    }
}

/// What the depth texture holds.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Depth {
    /// Device depth with reversed Z: 1 at the near plane, 0 at the far plane (finite) or at
    /// infinity (an infinite far plane: the same code, only the projection differs). Sky = 0.
    #[default]
    ReversedZ,
    /// Device depth in [0, 1], 0 at the near plane (D3D, Vulkan, Metal, WebGPU). Sky = 1.
    Standard,
    /// OpenGL window depth in [0, 1] of an NDC z in [-1, 1]: ndc = 2 * depth - 1. Sky = 1.
    OpenGl,
    /// Linear view depth: the distance along the view axis in view units divided by the knob
    /// `depth_scale`. Sky = 0 or not finite.
    Linear,
}

/// Where the normals come from, and how they are stored.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Normals {
    /// View-space normals (the camera looks down -z).
    View(Encoding),
    /// World-space normals; the uniform block then carries the world -> view matrix `view`.
    World(Encoding),
    /// No normal texture: each pixel's normal is derived from its depth neighbours, taking on
    /// each axis the neighbour whose depth is closer to the pixel's (so silhouettes do not
    /// smear across depth cliffs).
    Reconstructed,
}

impl Default for Normals {
    fn default() -> Self {
        Normals::View(Encoding::Float)
    }
}

/// How a unit normal is stored in a texel.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Encoding {
    /// xyz as floats (rgba32float, rgba16float).
    Float,
    /// xyz as n * 0.5 + 0.5 (rgba8unorm, rgb10a2unorm, rgba16float).
    Unorm,
    /// Octahedral: xy in [-1, 1] stored as xy * 0.5 + 0.5 (rg16float, rg8unorm, rgba8unorm).
    Octahedral,
}

/// Which pixel row the texture's first row is.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Origin {
    /// Row 0 is the top of the image (WebGPU, Vulkan, D3D, Metal framebuffers).
    #[default]
    TopLeft,
    /// Row 0 is the bottom of the image (OpenGL framebuffers).
    BottomLeft,
}

/// Which way NDC y points on screen, as the projection matrix has it.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum NdcY {
    /// +y is up the screen (WebGPU, D3D, Metal, OpenGL).
    #[default]
    Up,
    /// +y is down the screen (a Vulkan projection without the y flip).
    Down,
}

impl Inputs {
    /// +1 when NDC y grows as the pixel row number falls (top-left origin with y up, or
    /// bottom-left with y down), else -1.
    pub fn ndc_y_sign(&self) -> f32 {
        match (self.origin, self.ndc_y) {
            (Origin::TopLeft, NdcY::Up) | (Origin::BottomLeft, NdcY::Down) => 1.0,
            _ => -1.0,
        }
    }
    /// +1 when the pixel rows run down the image (top-left origin), -1 when they run up it.
    pub fn rows_down(&self) -> f32 {
        match self.origin {
            Origin::TopLeft => 1.0,
            Origin::BottomLeft => -1.0,
        }
    }
    /// Whether the uniform block carries the world -> view matrix.
    pub fn needs_view_matrix(&self) -> bool {
        matches!(self.normals, Normals::World(_))
    }
}

/// What each choice means, in the words the pass graph (the texture's `meaning`) and
/// reflection.json's `conventions` use: the one place these facts are written.
impl Depth {
    /// The depth texture's meaning.
    pub fn meaning(self) -> &'static str {
        match self {
            Depth::ReversedZ => "reversed-Z device depth: 1 = near plane, 0 = far plane or infinity; sky = 0",
            Depth::Standard => "device depth in [0, 1]: 0 = near plane, 1 = far plane; sky = 1",
            Depth::OpenGl => "OpenGL window depth in [0, 1] (ndc_z = 2 * depth - 1): 0 = near plane; sky = 1",
            Depth::Linear => "linear view depth (distance along the view axis) / depth_scale; sky = 0 or not finite",
        }
    }

    /// How the host makes the depth, and how the shaders read it.
    pub fn convention(self) -> &'static str {
        match self {
            Depth::ReversedZ => {
                "reversed-Z: depth = clip.z / clip.w of a projection built with near and far swapped, 1 at the \
                 near plane, 0 at the far plane (or at infinity with an infinite far plane); read with textureLoad"
            }
            Depth::Standard => {
                "standard: depth = clip.z / clip.w in [0, 1], 0 at the near plane, 1 at the far plane; read with \
                 textureLoad"
            }
            Depth::OpenGl => {
                "OpenGL window depth: depth = ndc_z * 0.5 + 0.5 of an OpenGL projection (ndc_z in [-1, 1]), 0 at \
                 the near plane; read with textureLoad"
            }
            Depth::Linear => {
                "linear: depth = the distance along the view axis divided by the knob depth_scale; read with \
                 textureLoad"
            }
        }
    }

    /// The depth a host writes where there is no surface (the depth buffer's clear value).
    pub fn sky_value(self) -> f32 {
        match self {
            Depth::ReversedZ | Depth::Linear => 0.0,
            Depth::Standard | Depth::OpenGl => 1.0,
        }
    }

    /// What marks a sky texel.
    pub fn sky(self) -> &'static str {
        match self {
            Depth::ReversedZ => "depth 0 (the clear value) marks sky: unoccluded, bleeds nothing",
            Depth::Standard | Depth::OpenGl => {
                "depth 1 (the clear value) or more marks sky: unoccluded, bleeds nothing"
            }
            Depth::Linear => "depth 0 (or not finite and positive) marks sky: unoccluded, bleeds nothing",
        }
    }
}

impl Normals {
    /// The normal texture's meaning (the reconstructed normals have no texture).
    pub fn meaning(self) -> &'static str {
        match self {
            Normals::View(Encoding::Float) => "xyz = unit view-space normal",
            Normals::World(Encoding::Float) => "xyz = unit world-space normal",
            Normals::View(Encoding::Unorm) => "xyz = view-space normal * 0.5 + 0.5",
            Normals::World(Encoding::Unorm) => "xyz = world-space normal * 0.5 + 0.5",
            Normals::View(Encoding::Octahedral) => "xy = octahedral view-space normal * 0.5 + 0.5",
            Normals::World(Encoding::Octahedral) => "xy = octahedral world-space normal * 0.5 + 0.5",
            Normals::Reconstructed => "no normal texture: normals are reconstructed from depth neighbours",
        }
    }

    /// What the shaders take the normals to be.
    pub fn convention(self) -> &'static str {
        match self {
            Normals::View(_) => {
                "unit view-space normal facing the camera (encoded as textures[normal].meaning says); \
                 zero-length means unknown"
            }
            Normals::World(_) => {
                "unit world-space normal (encoded as textures[normal].meaning says), turned into view space by \
                 the uniform `view`; zero-length means unknown"
            }
            Normals::Reconstructed => Normals::Reconstructed.meaning(),
        }
    }
}
