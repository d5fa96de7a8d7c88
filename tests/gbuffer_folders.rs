//! G-buffer folders through the built binary: every `tests/gbuffer_folders/*.ron` names a scene,
//! a variant whose profile or inputs is a convention, and how `gbuffer --exr` is told to write
//! that convention. The folder it writes, rendered with `render --gbuffer` in all five languages,
//! must give bit for bit what `render --scene` gives (the same encoded values are uploaded); and
//! `render --scene` in the convention must stay within that encoding's budget of the canonical
//! inputs' render (tests/conventions.rs). Adding a file adds a case.

use crate::common;
use crate::conventions::Budget;

use std::path::Path;

use serde::Deserialize;

use ssaogen::image_io;
use ssaogen::metrics;
use ssaogen::variant::{Inputs, Variant};

/// One tests/gbuffer_folders/*.ron file (tests/dawn_host.rs runs them through Dawn too).
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct Case {
    /// The scene, and the size its G-buffer is written and rendered at.
    pub scene: String,
    pub size: String,
    /// The variant rendered (RON text); its profile or inputs is the convention.
    pub variant: String,
    /// Added to `gbuffer --exr`: `["--profile", "P"]`, or `["--variant", "[VARIANT]"]` (the
    /// variant above); none for the canonical inputs.
    #[serde(default)]
    pub gbuffer: Vec<String>,
    /// How far the convention's render may be from the canonical inputs' render.
    pub budget: Budget,
}

fn run(args: &[&str]) {
    let out = common::ssaogen(common::root(), args);
    assert!(out.status.success(), "{}", common::describe(args, &out));
}

/// Every value of an EXR the render wrote.
fn exr_values(path: &Path) -> Vec<f32> {
    let rgba = path.ends_with("final.exr") || path.ends_with("visibility_output.exr");
    let names: &[&str] = if rgba { &["R", "G", "B", "A"] } else { &["Y"] };
    let (_, _, channels) = image_io::read_exr_channels(path, names).unwrap_or_else(|e| panic!("{e}"));
    channels.concat()
}

