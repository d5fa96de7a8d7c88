//! Scene files: every committed scene loads; bad input gives a clear error that starts
//! with the file path and names the line or the field, and never panics.

use std::path::{Path, PathBuf};

use ssaogen::scene::{Camera, Object, Scene, SceneError};

fn scenes_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("scenes")
}

fn temp_dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("ssaogen-scene-load-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).expect("temp dir");
    d
}

/// Parses `text` as the file `bad.ron` and returns the error message.
fn error_of(text: &str) -> String {
    match Scene::parse(text, Path::new("some/dir/bad.ron")) {
        Ok(_) => panic!("expected an error for:\n{text}"),
        Err(e) => {
            let msg = e.to_string();
            assert!(msg.starts_with("some/dir/bad.ron"), "message must start with the path: {msg}");
            msg
        }
    }
}

/// A value error on the one-line `text` reads `some/dir/bad.ron:1:COL: FIELD: ...`, and COL is
/// where one of FIELD's names is written (the deepest one the text has: a defaulted field
/// points at the struct holding it), or an element when FIELD ends in an index.
fn points_at_field(text: &str, msg: &str, field: &str) {
    let rest = msg.strip_prefix("some/dir/bad.ron:1:").unwrap_or_else(|| panic!("no line 1 in: {msg}"));
    let col: usize = rest.split(':').next().unwrap().parse().unwrap_or_else(|_| panic!("no column in: {msg}"));
    let at: String = text.chars().skip(col - 1).collect();
    let parts: Vec<&str> = field.split('.').map(|p| p.split([' ', '[']).next().unwrap()).collect();
    let named = parts.iter().any(|n| at.starts_with(&format!("{n}:")));
    let element =
        parts.last().unwrap().parse::<usize>().is_ok() && at.starts_with(|c: char| c.is_ascii_digit() || c == '-');
    assert!(named || element, "{msg}\npoints at `{at}` in {text}");
}

const CAM: &str = "camera: Perspective(position: (0, 1, 5), target: (0, 0, 0))";

#[test]
fn every_committed_scene_loads() {
    let mut names = Vec::new();
    for entry in std::fs::read_dir(scenes_dir()).expect("scenes/") {
        let path = entry.expect("entry").path();
        if path.extension().is_some_and(|e| e == "ron") {
            let scene = Scene::load(&path).unwrap_or_else(|e| panic!("{e}"));
            let (w, h) = scene.size();
            assert!((128..=160).contains(&w) && (128..=160).contains(&h), "{}: test size", path.display());
            // Keep test scenes modest (contract with the shader tests).
            assert_eq!(scene.camera().near(), 0.1);
            assert_eq!(scene.camera().far(), 100.0);
            names.push(path.file_stem().unwrap().to_string_lossy().into_owned());
        }
    }
    names.sort();
    for want in ["box_field", "cornell", "crease_corner", "open_plane", "sphere_on_plane", "torus_knot"] {
        assert!(names.iter().any(|n| n == want), "missing scenes/{want}.ron");
    }
}

#[test]
fn defaults_are_applied() {
    let s = Scene::parse(&format!("({CAM})"), Path::new("x.ron")).unwrap();
    assert_eq!(s.size(), (256, 256));
    assert_eq!(s.desc.ambient, [0.1, 0.1, 0.1]);
    assert_eq!(s.desc.background, [0.5, 0.7, 1.0]);
    match s.camera() {
        Camera::Perspective { up, fov_y_degrees, near, far, .. } => {
            assert_eq!((*up, *fov_y_degrees, *near, *far), ([0.0, 1.0, 0.0], 60.0, 0.1, 100.0));
        }
        other => panic!("{other:?}"),
    }
    let s =
        Scene::parse(&format!("({CAM}, objects: [Sphere(center: (0, 0, 0), radius: 1)])"), Path::new("x.ron")).unwrap();
    assert_eq!(s.desc.objects[0].albedo(), [0.8, 0.8, 0.8]);
    assert!(matches!(s.desc.objects[0], Object::Sphere { .. }));
}

