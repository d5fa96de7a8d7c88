//! Shared by the engine ports (unity.rs, unreal.rs): naga's HLSL for the whole module, split at
//! its resource declarations so that each port declares the resources its engine's way and
//! keeps every function and entry point exactly as naga wrote them.

use super::backend_error;
use super::layout::{BindingKind, Layout};
use crate::compose::Composed;
use crate::error::{Error, Result};

/// The prefix of every name a port adds; naga's output must not use it.
pub const PREFIX: &str = "ssaogen_";

/// One resource declaration line of naga's HLSL.
#[derive(Debug, Clone)]
pub struct Decl {
    /// The global's name (reflection.json `bindings[].name`).
    pub name: String,
    /// `: register(t1)` as naga wrote it (register = binding, space = group).
    pub register: String,
}

/// A uniform block field, spelled in HLSL.
#[derive(Debug, Clone)]
pub struct Field {
    pub name: String,
    /// `row_major float4x4` or `float`.
    pub hlsl_type: &'static str,
}

/// naga's HLSL cut in three: what precedes the resource declarations, the declarations, and
/// the functions after them.
#[derive(Debug, Clone)]
pub struct NagaHlsl {
    pub head: String,
    pub uniform: Option<(Decl, String)>,
    pub fields: Vec<Field>,
    pub textures: Vec<Decl>,
    pub body: String,
}

/// An entry point's definition line in naga's HLSL.
#[derive(Debug, Clone)]
pub struct EntryDef {
    pub name: String,
    pub stage: String,
    pub return_type: String,
    /// The parameter list as written, e.g. `FragmentInput_ao fragmentinput_ao`.
    pub params: String,
    pub arg_names: Vec<String>,
    /// `SV_Target0` or `SV_Position`.
    pub semantic: String,
}

pub fn error(c: &Composed, target: &'static str, message: String) -> Error {
    backend_error(c, target, message)
}

/// Splits naga's HLSL (the HLSL target's file, written once) into what the ports rewrite.
pub fn naga_hlsl(c: &Composed, layout: &Layout, text: &str, target: &'static str) -> Result<NagaHlsl> {
    if text.contains("ssaogen") {
        return Err(error(c, target, format!("naga's HLSL already uses the prefix `{PREFIX}`")));
    }
    let lines: Vec<&str> = text.split_inclusive('\n').collect();
    let mut uniform = None;
    let mut textures = Vec::new();
    let mut first = None;
    let mut last = 0;
    for b in &layout.bindings {
        let (index, decl, ty) = match b.kind {
            BindingKind::UniformBuffer => {
                let start = format!("cbuffer {} : register(", b.name);
                find_decl(&lines, &start, |rest| {
                    // `b0) { Params params; }`
                    let (reg, tail) = rest.split_once(')')?;
                    let inner = tail.trim().strip_prefix('{')?.strip_suffix('}')?.trim();
                    let ty = inner.strip_suffix(';')?.trim().strip_suffix(b.name.as_str())?.trim();
                    Some((format!(": register({reg})"), Some(ty.to_owned())))
                })
            }
            BindingKind::Texture => {
                let start = format!("Texture2D<float4> {} : register(", b.name);
                find_decl(&lines, &start, |rest| {
                    let reg = rest.strip_suffix(");")?;
                    Some((format!(": register({reg})"), None))
                })
            }
        }
        .ok_or_else(|| error(c, target, format!("no declaration of `{}` in naga's HLSL", b.name)))?;
        first = Some(first.map_or(index, |f: usize| f.min(index)));
        last = last.max(index);
        let decl = Decl { name: b.name.clone(), register: decl };
        match ty {
            Some(ty) => uniform = Some((decl, ty)),
            None => textures.push(decl),
        }
    }
    let first = first.ok_or_else(|| error(c, target, "the module binds nothing".to_owned()))?;
    if last + 1 - first != layout.bindings.len() {
        return Err(error(c, target, "naga's resource declarations are not contiguous".to_owned()));
    }
    let fields = match &layout.uniform_block {
        None => Vec::new(),
        Some(block) => block
            .fields
            .iter()
            .map(|f| {
                let hlsl_type = match f.ty.as_str() {
                    "f32" => "float",
                    "mat4x4<f32>" => "row_major float4x4",
                    other => {
                        return Err(error(
                            c,
                            target,
                            format!("uniform field `{}` has unsupported type {other}", f.name),
                        ))
                    }
                };
                Ok(Field { name: f.name.clone(), hlsl_type })
            })
            .collect::<Result<_>>()?,
    };
    let head: String = lines[..first].concat();
    let body: String = lines[last + 1..].concat();
    // The ports make every field a global of the same name: it must not clash with a global
    // naga declares (a local or argument of that name only shadows it).
    for f in &fields {
        let clash = head
            .lines()
            .chain(body.lines())
            .filter(|l| !l.starts_with([' ', '\t', '}', '{']))
            .any(|l| contains_word(l.split('(').next().unwrap_or_default(), &f.name));
        if clash {
            return Err(error(c, target, format!("uniform field `{}` clashes with a global in naga's HLSL", f.name)));
        }
    }
    Ok(NagaHlsl { head, uniform, fields, textures, body })
}

