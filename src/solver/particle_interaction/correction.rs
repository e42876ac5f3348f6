//! The per-pair part of the kernel corrections, called by every pair body
//! after the kernel: kernel_correction_NC_2D (the plain gradient),
//! kernel_correction_KC_2D (the plain gradient, and the Shepard sums of the
//! fluid neighbours), kernel_correction_KGC_2D (each particle's gradient
//! times its correction matrix L). The sweeps that build L and use the
//! Shepard sums are in [`crate::solver::kernel_correction`].

use crate::solver::calc_viscosity::Grad;
use crate::solver::common::Common;
use crate::solver::parameters::KernelCorrection;
use crate::solver::real::Real;

/// Port of kernel_correction_NC_2D / _KC_2D / _KGC_2D, the gradient part:
/// the gradients used for i and for j: the plain kernel gradient (NC, KC),
/// or each multiplied by the particle's L (KGC; zero for particles whose L
/// the pre-sweep never set, as in the original).
#[inline(always)]
pub fn corrected_gradient<X: Real>(
    c: &Common<X>,
    corr: KernelCorrection,
    i: usize,
    j: usize,
    frx: f32,
    frz: f32,
) -> Grad {
    match corr {
        KernelCorrection::Kgc => Grad {
            frxi: c.kern.aL_a11[i] * frx + c.kern.aL_a12[i] * frz,
            frzi: c.kern.aL_a21[i] * frx + c.kern.aL_a22[i] * frz,
            frxj: c.kern.aL_a11[j] * frx + c.kern.aL_a12[j] * frz,
            frzj: c.kern.aL_a21[j] * frx + c.kern.aL_a22[j] * frz,
        },
        _ => Grad {
            frxi: frx,
            frzi: frz,
            frxj: frx,
            frzj: frz,
        },
    }
}

/// Port of kernel_correction_KC_2D, the Shepard part: the terms
/// (sum_wab, rhop_sum) to add to i (when j is fluid)
/// and to j (when i is fluid); `None` where nothing is added.
#[inline(always)]
pub fn kc_terms<X: Real>(c: &Common<X>, i: usize, j: usize, Wab: f32) -> [Option<(f32, f32)>; 2] {
    let nb = c.phys.nb as usize;
    let ti = if j > nb {
        Some((Wab * c.filter.pVol[j], c.part.pm[j] * Wab))
    } else {
        None
    };
    let tj = if i > nb {
        Some((Wab * c.filter.pVol[i], c.part.pm[i] * Wab))
    } else {
        None
    };
    [ti, tj]
}
