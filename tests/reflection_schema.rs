//! reflection.json against schemas/reflection.schema.json (validated with the `jsonschema`
//! crate): every committed generated/*/reflection.json and every matrix variant's validates;
//! the schema is a valid 2020-12 schema that rejects broken files; and what the schema cannot
//! say holds too (names refer to things that exist, files exist, offsets fit the block).

use crate::common;

use std::collections::BTreeSet;
use std::path::Path;

use serde_json::{json, Value};

fn schema() -> Value {
    let path = common::root().join("schemas/reflection.schema.json");
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    serde_json::from_str(&text).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

fn validator() -> jsonschema::Validator {
    let schema = schema();
    jsonschema::meta::validate(&schema).unwrap_or_else(|e| panic!("the schema is not a valid JSON Schema: {e}"));
    jsonschema::validator_for(&schema).unwrap_or_else(|e| panic!("{e}"))
}

/// Every violation, one per line, with where it is.
fn errors(v: &jsonschema::Validator, instance: &Value) -> Vec<String> {
    v.iter_errors(instance).map(|e| format!("{}: {e}", e.instance_path())).collect()
}

fn committed() -> Vec<(String, Value)> {
    let root = common::root();
    let mut out = Vec::new();
    for entry in std::fs::read_dir(root.join("generated")).unwrap() {
        let path = entry.unwrap().path().join("reflection.json");
        if !path.is_file() {
            continue;
        }
        let text = std::fs::read_to_string(&path).unwrap();
        let value = serde_json::from_str(&text).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        out.push((path.display().to_string(), value));
    }
    out.sort_by(|a, b| a.0.cmp(&b.0));
    assert!(!out.is_empty(), "no generated/*/reflection.json (run `cargo run --release -- generate`)");
    out
}

#[test]
fn schema_version_matches_the_emitter() {
    assert_eq!(
        schema()["properties"]["schema_version"]["const"],
        json!(ssaogen::reflection::SCHEMA_VERSION),
        "bump the schema's schema_version const together with reflection::SCHEMA_VERSION"
    );
}

#[test]
fn committed_reflection_files_validate() {
    let v = validator();
    for (path, value) in committed() {
        let e = errors(&v, &value);
        assert!(e.is_empty(), "{path}:\n{}", e.join("\n"));
        check_references(&path, &value, Path::new(&path).parent());
    }
}

#[test]
fn every_matrix_variant_validates() {
    let v = validator();
    let ctx = ssaogen::context::Context::new(None, None);
    let (report, mut emitted) = ssaogen::cli::run_matrix(&ctx, None).unwrap_or_else(|e| panic!("{e}"));
    assert!(report.variants > 0);
    // The planner's `ao: Off` is no matrix cell; its reflection.json is checked too.
    let off = "(ao: Off)";
    let variant = ssaogen::variant::Variant::from_ron(off, Path::new("ao-off.ron")).unwrap();
    let named = ssaogen::variant::Named { name: "ao-off".to_owned(), variant };
    let composed = ctx.composer.compose(&named).unwrap_or_else(|e| panic!("{e}"));
    emitted.push((named.name, ssaogen::emit::emit(&composed).unwrap()));
    // Nor is the plane prefilter (matrix::full leaves it out): sampled()'s variants with it.
    for named in ssaogen::variant::matrix::sampled() {
        if named.variant.ao.is_some_and(|ao| !ao.prefilter.is_off()) {
            let composed = ctx.composer.compose(&named).unwrap_or_else(|e| panic!("{e}"));
            emitted.push((named.name, ssaogen::emit::emit(&composed).unwrap()));
        }
    }
    // Engine profiles are no matrix cells either: one variant each.
    for info in ssaogen::variant::PROFILES {
        let text = format!("(profile: {:?}, ao: Horizon(slices: 2, steps: 2))", info.profile);
        let variant = ssaogen::variant::Variant::from_ron(&text, Path::new("profile.ron")).unwrap();
        let named = ssaogen::variant::Named { name: format!("profile-{:?}", info.profile), variant };
        let composed = ctx.composer.compose(&named).unwrap_or_else(|e| panic!("{e}"));
        emitted.push((named.name, ssaogen::emit::emit(&composed).unwrap()));
    }
    let schema = schema();
    let mut seen = BTreeSet::new();
    for (name, files) in emitted {
        let file = files.iter().find(|f| f.name == "reflection.json").expect("reflection.json");
        let value: Value = serde_json::from_slice(&file.bytes).unwrap();
        let e = errors(&v, &value);
        assert!(e.is_empty(), "{name}:\n{}", e.join("\n"));
        // The runner reads back exactly what the writer wrote, through the one model.
        let text = std::str::from_utf8(&file.bytes).unwrap();
        let model = ssaogen::reflection::Reflection::parse(text, Path::new(&name)).unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(model.to_json(), text, "{name}: reflection.json does not round-trip through the model");
        schema_paths_in(&schema, &value, "", &mut seen);
        check_references(&name, &value, None);
        let names: BTreeSet<&str> = files.iter().map(|f| f.name.as_str()).collect();
        for f in referenced_files(&value) {
            assert!(names.contains(f.as_str()), "{name}: reflection.json names {f}, which emit does not write");
        }
    }
    // The schema describes nothing the model never writes (the model's side is checked by
    // validation: every object is `additionalProperties: false`).
    let mut declared = BTreeSet::new();
    schema_paths(&schema, "", &mut declared);
    let never: Vec<&String> = declared.difference(&seen).collect();
    assert!(never.is_empty(), "the schema declares fields no matrix variant's reflection.json has: {never:?}");
}

/// Every property path the schema declares under fixed `properties` (`a.b`, arrays as `a[]`).
fn schema_paths(schema: &Value, at: &str, out: &mut BTreeSet<String>) {
    if let Some(props) = schema["properties"].as_object() {
        for (key, sub) in props {
            let path = format!("{at}.{key}");
            out.insert(path.clone());
            schema_paths(sub, &path, out);
        }
    }
    if schema["items"].is_object() {
        schema_paths(&schema["items"], &format!("{at}[]"), out);
    }
}

/// The declared paths that `value` really has.
fn schema_paths_in(schema: &Value, value: &Value, at: &str, out: &mut BTreeSet<String>) {
    if let (Some(props), Some(object)) = (schema["properties"].as_object(), value.as_object()) {
        for (key, sub) in props {
            if let Some(v) = object.get(key) {
                let path = format!("{at}.{key}");
                out.insert(path.clone());
                schema_paths_in(sub, v, &path, out);
            }
        }
    }
    if let (true, Some(items)) = (schema["items"].is_object(), value.as_array()) {
        for item in items {
            schema_paths_in(&schema["items"], item, &format!("{at}[]"), out);
        }
    }
}

/// Edits that make a valid file invalid; the schema must catch each.
#[test]
fn schema_rejects_broken_files() {
    let v = validator();
    let (_, good) = committed().remove(0);
    type Edit = fn(&mut Value);
    let edits: &[(&str, Edit)] = &[
        ("missing passes", |r| {
            r.as_object_mut().unwrap().remove("passes");
        }),
        ("another schema_version", |r| r["schema_version"] = json!(1)),
        ("a texture without resolution", |r| {
            r["textures"][0].as_object_mut().unwrap().remove("resolution");
        }),
        ("a precision the targets cannot have", |r| r["precision"]["targets"]["glsl"]["ao_math"] = json!("f8")),
        ("a target missing from precision", |r| {
            r["precision"]["targets"].as_object_mut().unwrap().remove("spirv");
        }),
        ("an unknown top-level field", |r| r["extra"] = json!(true)),
        ("an unknown texture format", |r| r["textures"][0]["format"] = json!("bgra8unorm")),
        ("an unknown accepted format", |r| r["textures"][0]["accepts"] = json!(["r32float", "depth32float"])),
        ("a sampler binding", |r| r["bindings"][0]["kind"] = json!("sampler")),
        ("a register of another class", |r| r["bindings"][0]["hlsl"]["register"] = json!("s0")),
        ("a negative binding", |r| r["bindings"][0]["wgsl"]["binding"] = json!(-1)),
        ("a default as text", |r| r["uniform_block"]["fields"][0]["default"] = json!("0.5")),
        ("a field without offset", |r| {
            r["uniform_block"]["fields"][0].as_object_mut().unwrap().remove("offset");
        }),
        ("an unknown stage", |r| r["entry_points"][0]["stage"] = json!("geometry")),
        ("a pass without writes", |r| {
            r["passes"][0].as_object_mut().unwrap().remove("writes");
        }),
        ("a file in a folder", |r| r["files"]["wgsl"] = json!("../x.wgsl")),
        ("no passes", |r| r["passes"] = json!([])),
        ("a knob that is not a number", |r| r["choices"]["params"]["radius"] = json!("big")),
        ("a filterable texture binding", |r| r["bindings"][1]["webgpu"]["sample_type"] = json!("float")),
        ("a texture binding with a buffer type", |r| r["bindings"][1]["webgpu"]["buffer_type"] = json!("uniform")),
        ("a pass without target_size", |r| {
            r["passes"][0].as_object_mut().unwrap().remove("target_size");
        }),
        ("a draw of six vertices", |r| r["host"]["draw"]["vertex_count"] = json!(6)),
        ("row-major matrices", |r| r["host"]["uniforms"]["matrix_layout"] = json!("row_major")),
        ("a texture without role", |r| {
            r["textures"][0].as_object_mut().unwrap().remove("role");
        }),
    ];
    assert!(errors(&v, &good).is_empty());
    for (what, edit) in edits {
        let mut bad = good.clone();
        edit(&mut bad);
        assert!(!v.is_valid(&bad), "the schema accepts a reflection.json with {what}");
    }
}

fn strs<'a>(v: &'a Value, key: &str) -> Vec<&'a str> {
    v.as_array().unwrap().iter().map(|x| x[key].as_str().unwrap()).collect()
}

