// A box blur tap at t: its AO and geometry weight, both zero off the image. Off the image the
// edge texel is loaded and weighted zero: a weight, not a branch, which llvmpipe would run both
// sides of (the blur 5% to 10% cheaper there). Sky taps add zeros too, so a sum of taps is the
// one over the geometry taps in the image, bit for bit.
fn image_tap(t: vec2<i32>, size: vec2<i32>) -> AoTap {
    let inside = select(0.0, 1.0, in_image(t, size));
    let tap = load_ao_tap(clamp(t, vec2<i32>(0), size - 1));
    return AoTap(scale_gathered(tap.ao, inside), tap.weight * inside);
}
