//! What the ac sweep collects: the per-particle sums of its pair bodies
//! ([`SphAcc`]) and, per thread, the largest visc_dt term and the
//! floating-body additions ([`AcGlobal`]).

use crate::accumulators;
use crate::solver::calculations::GradSums;
use crate::solver::common::Common;
use crate::solver::real::Real;
use crate::solver::sweep::PairKey;

use super::monaghan_bc;

accumulators!(
    /// The per-particle sums of the ac sweep's pair bodies (dynamic and
    /// repulsive-force boundaries).
    SphAcc {
        part.ax, part.az, part.ar, part.aTE, part.ux, part.wx,
        visc.dudx_CSPH, visc.dudz_CSPH, visc.dwdx_CSPH, visc.dwdz_CSPH,
        visc.drhodx_CSPH, visc.drhodz_CSPH, visc.dTEdx_CSPH, visc.dTEdz_CSPH,
        visc.curl3y_a, visc.curl3y_b, kern.sum_wab, kern.rhop_sum,
    }
);

impl SphAcc {
    /// Particle k's gradient sums.
    ///
    /// # Safety
    /// The caller owns index k.
    #[inline(always)]
    pub unsafe fn grads(&self, k: usize) -> GradSums<'_> {
        GradSums {
            dudx: self.dudx_CSPH.at(k),
            dudz: self.dudz_CSPH.at(k),
            dwdx: self.dwdx_CSPH.at(k),
            dwdz: self.dwdz_CSPH.at(k),
            drhodx: self.drhodx_CSPH.at(k),
            drhodz: self.drhodz_CSPH.at(k),
            dTEdx: self.dTEdx_CSPH.at(k),
            dTEdz: self.dTEdz_CSPH.at(k),
        }
    }

    /// Add KC's Shepard terms to particle k when there are some.
    ///
    /// # Safety
    /// The caller owns index k.
    #[inline(always)]
    pub unsafe fn add_kc(&self, k: usize, t: Option<(f32, f32)>) {
        if let Some((w, r)) = t {
            *self.sum_wab.at(k) += w;
            *self.rhop_sum.at(k) += r;
        }
    }
}

/// What a thread collects in the ac sweep besides the particle sums: the
/// largest visc_dt term, and the floating-body additions of its pairs with
/// their place in the pair list.
pub struct AcGlobal {
    pub visc_dt: f32,
    pub bodies: Vec<(PairKey, monaghan_bc::BodyOps)>,
    /// The first pair (place, i, j) whose Riemann problem had no solution.
    pub problem: Option<(PairKey, usize, usize)>,
    /// The places of the pairs that write the unit-146 debugging record.
    pub fort146: Vec<PairKey>,
}

impl Default for AcGlobal {
    fn default() -> Self {
        AcGlobal {
            visc_dt: f32::NEG_INFINITY,
            bodies: Vec::new(),
            problem: None,
            fort146: Vec::new(),
        }
    }
}

impl AcGlobal {
    /// Fold one pair in.
    #[inline(always)]
    pub fn add(&mut self, k: PairKey, visc_dt: f32, body: &monaghan_bc::BodyOps) {
        self.visc_dt = crate::fortran::intrinsics::fmax(visc_dt, self.visc_dt);
        if !body.is_empty() {
            self.bodies.push((k, *body));
        }
    }

    /// Combine the threads' collections into `c`: the body additions in
    /// pair order. The visc_dt maximum does not depend on the order its
    /// terms arrive in: a NaN term never wins `fmax`, equal non-zero floats
    /// have the same bits, and visc_dt starts every step at +0, which a -0
    /// term cannot displace.
    pub fn finish<X: Real>(c: &mut Common<X>, gs: Vec<AcGlobal>) {
        let mut bodies = Vec::new();
        let mut problem: Option<(PairKey, usize, usize)> = None;
        let mut n146 = 0;
        for g in gs {
            c.clock.visc_dt = crate::fortran::intrinsics::fmax(g.visc_dt, c.clock.visc_dt);
            bodies.extend(g.bodies);
            if let Some(p) = g.problem {
                if problem.is_none_or(|q| p.0 < q.0) {
                    problem = Some(p);
                }
            }
            n146 += g.fort146.len();
        }
        bodies.sort_by_key(|b| b.0);
        for (_, b) in bodies {
            b.apply(c);
        }
        if let Some((_, i, j)) = problem {
            c.riemann_problem.get_or_insert((c.clock.itime, i, j));
        }
        // The debugging record holds the pair's densities, which no pair
        // term changes.
        for _ in 0..n146 {
            let (i, j) = (8496, 8504);
            let rec = crate::fortran::listwrite::record(&[
                crate::fortran::listwrite::Item::S("antes"),
                crate::fortran::listwrite::Item::I(c.clock.itime),
                crate::fortran::listwrite::Item::R4(c.part.rhop[i]),
                crate::fortran::listwrite::Item::R4(c.part.rhop[j]),
            ]);
            c.fort146.push(rec);
        }
    }
}
