//! Writing the generated meshes as OBJ text, the same way for every generator, so the committed
//! files compare byte for byte with what the generators make.

use glam::DVec3;

/// `v x y z` with five decimals; `-0.00000` prints as `0.00000`.
pub fn vertex_line(out: &mut String, v: DVec3) {
    out.push('v');
    for c in [v.x, v.y, v.z] {
        out.push(' ');
        let s = format!("{c:.5}");
        if s.trim_start_matches('-').bytes().all(|b| b == b'0' || b == b'.') {
            out.push_str("0.00000");
        } else {
            out.push_str(&s);
        }
    }
    out.push('\n');
}
