//! The particle interactions: ac_NONE_2D / ac_2D (`ac`, `ac_main`),
//! ac_Conservative_2D, and the pair routines of each boundary condition
//! ([`dalrymple`], [`monaghan`], [`riemann`]) with their shared pieces
//! ([`correction`], [`monaghan_bc`]). What the pair routines compute
//! first for a pair is in [`pair_start`], what the sweep collects in
//! [`sums`].
//!
//! Every sweep visits its pairs in the original's order through
//! [`crate::solver::sweep::terms`]; see that module for how the terms are
//! added, on threads, in the same order for every particle.

pub mod correction;
pub mod dalrymple;
pub mod monaghan;
pub mod monaghan_bc;
pub mod riemann;

mod pair_start;
mod sums;

pub use pair_start::{
    approach, pair_start_terms, pair_start_values, pair_start_with, xsph_terms, PairStart, Side,
};
pub use sums::{AcGlobal, SphAcc};

use super::common::Common;
use super::parameters::{Boundary, KernelCorrection, Riemann};
use super::real::Real;
use super::sweep::{terms, Kinds};
use super::Sph;
use crate::error::{Error, Result};
// The pair-start items (moved whole into pair_start) name their types as
// `super::calc_viscosity::...` and `super::kernels::Kernel`: from there,
// these.
use super::{calc_viscosity, kernels};

/// The ordered (ax, az) updates of one particle in one pair, for the pair
/// bodies whose updates depend on the pair's branch (fluid-wall, wall-wall):
/// each entry is added in turn, as the original's statements do.
///
/// A subtraction is kept as the addition of the negated value: `a - b` and
/// `a + (-b)` are the same IEEE operation (negation is exact), zero signs
/// included. The slots are named, not indexed by the count, so that the
/// compiler can keep a pair's updates in registers (an array indexed by a
/// run-time count has to live in memory, and copying it dominated the
/// repulsive-force sweeps).
#[derive(Clone, Copy, Debug, Default)]
pub struct AxOps {
    n: u8,
    s0: (f32, f32),
    s1: (f32, f32),
    s2: (f32, f32),
    s3: (f32, f32),
}

impl AxOps {
    /// `ax += x; az += z`.
    #[inline(always)]
    pub fn add(&mut self, x: f32, z: f32) {
        match self.n {
            0 => self.s0 = (x, z),
            1 => self.s1 = (x, z),
            2 => self.s2 = (x, z),
            // A pair routine makes at most four updates of one particle.
            _ => self.s3 = (x, z),
        }
        self.n += 1;
    }
    /// `ax -= x; az -= z`.
    #[inline(always)]
    pub fn sub(&mut self, x: f32, z: f32) {
        self.add(-x, -z)
    }
    /// Apply the updates in order.
    #[inline(always)]
    pub fn apply(&self, ax: &mut f32, az: &mut f32) {
        for (k, s) in [self.s0, self.s1, self.s2, self.s3].iter().enumerate() {
            if k < self.n as usize {
                *ax += s.0;
                *az += s.1;
            }
        }
    }
}

/// The floating-body sums the pair routines accumulate, zeroed at the
/// start of each ac sweep.
fn clear_body_sums<X: Real>(c: &mut Common<X>) {
    for v in [
        &mut c.rigid.BigUdot,
        &mut c.rigid.BigWdot,
        &mut c.rigid.X_Friction,
        &mut c.rigid.Z_Friction,
    ] {
        v.iter_mut().for_each(|x| *x = 0.0);
    }
    c.rigid.nb_inFriction.iter_mut().for_each(|x| *x = 0);
}

/// The particles lo..=hi as a slice range (empty when hi < lo).
fn span(lo: usize, hi: usize) -> std::ops::Range<usize> {
    if hi < lo {
        0..0
    } else {
        lo..hi + 1
    }
}

/// Zero the named arrays of `c` over the range.
macro_rules! zero {
    ($c:ident, $r:expr, $($g:ident . $a:ident),+ $(,)?) => {
        $( (*$c.$g.$a)[$r.clone()].fill(0.0); )+
    };
}

/// pr = p / rhop^2, element by element: the pressure term of ac_2D's
/// start, which every interaction writes before its sweep.
pub(crate) fn pr_of(pr: &mut [f32], p: &[f32], rhop: &[f32]) {
    for ((pr, p), rhop) in pr.iter_mut().zip(p).zip(rhop) {
        *pr = p / (rhop * rhop);
    }
}

/// [`pr_of`] over the range of `c`'s particles.
fn pr_over<X: Real>(c: &mut Common<X>, r: std::ops::Range<usize>) {
    pr_of(
        &mut (*c.part.pr)[r.clone()],
        &(*c.part.p)[r.clone()],
        &(*c.part.rhop)[r],
    );
}

