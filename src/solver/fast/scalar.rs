//! The scalar walk over fast mode's Verlet list and the pair terms every
//! fast walk shares (the batched walks of [`super::batched`] and
//! [`super::repulsive`] compute the same terms in vector lanes and add them
//! in this walk's order).
//!
//! Without periodic boundaries, each pair is evaluated once, over the half
//! neighbour list of [`super::verlet`] (built from the positions on a grid
//! of its own and kept over several half steps), and both its sides are
//! added where they belong (`sweep_verlet`): each worker thread owns a run
//! of the list's cell-sorted order and also walks the earlier places with
//! a neighbour in it, so every particle's sums receive their terms in the
//! order of one walk over the whole list at any thread count. No thread
//! writes another's particles, and there is no atomic.
//!
//! With a periodic boundary the faithful sweep corrects the distance by
//! cell column; there each particle instead walks its own neighbour list
//! built from the faithful pair list (`Neighbours`, `gather`) and sums only
//! its own side, every pair being evaluated from both ends.
//!
//! The formulas are the faithful ones: the support test
//! ([`crate::solver::sweep::support`]), the kernel
//! ([`Kernel::kernel`]), the viscosity ([`Viscosity::terms`]), the tensile
//! pressure term, the gradient and vorticity terms of
//! [`crate::solver::calculations`]. Only what a run reads is summed: the
//! CSPH velocity gradients only for the SPS viscosity (their one reader),
//! the vorticity only on frames that write it, and no KC Shepard sums (KC
//! is not taken here).
//!
//! Side i of pair (k, m) equals side j of pair (m, k) for every term summed
//! here: the uncorrected gradient is odd in the distance vector and the
//! velocity difference is odd too, and floating-point negation is exact, so
//! the two arrangements compute the same terms. They add them in other
//! orders than the faithful sweep, so the sums round differently: fast mode
//! promises the physics and thread independence, not the faithful bits.

use crate::fortran::intrinsics::fmax;
use crate::solver::calc_viscosity::{Grad, ViscArgs, Viscosity};
use crate::solver::calculations::{gradients_terms, vorticity_terms};
use crate::solver::common::Common;
use crate::solver::kernels::Kernel;
use crate::solver::parameters::KernelCorrection;
use crate::solver::particle_interaction::monaghan::{
    fluid_wall_ops, pressure_term, pressure_term_values,
};
use crate::solver::particle_interaction::monaghan_bc::BodyOps;
use crate::solver::particle_interaction::SphAcc;
use crate::solver::particle_interaction::{pair_start_terms, pair_start_values, PairStart, Side};
use crate::solver::real::Real;
use crate::solver::sweep::{support, Pair, Par};

use super::verlet::{filed_kinds, Later, Offset, Offsets, Verlet};

/// One neighbour m of particle k: the distance vector from m to k and r^2.
#[derive(Clone, Copy)]
pub(super) struct Nb<X> {
    m: u32,
    drx: X,
    drz: X,
    rr2: f32,
}

/// Each particle's neighbours in pair-list order (so the order is fixed by
/// the positions alone), cut into consecutive particle ranges of about
/// equal neighbour counts, one per worker thread: the thread that gathers a
/// range also fills its list, so the fill runs on threads without sharing
/// a buffer.
pub(super) struct Neighbours<X> {
    /// Particle k's entries are `seg[r][start[k] - start[lo_r]..]` up to
    /// `start[k + 1] - start[lo_r]`, for the range r = (lo_r, hi_r) holding k.
    start: Vec<u32>,
    ranges: Vec<(usize, usize)>,
    seg: Vec<Vec<Nb<X>>>,
}

