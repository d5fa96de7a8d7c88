//! A G-buffer in an input convention: the canonical G-buffer's own points and normals, encoded
//! the way an engine stores them, with the projection that convention goes with. Every
//! convention is made from the positions the canonical shader reconstructs (f64 unprojection
//! of its f32 reversed-Z depth), so a convention's renders differ from the canonical ones only
//! by what its encoding loses.

use glam::{DMat4, DVec3, DVec4, Mat4};

use super::camera::Camera;
use super::gbuffer::GBuffer;
use crate::variant::{Depth, Encoding, Inputs, NdcY, Normals, Origin};

/// Which projection a reversed-Z convention is made with.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, serde::Deserialize)]
pub enum Far {
    /// The camera's far plane.
    #[default]
    Finite,
    /// No far plane (perspective only): reversed-Z depth = near / view distance.
    Infinite,
}

/// The G-buffer as an engine in `inputs` hands it over. Rows are in texture order: bottom
/// first with `origin: BottomLeft`.
#[derive(Debug, Clone)]
pub struct Encoded {
    pub width: u32,
    pub height: u32,
    pub depth: Vec<f32>,
    /// The normal texels as f32 channels, before the texture format stores them.
    pub normal: Vec<[f32; 4]>,
    pub color: Vec<[f32; 4]>,
    pub albedo: Vec<[f32; 4]>,
    pub projection: Mat4,
    pub view: Mat4,
}

impl Far {
    /// The far plane an engine profile's projection has.
    pub fn of(profile: &crate::variant::ProfileInfo) -> Far {
        if profile.infinite_far {
            Far::Infinite
        } else {
            Far::Finite
        }
    }
}

/// The projection of `camera` for a depth convention, with NDC y as `ndc_y` has it.
pub fn projection(camera: &Camera, width: u32, height: u32, inputs: &Inputs, far: Far) -> DMat4 {
    let reversed = camera.projection_f64(width, height);
    let aspect = width.max(1) as f64 / height.max(1) as f64;
    let (near, far_plane) = (camera.near() as f64, camera.far() as f64);
    let standard = |gl: bool| match camera {
        Camera::Perspective { fov_y_degrees, .. } => {
            let fov = (*fov_y_degrees as f64).to_radians();
            if gl {
                DMat4::perspective_rh_gl(fov, aspect, near, far_plane)
            } else {
                DMat4::perspective_rh(fov, aspect, near, far_plane)
            }
        }
        Camera::Orthographic { view_height, .. } => {
            let (h, w) = (*view_height as f64, *view_height as f64 * aspect);
            if gl {
                DMat4::orthographic_rh_gl(-w / 2.0, w / 2.0, -h / 2.0, h / 2.0, near, far_plane)
            } else {
                DMat4::orthographic_rh(-w / 2.0, w / 2.0, -h / 2.0, h / 2.0, near, far_plane)
            }
        }
    };
    let p = match (inputs.depth, far, camera) {
        (Depth::ReversedZ | Depth::Linear, Far::Infinite, Camera::Perspective { fov_y_degrees, .. }) => {
            DMat4::perspective_infinite_reverse_rh((*fov_y_degrees as f64).to_radians(), aspect, near)
        }
        (Depth::ReversedZ | Depth::Linear, _, _) => reversed,
        (Depth::Standard, _, _) => standard(false),
        (Depth::OpenGl, _, _) => standard(true),
    };
    match inputs.ndc_y {
        NdcY::Up => p,
        NdcY::Down => DMat4::from_scale(DVec3::new(1.0, -1.0, 1.0)) * p,
    }
}

