//! The terms of one pair that every fast walk shares, scalar or batched,
//! computed by the faithful formulas from the two sides' values, and how
//! they are added to the two particles' six sums.

use crate::solver::calc_viscosity::{Grad, ViscArgs, Viscosity};
use crate::solver::common::Common;
use crate::solver::kernels::Kernel;
use crate::solver::particle_interaction::monaghan::pressure_term_values;
use crate::solver::particle_interaction::{pair_start_values, PairStart, Side};
use crate::solver::real::Real;

/// What one pair inside the support gives its two particles i and j, apart
/// from the CSPH gradients and the vorticity (which read the state by
/// index, so [`pair`](super::pair) adds them itself): each a product the
/// scalar code adds to a sum, computed by the faithful formulas from the sides'
/// values ([`pair_start_values`], [`pressure_term_values`],
/// [`Viscosity::terms`]).
#[derive(Clone, Copy, Default)]
pub(in crate::solver::fast) struct Terms<VT> {
    /// pm(j) p_v (frx, frz), which i loses, and pm(i) p_v (frx, frz), which
    /// j gains.
    pub(in crate::solver::fast) pres: [f32; 4],
    pub(in crate::solver::fast) visc: VT,
    /// The thermal-energy terms of i and j.
    pub(in crate::solver::fast) te: [f32; 2],
    /// The continuity terms of i and j.
    pub(in crate::solver::fast) ar: [f32; 2],
    /// The XSPH terms: (dux, duz) pm(j) Wab / rhobar, which i loses, and
    /// (dux, duz) pm(i) Wab / rhobar, which j gains.
    pub(in crate::solver::fast) xsph: [f32; 4],
    /// The pair's visc_dt term.
    pub(in crate::solver::fast) vd: f32,
}

/// The [`Terms`] of the pair (i, j) with the sides' values `a`, `b` and
/// the distance vector from j to i; also the pair's start terms, for the
/// CSPH gradients. `i` and `j` only reach the viscosity (the SPS stresses
/// are read by index; the other viscosities ignore them).
#[inline(always)]
#[allow(clippy::too_many_arguments)]
pub(in crate::solver::fast) fn pair_terms<X: Real, K: Kernel, V: Viscosity>(
    c: &Common<X>,
    a: &Side,
    b: &Side,
    drx: X,
    drz: X,
    rr2: f32,
    i: usize,
    j: usize,
) -> (Terms<V::T>, PairStart<X>) {
    pair_terms_by::<X, K, V::T>(c, a, b, drx, drz, rr2, |va, g| V::terms(c, va, i, j, g))
}

/// A pair's viscous terms (the force and both thermal-energy terms) times
/// `s`: NUMERICS' `boundary_viscosity_factor` for a pair of a water
/// particle with a dynamic-boundary one (DualSPHysics' ViscoBoundFactor),
/// 1 elsewhere (a product with 1 is the same bits).
#[inline(always)]
pub(in crate::solver::fast) fn visc_times<V: Viscosity>(
    (t, term2i, term2j): (V::T, f32, f32),
    s: f32,
) -> (V::T, f32, f32) {
    (V::scaled(t, s), term2i * s, term2j * s)
}

/// [`pair_terms`] with the viscosity's terms from `visc` (the batched
/// repulsive-force walk gives them from values it carries).
#[inline(always)]
pub(in crate::solver::fast) fn pair_terms_by<X: Real, K: Kernel, VT>(
    c: &Common<X>,
    a: &Side,
    b: &Side,
    drx: X,
    drz: X,
    rr2: f32,
    visc: impl FnOnce(&ViscArgs<X>, &Grad) -> (VT, f32, f32),
) -> (Terms<VT>, PairStart<X>) {
    let st = pair_start_values::<X, K>(c, a, b, drx, drz, rr2);
    pair_terms_from::<X, K, VT>(c, a, b, st, visc)
}

