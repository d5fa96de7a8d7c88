//! The real validators that gate emitted code: tint (WGSL), glslangValidator (GLSL), glslc
//! (shaderc's driver of glslang's HLSL front end: the emitted HLSL and its engine ports, many
//! entry points or files per process; glslangValidator's own HLSL path for XeGTAO and for naming
//! the culprit of a failed batch) and spirv-val (SPIR-V). A missing tool is an error that says how
//! to install it, never a silent pass.

use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::{Mutex, OnceLock};

use crate::error::{Error, Result};

#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Tool {
    Tint,
    Glslang,
    Glslc,
    SpirvVal,
}

impl Tool {
    pub fn binary(self) -> &'static str {
        match self {
            Tool::Tint => "tint",
            Tool::Glslang => "glslangValidator",
            Tool::Glslc => "glslc",
            Tool::SpirvVal => "spirv-val",
        }
    }

    pub fn install_hint(self) -> &'static str {
        match self {
            Tool::Tint => {
                "tint is Dawn's WGSL compiler; build it from dawn.googlesource.com or \
                           put a prebuilt `tint` on PATH"
            }
            Tool::Glslang => "apt-get install glslang-tools",
            Tool::Glslc => "apt-get install glslc",
            Tool::SpirvVal => "apt-get install spirv-tools",
        }
    }

    /// Fails with install instructions when the tool is not on PATH.
    pub fn require(self) -> Result<()> {
        match Command::new(self.binary()).arg("--version").output() {
            Ok(_) => Ok(()),
            Err(_) => Err(Error::MissingTool { tool: self.binary(), install: self.install_hint() }),
        }
    }

    fn run(self, args: &[&str], file: &Path) -> Result<()> {
        self.run_in(None, args, file)
    }

    /// `file` is the one an error names; `dir` the working directory, if not this process's.
    fn run_in(self, dir: Option<&Path>, args: &[&str], file: &Path) -> Result<()> {
        let mut command = Command::new(self.binary());
        if let Some(dir) = dir {
            command.current_dir(dir);
        }
        let output = command
            .args(args)
            .output()
            .map_err(|_| Error::MissingTool { tool: self.binary(), install: self.install_hint() })?;
        if output.status.success() {
            Ok(())
        } else {
            let mut text = String::from_utf8_lossy(&output.stdout).into_owned();
            text.push_str(&String::from_utf8_lossy(&output.stderr));
            Err(Error::Rejected { tool: self.binary(), path: file.to_owned(), output: text })
        }
    }
}

pub fn check_wgsl(file: &Path) -> Result<()> {
    let f = file.to_str().unwrap_or_default();
    Tool::Tint.run(&["--format", "wgsl", "-o", "/dev/null", f], file)
}

/// `stage` is glslang's name: vert or frag.
pub fn check_glsl(file: &Path, stage: &str) -> Result<()> {
    Tool::Glslang.run(&["-S", stage, file.to_str().unwrap_or_default()], file)
}

/// [`check_glsl`] for many files of one stage in one glslangValidator process. Each file is
/// still its own compilation unit (no linking), so this passes exactly when every file passes
/// alone; it is much faster because glslang's start-up dominates a small file. The error names
/// the first file and carries glslang's output for all of them: call [`check_glsl`] per file to
/// find which one failed.
pub fn check_glsl_files(files: &[&Path], stage: &str) -> Result<()> {
    let Some(first) = files.first() else { return Ok(()) };
    let mut args = vec!["-S", stage];
    args.extend(files.iter().map(|f| f.to_str().unwrap_or_default()));
    Tool::Glslang.run(&args, first)
}

pub fn check_spirv(file: &Path) -> Result<()> {
    Tool::SpirvVal.run(&["--target-env", "vulkan1.0", file.to_str().unwrap_or_default()], file)
}

