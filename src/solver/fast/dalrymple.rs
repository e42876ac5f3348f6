//! The fast particle interaction for the dynamic boundary (Dalrymple &
//! Knio 2001), without floating bodies or kernel correction: what the
//! golden dam-break cases and the AAU flume run.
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
#![allow(non_snake_case)]

use crate::error::Result;
use crate::fortran::intrinsics::fmax;
use crate::solver::calc_viscosity::Viscosity;
use crate::solver::calculations::{gradients_terms, vorticity_terms};
use crate::solver::common::Common;
use crate::solver::kernels::Kernel;
use crate::solver::parameters::{Boundary, KernelCorrection, Options, Riemann, ViscosityKind};
use crate::solver::particle_interaction::monaghan::pressure_term;
use crate::solver::particle_interaction::pair_start_terms;
use crate::solver::real::Real;
use crate::solver::sweep::{pair_list, support, Kinds, Pair, Par};
use crate::solver::Sph;

use super::verlet::{filed_kinds, Verlet};

/// Whether the gather kernel runs this case's `ac` (otherwise fast mode
/// runs the faithful pair bodies through [`super::parallel`]).
pub fn supports(opt: &Options) -> bool {
    opt.bc == Boundary::Dalrymple
        && !opt.floating_bodies
        && opt.correction == KernelCorrection::None
        && opt.riemann == Riemann::None
        && !opt.conservative
}

