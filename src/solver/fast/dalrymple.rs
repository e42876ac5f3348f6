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

/// The six sums every run needs, of one particle (in this memory order:
/// the AVX2 walk adds them as lanes).
#[derive(Clone, Copy, Default)]
#[repr(C)]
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
    /// (x, z) side by side: the AVX2 packing loads a place's two in one.
    xz: Vec<[X; 2]>,
    sides: Vec<Row>,
}

/// Fills `p` for the list `v`: on the workers, a run of places each,
/// written where they belong (no copy joins the runs).
fn by_place<X: Real>(c: &Common<X>, v: &Verlet<X>, par: &Par, p: &mut Places<X>) {
    let n = v.order.len();
    p.xz.resize(n, [X::w(0.0); 2]);
    p.sides.resize(n, Row::default());
    let gather = |lo: usize, xz: &mut [[X; 2]], sides: &mut [Row]| {
        let ks = &v.order[lo..lo + xz.len()];
        let (xp, zp) = (&*c.xp, &*c.zp);
        for (k, p) in ks.iter().zip(xz) {
            *p = [xp[*k as usize], zp[*k as usize]];
        }
        for (k, s) in ks.iter().zip(sides) {
            *s = Row::of(c, *k as usize);
        }
    };
    if par.threads <= 1 || n < 4096 {
        gather(0, &mut p.xz, &mut p.sides);
    } else {
        let t = par.threads;
        let mut parts = Vec::with_capacity(t);
        let (mut xz, mut sides) = (&mut p.xz[..], &mut p.sides[..]);
        for r in 0..t {
            let m = n * (r + 1) / t - n * r / t;
            let (x, xr) = xz.split_at_mut(m);
            let (s, sr) = sides.split_at_mut(m);
            parts.push(std::sync::Mutex::new((n * r / t, x, s)));
            (xz, sides) = (xr, sr);
        }
        par.map(t, |r| {
            let mut g = parts[r].lock().expect("one worker per part");
            let (lo, x, s) = &mut *g;
            gather(*lo, x, s);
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
/// cache. A multiple of eight (the AVX2 lanes).
const BATCH: usize = 128;

/// A particle's [`Side`] as one row of eight lanes, field by field in
/// [`Side`]'s order (the eighth lane unused), aligned so that a row is one
/// vector load.
#[derive(Clone, Copy, Default)]
#[repr(C, align(32))]
struct Row([f32; 8]);

impl Row {
    #[inline(always)]
    fn of<X: Real>(c: &Common<X>, k: usize) -> Row {
        let s = Side::of(c, k);
        Row([s.up, s.wp, s.rhop, s.cs, s.pr, s.p, s.pm, 0.0])
    }
}

/// A batch of pairs, one fixed array per quantity in one block (so the
/// compiler sees that no two overlap, and the loop over them runs on
/// vector lanes): the inputs, then the terms.
#[repr(C)]
struct Batch<X> {
    /// The pairs' j places, distance vectors and squared distances: eight
    /// lanes more than a batch, the AVX2 packing storing eight at a time.
    b: [u32; BATCH + 8],
    drx: [X; BATCH + 8],
    drz: [X; BATCH + 8],
    rr2: [f32; BATCH + 8],
    /// The two sides' values, field by field (see [`Side`]); i's with
    /// eight lanes more, the AVX2 walk filling eight at a time.
    si: [[f32; BATCH + 8]; 7],
    sj: [[f32; BATCH]; 7],
    /// Each pair's terms as they are added ([`OUT_I`], [`OUT_J`]).
    out: [[f32; BATCH]; 13],
    /// `out` pair by pair (the AVX2 walk): i's seven, j's six.
    ri: [Row; BATCH],
    rj: [Row; BATCH],
}

/// The fields of [`Batch::out`] from 0: i's additions to its [`Six`]
/// (ax, az, ar, aTE, ux, wx, in [`Six`]'s memory order; ux and wx as the
/// negated XSPH terms, x - y being x + (-y) in IEEE arithmetic) and the
/// pair's visc_dt term, then from `OUT_I` j's additions to its [`Six`].
const OUT_I: usize = 7;
/// The number of j's fields in [`Batch::out`] after [`OUT_I`].
const OUT_J: usize = 6;

impl<X: Real> Batch<X> {
    fn new() -> Box<Batch<X>> {
        Box::new(Batch {
            b: [0; BATCH + 8],
            drx: [X::w(0.0); BATCH + 8],
            drz: [X::w(0.0); BATCH + 8],
            rr2: [0.0; BATCH + 8],
            si: [[0.0; BATCH + 8]; 7],
            sj: [[0.0; BATCH]; 7],
            out: [[0.0; BATCH]; 13],
            ri: [Row::default(); BATCH],
            rj: [Row::default(); BATCH],
        })
    }
}

#[inline(always)]
fn side_at<const L: usize>(v: &[[f32; L]; 7], k: usize) -> Side {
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

/// Row `s` on the lanes `r` of the fields `v`.
#[inline(always)]
fn fill_side(v: &mut [[f32; BATCH + 8]; 7], r: std::ops::Range<usize>, s: &Row) {
    for (f, x) in v.iter_mut().zip(s.0) {
        f[r.clone()].fill(x);
    }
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
        o[2][k] = t.ar[0];
        o[3][k] = t.te[0];
        o[4][k] = -t.xsph[0];
        o[5][k] = -t.xsph[1];
        o[6][k] = t.vd;
        o[OUT_I][k] = f[2];
        o[OUT_I + 1][k] = f[3];
        o[OUT_I + 2][k] = t.ar[1];
        o[OUT_I + 3][k] = t.te[1];
        o[OUT_I + 4][k] = t.xsph[2];
        o[OUT_I + 5][k] = t.xsph[3];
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
    let avx2 = !par.fast_portable && std::arch::is_x86_feature_detected!("avx2");
    // The positions and sides by place, so the walk reads them in order
    // (gathered on the workers, a run of places each).
    by_place(c, v, par, places);
    let Places { xz, sides } = std::mem::take(places);
    let w = Walk {
        c,
        v,
        l,
        xz: &xz,
        rows: &sides,
        acc,
    };
    let run = |r: usize| {
        #[cfg(target_arch = "x86_64")]
        if avx2 {
            // SAFETY: the processor has AVX2.
            return unsafe { batched_range_avx2::<X, K, V, D>(&w, r) };
        }
        batched_range::<X, K, V, D, false>(&w, r)
    };
    let vd = by_ranges(v, par, run);
    *places = Places { xz, sides };
    vd
}

/// What every worker range of [`batched_walk`] reads.
struct Walk<'a, X: Real, D> {
    c: &'a Common<X>,
    v: &'a Verlet<X>,
    l: Later<'a, D>,
    xz: &'a [[X; 2]],
    rows: &'a [Row],
    acc: &'a SphAcc,
}

/// [`batched_range`] compiled for AVX2, with its AVX2 steps.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn batched_range_avx2<X: Real, K: Kernel, V: ByValue, D: Offset>(w: &Walk<X, D>, r: usize) -> f32 {
    batched_range::<X, K, V, D, true>(w, r)
}

/// The place being added across the batches of a range, and the largest
/// visc_dt term so far.
#[derive(Clone, Copy)]
struct Open {
    si: Six,
    open: bool,
    vd: f32,
}

/// Worker range r of [`batched_walk`]: its pairs in batches, the sums of
/// the places it owns written into `acc`; its largest visc_dt term. With
/// `AVX2` (only where the processor has it) j's values come into the batch
/// and the terms go out of it eight pairs at a time through 8 x 8
/// transposes instead of value by value; the values and the additions are
/// the same.
#[inline(always)]
fn batched_range<X: Real, K: Kernel, V: ByValue, D: Offset, const AVX2: bool>(
    w: &Walk<X, D>,
    r: usize,
) -> f32 {
    let (c, v, l, xz, rows) = (w.c, w.v, w.l, w.xz, w.rows);
    let (walk, lo, hi) = v.ranges[r];
    let m = hi - lo;
    // One more than the places owned: where the pairs with a later range's
    // places put j's terms (dropped).
    let mut own = vec![Six::default(); m + 1];
    let mut bt = Batch::<X>::new();
    // The pieces of places in the batch: (place, first pair, end of its
    // pairs, whether the place's last pair is in it). A place whose
    // candidates do not fit goes on in the next batch.
    let mut pieces: Vec<(usize, usize, usize, bool)> = Vec::new();
    let mut st = Open {
        si: Six::default(),
        open: false,
        vd: f32::NEG_INFINITY,
    };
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
            let cs = &cand[from..from + take];
            #[cfg(target_arch = "x86_64")]
            let packed = if AVX2 {
                // SAFETY: AVX2 is set only where the processor has it.
                as_f32s(xz, &mut bt)
                    .and_then(|(xz, b)| unsafe { lanes::pack(b, xz, a, cs, c.fourh2, n) })
            } else {
                None
            };
            #[cfg(not(target_arch = "x86_64"))]
            let packed = None;
            if let Some(m) = packed {
                n = m;
            } else {
                n = pack(c, xz, a, cs, &mut bt, n);
            }
            // i's values are the same on every lane of the piece: filled
            // field by field (vector stores; with AVX2 eight lanes at a
            // time, the lanes after the piece filled again by the next).
            #[cfg(target_arch = "x86_64")]
            if AVX2 {
                // SAFETY: AVX2 is set only where the processor has it.
                unsafe { lanes::fill_side(&mut bt.si, n0..n, &rows[a]) };
            } else {
                fill_side(&mut bt.si, n0..n, &rows[a]);
            }
            #[cfg(not(target_arch = "x86_64"))]
            fill_side(&mut bt.si, n0..n, &rows[a]);
            from += take;
            let done = from == cand.len();
            pieces.push((a, n0, n, done));
            if done {
                a += 1;
                from = 0;
            }
        }
        #[cfg(target_arch = "x86_64")]
        if AVX2 {
            // SAFETY (all three): AVX2 is set only where the processor has
            // it.
            unsafe {
                lanes::rows_in(&mut bt, rows, n);
                batch_terms_avx2::<X, K, V>(c, &mut bt, n);
                lanes::rows_out(&mut bt, n);
                lanes::add_pieces(&bt, &pieces, &mut own, lo, hi, &mut st);
            }
            continue;
        }
        for k in 0..n {
            let s = &rows[bt.b[k] as usize].0;
            for (f, x) in bt.sj.iter_mut().zip(s) {
                f[k] = *x;
            }
        }
        batch_terms::<X, K, V>(c, &mut bt, n);
        add_pieces(&bt, &pieces, &mut own, lo, hi, &mut st);
    }
    for (k, s) in v.order[lo..hi].iter().zip(&own) {
        // SAFETY: each place, and so each particle, has one owner.
        unsafe { put_six(w.acc, *k as usize, s) };
    }
    st.vd
}

/// Place a's candidates `cs` inside the support packed into the batch from
/// pair n on (their places, distance vectors from j to i and squared
/// distances); the new number of pairs.
#[inline(always)]
fn pack<X: Real, D: Offset>(
    c: &Common<X>,
    xz: &[[X; 2]],
    a: usize,
    cs: &[D],
    bt: &mut Batch<X>,
    mut n: usize,
) -> usize {
    let [xi, zi] = xz[a];
    for &d in cs {
        let b = a + d.get();
        let drx = xi - xz[b][0];
        let drz = zi - xz[b][1];
        let (rr2, within) = support(c, drx, drz);
        bt.b[n] = b as u32;
        bt.drx[n] = drx;
        bt.drz[n] = drz;
        bt.rr2[n] = rr2;
        n += usize::from(within);
    }
    n
}

/// The positions and the batch as f32, where X is f32 (for
/// [`lanes::pack`]).
#[cfg(target_arch = "x86_64")]
#[inline(always)]
fn as_f32s<'a, X: Real>(
    xz: &'a [[X; 2]],
    bt: &'a mut Batch<X>,
) -> Option<(&'a [[f32; 2]], &'a mut Batch<f32>)> {
    if std::any::TypeId::of::<X>() != std::any::TypeId::of::<f32>() {
        return None;
    }
    // SAFETY: X is f32, so these are the same types.
    unsafe {
        Some((
            std::slice::from_raw_parts(xz.as_ptr().cast::<[f32; 2]>(), xz.len()),
            &mut *(bt as *mut Batch<X>).cast::<Batch<f32>>(),
        ))
    }
}

