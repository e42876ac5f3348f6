//! Port of step_symplectic_2D: the symplectic position-Verlet scheme
//! (Leimkuhler 1996) with the density from its exact exponential form
//! (Monaghan 2005): half a step with the accelerations at the start, the
//! accelerations at the midpoint, then the full step.

use super::calculations::Eos;
use super::common::{Common, Particles};
use super::marching::{half_density, half_motion, settle, Density};
use super::real::Real;
use super::sweep::Par;
use super::Sph;
use crate::error::Result;

impl<X: Real> Sph<X> {
    /// Port of step_symplectic_2D.
    pub fn step_symplectic(&mut self) -> Result<()> {
        // First half step.
        self.predictor_rates()?;

        let dbc = self.opt.bc == crate::solver::parameters::Boundary::Dalrymple;
        let c = &mut self.c;
        let eos = Eos::of(c, self.opt.eos);
        let fluid = c.phys.nbp1 as usize..c.phys.np as usize + 1;
        let walls = 1..c.phys.nb as usize + 1;
        super::marching::save_old(c, false, !self.par.fast);
        half_density(c, fluid.clone(), false, &eos, &self.par);

        // iDBC: 0 unless the dynamic boundary updates this step. The
        // original leaves it unassigned for the other boundaries, and the
        // reference build reads 0 there (as in step_predictor_corrector).
        let mut iDBC = 0;
        if dbc {
            c.clock.nstep_DBC += 1;
            if c.clock.nstep_DBC % c.clock.ndt_DBCPerform == 0 {
                half_density(c, walls.clone(), true, &eos, &self.par);
                iDBC = 1;
                c.clock.nstep_DBC = 0;
            }
        }

        half_motion(&mut c.part, c.clock.dt2, fluid.clone(), &self.par);

        self.movingObjects(0)?;

        // Accelerations at the midpoint.
        self.rates()?;

        // Full step.
        let c = &mut self.c;
        full_density(c, fluid.clone(), false, &eos, &self.par);
        if iDBC == 1 {
            full_density(c, walls, true, &eos, &self.par);
        }
        full_motion(&mut c.part, (c.clock.dt, c.clock.dt2), fluid, &self.par);

        self.movingObjects(1)?;

        self.corrector_dt();
        Ok(())
    }
}

// The full step's particle loops, over slices as in `marching` (same
// operations per element as the original's loops).

/// The density from the exact exponential form (at least rho0 when
/// `clamp`), pVol, `TEp += dt2 TEdot`, the equation of state.
fn full_density<X: Real>(
    c: &mut Common<X>,
    r: std::ops::Range<usize>,
    clamp: bool,
    eos: &Eos,
    par: &Par,
) {
    let (dt, dt2, rho0) = (c.clock.dt, c.clock.dt2, c.phys.rho0);
    let Density {
        rhop,
        pVol,
        TEp,
        p,
        cs,
        rhoo,
        rdot,
        pm,
        TEdot,
        ..
    } = Density::of(c);
    crate::par_slices!(par, r, mut [rhop, pVol, TEp, p, cs], [rhoo, rdot, pm, TEdot], {
        for i in 0..rhop.len() {
            let epsilon_rdot = -rdot[i] / rhop[i];
            let rho = rhoo[i] * (2.0 - epsilon_rdot * dt) / (2.0 + epsilon_rdot * dt);
            TEp[i] += dt2 * TEdot[i];
            (rhop[i], pVol[i], p[i], cs[i]) = settle(rho, clamp, rho0, pm[i], TEp[i], eos);
        }
    });
}

/// `up = uo + dt udot` (and w), then the positions from the mean velocity.
fn full_motion<X: Real>(
    part: &mut Particles<X>,
    (dt, dt2): (f32, f32),
    r: std::ops::Range<usize>,
    par: &Par,
) {
    let (xp, zp, up, wp) = (&mut *part.xp, &mut *part.zp, &mut *part.up, &mut *part.wp);
    let (xo, zo, uo, wo, udot, wdot) = (
        &*part.xo,
        &*part.zo,
        &*part.uo,
        &*part.wo,
        &*part.udot,
        &*part.wdot,
    );
    crate::par_slices!(par, r, mut [xp, zp, up, wp], [xo, zo, uo, wo, udot, wdot], {
        for i in 0..xp.len() {
            up[i] = uo[i] + dt * udot[i];
            wp[i] = wo[i] + dt * wdot[i];
            xp[i] = xo[i] + X::w(dt2 * (uo[i] + up[i]));
            zp[i] = zo[i] + X::w(dt2 * (wo[i] + wp[i]));
        }
    });
}