/// One neighbour m of particle k: the distance vector from m to k and r^2.
#[derive(Clone, Copy)]
struct Nb<X> {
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
struct Neighbours<X> {
    /// Particle k's entries are `seg[r][start[k] - start[lo_r]..]` up to
    /// `start[k + 1] - start[lo_r]`, for the range r = (lo_r, hi_r) holding k.
    start: Vec<u32>,
    ranges: Vec<(usize, usize)>,
    seg: Vec<Vec<Nb<X>>>,
}

impl<X: Real> Neighbours<X> {
    fn new(pairs: &[Pair<X>], np: usize, par: &Par) -> Self {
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
    fn of(&self, r: usize, k: usize) -> &[Nb<X>] {
        let base = self.start[self.ranges[r].0];
        &self.seg[r][(self.start[k] - base) as usize..(self.start[k + 1] - base) as usize]
    }
}

/// One particle's sums.
#[derive(Clone, Copy, Default)]
struct Sums {
    ax: f32,
    az: f32,
    ar: f32,
    aTE: f32,
    ux: f32,
    wx: f32,
    grad: [f32; 8],
    curl: [f32; 2],
}

/// Particle k's sums over its neighbours, and the largest visc_dt term.
#[inline(always)]
fn gather<X: Real, K: Kernel, V: Viscosity, const GRAD: bool, const CURL: bool>(
    c: &Common<X>,
    k: usize,
    nbs: &[Nb<X>],
) -> (Sums, f32) {
    let mut s = Sums::default();
    let mut visc_dt = f32::NEG_INFINITY;
    let i = k;
    let nb = c.nb as usize;
    for e in nbs {
        let j = e.m as usize;
        let (drx, drz, rr2) = (e.drx, e.drz, e.rr2);
        let st = pair_start_terms::<X, K>(c, KernelCorrection::None, i, j, drx, drz, rr2);
        let (dux, duz, Wab, g) = (st.dux, st.duz, st.Wab, st.g);
        let (frx, frz) = (g.frxi, g.frzi);
        let one_over_rhobar = st.one_over_rhobar;
        visc_dt = fmax(st.visc_dt, visc_dt);

        let p_v = pressure_term::<X, K>(c, i, j, Wab);
        let pmj = c.pm[j];
        s.ax -= pmj * p_v * frx;
        s.az -= pmj * p_v * frz;
        if GRAD {
            let gt = gradients_terms(c, i, j, dux, duz, &g);
            for (a, t) in s.grad.iter_mut().zip(gt[0]) {
                *a -= t;
            }
        }
        let (visc, term2i, _) = V::terms(c, &st.visc, i, j, &g);
        V::add_i(&mut s.ax, &mut s.az, &visc);
        let term1i = 0.5 * p_v * (frx * dux + frz * duz);
        s.aTE += pmj * (term1i + term2i);
        s.ar += pmj * (dux * frx + duz * frz);
        let w = pmj * Wab * one_over_rhobar;
        s.ux -= dux * w;
        s.wx -= duz * w;
        if CURL && i > nb && j > nb {
            let cu = vorticity_terms(c, i, j, dux, duz, &g);
            s.curl[0] += cu[0];
            s.curl[1] += cu[1];
        }
    }
    (s, visc_dt)
}

/// Every particle's sums, on the worker threads by particle range.
fn sweep<X: Real, K: Kernel, V: Viscosity, const GRAD: bool, const CURL: bool>(
    c: &Common<X>,
    nbs: &Neighbours<X>,
    par: &Par,
) -> (Vec<Sums>, f32) {
    let run = |r: usize| {
        let (lo, hi) = nbs.ranges[r];
        let mut v = Vec::with_capacity(hi - lo);
        let mut m = f32::NEG_INFINITY;
        for k in lo..hi {
            let (s, vd) = gather::<X, K, V, GRAD, CURL>(c, k, nbs.of(r, k));
            m = fmax(vd, m);
            v.push(s);
        }
        (v, m)
    };
    let parts = if nbs.ranges.len() <= 1 {
        vec![run(0)]
    } else {
        par.map(nbs.ranges.len(), run)
    };
    let mut all = Vec::with_capacity(nbs.start.len() - 1);
    let mut m = f32::NEG_INFINITY;
    // The maximum does not depend on the order (see AcGlobal::finish).
    for (v, vd) in parts {
        all.extend(v);
        m = fmax(vd, m);
    }
    (all, m)
}

/// A pair inside the support: the later place b, its particle j, the
/// distance vector from j to the earlier particle and r^2.
#[derive(Clone, Copy, Default)]
struct Near<X> {
    b: u32,
    j: u32,
    drx: X,
    drz: X,
    rr2: f32,
}

/// The pairs of particle i with the places `later` that lie inside the
/// support, written to `out` from `n` on; the new end. Written without a
/// branch on the test (about a third of the list fails it, unpredictably),
/// so that the pair evaluations after it do not stall on mispredictions.
#[inline(always)]
fn inside<X: Real>(
    c: &Common<X>,
    order: &[u32],
    i: usize,
    later: &[u32],
    out: &mut [Near<X>],
    mut n: usize,
) -> usize {
    let (xi, zi) = (c.xp[i], c.zp[i]);
    for &b in later {
        let j = order[b as usize];
        let drx = xi - c.xp[j as usize];
        let drz = zi - c.zp[j as usize];
        let (rr2, within) = support(c, drx, drz);
        out[n] = Near {
            b,
            j,
            drx,
            drz,
            rr2,
        };
        n += usize::from(within);
    }
    n
}

/// Both sides of pair `e` of particle i (inside the support): i's terms
/// added to `si`, j's to `sj`, the visc_dt term into `vd`. The terms are
/// those [`gather`] sums from either end (the distance vector from j's end
/// is the exact negation of this one), each computed once.
#[inline(always)]
fn pair<X: Real, K: Kernel, V: Viscosity, const GRAD: bool, const CURL: bool>(
    c: &Common<X>,
    i: usize,
    e: &Near<X>,
    si: &mut Sums,
    sj: &mut Sums,
    vd: &mut f32,
) {
    let (j, drx, drz, rr2) = (e.j as usize, e.drx, e.drz, e.rr2);
    let st = pair_start_terms::<X, K>(c, KernelCorrection::None, i, j, drx, drz, rr2);
    let (dux, duz, Wab, g) = (st.dux, st.duz, st.Wab, st.g);
    let (frx, frz) = (g.frxi, g.frzi);
    *vd = fmax(st.visc_dt, *vd);

    let p_v = pressure_term::<X, K>(c, i, j, Wab);
    let (pmi, pmj) = (c.pm[i], c.pm[j]);
    si.ax -= pmj * p_v * frx;
    si.az -= pmj * p_v * frz;
    sj.ax += pmi * p_v * frx;
    sj.az += pmi * p_v * frz;
    if GRAD {
        let gt = gradients_terms(c, i, j, dux, duz, &g);
        for (a, t) in si.grad.iter_mut().zip(gt[0]) {
            *a -= t;
        }
        for (a, t) in sj.grad.iter_mut().zip(gt[1]) {
            *a -= t;
        }
    }
    let (visc, term2i, term2j) = V::terms(c, &st.visc, i, j, &g);
    V::add_i(&mut si.ax, &mut si.az, &visc);
    V::add_j(&mut sj.ax, &mut sj.az, &visc);
    let term1 = 0.5 * p_v * (frx * dux + frz * duz);
    si.aTE += pmj * (term1 + term2i);
    sj.aTE += pmi * (term1 + term2j);
    let dot2 = dux * frx + duz * frz;
    si.ar += pmj * dot2;
    sj.ar += pmi * dot2;
    let wi = pmj * Wab * st.one_over_rhobar;
    let wj = pmi * Wab * st.one_over_rhobar;
    si.ux -= dux * wi;
    si.wx -= duz * wi;
    sj.ux += dux * wj;
    sj.wx += duz * wj;
    let nb = c.nb as usize;
    if CURL && i > nb && j > nb {
        let cu = vorticity_terms(c, i, j, dux, duz, &g);
        si.curl[0] += cu[0];
        si.curl[1] += cu[1];
        sj.curl[0] += cu[2];
        sj.curl[1] += cu[3];
    }
}

/// Every particle's sums over the half list `v` (indexed by particle), and
/// the largest visc_dt term.
///
/// Worker r owns the places lo..hi of its range and walks the places
/// walk..hi in order: a pair whose two places it owns gives both sides
/// there, a pair with one end outside gives only the side it owns (the
/// other end's owner computes it again for its own side). So every
/// particle receives its terms in the order of a single walk over all
/// places, whatever the number of workers: first those of the pairs where
/// it is the later place (by the earlier place), then its own list.
fn sweep_verlet<X: Real, K: Kernel, V: Viscosity, const GRAD: bool, const CURL: bool>(
    c: &Common<X>,
    v: &Verlet,
    par: &Par,
) -> (Vec<Sums>, f32) {
    let run = |r: usize| {
        let (walk, lo, hi) = v.ranges[r];
        let mut own = vec![Sums::default(); hi - lo];
        let mut vd = f32::NEG_INFINITY;
        let mut spare = Sums::default();
        let mut near: Vec<Near<X>> = Vec::new();
        for a in walk..hi {
            let i = v.order[a] as usize;
            let later = v.later(a);
            // The neighbours owned here: places below hi (and from lo on,
            // for an earlier place); then, for an owned place, the rest.
            let first = if a < lo {
                later.partition_point(|&b| (b as usize) < lo)
            } else {
                0
            };
            let last = later.partition_point(|&b| (b as usize) < hi);
            if near.len() < later.len() {
                near.resize(later.len(), Near::default());
            }
            let n1 = inside(c, &v.order, i, &later[first..last], &mut near, 0);
            let n2 = if a >= lo {
                inside(c, &v.order, i, &later[last..], &mut near, n1)
            } else {
                n1
            };
            let mut s = if a < lo { Sums::default() } else { own[a - lo] };
            for e in &near[..n1] {
                let sj = &mut own[e.b as usize - lo];
                pair::<X, K, V, GRAD, CURL>(c, i, e, &mut s, sj, &mut vd);
            }
            for e in &near[n1..n2] {
                pair::<X, K, V, GRAD, CURL>(c, i, e, &mut s, &mut spare, &mut vd);
            }
            if a >= lo {
                own[a - lo] = s;
            }
        }
        (own, vd)
    };
    let parts = if v.ranges.len() <= 1 {
        vec![run(0)]
    } else {
        par.map(v.ranges.len(), run)
    };
    let np = c.np.max(0) as usize;
    let mut all = vec![Sums::default(); np + 1];
    let mut m = f32::NEG_INFINITY;
    // The maximum does not depend on the order (see AcGlobal::finish).
    for ((_, lo, _), (own, vd)) in v.ranges.iter().zip(parts) {
        for (a, s) in own.into_iter().enumerate() {
            all[v.order[lo + a] as usize] = s;
        }
        m = fmax(vd, m);
    }
    (all, m)
}

impl<X: Real> Sph<X> {
    /// Fast-mode `ac` for the cases [`supports`] accepts: the faithful
    /// `ac_main`'s inputs and outputs, the sums by gather.
    pub fn ac_fast_dalrymple(&mut self) -> Result<()> {
        let np = self.c.np.max(0) as usize;
        {
            let c = &mut self.c;
            // getdata sets nstart = 1 for the dynamic boundary, so ac_main's
            // two ranges are every particle.
            for i in 1..=np {
                c.pr[i] = c.p[i] / (c.rhop[i] * c.rhop[i]);
                c.one_over_rhop[i] = 1.0 / c.rhop[i];
            }
        }
        let grad = self.opt.viscosity == ViscosityKind::LaminarSps;
        let curl = self.c.ipoute == 1 && self.c.i_vort == 1;
        let (sums, visc_dt) = if self.c.i_periodicOBs[0] == 1 {
            // Through the periodic boundary the faithful sweep corrects
            // the distance by cell column: the gather over the faithful
            // pair list keeps that.
            let pairs = pair_list(&self.c, Kinds::default(), &self.par);
            let nbs = Neighbours::new(&pairs.flat(), np, &self.par);
            drop(pairs);
            crate::with_kernel!(self.opt.kernel, K => crate::with_viscosity!(self.opt.viscosity, V => {
                match (grad, curl) {
                    (false, false) => sweep::<X, K, V, false, false>(&self.c, &nbs, &self.par),
                    (true, false) => sweep::<X, K, V, true, false>(&self.c, &nbs, &self.par),
                    (false, true) => sweep::<X, K, V, false, true>(&self.c, &nbs, &self.par),
                    (true, true) => sweep::<X, K, V, true, true>(&self.c, &nbs, &self.par),
                }
            }))
        } else {
            let kind = filed_kinds(&self.c);
            let keep = matches!(&self.fast_list, Some(v) if v.valid(&self.c, &kind));
            if !keep {
                self.fast_list = Some(Verlet::build(&self.c, kind, &self.par));
            }
            let v = self.fast_list.as_mut().expect("built above");
            v.fit_threads(&self.par);
            let v = &*v;
            crate::with_kernel!(self.opt.kernel, K => crate::with_viscosity!(self.opt.viscosity, V => {
                match (grad, curl) {
                    (false, false) => sweep_verlet::<X, K, V, false, false>(&self.c, v, &self.par),
                    (true, false) => sweep_verlet::<X, K, V, true, false>(&self.c, v, &self.par),
                    (false, true) => sweep_verlet::<X, K, V, false, true>(&self.c, v, &self.par),
                    (true, true) => sweep_verlet::<X, K, V, true, true>(&self.c, v, &self.par),
                }
            }))
        };
        let c = &mut self.c;
        c.visc_dt = fmax(visc_dt, c.visc_dt);
        let nstart = c.nstart.max(1) as usize;
        for (i, s) in sums.iter().enumerate().take(np + 1).skip(1) {
            c.ax[i] = s.ax;
            c.az[i] = s.az;
            c.ar[i] = s.ar;
            c.ux[i] = s.ux;
            c.wx[i] = s.wx;
            c.aTE[i] = s.aTE;
            if i >= nstart {
                c.sum_wab[i] = 0.0;
                c.rhop_sum[i] = 0.0;
                if grad {
                    c.dudx_CSPHo[i] = c.dudx_CSPH[i];
                    c.dudz_CSPHo[i] = c.dudz_CSPH[i];
                    c.dwdx_CSPHo[i] = c.dwdx_CSPH[i];
                    c.dwdz_CSPHo[i] = c.dwdz_CSPH[i];
                    c.dudx_CSPH[i] = s.grad[0];
                    c.dudz_CSPH[i] = s.grad[1];
                    c.dwdx_CSPH[i] = s.grad[2];
                    c.dwdz_CSPH[i] = s.grad[3];
                    c.drhodx_CSPH[i] = s.grad[4];
                    c.drhodz_CSPH[i] = s.grad[5];
                    c.dTEdx_CSPH[i] = s.grad[6];
                    c.dTEdz_CSPH[i] = s.grad[7];
                }
                if curl {
                    c.curl3y_a[i] = s.curl[0];
                    c.curl3y_b[i] = s.curl[1];
                }
                c.udot[i] = c.ax[i];
                c.wdot[i] = c.az[i];
                c.rdot[i] = c.ar[i];
                c.xcor[i] = c.eps * c.ux[i];
                c.zcor[i] = c.eps * c.wx[i];
                c.TEdot[i] = c.aTE[i];
            }
        }
        Ok(())
    }
}
