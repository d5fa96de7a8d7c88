//! The ray-traced reference against every closed-form AO value (cosine-weighted visibility;
//! see the README's Sources), at the analytic points, to 0.01 absolute. 16384 low-discrepancy samples per point put the
//! estimator's error around 1e-3, so a real bias (wrong hemisphere, wrong weighting, wrong
//! cap, self-intersection) fails these.

use std::f64::consts::PI;
use std::path::Path;

use glam::DVec3;
use ssaogen::reference::reference_at;
use ssaogen::scene::Scene;

const SPP: u32 = 16384;
const TOL: f64 = 0.01;

fn scene(objects: &str) -> Scene {
    let text =
        format!("(camera: Perspective(position: (0, 3, 8), target: (0, 0, 0)), size: (8, 8), objects: [{objects}])");
    Scene::parse(&text, Path::new("closed_form.ron")).unwrap_or_else(|e| panic!("{e}"))
}

fn check(s: &Scene, p: [f64; 3], n: [f64; 3], radius: Option<f32>, expect: f64, what: &str) {
    let got = reference_at(s, DVec3::from(p), DVec3::from(n), radius, SPP, 7) as f64;
    assert!((got - expect).abs() <= TOL, "{what}: reference {got:.4}, closed form {expect:.4}");
}

const FLOOR: &str = "Plane(point: (0, 0, 0), normal: (0, 1, 0))";

#[test]
fn flat_plane_is_unoccluded() {
    let s = scene(FLOOR);
    for p in [[0.0, 0.0, 0.0], [3.0, 0.0, -7.0], [250.0, 0.0, 40.0]] {
        // Exactly zero: no ray can come back to the plane.
        assert_eq!(reference_at(&s, DVec3::from(p), DVec3::Y, None, 4096, 1), 0.0);
        assert_eq!(reference_at(&s, DVec3::from(p), DVec3::NEG_Y, Some(1.0), 4096, 1), 0.0);
    }
}

#[test]
fn floor_next_to_wall_capped() {
    // Wall x = 0 (infinite), floor point at distance d, rays capped at R:
    // occlusion = [acos(c) - c sqrt(1 - c^2)] / pi, c = d / R (0 for d >= R).
    let s = scene(&format!("{FLOOR}, Plane(point: (0, 0, 0), normal: (1, 0, 0))"));
    for (d, r) in [
        (0.001, 1.0),
        (0.1, 1.0),
        (0.25, 1.0),
        (0.5, 1.0),
        (0.75, 1.0),
        (0.95, 1.0),
        (1.2, 1.0),
        (0.5, 2.0),
        (1.5, 2.5),
    ] {
        let c: f64 = (d / r as f64).min(1.0);
        let expect = (c.acos() - c * (1.0 - c * c).sqrt()) / PI;
        check(&s, [d, 0.0, 0.3], [0.0, 1.0, 0.0], Some(r), expect, &format!("wall d={d} R={r}"));
    }
}

#[test]
fn floor_before_wall_of_height_h_uncapped() {
    // Wall of height H, infinitely wide (2e4 units here), at distance d:
    // occlusion = 0.5 (1 - d / sqrt(d^2 + H^2)).
    let s = scene(&format!("{FLOOR}, Box(min: (-0.5, 0, -10000), max: (0, 1, 10000))"));
    for d in [0.2f64, 1.0, 3.0] {
        let expect = 0.5 * (1.0 - d / (d * d + 1.0).sqrt());
        check(&s, [d, 0.0, 0.0], [0.0, 1.0, 0.0], None, expect, &format!("wall H=1 d={d}"));
    }
}

#[test]
fn room_corner_and_crease() {
    // Floor + walls x = 0 and z = 0, uncapped: visibility 1/4 (occlusion 0.75) in the corner
    // quadrant, whatever the distance; a single crease blocks half.
    let s = scene(&format!(
        "{FLOOR}, Plane(point: (0, 0, 0), normal: (1, 0, 0)), Plane(point: (0, 0, 0), normal: (0, 0, 1))"
    ));
    check(&s, [1e-3, 0.0, 1e-3], [0.0, 1.0, 0.0], None, 0.75, "corner, 1e-3 from the walls");
    check(&s, [1e-5, 0.0, 1e-5], [0.0, 1.0, 0.0], None, 0.75, "corner, 1e-5 from the walls");
    check(&s, [0.5, 0.0, 2.0], [0.0, 1.0, 0.0], None, 0.75, "corner quadrant");
    let crease = scene(&format!("{FLOOR}, Plane(point: (0, 0, 0), normal: (1, 0, 0))"));
    check(&crease, [1e-3, 0.0, 5.0], [0.0, 1.0, 0.0], None, 0.5, "crease");
}

#[test]
fn sphere_resting_on_plane() {
    // Occlusion r^3 / (x^2 + r^2)^1.5 at horizontal distance x from the contact point.
    for r in [1.0f64, 0.5] {
        let s = scene(&format!("{FLOOR}, Sphere(center: (0, {r}, 0), radius: {r})"));
        for k in [0.5, 1.0, 2.0] {
            let x = k * r;
            let expect = r.powi(3) / (x * x + r * r).powf(1.5);
            check(&s, [x, 0.0, 0.0], [0.0, 1.0, 0.0], None, expect, &format!("sphere r={r} x={x}"));
        }
    }
}

#[test]
fn disk_above_point() {
    // Disk of radius a, parallel, centred at height h: occlusion a^2 / (a^2 + h^2).
    for (a, h) in [(1.0f64, 1.0f64), (0.5, 1.0), (2.0, 0.5)] {
        let s = scene(&format!("{FLOOR}, Disk(center: (0, {h}, 0), normal: (0, -1, 0), radius: {a})"));
        check(&s, [0.0, 0.0, 0.0], [0.0, 1.0, 0.0], None, a * a / (a * a + h * h), &format!("disk a={a} h={h}"));
    }
}

#[test]
fn bottom_of_hemispherical_bowl() {
    // The rim subtends a cone of half-angle 45 degrees from the bottom: visibility 0.5.
    let s = scene("Bowl(center: (0, 1, 0), radius: 1), Bowl(center: (5, 2, 1), radius: 2)");
    check(&s, [0.0, 0.0, 0.0], [0.0, 1.0, 0.0], None, 0.5, "bowl r=1");
    check(&s, [5.0, 0.0, 1.0], [0.0, 1.0, 0.0], None, 0.5, "bowl r=2");
}

#[test]
fn same_seed_same_answer_and_seeds_agree() {
    let s = scene(&format!("{FLOOR}, Sphere(center: (0, 1, 0), radius: 1)"));
    let p = DVec3::new(1.0, 0.0, 0.0);
    let a = reference_at(&s, p, DVec3::Y, None, 1024, 3);
    assert_eq!(a, reference_at(&s, p, DVec3::Y, None, 1024, 3));
    let b = reference_at(&s, p, DVec3::Y, None, 1024, 4);
    assert!((a - b).abs() < 0.02, "{a} vs {b}");
    assert_eq!(reference_at(&s, p, DVec3::Y, None, 0, 3), 0.0, "spp 0 gives 0, not NaN");
    assert_eq!(reference_at(&s, p, DVec3::ZERO, None, 64, 3), 0.0, "zero normal gives 0");
    assert_eq!(reference_at(&s, p, DVec3::Y, Some(0.0), 64, 3), 0.0, "radius 0 blocks nothing");
}