/// The canonical G-buffer `g` of `camera` in the convention `inputs`. `depth_scale` is the
/// knob of linear depth.
pub fn encode(g: &GBuffer, camera: &Camera, inputs: &Inputs, far: Far, depth_scale: f64) -> Encoded {
    let (w, h) = (g.width, g.height);
    let canonical_inv = camera.projection_f64(w, h).inverse();
    let target = projection(camera, w, h, inputs, far);
    let view = camera.view_f64();
    let view_to_world = view.inverse();
    let n = g.depth.len();
    let (mut depth, mut normal) = (Vec::with_capacity(n), Vec::with_capacity(n));
    for i in 0..n {
        let (x, y) = ((i as u32 % w) as f64 + 0.5, (i as u32 / w) as f64 + 0.5);
        let d = g.depth[i];
        if g.is_sky(i) {
            depth.push(inputs.depth.sky_value());
        } else {
            // The point the canonical shader reconstructs at this pixel.
            let ndc = DVec4::new(x / w as f64 * 2.0 - 1.0, 1.0 - y / h as f64 * 2.0, d as f64, 1.0);
            let q = canonical_inv * ndc;
            let p = q.truncate() / q.w;
            let clip = target * p.extend(1.0);
            let z = clip.z / clip.w;
            depth.push(match inputs.depth {
                Depth::ReversedZ | Depth::Standard => z as f32,
                Depth::OpenGl => (z * 0.5 + 0.5) as f32,
                Depth::Linear => (-p.z / depth_scale) as f32,
            });
        }
        let nv = DVec3::new(g.normal[i][0] as f64, g.normal[i][1] as f64, g.normal[i][2] as f64);
        normal.push(match inputs.normals {
            Normals::Reconstructed => [0.0; 4],
            Normals::View(e) => encode_normal(nv, e),
            Normals::World(e) => encode_normal(view_to_world.transform_vector3(nv), e),
        });
    }
    let (mut color, mut albedo) = (g.color.clone(), g.albedo.clone());
    if inputs.origin == Origin::BottomLeft {
        flip_rows(&mut depth, w);
        flip_rows(&mut normal, w);
        flip_rows(&mut color, w);
        flip_rows(&mut albedo, w);
    }
    Encoded { width: w, height: h, depth, normal, color, albedo, projection: target.as_mat4(), view: view.as_mat4() }
}

/// The canonical G-buffer itself as an [`Encoded`]: its own values, where [`encode`] with the
/// canonical inputs re-derives them (and may differ in the last bit).
pub fn canonical(g: &GBuffer, camera: &Camera) -> Encoded {
    Encoded {
        width: g.width,
        height: g.height,
        depth: g.depth.clone(),
        normal: g.normal.clone(),
        color: g.color.clone(),
        albedo: g.albedo.clone(),
        projection: camera.projection(g.width, g.height),
        view: camera.view(),
    }
}

/// A unit vector's texel in an encoding (the zero normal of a sky texel stays zero as floats).
fn encode_normal(n: DVec3, encoding: Encoding) -> [f32; 4] {
    match encoding {
        Encoding::Float => [n.x as f32, n.y as f32, n.z as f32, 0.0],
        Encoding::Unorm => [(n.x * 0.5 + 0.5) as f32, (n.y * 0.5 + 0.5) as f32, (n.z * 0.5 + 0.5) as f32, 1.0],
        Encoding::Octahedral => {
            let [x, y] = octahedral(n);
            [(x * 0.5 + 0.5) as f32, (y * 0.5 + 0.5) as f32, 0.0, 1.0]
        }
    }
}

/// The octahedral map of a unit vector to [-1, 1]^2 (Cigolle et al., JCGT 2014).
pub fn octahedral(n: DVec3) -> [f64; 2] {
    let l1 = n.x.abs() + n.y.abs() + n.z.abs();
    if !(l1 > 0.0) {
        return [0.0, 0.0];
    }
    let (x, y) = (n.x / l1, n.y / l1);
    if n.z >= 0.0 {
        return [x, y];
    }
    let sign = |v: f64| if v >= 0.0 { 1.0 } else { -1.0 };
    [(1.0 - y.abs()) * sign(x), (1.0 - x.abs()) * sign(y)]
}

/// Reverses the order of the rows of a `width`-wide image.
pub fn flip_rows<T: Copy>(image: &mut [T], width: u32) {
    let rows: Vec<Vec<T>> = image.chunks(width as usize).rev().map(<[T]>::to_vec).collect();
    for (dst, row) in image.chunks_mut(width as usize).zip(rows) {
        dst.copy_from_slice(&row);
    }
}
