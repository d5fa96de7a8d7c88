//! The exact CPU G-buffer: known pixels against depths and normals worked out by hand from
//! the camera definition (not through the crate's own ray generator), the sky encoding,
//! unit normals, determinism, orthographic and extreme-depth cameras, previews.

use std::path::{Path, PathBuf};

use glam::DVec3;
use ssaogen::scene::{GBuffer, Scene};

fn scene(name: &str) -> Scene {
    let p = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenes").join(format!("{name}.ron"));
    Scene::load(&p).unwrap_or_else(|e| panic!("{e}"))
}

/// Reversed-Z depth of a point at view distance `d` (perspective), from the projection
/// `perspective_rh(fov, aspect, far, near)`: depth = n (f - d) / ((f - n) d).
fn persp_depth(d: f64, n: f64, f: f64) -> f64 {
    n * (f - d) / ((f - n) * d)
}

struct HandCamera {
    eye: DVec3,
    fwd: DVec3,
    right: DVec3,
    up: DVec3,
    tan_half: f64,
    aspect: f64,
}

impl HandCamera {
    fn new(eye: [f64; 3], target: [f64; 3], fov_deg: f64, w: u32, h: u32) -> Self {
        let eye = DVec3::from(eye);
        let fwd = (DVec3::from(target) - eye).normalize();
        let right = fwd.cross(DVec3::Y).normalize();
        let up = right.cross(fwd);
        HandCamera { eye, fwd, right, up, tan_half: (fov_deg.to_radians() / 2.0).tan(), aspect: w as f64 / h as f64 }
    }
    /// Direction through pixel centre (x, y), row 0 at the top.
    fn dir(&self, x: u32, y: u32, w: u32, h: u32) -> DVec3 {
        let nx = (x as f64 + 0.5) / w as f64 * 2.0 - 1.0;
        let ny = 1.0 - (y as f64 + 0.5) / h as f64 * 2.0;
        (self.fwd + self.right * (nx * self.tan_half * self.aspect) + self.up * (ny * self.tan_half)).normalize()
    }
}

fn assert_close(a: f64, b: f64, rel: f64, what: &str) {
    assert!((a - b).abs() <= rel * b.abs().max(1e-30), "{what}: got {a}, expected {b}");
}

#[test]
fn sphere_on_plane_known_pixels() {
    let s = scene("sphere_on_plane");
    let g = GBuffer::render(&s);
    let (w, h) = (g.width, g.height);
    assert_eq!((w, h), (128, 128));
    let cam = HandCamera::new([0.0, 2.0, 5.5], [0.0, 0.9, 0.0], 45.0, w, h);
    let (near, far) = (0.1f32 as f64, 100.0);

    // Centre pixel: the sphere (centre (0,1,0), r = 1).
    let (x, y) = (w / 2, h / 2);
    let d = cam.dir(x, y, w, h);
    let oc = cam.eye - DVec3::new(0.0, 1.0, 0.0);
    let b = oc.dot(d);
    let t = -b - (b * b - (oc.length_squared() - 1.0)).sqrt();
    let hit = cam.eye + d * t;
    let i = g.index(x, y);
    assert_close(g.depth[i] as f64, persp_depth(t * d.dot(cam.fwd), near, far), 1e-5, "sphere depth");
    assert_eq!(g.albedo[i], [0.8, 0.3, 0.2, 1.0], "hit the sphere");
    let nw = hit - DVec3::new(0.0, 1.0, 0.0);
    let wn = g.world_normal[i];
    assert!((DVec3::new(wn[0] as f64, wn[1] as f64, wn[2] as f64) - nw).length() < 1e-5);
    let wp = g.world_pos[i];
    assert!((DVec3::new(wp[0] as f64, wp[1] as f64, wp[2] as f64) - hit).length() < 1e-5);
    // View-space normal: (n.right, n.up, -n.fwd).
    let vn = DVec3::new(nw.dot(cam.right), nw.dot(cam.up), -nw.dot(cam.fwd));
    let n = g.normal[i];
    assert!((DVec3::new(n[0] as f64, n[1] as f64, n[2] as f64) - vn).length() < 1e-5, "{n:?} vs {vn}");
    assert_eq!(n[3], 1.0);

    // A bottom-row pixel: the floor y = 0, normal +Y.
    let (x, y) = (10, h - 3);
    let d = cam.dir(x, y, w, h);
    let t = -cam.eye.y / d.y;
    let i = g.index(x, y);
    assert_close(g.depth[i] as f64, persp_depth(t * d.dot(cam.fwd), near, far), 1e-5, "floor depth");
    assert_eq!(g.albedo[i], [0.8, 0.8, 0.8, 1.0]);
    assert_eq!(g.world_normal[i], [0.0, 1.0, 0.0]);
    // The floor there is lit (light from above, unshadowed): ambient + cos term.
    let l = DVec3::new(-0.4, -1.0, -0.3).normalize();
    let expect = 0.8 * (0.1 + 2.5 * (-l.y));
    assert_close(g.color[i][0] as f64, expect, 1e-5, "floor colour");

    // The top row looks above the horizon: sky.
    let i = g.index(0, 0);
    assert_eq!(g.depth[i], 0.0);
    assert_eq!(g.color[i], [0.5, 0.7, 1.0, 1.0]);
}

