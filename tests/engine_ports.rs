//! The Unity and Unreal ports of every preset, as committed in generated/:
//! - the HLSL in each .shader (HLSLINCLUDE + each Pass's HLSLPROGRAM, as Unity joins them, with
//!   the stub includes in tests/engine_ports/unity/) and each .usf (with the stub Platform.ush
//!   in tests/engine_ports/unreal/) compiles with glslang's HLSL front end, passes spirv-val,
//!   and runs on lavapipe through the runner with the variant's reflection.json layout, giving
//!   the plain HLSL target's result on the same scene to within 1e-6;
//! - the Properties block and the Unreal parameter structs match reflection.json;
//! - no sampler anywhere; seed-crytek's files are snapshotted; write_dir handles subfolders.

use crate::common;

use std::path::{Path, PathBuf};

use ssaogen::emit::{self, Change, OutputFile};
use ssaogen::gpu::{self, Api, Gpu, Inputs, Language, Reflection, Rendered, Shaders};
use ssaogen::metrics;
use ssaogen::render::{self, Emitted, Gpus};
use ssaogen::scene::{GBuffer, Scene};
use ssaogen::tools;

/// The largest difference allowed between a port and the HLSL target. Both go through glslang
/// and lavapipe with the same arithmetic; the ports' decodes are exact on the inputs the test
/// gives them (see `unity_inputs`).
const MAX_ABS: f32 = 1e-6;

struct Preset {
    name: String,
    pascal: String,
    dir: PathBuf,
    reflection: serde_json::Value,
}

fn presets() -> Vec<Preset> {
    let root = common::root();
    common::files(&root.join("presets"), "ron")
        .iter()
        .map(|p| {
            let name = common::stem(p);
            let dir = root.join("generated").join(&name);
            let text = read(&dir.join("reflection.json"));
            let reflection = serde_json::from_str(&text).unwrap_or_else(|e| panic!("{name}: {e}"));
            let pascal = name.split('-').map(|w| w[..1].to_uppercase() + &w[1..]).collect::<String>();
            Preset { name, pascal, dir, reflection }
        })
        .collect()
}

fn read(path: &Path) -> String {
    std::fs::read_to_string(path)
        .unwrap_or_else(|e| panic!("{}: {e} (run `cargo run --release -- generate`)", path.display()))
}

fn arr<'a>(v: &'a serde_json::Value, key: &str) -> &'a Vec<serde_json::Value> {
    v[key].as_array().unwrap_or_else(|| panic!("reflection.json: `{key}` is not an array"))
}

fn str_of<'a>(v: &'a serde_json::Value, key: &str) -> &'a str {
    v[key].as_str().unwrap_or_else(|| panic!("reflection.json: `{key}` is not a string in {v}"))
}

fn uniform_fields(r: &serde_json::Value) -> Vec<serde_json::Value> {
    r["uniform_block"]["fields"].as_array().cloned().unwrap_or_default()
}

fn temp_dir(what: &str) -> tempfile::TempDir {
    tempfile::Builder::new().prefix(&format!("{what}-")).tempdir_in(env!("CARGO_TARGET_TMPDIR")).unwrap()
}