/// pr = p / rhop^2 and 1/rhop over the range (ac_2D's start).
fn pressure_terms<X: Real>(c: &mut Common<X>, r: std::ops::Range<usize>) {
    pr_over(c, r.clone());
    for i in r {
        c.filter.one_over_rhop[i] = 1.0 / c.part.rhop[i];
    }
}

/// Keep the CSPH gradients of the last sweep over the range (the `_CSPHo`
/// arrays the MUSCL reconstruction reads) and clear them for the next one;
/// `conservative`: also those of momentum and total energy.
fn save_and_clear_gradients<X: Real>(
    c: &mut Common<X>,
    r: std::ops::Range<usize>,
    conservative: bool,
) {
    macro_rules! keep_clear {
        ($($gn:ident . $now:ident => $go:ident . $old:ident),* $(,)?) => {
            $(
                (*c.$go.$old)[r.clone()].copy_from_slice(&(*c.$gn.$now)[r.clone()]);
                (*c.$gn.$now)[r.clone()].fill(0.0);
            )*
        };
    }
    keep_clear!(
        visc.dudx_CSPH => visc.dudx_CSPHo,
        visc.dudz_CSPH => visc.dudz_CSPHo,
        visc.dwdx_CSPH => visc.dwdx_CSPHo,
        visc.dwdz_CSPH => visc.dwdz_CSPHo,
        visc.dTEdx_CSPH => visc.dTEdx_CSPHo,
        visc.dTEdz_CSPH => visc.dTEdz_CSPHo,
        visc.drhodx_CSPH => visc.drhodx_CSPHo,
        visc.drhodz_CSPH => visc.drhodz_CSPHo,
    );
    if conservative {
        keep_clear!(
            visc.drhoudx_CSPH => visc.drhoudx_CSPHo,
            visc.drhoudz_CSPH => visc.drhoudz_CSPHo,
            visc.drhowdx_CSPH => visc.drhowdx_CSPHo,
            visc.drhowdz_CSPH => visc.drhowdz_CSPHo,
            visc.dTotalEdx_CSPH => visc.dTotalEdx_CSPHo,
            visc.dTotalEdz_CSPH => visc.dTotalEdz_CSPHo,
        );
    }
}

/// What ac_2D does before its sweep: the walls' and the other particles'
/// pressure terms, their sums zeroed, the CSPH gradients saved and
/// cleared, the floating-body sums zeroed. (The walls are the moving ones,
/// nbfm+1..=nb; the others nstart..=np.)
pub(crate) fn ac_main_start<X: Real>(c: &mut Common<X>) {
    clear_body_sums(c);

    // Array by array: one loop over some thirty arrays at once ran at
    // a fraction of the memory bandwidth. Each element gets the same
    // operations as in the original's loop.
    let [walls, all] = ac_main_spans(c);
    pressure_terms(c, walls.clone());
    pressure_terms(c, all.clone());
    zero_ac_sums(c, walls, all.clone());
    save_and_clear_gradients(c, all, false);
}

/// The sums ac_2D zeroes before its sweep: the walls' six, the other
/// particles' six and the Shepard sums, and their vorticity terms on a
/// step that writes them (see [`ac_main_spans`] for the two ranges).
fn zero_ac_sums<X: Real>(
    c: &mut Common<X>,
    walls: std::ops::Range<usize>,
    all: std::ops::Range<usize>,
) {
    zero!(c, walls, part.ax, part.az, part.ar, part.ux, part.wx, part.aTE);
    zero!(
        c,
        all,
        part.ax,
        part.az,
        part.ar,
        part.ux,
        part.wx,
        part.aTE,
        kern.sum_wab,
        kern.rhop_sum
    );
    if c.clock.ipoute == 1 && c.visc.i_vort == 1 {
        zero!(c, all, visc.curl3y_a, visc.curl3y_b);
    }
}

/// [`ac_main_start`] for fast mode's repulsive-force walk, where no
/// Riemann solver runs: the same sums zeroed and `pr`, without what only
/// the Riemann solver reads (1/rhop and the CSPH gradients' previous
/// values, `_CSPHo`), and with the density and energy gradients, which
/// that walk never sums, set to zero only where they are not. Their four
/// arrays, the eight `_CSPHo` copies and 1/rhop are then never written, so
/// their pages take no memory.
///
/// It runs with ar, aTE, ux and wx holding the rates' buffers
/// ([`swap_direct_rates`]): of the moving walls' sums it zeroes ax and az
/// only, the others being the rates' own values there.
pub(crate) fn ac_fast_repulsive_start<X: Real>(c: &mut Common<X>) {
    clear_body_sums(c);
    let [walls, all] = ac_main_spans(c);
    pr_over(c, walls.clone());
    pr_over(c, all.clone());
    zero!(c, walls, part.ax, part.az);
    zero_ac_sums(c, 0..0, all.clone());
    zero!(
        c,
        all,
        visc.dudx_CSPH,
        visc.dudz_CSPH,
        visc.dwdx_CSPH,
        visc.dwdz_CSPH
    );
    for a in [
        &mut c.visc.drhodx_CSPH,
        &mut c.visc.drhodz_CSPH,
        &mut c.visc.dTEdx_CSPH,
        &mut c.visc.dTEdz_CSPH,
    ] {
        crate::memory::zero_f32(&mut (**a)[all.clone()]);
    }
}

