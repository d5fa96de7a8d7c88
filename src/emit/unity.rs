//! Unity back end: `unity/<Variant>.shader`, a ShaderLab file with one Pass per ssaogen pass
//! around naga's HLSL, and `unity/README.md`, how to run the passes.
//!
//! The HLSL is naga's, functions and entry points untouched; only the resource declarations
//! change. The uniform block becomes a flat `UnityPerMaterial` cbuffer (material properties
//! bind by name) with `params` #define-mapped onto it, and the textures take Unity's names,
//! with depth and normals decoded from Unity's encodings into ours. Registers stay naga's.

use super::header;
use super::layout::Layout;
use super::port::{self, replace_word, NagaHlsl, PREFIX};
use super::reflection;
use super::OutputFile;
use crate::compose::Composed;
use crate::error::Result;
use crate::graph::{Format, PassGraph, BIND_AO, BIND_COLOR, BIND_DEPTH, BIND_NORMAL};

#[derive(Debug, Clone)]
pub struct Options {
    /// Where the shader appears in Unity's shader menu: `<menu>/<Variant>`.
    pub menu: String,
    /// The global texture the script sets to the AO a pass reads.
    pub ao_texture: String,
}

impl Default for Options {
    fn default() -> Self {
        Options { menu: "Hidden/ssaogen".to_owned(), ao_texture: "_AOTex".to_owned() }
    }
}

/// How one of ssaogen's textures is fed from Unity.
struct Input {
    unity: String,
    /// The body of `float4 ssaogen_load_<binding>(int3 p)`, when Unity's encoding differs.
    decode: Option<&'static str>,
    source: &'static str,
}

const DEPTH_DECODE: &str = "    float d = _CameraDepthTexture.Load(p).r;
    // Unity's raw depth is reversed (1 = near, 0 = far) where UNITY_REVERSED_Z is set (D3D,
    // Vulkan, Metal, consoles) and 0 = near on OpenGL. Ours is reversed; far and the clear
    // value (sky) become 0 on both.
#if !defined(UNITY_REVERSED_Z)
    d = 1.0 - d;
#endif
    return float4(d, 0.0, 0.0, 0.0);
";

const NORMAL_DECODE: &str = "    // Built-in deferred G-buffer RT2: rgb = world-space normal * 0.5 + 0.5, cleared to 0
    // where nothing was drawn (left at 0: ours treats a zero normal as unknown).
    float3 t = _CameraGBufferTexture2.Load(p).rgb;
    float3 n = t * 2.0 - (any(t) ? 1.0 : 0.0);
    // unity_WorldToCamera is the camera's transform (+Z forward); ours looks down -Z.
    n = mul((float3x3)unity_WorldToCamera, n) * float3(1.0, 1.0, -1.0);
    return float4(n, 0.0);
";

fn input(binding: &str, options: &Options) -> Input {
    match binding {
        BIND_DEPTH => Input {
            unity: "_CameraDepthTexture".to_owned(),
            decode: Some(DEPTH_DECODE),
            source: "camera depth (`DepthTextureMode.Depth` on the camera); decoded to reversed-Z (GL: 1 - depth)",
        },
        BIND_NORMAL => Input {
            unity: "_CameraGBufferTexture2".to_owned(),
            decode: Some(NORMAL_DECODE),
            source: "deferred G-buffer RT2 (world normal * 0.5 + 0.5); decoded to view space with `unity_WorldToCamera`, z negated",
        },
        BIND_COLOR => Input {
            unity: "_MainTex".to_owned(),
            decode: None,
            source: "the image effect's source (`Graphics.Blit` sets it): linear HDR color",
        },
        BIND_AO => Input {
            unity: options.ao_texture.clone(),
            decode: None,
            source: "the previous pass's output, set with `material.SetTexture`",
        },
        // Unity names material textures _PascalCase.
        other => Input { unity: format!("_{}", port::pascal_case(other)), decode: None, source: "set with `material.SetTexture`" },
    }
}

/// The pass graph's texture formats as Unity's RenderTextureFormat.
pub fn render_texture_format(format: Format) -> &'static str {
    match format {
        Format::R32float => "RFloat",
        Format::R16float => "RHalf",
        Format::Rgba32float => "ARGBFloat",
        Format::Rgba16float => "ARGBHalf",
        Format::Rgba8unorm => "ARGB32",
        Format::Rgb10a2unorm => "ARGB2101010",
        Format::Rg16float => "RGHalf",
        Format::Rg8unorm => "RG16",
        // RenderTextureFormat has no 8-bit snorm; the targets are never one.
        Format::Rgba8snorm => "ARGBHalf",
    }
}

