//! The pair routines of the repulsive-force boundary (iBC = 1):
//! self_BC_Monaghan_2D, celij_BC_Monaghan_2D and their floating-body forms
//! self_BC_Monaghan_FloatingBodies_2D, celij_BC_Monaghan_FloatingBodies_2D.
//!
//! Fluid-fluid pairs get the full SPH terms; a fluid particle near a wall
//! particle gets the wall force of the chosen `monaghanBC` routine
//! ([`super::monaghan_bc`]) and the wall viscosity. In the floating-body
//! form a floating wall particle also gets the opposite force (mass
//! weighted), and wall particles of different bodies repel each other.
//!
//! The floating-body self and celij routines of the original differ in
//! three slips, kept here (`CELIJ` selects): self adds `term2j` to aTE(i);
//! celij weighs the XSPH term of j with pm(j) and the wall viscosity on a
//! floating j with pVol(i).
//!
//! The angular-momentum-correction forms of monaghanBC exist in the
//! original's sources but no generated makefile links them (the lines are
//! commented out in the generator); they are selected here only by
//! [`crate::solver::parameters::Options`]' `monaghan_ang_mom` (the
//! `--monaghan-ang-mom-correction` switch of sphysics2d).
#![allow(non_snake_case)]

use super::monaghan_bc::{AngMom, FloatingBodies, FloatingBodiesAngMom, MonaghanBc, Plain};
use super::{pair_start, xsph_pair};
use crate::solver::sweep::{serial, Pair};
use crate::solver::calc_viscosity::Viscosity;
use crate::solver::calculations::{gradients_calc_basic, vorticity_calc};
use crate::solver::common::Common;
use crate::solver::kernels::Kernel;
use crate::solver::parameters::{KernelCorrection, Options};
use crate::solver::real::Real;

/// `p_v` with Monaghan's tensile correction when the kernel asks for it.
#[inline(always)]
fn pressure_term<X: Real, K: Kernel>(c: &Common<X>, i: usize, j: usize, Wab: f32) -> f32 {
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
    p_v
}

/// The wall viscosity coefficient `pVol(k)*visc_wall*((drx*frx+drz*frz)/(rr2+eta2))`.
#[inline(always)]
pub(super) fn wall_visc<X: Real>(
    c: &Common<X>,
    k: usize,
    drx: X,
    drz: X,
    frx: f32,
    frz: f32,
    rr2: f32,
) -> f32 {
    (X::w(c.pVol[k] * c.visc_wall) * ((drx * X::w(frx) + drz * X::w(frz)) / X::w(rr2 + c.eta2)))
        .r4()
}

/// `call MonaghanBC(...)`: the variant for the floating-body flag and the
/// angular-momentum switch.
#[inline(always)]
pub(super) fn wall_force<X: Real, const FB: bool>(
    c: &mut Common<X>,
    amc: bool,
    iip: usize,
    jjp: usize,
    drx: X,
    drz: X,
    duxp: f32,
    duzp: f32,
) -> (f32, f32) {
    match (FB, amc) {
        (false, false) => Plain::bc(c, iip, jjp, drx, drz, duxp, duzp),
        (false, true) => AngMom::bc(c, iip, jjp, drx, drz, duxp, duzp),
        (true, false) => FloatingBodies::bc(c, iip, jjp, drx, drz, duxp, duzp),
        (true, true) => FloatingBodiesAngMom::bc(c, iip, jjp, drx, drz, duxp, duzp),
    }
}

