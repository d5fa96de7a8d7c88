//! Emission: one back end per language and engine port, all the same shape (an `Options` with
//! `Default` and one `write(&Composed, &Layout, &Options)`), reflection.json, and the output
//! folders (`folder`: whole-folder atomic replacement, removing only what ssaogen wrote).

pub mod folder;
pub mod glsl;
pub mod hlsl;
pub mod layout;
pub mod port;
pub mod reflection;
pub mod spirv;
pub mod unity;
pub mod unreal;
pub mod wgsl;

pub use folder::{check_out_root, check_writable, diff_dir, read_folder, write_atomic, write_dir, write_folder, Change, MANIFEST};
pub use layout::Layout;

use crate::compose::Composed;
use crate::error::{Error, Result};

/// The languages ssaogen emits, and the engine ports (files in unity/ and unreal/).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Target {
    Wgsl,
    Glsl,
    Hlsl,
    Spirv,
    Unity,
    Unreal,
}

impl Target {
    pub const ALL: [Target; 6] =
        [Target::Wgsl, Target::Glsl, Target::Hlsl, Target::Spirv, Target::Unity, Target::Unreal];

    pub fn name(self) -> &'static str {
        match self {
            Target::Wgsl => "wgsl",
            Target::Glsl => "glsl",
            Target::Hlsl => "hlsl",
            Target::Spirv => "spirv",
            Target::Unity => "unity",
            Target::Unreal => "unreal",
        }
    }

    /// What this target's file carries for the AO math of an f16 variant ("f16", "half" or
    /// "f32"), and why; reflection.json's `precision` says the same.
    pub fn f16_support(self) -> (&'static str, &'static str) {
        match self {
            Target::Wgsl => ("f16", "f16 with `enable f16;` (needs the shader-f16 feature)"),
            Target::Spirv => ("f16", "f16: OpTypeFloat 16 with the Float16 capability (needs shaderFloat16)"),
            Target::Hlsl | Target::Unity | Target::Unreal => (
                "half",
                "HLSL `half`: 16-bit only under DXC -enable-16bit-types (SM 6.2+); FXC, DXC \
                 without it and glslang (which ssaogen's tests use) compile it as 32-bit float. \
                 glslang's --hlsl-enable-16bit-types rejects naga's output: its intrinsics \
                 return float for half arguments",
            ),
            // naga 30: "GLSL has no 16-bit float type".
            Target::Glsl => (
                "f32",
                "f32: naga's GLSL back end has no 16-bit float type, so this GLSL is written \
                 from the variant's f32 twin",
            ),
        }
    }

    /// Whether the target can carry f16 AO math at all; the others are written from the f32
    /// twin of an f16 variant.
    pub fn carries_f16(self) -> bool {
        self.f16_support().0 != "f32"
    }

    /// Runs this target's back end with default options, on the f32 twin of an f16 variant
    /// where the target cannot carry f16.
    pub fn write(self, c: &Composed, layout: &Layout) -> Result<Vec<OutputFile>> {
        let c = c.for_f16_support(self.carries_f16());
        match self {
            Target::Wgsl => wgsl::write(c, layout, &wgsl::Options::default()),
            Target::Glsl => glsl::write(c, layout, &glsl::Options::default()),
            Target::Hlsl => hlsl::write(c, layout, &hlsl::Options::default()),
            Target::Spirv => spirv::write(c, layout, &spirv::Options::default()),
            Target::Unity => unity::write(c, layout, &unity::Options::default()),
            Target::Unreal => unreal::write(c, layout, &unreal::Options::default()),
        }
    }
}

/// One file of a variant's output, relative to generated/<variant>/; `/` separates subfolders.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct OutputFile {
    pub name: String,
    pub bytes: Vec<u8>,
}

impl OutputFile {
    pub fn new(name: String, bytes: Vec<u8>) -> Self {
        OutputFile { name, bytes }
    }
}

pub(crate) fn backend_error(c: &Composed, target: &'static str, e: impl std::fmt::Display) -> Error {
    Error::Backend { variant: c.name.clone(), target, message: e.to_string() }
}

/// Every file of a variant: the four languages, the engine ports and reflection.json, sorted by
/// name.
pub fn emit(c: &Composed) -> Result<Vec<OutputFile>> {
    let layout = Layout::of(c);
    let mut files = Vec::new();
    for target in Target::ALL {
        files.extend(target.write(c, &layout)?);
    }
    files.push(reflection::write(c, &layout, &files));
    files.sort_by(|a, b| a.name.cmp(&b.name));
    Ok(files)
}

