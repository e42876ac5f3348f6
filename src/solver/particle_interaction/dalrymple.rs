//! The pair routines of the dynamic boundary (Dalrymple & Knio 2001):
//! self_BC_Dalrymple_2D, celij_BC_Dalrymple_2D, and the pair body they
//! share (also used by the floating-body variants in
//! [`super::dalrymple_fb`]).
#![allow(non_snake_case)]

use super::Ibox;
use crate::fortran::intrinsics::fmax;
use crate::solver::calc_viscosity::{ViscArgs, Viscosity};
use crate::solver::calculations::{gradients_calc_basic, periodicityCorrection, vorticity_calc};
use crate::solver::common::Common;
use crate::solver::kernels::Kernel;
use crate::solver::real::Real;

/// The body of the pair loop of self/celij_BC_Dalrymple(_FloatingBodies):
/// momentum, energy, continuity and XSPH terms of particles i and j.
/// `FB` selects the floating-body form of the pressure force (none on
/// fixed boundaries, mass-weighted on floating ones).
#[inline(always)]
pub fn pair_dalrymple<X: Real, K: Kernel, V: Viscosity, const FB: bool>(
    c: &mut Common<X>,
    i: usize,
    j: usize,
    drx: X,
    drz: X,
    rr2: f32,
) {
    let dux = c.up[i] - c.up[j];
    let duz = c.wp[i] - c.wp[j];

    let (Wab, frx, frz) = K::kernel(c, drx, drz, rr2);
    // kernel_correction_NC/KC/KGC by i_kernelcorrection (see
    // crate::solver::kernel_correction).
    let g = crate::solver::kernel_correction::kernel_correction_of(c, i, j, Wab, frx, frz);
    let (frxi, frzi, frxj, frzj) = (g.frxi, g.frzi, g.frxj, g.frzj);

    let robar = 0.5 * (c.rhop[i] + c.rhop[j]);
    let one_over_rhobar = 2.0 / (c.rhop[i] + c.rhop[j]);
    let cbar = 0.5 * (c.cs[i] + c.cs[j]);

    let dot = (drx * X::w(dux) + drz * X::w(duz)).r4();
    c.visc_dt = fmax(dot / (rr2 + c.eta2), c.visc_dt);

    let mut p_v = c.pr[i] + c.pr[j];

    if K::TENSILE {
        let mut fab = Wab * c.od_Wdeltap;
        fab = fab * fab;
        fab = fab * fab;
        let Ra = if c.p[i] > 0.0 {
            0.01 * c.pr[i]
        } else {
            0.2 * c.pr[i].abs()
        };
        let Rb = if c.p[j] > 0.0 {
            0.01 * c.pr[j]
        } else {
            0.2 * c.pr[j].abs()
        };
        p_v += (Ra + Rb) * fab;
    }

    if FB {
        let nb = c.nb as usize;
        let nbfm = c.nbfm as usize;
        if i > nb {
            c.ax[i] -= c.pm[j] * p_v * frxi;
            c.az[i] -= c.pm[j] * p_v * frzi;
        } else if i > nbfm {
            c.ax[i] -= c.pm[j] * p_v * frxi * c.pm[i];
            c.az[i] -= c.pm[j] * p_v * frzi * c.pm[i];
        }
        if j > nb {
            c.ax[j] += c.pm[i] * p_v * frxj;
            c.az[j] += c.pm[i] * p_v * frzj;
        } else if j > nbfm {
            c.ax[j] += c.pm[i] * p_v * frxj * c.pm[j];
            c.az[j] += c.pm[i] * p_v * frzj * c.pm[j];
        }
    } else {
        c.ax[i] -= c.pm[j] * p_v * frxi;
        c.az[i] -= c.pm[j] * p_v * frzi;
        c.ax[j] += c.pm[i] * p_v * frxj;
        c.az[j] += c.pm[i] * p_v * frzj;
    }

    gradients_calc_basic(c, i, j, dux, duz, &g);

    let a = ViscArgs {
        dot,
        drx,
        drz,
        dux,
        duz,
        rr2,
        cbar,
        robar,
        one_over_rhobar,
    };
    let (term2i, term2j) = V::viscosity(c, &a, i, j, &g);

    let term1i = 0.5 * p_v * (frxi * dux + frzi * duz);
    let term1j = 0.5 * p_v * (frxj * dux + frzj * duz);
    c.aTE[i] += c.pm[j] * (term1i + term2i);
    c.aTE[j] += c.pm[i] * (term1j + term2j);

    let dot2i = dux * frxi + duz * frzi;
    let dot2j = dux * frxj + duz * frzj;
    c.ar[i] += c.pm[j] * dot2i;
    c.ar[j] += c.pm[i] * dot2j;

    let pmj_Wab_over_rhobar = c.pm[j] * Wab * one_over_rhobar;
    c.ux[i] -= dux * pmj_Wab_over_rhobar;
    c.wx[i] -= duz * pmj_Wab_over_rhobar;

    let pmi_Wab_over_rhobar = c.pm[i] * Wab * one_over_rhobar;
    c.ux[j] += dux * pmi_Wab_over_rhobar;
    c.wx[j] += duz * pmi_Wab_over_rhobar;

    if c.ipoute == 1 && c.i_vort == 1 && i > c.nb as usize && j > c.nb as usize {
        vorticity_calc(c, i, j, dux, duz, &g);
    }
}