impl<X: Real> Neighbours<X> {
    pub(super) fn new(pairs: &[Pair<X>], np: usize, par: &Par) -> Self {
        let n = np + 1;
        let mut start = vec![0u32; n + 1];
        for p in pairs {
            start[p.i as usize + 1] += 1;
            start[p.j as usize + 1] += 1;
        }
        for k in 0..n {
            start[k + 1] += start[k];
        }
        let ranges = super::balanced_ranges(&start, par.threads.max(1));
        let fill_range = |(lo, hi): (usize, usize)| {
            let base = start[lo] as usize;
            let len = start[hi] as usize - base;
            let mut fill: Vec<u32> = start[lo..hi].iter().map(|&s| s - base as u32).collect();
            let zero = Nb {
                m: 0,
                drx: X::w(0.0),
                drz: X::w(0.0),
                rr2: 0.0,
            };
            let mut seg = vec![zero; len];
            for p in pairs {
                let (i, j) = (p.i as usize, p.j as usize);
                if lo <= i && i < hi {
                    let f = &mut fill[i - lo];
                    seg[*f as usize] = Nb {
                        m: p.j,
                        drx: p.drx,
                        drz: p.drz,
                        rr2: p.rr2,
                    };
                    *f += 1;
                }
                if lo <= j && j < hi {
                    // Exact: x_j - x_i is -(x_i - x_j) in floating point.
                    let f = &mut fill[j - lo];
                    seg[*f as usize] = Nb {
                        m: p.i,
                        drx: -p.drx,
                        drz: -p.drz,
                        rr2: p.rr2,
                    };
                    *f += 1;
                }
            }
            seg
        };
        let seg = if ranges.len() <= 1 {
            vec![fill_range(ranges[0])]
        } else {
            par.map(ranges.len(), |r| fill_range(ranges[r]))
        };
        Neighbours { start, ranges, seg }
    }

    /// Particle k's neighbours; k must lie in range r.
    #[inline(always)]
    pub(super) fn of(&self, r: usize, k: usize) -> &[Nb<X>] {
        let base = self.start[self.ranges[r].0];
        &self.seg[r][(self.start[k] - base) as usize..(self.start[k + 1] - base) as usize]
    }
}

/// One particle's sums: the six every run needs, and the CSPH gradients and
/// vorticity terms the scalar walks add when the run reads them.
#[derive(Clone, Copy, Default)]
pub(super) struct Sums {
    pub(super) six: Six,
    pub(super) grad: [f32; 8],
    pub(super) curl: [f32; 2],
}

/// What a sweep sums besides the six sums every run needs: the CSPH
/// gradients (SPS viscosity) and the vorticity (frames that write it).
/// Run-time flags, not type parameters: the scalar walks run only where
/// the batched one cannot, and one compiled copy serves all four cases.
#[derive(Clone, Copy)]
pub(super) struct Reads {
    pub(super) grad: bool,
    pub(super) curl: bool,
    /// Repulsive-force walls (iBC = 1): a pair of a wall particle with a
    /// fluid one gives the fluid particle the wall force and the wall
    /// viscosity only (`Some(amc)`: the angular-momentum form of
    /// monaghanBC or not); None: the dynamic boundary's full terms.
    pub(super) walls: Option<bool>,
    /// Density diffusion of fluid-fluid pairs (see
    /// [`crate::solver::numerics::DensityDiffusion`]): δ h c0, 0.01 h², and for the
    /// hydrostatic form ρ0, ρ0 g / B and 1/γ.
    pub(super) delta: Option<Delta>,
}

#[derive(Clone, Copy)]
pub(super) struct Delta {
    dhc: f32,
    eta2: f32,
    /// The hydrostatic form: ρ0, ρ0 g / B and the coefficients of the
    /// series of (1 + x)^(1/γ) - 1 to x³ (see [`Delta::terms_of`]); zeros
    /// without it (the correction is then exactly 0, with no branch in the
    /// pair loop).
    hydro: (f32, f32, [f32; 3]),
}

impl Delta {
    pub(super) fn of<X: Real>(
        d: crate::solver::numerics::DensityDiffusion,
        c: &Common<X>,
    ) -> Option<Delta> {
        (d.delta > 0.0).then(|| Delta {
            dhc: d.delta * c.kern.h * c.phys.cs0,
            eta2: 0.01 * c.kern.h * c.kern.h,
            hydro: if d.hydrostatic {
                let g = c.phys.grx.hypot(c.phys.grz);
                let a = 1.0 / c.phys.gamma;
                let series = [a, 0.5 * a * (a - 1.0), a * (a - 1.0) * (a - 2.0) / 6.0];
                (c.phys.rho0, c.phys.rho0 * g / c.phys.B, series)
            } else {
                (0.0, 0.0, [0.0; 3])
            },
        })
    }

