//! The commands behind the binary, as library functions so that tests can call them.

use std::path::{Path, PathBuf};
use std::time::Instant;

use indicatif::{ProgressBar, ProgressStyle};
use rayon::prelude::*;

use crate::compose::{templates_dir, Composer};
use crate::emit::{self, Change};
use crate::error::Result;
use crate::variant::{self, matrix, Named};

/// How a command ended when it did not fail.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Outcome {
    Ok = 0,
    CheckFailed = 1,
}

pub struct Context {
    pub composer: Composer,
    pub presets: PathBuf,
}

impl Context {
    pub fn new(templates: Option<PathBuf>, presets: Option<PathBuf>) -> Self {
        Context {
            composer: Composer::new(templates.unwrap_or_else(templates_dir)),
            presets: presets.unwrap_or_else(variant::presets_dir),
        }
    }

    /// The named variants, or every preset when `names` is empty.
    pub fn variants(&self, names: &[String]) -> Result<Vec<Named>> {
        if names.is_empty() {
            variant::load_presets(&self.presets)
        } else {
            names.iter().map(|n| variant::resolve(&self.presets, n)).collect()
        }
    }
}

pub fn progress(len: usize, what: &str) -> ProgressBar {
    let bar = ProgressBar::new(len as u64);
    bar.set_style(
        ProgressStyle::with_template("{msg:>10} [{bar:40}] {pos}/{len} {elapsed}")
            .expect("valid template")
            .progress_chars("=> "),
    );
    bar.set_message(what.to_owned());
    bar
}

/// Composes and emits every variant before anything is written, so bad input leaves `out`
/// untouched.
pub fn generate(ctx: &Context, names: &[String], out: &Path, check: bool) -> Result<Outcome> {
    let variants = ctx.variants(names)?;
    let bar = progress(variants.len(), "generate");
    let emitted: Vec<(String, Vec<emit::OutputFile>)> = variants
        .par_iter()
        .map(|named| {
            let composed = ctx.composer.compose(named)?;
            let files = emit::emit(&composed)?;
            bar.inc(1);
            Ok((named.name.clone(), files))
        })
        .collect::<Result<_>>()?;
    bar.finish_and_clear();
    let mut changes: Vec<Change> = Vec::new();
    for (name, files) in &emitted {
        let dir = out.join(name);
        if check {
            changes.extend(emit::diff_dir(&dir, files)?);
        } else {
            changes.extend(emit::write_dir(&dir, files)?);
        }
    }
    for change in &changes {
        println!("{change}");
    }
    let files: usize = emitted.iter().map(|(_, f)| f.len()).sum();
    if check {
        if changes.is_empty() {
            println!("{} variants, {files} files: up to date", emitted.len());
            Ok(Outcome::Ok)
        } else {
            println!("{} of {files} files would change; run `ssaogen generate`", changes.len());
            Ok(Outcome::CheckFailed)
        }
    } else {
        println!("{} variants, {files} files, {} changed", emitted.len(), changes.len());
        Ok(Outcome::Ok)
    }
}

/// Summary of a matrix run.
#[derive(Debug, Clone)]
pub struct MatrixReport {
    pub variants: usize,
    pub files: usize,
    pub rejected: Vec<matrix::Rejected>,
    pub seconds: f64,
}

/// Composes, validates and emits every matrix variant in memory on all cores.
pub fn run_matrix(ctx: &Context, out: Option<&Path>) -> Result<(MatrixReport, Vec<(String, Vec<emit::OutputFile>)>)> {
    let start = Instant::now();
    let (variants, rejected) = matrix::full();
    let bar = progress(variants.len(), "matrix");
    let emitted: Vec<(String, Vec<emit::OutputFile>)> = variants
        .par_iter()
        .map(|named| {
            let composed = ctx.composer.compose(named)?;
            let files = emit::emit(&composed)?;
            bar.inc(1);
            Ok((named.name.clone(), files))
        })
        .collect::<Result<_>>()?;
    bar.finish_and_clear();
    if let Some(out) = out {
        for (name, files) in &emitted {
            emit::write_dir(&out.join(name), files)?;
        }
    }
    let report = MatrixReport {
        variants: emitted.len(),
        files: emitted.iter().map(|(_, f)| f.len()).sum(),
        rejected,
        seconds: start.elapsed().as_secs_f64(),
    };
    Ok((report, emitted))
}

pub fn matrix(ctx: &Context, out: Option<&Path>) -> Result<Outcome> {
    let (report, _) = run_matrix(ctx, out)?;
    for r in &report.rejected {
        println!("rejected {}: {}", r.name, r.reason);
    }
    println!(
        "{} variants ({} rejected), {} files, {:.3} s on {} threads",
        report.variants,
        report.rejected.len(),
        report.files,
        report.seconds,
        rayon::current_num_threads()
    );
    Ok(Outcome::Ok)
}