fn find_decl<T>(
    lines: &[&str],
    start: &str,
    parse: impl Fn(&str) -> Option<(String, T)>,
) -> Option<(usize, String, T)> {
    lines.iter().enumerate().find_map(|(i, l)| {
        let rest = l.trim_end().strip_prefix(start)?;
        let (reg, t) = parse(rest)?;
        Some((i, reg, t))
    })
}

impl NagaHlsl {
    /// `Params ssaogen_params()` from the flat globals, and `#define params ssaogen_params()`,
    /// so naga's `params.radius` reads the engine's loose `radius`.
    pub fn params_shim(&self) -> String {
        let Some((decl, ty)) = &self.uniform else { return String::new() };
        let mut s = format!("{ty} {PREFIX}{}()\n{{\n    {ty} p = ({ty})0;\n", decl.name);
        for f in &self.fields {
            s.push_str(&format!("    p.{0} = {0};\n", f.name));
        }
        s.push_str(&format!("    return p;\n}}\n#define {0} {PREFIX}{0}()\n", decl.name));
        s
    }

    /// The definition line of each entry point (column 0, `<type> <name>(<params>) : <semantic>`).
    pub fn entry_defs(&self, c: &Composed, layout: &Layout, target: &'static str) -> Result<Vec<EntryDef>> {
        layout
            .entry_points
            .iter()
            .map(|ep| {
                let def = self.body.lines().find_map(|l| {
                    let (ret, rest) = l.split_once(' ')?;
                    let rest = rest.strip_prefix(ep.name.as_str())?.strip_prefix('(')?;
                    let (params, tail) = rest.rsplit_once(')')?;
                    let semantic = tail.trim().strip_prefix(':')?.trim();
                    let arg_names = params
                        .split(',')
                        .map(|p| p.split(':').next().unwrap_or_default().split_whitespace().last().map(str::to_owned))
                        .collect::<Option<Vec<_>>>()?;
                    Some(EntryDef {
                        name: ep.name.clone(),
                        stage: ep.stage.clone(),
                        return_type: ret.to_owned(),
                        params: params.to_owned(),
                        arg_names,
                        semantic: semantic.to_owned(),
                    })
                });
                def.ok_or_else(|| {
                    error(c, target, format!("no definition of entry point `{}` in naga's HLSL", ep.name))
                })
            })
            .collect()
    }
}

fn is_ident(c: char) -> bool {
    c.is_ascii_alphanumeric() || c == '_'
}

/// Byte offsets where `pattern` starts as a whole identifier (not a member after `.`).
fn word_matches(text: &str, pattern: &str) -> Vec<usize> {
    let mut out = Vec::new();
    let ends_in_ident = pattern.chars().last().is_some_and(is_ident);
    for (i, _) in text.match_indices(pattern) {
        let before = text[..i].chars().next_back();
        let after = text[i + pattern.len()..].chars().next();
        if before.is_some_and(|b| is_ident(b) || b == '.') {
            continue;
        }
        if ends_in_ident && after.is_some_and(is_ident) {
            continue;
        }
        out.push(i);
    }
    out
}

pub fn contains_word(text: &str, word: &str) -> bool {
    !word_matches(text, word).is_empty()
}

/// Replaces `pattern` where it starts with a whole identifier; returns the text and the count.
pub fn replace_word(text: &str, pattern: &str, to: &str) -> (String, usize) {
    let hits = word_matches(text, pattern);
    let mut out = String::with_capacity(text.len());
    let mut at = 0;
    for &i in &hits {
        out.push_str(&text[at..i]);
        out.push_str(to);
        at = i + pattern.len();
    }
    out.push_str(&text[at..]);
    (out, hits.len())
}

/// `seed-crytek` -> `SeedCrytek`.
pub fn pascal_case(name: &str) -> String {
    name.split(|c: char| !c.is_ascii_alphanumeric())
        .filter(|w| !w.is_empty())
        .map(|w| {
            let mut chars = w.chars();
            let first = chars.next().map(|c| c.to_ascii_uppercase()).unwrap_or_default();
            std::iter::once(first).chain(chars).collect::<String>()
        })
        .collect()
}

/// `blur_depth_threshold` -> `Blur Depth Threshold`.
pub fn title_case(name: &str) -> String {
    name.split('_')
        .filter(|w| !w.is_empty())
        .map(|w| {
            let mut chars = w.chars();
            let first = chars.next().map(|c| c.to_ascii_uppercase()).unwrap_or_default();
            std::iter::once(first).chain(chars).collect::<String>()
        })
        .collect::<Vec<_>>()
        .join(" ")
}

/// A knob value as the engines' text formats want it: shortest round-trip decimal.
pub fn number(v: f32) -> String {
    format!("{v}")
}