    /// The pair's additions to the continuity sums of i and j; `e` holds
    /// x_i - x_j and r², `fr` is ∇_i W.
    #[inline(always)]
    fn terms<X: Real>(
        &self,
        c: &Common<X>,
        i: usize,
        j: usize,
        e: &Near<X>,
        fr: (f32, f32),
    ) -> (f32, f32) {
        self.terms_of(
            e,
            [c.part.rhop[i], c.part.rhop[j]],
            [c.part.pm[i], c.part.pm[j]],
            fr,
        )
    }

    /// [`Delta::terms_of`] of a batch's pair: its distance vector and r²,
    /// the two sides' densities and masses, ∇_i W.
    #[inline(always)]
    pub(super) fn batch_terms<X: Real>(
        &self,
        (drx, drz, rr2): (X, X, f32),
        rho: [f32; 2],
        pm: [f32; 2],
        fr: (f32, f32),
    ) -> (f32, f32) {
        let e = Near {
            b: 0,
            j: 0,
            drx,
            drz,
            rr2,
        };
        self.terms_of(&e, rho, pm, fr)
    }

    /// [`Delta::terms`] from the densities and masses of i and j.
    #[inline(always)]
    pub(super) fn terms_of<X: Real>(
        &self,
        e: &Near<X>,
        [ri, rj]: [f32; 2],
        [pmi, pmj]: [f32; 2],
        fr: (f32, f32),
    ) -> (f32, f32) {
        let (drx, drz) = (e.drx.r4(), e.drz.r4());
        let mut d = rj - ri;
        // ρ^H_j - ρ^H_i: j is deeper (denser) by ρ0 ((1 + x)^(1/γ) - 1),
        // x = ρ0 g (z_i - z_j) / B. Within a kernel's reach x is small
        // (about 0.01 in the flume at dx = 0.02), and the power's series to
        // x³ leaves an error of order x⁴ (1e-6 kg/m³ there, under the
        // densities' f32 spacing), without a power per pair. Without the
        // hydrostatic form the coefficients are 0 and so is the correction
        // (d - 0 = d exactly).
        let (rho0, k, [a1, a2, a3]) = self.hydro;
        let x = k * drz;
        d -= rho0 * (x * (a1 + x * (a2 + x * a3)));
        // (x_j - x_i)·∇_i W ≥ 0
        let q = -(drx * fr.0 + drz * fr.1) / (e.rr2 + self.eta2);
        let t = self.dhc * 2.0 * d * q;
        (t * pmj / rj, -t * pmi / ri)
    }
}

/// Particle k's sums over its neighbours, and the largest visc_dt term.
#[inline(always)]
pub(super) fn gather<X: Real, K: Kernel, V: Viscosity>(
    c: &Common<X>,
    k: usize,
    nbs: &[Nb<X>],
    rd: Reads,
) -> (Sums, f32) {
    let mut s = Sums::default();
    let mut visc_dt = f32::NEG_INFINITY;
    let i = k;
    let nb = c.phys.nb as usize;
    for e in nbs {
        let j = e.m as usize;
        let (drx, drz, rr2) = (e.drx, e.drz, e.rr2);
        let st = pair_start_terms::<X, K>(c, KernelCorrection::None, i, j, drx, drz, rr2);
        let (dux, duz, Wab, g) = (st.dux, st.duz, st.Wab, st.g);
        let (frx, frz) = (g.frxi, g.frzi);
        let one_over_rhobar = st.one_over_rhobar;
        visc_dt = fmax(st.visc_dt, visc_dt);

        let p_v = pressure_term::<X, K>(c, i, j, Wab);
        let pmj = c.part.pm[j];
        s.six.ax -= pmj * p_v * frx;
        s.six.az -= pmj * p_v * frz;
        if rd.grad {
            let gt = gradients_terms(c, i, j, dux, duz, &g);
            for (a, t) in s.grad.iter_mut().zip(gt[0]) {
                *a -= t;
            }
        }
        let (visc, term2i, _) = V::terms(c, &st.visc, i, j, &g);
        V::add_i(&mut s.six.ax, &mut s.six.az, &visc);
        let term1i = 0.5 * p_v * (frx * dux + frz * duz);
        s.six.aTE += pmj * (term1i + term2i);
        s.six.ar += pmj * (dux * frx + duz * frz);
        let w = pmj * Wab * one_over_rhobar;
        s.six.ux -= dux * w;
        s.six.wx -= duz * w;
        if rd.curl && i > nb && j > nb {
            let cu = vorticity_terms(c, i, j, dux, duz, &g);
            s.curl[0] += cu[0];
            s.curl[1] += cu[1];
        }
    }
    (s, visc_dt)
}

