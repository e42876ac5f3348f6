//! What the pair routines compute first for a pair: each side's values
//! ([`Side`]), the velocity difference, the kernel and its gradient, the
//! means and the viscosity's arguments ([`PairStart`]), and the XSPH terms.

use crate::solver::common::Common;
use crate::solver::parameters::KernelCorrection;
use crate::solver::real::Real;

use super::correction;

/// What the repulsive-force pair routines (plain and Riemann) compute
/// first for a pair within 2h: the velocity difference, the kernel and its
/// corrected gradients, the mean density and sound speed, the viscosity
/// arguments, KC's Shepard terms and the pair's visc_dt term.
pub struct PairStart<X: Real> {
    pub dux: f32,
    pub duz: f32,
    pub Wab: f32,
    pub g: super::calc_viscosity::Grad,
    pub one_over_rhobar: f32,
    pub visc: super::calc_viscosity::ViscArgs<X>,
    pub kc: [Option<(f32, f32)>; 2],
    pub visc_dt: f32,
}

/// The state of one particle of a pair as the pair formulas read it,
/// taken by value: the formulas then need no index into the state, so fast
/// mode can run them over packed copies in a loop the compiler vectorises
/// ([`crate::solver::fast::dalrymple`]). The faithful routines load it from
/// the arrays ([`Side::of`]); the values, and so the bits, are the same.
#[derive(Debug, Clone, Copy, Default)]
pub struct Side {
    pub up: f32,
    pub wp: f32,
    pub rhop: f32,
    pub cs: f32,
    /// p / rho^2 (`pr`, set at the start of `ac`).
    pub pr: f32,
    pub p: f32,
    pub pm: f32,
}

impl Side {
    /// Particle k's values.
    #[inline(always)]
    pub fn of<X: Real>(c: &Common<X>, k: usize) -> Side {
        Side {
            up: c.part.up[k],
            wp: c.part.wp[k],
            rhop: c.part.rhop[k],
            cs: c.part.cs[k],
            pr: c.part.pr[k],
            p: c.part.p[k],
            pm: c.part.pm[k],
        }
    }

    /// Particle k's values that [`pair_start_values`] reads (the others
    /// zero): the faithful routines load no more than before.
    #[inline(always)]
    pub fn start<X: Real>(c: &Common<X>, k: usize) -> Side {
        Side {
            up: c.part.up[k],
            wp: c.part.wp[k],
            rhop: c.part.rhop[k],
            cs: c.part.cs[k],
            pm: c.part.pm[k],
            ..Side::default()
        }
    }

    /// Particle k's values that the pressure term reads (the others zero).
    #[inline(always)]
    pub fn pressure<X: Real>(c: &Common<X>, k: usize) -> Side {
        Side {
            pr: c.part.pr[k],
            p: c.part.p[k],
            ..Side::default()
        }
    }
}

/// See [`PairStart`]; reads the state only.
#[inline(always)]
pub fn pair_start_terms<X: Real, K: super::kernels::Kernel>(
    c: &Common<X>,
    corr: KernelCorrection,
    i: usize,
    j: usize,
    drx: X,
    drz: X,
    rr2: f32,
) -> PairStart<X> {
    let mut s = pair_start_values::<X, K>(c, &Side::start(c, i), &Side::start(c, j), drx, drz, rr2);
    if corr == KernelCorrection::Kc {
        s.kc = correction::kc_terms(c, i, j, s.Wab);
    }
    // Uncorrected, g holds the kernel gradient itself.
    s.g = correction::corrected_gradient(c, corr, i, j, s.g.frxi, s.g.frzi);
    s
}

/// [`pair_start_terms`] of the pair (a, b) from its two sides' values,
/// without kernel correction (`g` the kernel gradient, no KC terms).
#[inline(always)]
pub fn pair_start_values<X: Real, K: super::kernels::Kernel>(
    c: &Common<X>,
    a: &Side,
    b: &Side,
    drx: X,
    drz: X,
    rr2: f32,
) -> PairStart<X> {
    let kern = K::kernel(c, drx, drz, rr2);
    let dot = approach(a, b, drx, drz);
    pair_start_with(c, a, b, drx, drz, rr2, kern, dot)
}

/// The pair's r . (u_a - u_b) in the positions' precision, rounded to
/// REAL(4) (the `dot` of the viscosity and visc_dt).
#[inline(always)]
pub fn approach<X: Real>(a: &Side, b: &Side, drx: X, drz: X) -> f32 {
    (drx * X::w(a.up - b.up) + drz * X::w(a.wp - b.wp)).r4()
}

/// [`pair_start_values`] with the kernel's (Wab, frx, frz) and the pair's
/// [`approach`] given: fast mode's batched walks compute those in loops of
/// their own (each loop of one precision, which the compiler vectorises).
#[inline(always)]
#[allow(clippy::too_many_arguments)]
pub fn pair_start_with<X: Real>(
    c: &Common<X>,
    a: &Side,
    b: &Side,
    drx: X,
    drz: X,
    rr2: f32,
    (Wab, frx, frz): (f32, f32, f32),
    dot: f32,
) -> PairStart<X> {
    let dux = a.up - b.up;
    let duz = a.wp - b.wp;
    let g = super::calc_viscosity::Grad {
        frxi: frx,
        frzi: frz,
        frxj: frx,
        frzj: frz,
    };

    let robar = 0.5 * (a.rhop + b.rhop);
    let one_over_rhobar = 2.0 / (a.rhop + b.rhop);
    let cbar = 0.5 * (a.cs + b.cs);

    PairStart {
        dux,
        duz,
        Wab,
        g,
        one_over_rhobar,
        visc: super::calc_viscosity::ViscArgs {
            dot,
            drx,
            drz,
            dux,
            duz,
            rr2,
            cbar,
            robar,
            one_over_rhobar,
            pmi: a.pm,
            pmj: b.pm,
        },
        kc: [None, None],
        visc_dt: dot / (rr2 + c.phys.eta2),
    }
}

/// The XSPH terms of a fluid pair: (ux, wx) taken from i, weighed with
/// pm(j), and given to j, weighed with `pmi` (pm(i), except where a
/// routine of the original weighs it otherwise).
#[inline(always)]
pub fn xsph_terms<X: Real>(c: &Common<X>, j: usize, s: &PairStart<X>, pmi: f32) -> [f32; 4] {
    let pmj_Wab_over_rhobar = c.part.pm[j] * s.Wab * s.one_over_rhobar;
    let pmi_Wab_over_rhobar = pmi * s.Wab * s.one_over_rhobar;
    [
        s.dux * pmj_Wab_over_rhobar,
        s.duz * pmj_Wab_over_rhobar,
        s.dux * pmi_Wab_over_rhobar,
        s.duz * pmi_Wab_over_rhobar,
    ]
}
