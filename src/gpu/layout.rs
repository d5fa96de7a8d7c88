//! The parts of reflection.json the runner needs, read back from the emitted file: the runner
//! builds every bind group and pipeline layout from this, so one set of bind groups serves all
//! four languages (passthrough modules carry no reflection of their own).

use std::path::Path;

use serde::Deserialize;

use crate::error::{Error, Result};

#[derive(Debug, Clone, Deserialize)]
pub struct RunLayout {
    pub variant: String,
    pub entry_points: Vec<EntryPoint>,
    pub textures: Vec<Texture>,
    pub bindings: Vec<Binding>,
    pub uniform_block: Option<UniformBlock>,
    pub passes: Vec<Pass>,
    pub precision: Precision,
    pub files: Files,
}

#[derive(Debug, Clone, Deserialize)]
pub struct Precision {
    pub requested: String,
    pub targets: std::collections::BTreeMap<String, TargetPrecision>,
}

#[derive(Debug, Clone, Deserialize)]
pub struct TargetPrecision {
    /// "f32", "f16", or "half" (HLSL's half: 32-bit under glslang, which the runner uses).
    pub ao_math: String,
}

#[derive(Debug, Clone, Deserialize)]
pub struct EntryPoint {
    pub name: String,
    pub stage: String,
}

#[derive(Debug, Clone, Deserialize)]
pub struct Texture {
    pub name: String,
    pub format: String,
    /// "full" or "half" (ceil of half the G-buffer's width and height).
    pub resolution: String,
}

#[derive(Debug, Clone, Deserialize)]
pub struct Binding {
    pub name: String,
    pub kind: String,
    pub used_by: Vec<String>,
    pub wgsl: WgslBinding,
}

#[derive(Debug, Clone, Deserialize)]
pub struct WgslBinding {
    pub group: u32,
    pub binding: u32,
}

#[derive(Debug, Clone, Deserialize)]
pub struct UniformBlock {
    pub size: u32,
    pub fields: Vec<UniformField>,
}

#[derive(Debug, Clone, Deserialize)]
pub struct UniformField {
    pub name: String,
    #[serde(rename = "type")]
    pub ty: String,
    pub offset: u32,
    pub default: Option<f32>,
}

#[derive(Debug, Clone, Deserialize)]
pub struct Pass {
    pub name: String,
    pub vertex: String,
    pub fragment: String,
    pub reads: Vec<PassRead>,
    pub writes: String,
}

#[derive(Debug, Clone, Deserialize)]
pub struct PassRead {
    pub binding: String,
    pub texture: String,
}

#[derive(Debug, Clone, Deserialize)]
pub struct Files {
    pub wgsl: String,
    pub hlsl: String,
    pub spirv: String,
    pub glsl: std::collections::BTreeMap<String, String>,
}

impl RunLayout {
    pub fn load(dir: &Path) -> Result<RunLayout> {
        let path = dir.join("reflection.json");
        let text = std::fs::read_to_string(&path).map_err(|e| Error::io(&path, e))?;
        Self::parse(&text, &path)
    }

    pub fn parse(text: &str, path: &Path) -> Result<RunLayout> {
        serde_json::from_str(text).map_err(|e| Error::Ron {
            path: path.to_owned(),
            line: e.line(),
            col: e.column(),
            message: e.to_string(),
        })
    }

    fn texture(&self, name: &str) -> Result<&Texture> {
        self.textures
            .iter()
            .find(|t| t.name == name)
            .ok_or_else(|| Error::Gpu(format!("reflection names no texture `{name}`")))
    }

    pub fn texture_format(&self, name: &str) -> Result<wgpu::TextureFormat> {
        let t = self.texture(name)?;
        match t.format.as_str() {
            "r32float" => Ok(wgpu::TextureFormat::R32Float),
            "rgba32float" => Ok(wgpu::TextureFormat::Rgba32Float),
            other => Err(Error::Gpu(format!("texture `{name}` has unknown format `{other}`"))),
        }
    }

    /// Whether a language's file computes the AO math in f16 when the runner runs it.
    pub fn runs_f16(&self, language: &str) -> bool {
        self.precision.targets.get(language).is_some_and(|t| t.ao_math == "f16")
    }

    /// The size of a texture for a G-buffer of `width` x `height`.
    pub fn texture_size(&self, name: &str, width: u32, height: u32) -> Result<(u32, u32)> {
        let t = self.texture(name)?;
        match t.resolution.as_str() {
            "full" => Ok((width, height)),
            "half" => Ok((width.div_ceil(2), height.div_ceil(2))),
            other => Err(Error::Gpu(format!("texture `{name}` has unknown resolution `{other}`"))),
        }
    }

    pub fn stage_of(&self, entry_point: &str) -> Option<&str> {
        self.entry_points.iter().find(|e| e.name == entry_point).map(|e| e.stage.as_str())
    }
}
