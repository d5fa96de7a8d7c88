//! Emission: one back end per language and engine port, all the same shape (an `Options` with
//! `Default` and one `write(&Composed, &Layout, &Options)`), reflection.json, and atomic writes
//! to generated/.

pub mod glsl;
pub mod hlsl;
pub mod layout;
pub mod port;
pub mod reflection;
pub mod spirv;
pub mod unity;
pub mod unreal;
pub mod wgsl;

use std::path::{Path, PathBuf};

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

/// How a file on disk differs from what would be written.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Change {
    Added(PathBuf),
    Modified(PathBuf),
    /// A file in a variant's folder that the variant no longer produces.
    Stale(PathBuf),
}

impl std::fmt::Display for Change {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Change::Added(p) => write!(f, "added    {}", p.display()),
            Change::Modified(p) => write!(f, "modified {}", p.display()),
            Change::Stale(p) => write!(f, "stale    {}", p.display()),
        }
    }
}

/// What writing `files` into `dir` would change.
pub fn diff_dir(dir: &Path, files: &[OutputFile]) -> Result<Vec<Change>> {
    let mut changes = Vec::new();
    for file in files {
        let path = dir.join(&file.name);
        match std::fs::read(&path) {
            Ok(existing) if existing == file.bytes => {}
            Ok(_) => changes.push(Change::Modified(path)),
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => changes.push(Change::Added(path)),
            Err(e) => return Err(Error::io(path, e)),
        }
    }
    if dir.is_dir() {
        let mut stale = Vec::new();
        stale_files(dir, "", files, &mut stale)?;
        stale.sort_by_key(|c| c.to_string());
        changes.extend(stale);
    }
    Ok(changes)
}

/// Files under `dir` (subfolders too) that `files` does not name; `prefix` is `dir`'s own
/// name relative to the variant's folder.
fn stale_files(dir: &Path, prefix: &str, files: &[OutputFile], stale: &mut Vec<Change>) -> Result<()> {
    for entry in std::fs::read_dir(dir).map_err(|e| Error::io(dir, e))? {
        let entry = entry.map_err(|e| Error::io(dir, e))?;
        let name = format!("{prefix}{}", entry.file_name().to_string_lossy());
        let path = entry.path();
        if path.is_dir() {
            stale_files(&path, &format!("{name}/"), files, stale)?;
        } else if path.is_file() && !files.iter().any(|f| f.name == name) {
            stale.push(Change::Stale(path));
        }
    }
    Ok(())
}

/// Writes `files` into `dir`: each through a temporary file and a rename, so no reader ever sees
/// half a file; files the variant no longer produces are removed. Returns what changed.
pub fn write_dir(dir: &Path, files: &[OutputFile]) -> Result<Vec<Change>> {
    let changes = diff_dir(dir, files)?;
    std::fs::create_dir_all(dir).map_err(|e| Error::io(dir, e))?;
    for change in &changes {
        match change {
            Change::Added(path) | Change::Modified(path) => {
                let file = files.iter().find(|f| dir.join(&f.name) == *path).expect("change comes from files");
                if let Some(parent) = path.parent() {
                    std::fs::create_dir_all(parent).map_err(|e| Error::io(parent, e))?;
                }
                write_atomic(path, &file.bytes)?;
            }
            Change::Stale(path) => {
                std::fs::remove_file(path).map_err(|e| Error::io(path, e))?;
                // A subfolder the variant no longer writes into goes too, once empty.
                if let Some(parent) = path.parent().filter(|p| *p != dir) {
                    let _ = std::fs::remove_dir(parent);
                }
            }
        }
    }
    Ok(changes)
}

/// Writes through `<path>.tmp` and renames over `path`.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<()> {
    let mut tmp = path.as_os_str().to_owned();
    tmp.push(".tmp");
    let tmp = PathBuf::from(tmp);
    std::fs::write(&tmp, bytes).map_err(|e| Error::io(&tmp, e))?;
    std::fs::rename(&tmp, path).map_err(|e| {
        let _ = std::fs::remove_file(&tmp);
        Error::io(path, e)
    })
}
