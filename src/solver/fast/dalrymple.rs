//! The fast particle interaction for the dynamic boundary (Dalrymple &
//! Knio 2001), without floating bodies or kernel correction: what golden
//! cases 1 and 2 (the dam breaks) run.
//!
//! Without SPS (the CSPH gradients) or vorticity output, and with the
//! artificial or laminar viscosity, the walk runs batched
//! ([`super::batched::sweep_batched`]): a block of places' pairs inside
//! the support is packed with both sides' values into fixed arrays, their
//! terms are computed in loops the compiler turns into vector code (eight
//! lanes where the processor has AVX2, chosen at run time; four
//! otherwise), and they are then added place by place in the scalar walk's
//! order ([`super::scalar`]). Each lane performs the scalar code's IEEE
//! operations and no multiply-add is fused, so the result is bit for bit
//! that of the scalar walk (`SPHYSICS_FAST_SCALAR=1` selects the scalar
//! walk; `tests/fast_mode.rs` compares the two). With a periodic boundary
//! each particle gathers over the faithful pair list instead.

use crate::error::Result;
use crate::fortran::intrinsics::fmax;
use crate::solver::numerics::WallPressure;
use crate::solver::parameters::{Boundary, KernelCorrection, Options, Riemann, ViscosityKind};
use crate::solver::particle_interaction::{ac_direct_end, swap_direct_rates, SphAcc};
use crate::solver::real::Real;
use crate::solver::sweep::{pair_list, Kinds};
use crate::solver::Sph;

use super::batched;
use super::scalar::{current_list, sweep, sweep_verlet, zero_sums, Delta, Neighbours, Reads};

/// Whether the gather kernel runs this case's `ac` (otherwise fast mode
/// runs the faithful pair routines on the faithful sweep).
pub fn supports(opt: &Options) -> bool {
    opt.bc == Boundary::Dalrymple
        && !opt.floating_bodies
        && opt.correction == KernelCorrection::None
        && opt.riemann == Riemann::None
        && !opt.conservative
}

impl<X: Real> Sph<X> {
    /// Fast-mode `ac` for the cases [`supports`] accepts: the faithful
    /// `ac_main`'s inputs and outputs, the sums by gather.
    pub fn ac_fast_dalrymple(&mut self) -> Result<()> {
        let np = self.c.phys.np.max(0) as usize;
        // The walls' pressure raised to the fluid's, before pr reads it
        // (backend::interact refuses it with a periodic boundary), and put
        // back after the interaction.
        let kept = if self.par.wall_pressure == WallPressure::Extrapolated {
            let v = current_list(&mut self.fast, &self.c, &self.par).v;
            Some(crate::with_kernel!(self.opt.kernel, K => {
                super::wall_pressure::raise::<X, K>(&mut self.c, v, &self.par, self.opt.eos)
            })?)
        } else {
            None
        };
        {
            let c = &mut self.c;
            // getdata sets nstart = 1 for the dynamic boundary, so ac_main's
            // two ranges are every particle. Over slices (see `put!` below).
            // ac_main's other set-up, 1/rhop and the zeroed Shepard sums
            // (sum_wab, rhop_sum), is left out: only the Riemann
            // interactions, kernel correction and the Shepard filter (which
            // zeroes its sums itself) read them, none of which runs with
            // this routine.
            let pr = &mut *c.part.pr;
            let (p, rhop) = (&*c.part.p, &*c.part.rhop);
            crate::par_slices!(&self.par, 1..np + 1, mut [pr], [p, rhop], {
                crate::solver::particle_interaction::pr_of(pr, p, rhop);
            });
        }
        let grad = self.opt.viscosity == ViscosityKind::LaminarSps;
        let curl = self.c.clock.ipoute == 1 && self.c.visc.i_vort == 1;
        let rd = Reads {
            grad,
            curl,
            walls: None,
            delta: Delta::of(self.par.delta, &self.c),
            visc_bound: self.par.visc_bound,
        };
        // getdata sets nstart = 1 for the dynamic boundary: ac_main's
        // ranges are every particle, 1..=np.
        debug_assert!(self.c.bp.nstart <= 1);
        let r = 1..np + 1;
        if grad {
            // The gradients' previous values, before the sweep overwrites
            // them (it reads none of the arrays it writes).
            let c = &mut self.c;
            macro_rules! keep {
                ($($gn:ident . $now:ident => $go:ident . $old:ident),+) => {
                    $( (*c.$go.$old)[r.clone()].copy_from_slice(&(*c.$gn.$now)[r.clone()]); )+
                };
            }
            keep!(visc.dudx_CSPH => visc.dudx_CSPHo, visc.dudz_CSPH => visc.dudz_CSPHo,
                  visc.dwdx_CSPH => visc.dwdx_CSPHo, visc.dwdz_CSPH => visc.dwdz_CSPHo);
        }
        // The sums are written straight into their arrays by the workers,
        // taken out of Common meanwhile; ar, aTE, ux and wx into the rates'
        // (swap_direct_rates).
        swap_direct_rates(&mut self.c);
        let acc = SphAcc::take(&mut self.c);
        let visc_dt = if self.c.cells.i_periodicOBs[0] == 1 {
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
            let cur = current_list(&mut self.fast, &self.c, &self.par);
            let (v, places) = (cur.v, cur.places);
            use crate::solver::calc_viscosity::{Artificial, Laminar};
            use crate::solver::parameters::ViscosityKind as VK;
            let batched = !grad && !curl && !self.par.fast_scalar;
            match self.opt.viscosity {
                VK::Artificial if batched => crate::with_kernel_static!(self.opt.kernel, K => {
                    batched::sweep_batched::<X, K, Artificial>(&self.c, v, &self.par, &acc, places, (rd.delta, rd.visc_bound))
                }),
                VK::Laminar if batched => crate::with_kernel_static!(self.opt.kernel, K => {
                    batched::sweep_batched::<X, K, Laminar>(&self.c, v, &self.par, &acc, places, (rd.delta, rd.visc_bound))
                }),
                _ => crate::with_kernel!(self.opt.kernel, K => crate::with_viscosity!(
                    self.opt.viscosity,
                    V => sweep_verlet::<X, K, V>(&self.c, v, &self.par, rd, &acc, 1)
                )),
            }
        };
        acc.restore(&mut self.c);
        let c = &mut self.c;
        if c.cells.i_periodicOBs[0] != 1 {
            // The particles in no cell list have no pair in the Verlet
            // list: zero sums (the gather wrote every particle's).
            let v = self.fast.list.as_ref().expect("built by current_list");
            for k in v.absent() {
                zero_sums(c, k, rd);
            }
        }
        c.clock.visc_dt = fmax(visc_dt, c.clock.visc_dt);
        swap_direct_rates(c);
        ac_direct_end(c);
        if let Some(k) = kept {
            k.restore(c);
        }
        Ok(())
    }
}
