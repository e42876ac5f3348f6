//! The fast particle interaction for the dynamic boundary (Dalrymple &
//! Knio 2001), without floating bodies or kernel correction: what golden
//! cases 1 and 2 (the dam breaks) run; and the same walk for the
//! repulsive-force walls (Monaghan 1994; golden cases 3 and 4, the AAU
//! flume) without floating bodies, kernel correction, Riemann solver or
//! periodic boundary (`ac_fast_repulsive`): there a fluid-fluid pair has
//! the same terms, and a pair of a wall particle with a fluid one gives the
//! fluid particle the faithful wall force and wall viscosity
//! ([`fluid_wall_ops`]) and the wall nothing.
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
//! Without CSPH gradients (SPS) or vorticity output, and with the artificial
//! or laminar viscosity, the same walk runs batched (`sweep_batched`): a
//! block of places' pairs inside the support is packed with both sides'
//! values ([`Side`]) into fixed arrays, their terms are computed in one loop
//! the compiler turns into vector code (eight lanes where the processor has
//! AVX2, chosen at run time; four otherwise), and they are then added place
//! by place in the scalar walk's order. Each lane performs the scalar
//! code's IEEE operations and no multiply-add is fused, so the result is
//! bit for bit that of the scalar walk (`SPHYSICS_FAST_SCALAR=1` selects the
//! scalar walk; `tests/fast_mode.rs` compares the two).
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
use crate::solver::particle_interaction::monaghan::{
    fluid_wall_ops, pressure_term, pressure_term_values,
};
use crate::solver::particle_interaction::monaghan_bc::BodyOps;
use crate::solver::particle_interaction::{ac_main_end, ac_main_spans, ac_main_start, SphAcc};
use crate::solver::particle_interaction::{pair_start_terms, pair_start_values, PairStart, Side};
use crate::solver::real::Real;
use crate::solver::sweep::{pair_list, support, Kinds, Pair, Par};
use crate::solver::Sph;

use super::verlet::{filed_kinds, Later, Offset, Offsets, Verlet};

/// Whether the gather kernel runs this case's `ac` (otherwise fast mode
/// runs the faithful pair routines on the faithful sweep).
pub fn supports(opt: &Options) -> bool {
    opt.bc == Boundary::Dalrymple
        && !opt.floating_bodies
        && opt.correction == KernelCorrection::None
        && opt.riemann == Riemann::None
        && !opt.conservative
}