/// Compiles one HLSL entry point to SPIR-V with glslang's HLSL front end (`-D -V`).
///
/// A text, entry point and stage that compiled once in this process are not compiled again: the
/// SPIR-V is written from memory (see [`CompiledHlsl`]). Failures always run glslang.
pub fn compile_hlsl(file: &Path, entry: &str, stage: &str, out_spv: &Path) -> Result<()> {
    let text = std::fs::read(file).map_err(|e| Error::io(file, e))?;
    // An #include reads other files, which the text does not show: those always compile.
    let memo = !has_include(&text);
    if memo {
        if let Some(spv) = CompiledHlsl::get(Tool::Glslang, &text, entry, stage) {
            return std::fs::write(out_spv, spv).map_err(|e| Error::io(out_spv, e));
        }
    }
    run_glslang_hlsl(file, entry, stage, out_spv)?;
    if memo {
        let spv = std::fs::read(out_spv).map_err(|e| Error::io(out_spv, e))?;
        CompiledHlsl::put(Tool::Glslang, text, entry, stage, spv);
    }
    Ok(())
}

/// The SPIR-V of every HLSL entry point compiled in this process, by the exact text, entry point
/// and stage. glslang's output depends on nothing else, and a process that compiles the same
/// emitted file more than once is common: the test suite validates each emitted file and then
/// renders it, and glslang's start-up (about 50 ms of CPU, its built-in tables) is most of a small
/// entry point's compile.
struct CompiledHlsl;

/// By text, then by (compiler, entry point, stage): glslangValidator's and glslc's SPIR-V differ.
type HlslByText = HashMap<Vec<u8>, HashMap<(Tool, String, String), Vec<u8>>>;

impl CompiledHlsl {
    fn table() -> std::sync::MutexGuard<'static, HlslByText> {
        static TABLE: OnceLock<Mutex<HlslByText>> = OnceLock::new();
        // A panic elsewhere while the lock was held leaves the table whole: take it back.
        TABLE.get_or_init(Default::default).lock().unwrap_or_else(|poisoned| poisoned.into_inner())
    }

    fn get(tool: Tool, text: &[u8], entry: &str, stage: &str) -> Option<Vec<u8>> {
        Self::table().get(text)?.get(&(tool, entry.to_owned(), stage.to_owned())).cloned()
    }

    fn put(tool: Tool, text: Vec<u8>, entry: &str, stage: &str, spv: Vec<u8>) {
        Self::table().entry(text).or_default().insert((tool, entry.to_owned(), stage.to_owned()), spv);
    }
}

/// [`compile_hlsl`]'s check for one entry point and stage of many HLSL files in one process:
/// glslc compiles each file on its command line as a module of its own (glslangValidator links
/// same-stage files into one module, which refuses a second entry point), and glslang's start-up
/// (its built-in tables, about 55 ms of CPU against about 80 for an emitted entry point) is paid
/// once. Writes `<out_dir>/<file stem>.spv` per file, so the stems must differ. The error names the
/// first file and carries glslc's output for all of them: call [`compile_hlsl`] per file to find
/// which one failed.
pub fn compile_hlsl_files(files: &[&Path], entry: &str, stage: &str, out_dir: &Path) -> Result<()> {
    let Some(first) = files.first() else { return Ok(()) };
    let mut stems = std::collections::HashSet::new();
    if let Some(twin) = files.iter().find(|f| !stems.insert(f.file_stem())) {
        return Err(Error::Rejected {
            tool: Tool::Glslc.binary(),
            path: twin.to_path_buf(),
            output: "two files of one batch have the same name; their SPIR-V would collide".to_owned(),
        });
    }
    let absolute: Vec<std::path::PathBuf> =
        files.iter().map(|f| std::path::absolute(f).map_err(|e| Error::io(*f, e))).collect::<Result<_>>()?;
    let (stage_arg, entry_arg) = (format!("-fshader-stage={stage}"), format!("-fentry-point={entry}"));
    let mut args = vec![stage_arg.as_str(), entry_arg.as_str()];
    args.extend(absolute.iter().map(|f| f.to_str().unwrap_or_default()));
    run_glslc(out_dir, &args, first)?;
    for file in files {
        let text = std::fs::read(file).map_err(|e| Error::io(file, e))?;
        let stem = file.file_stem().unwrap_or_default().to_string_lossy();
        remember_glslc(text, entry, stage, &out_dir.join(format!("{stem}.spv")))?;
    }
    Ok(())
}