/// Adds the batch's pairs place by place in order: a place starts from its
/// sums so far (j's terms of the earlier places' pairs; nothing for a place
/// of an earlier range) unless it goes on from the previous batch (`st`),
/// and its sums are stored after its last pair. `own[m]` takes the j terms
/// of the places after the range.
#[inline(always)]
fn add_pieces<X>(
    bt: &Batch<X>,
    pieces: &[(usize, usize, usize, bool)],
    own: &mut [Six],
    lo: usize,
    hi: usize,
    st: &mut Open,
) {
    let o = &bt.out;
    let m = hi - lo;
    for &(a, k0, k1, done) in pieces {
        if !st.open {
            st.si = if a >= lo { own[a - lo] } else { Six::default() };
        }
        st.open = !done;
        for k in k0..k1 {
            let si = &mut st.si;
            si.ax += o[0][k];
            si.az += o[1][k];
            si.ar += o[2][k];
            si.aTE += o[3][k];
            si.ux += o[4][k];
            si.wx += o[5][k];
            st.vd = fmax(o[6][k], st.vd);
            let b = bt.b[k] as usize;
            let sj = &mut own[if b < hi { b - lo } else { m }];
            sj.ax += o[OUT_I][k];
            sj.az += o[OUT_I + 1][k];
            sj.ar += o[OUT_I + 2][k];
            sj.aTE += o[OUT_I + 3][k];
            sj.ux += o[OUT_I + 4][k];
            sj.wx += o[OUT_I + 5][k];
        }
        if done && a >= lo {
            own[a - lo] = st.si;
        }
    }
}