/// Whether [`Sph::ac_fast_repulsive`] runs this case's `ac`: the
/// repulsive-force boundary without floating bodies, kernel correction,
/// Riemann solver or periodic boundary (with those fast mode runs the
/// faithful sweep).
pub fn supports_repulsive<X: Real>(opt: &Options, c: &Common<X>) -> bool {
    opt.bc == Boundary::Monaghan
        && !opt.floating_bodies
        && opt.correction == KernelCorrection::None
        && opt.riemann == Riemann::None
        && !opt.conservative
        && c.i_periodicOBs[0] != 1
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

/// One particle's sums: the six every run needs, and the CSPH gradients and
/// vorticity terms the scalar walks add when the run reads them.
#[derive(Clone, Copy, Default)]
struct Sums {
    six: Six,
    grad: [f32; 8],
    curl: [f32; 2],
}

/// What a sweep sums besides the six sums every run needs: the CSPH
/// gradients (SPS viscosity) and the vorticity (frames that write it).
/// Run-time flags, not type parameters: the scalar walks run only where
/// the batched one cannot, and one compiled copy serves all four cases.
#[derive(Clone, Copy)]
struct Reads {
    grad: bool,
    curl: bool,
    /// Repulsive-force walls (iBC = 1): a pair of a wall particle with a
    /// fluid one gives the fluid particle the wall force and the wall
    /// viscosity only (`Some(amc)`: the angular-momentum form of
    /// monaghanBC or not); None: the dynamic boundary's full terms.
    walls: Option<bool>,
}

/// Particle k's sums over its neighbours, and the largest visc_dt term.
#[inline(always)]
fn gather<X: Real, K: Kernel, V: Viscosity>(
    c: &Common<X>,
    k: usize,
    nbs: &[Nb<X>],
    rd: Reads,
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
fn sweep<X: Real, K: Kernel, V: Viscosity>(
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
fn largest(parts: Vec<f32>) -> f32 {
    parts
        .into_iter()
        .fold(f32::NEG_INFINITY, |m, vd| fmax(vd, m))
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
fn inside<X: Real, D: Offset>(
    c: &Common<X>,
    order: &[u32],
    i: usize,
    a: usize,
    later: &[D],
    out: &mut [Near<X>],
    mut n: usize,
) -> usize {
    let (xi, zi) = (c.xp[i], c.zp[i]);
    for &d in later {
        let b = a + d.get();
        let j = order[b];
        let drx = xi - c.xp[j as usize];
        let drz = zi - c.zp[j as usize];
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
struct Terms<VT> {
    /// pm(j) p_v (frx, frz), which i loses, and pm(i) p_v (frx, frz), which
    /// j gains.
    pres: [f32; 4],
    visc: VT,
    /// The thermal-energy terms of i and j.
    te: [f32; 2],
    /// The continuity terms of i and j.
    ar: [f32; 2],
    /// The XSPH terms: (dux, duz) pm(j) Wab / rhobar, which i loses, and
    /// (dux, duz) pm(i) Wab / rhobar, which j gains.
    xsph: [f32; 4],
    /// The pair's visc_dt term.
    vd: f32,
}

/// The [`Terms`] of the pair (i, j) with the sides' values `a`, `b` and
/// the distance vector from j to i; also the pair's start terms, for the
/// CSPH gradients. `i` and `j` only reach the viscosity (the SPS stresses
/// are read by index; the other viscosities ignore them).
#[inline(always)]
#[allow(clippy::too_many_arguments)]
fn pair_terms<X: Real, K: Kernel, V: Viscosity>(
    c: &Common<X>,
    a: &Side,
    b: &Side,
    drx: X,
    drz: X,
    rr2: f32,
    i: usize,
    j: usize,
) -> (Terms<V::T>, PairStart<X>) {
    let st = pair_start_values::<X, K>(c, a, b, drx, drz, rr2);
    let (dux, duz, Wab, g) = (st.dux, st.duz, st.Wab, st.g);
    let (frx, frz) = (g.frxi, g.frzi);
    let p_v = pressure_term_values::<X, K>(c, a, b, Wab);
    let (pmi, pmj) = (a.pm, b.pm);
    let (visc, term2i, term2j) = V::terms(c, &st.visc, i, j, &g);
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

/// The six sums every run needs, of one particle.
#[derive(Clone, Copy, Default)]
struct Six {
    ax: f32,
    az: f32,
    ar: f32,
    aTE: f32,
    ux: f32,
    wx: f32,
}

/// The pair's additions to the (ax, az) of i and of j: the pressure and
/// the viscous force added together first, so that each of a particle's
/// (ax, az) sums gets one addition per pair instead of the faithful body's
/// two (the chains of a particle's sums bound the walk's speed).
#[inline(always)]
fn forces<V: Viscosity>(t: &Terms<V::T>) -> [f32; 4] {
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
fn add(si: &mut Six, sj: &mut Six, f: [f32; 4], te: [f32; 2], ar: [f32; 2], xsph: [f32; 4]) {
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
fn apply<V: Viscosity>(si: &mut Six, sj: &mut Six, t: &Terms<V::T>) {
    add(si, sj, forces::<V>(t), t.te, t.ar, t.xsph);
}

/// Both sides of pair `e` of particle i (inside the support): i's terms
/// added to `si`, j's to `sj`, the visc_dt term into `vd`. The terms are
/// those [`gather`] sums from either end (the distance vector from j's end
/// is the exact negation of this one), each computed once.
#[inline(always)]
fn pair<X: Real, K: Kernel, V: Viscosity>(
    c: &Common<X>,
    i: usize,
    e: &Near<X>,
    si: &mut Sums,
    sj: &mut Sums,
    vd: &mut f32,
    rd: Reads,
) {
    let j = e.j as usize;
    let nb = c.nb as usize;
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
    let (t, st) = pair_terms::<X, K, V>(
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
fn sweep_verlet<X: Real, K: Kernel, V: Viscosity>(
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
fn verlet_walk<X: Real, K: Kernel, V: Viscosity, D: Offset>(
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
            let later = l.of(a);
            // The neighbours owned here: places below hi (and from lo on,
            // for an earlier place); then, for an owned place, the rest.
            let first = if a < lo {
                later.partition_point(|&d| a + d.get() < lo)
            } else {
                0
            };
            let last = later.partition_point(|&d| a + d.get() < hi);
            if near.len() < later.len() {
                near.resize(later.len(), Near::default());
            }
            let n1 = inside(c, &v.order, i, a, &later[first..last], &mut near, 0);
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

/// The positions and [`Side`]s of the particles of a [`Verlet`] list in
/// its place order, so the walk reads them in order.
#[derive(Default)]
pub struct Places<X> {
    xs: Vec<X>,
    zs: Vec<X>,
    sides: Vec<Side>,
}

/// Fills `p` for the list `v`: on the workers, a run of places each,
/// written where they belong (no copy joins the runs).
fn by_place<X: Real>(c: &Common<X>, v: &Verlet<X>, par: &Par, p: &mut Places<X>) {
    let n = v.order.len();
    p.xs.resize(n, X::w(0.0));
    p.zs.resize(n, X::w(0.0));
    p.sides.resize(n, Side::default());
    let gather = |lo: usize, xs: &mut [X], zs: &mut [X], sides: &mut [Side]| {
        let ks = &v.order[lo..lo + xs.len()];
        let (xp, zp) = (&*c.xp, &*c.zp);
        for (k, x) in ks.iter().zip(xs) {
            *x = xp[*k as usize];
        }
        for (k, z) in ks.iter().zip(zs) {
            *z = zp[*k as usize];
        }
        for (k, s) in ks.iter().zip(sides) {
            *s = Side::of(c, *k as usize);
        }
    };
    if par.threads <= 1 || n < 4096 {
        gather(0, &mut p.xs, &mut p.zs, &mut p.sides);
    } else {
        let t = par.threads;
        let mut parts = Vec::with_capacity(t);
        let (mut xs, mut zs, mut sides) = (&mut p.xs[..], &mut p.zs[..], &mut p.sides[..]);
        for r in 0..t {
            let m = n * (r + 1) / t - n * r / t;
            let (x, xr) = xs.split_at_mut(m);
            let (z, zr) = zs.split_at_mut(m);
            let (s, sr) = sides.split_at_mut(m);
            parts.push(std::sync::Mutex::new((n * r / t, x, z, s)));
            (xs, zs, sides) = (xr, zr, sr);
        }
        par.map(t, |r| {
            let mut g = parts[r].lock().expect("one worker per part");
            let (lo, x, z, s) = &mut *g;
            gather(*lo, x, z, s);
        });
    }
}

/// `run(r)` for every worker range r of `v` (on the pool when there are
/// several), each writing the sums of the places it owns and giving its
/// largest visc_dt term; the largest term of all.
fn by_ranges<X: Real>(v: &Verlet<X>, par: &Par, run: impl Fn(usize) -> f32 + Sync + Send) -> f32 {
    largest(if v.ranges.len() <= 1 {
        vec![run(0)]
    } else {
        par.map(v.ranges.len(), run)
    })
}

/// The viscosities whose pair terms read the state through the sides'
/// values only (not the SPS stresses by index), in the force form
/// `[f32; 4]`: those [`sweep_batched`] runs.
trait ByValue: Viscosity<T = [f32; 4]> {}
impl ByValue for crate::solver::calc_viscosity::Artificial {}
impl ByValue for crate::solver::calc_viscosity::Laminar {}

/// Pairs per batch of [`sweep_batched`]: its arrays stay in the level-1
/// cache.
const BATCH: usize = 128;

/// A batch of pairs, one fixed array per quantity in one block (so the
/// compiler sees that no two overlap, and the loop over them runs on
/// vector lanes): the inputs, then the [`Terms`].
struct Batch<X> {
    b: [u32; BATCH],
    drx: [X; BATCH],
    drz: [X; BATCH],
    rr2: [f32; BATCH],
    /// The two sides' values, field by field (see [`Side`]).
    si: [[f32; BATCH]; 7],
    sj: [[f32; BATCH]; 7],
    /// Each pair's [`forces`], then te, ar, xsph and vd as in [`Terms`].
    out: [[f32; BATCH]; 13],
}

impl<X: Real> Batch<X> {
    fn new() -> Box<Batch<X>> {
        Box::new(Batch {
            b: [0; BATCH],
            drx: [X::w(0.0); BATCH],
            drz: [X::w(0.0); BATCH],
            rr2: [0.0; BATCH],
            si: [[0.0; BATCH]; 7],
            sj: [[0.0; BATCH]; 7],
            out: [[0.0; BATCH]; 13],
        })
    }
}

#[inline(always)]
fn side_at(v: &[[f32; BATCH]; 7], k: usize) -> Side {
    Side {
        up: v[0][k],
        wp: v[1][k],
        rhop: v[2][k],
        cs: v[3][k],
        pr: v[4][k],
        p: v[5][k],
        pm: v[6][k],
    }
}

/// [`put_side`] on the lanes `r`.
#[inline(always)]
fn fill_side(v: &mut [[f32; BATCH]; 7], r: std::ops::Range<usize>, s: &Side) {
    v[0][r.clone()].fill(s.up);
    v[1][r.clone()].fill(s.wp);
    v[2][r.clone()].fill(s.rhop);
    v[3][r.clone()].fill(s.cs);
    v[4][r.clone()].fill(s.pr);
    v[5][r.clone()].fill(s.p);
    v[6][r].fill(s.pm);
}

#[inline(always)]
fn put_side(v: &mut [[f32; BATCH]; 7], k: usize, s: &Side) {
    v[0][k] = s.up;
    v[1][k] = s.wp;
    v[2][k] = s.rhop;
    v[3][k] = s.cs;
    v[4][k] = s.pr;
    v[5][k] = s.p;
    v[6][k] = s.pm;
}

/// The [`Terms`] of the batch's first `n` pairs: the same calls as the
/// scalar [`pair`], over the batch's arrays, in a loop without branches or
/// indexed reads that the compiler turns into vector code.
#[inline(always)]
fn batch_terms<X: Real, K: Kernel, V: ByValue>(c: &Common<X>, bt: &mut Batch<X>, n: usize) {
    let n = n.min(BATCH);
    for k in 0..n {
        let (t, _) = pair_terms::<X, K, V>(
            c,
            &side_at(&bt.si, k),
            &side_at(&bt.sj, k),
            bt.drx[k],
            bt.drz[k],
            bt.rr2[k],
            0,
            0,
        );
        let f = forces::<V>(&t);
        let o = &mut bt.out;
        o[0][k] = f[0];
        o[1][k] = f[1];
        o[2][k] = f[2];
        o[3][k] = f[3];
        o[4][k] = t.te[0];
        o[5][k] = t.te[1];
        o[6][k] = t.ar[0];
        o[7][k] = t.ar[1];
        o[8][k] = t.xsph[0];
        o[9][k] = t.xsph[1];
        o[10][k] = t.xsph[2];
        o[11][k] = t.xsph[3];
        o[12][k] = t.vd;
    }
}

/// [`batch_terms`] compiled for AVX2 (eight lanes): every lane does the
/// scalar code's IEEE operations (no fused multiply-add), so the terms are
/// bit for bit those of the plain build.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn batch_terms_avx2<X: Real, K: Kernel, V: ByValue>(c: &Common<X>, bt: &mut Batch<X>, n: usize) {
    batch_terms::<X, K, V>(c, bt, n)
}

/// [`batch_terms`], on AVX2 where the processor has it.
#[inline(always)]
fn batch_terms_best<X: Real, K: Kernel, V: ByValue>(
    c: &Common<X>,
    bt: &mut Batch<X>,
    n: usize,
    avx2: bool,
) {
    #[cfg(target_arch = "x86_64")]
    if avx2 {
        // SAFETY: avx2 is set only where the processor has AVX2.
        unsafe { batch_terms_avx2::<X, K, V>(c, bt, n) };
        return;
    }
    let _ = avx2;
    batch_terms::<X, K, V>(c, bt, n)
}

/// [`sweep_verlet`] for the runs without CSPH gradients or vorticity and a
/// [`ByValue`] viscosity, with the same result bit for bit: the same pairs
/// and terms, added in the same order. The places are taken in blocks: the
/// block's pairs inside the support are packed into a [`Batch`] with both
/// sides' values, their terms computed in one vectorised loop, then added
/// place by place in the scalar walk's order. The sums of the places a
/// worker owns are kept one array per quantity.
fn sweep_batched<X: Real, K: Kernel, V: ByValue>(
    c: &Common<X>,
    v: &Verlet<X>,
    par: &Par,
    acc: &SphAcc,
    places: &mut Places<X>,
) -> f32 {
    match &v.nb {
        Offsets::Narrow(nb) => batched_walk::<X, K, V, _>(c, v, v.later(nb), par, acc, places),
        Offsets::Wide(nb) => batched_walk::<X, K, V, _>(c, v, v.later(nb), par, acc, places),
    }
}

/// [`sweep_batched`] over the list's offsets of one kind.
fn batched_walk<X: Real, K: Kernel, V: ByValue, D: Offset>(
    c: &Common<X>,
    v: &Verlet<X>,
    l: Later<D>,
    par: &Par,
    acc: &SphAcc,
    places: &mut Places<X>,
) -> f32 {
    #[cfg(target_arch = "x86_64")]
    let avx2 = std::arch::is_x86_feature_detected!("avx2");
    #[cfg(not(target_arch = "x86_64"))]
    let avx2 = false;
    // The positions and sides by place, so the walk reads them in order
    // (gathered on the workers, a run of places each).
    by_place(c, v, par, places);
    let Places { xs, zs, sides } = std::mem::take(places);
    let run = |r: usize| {
        let (walk, lo, hi) = v.ranges[r];
        let m = hi - lo;
        let mut own = vec![Six::default(); m];
        let mut vd = f32::NEG_INFINITY;
        let mut bt = Batch::<X>::new();
        // The pieces of places in the batch: (place, first pair, end of its
        // pairs, whether the place's last pair is in it). A place whose
        // candidates do not fit goes on in the next batch.
        let mut pieces: Vec<(usize, usize, usize, bool)> = Vec::new();
        // The sums of the place being added, across batches.
        let mut si = Six::default();
        let mut open = false;
        let mut a = walk;
        let mut from = 0usize; // the next candidate of place a
        while a < hi {
            pieces.clear();
            let mut n = 0usize;
            while a < hi && n < BATCH {
                let later = l.of(a);
                // An earlier place gives only the pairs with owned places.
                let cand = if a < lo {
                    let first = later.partition_point(|&d| a + d.get() < lo);
                    let last = later.partition_point(|&d| a + d.get() < hi);
                    &later[first..last]
                } else {
                    later
                };
                let take = (cand.len() - from).min(BATCH - n);
                let n0 = n;
                let (xi, zi) = (xs[a], zs[a]);
                for &d in &cand[from..from + take] {
                    let b = a + d.get();
                    let drx = xi - xs[b];
                    let drz = zi - zs[b];
                    let (rr2, within) = support(c, drx, drz);
                    bt.b[n] = b as u32;
                    bt.drx[n] = drx;
                    bt.drz[n] = drz;
                    bt.rr2[n] = rr2;
                    n += usize::from(within);
                }
                // i's values are the same on every lane of the piece: filled
                // field by field (vector stores), j's copied pair by pair.
                fill_side(&mut bt.si, n0..n, &sides[a]);
                for k in n0..n {
                    put_side(&mut bt.sj, k, &sides[bt.b[k] as usize]);
                }
                from += take;
                let done = from == cand.len();
                pieces.push((a, n0, n, done));
                if done {
                    a += 1;
                    from = 0;
                }
            }
            batch_terms_best::<X, K, V>(c, &mut bt, n, avx2);
            let o = &bt.out;
            for &(a, k0, k1, done) in &pieces {
                // A place starts from its sums so far; a piece after one of
                // the same place that is not its last goes on with `si`.
                if !open {
                    si = if a >= lo { own[a - lo] } else { Six::default() };
                }
                open = !done;
                for k in k0..k1 {
                    let f = [o[0][k], o[1][k], o[2][k], o[3][k]];
                    let te = [o[4][k], o[5][k]];
                    let ar = [o[6][k], o[7][k]];
                    let xsph = [o[8][k], o[9][k], o[10][k], o[11][k]];
                    vd = fmax(o[12][k], vd);
                    let b = bt.b[k] as usize;
                    if b < hi {
                        add(&mut si, &mut own[b - lo], f, te, ar, xsph);
                    } else {
                        add(&mut si, &mut Six::default(), f, te, ar, xsph);
                    }
                }
                if done && a >= lo {
                    own[a - lo] = si;
                }
            }
        }
        for (k, s) in v.order[lo..hi].iter().zip(&own) {
            // SAFETY: each place, and so each particle, has one owner.
            unsafe { put_six(acc, *k as usize, s) };
        }
        vd
    };
    let vd = by_ranges(v, par, run);
    *places = Places { xs, zs, sides };
    vd
}

/// Writes particle k's six sums into the arrays ac_2D leaves them in.
///
/// # Safety
/// The caller owns index k of `acc`'s arrays.
#[inline(always)]
unsafe fn put_six(acc: &SphAcc, k: usize, s: &Six) {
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
unsafe fn put_sums(acc: &SphAcc, k: usize, s: &Sums, rd: Reads) {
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
fn zero_sums<X: Real>(c: &mut Common<X>, k: usize, rd: Reads) {
    for a in [
        &mut c.ax, &mut c.az, &mut c.ar, &mut c.ux, &mut c.wx, &mut c.aTE,
    ] {
        a[k] = 0.0;
    }
    if rd.grad {
        for a in [
            &mut c.dudx_CSPH,
            &mut c.dudz_CSPH,
            &mut c.dwdx_CSPH,
            &mut c.dwdz_CSPH,
            &mut c.drhodx_CSPH,
            &mut c.drhodz_CSPH,
            &mut c.dTEdx_CSPH,
            &mut c.dTEdz_CSPH,
        ] {
            a[k] = 0.0;
        }
    }
    if rd.curl {
        c.curl3y_a[k] = 0.0;
        c.curl3y_b[k] = 0.0;
    }
}

/// The Verlet list for the current positions and filing (`kind`: see
/// [`Sph::fast_kind`]; the cell lists' own when there is none): `list`
/// kept while it is still valid, rebuilt otherwise, its worker ranges
/// fitted to the thread count.
fn current_list<'a, X: Real>(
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

impl<X: Real> Sph<X> {
    /// Fast-mode `ac` for the cases [`supports`] accepts: the faithful
    /// `ac_main`'s inputs and outputs, the sums by gather.
    pub fn ac_fast_dalrymple(&mut self) -> Result<()> {
        let np = self.c.np.max(0) as usize;
        {
            let c = &mut self.c;
            // getdata sets nstart = 1 for the dynamic boundary, so ac_main's
            // two ranges are every particle. Over slices (see `put!` below).
            // ac_main's other set-up, 1/rhop and the zeroed Shepard sums
            // (sum_wab, rhop_sum), is left out: only the Riemann
            // interactions, kernel correction and the Shepard filter (which
            // zeroes its sums itself) read them, none of which runs with
            // this routine.
            let pr = &mut *c.pr;
            let (p, rhop) = (&*c.p, &*c.rhop);
            crate::par_slices!(&self.par, 1..np + 1, mut [pr], [p, rhop], {
                for i in 0..pr.len() {
                    pr[i] = p[i] / (rhop[i] * rhop[i]);
                }
            });
        }
        let grad = self.opt.viscosity == ViscosityKind::LaminarSps;
        let curl = self.c.ipoute == 1 && self.c.i_vort == 1;
        let rd = Reads {
            grad,
            curl,
            walls: None,
        };
        // getdata sets nstart = 1 for the dynamic boundary: ac_main's
        // ranges are every particle, 1..=np.
        debug_assert!(self.c.nstart <= 1);
        let r = 1..np + 1;
        if grad {
            // The gradients' previous values, before the sweep overwrites
            // them (it reads none of the arrays it writes).
            let c = &mut self.c;
            macro_rules! keep {
                ($($now:ident => $old:ident),+) => {
                    $( (*c.$old)[r.clone()].copy_from_slice(&(*c.$now)[r.clone()]); )+
                };
            }
            keep!(dudx_CSPH => dudx_CSPHo, dudz_CSPH => dudz_CSPHo,
                  dwdx_CSPH => dwdx_CSPHo, dwdz_CSPH => dwdz_CSPHo);
        }
        // The sums are written straight into their arrays by the workers,
        // taken out of Common meanwhile.
        let acc = SphAcc::take(&mut self.c);
        let visc_dt = if self.c.i_periodicOBs[0] == 1 {
            // Through the periodic boundary the faithful sweep corrects
            // the distance by cell column: the gather over the faithful
            // pair list keeps that.
            let pairs = pair_list(&self.c, Kinds::default(), &self.par);
            let nbs = Neighbours::new(&pairs.flat(), np, &self.par);
            drop(pairs);
            crate::with_kernel!(self.opt.kernel, K => crate::with_viscosity!(self.opt.viscosity, V => {
                sweep::<X, K, V>(&self.c, &nbs, &self.par, rd, &acc)
            }))
        } else {
            let v = current_list(&mut self.fast_list, &self.fast_kind, &self.c, &self.par);
            use crate::solver::calc_viscosity::{Artificial, Laminar};
            use crate::solver::parameters::ViscosityKind as VK;
            let batched = !grad && !curl && !self.par.fast_scalar;
            match self.opt.viscosity {
                VK::Artificial if batched => crate::with_kernel_static!(self.opt.kernel, K => {
                    sweep_batched::<X, K, Artificial>(&self.c, v, &self.par, &acc, &mut self.fast_places)
                }),
                VK::Laminar if batched => crate::with_kernel_static!(self.opt.kernel, K => {
                    sweep_batched::<X, K, Laminar>(&self.c, v, &self.par, &acc, &mut self.fast_places)
                }),
                _ => crate::with_kernel!(self.opt.kernel, K => crate::with_viscosity!(
                    self.opt.viscosity,
                    V => sweep_verlet::<X, K, V>(&self.c, v, &self.par, rd, &acc, 1)
                )),
            }
        };
        acc.restore(&mut self.c);
        let c = &mut self.c;
        if c.i_periodicOBs[0] != 1 {
            // The particles in no cell list have no pair in the Verlet
            // list: zero sums (the gather wrote every particle's).
            let v = self.fast_list.as_ref().expect("built by current_list");
            for k in v.absent() {
                zero_sums(c, k, rd);
            }
        }
        c.visc_dt = fmax(visc_dt, c.visc_dt);
        ac_main_end(c);
        Ok(())
    }

    /// Fast-mode `ac` for the repulsive-force walls ([`supports_repulsive`]):
    /// ac_2D's set-up and ending, and between them the scalar walk over the
    /// Verlet list instead of the faithful sweep. Fluid-fluid pairs have
    /// the dynamic boundary's terms (the repulsive-force routines' fluid
    /// body is the same), a fluid-wall pair gives the fluid particle the
    /// wall force and the wall viscosity ([`fluid_wall_ops`]); the walls
    /// receive nothing, as in the faithful routine.
    pub fn ac_fast_repulsive(&mut self) -> Result<()> {
        ac_main_start(&mut self.c);
        let grad = self.opt.viscosity == ViscosityKind::LaminarSps;
        let curl = self.c.ipoute == 1 && self.c.i_vort == 1;
        let rd = Reads {
            grad,
            curl,
            walls: Some(self.opt.monaghan_ang_mom),
        };
        let v = current_list(&mut self.fast_list, &self.fast_kind, &self.c, &self.par);
        // The walls receive no term, and ac_main_start zeroed every sum
        // (the sums start from +0 too): only the particles from the start
        // of ac_2D's second span on are written, those in no cell list
        // keep their zeros.
        let [_, all] = ac_main_spans(&self.c);
        let acc = SphAcc::take(&mut self.c);
        let visc_dt = crate::with_kernel!(self.opt.kernel, K => crate::with_viscosity!(
            self.opt.viscosity,
            V => sweep_verlet::<X, K, V>(&self.c, v, &self.par, rd, &acc, all.start)
        ));
        acc.restore(&mut self.c);
        let c = &mut self.c;
        c.visc_dt = fmax(visc_dt, c.visc_dt);
        ac_main_end(c);
        Ok(())
    }
}