#[test]
fn shadowed_floor_gets_ambient_only() {
    let s = scene("sphere_on_plane");
    let g = GBuffer::render(&s);
    // Find a floor pixel whose point is in the sphere's shadow (computed by hand).
    let l = DVec3::new(-0.4, -1.0, -0.3).normalize();
    let mut checked = 0;
    for i in 0..g.depth.len() {
        if g.depth[i] == 0.0 || g.world_normal[i] != [0.0, 1.0, 0.0] {
            continue;
        }
        let p = DVec3::new(g.world_pos[i][0] as f64, 0.0, g.world_pos[i][2] as f64);
        // Ray from p towards the light (-l) against the unit sphere at (0,1,0).
        let oc = p - DVec3::new(0.0, 1.0, 0.0);
        let b = oc.dot(-l);
        let disc = b * b - (oc.length_squared() - 1.0);
        if disc > 0.05 && -b - disc.sqrt() > 0.0 {
            assert_close(g.color[i][0] as f64, 0.8 * 0.1, 1e-5, "shadowed floor");
            checked += 1;
        }
    }
    assert!(checked > 20, "only {checked} shadow pixels");
}

#[test]
fn every_scene_has_sane_buffers_and_renders_deterministically() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenes");
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_none_or(|e| e != "ron") {
            continue;
        }
        let s = Scene::load(&path).unwrap();
        let g = GBuffer::render(&s);
        let n = (g.width * g.height) as usize;
        for v in [g.depth.len(), g.normal.len(), g.albedo.len(), g.color.len(), g.world_pos.len(), g.world_normal.len()]
        {
            assert_eq!(v, n);
        }
        let mut geometry = 0;
        for i in 0..n {
            let d = g.depth[i];
            assert!((0.0..=1.0).contains(&d), "{}: depth {d}", path.display());
            if d == 0.0 {
                assert_eq!(g.normal[i], [0.0; 4]);
                assert_eq!(g.albedo[i], [0.0; 4]);
                assert_eq!(g.world_normal[i], [0.0; 3]);
                let bg = s.desc.background;
                assert_eq!(g.color[i], [bg[0], bg[1], bg[2], 1.0]);
            } else {
                geometry += 1;
                let nv = g.normal[i];
                let len = (nv[0] * nv[0] + nv[1] * nv[1] + nv[2] * nv[2]).sqrt();
                assert!((len - 1.0).abs() < 1e-5, "{}: |n| = {len}", path.display());
                // (Facing the camera is checked in normals_face_the_camera.)
                assert_eq!(nv[3], 1.0);
                assert_eq!(g.albedo[i][3], 1.0);
                assert!(g.color[i].iter().all(|c| c.is_finite() && *c >= 0.0));
            }
        }
        assert!(geometry > n / 4, "{}: too little geometry", path.display());
        assert_eq!(g, GBuffer::render(&s), "{}: not deterministic", path.display());
    }
}