/// The body of the pair loops. `FB`: floating-body form; `CELIJ`: the
/// celij form of the floating-body routine (see the module doc). The
/// kernel correction and the monaghanBC variant are chosen at run time
/// (`corr`, `amc`) to keep the number of compiled loops small.
#[inline(always)]
fn pair_monaghan<X: Real, K: Kernel, V: Viscosity, const FB: bool, const CELIJ: bool>(
    c: &mut Common<X>,
    corr: KernelCorrection,
    amc: bool,
    i: usize,
    j: usize,
    drx: X,
    drz: X,
    rr2: f32,
) {
    let st = pair_start::<X, K>(c, corr, i, j, drx, drz, rr2);
    let (dux, duz, Wab, g) = (st.dux, st.duz, st.Wab, st.g);
    let (frxi, frzi, frxj, frzj) = (g.frxi, g.frzi, g.frxj, g.frzj);

    let p_v = pressure_term::<X, K>(c, i, j, Wab);

    let nb = c.nb as usize;
    let nbfm = c.nbfm.max(0) as usize;
    if i > nb && j > nb {
        c.ax[i] -= c.pm[j] * p_v * frxi;
        c.az[i] -= c.pm[j] * p_v * frzi;
        c.ax[j] += c.pm[i] * p_v * frxj;
        c.az[j] += c.pm[i] * p_v * frzj;

        gradients_calc_basic(c, i, j, dux, duz, &g);

        let (term2i, term2j) = V::viscosity(c, &st.visc, i, j, &g);

        let dot2i = dux * frxi + duz * frzi;
        let dot2j = dux * frxj + duz * frzj;
        c.ar[i] += c.pm[j] * dot2i;
        c.ar[j] += c.pm[i] * dot2j;

        let term1i = 0.5 * p_v * (frxi * dux + frzi * duz);
        let term1j = 0.5 * p_v * (frxj * dux + frzj * duz);
        // The floating-body self routine adds term2j to particle i.
        let t2i = if FB && !CELIJ { term2j } else { term2i };
        c.aTE[i] += c.pm[j] * (term1i + t2i);
        c.aTE[j] += c.pm[i] * (term1j + term2j);

        // The floating-body celij routine weighs j's term with pm(j).
        let pmi = if FB && CELIJ { c.pm[j] } else { c.pm[i] };
        xsph_pair(c, i, j, &st, pmi);

        if c.ipoute == 1 && c.i_vort == 1 && i > nb && j > nb {
            vorticity_calc(c, i, j, dux, duz, &g);
        }
    } else if i > nb && j <= nb {
        let (fxbMON, fzbMON) = wall_force::<X, FB>(c, amc, i, j, drx, drz, dux, duz);
        c.ax[i] += fxbMON;
        c.az[i] += fzbMON;
        let temp = wall_visc(c, i, drx, drz, frxi, frzi, rr2);
        c.ax[i] += temp * dux;
        c.az[i] += temp * duz;
        if FB && j > nbfm {
            // The opposite force on the floating body (not per unit mass).
            c.ax[j] -= fxbMON * c.pm[i];
            c.az[j] -= fzbMON * c.pm[i];
            let k = if CELIJ { i } else { j };
            let temp = wall_visc(c, k, drx, drz, frxj, frzj, rr2);
            c.ax[j] -= temp * dux * c.pm[i];
            c.az[j] -= temp * duz * c.pm[i];
        }
    } else if j > nb && i <= nb {
        let (fxbMON, fzbMON) = wall_force::<X, FB>(c, amc, j, i, -drx, -drz, -dux, -duz);
        c.ax[j] += fxbMON;
        c.az[j] += fzbMON;
        let temp = wall_visc(c, j, drx, drz, frxj, frzj, rr2);
        c.ax[j] -= temp * dux;
        c.az[j] -= temp * duz;
        if FB && i > nbfm {
            c.ax[i] -= fxbMON * c.pm[j];
            c.az[i] -= fzbMON * c.pm[j];
            let temp = wall_visc(c, i, drx, drz, frxi, frzi, rr2);
            c.ax[i] += temp * dux * c.pm[j];
            c.az[i] += temp * duz * c.pm[j];
        }
    } else if FB && i <= nb && j <= nb {
        // Wall particles of a floating body against other walls.
        wall_wall(c, amc, i, j, drx, drz, dux, duz);
    }
}

/// Wall particles of floating bodies against other wall particles (the
/// same in every repulsive-force floating-body pair routine, Riemann forms
/// included): the pair force weighted with the partner's mass.
#[inline(always)]
pub(super) fn wall_wall<X: Real>(
    c: &mut Common<X>,
    amc: bool,
    i: usize,
    j: usize,
    drx: X,
    drz: X,
    dux: f32,
    duz: f32,
) {
    let nbfm = c.nbfm.max(0) as usize;
    if i > nbfm {
        if j > nbfm {
            if c.num_FB > 1 && c.i_FB_Pointer_Info[i] != c.i_FB_Pointer_Info[j] {
                let (fxbMON, fzbMON) = wall_force::<X, true>(c, amc, i, j, drx, drz, dux, duz);
                c.ax[i] += fxbMON * c.pm[j];
                c.az[i] += fzbMON * c.pm[j];
                c.ax[j] -= fxbMON * c.pm[j];
                c.az[j] -= fzbMON * c.pm[j];
            }
        } else {
            let (fxbMON, fzbMON) = wall_force::<X, true>(c, amc, i, j, drx, drz, dux, duz);
            c.ax[i] += fxbMON * c.pm[j];
            c.az[i] += fzbMON * c.pm[j];
        }
    } else if j > nbfm {
        let (fxbMON, fzbMON) = wall_force::<X, true>(c, amc, j, i, -drx, -drz, -dux, -duz);
        c.ax[j] += fxbMON * c.pm[i];
        c.az[j] += fzbMON * c.pm[i];
    }
}

/// The pair sweep of ac_2D with the repulsive-force routines the options
/// select: self_BC_Monaghan_2D / celij_BC_Monaghan_2D and their
/// floating-body forms (the pair's `celij` flag picks the routine).
pub fn sweep_monaghan<X: Real>(c: &mut Common<X>, pairs: &[Pair<X>], opt: &Options) {
    let (corr, amc) = (opt.correction, opt.monaghan_ang_mom);
    crate::with_kernel!(opt.kernel, K => crate::with_viscosity!(opt.viscosity, V => {
        if opt.floating_bodies {
            serial(c, pairs, |c, p| {
                let (i, j) = (p.i as usize, p.j as usize);
                if p.celij {
                    pair_monaghan::<X, K, V, true, true>(c, corr, amc, i, j, p.drx, p.drz, p.rr2)
                } else {
                    pair_monaghan::<X, K, V, true, false>(c, corr, amc, i, j, p.drx, p.drz, p.rr2)
                }
            });
        } else {
            serial(c, pairs, |c, p| {
                pair_monaghan::<X, K, V, false, false>(c, corr, amc, p.i as usize, p.j as usize, p.drx, p.drz, p.rr2)
            });
        }
    }));
}
