//! Emission: one back end per language and engine port, all the same shape (an `Options` with
//! `Default` and one `write(&Composed, &Layout, &Options)`), reflection.json, and the output
//! folders (`folder`: whole-folder atomic replacement, removing only what ssaogen wrote).

pub mod engine;
pub mod folder;
pub mod glsl;
pub mod header;
pub mod hlsl;
pub mod layout;
pub mod port;
pub mod reflection;
pub mod spirv;
pub mod unity;
pub mod unreal;
pub mod wgsl;

pub use folder::{
    check_out_root, check_variant_writable, check_writable, diff_dir, read_folder, write_atomic, write_dir,
    write_folder, Change, MANIFEST,
};
pub use layout::Layout;

use crate::compose::Composed;
use crate::error::{Error, Result};
use crate::language::Language;

/// What ssaogen emits: the languages, and the engine ports (files in unity/ and unreal/, naga's
/// HLSL inside engine files).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Target {
    Language(Language),
    Unity,
    Unreal,
}

impl Target {
    pub const ALL: [Target; 6] = [
        Target::Language(Language::Wgsl),
        Target::Language(Language::Glsl),
        Target::Language(Language::Hlsl),
        Target::Language(Language::Spirv),
        Target::Unity,
        Target::Unreal,
    ];

    pub fn name(self) -> &'static str {
        match self {
            Target::Language(l) => l.name(),
            Target::Unity => "unity",
            Target::Unreal => "unreal",
        }
    }

    /// The language whose code the target's files hold.
    pub fn language(self) -> Language {
        match self {
            Target::Language(l) => l,
            Target::Unity | Target::Unreal => Language::Hlsl,
        }
    }

    /// What this target's file carries for the AO math of an f16 variant, and why.
    pub fn f16_support(self) -> (&'static str, &'static str) {
        self.language().f16_support()
    }

    /// Whether the target can carry f16 AO math at all; the others are written from the f32
    /// twin of an f16 variant.
    pub fn carries_f16(self) -> bool {
        self.f16_support().0 != "f32"
    }

    /// Runs this target's back end with default options (GLSL: the versions `glsl` lists), on
    /// the f32 twin of an f16 variant where the target cannot carry f16, and puts the header
    /// comment on every text file. The ports reuse naga's HLSL from `hlsl`.
    fn write(self, c: &Composed, layout: &Layout, hlsl: &HlslOnce, glsl: &glsl::Options) -> Result<Vec<OutputFile>> {
        let written = c.for_f16_support(self.carries_f16());
        let mut files = match self {
            Target::Language(Language::Wgsl) => wgsl::write(written, layout, &wgsl::Options::default()),
            Target::Language(Language::Glsl | Language::GlslEs) => glsl::write(written, layout, glsl),
            Target::Language(Language::Hlsl) => Ok(vec![hlsl.get(written, layout)?.clone()]),
            Target::Language(Language::Spirv) => spirv::write(written, layout, &spirv::Options::default()),
            Target::Unity => unity::write(written, layout, hlsl.text(written, layout)?, &unity::Options::default()),
            Target::Unreal => unreal::write(written, layout, hlsl.text(written, layout)?, &unreal::Options::default()),
        }?;
        // The ports write their own headers; the languages get theirs here.
        if let Target::Language(language) = self {
            if language != Language::Spirv {
                let header = header::for_language(c, self);
                for f in &mut files {
                    let text = std::str::from_utf8(&f.bytes).map_err(|e| backend_error(c, self.name(), e))?;
                    f.bytes = header::insert(text, &header).into_bytes();
                }
            }
        }
        Ok(files)
    }
}

/// What `generate --targets` chooses from: each language's files (GLSL 450 and GLSL ES 3.00
/// apart) and the engine ports. reflection.json is always written.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, clap::ValueEnum)]
pub enum Output {
    /// WGSL: <variant>.wgsl, every entry point.
    Wgsl,
    /// SPIR-V 1.0: <variant>.spv, every entry point.
    Spirv,
    /// HLSL (shader model 5.1): <variant>.hlsl, every entry point.
    Hlsl,
    /// GLSL 450 core: <entry>.<stage>.glsl, one file per entry point.
    Glsl,
    /// GLSL ES 3.00: <entry>.<stage>.es.glsl, one file per entry point.
    GlslEs,
    /// Unity 6 URP: unity/<Variant>.shader, unity/<Variant>Feature.cs (a renderer feature) and unity/README.md.
    Unity,
    /// Unreal 5: unreal/, a plugin (.uplugin, Shaders/<Variant>.usf, a module with the global shaders and a scene view extension).
    Unreal,
}

impl Output {
    pub const ALL: [Output; 7] =
        [Output::Wgsl, Output::Spirv, Output::Hlsl, Output::Glsl, Output::GlslEs, Output::Unity, Output::Unreal];

