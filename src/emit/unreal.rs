//! Unreal back end: `unreal/<Variant>.usf`, naga's HLSL with Unreal's conventions, and
//! `unreal/<Variant>Shaders.h`, one global shader per pass with its parameter struct.
//!
//! The uniform block becomes loose parameters (Unreal binds a global shader's FParameters to
//! them by name) with `params` #define-mapped onto them; textures keep reflection.json's names
//! and registers. naga's functions and entry points stay as written; `MainVS` and `MainPS_<Pass>`
//! wrap them under Unreal's names.

use super::header;
use super::layout::Layout;
use super::port::{self, NagaHlsl};
use super::reflection;
use super::OutputFile;
use crate::compose::Composed;
use crate::error::Result;
use crate::graph::{Format, PassGraph};

#[derive(Debug, Clone)]
pub struct Options {
    /// The virtual shader directory the .usf is mapped to (AddShaderSourceDirectoryMapping).
    pub virtual_dir: String,
}

impl Default for Options {
    fn default() -> Self {
        Options { virtual_dir: "/Plugin/Ssaogen".to_owned() }
    }
}

/// `ao` -> `AO`, `blur` -> `Blur`.
pub fn pass_suffix(pass: &str) -> String {
    if pass == crate::graph::AO_PASS {
        "AO".to_owned()
    } else {
        port::pascal_case(pass)
    }
}

/// The Unreal entry point wrapping a naga entry point.
pub fn entry_name(entry: &str, stage: &str) -> String {
    if stage == "vertex" {
        "MainVS".to_owned()
    } else {
        format!("MainPS_{}", pass_suffix(entry))
    }
}

/// SHADER_PARAMETER type of a reflection.json uniform field type.
pub fn parameter_type(wgsl: &str) -> Option<&'static str> {
    match wgsl {
        "f32" => Some("float"),
        "mat4x4<f32>" => Some("FMatrix44f"),
        _ => None,
    }
}

/// EPixelFormat of a pass graph texture format.
pub fn pixel_format(format: Format) -> &'static str {
    match format {
        Format::R32float => "PF_R32_FLOAT",
        Format::R16float => "PF_R16F",
        Format::Rgba32float => "PF_A32B32G32R32F",
        Format::Rgba16float => "PF_FloatRGBA",
        Format::Rgba8unorm => "PF_R8G8B8A8",
        Format::Rgb10a2unorm => "PF_A2B10G10R10",
        Format::Rg16float => "PF_G16R16F",
        Format::Rg8unorm => "PF_R8G8",
        Format::Rgba8snorm => "PF_R8G8B8A8_SNORM",
    }
}

pub fn usf_file(c: &Composed) -> String {
    format!("unreal/{}.usf", port::pascal_case(&c.name))
}

pub fn header_file(c: &Composed) -> String {
    format!("unreal/{}Shaders.h", port::pascal_case(&c.name))
}

pub fn write(c: &Composed, layout: &Layout, hlsl: &str, options: &Options) -> Result<Vec<OutputFile>> {
    let naga = port::naga_hlsl(c, layout, hlsl, "unreal")?;
    let usf = usf_text(c, layout, &naga)?;
    let header = header_text(c, layout, options)?;
    Ok(vec![OutputFile::new(usf_file(c), usf.into_bytes()), OutputFile::new(header_file(c), header.into_bytes())])
}

fn usf_text(c: &Composed, layout: &Layout, naga: &NagaHlsl) -> Result<String> {
    let pascal = port::pascal_case(&c.name);
    let mut s = header::comment(&header::origin(c));
    s.push_str(&format!(
        "// naga's HLSL ({}.hlsl) in Unreal's conventions; the global shaders and their\n\
         // parameters are in {pascal}Shaders.h, the full layout in ../reflection.json.\n",
        c.name
    ));
    s.push_str(&header::comment(&header::conventions(c, super::Target::Unreal)));
    s.push_str("\n#include \"/Engine/Public/Platform.ush\"\n\n");
    s.push_str(&naga.head);
    if naga.uniform.is_some() {
        s.push_str(
            "// The uniform block as loose parameters (FParameters, same names and order). row_major:\n\
             // FMatrix44f's memory order, so set the matrices as Unreal stores them (row vectors).\n",
        );
        for f in &naga.fields {
            s.push_str(&format!("{} {};\n", f.hlsl_type, f.name));
        }
        s.push_str(&naga.params_shim());
    }
    for t in &naga.textures {
        s.push_str(&format!("Texture2D<float4> {} {};\n", t.name, t.register));
    }
    s.push_str(&naga.body);
    s.push_str("\n// Unreal's entry points.\n");
    for def in naga.entry_defs(c, layout, "unreal")? {
        s.push_str(&format!(
            "{} {}({}) : {}\n{{\n    return {}({});\n}}\n\n",
            def.return_type,
            entry_name(&def.name, &def.stage),
            def.params,
            def.semantic,
            def.name,
            def.arg_names.join(", ")
        ));
    }
    s.pop();
    Ok(s)
}

