//! The full permutation matrix: every combination of structural choices at default numbers.

use super::{
    Ao, Bleed, Blur, Count, Depth, Encoding, Formula, Inputs, Kernel, Luminance, Method, MultiBounce, Named, NdcY,
    Noise, Normals, Origin, Output, Params, Precision, Prefilter, Resolution, Variant,
};

pub const KERNELS: [Kernel; 3] =
    [Kernel::CrytekSphere, Kernel::Hemisphere { samples: Count(16) }, Kernel::ScreenAxes { steps: Count(4) }];
pub const FORMULAS: [Formula; 3] = [Formula::Seed, Formula::Mendez, Formula::DepthCompare];
pub const HORIZON: Method = Method::Horizon { slices: Count(2), steps: Count(2), bent_normals: false };
pub const BITMASK: Method = Method::Bitmask { slices: Count(2), steps: Count(2) };
pub const NOISES: [Noise; 3] = [Noise::Off, Noise::Rotation4x4, Noise::HilbertR2];
pub const BLURS: [Blur; 4] = [Blur::Off, Blur::Box4x4, Blur::Bilateral13, Blur::EdgeAware3x3];
pub const BLEEDS: [Bleed; 2] = [Bleed::Off, Bleed::OneBounce];
pub const LUMINANCES: [Luminance; 2] = [Luminance::Off, Luminance::Modulate];
pub const RESOLUTIONS: [Resolution; 3] = [Resolution::Full, Resolution::Half, Resolution::Quarter];
pub const PRECISIONS: [Precision; 2] = [Precision::F32, Precision::F16];
pub const OUTPUTS: [Output; 2] = [Output::Composite, Output::Visibility];
pub const MULTI_BOUNCES: [MultiBounce; 2] = [MultiBounce::Off, MultiBounce::Gtao];
pub const PREFILTERS: [Prefilter; 2] = [Prefilter::Off, Prefilter::Planes];

/// Every method: each per-tap kernel with each per-tap formula, then the horizon and bitmask
/// methods.
pub fn methods() -> Vec<Method> {
    let taps = KERNELS.iter().flat_map(|&kernel| FORMULAS.iter().map(move |&formula| Method::Taps { kernel, formula }));
    taps.chain([HORIZON, BITMASK]).collect()
}

/// The number of variants `full` gives.
pub const VARIANTS: usize = (KERNELS.len() * FORMULAS.len() + 2)
    * NOISES.len()
    * BLURS.len()
    * BLEEDS.len()
    * LUMINANCES.len()
    * RESOLUTIONS.len()
    * PRECISIONS.len();

fn variant(ao: Ao) -> Named {
    let variant = Variant { ao: Some(ao), params: Params::default() };
    Named { name: matrix_name(&variant), variant }
}

/// Every combination of the structural choices at default numbers, named
/// `kernel-noise-formula-blur-bleed-luminance[-half][-f16]`.
pub fn full() -> Vec<Named> {
    let mut out = Vec::with_capacity(VARIANTS);
    for method in methods() {
        for noise in NOISES {
            for blur in BLURS {
                for bleed in BLEEDS {
                    for luminance in LUMINANCES {
                        for resolution in RESOLUTIONS {
                            for precision in PRECISIONS {
                                let inputs = Inputs::default();
                                out.push(variant(Ao {
                                    inputs,
                                    profile: None,
                                    method,
                                    noise,
                                    blur,
                                    bleed,
                                    luminance,
                                    resolution,
                                    precision,
                                    output: Output::Composite,
                                    multi_bounce: MultiBounce::Off,
                                    prefilter: Prefilter::Off,
                                }));
                            }
                        }
                    }
                }
            }
        }
    }
    out
}

/// The noise [`sampled`] gives a full-resolution f32 cell: cycled over the bleed and luminance
/// choices, so that every method meets every noise with every blur. The noise only turns and
/// jitters the AO pass's samples; the full product over it would double the suite's driver
/// compiles.
pub fn cycled_noise(ao: &Ao) -> Noise {
    let index = |found: Option<usize>| found.expect("a matrix choice");
    let k = index(methods().iter().position(|m| *m == ao.method))
        + index(BLURS.iter().position(|b| *b == ao.blur))
        + 2 * index(BLEEDS.iter().position(|b| *b == ao.bleed))
        + index(LUMINANCES.iter().position(|l| *l == ao.luminance));
    NOISES[k % NOISES.len()]
}

