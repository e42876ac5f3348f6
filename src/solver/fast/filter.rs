//! Fast mode's density filters: the pair sweeps of ac_Shepard_2D and
//! ac_MLS_2D (both MLS parts) over the Verlet list of [`super::verlet`]
//! instead of the cell lists, each pair evaluated once.
//!
//! The pair terms and the way each side adds them are the faithful ones
//! ([`FilterPair`], whose terms take the pair's particles in list order
//! and the distance vector from j to i). The walk is that of the fast
//! particle interaction: worker r owns the places of its range and walks
//! from the first earlier place with a neighbour in it, adding only the
//! sides it owns, so every particle receives its terms in the order of one
//! walk over all places (the pairs where it is the later place, then its
//! own) at any number of threads. The sums round in another order than
//! the faithful sweep's, and the pairs are those inside the support at the
//! current positions (the faithful sweep finds them in the cell lists of
//! the last filing, before the step's last update).

use crate::solver::common::Common;
use crate::solver::density_filter::FilterPair;
use crate::solver::kernels::Kernel;
use crate::solver::real::Real;

use super::scalar::Hydrostatic;
use crate::solver::sweep::Par;
use crate::solver::Sph;

use super::scalar::current_list;
use super::verlet::{Later, Offset, Offsets, Verlet};

/// The sweep of filter pair `F` over the pairs of particles from `ns` on
/// (the filter's first particle), into the arrays `F` adds to.
pub(crate) fn sweep<X: Real, K: Kernel, F: FilterPair>(s: &mut Sph<X>, ns: usize) {
    let acc = F::take(&mut s.c);
    // The interaction's place-ordered values were freed before the filter
    // allocated its arrays (`Sph::make_room_for_filter`).
    let v = current_list(&mut s.fast, &s.c, &s.par).v;
    match &v.nb {
        Offsets::Narrow(nb) => walk::<X, K, F, _>(&s.c, v, v.later(nb), &s.par, &acc, ns),
        Offsets::Wide(nb) => walk::<X, K, F, _>(&s.c, v, v.later(nb), &s.par, &acc, ns),
    }
    F::restore(&mut s.c, acc);
}

/// [`sweep`] over the list's offsets of one kind.
fn walk<X: Real, K: Kernel, F: FilterPair, D: Offset>(
    c: &Common<X>,
    v: &Verlet<X>,
    l: Later<D>,
    par: &Par,
    acc: &F::Acc,
    ns: usize,
) {
    let run = |r: usize| {
        v.owned_pairs(
            c,
            l,
            r,
            |i| i >= ns,
            |_, j| j >= ns,
            |m| {
                let (Wab, _, _) = K::kernel(c, m.drx, m.drz, m.rr2);
                let t = F::terms(c, m.i, m.j, m.drx, m.drz, Wab);
                // SAFETY: each place, and so each particle, has one owner:
                // the worker that owns its place.
                unsafe {
                    if m.own_i {
                        F::apply(acc, m.i, 0, &t);
                    }
                    if m.own_j {
                        F::apply(acc, m.j, 1, &t);
                    }
                }
            },
        )
    };
    if v.ranges.len() <= 1 {
        run(0);
    } else {
        par.map(v.ranges.len(), run);
    }
}

crate::accumulators!(
    /// The Shepard sums of [`ShepardHydrostatic`].
    HydroAcc { kern.sum_wab, kern.rhop_sum }
);

/// The Shepard filter's pair with the hydrostatic profile taken out of the
/// neighbour's density (NUMERICS' `density_filter_hydrostatic`): particle i
/// sums V_j W_ij and V_j (ρ_j - ρ^H_ji) W_ij, ρ^H_ji = ρ^H(z_j) - ρ^H(z_i) =
/// ρ0 ((1 + x)^(1/γ) - 1), x = ρ0 g (z_i - z_j) / B (the density
/// difference of water at rest, as the hydrostatic-corrected density
/// diffusion of Fourtakas et al. 2019 takes it, by its series to x³). So
/// the filter's mean is of the density's departure from the hydrostatic
/// profile, which the one-sided sums at the bed and at the free surface
/// cannot flatten (the plain filter gives a particle there the density of
/// its neighbours' mean height: lower at the bed, higher at the surface).
/// The fluid's pairs only, as the plain filter's (nstart_Shepard on).
pub(crate) struct ShepardHydrostatic;

impl FilterPair for ShepardHydrostatic {
    /// (sum_wab, rhop_sum) terms of i and of j, where the partner counts.
    type T<X: Real> = [Option<(f32, f32)>; 2];
    type Acc = HydroAcc;
    const SHEPARD: bool = true;
    #[inline(always)]
    fn nstart<X: Real>(c: &Common<X>) -> usize {
        c.filter.nstart_Shepard.max(0) as usize
    }
    fn take<X: Real>(c: &mut Common<X>) -> HydroAcc {
        HydroAcc::take(c)
    }
    fn restore<X: Real>(c: &mut Common<X>, acc: HydroAcc) {
        acc.restore(c)
    }
    #[inline(always)]
    fn terms<X: Real>(c: &Common<X>, i: usize, j: usize, _drx: X, drz: X, Wab: f32) -> Self::T<X> {
        let ns = c.filter.nstart_Shepard.max(0) as usize;
        let hydro = Hydrostatic::of(c);
        let dz = drz.r4();
        // what `to` sums from `from`; `dz` = z_to - z_from
        let side = |to: usize, from: usize, dz: f32| {
            if to >= ns && from >= ns {
                let v = c.filter.pVol[from];
                let r = c.part.pm[from] - v * hydro.difference(dz);
                Some((Wab * v, r * Wab))
            } else {
                None
            }
        };
        [side(i, j, dz), side(j, i, -dz)]
    }
    #[inline(always)]
    unsafe fn apply<X: Real>(a: &HydroAcc, k: usize, side: usize, t: &Self::T<X>) {
        if let Some((w, r)) = t[side] {
            *a.sum_wab.at(k) += w;
            *a.rhop_sum.at(k) += r;
        }
    }
}