/// The Unity texture a pass reads through `binding` when it holds `texture`.
fn unity_name(binding: &str, texture: &str, options: &Options) -> String {
    match half_input(binding) {
        Some(half) if texture.ends_with("_half") => half.to_owned(),
        _ => input(binding, options).unity,
    }
}

pub fn shader_file(c: &Composed) -> String {
    format!("unity/{}.shader", port::pascal_case(&c.name))
}

pub fn write(c: &Composed, layout: &Layout, hlsl: &str, options: &Options) -> Result<Vec<OutputFile>> {
    let naga = port::naga_hlsl(c, layout, hlsl, "unity")?;
    let shader = shader_text(c, layout, options, &naga)?;
    let readme = readme_text(c, layout, options)?;
    Ok(vec![
        OutputFile::new(shader_file(c), shader.into_bytes()),
        OutputFile::new("unity/README.md".to_owned(), readme.into_bytes()),
    ])
}

/// With `resolution: Half` the AO pass and the blur read the half-size G-buffer through
/// depth_tex, normal_tex and color_tex, which already hold ssaogen's encodings: those passes
/// #define this and read `_SsaoDepthHalf` and friends without decoding.
const HALF_INPUTS: &str = "SSAOGEN_HALF_INPUTS";

/// The Unity texture that holds a binding's half-size G-buffer texture, for half-size passes.
fn half_input(binding: &str) -> Option<&'static str> {
    match binding {
        BIND_DEPTH => Some("_SsaoDepthHalf"),
        BIND_NORMAL => Some("_SsaoNormalHalf"),
        BIND_COLOR => Some("_SsaoColorHalf"),
        _ => None,
    }
}

/// Whether a pass reads the half-size G-buffer through the full-size bindings.
fn reads_half_inputs(pass: &crate::reflection::Pass) -> bool {
    pass.reads.iter().any(|r| half_input(&r.binding).is_some() && r.texture.ends_with("_half"))
}

/// The HLSL shared by every pass: naga's, with Unity's resource declarations.
fn hlsl(c: &Composed, options: &Options, naga: &NagaHlsl) -> Result<String> {
    let half = c.variant.resolution() == crate::variant::Resolution::Half;
    let mut s = String::new();
    s.push_str("#include \"HLSLSupport.cginc\"\n#include \"UnityShaderVariables.cginc\"\n\n");
    s.push_str(&naga.head);
    s.push_str("// Resources under Unity's names; registers as in reflection.json.\n");
    if let Some((decl, _)) = &naga.uniform {
        s.push_str(&format!("cbuffer UnityPerMaterial {}\n{{\n", decl.register));
        for f in &naga.fields {
            s.push_str(&format!("    {} {};\n", f.hlsl_type, f.name));
        }
        s.push_str("};\n");
        s.push_str(&naga.params_shim());
    }
    let mut body = naga.body.clone();
    let mut loaders = String::new();
    for t in &naga.textures {
        let input = input(&t.name, options);
        if port::contains_word(&naga.head, &input.unity) || port::contains_word(&naga.body, &input.unity) {
            return Err(port::error(c, "unity", format!("`{}` is already a name in naga's HLSL", input.unity)));
        }
        let load = format!("{PREFIX}load_{}", t.name);
        let full_load =
            input.decode.map(str::to_owned).unwrap_or_else(|| format!("    return {}.Load(p);\n", input.unity));
        match half_input(&t.name).filter(|_| half) {
            Some(half_name) => {
                // One name for the texture the pass reads, whichever it is.
                let name = format!("{PREFIX}{}", t.name);
                s.push_str(&format!(
                    "#ifdef {HALF_INPUTS}\nTexture2D<float4> {half_name} {reg};\n#define {name} {half_name}\n\
                     #else\nTexture2D<float4> {unity} {reg};\n#define {name} {unity}\n#endif\n",
                    reg = t.register,
                    unity = input.unity,
                ));
                loaders.push_str(&format!(
                    "float4 {load}(int3 p)\n{{\n#ifdef {HALF_INPUTS}\n    return {half_name}.Load(p);\n#else\n{full_load}#endif\n}}\n\n"
                ));
                body = replace_word(&body, &format!("{}.Load(", t.name), &format!("{load}(")).0;
                body = replace_word(&body, &t.name, &name).0;
                continue;
            }
            None => {
                s.push_str(&format!("Texture2D<float4> {} {};\n", input.unity, t.register));
                if input.decode.is_some() {
                    loaders.push_str(&format!("float4 {load}(int3 p)\n{{\n{full_load}}}\n\n"));
                    body = replace_word(&body, &format!("{}.Load(", t.name), &format!("{load}(")).0;
                }
            }
        }
        body = replace_word(&body, &t.name, &input.unity).0;
    }
    s.push('\n');
    s.push_str(&loaders);
    s.push_str(&body);
    Ok(s)
}