#[test]
fn a_written_folder_renders_as_its_scene_does() {
    let files = common::files(&common::root().join("tests/gbuffer_folders"), "ron");
    assert!(files.len() >= 4, "tests/gbuffer_folders/ lost cases: {files:?}");
    let mut failures = Vec::new();
    for file in files {
        let name = common::stem(&file);
        let options = ron::Options::default().with_default_extension(ron::extensions::Extensions::IMPLICIT_SOME);
        let case: Case = options
            .from_str(&std::fs::read_to_string(&file).unwrap())
            .unwrap_or_else(|e| panic!("{}: {e}", file.display()));
        let tmp = tempfile::Builder::new()
            .prefix(&format!("gbuffer-folder-{name}-"))
            .tempdir_in(env!("CARGO_TARGET_TMPDIR"))
            .unwrap();
        let at = |p: &str| tmp.path().join(p).to_str().unwrap().to_owned();
        let variant = Variant::from_ron(&case.variant, &file).unwrap_or_else(|e| panic!("{e}"));
        let mut canonical = variant.clone();
        if let Some(ao) = canonical.ao.as_mut() {
            (ao.inputs, ao.profile) = (Inputs::default(), None);
        }
        // Canonical depth reads no depth_scale.
        canonical.params.depth_scale = None;
        std::fs::write(at("variant.ron"), &case.variant).unwrap();
        std::fs::write(at("canonical.ron"), canonical.to_ron()).unwrap();
        let (scene, size) = (case.scene.as_str(), case.size.as_str());
        let folder = at("folder");
        let extra: Vec<String> = case.gbuffer.iter().map(|a| a.replace("[VARIANT]", &at("variant.ron"))).collect();
        let mut write = vec!["gbuffer", "--scene", scene, "--size", size, "--exr", "--out", &folder];
        write.extend(extra.iter().map(String::as_str));
        run(&write);
        let descriptor = format!("{folder}/gbuffer.ron");
        let (from_folder, from_scene, truth) = (at("from-folder"), at("from-scene"), at("canonical-render"));
        let variant_file = at("variant.ron");
        run(&[
            "render",
            "--gbuffer",
            &descriptor,
            "--variant",
            &variant_file,
            "--target",
            "all",
            "--out",
            &from_folder,
        ]);
        run(&[
            "render",
            "--scene",
            scene,
            "--size",
            size,
            "--variant",
            &variant_file,
            "--target",
            "all",
            "--out",
            &from_scene,
        ]);
        run(&["render", "--scene", scene, "--size", size, "--variant", &at("canonical.ron"), "--out", &truth]);
        // What the last pass wrote: the final color, or the visibility (a profile's default output).
        let last = if Path::new(&truth).join("final.exr").exists() { "final.exr" } else { "visibility_output.exr" };
        for language in ["wgsl", "spirv", "hlsl", "glsl", "glsl-es"] {
            for image in ["visibility.exr", "visibility_raw.exr", last] {
                let a = exr_values(&Path::new(&from_folder).join(language).join(image));
                let b = exr_values(&Path::new(&from_scene).join(language).join(image));
                let differ = a.iter().zip(&b).filter(|(x, y)| x.to_bits() != y.to_bits()).count();
                if a.len() != b.len() || differ > 0 {
                    failures.push(format!(
                        "{name}: {language}/{image} from the folder differs from the scene's in {differ} values"
                    ));
                }
            }
        }
        let (max_allowed, mean_allowed) = case.budget.limits(variant.precision());
        let read = |dir: &str, image: &str| exr_values(&Path::new(dir).join(image));
        let ao = metrics::diff(&read(&format!("{from_scene}/wgsl"), "visibility.exr"), &read(&truth, "visibility.exr"));
        let color = metrics::diff(&read(&format!("{from_scene}/wgsl"), last), &read(&truth, last));
        let (max, mean) = (ao.max_abs.max(color.max_abs), ao.mean_abs.max(color.mean_abs));
        if !(max <= max_allowed) || !(mean <= mean_allowed) || ao.nonfinite_mismatch + color.nonfinite_mismatch > 0 {
            failures.push(format!(
                "{name}: render --scene in the convention is max {max:.2e} mean {mean:.2e} from the canonical inputs' \
                 render; budget {:?} is {max_allowed:.0e} / {mean_allowed:.0e}",
                case.budget
            ));
        }
        println!(
            "{name}: bit-identical to render --scene; against the canonical inputs max {max:.2e}, mean {mean:.2e}"
        );
    }
    assert!(failures.is_empty(), "{} failures:\n{}", failures.len(), failures.join("\n"));
}

/// The README's example descriptor parses and passes the descriptor's checks, and says what
/// `gbuffer --exr --profile UnityUrpOpenGl` writes for scenes/cornell.ron.
#[test]
fn readme_descriptor_example_is_valid() {
    use ssaogen::gbuffer_folder::{Descriptor, Projection};
    let readme = std::fs::read_to_string(common::root().join("README.md")).unwrap();
    let section = &readme[readme.find("### Your own frames").expect("README has the section")..];
    let start = section.find("```ron\n").expect("the section has a RON example") + "```ron\n".len();
    let text = &section[start..start + section[start..].find("```").unwrap()];
    let d = Descriptor::parse(text, Path::new("README.md")).unwrap_or_else(|e| panic!("{e}"));
    let scene = ssaogen::scene::Scene::load(&common::root().join("scenes/cornell.ron")).unwrap();
    assert_eq!((d.width, d.height), scene.size());
    let ssaogen::scene::Camera::Perspective { fov_y_degrees, near, far, .. } = *scene.camera() else {
        panic!("cornell's camera is a perspective one")
    };
    assert_eq!(d.projection, Projection::Perspective { fov_y_degrees, near, far });
    assert_eq!(d.profile, Some(ssaogen::variant::Profile::UnityUrpOpenGl));
}