#[test]
fn normals_face_the_camera() {
    // Cornell: the camera is inside the box opening, every wall is seen from inside.
    for name in ["cornell", "crease_corner", "torus_knot", "box_field"] {
        let s = scene(name);
        let g = GBuffer::render(&s);
        let eye = s.camera().position();
        for i in 0..g.depth.len() {
            if g.depth[i] == 0.0 {
                continue;
            }
            let p = DVec3::from(g.world_pos[i].map(|v| v as f64));
            let n = DVec3::from(g.world_normal[i].map(|v| v as f64));
            assert!(n.dot(eye - p) >= -1e-4, "{name}: pixel {i} normal faces away");
        }
    }
}

#[test]
fn depth_matches_projection_of_world_position() {
    // The depth contract: depth = clip.z / clip.w of the hit under proj * view (f32 matrices
    // as handed to shaders), within f32 rounding.
    for name in ["cornell", "box_field", "torus_knot"] {
        let s = scene(name);
        let g = GBuffer::render(&s);
        let vp = s.camera().projection(g.width, g.height) * s.camera().view();
        for i in (0..g.depth.len()).step_by(7) {
            if g.depth[i] == 0.0 {
                continue;
            }
            let c = vp * glam::Vec3::from(g.world_pos[i]).extend(1.0);
            let d = c.z / c.w;
            assert!(((d - g.depth[i]) / g.depth[i]).abs() < 1e-4, "{name}: {d} vs {}", g.depth[i]);
        }
    }
}

#[test]
fn orthographic_top_down_depth_is_linear() {
    let s = Scene::parse(
        "(camera: Orthographic(position: (0, 5, 0), target: (0, 0, 0), up: (0, 0, -1), view_height: 4, near: 1, far: 11),
          size: (32, 16),
          objects: [Plane(point: (0, 0, 0), normal: (0, 1, 0)), Sphere(center: (0, 1, 0), radius: 1)])",
        Path::new("ortho.ron"),
    )
    .unwrap();
    let g = GBuffer::render(&s);
    for y in 0..16 {
        for x in 0..32 {
            let i = g.index(x, y);
            // Pixel centre in world space: width 8 (aspect 2), up = -Z so row 0 is at -Z.
            let wx = -4.0 + (x as f64 + 0.5) * 0.25;
            let wz = -2.0 + (y as f64 + 0.5) * 0.25;
            let r2 = wx * wx + wz * wz;
            let top = if r2 <= 1.0 { 1.0 + (1.0 - r2).sqrt() } else { 0.0 };
            let view_d = 5.0 - top;
            // orthographic_rh(.., far, near): depth = (far - d) / (far - near).
            let expect = (11.0 - view_d) / 10.0;
            assert!((g.depth[i] as f64 - expect).abs() < 1e-6, "({x},{y}) {} vs {expect}", g.depth[i]);
            let wp = g.world_pos[i];
            assert!((wp[0] as f64 - wx).abs() < 1e-6 && (wp[2] as f64 - wz).abs() < 1e-6);
        }
    }
}