fn shader_text(c: &Composed, layout: &Layout, options: &Options, naga: &NagaHlsl) -> Result<String> {
    let pascal = port::pascal_case(&c.name);
    let mut s = header::comment(&header::origin(c));
    s.push_str(&format!(
        "// naga's HLSL ({}.hlsl) with Unity's resource names. README.md says how to run the\n\
         // passes and what to bind; reflection.json has the full layout. The ssaogen_load_*\n\
         // functions decode Unity's textures into what naga's code expects:\n",
        c.name
    ));
    s.push_str(&header::comment(&header::conventions(c, super::Target::Unity)));
    s.push_str(&format!("Shader \"{}/{pascal}\"\n{{\n    Properties\n    {{\n", options.menu));
    for f in layout.uniform_block.iter().flat_map(|b| &b.fields) {
        let Some(default) = f.default else { continue };
        if let Some(doc) = &f.doc {
            s.push_str(&format!("        // {doc}\n"));
        }
        let kind = match (f.min, f.max) {
            (Some(min), Some(max)) => format!("Range({}, {})", port::number(min), port::number(max)),
            _ => "Float".to_owned(),
        };
        s.push_str(&format!(
            "        {} (\"{}\", {kind}) = {}\n",
            f.name,
            port::title_case(&f.name),
            port::number(default)
        ));
    }
    s.push_str("    }\n    SubShader\n    {\n        Cull Off ZWrite Off ZTest Always\n\n");
    let shared = hlsl(c, options, naga)?;
    let passes = reflection::passes(&PassGraph::of(&c.variant), layout);
    // HLSLINCLUDE goes in front of each pass's program, so a #define in the pass cannot reach
    // it: a variant whose passes read different textures through one binding (half
    // resolution) carries the code in each Pass instead, after the pass's #define.
    let per_pass = passes.iter().any(reads_half_inputs);
    if !per_pass {
        s.push_str("        HLSLINCLUDE\n");
        s.push_str(&shared);
        s.push_str("        ENDHLSL\n");
    }
    for pass in &passes {
        s.push_str(&format!(
            "\n        Pass\n        {{\n            Name \"{}\"\n            HLSLPROGRAM\n            \
             #pragma target 3.5\n            #pragma vertex {}\n            #pragma fragment {}\n",
            pass.name, pass.vertex, pass.fragment
        ));
        if per_pass {
            if reads_half_inputs(pass) {
                s.push_str(&format!("            #define {HALF_INPUTS} 1\n"));
            }
            s.push_str(&shared);
        }
        s.push_str("            ENDHLSL\n        }\n");
    }
    s.push_str("    }\n    Fallback Off\n}\n");
    Ok(s)
}