/// The AVX2 steps of [`batched_range`]: the same values and the same IEEE
/// additions, eight lanes at a time.
#[cfg(target_arch = "x86_64")]
mod lanes {
    use super::{Batch, Offset, Open, Row, Six, BATCH, OUT_I, OUT_J};
    use std::arch::x86_64::*;

    /// Rows to columns (and back): lane f of `r[i]` becomes lane i of the
    /// result's f.
    #[inline]
    #[target_feature(enable = "avx2")]
    fn transpose(r: [__m256; 8]) -> [__m256; 8] {
        let t0 = _mm256_unpacklo_ps(r[0], r[1]);
        let t1 = _mm256_unpackhi_ps(r[0], r[1]);
        let t2 = _mm256_unpacklo_ps(r[2], r[3]);
        let t3 = _mm256_unpackhi_ps(r[2], r[3]);
        let t4 = _mm256_unpacklo_ps(r[4], r[5]);
        let t5 = _mm256_unpackhi_ps(r[4], r[5]);
        let t6 = _mm256_unpacklo_ps(r[6], r[7]);
        let t7 = _mm256_unpackhi_ps(r[6], r[7]);
        let u0 = _mm256_shuffle_ps::<0x44>(t0, t2);
        let u1 = _mm256_shuffle_ps::<0xEE>(t0, t2);
        let u2 = _mm256_shuffle_ps::<0x44>(t1, t3);
        let u3 = _mm256_shuffle_ps::<0xEE>(t1, t3);
        let u4 = _mm256_shuffle_ps::<0x44>(t4, t6);
        let u5 = _mm256_shuffle_ps::<0xEE>(t4, t6);
        let u6 = _mm256_shuffle_ps::<0x44>(t5, t7);
        let u7 = _mm256_shuffle_ps::<0xEE>(t5, t7);
        [
            _mm256_permute2f128_ps::<0x20>(u0, u4),
            _mm256_permute2f128_ps::<0x20>(u1, u5),
            _mm256_permute2f128_ps::<0x20>(u2, u6),
            _mm256_permute2f128_ps::<0x20>(u3, u7),
            _mm256_permute2f128_ps::<0x31>(u0, u4),
            _mm256_permute2f128_ps::<0x31>(u1, u5),
            _mm256_permute2f128_ps::<0x31>(u2, u6),
            _mm256_permute2f128_ps::<0x31>(u3, u7),
        ]
    }