/// The part of the matrix that runs where each variant costs a driver compile (the render,
/// hard-case and validator tests): every combination of the stage choices but the noise at full
/// resolution in f32 (the noise cycled: [`cycled_noise`]), plus each of the three other
/// resolution x precision pairs (Half and Quarter sharing the reduced rows) with every method
/// and every blur, with noise, bleed and luminance cycled over those so that each of their
/// values meets each resolution x precision pair too, plus the presets' path (HilbertR2 with
/// EdgeAware3x3, no bleed) and the plane prefilter with both slice methods at every pair. The
/// full product (3168 variants) is composed and
/// emitted by `ssaogen matrix`; driving lavapipe's compiler through all of it would take the
/// test suite past its time budget.
pub fn sampled() -> Vec<Named> {
    let on = |n: &Named| n.variant.ao.expect("the matrix has AO");
    let mut out: Vec<Named> = full()
        .into_iter()
        .filter(|n| on(n).resolution.is_full() && on(n).precision.is_f32() && on(n).noise == cycled_noise(&on(n)))
        .collect();
    let others =
        [(Resolution::Half, Precision::F32), (Resolution::Full, Precision::F16), (Resolution::Half, Precision::F16)];
    for (r, &(resolution, precision)) in others.iter().enumerate() {
        for (j, method) in methods().into_iter().enumerate() {
            for (b, &blur) in BLURS.iter().enumerate() {
                // Half and Quarter differ only in the block the downsample reduces, so they
                // share the reduced-resolution rows: a third Quarter, spread so that every method,
                // blur and cycled value meets both.
                let resolution = match resolution {
                    Resolution::Half if (j + b) % 3 == 1 => Resolution::Quarter,
                    r => r,
                };
                out.push(variant(Ao {
                    inputs: Inputs::default(),
                    profile: None,
                    method,
                    noise: NOISES[(j + 2 * b + r) % NOISES.len()],
                    blur,
                    bleed: BLEEDS[(j + b) % BLEEDS.len()],
                    luminance: LUMINANCES[(j + r) % LUMINANCES.len()],
                    resolution,
                    precision,
                    output: Output::Composite,
                    multi_bounce: MultiBounce::Off,
                    prefilter: Prefilter::Off,
                }));
            }
        }
    }
    // The presets' own path, XeGTAO's noise and denoiser without bleed (z in the AO texel), with
    // both slice methods at each resolution x precision pair: the cycled cells above give
    // HilbertR2 with EdgeAware3x3 one bleed value each.
    let all_pairs = || {
        [(Resolution::Full, Precision::F32)]
            .into_iter()
            .chain(others)
            .chain([(Resolution::Quarter, Precision::F32), (Resolution::Quarter, Precision::F16)])
    };
    for (r, (resolution, precision)) in all_pairs().enumerate() {
        for (j, method) in [HORIZON, BITMASK].into_iter().enumerate() {
            let ao = Ao {
                noise: Noise::HilbertR2,
                blur: Blur::EdgeAware3x3,
                luminance: LUMINANCES[(j + r) % LUMINANCES.len()],
                resolution,
                precision,
                ..Ao::plain(method)
            };
            let cell = variant(ao);
            if !out.iter().any(|n| n.name == cell.name) {
                out.push(cell);
            }
        }
    }
    // The plane prefilter with both methods that read per-sample planes, at each resolution x
    // precision pair, the other stages cycled; `full` leaves it out (it changes the sample
    // lookup, not what the rest of the matrix covers).
    for (r, (resolution, precision)) in all_pairs().enumerate() {
        for (j, method) in [HORIZON, BITMASK].into_iter().enumerate() {
            out.push(variant(Ao {
                noise: NOISES[(j + r) % NOISES.len()],
                blur: BLURS[(j + r) % BLURS.len()],
                bleed: BLEEDS[r % BLEEDS.len()],
                luminance: LUMINANCES[(j + r / 2) % LUMINANCES.len()],
                resolution,
                precision,
                prefilter: Prefilter::Planes,
                ..Ao::plain(method)
            }));
        }
    }
    out
}

