//! What every command works with: the composer (templates) and the presets folder.

use std::path::PathBuf;

use crate::compose::{templates_dir, Composer};
use crate::error::Result;
use crate::render::Gpus;
use crate::variant::{self, Named};

pub struct Context {
    pub composer: Composer,
    pub presets: PathBuf,
    /// The GPU adapter to run on, by (part of) its name; None: `SSAOGEN_ADAPTER`, else the
    /// system's default.
    pub adapter: Option<String>,
}

impl Context {
    pub fn new(templates: Option<PathBuf>, presets: Option<PathBuf>) -> Self {
        Context {
            composer: Composer::new(templates.unwrap_or_else(templates_dir)),
            presets: presets.unwrap_or_else(variant::presets_dir),
            adapter: None,
        }
    }

    /// The devices commands run on (created on first use).
    pub fn gpus(&self) -> Gpus {
        Gpus::named(self.adapter.clone().or_else(|| std::env::var(crate::gpu::ADAPTER_VAR).ok()))
    }

    /// [`Context::new`] for the command line: the folders given must be folders (bad input
    /// otherwise, before any work).
    pub fn from_args(templates: Option<PathBuf>, presets: Option<PathBuf>) -> Result<Self> {
        for (dir, what) in [(&templates, "--templates folder"), (&presets, "--presets folder")] {
            if let Some(dir) = dir {
                crate::input::folder(dir, what)?;
            }
        }
        Ok(Context::new(templates, presets))
    }

    /// The named variants, or every preset when `names` is empty.
    pub fn variants(&self, names: &[String]) -> Result<Vec<Named>> {
        if names.is_empty() {
            variant::load_presets(&self.presets)
        } else {
            variant::resolve_all(&self.presets, names)
        }
    }
}
