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
//!
//! The shared pair terms are in [`terms`], the density diffusion in
//! [`delta`], the per-particle walk of a periodic boundary in [`gather`].

use crate::fortran::intrinsics::fmax;
use crate::solver::calc_viscosity::Viscosity;
use crate::solver::calculations::{velocity_gradients_terms, vorticity_terms};
use crate::solver::common::Common;
use crate::solver::kernels::Kernel;
use crate::solver::parameters::KernelCorrection;
use crate::solver::particle_interaction::monaghan::fluid_wall_ops;
use crate::solver::particle_interaction::monaghan_bc::BodyOps;
use crate::solver::particle_interaction::SphAcc;
use crate::solver::particle_interaction::{pair_start_terms, Side};
use crate::solver::real::Real;
use crate::solver::sweep::{support, Par};

use super::State;

use super::verlet::{filed_kinds, Later, Offset, Offsets, Verlet};

mod delta;
mod gather;
mod terms;

pub(super) use delta::{Delta, Hydrostatic};
pub(super) use gather::{sweep, Neighbours};
use terms::{apply, pair_terms, pair_terms_by};
pub(super) use terms::{forces, pair_terms_from, visc_times, Six};
// `Neighbours::new` (in gather) calls `super::balanced_ranges`, which
// from there names this import.
use super::balanced_ranges;

/// One particle's sums: the six every run needs, and the CSPH velocity
/// gradients and vorticity terms the scalar walks add when the run reads
/// them. Of the eight CSPH gradients only the velocity ones: the density
/// and energy ones are read by the Riemann solver alone, which no fast
/// walk runs, so their arrays are never written (and take no memory).
#[derive(Clone, Copy, Default)]
pub(super) struct Sums {
    pub(super) six: Six,
    pub(super) grad: [f32; 4],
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
    /// The factor of the viscosity between water and the dynamic
    /// boundary (NUMERICS' `boundary_viscosity_factor`; 1: the original's).
    pub(super) visc_bound: f32,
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

/// Both sides of pair `e` of particle i (inside the support): i's terms
/// added to `si`, j's to `sj`, the visc_dt term into `vd`. The terms are
/// those [`gather`](gather::gather) sums from either end (the distance
/// vector from j's end is the exact negation of this one), each computed
/// once.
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
    let (a, b) = (Side::of(c, i), Side::of(c, j));
    let (mut t, st) = if rd.visc_bound != 1.0 && (i <= nb || j <= nb) {
        let s = rd.visc_bound;
        pair_terms_by::<X, K, V::T>(c, &a, &b, e.drx, e.drz, e.rr2, |va, g| {
            visc_times::<V>(V::terms(c, va, i, j, g), s)
        })
    } else {
        pair_terms::<X, K, V>(c, &a, &b, e.drx, e.drz, e.rr2, i, j)
    };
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
        let gt = velocity_gradients_terms(c, i, j, st.dux, st.duz, &st.g);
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

/// Writes particle k's sums: the six, and the CSPH velocity gradients and
/// the vorticity terms where `rd` summed them.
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
/// fitted to the thread count; with it the place-ordered values the walks
/// keep between sweeps.
pub(super) fn current_list<'a, X: Real>(
    fast: &'a mut State<X>,
    c: &Common<X>,
    par: &Par,
) -> Current<'a, X> {
    let owned;
    let kind = match &fast.kind {
        Some(k) => k,
        None => {
            owned = filed_kinds(c);
            &owned
        }
    };
    if !matches!(&fast.list, Some(v) if v.valid(c, kind, par)) {
        // The old list goes first, and the place-ordered values with it
        // (their next sweep fills them again, for the new order anyway):
        // the build then runs beside neither, which keeps the run's peak
        // memory down.
        let kind = kind.clone();
        fast.list = None;
        fast.release_places();
        fast.list = Some(Verlet::build(c, kind, par));
    }
    let v = fast.list.as_mut().expect("built above");
    v.fit_threads(par);
    Current {
        v,
        places: &mut fast.places,
        wall_places: &mut fast.wall_places,
    }
}

/// What [`current_list`] gives: the list, and the walks' place-ordered
/// values beside it (borrowed at once, as the walks read the one and fill
/// the others).
pub(super) struct Current<'a, X: Real> {
    pub v: &'a Verlet<X>,
    pub places: &'a mut super::batched::Places<X>,
    pub wall_places: &'a mut super::repulsive::WallPlaces<X>,
}