    /// For each eight-bit mask, the lane numbers of its set bits in order,
    /// one byte each from the lowest: the permutation that moves a
    /// vector's chosen lanes to its front.
    const FRONT: [u64; 256] = {
        let mut t = [0u64; 256];
        let mut m = 0;
        while m < 256 {
            let (mut v, mut k, mut i) = (0u64, 0, 0);
            while i < 8 {
                if m & (1 << i) != 0 {
                    v |= (i as u64) << (8 * k);
                    k += 1;
                }
                i += 1;
            }
            t[m] = v;
            m += 1;
        }
        t
    };

    /// For each eight-bit mask, its number of set bits (a table: AVX2
    /// does not bring the popcnt instruction).
    const COUNT: [u8; 256] = {
        let mut t = [0u8; 256];
        let mut m = 0;
        while m < 256 {
            t[m] = (m as u32).count_ones() as u8;
            m += 1;
        }
        t
    };

    /// [`super::fill_side`] eight lanes at a time from lane r.start, up to
    /// seven lanes past r.end (the arrays have eight to spare).
    #[inline]
    #[target_feature(enable = "avx2")]
    pub(super) fn fill_side(v: &mut [[f32; BATCH + 8]; 7], r: std::ops::Range<usize>, s: &Row) {
        for (f, x) in v.iter_mut().zip(s.0) {
            let x = _mm256_set1_ps(x);
            for k in r.clone().step_by(8) {
                let d: &mut [f32; 8] = (&mut f[k..k + 8]).try_into().expect("eight lanes");
                // SAFETY: d is eight f32.
                unsafe { _mm256_storeu_ps(d.as_mut_ptr(), x) };
            }
        }
    }