/// Every particle's sums, on the worker threads by particle range, each
/// written into `acc` by the thread that gathers it (particles 1..=np);
/// the largest visc_dt term.
pub(super) fn sweep<X: Real, K: Kernel, V: Viscosity>(
    c: &Common<X>,
    nbs: &Neighbours<X>,
    par: &Par,
    rd: Reads,
    acc: &SphAcc,
) -> f32 {
    let run = |r: usize| {
        let (lo, hi) = nbs.ranges[r];
        let mut m = f32::NEG_INFINITY;
        for k in lo.max(1)..hi {
            let (s, vd) = gather::<X, K, V>(c, k, nbs.of(r, k), rd);
            m = fmax(vd, m);
            // SAFETY: the ranges are disjoint; this thread owns k.
            unsafe { put_sums(acc, k, &s, rd) };
        }
        m
    };
    let parts = if nbs.ranges.len() <= 1 {
        vec![run(0)]
    } else {
        par.map(nbs.ranges.len(), run)
    };
    largest(parts)
}

/// The largest of the workers' visc_dt terms, in range order (the maximum
/// does not depend on the order: see AcGlobal::finish).
pub(super) fn largest(parts: Vec<f32>) -> f32 {
    parts
        .into_iter()
        .fold(f32::NEG_INFINITY, |m, vd| fmax(vd, m))
}

/// A pair inside the support: the later place b, its particle j, the
/// distance vector from j to the earlier particle and r^2.
#[derive(Clone, Copy, Default)]
pub(super) struct Near<X> {
    pub(super) b: u32,
    pub(super) j: u32,
    pub(super) drx: X,
    pub(super) drz: X,
    pub(super) rr2: f32,
}

/// The pairs of particle i with the places `later` that lie inside the
/// support, written to `out` from `n` on; the new end. Written without a
/// branch on the test (about a third of the list fails it, unpredictably),
/// so that the pair evaluations after it do not stall on mispredictions.
#[inline(always)]
pub(super) fn inside<X: Real, D: Offset>(
    c: &Common<X>,
    order: &[u32],
    i: usize,
    a: usize,
    later: &[D],
    out: &mut [Near<X>],
    mut n: usize,
) -> usize {
    let (xi, zi) = (c.part.xp[i], c.part.zp[i]);
    for &d in later {
        let b = a + d.get();
        let j = order[b];
        let drx = xi - c.part.xp[j as usize];
        let drz = zi - c.part.zp[j as usize];
        let (rr2, within) = support(c, drx, drz);
        out[n] = Near {
            b: b as u32,
            j,
            drx,
            drz,
            rr2,
        };
        n += usize::from(within);
    }
    n
}

/// What one pair inside the support gives its two particles i and j, apart
/// from the CSPH gradients and the vorticity (which read the state by
/// index, so [`pair`] adds them itself): each a product the scalar code
/// adds to a sum, computed by the faithful formulas from the sides'
/// values ([`pair_start_values`], [`pressure_term_values`],
/// [`Viscosity::terms`]).
#[derive(Clone, Copy, Default)]
pub(super) struct Terms<VT> {
    /// pm(j) p_v (frx, frz), which i loses, and pm(i) p_v (frx, frz), which
    /// j gains.
    pub(super) pres: [f32; 4],
    pub(super) visc: VT,
    /// The thermal-energy terms of i and j.
    pub(super) te: [f32; 2],
    /// The continuity terms of i and j.
    pub(super) ar: [f32; 2],
    /// The XSPH terms: (dux, duz) pm(j) Wab / rhobar, which i loses, and
    /// (dux, duz) pm(i) Wab / rhobar, which j gains.
    pub(super) xsph: [f32; 4],
    /// The pair's visc_dt term.
    pub(super) vd: f32,
}