/// Every input convention: depth x normals x origin x NDC y, the canonical one first.
pub fn input_conventions() -> Vec<Inputs> {
    let depths = [Depth::ReversedZ, Depth::Standard, Depth::OpenGl, Depth::Linear];
    let encodings = [Encoding::Float, Encoding::Unorm, Encoding::Octahedral];
    let normals: Vec<Normals> = encodings
        .iter()
        .map(|&e| Normals::View(e))
        .chain(encodings.iter().map(|&e| Normals::World(e)))
        .chain([Normals::Reconstructed])
        .collect();
    let mut out = Vec::new();
    for depth in depths {
        for &normals in &normals {
            for origin in [Origin::TopLeft, Origin::BottomLeft] {
                for ndc_y in [NdcY::Up, NdcY::Down] {
                    out.push(Inputs { depth, normals, origin, ndc_y });
                }
            }
        }
    }
    out
}

/// Every input convention other than the canonical one with every method, the other stages
/// cycled over them so that each convention meets every blur, resolution and precision too.
/// `ssaogen matrix` composes these after [`full`].
pub fn conventions() -> Vec<Named> {
    let mut out = Vec::new();
    for (c, inputs) in input_conventions().into_iter().skip(1).enumerate() {
        for (m, method) in methods().into_iter().enumerate() {
            let k = c + m;
            out.push(variant(Ao {
                inputs,
                profile: None,
                method,
                noise: NOISES[k % NOISES.len()],
                blur: BLURS[k % BLURS.len()],
                bleed: BLEEDS[(k / 3) % BLEEDS.len()],
                luminance: LUMINANCES[(k / 2) % LUMINANCES.len()],
                resolution: RESOLUTIONS[m % RESOLUTIONS.len()],
                precision: PRECISIONS[(m / 2) % PRECISIONS.len()],
                output: Output::Composite,
                multi_bounce: MultiBounce::Off,
                prefilter: Prefilter::Off,
            }));
        }
    }
    out
}

/// The outputs other than the composite, and multi-bounce, with every method (the horizon
/// method with and without bent normals), the stages cycled over them so that each output meets
/// every blur, resolution and precision. `ssaogen matrix` composes these after [`conventions`].
pub fn outputs() -> Vec<Named> {
    let bent = Method::Horizon { slices: Count(2), steps: Count(2), bent_normals: true };
    let choices = OUTPUTS.iter().flat_map(|&o| MULTI_BOUNCES.iter().map(move |&m| (o, m)));
    let mut out = Vec::new();
    // The first pair (the composite without multi-bounce) is the rest of the matrix.
    for (c, (output, multi_bounce)) in choices.skip(1).enumerate() {
        for (m, method) in methods().into_iter().chain([bent]).enumerate() {
            let k = c + m;
            let ao = Ao {
                noise: NOISES[k % NOISES.len()],
                blur: BLURS[k % BLURS.len()],
                // The bent normal takes the AO texture's rgb, which the bleed needs.
                bleed: if method.bent_normals() { Bleed::Off } else { BLEEDS[(k / 3) % BLEEDS.len()] },
                luminance: LUMINANCES[(k / 2) % LUMINANCES.len()],
                resolution: RESOLUTIONS[m % RESOLUTIONS.len()],
                precision: PRECISIONS[(m / 2) % PRECISIONS.len()],
                output,
                multi_bounce,
                ..Ao::plain(method)
            };
            out.push(variant(ao));
        }
    }
    // The bent normal through the composite as well (it is written beside the final color).
    out.push(variant(Ao { blur: Blur::Bilateral13, resolution: Resolution::Half, ..Ao::plain(bent) }));
    out
}

/// Each input convention other than the canonical one once, with the method and the stages
/// cycled: the part of [`conventions`] that runs where a variant costs a driver compile.
pub fn conventions_sampled() -> Vec<Named> {
    let methods = methods();
    conventions()
        .into_iter()
        .enumerate()
        .filter(|(i, _)| i % methods.len() == (i / methods.len()) % methods.len())
        .map(|(_, n)| n)
        .collect()
}