    /// [`super::pack`] for f32 positions, eight candidates at a time: the
    /// same differences, squares, sum and support test per lane, the
    /// candidates inside the support moved to the front in order and
    /// stored eight lanes at once (the lanes after them are overwritten
    /// later or never read). The (x, z) of a candidate are one 8-byte
    /// load (on AMD's processors cheaper than a gather). None, and nothing
    /// packed, unless every candidate's place is in the array (the offsets
    /// ascend: the last is checked) and the batch has room.
    #[inline]
    #[target_feature(enable = "avx2")]
    pub(super) fn pack<D: Offset>(
        bt: &mut Batch<f32>,
        xz: &[[f32; 2]],
        a: usize,
        cs: &[D],
        fourh2: f32,
        mut n: usize,
    ) -> Option<usize> {
        if a >= xz.len()
            || cs.last().is_some_and(|d| a + d.get() >= xz.len())
            || n + cs.len() > BATCH
        {
            return None;
        }
        let (xi, zi) = (_mm256_set1_ps(xz[a][0]), _mm256_set1_ps(xz[a][1]));
        let (lim, tiny) = (_mm256_set1_ps(fourh2), _mm256_set1_ps(1.0e-18));
        let va = _mm256_set1_epi32(a as i32);
        // Place a's (x, z) as one f64's bytes: the candidates' are at the
        // offsets from it.
        let base = xz[a..].as_ptr().cast::<f64>();
        let (full, rest) = cs.split_at(cs.len() / 8 * 8);
        // The last group's padding lanes are offset 0 (place a itself).
        let tail = (!rest.is_empty()).then(|| {
            let o: [u32; 8] = std::array::from_fn(|i| rest.get(i).map_or(0, |d| d.get() as u32));
            (o, rest.len())
        });
        for (o, live) in full
            .chunks_exact(8)
            .map(|g| (std::array::from_fn(|i| g[i].get() as u32), 8usize))
            .chain(tail)
        {
            let o: [u32; 8] = o;
            // SAFETY: o is eight u32; a and every a + o[i] are places of
            // xz (checked above; the padding lanes are 0).
            let (vo, p, q) = unsafe {
                let at = |i: usize| base.add(o[i] as usize);
                let lo = |i: usize, j: usize| _mm_loadh_pd(_mm_load_sd(at(i)), at(j));
                (
                    _mm256_loadu_si256(o.as_ptr().cast::<__m256i>()),
                    _mm256_castpd_ps(_mm256_set_m128d(lo(4, 5), lo(0, 1))),
                    _mm256_castpd_ps(_mm256_set_m128d(lo(6, 7), lo(2, 3))),
                )
            };
            // p holds candidates 0, 1 | 4, 5 and q 2, 3 | 6, 7 as (x, z):
            // the even lanes of the two in turn are x 0..8, the odd z.
            let drx = _mm256_sub_ps(xi, _mm256_shuffle_ps::<0x88>(p, q));
            let drz = _mm256_sub_ps(zi, _mm256_shuffle_ps::<0xDD>(p, q));
            let rr2 = _mm256_add_ps(_mm256_mul_ps(drx, drx), _mm256_mul_ps(drz, drz));
            let within = _mm256_and_ps(
                _mm256_cmp_ps::<_CMP_LT_OQ>(rr2, lim),
                _mm256_cmp_ps::<_CMP_GT_OQ>(rr2, tiny),
            );
            let mask = (_mm256_movemask_ps(within) as u32) & ((1u32 << live) - 1);
            let perm = _mm256_cvtepu8_epi32(_mm_cvtsi64_si128(FRONT[mask as usize] as i64));
            let put = |d: &mut [f32; BATCH + 8], v: __m256| {
                let s: &mut [f32; 8] = (&mut d[n..n + 8]).try_into().expect("eight lanes");
                // SAFETY: s is eight f32.
                unsafe { _mm256_storeu_ps(s.as_mut_ptr(), _mm256_permutevar8x32_ps(v, perm)) };
            };
            put(&mut bt.drx, drx);
            put(&mut bt.drz, drz);
            put(&mut bt.rr2, rr2);
            let s: &mut [u32; 8] = (&mut bt.b[n..n + 8]).try_into().expect("eight lanes");
            let vb = _mm256_add_epi32(va, vo);
            // SAFETY: s is eight u32.
            unsafe {
                _mm256_storeu_si256(
                    s.as_mut_ptr().cast::<__m256i>(),
                    _mm256_permutevar8x32_epi32(vb, perm),
                )
            };
            n += COUNT[mask as usize] as usize;
        }
        Some(n)
    }