/// What ac_2D does after its sweep: the rates the time stepping reads.
pub(crate) fn ac_main_end<X: Real>(c: &mut Common<X>) {
    let r = span(c.bp.nstart.max(1) as usize, c.phys.np as usize);
    // Array by array over slices: the same values as the original's one
    // loop, without reloading every array through Common per element.
    (*c.part.udot)[r.clone()].copy_from_slice(&(*c.part.ax)[r.clone()]);
    (*c.part.wdot)[r.clone()].copy_from_slice(&(*c.part.az)[r.clone()]);
    (*c.part.rdot)[r.clone()].copy_from_slice(&(*c.part.ar)[r.clone()]);
    (*c.part.TEdot)[r.clone()].copy_from_slice(&(*c.part.aTE)[r.clone()]);
    let eps = c.phys.eps;
    for (d, u) in (*c.phys.xcor)[r.clone()]
        .iter_mut()
        .zip(&(*c.part.ux)[r.clone()])
    {
        *d = eps * u;
    }
    for (d, w) in (*c.phys.zcor)[r.clone()].iter_mut().zip(&(*c.part.wx)[r]) {
        *d = eps * w;
    }
}

/// Exchanges the buffers of ar and rdot, aTE and TEdot, ux and xcor, wx
/// and zcor. Called before and after fast mode's sweeps (the
/// repulsive-force walls' and the dynamic boundary's, whose ranges are
/// every particle: getdata sets nstart = 1 for it):
/// the sweep's zeroing and sums then land in the rates' own arrays, and
/// ar, aTE, ux and wx, which nothing else in such a run reads (the time
/// step reads ax and az; the floating bodies, kernel correction and the
/// conservative form, their readers, run the faithful sweep), are never
/// written and take no memory.
///
/// Every array holds the values of ac_2D's: from ac_2D's second span on
/// (nstart..=np) the sums, which [`ac_main_end`] would copy
/// ([`ac_direct_end`]); the moving walls' before it, which ac_2D
/// zeroes in ar, aTE, ux and wx and never copies, keep the rates' own
/// values there (`ac_fast_repulsive_start` leaves them) and the zeros
/// ar, aTE, ux and wx were allocated with.
pub(crate) fn swap_direct_rates<X: Real>(c: &mut Common<X>) {
    std::mem::swap(&mut c.part.ar, &mut c.part.rdot);
    std::mem::swap(&mut c.part.aTE, &mut c.part.TEdot);
    std::mem::swap(&mut c.part.ux, &mut c.phys.xcor);
    std::mem::swap(&mut c.part.wx, &mut c.phys.zcor);
}

/// [`ac_main_end`] after a sweep whose sums went straight into the rates
/// ([`swap_direct_rates`]): udot and wdot copied from ax and az, and the
/// XSPH terms already in xcor and zcor scaled by eps in place (IEEE
/// multiplication commutes: the same bits as eps times ux).
pub(crate) fn ac_direct_end<X: Real>(c: &mut Common<X>) {
    let r = span(c.bp.nstart.max(1) as usize, c.phys.np as usize);
    (*c.part.udot)[r.clone()].copy_from_slice(&(*c.part.ax)[r.clone()]);
    (*c.part.wdot)[r.clone()].copy_from_slice(&(*c.part.az)[r.clone()]);
    let eps = c.phys.eps;
    for d in (*c.phys.xcor)[r.clone()].iter_mut() {
        *d *= eps;
    }
    for d in (*c.phys.zcor)[r].iter_mut() {
        *d *= eps;
    }
}

/// The particles ac_2D zeroes and sums for: the moving walls
/// nbfm+1..=nb, then nstart..=np (see [`ac_main_start`]).
pub(crate) fn ac_main_spans<X: Real>(c: &Common<X>) -> [std::ops::Range<usize>; 2] {
    [
        span((c.moving.nbfm + 1).max(1) as usize, c.phys.nb as usize),
        span(c.bp.nstart.max(1) as usize, c.phys.np as usize),
    ]
}