/// [`pair_terms_by`] from the pair's start terms `st`.
#[inline(always)]
pub(in crate::solver::fast) fn pair_terms_from<X: Real, K: Kernel, VT>(
    c: &Common<X>,
    a: &Side,
    b: &Side,
    st: PairStart<X>,
    visc: impl FnOnce(&ViscArgs<X>, &Grad) -> (VT, f32, f32),
) -> (Terms<VT>, PairStart<X>) {
    let (dux, duz, Wab, g) = (st.dux, st.duz, st.Wab, st.g);
    let (frx, frz) = (g.frxi, g.frzi);
    let p_v = pressure_term_values::<X, K>(c, a, b, Wab);
    let (pmi, pmj) = (a.pm, b.pm);
    let (visc, term2i, term2j) = visc(&st.visc, &g);
    let term1 = 0.5 * p_v * (frx * dux + frz * duz);
    let dot2 = dux * frx + duz * frz;
    let wi = pmj * Wab * st.one_over_rhobar;
    let wj = pmi * Wab * st.one_over_rhobar;
    let t = Terms {
        pres: [
            pmj * p_v * frx,
            pmj * p_v * frz,
            pmi * p_v * frx,
            pmi * p_v * frz,
        ],
        visc,
        te: [pmj * (term1 + term2i), pmi * (term1 + term2j)],
        ar: [pmj * dot2, pmi * dot2],
        xsph: [dux * wi, duz * wi, dux * wj, duz * wj],
        vd: st.visc_dt,
    };
    (t, st)
}

/// The six sums every run needs, of one particle (in this memory order:
/// the AVX2 walk adds them as lanes).
#[derive(Clone, Copy, Default)]
#[repr(C)]
pub(in crate::solver::fast) struct Six {
    pub(in crate::solver::fast) ax: f32,
    pub(in crate::solver::fast) az: f32,
    pub(in crate::solver::fast) ar: f32,
    pub(in crate::solver::fast) aTE: f32,
    pub(in crate::solver::fast) ux: f32,
    pub(in crate::solver::fast) wx: f32,
}

/// The pair's additions to the (ax, az) of i and of j: the pressure and
/// the viscous force added together first, so that each of a particle's
/// (ax, az) sums gets one addition per pair instead of the faithful body's
/// two (the chains of a particle's sums bound the walk's speed).
#[inline(always)]
pub(in crate::solver::fast) fn forces<V: Viscosity>(t: &Terms<V::T>) -> [f32; 4] {
    let (mut fxi, mut fzi) = (-t.pres[0], -t.pres[1]);
    let (mut fxj, mut fzj) = (t.pres[2], t.pres[3]);
    V::add_i(&mut fxi, &mut fzi, &t.visc);
    V::add_j(&mut fxj, &mut fzj, &t.visc);
    [fxi, fzi, fxj, fzj]
}

/// Adds a pair's terms to i's sums (`si`) and j's: the [`forces`] `f`,
/// then the thermal-energy, continuity and XSPH terms as [`Terms`] holds
/// them.
#[inline(always)]
pub(in crate::solver::fast) fn add(
    si: &mut Six,
    sj: &mut Six,
    f: [f32; 4],
    te: [f32; 2],
    ar: [f32; 2],
    xsph: [f32; 4],
) {
    si.ax += f[0];
    si.az += f[1];
    sj.ax += f[2];
    sj.az += f[3];
    si.aTE += te[0];
    sj.aTE += te[1];
    si.ar += ar[0];
    sj.ar += ar[1];
    si.ux -= xsph[0];
    si.wx -= xsph[1];
    sj.ux += xsph[2];
    sj.wx += xsph[3];
}

/// Adds pair terms `t` to i's sums and j's ([`forces`], then [`add`]).
#[inline(always)]
pub(in crate::solver::fast) fn apply<V: Viscosity>(si: &mut Six, sj: &mut Six, t: &Terms<V::T>) {
    add(si, sj, forces::<V>(t), t.te, t.ar, t.xsph);
}