    pub fn name(self) -> &'static str {
        match self {
            Output::Wgsl => "wgsl",
            Output::Spirv => "spirv",
            Output::Hlsl => "hlsl",
            Output::Glsl => "glsl",
            Output::GlslEs => "glsl-es",
            Output::Unity => "unity",
            Output::Unreal => "unreal",
        }
    }

    pub fn parse(s: &str) -> Option<Output> {
        Output::ALL.into_iter().find(|o| o.name() == s)
    }

    /// The language ssaogen runs for this output, if it runs it (`render --target`): the ports
    /// run inside their engines.
    pub fn runs_as(self) -> Option<Language> {
        match self {
            Output::Wgsl => Some(Language::Wgsl),
            Output::Spirv => Some(Language::Spirv),
            Output::Hlsl => Some(Language::Hlsl),
            Output::Glsl => Some(Language::Glsl),
            Output::GlslEs => Some(Language::GlslEs),
            Output::Unity | Output::Unreal => None,
        }
    }

    fn target(self) -> Target {
        match self {
            Output::Wgsl => Target::Language(Language::Wgsl),
            Output::Spirv => Target::Language(Language::Spirv),
            Output::Hlsl => Target::Language(Language::Hlsl),
            Output::Glsl | Output::GlslEs => Target::Language(Language::Glsl),
            Output::Unity => Target::Unity,
            Output::Unreal => Target::Unreal,
        }
    }
}

/// naga's HLSL of a variant, written once for the HLSL target and both engine ports.
#[derive(Default)]
struct HlslOnce(std::cell::OnceCell<OutputFile>);

impl HlslOnce {
    fn get(&self, c: &Composed, layout: &Layout) -> Result<&OutputFile> {
        if self.0.get().is_none() {
            let file = hlsl::write(c, layout, &hlsl::Options::default())?.remove(0);
            let _ = self.0.set(file);
        }
        Ok(self.0.get().expect("set above"))
    }

    fn text(&self, c: &Composed, layout: &Layout) -> Result<&str> {
        std::str::from_utf8(&self.get(c, layout)?.bytes).map_err(|e| backend_error(c, "hlsl", e))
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

/// Every texture a pass's code reads is one the pass graph binds for that pass, so
/// reflection.json never leaves a binding without its texture.
fn check_bindings(c: &Composed, layout: &Layout) -> Result<()> {
    let graph = crate::graph::PassGraph::of(&c.variant);
    for b in layout.bindings.iter().filter(|b| b.kind == layout::BindingKind::Texture) {
        for pass in graph.passes.iter().filter(|p| b.used_by.iter().any(|u| u == p.fragment)) {
            if graph.bound(pass.name, &b.name).is_none() {
                // The template that declares the binding.
                let declared = c.source.lines().position(|l| l.contains("var") && l.contains(&format!(" {}:", b.name)));
                let location = match declared {
                    Some(i) => {
                        let (file, line) = c.line_map.locate(i as u32 + 1);
                        format!("{file}:{line}")
                    }
                    None => "<composed>".to_owned(),
                };
                return Err(Error::Template {
                    location,
                    message: format!(
                        "pass `{}` reads `{}`, which the pass graph (src/graph.rs) does not bind for it",
                        pass.name, b.name
                    ),
                    detail: String::new(),
                });
            }
        }
    }
    Ok(())
}

/// Every file of a variant: the languages (GLSL 450 and ES from one back end), the engine ports and reflection.json, sorted by
/// name.
pub fn emit(c: &Composed) -> Result<Vec<OutputFile>> {
    emit_outputs(c, &Output::ALL)
}

/// The files of the chosen outputs and reflection.json (which lists only the files written),
/// sorted by name. naga's HLSL is written once for the HLSL file and both ports, whichever of
/// them are chosen.
pub fn emit_outputs(c: &Composed, outputs: &[Output]) -> Result<Vec<OutputFile>> {
    let layout = Layout::of(c);
    check_bindings(c, &layout)?;
    let hlsl = HlslOnce::default();
    let mut glsl = glsl::Options::default();
    glsl.versions.retain(|(version, _)| {
        let wanted =
            if matches!(version, naga::back::glsl::Version::Embedded { .. }) { Output::GlslEs } else { Output::Glsl };
        outputs.contains(&wanted)
    });
    let mut files = Vec::new();
    for target in Target::ALL {
        if outputs.iter().any(|o| o.target() == target) {
            files.extend(target.write(c, &layout, &hlsl, &glsl)?);
        }
    }
    files.push(reflection::write(c, &layout, &files)?);
    files.sort_by(|a, b| a.name.cmp(&b.name));
    Ok(files)
}
