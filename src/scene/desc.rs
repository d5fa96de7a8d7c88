//! The scene file format (RON): every field, its default and what it means. Validation is in
//! `check.rs`; the module docs of `scene` show a whole file.

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};

use super::camera::Camera;

fn default_size() -> (u32, u32) {
    (256, 256)
}
fn default_ambient() -> [f32; 3] {
    [0.1, 0.1, 0.1]
}
fn default_background() -> [f32; 3] {
    [0.5, 0.7, 1.0]
}
fn default_albedo() -> [f32; 3] {
    [0.8, 0.8, 0.8]
}
fn default_white() -> [f32; 3] {
    [1.0, 1.0, 1.0]
}
fn default_one() -> f32 {
    1.0
}

/// The scene file, as parsed.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SceneDesc {
    pub camera: Camera,
    /// (width, height), each in 1..=[`MAX_IMAGE_SIDE`]. Default (256, 256).
    #[serde(default = "default_size")]
    pub size: (u32, u32),
    #[serde(default)]
    pub objects: Vec<Object>,
    #[serde(default)]
    pub lights: Vec<Light>,
    /// Default (0.1, 0.1, 0.1).
    #[serde(default = "default_ambient")]
    pub ambient: [f32; 3],
    /// Sky colour for rays that hit nothing. Default (0.5, 0.7, 1.0).
    #[serde(default = "default_background")]
    pub background: [f32; 3],
    /// The effects this scene calls for, stated explicitly; `ssaogen plan` then keeps exactly
    /// these instead of measuring. Default: not stated.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub effects: Option<Effects>,
    /// Knob name -> value, replacing the variant's value whenever this scene is rendered
    /// (a scene built at a scale where the default radius means nothing, say). Names are
    /// those of `variant::KNOBS`, values within their ranges; a knob the variant does not
    /// read is ignored. Default: empty.
    #[serde(default, skip_serializing_if = "BTreeMap::is_empty")]
    pub knobs: BTreeMap<String, f32>,
    /// Deliberately broken G-buffer input, injected after ray casting (see [`Degenerate`]).
    /// Default `None`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub degenerate: Option<Degenerate>,
}

/// G-buffer damage for robustness tests, applied by [`GBuffer::render_at`] after ray casting
/// to pixels picked by their row-major index `i`; 0 turns a pattern off. A depth exactly at
/// the far plane cannot be injected: reversed-Z puts far at depth 0, and depth 0 IS sky.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Degenerate {
    /// Pixels with `i % zero_normals_every == 0` get the normal (0, 0, 0). Default 0 (off).
    #[serde(default)]
    pub zero_normals_every: u32,
    /// Pixels with `i % near_depth_every == 0` get depth exactly 1.0 (the near plane), sky
    /// pixels included; their color is left as it was. Default 0 (off).
    #[serde(default)]
    pub near_depth_every: u32,
}

/// Which effects a scene calls for (see `ssaogen plan`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Effects {
    pub ao: bool,
    pub blur: bool,
    pub bleed: bool,
    pub luminance: bool,
}

/// One scene object.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub enum Object {
    /// Infinite two-sided plane.
    Plane {
        point: [f32; 3],
        normal: [f32; 3],
        #[serde(default = "default_albedo")]
        albedo: [f32; 3],
    },
    /// Axis-aligned box.
    Box {
        min: [f32; 3],
        max: [f32; 3],
        #[serde(default = "default_albedo")]
        albedo: [f32; 3],
    },
    RotatedBox {
        center: [f32; 3],
        half_extents: [f32; 3],
        /// Euler XYZ in degrees. Default (0, 0, 0).
        #[serde(default)]
        rotation_degrees: [f32; 3],
        #[serde(default = "default_albedo")]
        albedo: [f32; 3],
    },
    Sphere {
        center: [f32; 3],
        radius: f32,
        #[serde(default = "default_albedo")]
        albedo: [f32; 3],
    },
    /// Flat two-sided disk.
    Disk {
        center: [f32; 3],
        normal: [f32; 3],
        radius: f32,
        #[serde(default = "default_albedo")]
        albedo: [f32; 3],
    },
    /// Hemispherical shell: the half of the sphere away from `opening` (default +Y, so a
    /// bowl standing open to the sky with its bottom at `center - radius * Y`).
    Bowl {
        center: [f32; 3],
        radius: f32,
        #[serde(default = "super::camera::default_up")]
        opening: [f32; 3],
        #[serde(default = "default_albedo")]
        albedo: [f32; 3],
    },
    /// Triangle mesh (OBJ, loaded with tobj, triangulated), flat-shaded. Zero-area triangles are
    /// dropped; a mesh with no other triangle is an error, like an empty one.
    Mesh {
        /// Relative to the scene file's folder.
        path: String,
        #[serde(default)]
        transform: MeshTransform,
        #[serde(default = "default_albedo")]
        albedo: [f32; 3],
    },
}

/// Applied as `translate + R * (scale * p)`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MeshTransform {
    #[serde(default)]
    pub translate: [f32; 3],
    /// Uniform scale. Default 1.
    #[serde(default = "default_one")]
    pub scale: f32,
    /// Euler XYZ in degrees. Default (0, 0, 0).
    #[serde(default)]
    pub rotation_degrees: [f32; 3],
}

impl Default for MeshTransform {
    fn default() -> Self {
        MeshTransform { translate: [0.0; 3], scale: 1.0, rotation_degrees: [0.0; 3] }
    }
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub enum Light {
    Directional {
        /// The direction the light travels (need not be unit).
        direction: [f32; 3],
        /// Linear RGB. Default (1, 1, 1).
        #[serde(default = "default_white")]
        color: [f32; 3],
        /// Default 1.
        #[serde(default = "default_one")]
        intensity: f32,
    },
}

impl Object {
    pub fn kind(&self) -> &'static str {
        match self {
            Object::Plane { .. } => "Plane",
            Object::Box { .. } => "Box",
            Object::RotatedBox { .. } => "RotatedBox",
            Object::Sphere { .. } => "Sphere",
            Object::Disk { .. } => "Disk",
            Object::Bowl { .. } => "Bowl",
            Object::Mesh { .. } => "Mesh",
        }
    }
    pub fn albedo(&self) -> [f32; 3] {
        match self {
            Object::Plane { albedo, .. }
            | Object::Box { albedo, .. }
            | Object::RotatedBox { albedo, .. }
            | Object::Sphere { albedo, .. }
            | Object::Disk { albedo, .. }
            | Object::Bowl { albedo, .. }
            | Object::Mesh { albedo, .. } => *albedo,
        }
    }
}
