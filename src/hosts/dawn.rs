//! Dawn, Chrome's WebGPU implementation (PyPI's dawn-python), running a variant's WGSL through
//! hosts/dawn/host.py: a Python host that reads only `generated/<variant>/` and a G-buffer
//! folder's gbuffer.json and EXR files, and shares no code with ssaogen. Its Python is the
//! virtual environment scripts/test.sh makes from hosts/dawn/requirements.txt.

use std::path::{Path, PathBuf};

use crate::error::{Error, Result};
use crate::gpu::{Reflection, Rendered};
use crate::image_io;

/// The virtual environment's folder, when not the default [`VENV`] (scripts/test.sh exports it).
pub const VENV_VAR: &str = "SSAOGEN_PYTHON_VENV";

/// The default virtual environment, relative to the repository.
pub const VENV: &str = "target/python-venv";

/// The host, relative to the repository.
pub const SCRIPT: &str = "hosts/dawn/host.py";

fn repo() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// The host's script.
pub fn script() -> PathBuf {
    repo().join(SCRIPT)
}

/// The Python of the host's virtual environment: `$SSAOGEN_PYTHON_VENV/bin/python`, else
/// `target/python-venv/bin/python`. An error (never a skip) when it is missing.
pub fn python() -> Result<PathBuf> {
    let venv = std::env::var_os(VENV_VAR).map(PathBuf::from).unwrap_or_else(|| repo().join(VENV));
    let python = venv.join("bin").join("python");
    if python.is_file() {
        Ok(python)
    } else {
        Err(Error::Gpu(format!(
            "the Dawn host's Python is missing: {} (scripts/test.sh makes it: python3 -m venv {VENV} and pip \
             install -r hosts/dawn/requirements.txt; or set {VENV_VAR})",
            python.display()
        )))
    }
}

/// Runs a variant folder on a G-buffer folder (one with gbuffer.json) with the Dawn host.
pub fn run(variant_dir: &Path, folder: &Path) -> Result<Rendered> {
    Ok(run_batch(&[(variant_dir, folder)])?.remove(0))
}

/// Runs every (variant folder, G-buffer folder) pair in one host process (Python, numpy and
/// Dawn start once) and reads each result back, in order.
pub fn run_batch(jobs: &[(&Path, &Path)]) -> Result<Vec<Rendered>> {
    let python = python()?;
    let scratch = crate::gpu::scratch_dir("dawn")?;
    let outs: Vec<PathBuf> = (0..jobs.len()).map(|i| scratch.path().join(format!("run-{i}"))).collect();
    let list: String = jobs
        .iter()
        .zip(&outs)
        .map(|((v, g), o)| {
            let paths = [*v, *g, o.as_path()].map(|p| p.display().to_string());
            if paths.iter().any(|p| p.contains(['\t', '\n'])) {
                return Err(Error::Gpu(format!("a path with a tab or newline cannot go to the Dawn host: {paths:?}")));
            }
            Ok(paths.join("\t") + "\n")
        })
        .collect::<Result<_>>()?;
    let list_path = scratch.path().join("jobs.tsv");
    std::fs::write(&list_path, list).map_err(|e| Error::io(&list_path, e))?;
    let out = std::process::Command::new(&python)
        .arg(script())
        .arg("--batch")
        .arg(&list_path)
        .output()
        .map_err(|e| Error::io(&python, e))?;
    if !out.status.success() {
        return Err(Error::Gpu(format!(
            "the Dawn host failed ({}):\n{}{}",
            out.status,
            String::from_utf8_lossy(&out.stdout),
            String::from_utf8_lossy(&out.stderr)
        )));
    }
    let stdout = String::from_utf8_lossy(&out.stdout);
    jobs.iter()
        .zip(&outs)
        .map(|((v, _), o)| {
            // "dawn: NAME on ADAPTER -> OUT", one line per run.
            let adapter = stdout
                .lines()
                .find(|l| l.ends_with(&format!("-> {}", o.display())))
                .and_then(|l| l.split_once(" on ")?.1.rsplit_once(" -> ").map(|(a, _)| a.to_owned()))
                .unwrap_or_default();
            read(&Reflection::load(v)?, o, format!("Dawn on {adapter}"))
        })
        .collect()
}

/// What the host wrote into `dir`, as the runner's [`Rendered`]: occlusion is 1 - visibility.
fn read(layout: &Reflection, dir: &Path, adapter: String) -> Result<Rendered> {
    let results = &layout.results;
    let output_file = if results.visibility.is_some() { "visibility_output.exr" } else { "final.exr" };
    let (width, height, final_color) = image_io::read_exr_rgba(&dir.join(output_file))?;
    let n = (width * height) as usize;
    let occlusion = |file: &str| -> Result<(u32, u32, Vec<f32>)> {
        let (w, h, v) = image_io::read_exr_gray(&dir.join(file))?;
        Ok((w, h, crate::render::visibility(&v)))
    };
    let (ao, (ao_raw, ao_raw_size)) = match results.ao {
        Some(_) => {
            let (_, _, ao) = occlusion("visibility.exr")?;
            let (rw, rh, raw) = occlusion("visibility_raw.exr")?;
            (ao, (raw, (rw, rh)))
        }
        None => (vec![0.0; n], (vec![0.0; n], (width, height))),
    };
    let rgb = |name: &Option<String>, file: &str| -> Result<Vec<[f32; 3]>> {
        match name {
            Some(_) => Ok(image_io::read_exr_rgba(&dir.join(file))?.2.iter().map(|t| [t[0], t[1], t[2]]).collect()),
            None => Ok(vec![[0.0; 3]; n]),
        }
    };
    Ok(Rendered {
        width,
        height,
        adapter,
        ao_raw,
        ao_raw_size,
        ao,
        bleed: rgb(&results.bleed, "bleed.exr")?,
        bent_normal: rgb(&results.bent_normal, "bent_normal.exr")?,
        has_bent_normal: results.bent_normal.is_some(),
        visibility_output: results.visibility.is_some(),
        final_color,
        pass_ns: Vec::new(),
    })
}
