//! Validation of a parsed scene: every number finite and in range, directions non-zero, the
//! camera sound, meshes readable and non-degenerate. Errors name the field (`objects[2].radius`).

use std::path::Path;

use glam::{DMat3, DQuat, DVec3, EulerRot};

use super::{Camera, MeshTransform, SceneError, MAX_COORDINATE};
use crate::input;

pub(super) fn d3(v: [f32; 3]) -> DVec3 {
    DVec3::new(v[0] as f64, v[1] as f64, v[2] as f64)
}

pub(super) fn euler_xyz_degrees(r: [f32; 3]) -> DMat3 {
    let r = d3(r);
    DMat3::from_quat(DQuat::from_euler(EulerRot::XYZ, r.x.to_radians(), r.y.to_radians(), r.z.to_radians()))
}

/// Collects validation problems with the field path that caused them.
pub(super) struct Check<'a> {
    pub(super) path: &'a Path,
}

impl Check<'_> {
    pub(super) fn err(&self, field: impl Into<String>, message: impl Into<String>) -> SceneError {
        SceneError::Invalid { path: self.path.to_path_buf(), at: None, field: field.into(), message: message.into() }
    }
    pub(super) fn finite(&self, field: &str, v: f32) -> Result<(), SceneError> {
        if v.is_finite() {
            Ok(())
        } else {
            Err(self.err(field, format!("must be a finite number, got {v}")))
        }
    }
    pub(super) fn positive(&self, field: &str, v: f32) -> Result<(), SceneError> {
        self.finite(field, v)?;
        if !(v > 0.0) {
            return Err(self.err(field, format!("must be > 0, got {v}")));
        }
        if v > MAX_COORDINATE {
            return Err(self.err(field, format!("must be <= {MAX_COORDINATE:e}, got {v}")));
        }
        Ok(())
    }
    pub(super) fn vec3(&self, field: &str, v: [f32; 3]) -> Result<(), SceneError> {
        if !v.iter().all(|x| x.is_finite()) {
            return Err(self.err(field, format!("must be finite, got {v:?}")));
        }
        if !v.iter().all(|x| x.abs() <= MAX_COORDINATE) {
            return Err(self.err(field, format!("must be within +-{MAX_COORDINATE:e}, got {v:?}")));
        }
        Ok(())
    }
    pub(super) fn direction(&self, field: &str, v: [f32; 3]) -> Result<DVec3, SceneError> {
        self.vec3(field, v)?;
        let d = d3(v);
        if d.length_squared() > 1e-24 {
            Ok(d.normalize())
        } else {
            Err(self.err(field, "must be a non-zero vector"))
        }
    }
    pub(super) fn color(&self, field: &str, v: [f32; 3]) -> Result<(), SceneError> {
        self.vec3(field, v)?;
        if v.iter().all(|&x| x >= 0.0) {
            Ok(())
        } else {
            Err(self.err(field, format!("colour components must be >= 0, got {v:?}")))
        }
    }
}

pub(super) fn validate_camera(c: &Check, cam: &Camera) -> Result<(), SceneError> {
    let (position, target, up, near, far) = match cam {
        Camera::Perspective { position, target, up, fov_y_degrees, near, far } => {
            c.finite("camera.fov_y_degrees", *fov_y_degrees)?;
            if !(*fov_y_degrees > 0.0 && *fov_y_degrees < 180.0) {
                return Err(c.err("camera.fov_y_degrees", format!("must be in (0, 180), got {fov_y_degrees}")));
            }
            (position, target, up, near, far)
        }
        Camera::Orthographic { position, target, up, view_height, near, far } => {
            c.positive("camera.view_height", *view_height)?;
            (position, target, up, near, far)
        }
    };
    c.vec3("camera.position", *position)?;
    c.vec3("camera.target", *target)?;
    let forward = d3(*target) - d3(*position);
    if forward.length_squared() == 0.0 {
        return Err(c.err("camera.target", "must differ from camera.position"));
    }
    let up = c.direction("camera.up", *up)?;
    if forward.normalize().cross(up).length() < 1e-6 {
        return Err(c.err("camera.up", "must not be parallel to the view direction"));
    }
    c.positive("camera.near", *near)?;
    c.finite("camera.far", *far)?;
    if *far <= *near {
        return Err(c.err("camera.far", format!("must be greater than near ({near}), got {far}")));
    }
    Ok(())
}

/// Loads an OBJ (triangulated) and returns its world-space triangles of non-zero area and its
/// bytes.
pub(super) fn load_mesh(
    c: &Check,
    field: &str,
    file: &Path,
    t: &MeshTransform,
) -> Result<(Vec<[DVec3; 3]>, Vec<u8>), SceneError> {
    let mesh_err = |message: String| SceneError::Mesh {
        path: c.path.to_path_buf(),
        at: None,
        field: field.to_string(),
        mesh: file.to_path_buf(),
        message,
    };
    let bytes = input::read_bytes(file, "the file", input::MAX_MESH_BYTES).map_err(|e| mesh_err(e.message))?;
    // `..Default::default()` keeps this compiling if tobj's optional features (which add
    // fields) get enabled elsewhere in the dependency graph.
    #[allow(clippy::needless_update)]
    let opts = tobj::LoadOptions {
        triangulate: true,
        single_index: false,
        ignore_points: true,
        ignore_lines: true,
        ..Default::default()
    };
    // Materials are irrelevant (albedo comes from the scene): never read .mtl files.
    let (models, _) = tobj::load_obj_buf(&mut std::io::Cursor::new(&bytes), &opts, |_| Ok(Default::default()))
        .map_err(|e| mesh_err(format!("invalid OBJ: {e}")))?;
    let rot = euler_xyz_degrees(t.rotation_degrees);
    let (scale, translate) = (t.scale as f64, d3(t.translate));
    let mut tris = Vec::new();
    for m in &models {
        let pos = &m.mesh.positions;
        let vertex = |i: u32| -> Result<DVec3, SceneError> {
            let i = i as usize;
            match pos.get(3 * i..3 * i + 3) {
                Some(p) => Ok(translate + rot * (DVec3::new(p[0] as f64, p[1] as f64, p[2] as f64) * scale)),
                None => Err(mesh_err(format!("model '{}': vertex index {} out of range", m.name, i + 1))),
            }
        };
        for f in m.mesh.indices.chunks_exact(3) {
            let tri = [vertex(f[0])?, vertex(f[1])?, vertex(f[2])?];
            if !tri.iter().all(|v| v.is_finite()) {
                return Err(mesh_err(format!("model '{}': non-finite vertex", m.name)));
            }
            if !tri.iter().all(|v| v.abs().max_element() <= MAX_COORDINATE as f64) {
                return Err(mesh_err(format!(
                    "model '{}': a transformed vertex lies beyond +-{MAX_COORDINATE:e}",
                    m.name
                )));
            }
            tris.push(tri);
        }
    }
    // Zero-area triangles have no normal and cannot be hit: they are dropped. A mesh of nothing
    // else draws nothing, which is as wrong as an empty file, and is refused the same way.
    let all = tris.len();
    tris.retain(|[a, b, c]| (*b - *a).cross(*c - *a).length_squared() > 0.0);
    if tris.is_empty() {
        return Err(mesh_err(if all == 0 {
            "contains no triangles".into()
        } else {
            format!("contains no triangles with non-zero area (all {all} are degenerate): nothing to draw")
        }));
    }
    Ok((tris, bytes))
}
