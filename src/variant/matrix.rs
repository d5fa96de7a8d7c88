//! The full permutation matrix: every combination of structural choices at default numbers.

use super::{
    AoPass, Bleed, Blur, Count, Formula, Kernel, Luminance, Named, Noise, Params, Precision, Resolution, Variant,
};

pub const KERNELS: [Kernel; 4] = [
    Kernel::CrytekSphere,
    Kernel::Hemisphere { samples: Count(16) },
    Kernel::ScreenAxes { steps: Count(4) },
    Kernel::Horizon { slices: Count(2), steps: Count(2) },
];
pub const NOISES: [Noise; 2] = [Noise::Off, Noise::Rotation4x4];
pub const FORMULAS: [Formula; 4] = [Formula::Seed, Formula::Mendez, Formula::DepthCompare, Formula::Gtao];
pub const BLURS: [Blur; 3] = [Blur::Off, Blur::Box4x4, Blur::Bilateral13];
pub const BLEEDS: [Bleed; 2] = [Bleed::Off, Bleed::OneBounce];
pub const LUMINANCES: [Luminance; 2] = [Luminance::Off, Luminance::Modulate];
pub const RESOLUTIONS: [Resolution; 2] = [Resolution::Full, Resolution::Half];
pub const PRECISIONS: [Precision; 2] = [Precision::F32, Precision::F16];

/// A combination that is left out of the matrix, and why.
#[derive(Debug, Clone)]
pub struct Rejected {
    pub name: String,
    pub reason: &'static str,
    pub variant: Variant,
}

/// Why a combination makes no sense, if it does not. Each stage reads only the G-buffer and
/// the previous pass, so the only meaningless pairs are a kernel and a formula that speak
/// different languages: horizons need the GTAO integral and the integral needs horizons.
pub fn rejection(variant: &Variant) -> Option<&'static str> {
    super::pairing_error(variant)
}

/// The number of combinations `full` walks (accepted plus rejected).
pub const COMBINATIONS: usize = KERNELS.len()
    * NOISES.len()
    * FORMULAS.len()
    * BLURS.len()
    * BLEEDS.len()
    * LUMINANCES.len()
    * RESOLUTIONS.len()
    * PRECISIONS.len();

/// All combinations, named `kernel-noise-formula-blur-bleed-luminance[-half][-f16]`, with the
/// rejected ones.
pub fn full() -> (Vec<Named>, Vec<Rejected>) {
    let mut accepted = Vec::new();
    let mut rejected = Vec::new();
    let stages = KERNELS.iter().flat_map(|&kernel| {
        NOISES.iter().flat_map(move |&noise| FORMULAS.iter().map(move |&formula| (kernel, noise, formula)))
    });
    for (kernel, noise, formula) in stages {
        for blur in BLURS {
            for bleed in BLEEDS {
                for luminance in LUMINANCES {
                    for resolution in RESOLUTIONS {
                        for precision in PRECISIONS {
                            let variant = Variant {
                                ao: AoPass::On,
                                kernel,
                                noise,
                                formula,
                                blur,
                                bleed,
                                luminance,
                                resolution,
                                precision,
                                params: Params::default(),
                            };
                            let name = matrix_name(&variant);
                            match rejection(&variant) {
                                Some(reason) => rejected.push(Rejected { name, reason, variant }),
                                None => accepted.push(Named { name, variant }),
                            }
                        }
                    }
                }
            }
        }
    }
    (accepted, rejected)
}

/// The part of the matrix that runs where each variant costs a driver compile (the render,
/// hard-case and validator tests): every combination of the stage choices at full resolution
/// in f32, plus each of the three other resolution x precision pairs with every valid kernel /
/// formula pair and every blur, with noise, bleed and luminance cycled over those so that each
/// of their values meets each resolution x precision pair too. The full product (960 valid
/// variants) is composed and emitted by `ssaogen matrix`; driving lavapipe's compiler through
/// all of it would take the test suite past its time budget.
pub fn sampled() -> Vec<Named> {
    let (all, _) = full();
    let mut out: Vec<Named> =
        all.iter().filter(|n| n.variant.resolution.is_full() && n.variant.precision.is_f32()).cloned().collect();
    let others =
        [(Resolution::Half, Precision::F32), (Resolution::Full, Precision::F16), (Resolution::Half, Precision::F16)];
    let pairs: Vec<(Kernel, Formula)> = KERNELS
        .iter()
        .flat_map(|&k| FORMULAS.iter().map(move |&f| (k, f)))
        .filter(|&(kernel, formula)| {
            let probe = Variant { kernel, formula, ..out[0].variant.clone() };
            rejection(&probe).is_none()
        })
        .collect();
    for (r, &(resolution, precision)) in others.iter().enumerate() {
        for (j, &(kernel, formula)) in pairs.iter().enumerate() {
            for (b, &blur) in BLURS.iter().enumerate() {
                let variant = Variant {
                    ao: AoPass::On,
                    kernel,
                    noise: NOISES[(j + b + r) % NOISES.len()],
                    formula,
                    blur,
                    bleed: BLEEDS[(j + b) % BLEEDS.len()],
                    luminance: LUMINANCES[(j + r) % LUMINANCES.len()],
                    resolution,
                    precision,
                    params: Params::default(),
                };
                out.push(Named { name: matrix_name(&variant), variant });
            }
        }
    }
    out
}

pub fn matrix_name(v: &Variant) -> String {
    let kernel = match v.kernel {
        Kernel::CrytekSphere => "sphere".to_owned(),
        Kernel::Hemisphere { samples } => format!("hemi{}", samples.0),
        Kernel::ScreenAxes { steps } => format!("axes{}", steps.0),
        Kernel::Horizon { slices, steps } => format!("horizon{}x{}", slices.0, steps.0),
    };
    let noise = match v.noise {
        Noise::Off => "nonoise",
        Noise::Rotation4x4 => "rot4",
    };
    let formula = match v.formula {
        Formula::Seed => "seed",
        Formula::Mendez => "mendez",
        Formula::DepthCompare => "depthcmp",
        Formula::Gtao => "gtao",
    };
    let blur = match v.blur {
        Blur::Off => "noblur",
        Blur::Box4x4 => "box4",
        Blur::Bilateral13 => "bilat13",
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
    let resolution = if v.resolution.is_full() { "" } else { "-half" };
    let precision = if v.precision.is_f32() { "" } else { "-f16" };
    format!("{kernel}-{noise}-{formula}-{blur}-{bleed}-{lum}{resolution}{precision}")
}