#[test]
fn extreme_near_far_stays_accurate() {
    // near 1e-4, far 1e6, geometry at depth ~1e5: the reversed-Z depth ~1e-9 must still carry
    // the distance to ~1e-5 relative.
    let s = Scene::parse(
        "(camera: Perspective(position: (0, 0, 0), target: (0, 0, -1), fov_y_degrees: 30, near: 0.0001, far: 1000000),
          size: (16, 16),
          objects: [Plane(point: (0, 0, -100000), normal: (0, 0, 1)), Sphere(center: (0, 0, -90000), radius: 3000)])",
        Path::new("extreme.ron"),
    )
    .unwrap();
    let g = GBuffer::render(&s);
    let cam = HandCamera::new([0.0; 3], [0.0, 0.0, -1.0], 30.0, 16, 16);
    let (n, f) = (1e-4f32 as f64, 1e6);
    for (x, y) in [(0, 0), (15, 3), (8, 8), (7, 9)] {
        let d = cam.dir(x, y, 16, 16);
        // Closest of sphere and plane, by hand.
        let c = DVec3::new(0.0, 0.0, -90000.0);
        let b = (-c).dot(d);
        let disc = b * b - (c.length_squared() - 3000.0 * 3000.0);
        let t = if disc >= 0.0 { -b - disc.sqrt() } else { -100000.0 / d.z };
        let view_d = t * d.dot(cam.fwd);
        let i = g.index(x, y);
        assert_close(g.depth[i] as f64, persp_depth(view_d, n, f), 1e-5, "extreme depth");
        // Reconstruct the distance from the stored f32 depth, as a shader would.
        let recon = n * f / (g.depth[i] as f64 * (f - n) + n);
        assert_close(recon, view_d, 1e-5, "reconstructed distance");
    }
}

#[test]
fn geometry_beyond_far_is_sky() {
    let s = Scene::parse(
        "(camera: Perspective(position: (0, 0, 0), target: (0, 0, -1), far: 10), size: (8, 8),
          objects: [Plane(point: (0, 0, -20), normal: (0, 0, 1))])",
        Path::new("far.ron"),
    )
    .unwrap();
    let g = GBuffer::render(&s);
    assert!(g.depth.iter().all(|&d| d == 0.0));
}

#[test]
fn previews_are_written_atomically() {
    let dir: PathBuf = std::env::temp_dir().join(format!("ssaogen-previews-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let g = GBuffer::render_at(&scene("cornell"), 40, 30);
    assert_eq!((g.width, g.height), (40, 30));
    g.write_previews(&dir).unwrap();
    let mut names: Vec<String> =
        std::fs::read_dir(&dir).unwrap().map(|e| e.unwrap().file_name().to_string_lossy().into_owned()).collect();
    names.sort();
    assert_eq!(names, ["albedo.png", "color.png", "depth.png", "normals.png"], "no temp files left");
    for n in &names {
        let dec = png::Decoder::new(std::io::BufReader::new(std::fs::File::open(dir.join(n)).unwrap()));
        let r = dec.read_info().unwrap();
        assert_eq!((r.info().width, r.info().height), (40, 30));
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// Every scenes/hard/near_wall*.ron has a camera-facing wall on the near plane (exactly, or
/// within f32 rounding of it) that covers the frame: a GPU keeps it at depth 1 (its clip test
/// is inclusive), and so must the exact G-buffer, in every pixel; `bench` then has geometry to
/// compare (it exited 2, "no geometry in view", when the wall was lost).
#[test]
fn walls_on_the_near_plane_are_kept_at_depth_one() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenes/hard");
    let mut files: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.file_name().unwrap().to_string_lossy().starts_with("near_wall"))
        .collect();
    files.sort();
    assert!(files.len() >= 2, "scenes/hard/near_wall*.ron lost cases: {files:?}");
    for path in &files {
        let s = Scene::load(path).unwrap_or_else(|e| panic!("{e}"));
        let g = GBuffer::render(&s);
        for i in 0..g.depth.len() {
            assert_eq!(g.depth[i], 1.0, "{}: pixel {i}", path.display());
            assert_eq!(g.normal[i], [0.0, 0.0, 1.0, 1.0], "{}: pixel {i}", path.display());
        }
        let out = tempfile::tempdir().unwrap();
        let run = std::process::Command::new(env!("CARGO_BIN_EXE_ssaogen"))
            .args(["bench", "--variants", "low", "--runs", "1", "--max-seconds", "0", "--spp", "4", "--size", "16x16"])
            .arg("--scene")
            .arg(path)
            .arg("--out")
            .arg(out.path().join("bench"))
            .arg("--cache")
            .arg(out.path().join("cache"))
            .output()
            .unwrap();
        assert!(run.status.success(), "{}: bench: {}", path.display(), String::from_utf8_lossy(&run.stderr));
    }
}
