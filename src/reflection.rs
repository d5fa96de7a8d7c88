//! reflection.json: everything an engine needs to bind a variant's shaders without reading
//! them. One model, written by `emit::reflection` and read back by the runner (and any other
//! host), so the two cannot drift apart; the JSON Schema (schemas/reflection.schema.json) is
//! checked against it by the tests. Bump SCHEMA_VERSION when the shape changes.

use std::collections::BTreeMap;
use std::path::Path;

use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};
use crate::graph::{Format, SizeClass};
use crate::variant::{Depth, NdcY, Normals, Origin, Variant};

pub const SCHEMA_VERSION: u32 = 10;

/// The file name inside every variant folder.
pub const FILE: &str = "reflection.json";

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Reflection {
    pub schema_version: u32,
    pub variant: String,
    pub choices: Variant,
    pub conventions: Conventions,
    pub entry_points: Vec<EntryPoint>,
    /// The G-buffer inputs first, then every pass's target in pass order.
    pub textures: Vec<Texture>,
    pub bindings: Vec<Binding>,
    pub uniform_block: Option<UniformBlock>,
    pub passes: Vec<Pass>,
    /// Which textures hold the results once the passes have run.
    pub results: Results,
    pub precision: Precision,
    pub files: Files,
    /// How a host runs the passes: what the lists above leave to convention.
    pub host: Host,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Conventions {
    pub depth: String,
    pub sky: String,
    pub normal: String,
    pub view_space: String,
    pub ao: String,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EntryPoint {
    pub name: String,
    /// "vertex" or "fragment".
    pub stage: String,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Texture {
    pub name: String,
    pub format: Format,
    pub accepts: Vec<Format>,
    pub resolution: SizeClass,
    /// "input" (the engine's G-buffer, uploaded) or "target" (written by a pass).
    pub role: TextureRole,
    pub meaning: String,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum TextureRole {
    Input,
    Target,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum BindingKind {
    UniformBuffer,
    Texture,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Binding {
    pub name: String,
    pub kind: BindingKind,
    pub used_by: Vec<String>,
    pub wgsl: WgslBinding,
    pub spirv: SpirvBinding,
    pub hlsl: HlslBinding,
    /// GL texture unit or uniform-buffer binding (GLSL 450 `layout(binding)`).
    pub gl_slot: u32,
    /// Per entry point, the GL name a GLSL ES 3.00 host binds (ES 3.00 has no binding layouts):
    /// a texture's sampler uniform (glGetUniformLocation), a uniform buffer's block name
    /// (glGetUniformBlockIndex). From naga's own reflection of the ES files.
    pub gl_name: BTreeMap<String, String>,
    /// The WebGPU bind group layout entry (GPUBindGroupLayoutEntry) of the binding.
    pub webgpu: WebGpuBinding,
}

/// A GPUBindGroupLayoutEntry's type, in the WebGPU spec's spelling: `texture` with
/// `sample_type`, `view_dimension` and `multisampled`, or `buffer` with `buffer_type` and
/// `min_binding_size`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WebGpuBinding {
    /// "texture" or "buffer".
    #[serde(rename = "type")]
    pub ty: String,
    /// Shader stages that see it (GPUShaderStage): only "fragment".
    pub visibility: Vec<String>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub sample_type: Option<String>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub view_dimension: Option<String>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub multisampled: Option<bool>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub buffer_type: Option<String>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub min_binding_size: Option<u32>,
}

/// The WebGPU spec's names (https://www.w3.org/TR/webgpu/#dictdef-gputexturebindinglayout):
/// every texture is read with textureLoad, so unfilterable float works for every format.
pub const WEBGPU_SAMPLE_TYPE: &str = "unfilterable-float";
pub const WEBGPU_VIEW_DIMENSION: &str = "2d";
pub const WEBGPU_VISIBILITY: &str = "fragment";

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WgslBinding {
    pub group: u32,
    pub binding: u32,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SpirvBinding {
    pub set: u32,
    pub binding: u32,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HlslBinding {
    pub register: String,
    pub space: u32,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct UniformBlock {
    pub name: String,
    pub size: u32,
    pub fields: Vec<UniformField>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct UniformField {
    pub name: String,
    #[serde(rename = "type")]
    pub ty: String,
    pub offset: u32,
    pub size: u32,
    /// The knob's default; None for the matrices the host always fills in.
    pub default: Option<f32>,
    pub min: Option<f32>,
    pub max: Option<f32>,
    pub doc: Option<String>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Pass {
    pub name: String,
    pub vertex: String,
    pub fragment: String,
    /// (binding, texture bound to it) for every texture the pass reads.
    pub reads: Vec<PassRead>,
    pub writes: String,
    /// The size of `writes` (and of the pass's viewport): see `host.resolutions`.
    pub target_size: SizeClass,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PassRead {
    pub binding: String,
    pub texture: String,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Results {
    /// The AO the composite applies (after blur and upsample); null with `ao: Off`.
    pub ao: Option<String>,
    /// The AO pass's own output, before any blur, at the AO resolution; null with `ao: Off`.
    pub ao_raw: Option<String>,
    /// The composited color (`output: Composite`); null with `output: Visibility`.
    pub final_color: Option<String>,
    /// The AO alone (`output: Visibility`); null with `output: Composite`.
    pub visibility: Option<String>,
    /// The texture whose rgb is the one-bounce light (`bleed: OneBounce`), else null.
    pub bleed: Option<String>,
    /// The texture whose rgb is the bent normal (`bent_normals: true`), else null.
    pub bent_normal: Option<String>,
}

impl Results {
    /// What the last pass writes: the final color or the visibility.
    pub fn output(&self) -> Option<&str> {
        self.final_color.as_deref().or(self.visibility.as_deref())
    }
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Precision {
    pub requested: String,
    /// What each target really carries, and how.
    pub targets: BTreeMap<String, TargetPrecision>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TargetPrecision {
    /// "f32", "f16", or "half" (HLSL's `half`: 16-bit or 32-bit depending on the compiler).
    pub ao_math: String,
    pub note: String,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Files {
    /// Empty (and left out of the JSON) where the output was not written (`generate --targets`).
    #[serde(default, skip_serializing_if = "String::is_empty")]
    pub wgsl: String,
    #[serde(default, skip_serializing_if = "String::is_empty")]
    pub hlsl: String,
    #[serde(default, skip_serializing_if = "String::is_empty")]
    pub spirv: String,
    /// entry point -> file, GLSL 450 core.
    #[serde(default, skip_serializing_if = "BTreeMap::is_empty")]
    pub glsl: BTreeMap<String, String>,
    /// entry point -> file, GLSL ES 3.00.
    #[serde(default, skip_serializing_if = "BTreeMap::is_empty")]
    pub glsl_es: BTreeMap<String, String>,
}

/// What a host needs beyond the lists: each part with a `doc` saying what it means.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Host {
    pub doc: String,
    pub inputs: HostInputs,
    pub uniforms: HostUniforms,
    pub bind_group: HostBindGroup,
    pub targets: HostTargets,
    pub draw: HostDraw,
    pub resolutions: HostResolutions,
}

/// The input convention, resolved (a profile's own), as a variant file's `inputs` writes it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HostInputs {
    pub depth: Depth,
    pub normals: Normals,
    pub origin: Origin,
    pub ndc_y: NdcY,
    /// The depth that marks sky (the depth buffer's clear value).
    pub sky_depth: f32,
    pub doc: String,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HostUniforms {
    /// "little_endian".
    pub byte_order: String,
    /// "column_major".
    pub matrix_layout: String,
    pub doc: String,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HostBindGroup {
    /// The one bind group (WGSL `@group`) every binding is in.
    pub group: u32,
    /// Whether each pass's layout holds every binding (those it does not read bound to a stand-in).
    pub every_binding_in_every_pass: bool,
    /// The stand-in for a texture binding a pass does not read.
    pub unused_texture: Format,
    pub doc: String,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HostTargets {
    /// GPULoadOp of every pass's one color attachment.
    pub load_op: String,
    pub store_op: String,
    /// "none": the fragment output replaces the texel.
    pub blend: String,
    pub doc: String,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HostDraw {
    pub topology: String,
    pub vertex_count: u32,
    pub instance_count: u32,
    pub vertex_buffers: u32,
    pub cull_mode: String,
    pub doc: String,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HostResolutions {
    pub full: String,
    pub half: String,
    pub quarter: String,
    /// G-buffer texels per texel along x and along y, by size class (textures[].resolution).
    pub divisors: std::collections::BTreeMap<String, [u32; 2]>,
    pub doc: String,
}

/// Every pass draws one full-screen triangle: vertices 0, 1, 2, positions from the vertex index.
pub const FULLSCREEN_VERTICES: u32 = 3;

/// The uniform matrices a host fills in, with what each maps between.
pub fn matrix_doc(name: &str) -> Option<&'static str> {
    Some(match name {
        "proj" => {
            "view -> clip: the projection the depth was made with, in the convention of host.inputs (clip = proj * \
             vec4(view_pos, 1); NDC = clip.xyz / clip.w). 16 f32, column-major (column 0 first: WGSL's and \
             glam/GLM's layout, the transpose of a D3D-style row-vector matrix)"
        }
        "inv_proj" => {
            "clip -> view: the inverse of proj, computed in f32 by the host; the shaders reconstruct view-space \
             positions with it. 16 f32, column-major"
        }
        "view" => {
            "world -> view: turns world-space normals into view space (the camera's view matrix). 16 f32, \
             column-major"
        }
        _ => return None,
    })
}

impl Reflection {
    /// Whether a pass is AO work (downsample, ao, blur, upsample): every pass of the graph
    /// (src/graph.rs) but the last, which writes the final color or the visibility and would
    /// run without AO too.
    pub fn is_ao_work(&self, pass: &str) -> bool {
        let output = self.results.output();
        self.passes.iter().any(|p| p.name == pass && Some(p.writes.as_str()) != output)
    }

    /// Reads `dir/reflection.json`.
    pub fn load(dir: &Path) -> Result<Reflection> {
        let path = dir.join(FILE);
        let text = std::fs::read_to_string(&path).map_err(|e| Error::io(&path, e))?;
        Self::parse(&text, &path)
    }

    pub fn parse(text: &str, path: &Path) -> Result<Reflection> {
        serde_json::from_str(text).map_err(|e| Error::Ron {
            path: path.to_owned(),
            line: e.line(),
            col: e.column(),
            message: e.to_string(),
        })
    }

    /// The file's text, as `emit` writes it.
    pub fn to_json(&self) -> String {
        let mut text = serde_json::to_string_pretty(self).expect("reflection serializes");
        text.push('\n');
        text
    }

    pub fn texture(&self, name: &str) -> Result<&Texture> {
        self.textures
            .iter()
            .find(|t| t.name == name)
            .ok_or_else(|| Error::Gpu(format!("reflection names no texture `{name}`")))
    }

    /// The size of a texture for a G-buffer of `width` x `height`.
    pub fn texture_size(&self, name: &str, width: u32, height: u32) -> Result<(u32, u32)> {
        Ok(self.texture(name)?.resolution.of(width, height))
    }

    /// Whether a language's file computes the AO math in f16 when the runner runs it.
    pub fn runs_f16(&self, language: &str) -> bool {
        self.precision.targets.get(language).is_some_and(|t| t.ao_math == "f16")
    }

    pub fn stage_of(&self, entry_point: &str) -> Option<&str> {
        self.entry_points.iter().find(|e| e.name == entry_point).map(|e| e.stage.as_str())
    }
}
