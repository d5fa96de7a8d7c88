//! Cameras and the depth contract shared with the shaders.
//!
//! * view = `look_at_rh(position, target, up)`: right-handed, the camera looks down -Z.
//! * REVERSED-Z projection: glam's `*_rh` builders with `near` and `far` swapped, so the
//!   stored depth (`clip.z / clip.w`) is 1.0 at the near plane and 0.0 at the far plane.
//! * Pixel `(x, y)` has its centre at ndc `((x+0.5)/w*2-1, 1-(y+0.5)/h*2)`: row 0 is the top.
//!
//! Everything is computed in f64 internally so that extreme set-ups (near 1e-4, far 1e6,
//! geometry at depth 1e5) stay accurate; the f32 matrices handed to shaders are casts.

use glam::{DMat4, DVec3, DVec4, Mat4};
use serde::{Deserialize, Serialize};

/// A world-space ray. `dir` is unit length; hits are accepted for `t` in `(tmin, tmax]`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Ray {
    pub origin: DVec3,
    pub dir: DVec3,
    pub tmin: f64,
    pub tmax: f64,
}

impl Ray {
    /// The point at distance `t` along the ray.
    pub fn at(&self, t: f64) -> DVec3 {
        self.origin + self.dir * t
    }
}

pub(crate) fn default_up() -> [f32; 3] {
    [0.0, 1.0, 0.0]
}
fn default_fov() -> f32 {
    60.0
}
fn default_near() -> f32 {
    0.1
}
fn default_far() -> f32 {
    100.0
}

/// The scene camera, as written in the scene file.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub enum Camera {
    Perspective {
        position: [f32; 3],
        target: [f32; 3],
        /// Default (0, 1, 0).
        #[serde(default = "default_up")]
        up: [f32; 3],
        /// Vertical field of view in degrees, in (0, 180). Default 60.
        #[serde(default = "default_fov")]
        fov_y_degrees: f32,
        /// Default 0.1.
        #[serde(default = "default_near")]
        near: f32,
        /// Default 100.
        #[serde(default = "default_far")]
        far: f32,
    },
    Orthographic {
        position: [f32; 3],
        target: [f32; 3],
        #[serde(default = "default_up")]
        up: [f32; 3],
        /// Height of the view volume in world units; width = height * aspect.
        view_height: f32,
        #[serde(default = "default_near")]
        near: f32,
        #[serde(default = "default_far")]
        far: f32,
    },
}

fn d3(v: [f32; 3]) -> DVec3 {
    DVec3::new(v[0] as f64, v[1] as f64, v[2] as f64)
}

impl Camera {
    pub fn position(&self) -> DVec3 {
        match self {
            Camera::Perspective { position, .. } | Camera::Orthographic { position, .. } => d3(*position),
        }
    }
    pub fn target(&self) -> DVec3 {
        match self {
            Camera::Perspective { target, .. } | Camera::Orthographic { target, .. } => d3(*target),
        }
    }
    pub fn up(&self) -> DVec3 {
        match self {
            Camera::Perspective { up, .. } | Camera::Orthographic { up, .. } => d3(*up),
        }
    }
    pub fn near(&self) -> f32 {
        match self {
            Camera::Perspective { near, .. } | Camera::Orthographic { near, .. } => *near,
        }
    }
    pub fn far(&self) -> f32 {
        match self {
            Camera::Perspective { far, .. } | Camera::Orthographic { far, .. } => *far,
        }
    }
    pub fn is_orthographic(&self) -> bool {
        matches!(self, Camera::Orthographic { .. })
    }

    /// World -> view, f64.
    pub fn view_f64(&self) -> DMat4 {
        DMat4::look_at_rh(self.position(), self.target(), self.up())
    }

    /// World -> view (`Mat4::look_at_rh(position, target, up)`).
    pub fn view(&self) -> Mat4 {
        self.view_f64().as_mat4()
    }

    /// Reversed-Z view -> clip, f64.
    pub fn projection_f64(&self, width: u32, height: u32) -> DMat4 {
        let aspect = width.max(1) as f64 / height.max(1) as f64;
        match self {
            Camera::Perspective { fov_y_degrees, near, far, .. } => DMat4::perspective_rh(
                (*fov_y_degrees as f64).to_radians(),
                aspect,
                // Swapped on purpose: reversed Z (depth 1 at near, 0 at far).
                *far as f64,
                *near as f64,
            ),
            Camera::Orthographic { view_height, near, far, .. } => {
                let h = *view_height as f64;
                let w = h * aspect;
                DMat4::orthographic_rh(-w / 2.0, w / 2.0, -h / 2.0, h / 2.0, *far as f64, *near as f64)
            }
        }
    }

    /// Reversed-Z view -> clip (`perspective_rh(fov, w/h, far, near)` or
    /// `orthographic_rh(-w/2, w/2, -h/2, h/2, far, near)`).
    pub fn projection(&self, width: u32, height: u32) -> Mat4 {
        self.projection_f64(width, height).as_mat4()
    }

    /// The reversed-Z depth (`clip.z / clip.w`) of a world-space point, f64.
    pub fn depth_of(&self, world: DVec3, width: u32, height: u32) -> f64 {
        let clip = self.projection_f64(width, height) * self.view_f64() * world.extend(1.0);
        clip.z / clip.w
    }