/// The [`Terms`] of the pair (i, j) with the sides' values `a`, `b` and
/// the distance vector from j to i; also the pair's start terms, for the
/// CSPH gradients. `i` and `j` only reach the viscosity (the SPS stresses
/// are read by index; the other viscosities ignore them).
#[inline(always)]
#[allow(clippy::too_many_arguments)]
pub(super) fn pair_terms<X: Real, K: Kernel, V: Viscosity>(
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

/// [`pair_terms`] with the viscosity's terms from `visc` (the batched
/// repulsive-force walk gives them from values it carries).
#[inline(always)]
pub(super) fn pair_terms_by<X: Real, K: Kernel, VT>(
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
pub(super) fn pair_terms_from<X: Real, K: Kernel, VT>(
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
pub(super) struct Six {
    pub(super) ax: f32,
    pub(super) az: f32,
    pub(super) ar: f32,
    pub(super) aTE: f32,
    pub(super) ux: f32,
    pub(super) wx: f32,
}

/// The pair's additions to the (ax, az) of i and of j: the pressure and
/// the viscous force added together first, so that each of a particle's
/// (ax, az) sums gets one addition per pair instead of the faithful body's
/// two (the chains of a particle's sums bound the walk's speed).
#[inline(always)]
pub(super) fn forces<V: Viscosity>(t: &Terms<V::T>) -> [f32; 4] {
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
pub(super) fn add(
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
pub(super) fn apply<V: Viscosity>(si: &mut Six, sj: &mut Six, t: &Terms<V::T>) {
    add(si, sj, forces::<V>(t), t.te, t.ar, t.xsph);
}

/// Both sides of pair `e` of particle i (inside the support): i's terms
/// added to `si`, j's to `sj`, the visc_dt term into `vd`. The terms are
/// those [`gather`] sums from either end (the distance vector from j's end
/// is the exact negation of this one), each computed once.
#[inline(always)]
pub(super) fn pair<X: Real, K: Kernel, V: Viscosity>(
    c: &Common<X>,
    i: usize,
    e: &Near<X>,
    si: &mut Sums,
    sj: &mut Sums,
    vd: &mut f32,
    rd: Reads,
) {
    let j = e.j as usize;
    let nb = c.phys.nb as usize;
    if let Some(amc) = rd.walls {
        if i <= nb || j <= nb {
            // The list holds no wall-wall pair. Oriented from the wall to
            // the fluid particle (negation is exact), as the faithful body
            // computes it when the fluid particle comes first.
            let (f, w, drx, drz, sf) = if i <= nb {
                (j, i, -e.drx, -e.drz, sj)
            } else {
                (i, j, e.drx, e.drz, si)
            };
            let st = pair_start_terms::<X, K>(c, KernelCorrection::None, f, w, drx, drz, e.rr2);
            *vd = fmax(st.visc_dt, *vd);
            let (ops, _, _) = fluid_wall_ops(
                c,
                &mut BodyOps::default(),
                false,
                amc,
                f,
                w,
                drx,
                drz,
                e.rr2,
                st.dux,
                st.duz,
                st.g.frxi,
                st.g.frzi,
            );
            ops.apply(&mut sf.six.ax, &mut sf.six.az);
            return;
        }
    }
    let (mut t, st) = pair_terms::<X, K, V>(
        c,
        &Side::of(c, i),
        &Side::of(c, j),
        e.drx,
        e.drz,
        e.rr2,
        i,
        j,
    );
    *vd = fmax(t.vd, *vd);
    // With the dynamic boundary the diffusion joins the pair's continuity
    // term before it is added (the batched walk adds it so); the
    // repulsive-force walk adds it on its own after the pair's terms.
    let delta = rd.delta.filter(|_| i > nb && j > nb);
    if let (Some(d), None) = (delta, rd.walls) {
        let (ai, aj) = d.terms(c, i, j, e, (st.g.frxi, st.g.frzi));
        t.ar[0] += ai;
        t.ar[1] += aj;
    }
    if rd.grad {
        let gt = gradients_terms(c, i, j, st.dux, st.duz, &st.g);
        for (a, t) in si.grad.iter_mut().zip(gt[0]) {
            *a -= t;
        }
        for (a, t) in sj.grad.iter_mut().zip(gt[1]) {
            *a -= t;
        }
    }
    apply::<V>(&mut si.six, &mut sj.six, &t);
    if let (Some(d), Some(_)) = (delta, rd.walls) {
        let (ai, aj) = d.terms(c, i, j, e, (st.g.frxi, st.g.frzi));
        si.six.ar += ai;
        sj.six.ar += aj;
    }
    if rd.curl && i > nb && j > nb {
        let cu = vorticity_terms(c, i, j, st.dux, st.duz, &st.g);
        si.curl[0] += cu[0];
        si.curl[1] += cu[1];
        sj.curl[0] += cu[2];
        sj.curl[1] += cu[3];
    }
}

/// Every listed particle's sums over the half list `v`, written into
/// `acc` from particle `first` on by the worker that owns its place; the
/// largest visc_dt term.
///
/// Worker r owns the places lo..hi of its range and walks the places
/// walk..hi in order: a pair whose two places it owns gives both sides
/// there, a pair with one end outside gives only the side it owns (the
/// other end's owner computes it again for its own side). So every
/// particle receives its terms in the order of a single walk over all
/// places, whatever the number of workers: first those of the pairs where
/// it is the later place (by the earlier place), then its own list.
pub(super) fn sweep_verlet<X: Real, K: Kernel, V: Viscosity>(
    c: &Common<X>,
    v: &Verlet<X>,
    par: &Par,
    rd: Reads,
    acc: &SphAcc,
    first: usize,
) -> f32 {
    match &v.nb {
        Offsets::Narrow(nb) => verlet_walk::<X, K, V, _>(c, v, v.later(nb), par, rd, acc, first),
        Offsets::Wide(nb) => verlet_walk::<X, K, V, _>(c, v, v.later(nb), par, rd, acc, first),
    }
}

/// [`sweep_verlet`] over the list's offsets of one kind.
pub(super) fn verlet_walk<X: Real, K: Kernel, V: Viscosity, D: Offset>(
    c: &Common<X>,
    v: &Verlet<X>,
    l: Later<D>,
    par: &Par,
    rd: Reads,
    acc: &SphAcc,
    first: usize,
) -> f32 {
    let run = |r: usize| {
        let (walk, lo, hi) = v.ranges[r];
        let mut own = vec![Sums::default(); hi - lo];
        let mut vd = f32::NEG_INFINITY;
        let mut spare = Sums::default();
        let mut near: Vec<Near<X>> = Vec::new();
        for a in walk..hi {
            let i = v.order[a] as usize;
            // The neighbours owned here (places below hi), then, for an
            // owned place, the rest.
            let later = l.walked(a, lo, hi);
            let last = later.partition_point(|&d| a + d.get() < hi);
            if near.len() < later.len() {
                near.resize(later.len(), Near::default());
            }
            let n1 = inside(c, &v.order, i, a, &later[..last], &mut near, 0);
            let n2 = if a >= lo {
                inside(c, &v.order, i, a, &later[last..], &mut near, n1)
            } else {
                n1
            };
            let mut s = if a < lo { Sums::default() } else { own[a - lo] };
            for e in &near[..n1] {
                let sj = &mut own[e.b as usize - lo];
                pair::<X, K, V>(c, i, e, &mut s, sj, &mut vd, rd);
            }
            for e in &near[n1..n2] {
                pair::<X, K, V>(c, i, e, &mut s, &mut spare, &mut vd, rd);
            }
            if a >= lo {
                own[a - lo] = s;
            }
        }
        for (k, s) in v.order[lo..hi].iter().zip(&own) {
            let k = *k as usize;
            if k >= first {
                // SAFETY: each place, and so each particle, has one owner.
                unsafe { put_sums(acc, k, s, rd) };
            }
        }
        vd
    };
    by_ranges(v, par, run)
}

/// `run(r)` for every worker range r of `v` (on the pool when there are
/// several), each writing the sums of the places it owns and giving its
/// largest visc_dt term; the largest term of all.
pub(super) fn by_ranges<X: Real>(
    v: &Verlet<X>,
    par: &Par,
    run: impl Fn(usize) -> f32 + Sync + Send,
) -> f32 {
    largest(if v.ranges.len() <= 1 {
        vec![run(0)]
    } else {
        par.map(v.ranges.len(), run)
    })
}

/// Writes particle k's six sums into the arrays ac_2D leaves them in.
///
/// # Safety
/// The caller owns index k of `acc`'s arrays.
#[inline(always)]
pub(super) unsafe fn put_six(acc: &SphAcc, k: usize, s: &Six) {
    *acc.ax.at(k) = s.ax;
    *acc.az.at(k) = s.az;
    *acc.ar.at(k) = s.ar;
    *acc.ux.at(k) = s.ux;
    *acc.wx.at(k) = s.wx;
    *acc.aTE.at(k) = s.aTE;
}

/// Writes particle k's sums: the six, and the CSPH gradients and the
/// vorticity terms where `rd` summed them.
///
/// # Safety
/// The caller owns index k of `acc`'s arrays.
#[inline(always)]
pub(super) unsafe fn put_sums(acc: &SphAcc, k: usize, s: &Sums, rd: Reads) {
    put_six(acc, k, &s.six);
    if rd.grad {
        let g = [
            &acc.dudx_CSPH,
            &acc.dudz_CSPH,
            &acc.dwdx_CSPH,
            &acc.dwdz_CSPH,
            &acc.drhodx_CSPH,
            &acc.drhodz_CSPH,
            &acc.dTEdx_CSPH,
            &acc.dTEdz_CSPH,
        ];
        for (a, v) in g.iter().zip(s.grad) {
            *a.at(k) = v;
        }
    }
    if rd.curl {
        *acc.curl3y_a.at(k) = s.curl[0];
        *acc.curl3y_b.at(k) = s.curl[1];
    }
}

/// Particle k's sums set to +0 (those [`put_sums`] writes).
pub(super) fn zero_sums<X: Real>(c: &mut Common<X>, k: usize, rd: Reads) {
    for a in [
        &mut c.part.ax,
        &mut c.part.az,
        &mut c.part.ar,
        &mut c.part.ux,
        &mut c.part.wx,
        &mut c.part.aTE,
    ] {
        a[k] = 0.0;
    }
    if rd.grad {
        for a in [
            &mut c.visc.dudx_CSPH,
            &mut c.visc.dudz_CSPH,
            &mut c.visc.dwdx_CSPH,
            &mut c.visc.dwdz_CSPH,
            &mut c.visc.drhodx_CSPH,
            &mut c.visc.drhodz_CSPH,
            &mut c.visc.dTEdx_CSPH,
            &mut c.visc.dTEdz_CSPH,
        ] {
            a[k] = 0.0;
        }
    }
    if rd.curl {
        c.visc.curl3y_a[k] = 0.0;
        c.visc.curl3y_b[k] = 0.0;
    }
}

/// The Verlet list for the current positions and filing (`kind`: see
/// [`super::State::kind`]; the cell lists' own when there is none): `list`
/// kept while it is still valid, rebuilt otherwise, its worker ranges
/// fitted to the thread count.
pub(super) fn current_list<'a, X: Real>(
    list: &'a mut Option<Verlet<X>>,
    kind: &Option<Vec<u8>>,
    c: &Common<X>,
    par: &Par,
) -> &'a Verlet<X> {
    let owned;
    let kind = match kind {
        Some(k) => k,
        None => {
            owned = filed_kinds(c);
            &owned
        }
    };
    if !matches!(list, Some(v) if v.valid(c, kind, par)) {
        // The old list goes first: the two never coexist.
        *list = None;
        *list = Some(Verlet::build(c, kind.clone(), par));
    }
    let v = list.as_mut().expect("built above");
    v.fit_threads(par);
    v
}