fn header_text(c: &Composed, layout: &Layout, options: &Options) -> Result<String> {
    let r = reflection::build(c, layout, &[])?;
    let graph = PassGraph::of(&c.variant);
    let pascal = port::pascal_case(&c.name);
    let usf = format!("{}/{pascal}.usf", options.virtual_dir);
    let mut s = header::comment(&header::origin(c));
    s.push_str(&format!(
        "// One global shader per ssaogen pass for {pascal}.usf. Parameters match reflection.json's\n\
         // uniform block field for field (FMatrix44f for mat4x4<f32>, float for f32) and name the\n\
         // textures each pass reads. Inputs follow reflection.json's conventions: depth_tex is\n\
         // reversed-Z device depth (Unreal's SceneDepth as is, sky = 0), normal_tex holds unit\n\
         // view-space normals with ssaogen's view space (right-handed, -Z forward: Unreal's view\n\
         // space with z negated), color_tex linear color.\n\n\
         #pragma once\n\n\
         #include \"CoreMinimal.h\"\n\
         #include \"GlobalShader.h\"\n\
         #include \"ShaderParameterStruct.h\"\n\
         #include \"RenderGraphResources.h\"\n\n"
    ));
    s.push_str(&format!(
        "// Any fullscreen vertex shader works (the pixel shaders read only SV_Position);\n\
         // this one is MainVS, ssaogen's fullscreen triangle: draw 3 vertices, no buffers.\n\
         class F{pascal}FullscreenVS : public FGlobalShader\n\
         {{\n\
         public:\n    \
             DECLARE_GLOBAL_SHADER(F{pascal}FullscreenVS);\n\n    \
             F{pascal}FullscreenVS() = default;\n    \
             F{pascal}FullscreenVS(const ShaderMetaType::CompiledShaderInitializerType& Initializer)\n        \
                 : FGlobalShader(Initializer)\n    \
             {{\n    \
             }}\n\n    \
             static bool ShouldCompilePermutation(const FGlobalShaderPermutationParameters& Parameters)\n    \
             {{\n        \
                 return IsFeatureLevelSupported(Parameters.Platform, ERHIFeatureLevel::SM5);\n    \
             }}\n\
         }};\n"
    ));
    let fields: Vec<_> = layout.uniform_block.iter().flat_map(|b| &b.fields).collect();
    for pass in &r.passes {
        let class = format!("F{pascal}{}PS", pass_suffix(&pass.name));
        let target = graph.texture(&pass.writes).expect("every pass writes a texture of the graph");
        s.push_str(&format!(
            "\n// Pass `{}`: writes {} ({}, {}).\n\
             class {class} : public FGlobalShader\n\
             {{\n\
             public:\n    \
                 DECLARE_GLOBAL_SHADER({class});\n    \
                 SHADER_USE_PARAMETER_STRUCT({class}, FGlobalShader);\n\n    \
                 BEGIN_SHADER_PARAMETER_STRUCT(FParameters, )\n",
            pass.name,
            pass.writes,
            pixel_format(target.format),
            target.resolution.describe()
        ));
        for f in &fields {
            let ty = parameter_type(&f.ty).unwrap_or("float");
            s.push_str(&format!("        SHADER_PARAMETER({ty}, {})\n", f.name));
        }
        for read in &pass.reads {
            s.push_str(&format!(
                "        SHADER_PARAMETER_RDG_TEXTURE(Texture2D, {}) // {}\n",
                read.binding, read.texture
            ));
        }
        s.push_str(
            "        RENDER_TARGET_BINDING_SLOTS()\n    \
             END_SHADER_PARAMETER_STRUCT()\n\n    \
             static bool ShouldCompilePermutation(const FGlobalShaderPermutationParameters& Parameters)\n    \
             {\n        \
                 return IsFeatureLevelSupported(Parameters.Platform, ERHIFeatureLevel::SM5);\n    \
             }\n\
             };\n",
        );
    }
    s.push_str(&format!(
        "\n/*\n\
         In one .cpp of your module, after mapping the folder that holds {pascal}.usf to\n\
         {} (AddShaderSourceDirectoryMapping in the module's StartupModule):\n\n\
         IMPLEMENT_GLOBAL_SHADER(F{pascal}FullscreenVS, \"{usf}\", \"MainVS\", SF_Vertex);\n",
        options.virtual_dir
    ));
    for pass in &r.passes {
        s.push_str(&format!(
            "IMPLEMENT_GLOBAL_SHADER(F{pascal}{}PS, \"{usf}\", \"{}\", SF_Pixel);\n",
            pass_suffix(&pass.name),
            entry_name(&pass.fragment, "fragment")
        ));
    }
    s.push_str(
        "\nRun the passes in this order with RDG, each into a new texture of the format and size noted\n\
         on its class (w x h is the size of depth_tex), with a view rect that is the whole texture,\n\
         e.g. with FPixelShaderUtils::AddFullscreenPass. proj is\n\
         ssaogen's projection in Unreal's row-vector memory order: FScaleMatrix44f(FVector3f(1, 1, -1))\n\
         * FMatrix44f(View.ViewMatrices.GetProjectionNoAAMatrix()) (ssaogen's view space has z\n\
         negated), inv_proj its inverse.\n*/\n",
    );
    Ok(s)
}