impl<X: Real> Sph<X> {
    /// Port of ac_NONE_2D (`ac` without kernel correction); the corrected
    /// variants (ac_KC, ac_KGC) are selected here too. The step routines
    /// reach it through [`Sph::interact`], where fast mode may take over.
    pub fn ac(&mut self) -> Result<()> {
        match self.opt.correction {
            KernelCorrection::None => self.ac_main(),
            KernelCorrection::Kc => self.ac_KC(),
            KernelCorrection::Kgc => self.ac_KGC(),
        }
    }

    /// Port of ac_2D (`ac_main`): zero the accumulators, sweep all pairs,
    /// and hand the accelerations to the time stepping.
    pub fn ac_main(&mut self) -> Result<()> {
        if self.opt.conservative {
            return self.ac_main_Conservative();
        }
        ac_main_start(&mut self.c);
        let fb = self.opt.floating_bodies;
        let kinds = Kinds {
            boundary_boundary: fb,
        };
        match self.opt.bc {
            Boundary::Dalrymple => {
                let corr = self.opt.correction;
                // One compiled copy per kernel, as in sweep_monaghan.
                crate::with_kernel_static!(self.opt.kernel, K => crate::with_viscosity!(self.opt.viscosity, V => {
                    let p = dalrymple::DalrympleTerms::<K, V> { corr, fb, _t: Default::default() };
                    terms(&mut self.c, kinds, &p, &self.par);
                }));
            }
            Boundary::Monaghan => {
                if self.opt.riemann == Riemann::None {
                    monaghan::sweep_monaghan(&mut self.c, kinds, &self.opt, &self.par);
                } else {
                    riemann::sweep_riemann(&mut self.c, kinds, &self.opt, &self.par);
                }
            }
        }
        self.after_riemann_sweep()?;
        ac_main_end(&mut self.c);
        Ok(())
    }

    /// What the Riemann pair routines leave for the caller: the unit-146
    /// debugging records, and the stop when the solver found no wave
    /// pattern for a pair.
    fn after_riemann_sweep(&mut self) -> Result<()> {
        if !self.c.fort146.is_empty() {
            let recs = std::mem::take(&mut self.c.fort146);
            // gfortran opens an unconnected unit as fort.<n> on first use,
            // from the start of the file.
            if !self.io.has_unit(146) {
                self.io.open_unit(146, "fort.146")?;
            }
            for r in recs {
                self.io.unit_rec(146, &r)?;
            }
        }
        if let Some((itime, i, j)) = self.c.riemann_problem.take() {
            self.io.say(&[]);
            self.io.say(&[crate::fortran::listwrite::Item::S(
                "Problem in Riemann Solver",
            )]);
            return Err(Error::file(
                "sphysics2d",
                format!(
                "Problem in Riemann Solver at itime {}: no HLLC wave pattern for particles {} and {} \
                 (NaN in the pair state); the original stops here too",
                    itime, i, j
                ),
            ));
        }
        Ok(())
    }

    /// Port of ac_main of ac_Conservative_2D: zero the accumulators of the
    /// conservative variables (aVol and the momentum/energy gradients too),
    /// sweep all pairs with the conservative Riemann routines, and the XSPH
    /// correction. The rates stay in ax, az, ar, aVol, aTE for
    /// correct_Conservative.
    pub fn ac_main_Conservative(&mut self) -> Result<()> {
        let c = &mut self.c;
        clear_body_sums(c);

        let walls = span((c.moving.nbfm + 1).max(1) as usize, c.phys.nb as usize);
        zero!(c, walls, part.ax, part.az, part.ar, part.aVol, part.aTE);
        let clear_vort = c.clock.ipoute == 1 && c.visc.i_vort == 1;
        let all = span(c.bp.nstart.max(1) as usize, c.phys.np as usize);
        zero!(
            c,
            all,
            part.ax,
            part.az,
            part.ar,
            part.aVol,
            part.aTE,
            part.ux,
            part.wx,
            kern.sum_wab,
            kern.rhop_sum
        );
        save_and_clear_gradients(c, all.clone(), true);
        if clear_vort {
            zero!(c, all, visc.curl3y_a, visc.curl3y_b);
        }

        // getdata refuses the dynamic boundary with this formulation, so
        // the sweep is always the repulsive-force Riemann one.
        let kinds = Kinds {
            boundary_boundary: self.opt.floating_bodies,
        };
        riemann::sweep_riemann(&mut self.c, kinds, &self.opt, &self.par);
        self.after_riemann_sweep()?;

        let c = &mut self.c;
        for i in c.bp.nstart.max(1) as usize..=c.phys.np as usize {
            // The original computes 1/sum_wab here but leaves the XSPH
            // term unnormalised.
            c.phys.xcor[i] = c.phys.eps * c.part.ux[i];
            c.phys.zcor[i] = c.phys.eps * c.part.wx[i];
        }
        Ok(())
    }
}