/// The matrix name of a variant with AO (`off` without).
pub fn matrix_name(v: &Variant) -> String {
    let Some(v) = v.ao else { return "off".to_owned() };
    let kernel = match v.method {
        Method::Taps { kernel: Kernel::CrytekSphere, .. } => "sphere".to_owned(),
        Method::Taps { kernel: Kernel::Hemisphere { samples }, .. } => format!("hemi{}", samples.0),
        Method::Taps { kernel: Kernel::ScreenAxes { steps }, .. } => format!("axes{}", steps.0),
        Method::Horizon { slices, steps, bent_normals } => {
            format!("horizon{}x{}{}", slices.0, steps.0, if bent_normals { "bent" } else { "" })
        }
        Method::Bitmask { slices, steps } => format!("bitmask{}x{}", slices.0, steps.0),
    };
    let noise = match v.noise {
        Noise::Off => "nonoise",
        Noise::Rotation4x4 => "rot4",
        Noise::HilbertR2 => "r2",
    };
    let formula = match v.method {
        Method::Taps { formula: Formula::Seed, .. } => "seed",
        Method::Taps { formula: Formula::Mendez, .. } => "mendez",
        Method::Taps { formula: Formula::DepthCompare, .. } => "depthcmp",
        Method::Horizon { .. } => "gtao",
        Method::Bitmask { .. } => "vbao",
    };
    let blur = match v.blur {
        Blur::Off => "noblur",
        Blur::Box4x4 => "box4",
        Blur::Bilateral13 => "bilat13",
        Blur::EdgeAware3x3 => "edge3",
    };
    let bleed = match v.bleed {
        Bleed::Off => "nobleed",
        Bleed::OneBounce => "bleed",
    };
    let lum = match v.luminance {
        Luminance::Off => "nolum",
        Luminance::Modulate => "lum",
    };
    // Full resolution and f32 are the defaults and leave no suffix, so older names stay valid.
    let resolution = match v.resolution {
        Resolution::Full => "",
        Resolution::Half => "-half",
        Resolution::Quarter => "-quarter",
    };
    let precision = if v.precision.is_f32() { "" } else { "-f16" };
    let output = match v.output {
        Output::Composite => "",
        Output::Visibility => "-vis",
    };
    let multi_bounce = match v.multi_bounce {
        MultiBounce::Off => "",
        MultiBounce::Gtao => "-mb",
    };
    let prefilter = match v.prefilter {
        Prefilter::Off => "",
        Prefilter::Planes => "-planes",
    };
    format!(
        "{kernel}-{noise}-{formula}-{blur}-{bleed}-{lum}{resolution}{precision}{output}{multi_bounce}{prefilter}{}",
        inputs_suffix(&v.inputs)
    )
}

/// `-i<depth><normals><origin><ndc y>` for the input conventions, one letter or two each (depth
/// r|s|g|l; normals vf|vu|vo|wf|wu|wo|rn; origin t|b; NDC y u|d), so that the longest matrix
/// name stays within the 64 characters of a variant name; empty for the canonical inputs, so the
/// names of the canonical matrix stay as they were.
fn inputs_suffix(inputs: &Inputs) -> String {
    if inputs.is_canonical() {
        return String::new();
    }
    let depth = match inputs.depth {
        Depth::ReversedZ => "r",
        Depth::Standard => "s",
        Depth::OpenGl => "g",
        Depth::Linear => "l",
    };
    let encoding = |e: Encoding| match e {
        Encoding::Float => "f",
        Encoding::Unorm => "u",
        Encoding::Octahedral => "o",
    };
    let normals = match inputs.normals {
        Normals::View(e) => format!("v{}", encoding(e)),
        Normals::World(e) => format!("w{}", encoding(e)),
        Normals::Reconstructed => "rn".to_owned(),
    };
    let origin = match inputs.origin {
        Origin::TopLeft => "t",
        Origin::BottomLeft => "b",
    };
    let ndc_y = match inputs.ndc_y {
        NdcY::Up => "u",
        NdcY::Down => "d",
    };
    format!("-i{depth}{normals}{origin}{ndc_y}")
}
