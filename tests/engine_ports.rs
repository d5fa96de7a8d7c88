//! The Unity and Unreal ports of every preset, as committed in generated/:
//! - the HLSL in each .shader (HLSLINCLUDE + each Pass's HLSLPROGRAM, as Unity joins them, with
//!   the stub includes in tests/engine_ports/unity/) and each .usf (with the stub Platform.ush
//!   in tests/engine_ports/unreal/) compiles with glslang's HLSL front end, passes spirv-val,
//!   and runs on lavapipe through the runner with the variant's reflection.json layout, giving
//!   the plain HLSL target's result on the same scene to within 1e-6;
//! - the Properties block and the Unreal parameter structs match reflection.json;
//! - the integration files (Unity's renderer feature, Unreal's view extension) read back run
//!   reflection.json's passes in order, at its target sizes, binding what it says, and the C#
//!   compiles with Mono's mcs against tests/engine_ports/unity_api/UnityApi.cs;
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

impl Preset {
    fn usf(&self) -> PathBuf {
        self.dir.join(format!("unreal/Shaders/{}.usf", self.pascal))
    }
    fn unreal_source(&self, file: &str) -> PathBuf {
        self.dir.join(format!("unreal/Source/Ssaogen{}/{file}", self.pascal))
    }
    fn unreal_header(&self) -> PathBuf {
        self.unreal_source(&format!("Public/{}Shaders.h", self.pascal))
    }
    fn unreal_module(&self) -> PathBuf {
        self.unreal_source(&format!("Private/Ssaogen{}Module.cpp", self.pascal))
    }
    fn unreal_extension(&self) -> PathBuf {
        self.unreal_source(&format!("Private/{}ViewExtension.cpp", self.pascal))
    }
    fn unity_feature(&self) -> PathBuf {
        self.dir.join(format!("unity/{}Feature.cs", self.pascal))
    }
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
        for path in [
            p.dir.join(format!("unity/{}.shader", p.pascal)),
            p.dir.join("unity/README.md"),
            p.unity_feature(),
            p.usf(),
            p.dir.join(format!("unreal/Shaders/{}Engine.usf", p.pascal)),
            p.unreal_header(),
            p.unreal_module(),
            p.unreal_extension(),
            p.unreal_source(&format!("Private/{}ViewExtension.h", p.pascal)),
            p.unreal_source(&format!("Ssaogen{}.Build.cs", p.pascal)),
            p.dir.join(format!("unreal/Ssaogen{}.uplugin", p.pascal)),
        ] {
            let text = read(&path);
            let file = path.strip_prefix(&p.dir).unwrap().display().to_string();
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
                "normal_tex" => "_CameraNormalsTexture",
                "color_tex" => "_MainTex",
                "ao_tex" => "_AOTex",
                "reduced_depth_tex" => "_ReducedDepthTex",
                "reduced_normal_tex" => "_ReducedNormalTex",
                "planes_tex" => "_PlanesTex",
                "ao_rows_tex" => "_AoRowsTex",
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

/// reflection.json's size class of a texture as the C# (w, h) and the C++ (W, H) spell it.
fn size_of(r: &serde_json::Value, texture: &str, w: &str, h: &str) -> String {
    let t = arr(r, "textures").iter().find(|t| str_of(t, "name") == texture).expect("a texture of reflection.json");
    let class = str_of(t, "resolution");
    let divisors = &r["host"]["resolutions"]["divisors"][class];
    let d = |axis: usize| divisors[axis].as_u64().unwrap_or_else(|| panic!("resolution {class}: no divisors"));
    // Integer ceil(v / d), as an engine writes it.
    let axis = |v: &str, d: u64| if d == 1 { v.to_owned() } else { format!("({v} + {}) / {d}", d - 1) };
    format!("{}, {}", axis(w, d(0)), axis(h, d(1)))
}

/// One pass as an integration file runs it: (index, name, target, [(binding or property, texture)]).
type GluePass = (usize, String, String, Vec<(String, String)>);

/// The targets (name -> size) and passes of a renderer feature: the lines
/// `TextureHandle <t> = CreateTarget(renderGraph, "<t>", <size>, GraphicsFormat.<f>);` and
/// `AddPass(renderGraph, <i>, "<pass>", <target>, new int[] { Ids.<p>, .. }, new TextureHandle[] { <t>, .. }, frame, <publish>);`.
fn parse_unity_feature(text: &str) -> (Vec<(String, String, String)>, Vec<GluePass>, Vec<bool>) {
    let mut targets = Vec::new();
    let mut passes = Vec::new();
    let mut publish = Vec::new();
    for line in text.lines().map(str::trim) {
        if let Some(rest) = line.strip_prefix("TextureHandle ").filter(|l| l.contains("= CreateTarget(")) {
            let (name, call) = rest.split_once(" = CreateTarget(renderGraph, \"").unwrap_or_else(|| panic!("{line}"));
            let (quoted, rest) = call.split_once("\", ").unwrap();
            assert_eq!(quoted, name, "{line}");
            let (size, format) = rest.rsplit_once(", GraphicsFormat.").unwrap();
            targets.push((name.to_owned(), size.to_owned(), format.trim_end_matches(");").to_owned()));
        } else if let Some(rest) = line.strip_prefix("AddPass(renderGraph, ") {
            let (index, rest) = rest.split_once(", \"").unwrap();
            let (name, rest) = rest.split_once("\", ").unwrap();
            let (target, rest) = rest.split_once(", new int[] { ").unwrap();
            let (ids, rest) = rest.split_once(" }, new TextureHandle[] { ").unwrap();
            let (textures, rest) = rest.split_once(" }, frame, ").unwrap();
            let ids = ids.split(", ").map(|i| i.strip_prefix("Ids.").unwrap_or_else(|| panic!("{line}")).to_owned());
            let reads = ids.zip(textures.split(", ").map(str::to_owned)).collect();
            passes.push((index.parse().unwrap(), name.to_owned(), target.to_owned(), reads));
            publish.push(rest.trim_end_matches(");") == "true");
        }
    }
    (targets, passes, publish)
}

/// The same for a view extension: `FRDGTextureRef <t> = CreateTarget(GraphBuilder, TEXT("ssaogen.<t>"),
/// FIntPoint(<size>), <format>);`, then per pass `// Pass <i>: <name>`, `P-><binding> = <t>;` lines and
/// `AddSsaoPass<..>(.., TEXT("ssaogen.<name>"), P, <target>);`.
fn parse_unreal_extension(text: &str) -> (Vec<(String, String, String)>, Vec<GluePass>) {
    let mut targets = Vec::new();
    let mut passes: Vec<GluePass> = Vec::new();
    let mut in_pass = false;
    for line in text.lines().map(str::trim) {
        if let Some(rest) = line.strip_prefix("FRDGTextureRef ").filter(|l| l.contains("= CreateTarget(")) {
            let (name, rest) = rest.split_once(" = CreateTarget(GraphBuilder, TEXT(\"ssaogen.").unwrap();
            let (quoted, rest) = rest.split_once("\"), FIntPoint(").unwrap();
            let (size, format) = rest.rsplit_once("), ").unwrap();
            if quoted != "normal" {
                assert_eq!(quoted, name, "{line}");
                targets.push((name.to_owned(), size.to_owned(), format.trim_end_matches(");").to_owned()));
            }
        } else if let Some(rest) = line.strip_prefix("// Pass ") {
            let (index, name) = rest.split_once(": ").unwrap();
            passes.push((index.parse().unwrap(), name.to_owned(), String::new(), Vec::new()));
            in_pass = true;
        } else if in_pass && line.starts_with("P->") {
            let (binding, texture) = line[3..].trim_end_matches(';').split_once(" = ").unwrap();
            passes.last_mut().unwrap().3.push((binding.to_owned(), texture.to_owned()));
        } else if in_pass && line.starts_with("AddSsaoPass<") {
            let (_, rest) = line.split_once("TEXT(\"ssaogen.").unwrap();
            let (name, rest) = rest.split_once("\"), P, ").unwrap();
            let pass = passes.last_mut().unwrap();
            assert_eq!(name, pass.1, "{line}");
            pass.2 = rest.trim_end_matches(");").to_owned();
            in_pass = false;
        }
    }
    (targets, passes)
}

/// The Unity renderer feature and the Unreal view extension read back: the passes in
/// reflection.json's order, each writing its target, every target allocated once at its size
/// (half resolution included) before the passes, and each pass binding exactly the textures
/// reflection.json says it reads (Unity: under the .shader's property names).
#[test]
fn integration_files_run_the_passes_of_reflection() {
    for p in presets() {
        let r = &p.reflection;
        let case = &p.name;
        let passes = arr(r, "passes");
        let expected_targets: Vec<String> = passes.iter().map(|p| str_of(p, "writes").to_owned()).collect();
        let shader = read(&p.dir.join(format!("unity/{}.shader", p.pascal)));

        let (targets, glue, publish) = parse_unity_feature(&read(&p.unity_feature()));
        let (extension_targets, extension_glue) = parse_unreal_extension(&read(&p.unreal_extension()));
        for (engine, targets, glue, w, h) in
            [("unity", &targets, &glue, "w", "h"), ("unreal", &extension_targets, &extension_glue, "W", "H")]
        {
            let names: Vec<&String> = targets.iter().map(|t| &t.0).collect();
            assert_eq!(names, expected_targets.iter().collect::<Vec<_>>(), "{case}/{engine}: targets");
            for (name, size, _) in targets.iter() {
                assert_eq!(size, &size_of(r, name, w, h), "{case}/{engine}: size of {name}");
            }
            assert_eq!(glue.len(), passes.len(), "{case}/{engine}: pass count");
            for (i, ((index, name, target, reads), rp)) in glue.iter().zip(passes).enumerate() {
                assert_eq!(
                    (*index, name.as_str(), target.as_str()),
                    (i, str_of(rp, "name"), str_of(rp, "writes")),
                    "{case}/{engine}: pass {i}"
                );
                let want: Vec<(&str, &str)> =
                    arr(rp, "reads").iter().map(|x| (str_of(x, "binding"), str_of(x, "texture"))).collect();
                assert_eq!(
                    reads.len(),
                    want.len(),
                    "{case}/{engine}: pass {name} binds {reads:?}, reflection.json {want:?}"
                );
                for ((bound, texture), (binding, want_texture)) in reads.iter().zip(&want) {
                    assert_eq!(texture, want_texture, "{case}/{engine}: pass {name}, {binding}");
                    if engine == "unreal" {
                        assert_eq!(bound, binding, "{case}/unreal: pass {name}");
                    } else {
                        // The property is the one the .shader declares at the binding's register.
                        let b = arr(r, "bindings").iter().find(|b| str_of(b, "name") == *binding).unwrap();
                        let decl = format!("Texture2D<float4> {bound} : register({});", str_of(&b["hlsl"], "register"));
                        assert!(
                            shader.contains(&decl),
                            "{case}/unity: pass {name} sets {bound}, the .shader has no `{decl}`"
                        );
                    }
                }
            }
        }
        // Formats: Unity's GraphicsFormat / Unreal's EPixelFormat of reflection.json's format.
        for ((name, _, unity), (_, _, unreal)) in targets.iter().zip(&extension_targets) {
            let t = arr(r, "textures").iter().find(|t| str_of(t, "name") == name).unwrap();
            let (u, ue) = match str_of(t, "format") {
                "r32float" => ("R32_SFloat", "PF_R32_FLOAT"),
                "rg32float" => ("R32G32_SFloat", "PF_G32R32F"),
                "rgba32float" => ("R32G32B32A32_SFloat", "PF_A32B32G32R32F"),
                other => panic!("{case}: a target of format {other}: add it here"),
            };
            assert_eq!((unity.as_str(), unreal.as_str()), (u, ue), "{case}: format of {name}");
        }
        // The hand-over: the visibility is published as URP's SSAO texture by the last pass;
        // a composite replaces the camera color.
        let feature = read(&p.unity_feature());
        match (r["results"]["visibility"].as_str(), r["results"]["final_color"].as_str()) {
            (Some(_), _) => {
                assert_eq!(publish.iter().filter(|&&b| b).count(), 1, "{case}: one pass publishes the AO");
                assert_eq!(publish.last(), Some(&true), "{case}: the last pass publishes the AO");
                assert!(
                    feature.contains("SetGlobalTextureAfterPass(target, Ids._ScreenSpaceOcclusionTexture)"),
                    "{case}"
                );
            }
            (None, Some(final_color)) => {
                assert!(publish.iter().all(|b| !b), "{case}: a composite publishes no AO");
                assert!(feature.contains(&format!("resources.cameraColor = {final_color};")), "{case}");
            }
            (None, None) => panic!("{case}: no result"),
        }
    }
}

/// The same files for variants with an engine profile: the Unity profile's feature binds URP's
/// normals as they are (no rotation in the shader) and hands over the visibility; the Unreal
/// profile's extension binds GBufferA as it is and multiplies the visibility into GBufferC.a.
#[test]
fn profile_variants_bind_the_engine_textures_as_they_are() {
    let ctx = ssaogen::context::Context::new(None, None);
    for (profile, engine) in [("UnityUrp", "unity"), ("Unreal5", "unreal")] {
        let text = format!("(profile: {profile}, ao: Horizon(slices: 3, steps: 3), noise: Rotation4x4, blur: Box4x4)");
        let dir = temp_dir("profile-variant");
        let path = dir.path().join(format!("{engine}-profile.ron"));
        std::fs::write(&path, text).unwrap();
        let named = ctx.variants(&[path.display().to_string()]).unwrap_or_else(|e| panic!("{e}")).remove(0);
        let composed = ctx.composer.compose(&named).unwrap_or_else(|e| panic!("{e}"));
        let files = emit::emit(&composed).unwrap_or_else(|e| panic!("{e}"));
        let file = |suffix: &str| {
            let f = files.iter().find(|f| f.name.ends_with(suffix)).unwrap_or_else(|| panic!("no *{suffix}"));
            String::from_utf8(f.bytes.clone()).unwrap()
        };
        match engine {
            "unity" => {
                let shader = file(".shader");
                assert!(shader.contains("Texture2D<float4> _CameraNormalsTexture : register("), "{profile}");
                assert!(!shader.contains("unity_WorldToCamera, n"), "{profile}: normals rotated in the shader");
                let feature = file("Feature.cs");
                assert!(feature.contains("TextureHandle normal = resources.cameraNormalsTexture;"), "{profile}");
                assert!(feature.contains("frame.view = camera.worldToCameraMatrix;"), "{profile}");
                assert!(
                    feature.contains("SetGlobalTextureAfterPass(target, Ids._ScreenSpaceOcclusionTexture)"),
                    "{profile}"
                );
            }
            _ => {
                let extension = file("ViewExtension.cpp");
                assert!(extension.contains("FRDGTextureRef normal = Scene.GBufferATexture;"), "{profile}");
                assert!(!extension.contains("DecodeNormal"), "{profile}: normals decoded");
                assert!(extension.contains("PostRenderBasePassDeferred_RenderThread"), "{profile}");
                assert!(extension.contains("FRenderTargetBinding(Scene.GBufferCTexture"), "{profile}");
            }
        }
    }
}

/// Every preset's renderer feature (and a visibility variant's) compiles with Mono's C#
/// compiler against declarations of the Unity API taken from Unity's documentation. Needs
/// `mcs` (Debian: mono-mcs; scripts/test.sh installs it): fails without it.
#[test]
fn unity_features_compile_with_mcs_against_the_unity_api() {
    let dir = temp_dir("mcs");
    let api = common::root().join("tests/engine_ports/unity_api/UnityApi.cs");
    let dll = dir.path().join("UnityApi.dll");
    let mcs = |args: &[&std::ffi::OsStr]| {
        let out = std::process::Command::new("mcs").args(args).output().unwrap_or_else(|e| {
            panic!("cannot run mcs ({e}): install Mono's C# compiler (Debian: apt install mono-mcs)")
        });
        let text = String::from_utf8_lossy(&out.stdout).to_string() + &String::from_utf8_lossy(&out.stderr);
        (out.status.success(), text)
    };
    // The API declarations use `in` parameters and readonly structs (C# 7.2), as Unity's do.
    let (ok, text) = mcs(&[
        "-langversion:experimental".as_ref(),
        "-target:library".as_ref(),
        format!("-out:{}", dll.display()).as_ref(),
        api.as_os_str(),
    ]);
    assert!(ok, "UnityApi.cs does not compile:\n{text}");
    let mut features: Vec<PathBuf> = presets().iter().map(Preset::unity_feature).collect();
    // A visibility variant publishes the AO: the code presets (all composites) do not have.
    let ctx = ssaogen::context::Context::new(None, None);
    let path = dir.path().join("urp-visibility.ron");
    std::fs::write(&path, "(profile: UnityUrp, ao: Horizon(slices: 2, steps: 2), resolution: Half)").unwrap();
    let named = ctx.variants(&[path.display().to_string()]).unwrap().remove(0);
    let files = emit::emit(&ctx.composer.compose(&named).unwrap()).unwrap();
    let feature = files.iter().find(|f| f.name.ends_with("Feature.cs")).expect("a renderer feature");
    let feature_path = dir.path().join("UrpVisibilityFeature.cs");
    std::fs::write(&feature_path, &feature.bytes).unwrap();
    features.push(feature_path);
    let mut failures = Vec::new();
    for f in &features {
        let out = dir.path().join("feature.dll");
        let (ok, text) = mcs(&[
            "-target:library".as_ref(),
            "-warnaserror".as_ref(),
            format!("-r:{}", dll.display()).as_ref(),
            format!("-out:{}", out.display()).as_ref(),
            f.as_os_str(),
        ]);
        if !ok {
            failures.push(format!("{}:\n{text}", f.display()));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn unreal_parameter_structs_match_reflection() {
    for p in presets() {
        let r = &p.reflection;
        let case = &p.name;
        let header = read(&p.unreal_header());
        let usf = read(&p.usf());
        let engine_usf = read(&p.dir.join(format!("unreal/Shaders/{}Engine.usf", p.pascal)));
        let (shaders, _) = parse_unreal_header(&header);
        let (_, implements) = parse_unreal_header(&read(&p.unreal_module()));
        let passes = arr(r, "passes");
        // The variant's pixel shaders (in the .usf), not the extension's own (in *Engine.usf).
        let in_usf =
            |class: &str| implements.iter().any(|i| i[0] == class && i[1].ends_with(&format!("/{}.usf", p.pascal)));
        let ps: Vec<_> = shaders.iter().filter(|s| s.class.ends_with("PS") && in_usf(&s.class)).collect();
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
            let file = if path.ends_with(&format!("/{}.usf", p.pascal)) {
                &usf
            } else {
                assert!(path.ends_with(&format!("/{}Engine.usf", p.pascal)), "{case}: {path}");
                &engine_usf
            };
            let want = if class.ends_with("VS") { "SF_Vertex" } else { "SF_Pixel" };
            assert_eq!(frequency, want, "{case}: {class}");
            assert!(file.lines().any(|l| l.contains(&format!(" {entry}("))), "{case}: no entry {entry} in {path}");
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Running the ports on lavapipe

/// glslang (through glslc, as the HLSL target compiles) -> spirv-val -> a passthrough module.
fn compile(gpu: &Gpu, file: &Path, entry: &str, stage: &str) -> wgpu::ShaderModule {
    let dir = file.with_extension("spirv");
    std::fs::create_dir_all(&dir).unwrap();
    let spirv = tools::compile_hlsl_entry_points(file, &[(entry, stage)], &dir).unwrap_or_else(|e| panic!("{e}"));
    let out = &spirv[0];
    tools::check_spirv(out).unwrap_or_else(|e| panic!("{e}"));
    let bytes = std::fs::read(out).unwrap();
    gpu::spirv::passthrough(gpu, out, &bytes, std::iter::once(entry)).unwrap_or_else(|e| panic!("{e}"))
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
    std::fs::copy(p.usf(), &file).unwrap();
    let (_, implements) = parse_unreal_header(&read(&p.unreal_module()));
    let implements: Vec<_> = implements.into_iter().filter(|i| i[1].ends_with(&format!("/{}.usf", p.pascal))).collect();
    let vs_entry = implements.iter().find(|i| i[3] == "SF_Vertex").map(|i| i[2].clone()).expect("a vertex shader");
    let ps_entries: Vec<String> = implements.iter().filter(|i| i[3] == "SF_Pixel").map(|i| i[2].clone()).collect();
    let mut modules = std::collections::HashMap::new();
    for (pass, ps) in layout.passes.iter().zip(&ps_entries) {
        modules.insert(pass.fragment.clone(), (compile(gpu, &file, ps, "frag"), ps.clone()));
    }
    for ep in layout.entry_points.iter().filter(|e| e.stage == "vertex") {
        modules.insert(ep.name.clone(), (compile(gpu, &file, &vs_entry, "vert"), vs_entry.clone()));
    }
    Shaders { modules }
}

/// The G-buffer in Unity's encodings, and the same data decoded the way the Unity shader does,
/// which the HLSL target gets. Normals: the stub's unity_WorldToCamera maps world to camera as
/// camera = (w.z, w.x, w.y), and ssaogen's view space is camera space with z negated; the
/// texture holds world-space xyz as URP's _CameraNormalsTexture does. Depth: as is where UNITY_REVERSED_Z, else 1 - depth, with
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
        normal.push([world[0], world[1], world[2], 1.0]);
        let camera = [world[2], world[0], world[1]];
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
        // The plain HLSL target's results, compiled once: on the canonical inputs (for Unreal,
        // which reads them as they are) and on what each Unity API's decodes give.
        let unity_apis = [("VULKAN", true), ("GLCORE", false)];
        let unity: Vec<UnityInputs> = unity_apis.iter().map(|&(_, reversed_z)| unity_inputs(&g, reversed_z)).collect();
        let plain_inputs: Vec<Inputs> = std::iter::once(with(&base, base.depth, base.normal))
            .chain(unity.iter().map(|u| with(&base, &u.decoded_depth, &u.decoded_normal)))
            .collect();
        let references =
            render::run_language_each(&gpus, Language::Hlsl, &emitted, &plain_inputs, &ssaogen::progress::none())
                .unwrap_or_else(|e| panic!("{e}"));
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

        let shaders = unreal_shaders(vk, &p, layout, &dir);
        check("unreal", gpu::run(vk, &shaders, layout, &base).unwrap_or_else(|e| panic!("{e}")), &references[0]);

        for (((api, _), u), reference) in unity_apis.iter().zip(&unity).zip(&references[1..]) {
            let shaders = unity_shaders(vk, &p, api, &dir);
            let rendered =
                gpu::run(vk, &shaders, layout, &with(&base, &u.depth, &u.normal)).unwrap_or_else(|e| panic!("{e}"));
            check(&format!("unity-{api}"), rendered, reference);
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
    for name in [
        "unity/SeedCrytek.shader",
        "unity/SeedCrytekFeature.cs",
        "unity/README.md",
        "unreal/Shaders/SeedCrytek.usf",
        "unreal/Shaders/SeedCrytekEngine.usf",
        "unreal/Source/SsaogenSeedCrytek/Public/SeedCrytekShaders.h",
        "unreal/Source/SsaogenSeedCrytek/Private/SeedCrytekViewExtension.cpp",
        "unreal/Source/SsaogenSeedCrytek/Private/SsaogenSeedCrytekModule.cpp",
        "unreal/SsaogenSeedCrytek.uplugin",
    ] {
        let file = files.iter().find(|f| f.name == name).unwrap_or_else(|| panic!("emit writes {name}"));
        let text = std::str::from_utf8(&file.bytes).unwrap();
        let file_name = name.rsplit('/').next().unwrap();
        let engine = name.split('/').next().unwrap();
        insta::assert_snapshot!(format!("seed-crytek__{engine}__{file_name}"), text);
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