    /// The lanes 0..n rounded up to eight (at most BATCH).
    #[inline(always)]
    fn groups(n: usize) -> impl Iterator<Item = usize> {
        (0..n.div_ceil(8)).map(|g| g * 8)
    }

    /// j's values of the first `n` pairs into `bt.sj`, from the rows of
    /// the places `bt.b`; the lanes after n up to a multiple of eight get
    /// the first pair's (their terms are not added).
    #[inline]
    #[target_feature(enable = "avx2")]
    pub(super) fn rows_in<X>(bt: &mut Batch<X>, rows: &[Row], n: usize) {
        if n == 0 {
            return;
        }
        let b0 = bt.b[0];
        for k in n..n.div_ceil(8) * 8 {
            bt.b[k] = b0;
        }
        for k0 in groups(n) {
            let r: [__m256; 8] = std::array::from_fn(|i| {
                let row = &rows[bt.b[k0 + i] as usize];
                // SAFETY: a Row is eight f32, aligned to 32 bytes.
                unsafe { _mm256_load_ps(row.0.as_ptr()) }
            });
            let f = transpose(r);
            for (s, x) in bt.sj.iter_mut().zip(f) {
                let d: &mut [f32; 8] = (&mut s[k0..k0 + 8]).try_into().expect("eight lanes");
                // SAFETY: d is eight f32.
                unsafe { _mm256_storeu_ps(d.as_mut_ptr(), x) };
            }
        }
    }