fn readme_text(c: &Composed, layout: &Layout, options: &Options) -> Result<String> {
    let r = reflection::build(c, layout, &[])?;
    let graph = PassGraph::of(&c.variant);
    let pascal = port::pascal_case(&c.name);
    let target = |texture: &str| graph.texture(texture).expect("every pass writes a texture of the graph");
    let mut s = format!(
        "# {pascal}.shader: ssaogen variant `{}` for Unity\n\n\
         Generated by ssaogen; do not edit. `{pascal}.shader` is naga's HLSL ({}.hlsl) in a\n\
         ShaderLab file: one Pass per ssaogen pass, in order. Every pass draws one fullscreen\n\
         triangle (the vertex shader makes it from `SV_VertexID`; `Graphics.Blit`'s quad works\n\
         too) and reads its inputs with `Load()` at `SV_Position`: no samplers, no UVs.\n\n",
        c.name, c.name
    );
    s.push_str("## Inputs\n\n| ssaogen binding | register | Unity texture | from |\n|---|---|---|---|\n");
    for b in &r.bindings {
        if b.kind != super::layout::BindingKind::Texture {
            continue;
        }
        let input = input(&b.name, options);
        s.push_str(&format!("| `{}` | {} | `{}` | {} |\n", b.name, b.hlsl.register, input.unity, input.source));
    }
    s.push_str(
        "\nThe uniform block is the material's `UnityPerMaterial` cbuffer. The knobs are material\n\
         properties (the Properties block, with their defaults). The two matrices are set by the\n\
         script, with the projection in ssaogen's convention: reversed-Z clip depth in [0, 1]\n\
         (1 = near) and y flipped as for rendering into a texture, which on D3D, Vulkan and Metal\n\
         is `GL.GetGPUProjectionMatrix(camera.projectionMatrix, true)`:\n\n\
         ```csharp\n\
         // z' = 0.5 w - 0.5 z: OpenGL's [-1, 1] (near = -1) to reversed [0, 1] (near = 1).\n\
         static readonly Matrix4x4 ReversedZ = new Matrix4x4(new Vector4(1, 0, 0, 0),\n    \
         new Vector4(0, 1, 0, 0), new Vector4(0, 0, -0.5f, 0), new Vector4(0, 0, 0.5f, 1));\n\
         Matrix4x4 proj = ReversedZ * Matrix4x4.Scale(new Vector3(1, -1, 1)) * camera.projectionMatrix;\n\
         material.SetMatrix(\"proj\", proj);\n\
         material.SetMatrix(\"inv_proj\", proj.inverse);\n\
         ```\n\n\
         View space is Unity's camera space (`camera.worldToCameraMatrix`: right-handed, looking\n\
         down -Z), so positions and the decoded normals agree.\n\n",
    );
    s.push_str("## Passes\n\n| Pass | Name | reads | writes | format | size |\n|---|---|---|---|---|---|\n");
    for (i, pass) in r.passes.iter().enumerate() {
        let reads: Vec<String> = pass
            .reads
            .iter()
            .map(|read| format!("`{}` = {}", unity_name(&read.binding, &read.texture, options), read.texture))
            .collect();
        let t = target(&pass.writes);
        s.push_str(&format!(
            "| {i} | `{}` | {} | {} | `{}` = `RenderTextureFormat.{}` | {} |\n",
            pass.name,
            reads.join(", "),
            pass.writes,
            t.format.name(),
            render_texture_format(t.format),
            t.resolution.describe()
        ));
    }
    s.push_str(&format!(
        "\n## Built-in pipeline: an image effect\n\n\
         Deferred rendering path (for `_CameraGBufferTexture2`), on the camera:\n\n\
         ```csharp\n\
         using UnityEngine;\n\n\
         [RequireComponent(typeof(Camera))]\n\
         public class {pascal}Ssao : MonoBehaviour\n\
         {{\n    \
             public Shader shader; // {menu}/{pascal}\n    \
             Material material;\n\n    \
             void OnEnable() => GetComponent<Camera>().depthTextureMode |= DepthTextureMode.Depth;\n\n    \
             void OnRenderImage(RenderTexture source, RenderTexture destination)\n    \
             {{\n        \
                 if (material == null) material = new Material(shader);\n        \
                 // proj and inv_proj as above.\n        \
                 int w = source.width, h = source.height;\n",
        menu = options.menu
    ));
    for (i, pass) in r.passes.iter().enumerate() {
        let t = target(&pass.writes);
        s.push_str(&format!(
            "        var {} = RenderTexture.GetTemporary({}, 0, RenderTextureFormat.{});\n",
            pass.writes,
            t.resolution.expression("w", "h"),
            render_texture_format(t.format)
        ));
        // What earlier passes wrote is bound by name; the G-buffer comes from the camera.
        for read in pass.reads.iter().filter(|read| graph.is_target(&read.texture)) {
            let name = unity_name(&read.binding, &read.texture, options);
            s.push_str(&format!("        material.SetTexture(\"{name}\", {});\n", read.texture));
        }
        s.push_str(&format!("        Graphics.Blit(source, {}, material, {i}); // {}\n", pass.writes, pass.name));
    }
    s.push_str(
        "        // The passes load at SV_Position, so copy to the screen with an ordinary Blit,\n        \
         // which flips where the platform needs it.\n",
    );
    if let Some(last) = r.passes.last() {
        s.push_str(&format!("        Graphics.Blit({}, destination);\n", last.writes));
    }
    for pass in &r.passes {
        s.push_str(&format!("        RenderTexture.ReleaseTemporary({});\n", pass.writes));
    }
    s.push_str("    }\n}\n```\n\n");
    s.push_str(&format!(
        "`Graphics.Blit(source, ...)` binds the camera color to `_MainTex` in every pass; passes\n\
         that do not read it ignore it.\n\n\
         ## URP: a renderer feature\n\n\
         A `ScriptableRendererFeature` adds one `ScriptableRenderPass` (e.g. at\n\
         `RenderPassEvent.BeforeRenderingPostProcessing`, with `ConfigureInput(ScriptableRenderPassInput.Depth\n\
         | ScriptableRenderPassInput.Normal)`) that, for each row of the table in order, allocates the\n\
         target with the format shown, sets `_MainTex` (and `{}`) with `cmd.SetGlobalTexture`,\n\
         sets the target and draws `cmd.DrawProcedural(Matrix4x4.identity, material, pass,\n\
         MeshTopology.Triangles, 3)`, then copies the last target back to the camera color.\n\
         URP names its normals `_CameraNormalsTexture` and stores world-space normals without the\n\
         `* 0.5 + 0.5` (octahedral-packed with accurate G-buffer normals): point\n\
         `{PREFIX}load_normal_tex` in the shader at it and drop the `* 2 - 1`.\n",
        options.ao_texture
    ));
    Ok(s)
}