fn copy_fixtures(from: &Path, to: &Path) {
    for entry in std::fs::read_dir(from).unwrap() {
        let path = entry.unwrap().path();
        let target = to.join(path.file_name().unwrap());
        if path.is_dir() {
            std::fs::create_dir_all(&target).unwrap();
            copy_fixtures(&path, &target);
        } else {
            std::fs::copy(&path, &target).unwrap();
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Parsing the engine files

struct UnityPass {
    name: String,
    program: String,
    vertex: String,
    fragment: String,
}

struct UnityShader {
    properties: Vec<String>,
    include: String,
    passes: Vec<UnityPass>,
}

/// ShaderLab as far as the generated files use it: a Properties block, HLSLINCLUDE blocks and
/// Passes with a Name and an HLSLPROGRAM.
fn parse_unity(text: &str) -> UnityShader {
    let mut properties = Vec::new();
    let mut include = String::new();
    let mut passes: Vec<UnityPass> = Vec::new();
    let mut block: Option<&str> = None;
    let mut in_properties = false;
    for line in text.lines() {
        let t = line.trim();
        match block {
            Some(kind) if t == "ENDHLSL" => {
                assert!(kind == "include" || !passes.is_empty(), "HLSLPROGRAM outside a Pass");
                block = None;
            }
            Some("include") => {
                include.push_str(line);
                include.push('\n');
            }
            Some(_) => {
                let pass = passes.last_mut().unwrap();
                if let Some(v) = t.strip_prefix("#pragma vertex ") {
                    pass.vertex = v.trim().to_owned();
                }
                if let Some(f) = t.strip_prefix("#pragma fragment ") {
                    pass.fragment = f.trim().to_owned();
                }
                pass.program.push_str(line);
                pass.program.push('\n');
            }
            None => match t {
                "Properties" => in_properties = true,
                "}" if in_properties => in_properties = false,
                "HLSLINCLUDE" => block = Some("include"),
                "HLSLPROGRAM" => block = Some("program"),
                "Pass" => passes.push(UnityPass {
                    name: String::new(),
                    program: String::new(),
                    vertex: String::new(),
                    fragment: String::new(),
                }),
                _ if in_properties && t != "{" && !t.starts_with("//") => properties.push(t.to_owned()),
                _ => {
                    if let Some(name) = t.strip_prefix("Name \"").and_then(|n| n.strip_suffix('"')) {
                        passes.last_mut().expect("Name outside a Pass").name = name.to_owned();
                    }
                }
            },
        }
    }
    assert!(block.is_none(), "unterminated HLSL block");
    UnityShader { properties, include, passes }
}

/// `radius ("Radius", Range(0.0001, 10000)) = 0.5` -> (name, min, max, default);
/// `x ("X", Float) = 1` -> (name, None, None, default).
fn parse_property(line: &str) -> (String, Option<f32>, Option<f32>, f32) {
    let (name, rest) = line.split_once(" (\"").unwrap_or_else(|| panic!("property `{line}`"));
    let (_display, rest) = rest.split_once("\", ").unwrap_or_else(|| panic!("property `{line}`"));
    let (kind, default) = rest.rsplit_once(") = ").unwrap_or_else(|| panic!("property `{line}`"));
    let default: f32 = default.trim().parse().unwrap_or_else(|e| panic!("property `{line}`: {e}"));
    if kind == "Float" {
        return (name.to_owned(), None, None, default);
    }
    let range = kind
        .strip_prefix("Range(")
        .and_then(|r| r.strip_suffix(')'))
        .unwrap_or_else(|| panic!("property `{line}`: neither Range(min, max) nor Float"));
    let (min, max) = range.split_once(", ").unwrap();
    (name.to_owned(), Some(min.parse().unwrap()), Some(max.parse().unwrap()), default)
}

struct UnrealShader {
    class: String,
    /// (macro, type, name) in declaration order.
    parameters: Vec<(String, String, String)>,
}

/// The classes of an Unreal header and their FParameters, plus its IMPLEMENT_GLOBAL_SHADER
/// lines as (class, virtual path, entry, frequency).
fn parse_unreal_header(text: &str) -> (Vec<UnrealShader>, Vec<[String; 4]>) {
    let mut shaders: Vec<UnrealShader> = Vec::new();
    let mut implements = Vec::new();
    let mut in_struct = false;
    for line in text.lines() {
        let t = line.trim();
        if let Some(rest) = t.strip_prefix("class ") {
            let class = rest.split_whitespace().next().unwrap().to_owned();
            shaders.push(UnrealShader { class, parameters: Vec::new() });
        } else if t == "BEGIN_SHADER_PARAMETER_STRUCT(FParameters, )" {
            in_struct = true;
        } else if t == "END_SHADER_PARAMETER_STRUCT()" {
            in_struct = false;
        } else if in_struct {
            let code = t.split("//").next().unwrap().trim();
            if code == "RENDER_TARGET_BINDING_SLOTS()" {
                shaders.last_mut().unwrap().parameters.push((
                    "RENDER_TARGET_BINDING_SLOTS".into(),
                    String::new(),
                    String::new(),
                ));
                continue;
            }
            let (mac, args) = code.split_once('(').unwrap_or_else(|| panic!("parameter `{t}`"));
            let args = args.strip_suffix(')').unwrap_or_else(|| panic!("parameter `{t}`"));
            let (ty, name) = args.split_once(", ").unwrap_or_else(|| panic!("parameter `{t}`"));
            shaders.last_mut().unwrap().parameters.push((mac.to_owned(), ty.to_owned(), name.to_owned()));
        } else if let Some(args) = t.strip_prefix("IMPLEMENT_GLOBAL_SHADER(").and_then(|a| a.strip_suffix(");")) {
            let parts: Vec<String> = args.split(", ").map(|p| p.trim_matches('"').to_owned()).collect();
            implements.push(parts.try_into().unwrap_or_else(|p| panic!("IMPLEMENT_GLOBAL_SHADER with {p:?}")));
        }
    }
    (shaders, implements)
}

// ---------------------------------------------------------------------------------------------
// Static checks

#[test]
fn every_preset_has_both_ports_and_no_samplers() {
    for p in presets() {
        for file in [
            format!("unity/{}.shader", p.pascal),
            "unity/README.md".to_owned(),
            format!("unreal/{}.usf", p.pascal),
            format!("unreal/{}Shaders.h", p.pascal),
        ] {
            let text = read(&p.dir.join(&file));
            if file.ends_with(".shader") || file.ends_with(".usf") {
                for banned in ["nagaSamplerHeap", "SamplerState", "sampler", ".Sample("] {
                    assert!(!text.contains(banned), "{}/{file} contains `{banned}`", p.name);
                }
            }
        }
    }
}

#[test]
fn unity_properties_cbuffer_and_passes_match_reflection() {
    for p in presets() {
        let r = &p.reflection;
        let text = read(&p.dir.join(format!("unity/{}.shader", p.pascal)));
        let shader = parse_unity(&text);
        let case = &p.name;

        // Properties: every knob (a field with a default), in order, with its range and default.
        let knobs: Vec<_> = uniform_fields(r).into_iter().filter(|f| !f["default"].is_null()).collect();
        let props: Vec<_> = shader.properties.iter().map(|l| parse_property(l)).collect();
        assert_eq!(
            props.iter().map(|p| p.0.as_str()).collect::<Vec<_>>(),
            knobs.iter().map(|f| str_of(f, "name")).collect::<Vec<_>>(),
            "{case}: Properties vs reflection.json knobs"
        );
        for ((name, min, max, default), f) in props.iter().zip(&knobs) {
            assert_eq!(str_of(f, "type"), "f32", "{case}: {name} is a Unity Float/Range but not f32");
            let json = |k: &str| f[k].as_f64().map(|v| v as f32);
            assert_eq!(Some(*default), json("default"), "{case}: default of {name}");
            assert_eq!((*min, *max), (json("min"), json("max")), "{case}: range of {name}");
        }

        // The shared code: HLSLINCLUDE, or in every Pass where passes #define what they read.
        let code = if shader.include.trim().is_empty() {
            shader.passes.iter().map(|p| p.program.as_str()).collect::<String>()
        } else {
            shader.include.clone()
        };
        // The cbuffer holds every field, in order, under its own name (properties bind by name).
        let cbuffer = code
            .split("cbuffer UnityPerMaterial : register(b0)\n{\n")
            .nth(1)
            .and_then(|rest| rest.split("};").next())
            .unwrap_or_else(|| panic!("{case}: no UnityPerMaterial cbuffer at b0"));
        let members: Vec<(String, String)> = cbuffer
            .lines()
            .map(|l| {
                let l = l.trim().strip_suffix(';').unwrap();
                let (ty, name) = l.rsplit_once(' ').unwrap();
                (ty.to_owned(), name.to_owned())
            })
            .collect();
        let expected: Vec<(String, String)> = uniform_fields(r)
            .iter()
            .map(|f| {
                let ty = match str_of(f, "type") {
                    "f32" => "float",
                    "mat4x4<f32>" => "row_major float4x4",
                    other => panic!("{case}: field type {other}"),
                };
                (ty.to_owned(), str_of(f, "name").to_owned())
            })
            .collect();
        assert_eq!(members, expected, "{case}: UnityPerMaterial vs reflection.json uniform_block");

        // One Pass per ssaogen pass, in order, with its entry points.
        let passes = arr(r, "passes");
        assert_eq!(shader.passes.len(), passes.len(), "{case}: pass count");
        for (up, rp) in shader.passes.iter().zip(passes) {
            assert_eq!(up.name, str_of(rp, "name"), "{case}: pass order");
            assert_eq!(up.vertex, str_of(rp, "vertex"), "{case}: pass {}", up.name);
            assert_eq!(up.fragment, str_of(rp, "fragment"), "{case}: pass {}", up.name);
        }

        // Unity's texture names, at reflection.json's registers.
        for b in arr(r, "bindings").iter().filter(|b| b["kind"] == "texture") {
            let unity = match str_of(b, "name") {
                "depth_tex" => "_CameraDepthTexture",
                "normal_tex" => "_CameraGBufferTexture2",
                "color_tex" => "_MainTex",
                "ao_tex" => "_AOTex",
                "half_depth_tex" => "_HalfDepthTex",
                "half_normal_tex" => "_HalfNormalTex",
                other => panic!("{case}: no Unity name for binding {other}"),
            };
            let decl = format!("Texture2D<float4> {unity} : register({});", str_of(&b["hlsl"], "register"));
            assert!(code.contains(&decl), "{case}: missing `{decl}`");
            assert!(!ssaogen_word(&code, str_of(b, "name")), "{case}: naga's name {} left", b["name"]);
        }
        if code.contains("_CameraDepthTexture") {
            assert!(
                code.contains("#if !defined(UNITY_REVERSED_Z)\n    d = 1.0 - d;\n#endif"),
                "{case}: depth conversion"
            );
        }
    }
}

/// Whether `word` occurs as an identifier.
fn ssaogen_word(text: &str, word: &str) -> bool {
    text.match_indices(word).any(|(i, _)| {
        let before = text[..i].chars().next_back();
        let after = text[i + word.len()..].chars().next();
        let ident = |c: char| c.is_ascii_alphanumeric() || c == '_';
        !before.is_some_and(|b| ident(b) || b == '.') && !after.is_some_and(ident)
    })
}

/// reflection.json's size class of a texture as the C# and the header spell it.
fn sizes_of(r: &serde_json::Value, texture: &str) -> (&'static str, &'static str) {
    let t = arr(r, "textures").iter().find(|t| str_of(t, "name") == texture).expect("a texture of reflection.json");
    match str_of(t, "resolution") {
        "full" => ("w, h", "w x h"),
        "half" => ("(w + 1) / 2, (h + 1) / 2", "ceil(w / 2) x ceil(h / 2)"),
        other => panic!("resolution {other}"),
    }
}

/// The Unity C# and the Unreal header read back: the passes in order, each target's size, and
/// every texture an earlier pass wrote bound before the pass that reads it, as reflection.json
/// says (the half-resolution glue used to allocate every target at full size).
#[test]
fn engine_glue_runs_the_passes_of_reflection() {
    for p in presets() {
        let r = &p.reflection;
        let case = &p.name;
        let passes = arr(r, "passes");
        let targets: Vec<&str> = passes.iter().map(|p| str_of(p, "writes")).collect();
        let readme = read(&p.dir.join("unity/README.md"));
        let csharp = readme
            .split("```csharp\nusing UnityEngine;")
            .nth(1)
            .and_then(|s| s.split("```").next())
            .unwrap_or_else(|| panic!("{case}: no C# script"));
        let mut bound: Vec<(String, String)> = Vec::new();
        let mut blits = 0;
        for line in csharp.lines().map(str::trim) {
            if let Some(rest) = line.strip_prefix("var ") {
                let (name, call) =
                    rest.split_once(" = RenderTexture.GetTemporary(").unwrap_or_else(|| panic!("{case}: {line}"));
                let size = call.rsplit_once(", 0, RenderTextureFormat.").unwrap().0;
                assert_eq!(size, sizes_of(r, name).0, "{case}: Unity allocates {name} at ({size})");
            } else if let Some(rest) = line.strip_prefix("material.SetTexture(\"") {
                let (unity, texture) = rest.strip_suffix(");").unwrap().split_once("\", ").unwrap();
                bound.retain(|(u, _)| u != unity);
                bound.push((unity.to_owned(), texture.to_owned()));
            } else if let Some(rest) = line.strip_prefix("Graphics.Blit(source, ") {
                let (target, index) = rest.split_once(", material, ").unwrap();
                let index: usize = index.split(')').next().unwrap().parse().unwrap();
                assert_eq!((index, target), (blits, targets[blits]), "{case}: Blit order");
                for read in arr(&passes[index], "reads") {
                    let texture = str_of(read, "texture");
                    if targets.contains(&texture) {
                        assert!(
                            bound.iter().any(|(_, t)| t == texture),
                            "{case}: pass {index} reads {texture}, which the C# never binds before it"
                        );
                    }
                }
                blits += 1;
            }
        }
        assert_eq!(blits, passes.len(), "{case}: one Blit per pass");

        let header = read(&p.dir.join(format!("unreal/{}Shaders.h", p.pascal)));
        let comments: Vec<&str> = header.lines().filter(|l| l.starts_with("// Pass `")).collect();
        assert_eq!(comments.len(), passes.len(), "{case}: one Unreal pass class per pass");
        for (line, pass) in comments.iter().zip(passes) {
            let (name, target) = (str_of(pass, "name"), str_of(pass, "writes"));
            let want = format!("// Pass `{name}`: writes {target} (");
            assert!(line.starts_with(&want), "{case}: `{line}` should start with `{want}`");
            assert!(line.ends_with(&format!(", {}).", sizes_of(r, target).1)), "{case}: size of {target} in `{line}`");
        }
    }
}

#[test]
fn unreal_parameter_structs_match_reflection() {
    for p in presets() {
        let r = &p.reflection;
        let case = &p.name;
        let header = read(&p.dir.join(format!("unreal/{}Shaders.h", p.pascal)));
        let usf = read(&p.dir.join(format!("unreal/{}.usf", p.pascal)));
        let (shaders, implements) = parse_unreal_header(&header);
        let passes = arr(r, "passes");
        let ps: Vec<_> = shaders.iter().filter(|s| s.class.ends_with("PS")).collect();
        assert_eq!(ps.len(), passes.len(), "{case}: one pixel shader per pass");
        let fields = uniform_fields(r);
        for (shader, pass) in ps.iter().zip(passes) {
            let mut expected: Vec<(String, String, String)> = fields
                .iter()
                .map(|f| {
                    let ty = match str_of(f, "type") {
                        "f32" => "float",
                        "mat4x4<f32>" => "FMatrix44f",
                        other => panic!("{case}: field type {other}"),
                    };
                    ("SHADER_PARAMETER".into(), ty.into(), str_of(f, "name").into())
                })
                .collect();
            for read in arr(pass, "reads") {
                expected.push((
                    "SHADER_PARAMETER_RDG_TEXTURE".into(),
                    "Texture2D".into(),
                    str_of(read, "binding").into(),
                ));
            }
            expected.push(("RENDER_TARGET_BINDING_SLOTS".into(), String::new(), String::new()));
            assert_eq!(shader.parameters, expected, "{case}: {} vs pass {}", shader.class, pass["name"]);
        }

        // The .usf declares the same parameters, loose, in order, and the textures at
        // reflection.json's registers.
        let fields_decl: String = fields
            .iter()
            .map(|f| {
                let ty = if str_of(f, "type") == "f32" { "float" } else { "row_major float4x4" };
                format!("{ty} {};\n", str_of(f, "name"))
            })
            .collect();
        assert!(usf.contains(&fields_decl), "{case}: the .usf's loose parameters are not\n{fields_decl}");
        for b in arr(r, "bindings").iter().filter(|b| b["kind"] == "texture") {
            let decl =
                format!("Texture2D<float4> {} : register({});", str_of(b, "name"), str_of(&b["hlsl"], "register"));
            assert!(usf.contains(&decl), "{case}: missing `{decl}`");
        }
        assert!(usf.contains("#include \"/Engine/Public/Platform.ush\"\n"), "{case}: Platform.ush");

        // IMPLEMENT_GLOBAL_SHADER names this .usf and an entry point it defines, per class.
        assert_eq!(implements.len(), shaders.len(), "{case}: one IMPLEMENT_GLOBAL_SHADER per class");
        for ([class, path, entry, frequency], shader) in implements.iter().zip(&shaders) {
            assert_eq!(class, &shader.class, "{case}");
            assert!(path.ends_with(&format!("/{}.usf", p.pascal)), "{case}: {path}");
            let want = if class.ends_with("VS") { "SF_Vertex" } else { "SF_Pixel" };
            assert_eq!(frequency, want, "{case}: {class}");
            assert!(usf.lines().any(|l| l.contains(&format!(" {entry}("))), "{case}: no entry {entry} in the .usf");
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Running the ports on lavapipe

fn stage(reflection_stage: &str) -> &'static str {
    if reflection_stage == "vertex" {
        "vert"
    } else {
        "frag"
    }
}

/// glslang -> spirv-val -> a passthrough module.
fn compile(gpu: &Gpu, file: &Path, entry: &str, stage: &str) -> wgpu::ShaderModule {
    let out = file.with_extension(format!("{entry}.spv"));
    tools::compile_hlsl(file, entry, stage, &out).unwrap_or_else(|e| panic!("{e}"));
    tools::check_spirv(&out).unwrap_or_else(|e| panic!("{e}"));
    let bytes = std::fs::read(&out).unwrap();
    gpu::spirv::passthrough(gpu, &out, &bytes, std::iter::once(entry)).unwrap_or_else(|e| panic!("{e}"))
}

/// Each Unity Pass as Unity compiles it: `#define SHADER_API_<api>`, the HLSLINCLUDE, then the
/// pass's HLSLPROGRAM, next to the stub includes.
fn unity_shaders(gpu: &Gpu, p: &Preset, api: &str, dir: &Path) -> Shaders {
    copy_fixtures(&common::root().join("tests/engine_ports/unity"), dir);
    let shader = parse_unity(&read(&p.dir.join(format!("unity/{}.shader", p.pascal))));
    let mut modules = std::collections::HashMap::new();
    for pass in &shader.passes {
        let file = dir.join(format!("{}.{api}.hlsl", pass.name));
        std::fs::write(&file, format!("#define SHADER_API_{api} 1\n{}{}", shader.include, pass.program)).unwrap();
        let vs = compile(gpu, &file, &pass.vertex, "vert");
        modules.entry(pass.vertex.clone()).or_insert((vs, pass.vertex.clone()));
        let fs = compile(gpu, &file, &pass.fragment, "frag");
        modules.insert(pass.fragment.clone(), (fs, pass.fragment.clone()));
    }
    Shaders { modules }
}

/// The .usf next to the stub /Engine/Public/Platform.ush, each entry point under the name its
/// IMPLEMENT_GLOBAL_SHADER line gives; ssaogen entry `e` runs Unreal's wrapper of it.
fn unreal_shaders(gpu: &Gpu, p: &Preset, layout: &Reflection, dir: &Path) -> Shaders {
    copy_fixtures(&common::root().join("tests/engine_ports/unreal"), dir);
    let file = dir.join(format!("{}.usf", p.pascal));
    std::fs::copy(p.dir.join(format!("unreal/{}.usf", p.pascal)), &file).unwrap();
    let (_, implements) = parse_unreal_header(&read(&p.dir.join(format!("unreal/{}Shaders.h", p.pascal))));
    let vs_entry = implements.iter().find(|i| i[3] == "SF_Vertex").map(|i| i[2].clone()).expect("a vertex shader");
    let ps_entries: Vec<String> = implements.iter().filter(|i| i[3] == "SF_Pixel").map(|i| i[2].clone()).collect();
    let mut modules = std::collections::HashMap::new();
    for (pass, ps) in layout.passes.iter().zip(&ps_entries) {
        modules.insert(pass.fragment.clone(), (compile(gpu, &file, ps, "frag"), ps.clone()));
    }
    for ep in layout.entry_points.iter().filter(|e| e.stage == "vertex") {
        modules.insert(ep.name.clone(), (compile(gpu, &file, &vs_entry, stage(&ep.stage)), vs_entry.clone()));
    }
    Shaders { modules }
}

/// The G-buffer in Unity's encodings, and the same data decoded the way the Unity shader does,
/// which the HLSL target gets. Normals: the stub's unity_WorldToCamera maps world to camera as
/// camera = (w.z, w.x, w.y), and ssaogen's view space is camera space with z negated; the
/// texture holds world * 0.5 + 0.5. Depth: as is where UNITY_REVERSED_Z, else 1 - depth, with
/// depth first rounded to d = 1 - (1 - d) so that the shader's 1 - (1 - d) gives d back exactly.
struct UnityInputs {
    depth: Vec<f32>,
    normal: Vec<[f32; 4]>,
    decoded_depth: Vec<f32>,
    decoded_normal: Vec<[f32; 4]>,
}

fn unity_inputs(g: &GBuffer, reversed_z: bool) -> UnityInputs {
    let decoded_depth: Vec<f32> = g.depth.iter().map(|&d| if reversed_z { d } else { 1.0 - (1.0 - d) }).collect();
    let depth = decoded_depth.iter().map(|&d| if reversed_z { d } else { 1.0 - d }).collect();
    let mut normal = Vec::with_capacity(g.normal.len());
    let mut decoded_normal = Vec::with_capacity(g.normal.len());
    for n in &g.normal {
        let camera = [n[0], n[1], -n[2]];
        let world = [camera[1], camera[2], camera[0]];
        let t = world.map(|w| w * 0.5 + 0.5);
        normal.push([t[0], t[1], t[2], 1.0]);
        let any = if t.iter().any(|&c| c != 0.0) { 1.0 } else { 0.0 };
        let w = t.map(|c| c * 2.0 - any);
        let camera = [w[2], w[0], w[1]];
        decoded_normal.push([camera[0], camera[1], -camera[2], 0.0]);
    }
    UnityInputs { depth, normal, decoded_depth, decoded_normal }
}

fn with<'a>(base: &Inputs<'a>, depth: &'a [f32], normal: &'a [[f32; 4]]) -> Inputs<'a> {
    Inputs {
        width: base.width,
        height: base.height,
        depth,
        normal,
        color: base.color,
        albedo: base.albedo,
        projection: base.projection,
        view: base.view,
        knobs: base.knobs.clone(),
    }
}

/// The largest difference of every image the runner reads back.
fn max_diff(a: &Rendered, b: &Rendered) -> f32 {
    let bleed = |r: &Rendered| r.bleed.iter().flat_map(|c| *c).collect::<Vec<f32>>();
    [
        metrics::diff(&a.ao_raw, &b.ao_raw),
        metrics::diff(&a.ao, &b.ao),
        metrics::diff(&bleed(a), &bleed(b)),
        metrics::diff_rgba(&a.final_color, &b.final_color),
    ]
    .iter()
    .map(|d| if d.nonfinite_mismatch > 0 { f32::INFINITY } else { d.max_abs })
    .fold(0.0, f32::max)
}

#[test]
fn unity_and_unreal_hlsl_run_on_lavapipe_like_the_hlsl_target() {
    let root = common::root();
    let gpus = Gpus::software();
    let vk = gpus.get(Api::Vulkan).unwrap_or_else(|e| panic!("{e}"));
    assert!(
        vk.adapter_name.contains("llvmpipe") || std::env::var("SSAOGEN_ADAPTER").is_ok(),
        "expected lavapipe, got {}",
        vk.adapter_name
    );
    let scene_path = root.join("scenes/cornell.ron");
    let scene = Scene::load(&scene_path).unwrap_or_else(|e| panic!("{e}"));
    let g = GBuffer::render(&scene);
    let base = render::inputs(&scene, &g, Default::default());
    let scratch = temp_dir("engine-ports");
    let mut report = String::new();
    let mut failures = Vec::new();
    for p in presets() {
        let emitted = Emitted::from_dir(&p.dir).unwrap_or_else(|e| panic!("{e}"));
        let layout = &emitted.layout;
        let plain = |inputs: &Inputs| {
            let mut r =
                render::run_languages(&gpus, &emitted, inputs, &[Language::Hlsl]).unwrap_or_else(|e| panic!("{e}"));
            r.remove(0).1
        };
        let dir = scratch.path().join(&p.name);
        std::fs::create_dir_all(&dir).unwrap();
        let mut check = |what: &str, port: Rendered, reference: &Rendered| {
            let d = max_diff(&port, reference);
            // A port that reads nothing, or the wrong texture, would still be close on sky
            // pixels: make sure the scene gives it something to get wrong.
            let occluded = reference.ao_raw.iter().filter(|&&a| a > 0.01).count();
            report.push_str(&format!("{}/{what}: max |diff| {d:.3e} vs hlsl ({occluded} occluded pixels)\n", p.name));
            let has_ao = layout.passes.iter().any(|pass| pass.name == "ao");
            if d.is_nan() || d > MAX_ABS || (has_ao && occluded == 0) {
                failures.push(format!(
                    "{}/{what}: max |diff| {d:.3e} (allowed {MAX_ABS:e}), {occluded} occluded pixels",
                    p.name
                ));
            }
        };

        let reference = plain(&base);
        let shaders = unreal_shaders(vk, &p, layout, &dir);
        check("unreal", gpu::run(vk, &shaders, layout, &base).unwrap_or_else(|e| panic!("{e}")), &reference);

        for (api, reversed_z) in [("VULKAN", true), ("GLCORE", false)] {
            let u = unity_inputs(&g, reversed_z);
            let reference = plain(&with(&base, &u.decoded_depth, &u.decoded_normal));
            let shaders = unity_shaders(vk, &p, api, &dir);
            let rendered =
                gpu::run(vk, &shaders, layout, &with(&base, &u.depth, &u.normal)).unwrap_or_else(|e| panic!("{e}"));
            check(&format!("unity-{api}"), rendered, &reference);
        }
    }
    println!("{report}");
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// The test's Unity inputs really differ from ssaogen's (so the decodes are exercised), and the
/// shader without its decodes would be wrong: feeding the encoded textures to the plain HLSL
/// target must change the AO a lot.
#[test]
fn unity_encodings_matter() {
    let root = common::root();
    let scene = Scene::load(&root.join("scenes/cornell.ron")).unwrap_or_else(|e| panic!("{e}"));
    let g = GBuffer::render(&scene);
    let base = render::inputs(&scene, &g, Default::default());
    let gpus = Gpus::software();
    let p = presets().into_iter().find(|p| p.name == "high").expect("preset high");
    let emitted = Emitted::from_dir(&p.dir).unwrap();
    let u = unity_inputs(&g, false);
    let run = |inputs: &Inputs| render::run_languages(&gpus, &emitted, inputs, &[Language::Hlsl]).unwrap().remove(0).1;
    let decoded = run(&with(&base, &u.decoded_depth, &u.decoded_normal));
    let encoded = run(&with(&base, &u.depth, &u.normal));
    let d = metrics::diff(&decoded.ao_raw, &encoded.ao_raw);
    assert!(
        d.mean_abs > 1e-2,
        "encoded inputs barely change the AO ({d:?}): the test would not catch a missing decode"
    );
}

// ---------------------------------------------------------------------------------------------
// Snapshots and subfolders

#[test]
fn seed_crytek_port_snapshots() {
    let ctx = ssaogen::context::Context::new(None, None);
    let named = ctx.variants(&["seed-crytek".to_owned()]).unwrap_or_else(|e| panic!("{e}")).remove(0);
    let composed = ctx.composer.compose(&named).unwrap_or_else(|e| panic!("{e}"));
    let files = emit::emit(&composed).unwrap_or_else(|e| panic!("{e}"));
    for name in ["unity/SeedCrytek.shader", "unity/README.md", "unreal/SeedCrytek.usf", "unreal/SeedCrytekShaders.h"] {
        let file = files.iter().find(|f| f.name == name).unwrap_or_else(|| panic!("emit writes {name}"));
        let text = std::str::from_utf8(&file.bytes).unwrap();
        insta::assert_snapshot!(format!("seed-crytek__{}", name.replace('/', "__")), text);
    }
}

#[test]
fn write_dir_handles_subfolders() {
    let dir = temp_dir("write-dir");
    let root = dir.path().join("variant");
    let file = |name: &str, text: &str| OutputFile::new(name.to_owned(), text.as_bytes().to_vec());
    let files = vec![file("a.txt", "a"), file("unity/A.shader", "shader"), file("unreal/deep/A.usf", "usf")];
    let changes = emit::write_dir(&root, &files).unwrap();
    assert_eq!(changes.len(), 4, "three files and the manifest: {changes:?}");
    assert_eq!(std::fs::read_to_string(root.join("unreal/deep/A.usf")).unwrap(), "usf");
    assert!(emit::diff_dir(&root, &files).unwrap().is_empty(), "a fresh folder shows no changes");

    // Fewer files next time: the ones the manifest listed go, with the folders they emptied.
    std::fs::write(root.join("unity/A.shader"), "edited").unwrap();
    let fewer = vec![file("a.txt", "a"), file("unity/A.shader", "shader")];
    let changes = emit::diff_dir(&root, &fewer).unwrap();
    let expected = vec![
        Change::Modified(root.join("unity/A.shader")),
        Change::Modified(root.join(emit::MANIFEST)),
        Change::Stale(root.join("unreal/deep/A.usf")),
    ];
    assert_eq!(changes, expected);
    assert_eq!(emit::write_dir(&root, &fewer).unwrap(), expected);
    assert_eq!(std::fs::read_to_string(root.join("unity/A.shader")).unwrap(), "shader");
    assert!(!root.join("unreal").exists(), "stale files and emptied folders go");
    assert!(emit::diff_dir(&root, &fewer).unwrap().is_empty());

    // A file ssaogen did not write makes the folder not ssaogen's: refused, left as it is.
    std::fs::write(root.join("unity/Mine.cs"), "mine").unwrap();
    assert!(emit::write_dir(&root, &files).unwrap_err().is_bad_input());
    assert_eq!(std::fs::read_to_string(root.join("unity/Mine.cs")).unwrap(), "mine");
    assert!(!root.join("unreal").exists());
}
