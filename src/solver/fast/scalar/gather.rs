//! The walk with a periodic boundary: each particle gathers its own sums
//! over a neighbour list built from the faithful pair list, so every pair
//! is evaluated from both ends.

use crate::fortran::intrinsics::fmax;
use crate::solver::calc_viscosity::Viscosity;
use crate::solver::calculations::{velocity_gradients_terms, vorticity_terms};
use crate::solver::common::Common;
use crate::solver::kernels::Kernel;
use crate::solver::parameters::KernelCorrection;
use crate::solver::particle_interaction::monaghan::pressure_term;
use crate::solver::particle_interaction::{pair_start_terms, SphAcc};
use crate::solver::real::Real;
use crate::solver::sweep::{Pair, Par};

use super::{largest, put_sums, Reads, Sums};

/// One neighbour m of particle k: the distance vector from m to k and r^2.
#[derive(Clone, Copy)]
pub(in crate::solver::fast) struct Nb<X> {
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
pub(in crate::solver::fast) struct Neighbours<X> {
    /// Particle k's entries are `seg[r][start[k] - start[lo_r]..]` up to
    /// `start[k + 1] - start[lo_r]`, for the range r = (lo_r, hi_r) holding k.
    start: Vec<u32>,
    ranges: Vec<(usize, usize)>,
    seg: Vec<Vec<Nb<X>>>,
}

impl<X: Real> Neighbours<X> {
    pub(in crate::solver::fast) fn new(pairs: &[Pair<X>], np: usize, par: &Par) -> Self {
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
    pub(in crate::solver::fast) fn of(&self, r: usize, k: usize) -> &[Nb<X>] {
        let base = self.start[self.ranges[r].0];
        &self.seg[r][(self.start[k] - base) as usize..(self.start[k + 1] - base) as usize]
    }
}

/// Particle k's sums over its neighbours, and the largest visc_dt term.
#[inline(always)]
pub(in crate::solver::fast) fn gather<X: Real, K: Kernel, V: Viscosity>(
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
            let gt = velocity_gradients_terms(c, i, j, dux, duz, &g);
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
pub(in crate::solver::fast) fn sweep<X: Real, K: Kernel, V: Viscosity>(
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