/// The pairs inside cell j1 (shared by the plain and floating-body
/// variants, which differ in the first kind_p2 and in the pair body).
#[inline(always)]
pub(super) fn self_loop<X: Real, K: Kernel, V: Viscosity, const FB: bool>(
    c: &mut Common<X>,
    ibox: &Ibox,
    j1: i32,
    kind_p1: i32,
    kind_p2_start: i32,
) {
    for kind_p2 in kind_p2_start..=2 {
        // kind_p1 > kind_p2: the original starts jj past nplink_max, so
        // there is nothing to do.
        if kind_p1 > kind_p2 {
            continue;
        }
        let l1 = &ibox[(kind_p1 - 1) as usize][j1 as usize];
        let l2 = &ibox[(kind_p2 - 1) as usize][j1 as usize];
        let mut jj_start = 0usize; // 0-based: the original's jj_start - 1
        for &iu in l1.iter() {
            if kind_p1 == kind_p2 {
                jj_start += 1;
            }
            let i = iu as usize;
            let (xi, zi) = (c.xp[i], c.zp[i]);
            for &ju in &l2[jj_start.min(l2.len())..] {
                let j = ju as usize;
                let drx = xi - c.xp[j];
                let drz = zi - c.zp[j];
                let rr2 = (drx * drx + drz * drz).r4();
                if rr2 < c.fourh2 && rr2 > 1.0e-18 {
                    pair_dalrymple::<X, K, V, FB>(c, i, j, drx, drz, rr2);
                }
            }
        }
    }
}

/// The pairs of cell j1 with neighbour cell j2.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
pub(super) fn celij_loop<X: Real, K: Kernel, V: Viscosity, const FB: bool>(
    c: &mut Common<X>,
    ibox: &Ibox,
    j1: i32,
    j2: i32,
    kind_p1: i32,
    kind_p2_start: i32,
    lx2: i32,
) {
    for kind_p2 in kind_p2_start..=2 {
        let l2 = &ibox[(kind_p2 - 1) as usize][j2 as usize];
        if !l2.is_empty() {
            let l1 = &ibox[(kind_p1 - 1) as usize][j1 as usize];
            for &iu in l1.iter() {
                let i = iu as usize;
                let (xi, zi) = (c.xp[i], c.zp[i]);
                for &ju in l2.iter() {
                    let j = ju as usize;
                    let mut drx = xi - c.xp[j];
                    let drz = zi - c.zp[j];
                    periodicityCorrection(c, i, j, &mut drx, lx2);
                    let rr2 = (drx * drx + drz * drz).r4();
                    if rr2 < c.fourh2 && rr2 > 1.0e-18 {
                        pair_dalrymple::<X, K, V, FB>(c, i, j, drx, drz, rr2);
                    }
                }
            }
        }
    }
}

/// Port of self_BC_Dalrymple_2D.
#[inline(always)]
pub fn self_BC_Dalrymple<X: Real, K: Kernel, V: Viscosity>(
    c: &mut Common<X>,
    ibox: &Ibox,
    j1: i32,
    kind_p1: i32,
    ini_kind_p2: i32,
) {
    self_loop::<X, K, V, false>(c, ibox, j1, kind_p1, ini_kind_p2);
}

/// Port of celij_BC_Dalrymple_2D.
#[inline(always)]
pub fn celij_BC_Dalrymple<X: Real, K: Kernel, V: Viscosity>(
    c: &mut Common<X>,
    ibox: &Ibox,
    j1: i32,
    j2: i32,
    kind_p1: i32,
    ini_kind_p2: i32,
    lx2: i32,
) {
    celij_loop::<X, K, V, false>(c, ibox, j1, j2, kind_p1, ini_kind_p2, lx2);
}