    /// `bt.out`'s first `n` pairs (rounded up to eight) as rows: `ri` i's
    /// seven fields, `rj` j's six.
    #[inline]
    #[target_feature(enable = "avx2")]
    pub(super) fn rows_out<X>(bt: &mut Batch<X>, n: usize) {
        for k0 in groups(n) {
            let col = |f: usize| -> __m256 {
                let s: &[f32; 8] = (&bt.out[f][k0..k0 + 8]).try_into().expect("eight lanes");
                // SAFETY: s is eight f32.
                unsafe { _mm256_loadu_ps(s.as_ptr()) }
            };
            let zero = _mm256_setzero_ps();
            let i = transpose(std::array::from_fn(
                |f| if f < OUT_I { col(f) } else { zero },
            ));
            let j = transpose(std::array::from_fn(|f| {
                if f < OUT_J {
                    col(OUT_I + f)
                } else {
                    zero
                }
            }));
            for (e, (x, y)) in i.into_iter().zip(j).enumerate() {
                // SAFETY: Rows are eight f32, aligned to 32 bytes.
                unsafe {
                    _mm256_store_ps(bt.ri[k0 + e].0.as_mut_ptr(), x);
                    _mm256_store_ps(bt.rj[k0 + e].0.as_mut_ptr(), y);
                }
            }
        }
    }

    /// A [`Six`] (six f32 in a row) as lanes 0..6, the others zero (a
    /// macro, not a function: a vector returned from a function stayed on
    /// the stack, and the sums' chain went through memory).
    macro_rules! load_six {
        ($s:expr) => {{
            let p = ($s as *const Six).cast::<f32>();
            // SAFETY: Six is six f32 (repr C): 0..4 then 4..6.
            unsafe {
                let lo = _mm_loadu_ps(p);
                let hi = _mm_castpd_ps(_mm_load_sd(p.add(4).cast::<f64>()));
                _mm256_set_m128(hi, lo)
            }
        }};
    }

    /// Lanes 0..6 of `x` into the [`Six`] `s`.
    macro_rules! store_six {
        ($s:expr, $x:expr) => {{
            let p = ($s as *mut Six).cast::<f32>();
            let x = $x;
            // SAFETY: as in load_six.
            unsafe {
                _mm_storeu_ps(p, _mm256_castps256_ps128(x));
                _mm_store_sd(
                    p.add(4).cast::<f64>(),
                    _mm_castps_pd(_mm256_extractf128_ps::<1>(x)),
                );
            }
        }};
    }

    /// [`super::add_pieces`] on the rows: i's six sums one vector, j's
    /// two, the visc_dt term on lane 6 (`_mm256_max_ps(a, b)` is `a > b ?
    /// a : b`, [`super::fmax`]).
    #[inline(never)]
    #[target_feature(enable = "avx2")]
    pub(super) fn add_pieces<X>(
        bt: &Batch<X>,
        pieces: &[(usize, usize, usize, bool)],
        own: &mut [Six],
        lo: usize,
        hi: usize,
        st: &mut Open,
    ) {
        let m = hi - lo;
        let mut si = load_six!(&st.si);
        let mut vd = _mm256_set1_ps(st.vd);
        for &(a, k0, k1, done) in pieces {
            if !st.open {
                si = if a >= lo {
                    load_six!(&own[a - lo])
                } else {
                    _mm256_setzero_ps()
                };
            }
            st.open = !done;
            for k in k0..k1 {
                // SAFETY: Rows are eight f32, aligned to 32 bytes.
                let ri = unsafe { _mm256_load_ps(bt.ri[k].0.as_ptr()) };
                si = _mm256_add_ps(si, ri);
                vd = _mm256_max_ps(ri, vd);
                let b = bt.b[k] as usize;
                let sj = &mut own[if b < hi { b - lo } else { m }];
                let p = (sj as *mut Six).cast::<f32>();
                let q = bt.rj[k].0.as_ptr();
                // SAFETY: Six is six f32 (repr C), a Row eight.
                unsafe {
                    _mm_storeu_ps(p, _mm_add_ps(_mm_loadu_ps(p), _mm_load_ps(q)));
                    let h = _mm_add_ps(
                        _mm_castpd_ps(_mm_load_sd(p.add(4).cast::<f64>())),
                        _mm_castpd_ps(_mm_load_sd(q.add(4).cast::<f64>())),
                    );
                    _mm_store_sd(p.add(4).cast::<f64>(), _mm_castps_pd(h));
                }
            }
            if done && a >= lo {
                store_six!(&mut own[a - lo], si);
            }
        }
        store_six!(&mut st.si, si);
        let mut v = [0f32; 8];
        // SAFETY: v is eight f32.
        unsafe { _mm256_storeu_ps(v.as_mut_ptr(), vd) };
        st.vd = v[6];
    }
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
