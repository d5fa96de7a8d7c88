//! The shader languages: one enum for emitting them (`emit`) and running them (`gpu`).

/// A language ssaogen writes and runs. The engine ports (Unity, Unreal) are HLSL inside engine
/// files; `emit::Target` lists them beside the languages.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Language {
    Wgsl,
    Spirv,
    Hlsl,
    Glsl,
    /// GLSL ES 3.00, run on a GLES context of its own and bound by name (`gpu::gles`). Emitted
    /// with GLSL 450 by the GLSL back end (`emit::Target::Language(Language::Glsl)`).
    GlslEs,
}

impl Language {
    /// In the order the runner reports them: WGSL is the reference the others are compared to.
    pub const ALL: [Language; 5] = [Language::Wgsl, Language::Spirv, Language::Hlsl, Language::Glsl, Language::GlslEs];

    pub fn name(self) -> &'static str {
        match self {
            Language::Wgsl => "wgsl",
            Language::Spirv => "spirv",
            Language::Hlsl => "hlsl",
            Language::Glsl => "glsl",
            Language::GlslEs => "glsl-es",
        }
    }

    /// The emit target that writes this language's files, whose entry in reflection.json
    /// `precision.targets` says what they compute in: GLSL ES is written with GLSL 450.
    pub fn emitted_as(self) -> Language {
        match self {
            Language::GlslEs => Language::Glsl,
            l => l,
        }
    }

    pub fn parse(s: &str) -> Option<Language> {
        Language::ALL.into_iter().find(|l| l.name() == s)
    }

    /// What this language's file carries for the AO math of an f16 variant ("f16", "half" or
    /// "f32"), and why; reflection.json's `precision` says the same.
    pub fn f16_support(self) -> (&'static str, &'static str) {
        match self {
            Language::Wgsl => ("f16", "f16 with `enable f16;` (needs the shader-f16 feature)"),
            Language::Spirv => ("f16", "f16: OpTypeFloat 16 with the Float16 capability (needs shaderFloat16)"),
            Language::Hlsl => (
                "half",
                "HLSL `half`: 16-bit only under DXC -enable-16bit-types (SM 6.2+); FXC, DXC \
                 without it and glslang (which ssaogen's tests use) compile it as 32-bit float. \
                 glslang's --hlsl-enable-16bit-types rejects naga's output: its intrinsics \
                 return float for half arguments",
            ),
            // naga 30: "GLSL has no 16-bit float type".
            Language::Glsl | Language::GlslEs => (
                "f32",
                "f32: naga's GLSL back end has no 16-bit float type, so this GLSL is written \
                 from the variant's f32 twin",
            ),
        }
    }
}