#[test]
fn syntax_errors_give_line_and_column() {
    let msg = error_of(&format!("(\n    {CAM},\n    objects: [Spher(center: (0, 0, 0), radius: 1)],\n)"));
    assert!(msg.starts_with("some/dir/bad.ron:3:"), "{msg}");
    assert!(msg.contains("Spher"), "{msg}");
    let msg = error_of("(camera: Perspective(position: (0, 1), target: (0, 0, 0)))");
    assert!(msg.starts_with("some/dir/bad.ron:1:"), "{msg}");
    let msg = error_of("(camera: ");
    assert!(msg.starts_with("some/dir/bad.ron:1:"), "{msg}");
    assert!(matches!(Scene::parse("(", Path::new("a.ron")), Err(SceneError::Parse { line: 1, .. })));
}

#[test]
fn unknown_fields_are_rejected() {
    let msg = error_of(&format!("({CAM}, objects: [Sphere(center: (0, 0, 0), radius: 1, radiuss: 2)])"));
    assert!(msg.contains("radiuss"), "{msg}");
    let msg = error_of(&format!("({CAM}, colour: (1, 1, 1))"));
    assert!(msg.contains("colour"), "{msg}");
    let msg = error_of("(camera: Perspective(position: (0, 1, 5), target: (0, 0, 0), fovy: 3))");
    assert!(msg.contains("fovy"), "{msg}");
    let msg =
        error_of(&format!("({CAM}, objects: [Mesh(path: \"m.obj\", transform: (translate: (0, 0, 0), scael: 2))])"));
    assert!(msg.contains("scael"), "{msg}");
}

#[test]
fn out_of_range_values_name_the_field() {
    let cases: &[(&str, &str)] = &[
        ("(camera: Perspective(position: (0, 1, 5), target: (0, 0, 0), near: 0))", "camera.near"),
        ("(camera: Perspective(position: (0, 1, 5), target: (0, 0, 0), near: -1))", "camera.near"),
        ("(camera: Perspective(position: (0, 1, 5), target: (0, 0, 0), near: 2, far: 1))", "camera.far"),
        ("(camera: Perspective(position: (0, 1, 5), target: (0, 0, 0), far: inf))", "camera.far"),
        ("(camera: Perspective(position: (0, 1, 5), target: (0, 0, 0), fov_y_degrees: 180))", "camera.fov_y_degrees"),
        ("(camera: Perspective(position: (0, 1, 5), target: (0, 0, 0), fov_y_degrees: 0))", "camera.fov_y_degrees"),
        ("(camera: Perspective(position: (0, 1, 5), target: (0, 1, 5)))", "camera.target"),
        ("(camera: Perspective(position: (0, 5, 0), target: (0, 0, 0)))", "camera.up"),
        ("(camera: Perspective(position: (NaN, 1, 5), target: (0, 0, 0)))", "camera.position"),
        ("(camera: Orthographic(position: (0, 1, 5), target: (0, 0, 0), view_height: 0))", "camera.view_height"),
    ];
    for (text, field) in cases {
        let msg = error_of(text);
        assert!(msg.contains(field), "{text}\n=> {msg}");
        points_at_field(text, &msg, field);
    }
    let with = |body: &str| format!("({CAM}, {body})");
    let cases: Vec<(String, &str)> = vec![
        (with("size: (0, 10)"), "size.0"),
        (with("size: (10, 9000)"), "size.1"),
        (with("objects: [Sphere(center: (0, 0, 0), radius: -1)]"), "objects[0] (Sphere).radius"),
        (with("objects: [Sphere(center: (0, 0, 0), radius: NaN)]"), "objects[0] (Sphere).radius"),
        (with("objects: [Plane(point: (0, 0, 0), normal: (0, 1, 0)), Disk(center: (0, 0, 0), normal: (0, 0, 0), radius: 1)]"), "objects[1] (Disk).normal"),
        (with("objects: [Box(min: (0, 0, 0), max: (1, 0, 1))]"), "objects[0] (Box).max"),
        (with("objects: [RotatedBox(center: (0, 0, 0), half_extents: (1, 0, 1))]"), "objects[0] (RotatedBox).half_extents.1"),
        (with("objects: [Sphere(center: (0, 0, 0), radius: 1, albedo: (1, -1, 1))]"), "objects[0] (Sphere).albedo"),
        (with("objects: [Bowl(center: (0, 0, 0), radius: 0)]"), "objects[0] (Bowl).radius"),
        (with("lights: [Directional(direction: (0, 0, 0))]"), "lights[0] (Directional).direction"),
        (with("lights: [Directional(direction: (0, -1, 0), intensity: -2)]"), "lights[0] (Directional).intensity"),
        (with("ambient: (inf, 0, 0)"), "ambient"),
        (with("objects: [Mesh(path: \"m.obj\", transform: (scale: 0))]"), "objects[0] (Mesh).transform.scale"),
    ];
    for (text, field) in &cases {
        let msg = error_of(text);
        assert!(msg.contains(field), "{text}\n=> {msg}");
        points_at_field(text, &msg, field);
    }
}