    /// Precomputes the unprojection for many [`RayGen::ray`] calls.
    pub fn ray_gen(&self, width: u32, height: u32) -> RayGen {
        let vp = self.projection_f64(width, height) * self.view_f64();
        RayGen { inv_view_proj: vp.inverse(), view_proj: vp, width: width.max(1), height: height.max(1) }
    }

    /// The world-space ray through the centre of pixel `(x, y)` of a `w` x `h` image, from
    /// the near plane (`t = 0`) to the far plane (`t = tmax`).
    pub fn primary_ray(&self, x: u32, y: u32, w: u32, h: u32) -> Ray {
        self.ray_gen(w, h).ray(x, y)
    }
}

/// Unprojects pixel centres; shared by perspective and orthographic cameras.
#[derive(Clone, Debug)]
pub struct RayGen {
    pub inv_view_proj: DMat4,
    pub view_proj: DMat4,
    pub width: u32,
    pub height: u32,
}

impl RayGen {
    /// Ray through the centre of pixel `(x, y)` (row 0 = top): the points at ndc depth 1
    /// (near) and 0 (far) are unprojected, so `tmax` is the near-to-far distance.
    pub fn ray(&self, x: u32, y: u32) -> Ray {
        let ndc_x = (x as f64 + 0.5) / self.width as f64 * 2.0 - 1.0;
        let ndc_y = 1.0 - (y as f64 + 0.5) / self.height as f64 * 2.0;
        let unproject = |z: f64| {
            let p = self.inv_view_proj * DVec4::new(ndc_x, ndc_y, z, 1.0);
            p.truncate() / p.w
        };
        let near = unproject(1.0);
        let far = unproject(0.0);
        let seg = far - near;
        let len = seg.length();
        Ray { origin: near, dir: seg / len, tmin: 0.0, tmax: len }
    }

    /// Reversed-Z depth of a world-space point.
    pub fn depth(&self, world: DVec3) -> f64 {
        let clip = self.view_proj * world.extend(1.0);
        clip.z / clip.w
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn persp(near: f32, far: f32) -> Camera {
        Camera::Perspective {
            position: [0.0, 0.0, 0.0],
            target: [0.0, 0.0, -1.0],
            up: [0.0, 1.0, 0.0],
            fov_y_degrees: 60.0,
            near,
            far,
        }
    }

    #[test]
    fn reversed_z_endpoints() {
        let cam = persp(0.1, 100.0);
        // near/far are stored as f32; compare against exactly those values.
        let (n, f) = (0.1f32 as f64, 100.0f64);
        let near = cam.depth_of(DVec3::new(0.0, 0.0, -n), 64, 64);
        let far = cam.depth_of(DVec3::new(0.0, 0.0, -100.0), 64, 64);
        assert!((near - 1.0).abs() < 1e-12, "{near}");
        assert!(far.abs() < 1e-12, "{far}");
        // f32 matrix agrees with the f64 one.
        let p = cam.projection(64, 64) * glam::Vec4::new(0.0, 0.0, -10.0, 1.0);
        let d = p.z / p.w;
        let expect = n * (f - 10.0) / ((f - n) * 10.0);
        assert!((d as f64 - expect).abs() < 1e-6);
    }

    #[test]
    fn primary_ray_rows_top_first_and_span_near_to_far() {
        let cam = persp(0.5, 50.0);
        let top = cam.primary_ray(32, 0, 64, 64);
        let bottom = cam.primary_ray(32, 63, 64, 64);
        assert!(top.dir.y > 0.0 && bottom.dir.y < 0.0);
        let r = cam.primary_ray(0, 0, 64, 64);
        // origin lies on the near plane, end on the far plane (view z = -near / -far).
        assert!((r.origin.z + 0.5).abs() < 1e-9);
        assert!((r.at(r.tmax).z + 50.0).abs() < 1e-6);
    }

    #[test]
    fn orthographic_rays_are_parallel() {
        let cam = Camera::Orthographic {
            position: [0.0, 5.0, 0.0],
            target: [0.0, 0.0, 0.0],
            up: [0.0, 0.0, -1.0],
            view_height: 4.0,
            near: 0.1,
            far: 10.0,
        };
        let a = cam.primary_ray(0, 0, 32, 16);
        let b = cam.primary_ray(31, 15, 32, 16);
        assert!((a.dir - DVec3::new(0.0, -1.0, 0.0)).length() < 1e-12);
        assert!((b.dir - a.dir).length() < 1e-12);
        // view width = 8 (aspect 2): pixel 0 centre sits at x = -4 + 8/64.
        assert!((a.origin.x - (-4.0 + 0.125)).abs() < 1e-9, "{:?}", a.origin);
        // up = -Z, so the top row is towards -Z.
        assert!(a.origin.z < 0.0);
    }

    #[test]
    fn extreme_depth_stays_accurate() {
        let cam = persp(1e-4, 1e6);
        let r = cam.primary_ray(10, 20, 64, 64);
        // Hit the plane z = -1e5 and check depth against the closed form.
        let t = (-1e5 - r.origin.z) / r.dir.z;
        let p = r.at(t);
        let d = cam.depth_of(p, 64, 64);
        let (n, f) = (1e-4f32 as f64, 1e6f64);
        let expect = n * (f - 1e5) / ((f - n) * 1e5);
        assert!(((d - expect) / expect).abs() < 1e-9, "{d} vs {expect}");
    }
}