fn referenced_files(r: &Value) -> Vec<String> {
    let files = &r["files"];
    let mut out: Vec<String> =
        ["wgsl", "hlsl", "spirv"].iter().map(|k| files[k].as_str().unwrap().to_owned()).collect();
    for k in ["glsl", "glsl_es"] {
        out.extend(files[k].as_object().unwrap().values().map(|f| f.as_str().unwrap().to_owned()));
    }
    out
}

/// What JSON Schema cannot express: every name refers to something declared, every file
/// exists (when `dir` is given), and the uniform fields fit the block without overlapping.
fn check_references(case: &str, r: &Value, dir: Option<&Path>) {
    let entry_points = &r["entry_points"];
    let stage_of = |name: &str| {
        entry_points.as_array().unwrap().iter().find(|e| e["name"] == name).map(|e| e["stage"].as_str().unwrap())
    };
    let textures: BTreeSet<&str> = strs(&r["textures"], "name").into_iter().collect();
    let bindings = r["bindings"].as_array().unwrap();
    for b in bindings {
        for ep in b["used_by"].as_array().unwrap() {
            assert!(stage_of(ep.as_str().unwrap()).is_some(), "{case}: {} used by unknown {ep}", b["name"]);
        }
        let gl: BTreeSet<&str> = b["gl_name"].as_object().unwrap().keys().map(String::as_str).collect();
        let used: BTreeSet<&str> = b["used_by"].as_array().unwrap().iter().map(|e| e.as_str().unwrap()).collect();
        assert_eq!(gl, used, "{case}: gl_name keys of {}", b["name"]);
    }
    let slots: BTreeSet<(u64, u64)> = bindings
        .iter()
        .map(|b| (b["wgsl"]["group"].as_u64().unwrap(), b["wgsl"]["binding"].as_u64().unwrap()))
        .collect();
    assert_eq!(slots.len(), bindings.len(), "{case}: two bindings share a slot");
    // A pass's target is read only after the pass that writes it (the G-buffer is never written).
    let targets: BTreeSet<&str> =
        r["passes"].as_array().unwrap().iter().map(|p| p["writes"].as_str().unwrap()).collect();
    let mut written = BTreeSet::new();
    for p in r["passes"].as_array().unwrap() {
        assert_eq!(stage_of(p["vertex"].as_str().unwrap()), Some("vertex"), "{case}: pass {} vertex", p["name"]);
        assert_eq!(stage_of(p["fragment"].as_str().unwrap()), Some("fragment"), "{case}: pass {} fragment", p["name"]);
        for read in p["reads"].as_array().unwrap() {
            let t = read["texture"].as_str().unwrap();
            assert!(textures.contains(t), "{case}: pass {} reads unknown texture {t}", p["name"]);
            assert!(
                bindings.iter().any(|b| b["name"] == read["binding"] && b["kind"] == "texture"),
                "{case}: pass {} reads through unknown binding {}",
                p["name"],
                read["binding"]
            );
            assert!(
                !targets.contains(t) || written.contains(t),
                "{case}: pass {} reads {t} before a pass writes it",
                p["name"]
            );
        }
        let w = p["writes"].as_str().unwrap();
        assert!(textures.contains(w), "{case}: pass {} writes unknown texture {w}", p["name"]);
        written.insert(w);
    }
    if let Some(block) = r["uniform_block"].as_object() {
        let size = block["size"].as_u64().unwrap();
        let mut end = 0;
        for f in block["fields"].as_array().unwrap() {
            let (offset, len) = (f["offset"].as_u64().unwrap(), f["size"].as_u64().unwrap());
            assert!(
                offset >= end && offset + len <= size,
                "{case}: field {} at {offset}+{len} in {size} bytes",
                f["name"]
            );
            end = offset + len;
            if let (Some(d), Some(lo), Some(hi)) = (f["default"].as_f64(), f["min"].as_f64(), f["max"].as_f64()) {
                assert!(lo <= d && d <= hi, "{case}: default of {} outside [{lo}, {hi}]", f["name"]);
            }
        }
    }
    let glsl: BTreeSet<&str> = r["files"]["glsl"].as_object().unwrap().keys().map(String::as_str).collect();
    let eps: BTreeSet<&str> = strs(entry_points, "name").into_iter().collect();
    assert_eq!(glsl, eps, "{case}: files.glsl keys");
    if let Some(dir) = dir {
        for f in referenced_files(r) {
            assert!(dir.join(&f).is_file(), "{case}: names {f}, which is not next to it");
        }
    }
}