#[test]
fn missing_scene_file_names_it() {
    let p = Path::new("definitely/not/here.ron");
    let e = Scene::load(p).unwrap_err();
    assert!(matches!(e, SceneError::Read(_)));
    assert!(e.to_string().starts_with("definitely/not/here.ron: "), "{e}");
}

#[test]
fn mesh_problems_are_errors_not_panics() {
    let dir = temp_dir("mesh");
    let scene =
        |mesh: &str| format!("({CAM}, objects: [Plane(point: (0, 0, 0), normal: (0, 1, 0)), Mesh(path: \"{mesh}\")])");
    let path = dir.join("s.ron");
    // Missing file.
    let e = Scene::parse(&scene("nope.obj"), &path).unwrap_err();
    let msg = e.to_string();
    assert!(matches!(e, SceneError::Mesh { .. }), "{msg}");
    assert!(msg.starts_with(&path.display().to_string()), "{msg}");
    assert!(msg.contains("objects[1] (Mesh).path") && msg.contains("nope.obj"), "{msg}");
    // Face index out of range.
    std::fs::write(dir.join("bad.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n").unwrap();
    let msg = Scene::parse(&scene("bad.obj"), &path).unwrap_err().to_string();
    assert!(msg.contains("bad.obj"), "{msg}");
    // Garbage numbers.
    std::fs::write(dir.join("junk.obj"), "v a b c\nf 1 1 1\n").unwrap();
    let msg = Scene::parse(&scene("junk.obj"), &path).unwrap_err().to_string();
    assert!(msg.contains("junk.obj"), "{msg}");
    // No triangles at all.
    std::fs::write(dir.join("empty.obj"), "# nothing\n").unwrap();
    let msg = Scene::parse(&scene("empty.obj"), &path).unwrap_err().to_string();
    assert!(msg.contains("no triangles"), "{msg}");
    // A good one, relative to the scene's folder, with a quad that gets triangulated.
    std::fs::write(dir.join("quad.obj"), "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n").unwrap();
    let s = Scene::parse(&scene("quad.obj"), &path).unwrap();
    assert_eq!(s.geometry.primitives().len(), 2);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn content_hash_tracks_scene_and_mesh_bytes() {
    let dir = temp_dir("hash");
    let path = dir.join("s.ron");
    let text = format!("({CAM}, objects: [Mesh(path: \"m.obj\")])");
    std::fs::write(dir.join("m.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n").unwrap();
    let a = Scene::parse(&text, &path).unwrap().content_hash();
    assert_eq!(a, Scene::parse(&text, &path).unwrap().content_hash());
    std::fs::write(dir.join("m.obj"), "v 0 0 0\nv 2 0 0\nv 0 1 0\nf 1 2 3\n").unwrap();
    let b = Scene::parse(&text, &path).unwrap().content_hash();
    assert_ne!(a, b, "mesh bytes must change the hash");
    let c = Scene::parse(&text.replace("(0, 1, 5)", "(0, 1, 6)"), &path).unwrap().content_hash();
    assert_ne!(b, c, "scene bytes must change the hash");
    let _ = std::fs::remove_dir_all(&dir);
}

/// In every committed scene, `objects[i]` and `lights[i]` locate (for errors found after
/// parsing) at the text of that object or light.
#[test]
fn committed_scenes_locate_their_objects() {
    use ssaogen::locate::{exact, Seg};
    let mut located = 0;
    for dir in [scenes_dir(), scenes_dir().join("hard"), scenes_dir().join("plan")] {
        for entry in std::fs::read_dir(&dir).expect("scenes folder") {
            let path = entry.expect("entry").path();
            if path.extension().is_none_or(|e| e != "ron") {
                continue;
            }
            let text = std::fs::read_to_string(&path).unwrap();
            let scene = Scene::parse(&text, &path).unwrap_or_else(|e| panic!("{e}"));
            let lines: Vec<&str> = text.lines().collect();
            let kinds = scene.desc.objects.iter().map(|o| ("objects", o.kind()));
            let lights = scene.desc.lights.iter().map(|_| ("lights", "Directional"));
            let mut index = std::collections::HashMap::new();
            for (list, kind) in kinds.chain(lights) {
                let i = index.entry(list).or_insert(0usize);
                let pos = exact(&text, &[Seg::Field(list), Seg::Index(*i)])
                    .unwrap_or_else(|| panic!("{}: {list}[{i}] not located", path.display()));
                let at: String = lines[pos.line - 1].chars().skip(pos.col - 1).collect();
                assert!(at.starts_with(kind), "{}: {list}[{i}] located at `{at}`", path.display());
                *i += 1;
                located += 1;
            }
        }
    }
    assert!(located > 20, "only {located} objects and lights located");
}

/// A mesh whose every triangle has zero area draws nothing, like an empty one: both are refused
/// with the same kind of error (exit 2 from the binary, naming the scene, the field and the mesh,
/// nothing written). A mesh with some degenerate triangles still loads, without them.
#[test]
fn zero_area_meshes_are_refused_like_empty_ones() {
    let dir = temp_dir("zero-area");
    let scene =
        |mesh: &str| format!("({CAM}, objects: [Plane(point: (0, 0, 0), normal: (0, 1, 0)), Mesh(path: \"{mesh}\")])");
    let path = dir.join("s.ron");
    // A point repeated, three collinear points, and a quad folded onto a line.
    let flat = "v 0 0 0\nv 1 0 0\nv 2 0 0\nv 0 1 0\nf 1 1 1\nf 1 2 3\nf 1 2 3 2\n";
    std::fs::write(dir.join("flat.obj"), flat).unwrap();
    std::fs::write(dir.join("empty.obj"), "# nothing\n").unwrap();
    for (mesh, want) in [
        ("flat.obj", "contains no triangles with non-zero area (all 4 are degenerate)"),
        ("empty.obj", "contains no triangles"),
    ] {
        let e = Scene::parse(&scene(mesh), &path).unwrap_err();
        let msg = e.to_string();
        assert!(matches!(e, SceneError::Mesh { .. }), "{mesh}: {msg}");
        // `file:line:col: field: mesh M: ...`, the position of the mesh's `path`.
        let field = format!(": objects[1] (Mesh).path: mesh {}: ", dir.join(mesh).display());
        let at = msg.strip_prefix(&format!("{}:1:", path.display())).and_then(|rest| rest.split_once(&field));
        assert!(at.is_some_and(|(col, _)| col.parse::<u32>().is_ok()) && msg.contains(want), "{mesh}: {msg}");
        std::fs::write(&path, scene(mesh)).unwrap();
        let out = dir.join(format!("out-{mesh}"));
        let run = std::process::Command::new(env!("CARGO_BIN_EXE_ssaogen"))
            .args(["gbuffer", "--scene"])
            .arg(&path)
            .arg("--out")
            .arg(&out)
            .output()
            .unwrap();
        let stderr = String::from_utf8_lossy(&run.stderr);
        assert_eq!(run.status.code(), Some(2), "{mesh}: {stderr}");
        assert!(stderr.starts_with(&format!("error: {}", path.display())) && stderr.contains(want), "{mesh}: {stderr}");
        assert!(!out.exists(), "{mesh}: bad input wrote {}", out.display());
    }
    // One good triangle among the degenerate ones: it alone is kept.
    std::fs::write(dir.join("mixed.obj"), format!("{flat}f 1 2 4\n")).unwrap();
    let s = Scene::parse(&scene("mixed.obj"), &path).unwrap();
    assert_eq!(s.geometry.primitives().len(), 1);
    let _ = std::fs::remove_dir_all(&dir);
}
