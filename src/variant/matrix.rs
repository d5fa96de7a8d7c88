//! The full permutation matrix: every combination of structural choices at default numbers.

use super::{AoPass, Bleed, Blur, Count, Formula, Kernel, Luminance, Named, Noise, Params, Variant};

pub const KERNELS: [Kernel; 3] = [
    Kernel::CrytekSphere,
    Kernel::Hemisphere { samples: Count(16) },
    Kernel::ScreenAxes { steps: Count(4) },
];
pub const NOISES: [Noise; 2] = [Noise::Off, Noise::Rotation4x4];
pub const FORMULAS: [Formula; 3] = [Formula::Seed, Formula::Mendez, Formula::DepthCompare];
pub const BLURS: [Blur; 3] = [Blur::Off, Blur::Box4x4, Blur::Bilateral13];
pub const BLEEDS: [Bleed; 2] = [Bleed::Off, Bleed::OneBounce];
pub const LUMINANCES: [Luminance; 2] = [Luminance::Off, Luminance::Modulate];

/// A combination that is left out of the matrix, and why.
#[derive(Debug, Clone)]
pub struct Rejected {
    pub name: String,
    pub reason: &'static str,
}

/// Why a combination makes no sense, if it does not. Every combination of today's choices is
/// meaningful (each stage reads only the G-buffer and the previous pass), so none is rejected.
pub fn rejection(_variant: &Variant) -> Option<&'static str> {
    None
}

/// All combinations, named `kernel-noise-formula-blur-bleed-luminance`, with the rejected ones.
pub fn full() -> (Vec<Named>, Vec<Rejected>) {
    let mut accepted = Vec::new();
    let mut rejected = Vec::new();
    for kernel in KERNELS {
        for noise in NOISES {
            for formula in FORMULAS {
                for blur in BLURS {
                    for bleed in BLEEDS {
                        for luminance in LUMINANCES {
                            let variant = Variant {
                                ao: AoPass::On,
                                kernel,
                                noise,
                                formula,
                                blur,
                                bleed,
                                luminance,
                                params: Params::default(),
                            };
                            let name = matrix_name(&variant);
                            match rejection(&variant) {
                                Some(reason) => rejected.push(Rejected { name, reason }),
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

pub fn matrix_name(v: &Variant) -> String {
    let kernel = match v.kernel {
        Kernel::CrytekSphere => "sphere".to_owned(),
        Kernel::Hemisphere { samples } => format!("hemi{}", samples.0),
        Kernel::ScreenAxes { steps } => format!("axes{}", steps.0),
    };
    let noise = match v.noise {
        Noise::Off => "nonoise",
        Noise::Rotation4x4 => "rot4",
    };
    let formula = match v.formula {
        Formula::Seed => "seed",
        Formula::Mendez => "mendez",
        Formula::DepthCompare => "depthcmp",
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
    format!("{kernel}-{noise}-{formula}-{blur}-{bleed}-{lum}")
}
