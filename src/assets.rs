//! Where templates and presets are read from: the copies built into the binary (build.rs embeds
//! templates/ and presets/, so a copied or installed ssaogen needs no checkout), or a folder
//! (`--templates DIR`, `--presets DIR`). Folder files go through the one input reader
//! ([`crate::input`]); built-in files are the checkout's files as they were at build time.

use std::path::{Path, PathBuf};

use crate::input::{self, InputError};

mod embedded {
    include!(concat!(env!("OUT_DIR"), "/assets.rs"));
}

/// A folder of templates or presets, built in or on disk.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Source {
    /// The files of the checkout's `folder` at build time, by path relative to it.
    BuiltIn {
        folder: &'static str,
        files: &'static [(&'static str, &'static str)],
    },
    Folder(PathBuf),
}

/// What built-in file paths start with in messages: `<built-in>/templates/common.wgsl`.
pub const BUILT_IN: &str = "<built-in>";

impl Source {
    /// The templates built into the binary.
    pub fn templates() -> Source {
        Source::BuiltIn { folder: "templates", files: embedded::TEMPLATES }
    }

    /// The presets built into the binary.
    pub fn presets() -> Source {
        Source::BuiltIn { folder: "presets", files: embedded::PRESETS }
    }

    /// The scenes built into the binary: the scene files of scenes/ that need no mesh
    /// (`snapshot init` writes them for a new suite).
    pub fn scenes() -> Source {
        Source::BuiltIn { folder: "scenes", files: embedded::SCENES }
    }

    /// The path a file of this source goes by in messages (`rel` uses `/` separators).
    pub fn path(&self, rel: &str) -> PathBuf {
        match self {
            Source::BuiltIn { folder, .. } => PathBuf::from(format!("{BUILT_IN}/{folder}/{rel}")),
            Source::Folder(dir) => dir.join(rel),
        }
    }

    /// The source itself, for messages: `the built-in presets` or the folder's path.
    pub fn describe(&self) -> String {
        match self {
            Source::BuiltIn { folder, .. } => format!("the built-in {folder}"),
            Source::Folder(dir) => dir.display().to_string(),
        }
    }

    /// The text of the file `rel`; `what` names its role in messages ("template"). A missing
    /// file is an error with `not_found` set.
    pub fn read_text(&self, rel: &str, what: &str) -> Result<String, InputError> {
        match self {
            Source::BuiltIn { files, .. } => match files.iter().find(|(path, _)| *path == rel) {
                Some((_, text)) => Ok((*text).to_owned()),
                None => Err(InputError {
                    path: self.path(rel),
                    message: format!("cannot read {what}: not built into ssaogen"),
                    not_found: true,
                }),
            },
            Source::Folder(dir) => input::read_text(&dir.join(rel), what, input::MAX_TEXT_BYTES),
        }
    }

    /// Whether `rel` is a regular file of this source (symlinks followed).
    pub fn has_file(&self, rel: &str) -> bool {
        match self {
            Source::BuiltIn { files, .. } => files.iter().any(|(path, _)| *path == rel),
            Source::Folder(dir) => dir.join(rel).is_file(),
        }
    }

    /// The names of the entries directly in the source (not in subfolders) that end in
    /// `suffix`, sorted.
    pub fn names_ending(&self, suffix: &str) -> crate::Result<Vec<String>> {
        let mut names: Vec<String> = match self {
            Source::BuiltIn { files, .. } => {
                files.iter().map(|(path, _)| *path).filter(|p| !p.contains('/')).map(str::to_owned).collect()
            }
            Source::Folder(dir) => {
                let entries = std::fs::read_dir(dir).map_err(|e| crate::Error::io(dir, e))?;
                let mut names = Vec::new();
                for entry in entries {
                    let entry = entry.map_err(|e| crate::Error::io(dir, e))?;
                    names.push(entry.file_name().to_string_lossy().into_owned());
                }
                names
            }
        };
        names.retain(|n| n.ends_with(suffix));
        names.sort();
        Ok(names)
    }

    /// A folder source must be a folder; `what` names it in messages.
    pub fn check(&self, what: &str) -> Result<(), InputError> {
        match self {
            Source::BuiltIn { .. } => Ok(()),
            Source::Folder(dir) => input::folder(dir, what),
        }
    }
}

impl From<PathBuf> for Source {
    fn from(dir: PathBuf) -> Source {
        Source::Folder(dir)
    }
}

impl From<&Path> for Source {
    fn from(dir: &Path) -> Source {
        Source::Folder(dir.to_owned())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The built-in copies are the checkout's files, every one of them (build.rs walks the
    /// folders; a file it missed or garbled would differ here).
    #[test]
    fn built_in_files_are_the_checkouts() {
        let root = Path::new(env!("CARGO_MANIFEST_DIR"));
        for (source, folder) in [(Source::templates(), "templates"), (Source::presets(), "presets")] {
            let Source::BuiltIn { files, .. } = &source else { unreachable!() };
            let mut on_disk = Vec::new();
            let mut stack = vec![root.join(folder)];
            while let Some(dir) = stack.pop() {
                for entry in std::fs::read_dir(&dir).unwrap() {
                    let path = entry.unwrap().path();
                    if path.file_name().unwrap().to_string_lossy().starts_with('.') {
                        continue;
                    } else if path.is_dir() {
                        stack.push(path);
                    } else {
                        on_disk.push(path.strip_prefix(root.join(folder)).unwrap().to_string_lossy().into_owned());
                    }
                }
            }
            on_disk.sort();
            let built_in: Vec<&str> = files.iter().map(|(p, _)| *p).collect();
            assert_eq!(built_in, on_disk, "{folder}");
            for (rel, text) in *files {
                assert_eq!(std::fs::read_to_string(root.join(folder).join(rel)).unwrap(), *text, "{folder}/{rel}");
            }
        }
        assert!(Source::presets().names_ending(".ron").unwrap().contains(&"high.ron".to_owned()));
    }
}