/// Every entry point of one HLSL file, `(entry, stage)` with glslang's stage names, compiled by
/// one glslc process: its `-fshader-stage` and `-fentry-point` apply to the files after them, so
/// the text is named once per entry point, as a copy `<out_dir>/<entry>.<stage>.hlsl`. Writes
/// and returns `<out_dir>/<entry>.<stage>.spv` in the order of `entries`; one glslc start-up per
/// module instead of one per entry point. What this process already compiled from the same text
/// (here or in [`compile_hlsl_files`], whose SPIR-V is the same bytes) is written from memory.
pub fn compile_hlsl_entry_points(file: &Path, entries: &[(&str, &str)], out_dir: &Path) -> Result<Vec<PathBuf>> {
    let text = std::fs::read(file).map_err(|e| Error::io(file, e))?;
    let spv_of = |entry: &str, stage: &str| out_dir.join(format!("{entry}.{stage}.spv"));
    let mut args: Vec<String> = Vec::new();
    let mut compiled = Vec::new();
    for &(entry, stage) in entries {
        let spv = spv_of(entry, stage);
        if let Some(bytes) = CompiledHlsl::get(Tool::Glslc, &text, entry, stage) {
            std::fs::write(&spv, bytes).map_err(|e| Error::io(&spv, e))?;
        } else if has_include(&text) {
            // A copy elsewhere would not find the files it includes: compile the file itself.
            let absolute = std::path::absolute(file).map_err(|e| Error::io(file, e))?;
            let one = [
                &format!("-fshader-stage={stage}"),
                &format!("-fentry-point={entry}"),
                "-o",
                spv.to_str().unwrap_or_default(),
                absolute.to_str().unwrap_or_default(),
            ];
            run_glslc(out_dir, &one, file)?;
        } else if !compiled.contains(&(entry, stage)) {
            let copy = out_dir.join(format!("{entry}.{stage}.hlsl"));
            std::fs::write(&copy, &text).map_err(|e| Error::io(&copy, e))?;
            args.extend([format!("-fshader-stage={stage}"), format!("-fentry-point={entry}")]);
            args.push(copy.to_string_lossy().into_owned());
            compiled.push((entry, stage));
        }
    }
    if !compiled.is_empty() {
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        run_glslc(out_dir, &args, file)?;
        for &(entry, stage) in &compiled {
            remember_glslc(text.clone(), entry, stage, &spv_of(entry, stage))?;
        }
    }
    Ok(entries.iter().map(|&(entry, stage)| spv_of(entry, stage)).collect())
}

/// glslc on HLSL for Vulkan 1.0 in `dir` (where `-c` writes), with `args` after the common ones.
/// `-Werror`: glslc only warns of a missing entry point, which glslangValidator rejects.
fn run_glslc(dir: &Path, args: &[&str], file: &Path) -> Result<()> {
    let mut all = vec!["-x", "hlsl", "-Werror", "--target-env=vulkan1.0", "-c"];
    all.extend(args);
    Tool::Glslc.run_in(Some(dir), &all, file)
}

/// Keeps glslc's SPIR-V of `text` for [`compile_hlsl_entry_points`] (not for a text with an
/// #include, whose result depends on other files).
fn remember_glslc(text: Vec<u8>, entry: &str, stage: &str, spv: &Path) -> Result<()> {
    if !has_include(&text) {
        let bytes = std::fs::read(spv).map_err(|e| Error::io(spv, e))?;
        CompiledHlsl::put(Tool::Glslc, text, entry, stage, bytes);
    }
    Ok(())
}

fn has_include(text: &[u8]) -> bool {
    text.windows(8).any(|w| w == b"#include")
}

/// glslang's name (`-S`, `-fshader-stage`) for a reflection.json stage.
pub fn glslang_stage(stage: &str) -> Option<&'static str> {
    match stage {
        "vertex" => Some("vert"),
        "fragment" => Some("frag"),
        "compute" => Some("comp"),
        _ => None,
    }
}

fn run_glslang_hlsl(file: &Path, entry: &str, stage: &str, out_spv: &Path) -> Result<()> {
    let args = [
        "-D",
        "-V",
        "-e",
        entry,
        "-S",
        stage,
        file.to_str().unwrap_or_default(),
        "-o",
        out_spv.to_str().unwrap_or_default(),
    ];
    Tool::Glslang.run(&args, file)
}
