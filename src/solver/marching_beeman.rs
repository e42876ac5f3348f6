//! Port of step_beeman_2D: Beeman's predictor-corrector (Beeman 1976) with
//! the accelerations of the last two steps.
//!
//! Deviation from the original (documented): the original starts each step
//! with `dt = min(ddt_p, ddt_c)`, two locals that are assigned only later in
//! the step and not saved, so in the reference build dt = 0 and time never
//! advances (the run never ends). Here ddt_p and ddt_c live across steps
//! ([`Sph::ddt_p`]); dt becomes their minimum once a previous step has set
//! both (variable time step, ivar_dt = 1), and until then (the first step,
//! or always with ivar_dt = 0) it stays as INDAT or RESTART gave it. This is
//! what the original computes when ddt_p and ddt_c are SAVEd and the first
//! `dt = min(...)` is skipped while they are unset.
//!
//! `tests/solver_beeman.rs` holds this choice in place: two own cases, one
//! with the variable and one with a fixed time step, recorded after they
//! were found byte-identical to an original patched exactly that way in
//! step_beeman_2D alone (golden/README.md), with checks that the first step
//! uses the INDAT dt and that time advances every step.

use super::calculations::equation_of_state;
use super::common::{Common, Marching, Particles};
use super::parameters::EquationOfState;
use super::real::Real;
use super::Sph;
use crate::error::Result;
use crate::fortran::intrinsics::fmin;
use std::ops::RangeInclusive;

impl<X: Real> Sph<X> {
    /// Port of step_beeman_2D (with the dt deviation of the module doc).
    pub fn step_beeman(&mut self) -> Result<()> {
        if self.ddt_p > 0.0 && self.ddt_c > 0.0 {
            self.c.clock.dt = fmin(self.ddt_p, self.ddt_c);
        }
        let c = &mut self.c;
        c.clock.dt2 = 0.5 * c.clock.dt;
        let dt_sq = c.clock.dt * c.clock.dt;
        self.step_banner()?;

        self.lists()?;
        let c = &mut self.c;
        keep_old(&mut c.part, &mut c.march, (c.bp.nstart, c.phys.np));

        // Predictor.
        self.interact()?;
        self.correct();
        if self.c.clock.ivar_dt == 1 {
            self.variable_time_step();
            self.ddt_p = self.c.clock.dt_new;
        }

        let eos = self.opt.eos;
        let dbc = self.opt.bc == crate::solver::parameters::Boundary::Dalrymple;
        let c = &mut self.c;
        let dt = c.clock.dt;
        let fluid = c.phys.nbp1 as usize..=c.phys.np as usize;
        predict_motion(&mut c.part, &mut c.march, fluid.clone(), dt_sq, dt);
        predict_density(c, eos, fluid.clone(), dt, false);

        // iDBC: 0 unless the dynamic boundary updates this step.
        let mut iDBC = 0;
        if dbc {
            c.clock.nstep_DBC += 1;
            if c.clock.nstep_DBC % c.clock.ndt_DBCPerform == 0 {
                predict_density(c, eos, 1..=c.phys.nb as usize, dt, true);
                iDBC = 1;
                c.clock.nstep_DBC = 0;
            }
        }

        // Corrector.
        self.rates()?;
        if self.c.clock.ivar_dt == 1 {
            self.variable_time_step();
            self.ddt_c = self.c.clock.dt_new;
        }

        let c = &mut self.c;
        correct_motion(&mut c.part, &c.march, fluid.clone(), dt_sq, dt);
        correct_density(c, eos, fluid, dt, false);
        if iDBC == 1 {
            correct_density(c, eos, 1..=c.phys.nb as usize, dt, true);
        }

        self.movingObjects(1)
    }
}

/// step_beeman_2D: the values of the step before (the rates of the one
/// before that) kept.
fn keep_old<X: Real>(part: &mut Particles<X>, march: &mut Marching, (nstart, np): (i32, i32)) {
    for i in nstart.max(1) as usize..=np as usize {
        march.udotm1[i] = march.udoto[i];
        march.wdotm1[i] = march.wdoto[i];
        march.rdotm1[i] = march.rdoto[i];
        part.xo[i] = part.xp[i];
        part.zo[i] = part.zp[i];
        part.uo[i] = part.up[i];
        part.wo[i] = part.wp[i];
        part.po[i] = part.p[i];
        part.rhoo[i] = part.rhop[i];
        part.TEo[i] = part.TEp[i];
    }
}

/// step_beeman_2D's predictor for positions and velocities of the fluid.
fn predict_motion<X: Real>(
    part: &mut Particles<X>,
    march: &mut Marching,
    fluid: RangeInclusive<usize>,
    dt_sq: f32,
    dt: f32,
) {
    for i in fluid {
        // Left to right from the REAL(kind_XZ) xo: each f32 term is
        // widened and added on its own.
        part.xp[i] = part.xo[i] + X::w(part.xdot[i] * dt) + X::w(2.0 * part.udot[i] * dt_sq / 3.0)
            - X::w(march.udotm1[i] * dt_sq / 6.0);
        part.zp[i] = part.zo[i] + X::w(part.zdot[i] * dt) + X::w(2.0 * part.wdot[i] * dt_sq / 3.0)
            - X::w(march.wdotm1[i] * dt_sq / 6.0);
        part.up[i] = part.uo[i] + 1.5 * part.udot[i] * dt - 0.5 * march.udotm1[i] * dt;
        part.wp[i] = part.wo[i] + 1.5 * part.wdot[i] * dt - 0.5 * march.wdotm1[i] * dt;
        march.udoto[i] = part.udot[i];
        march.wdoto[i] = part.wdot[i];
    }
}

/// step_beeman_2D's predictor for density, pressure and energy over `r`
/// (the fluid, or with `wall` the dynamic boundary, whose density stays at
/// least rho0).
fn predict_density<X: Real>(
    c: &mut Common<X>,
    eos: EquationOfState,
    r: RangeInclusive<usize>,
    dt: f32,
    wall: bool,
) {
    for i in r {
        c.part.rhop[i] = c.part.rhoo[i] + 1.5 * c.part.rdot[i] * dt - 0.5 * c.march.rdotm1[i] * dt;
        if wall && c.part.rhop[i] < c.phys.rho0 {
            c.part.rhop[i] = c.phys.rho0;
        }
        c.filter.pVol[i] = c.part.pm[i] / c.part.rhop[i];
        let (p, cs) = equation_of_state(c, eos, c.part.rhop[i], c.part.TEp[i]);
        c.part.p[i] = p;
        c.part.cs[i] = cs;
        c.part.TEp[i] = c.part.TEo[i] + c.clock.dt2 * c.part.TEdot[i];
        c.march.rdoto[i] = c.part.rdot[i];
    }
}

/// step_beeman_2D's corrector for positions and velocities of the fluid.
fn correct_motion<X: Real>(
    part: &mut Particles<X>,
    march: &Marching,
    fluid: RangeInclusive<usize>,
    dt_sq: f32,
    dt: f32,
) {
    for i in fluid {
        part.xp[i] = part.xo[i]
            + X::w(dt * part.xdot[i])
            + X::w(part.udot[i] * dt_sq / 6.0)
            + X::w(march.udoto[i] * dt_sq / 3.0);
        part.zp[i] = part.zo[i]
            + X::w(dt * part.zdot[i])
            + X::w(part.wdot[i] * dt_sq / 6.0)
            + X::w(march.wdoto[i] * dt_sq / 3.0);
        part.up[i] =
            part.uo[i] + (5.0 * part.udot[i] + 8.0 * march.udoto[i] - march.udotm1[i]) * dt / 12.0;
        part.wp[i] =
            part.wo[i] + (5.0 * part.wdot[i] + 8.0 * march.wdoto[i] - march.wdotm1[i]) * dt / 12.0;
    }
}

/// step_beeman_2D's corrector for density, pressure and energy over `r`
/// (with `wall` the dynamic boundary, whose density stays at least rho0).
fn correct_density<X: Real>(
    c: &mut Common<X>,
    eos: EquationOfState,
    r: RangeInclusive<usize>,
    dt: f32,
    wall: bool,
) {
    for i in r {
        c.part.rhop[i] = c.part.rhoo[i]
            + (5.0 * c.part.rdot[i] + 8.0 * c.march.rdoto[i] - c.march.rdotm1[i]) * dt / 12.0;
        if wall && c.part.rhop[i] < c.phys.rho0 {
            c.part.rhop[i] = c.phys.rho0;
        }
        c.filter.pVol[i] = c.part.pm[i] / c.part.rhop[i];
        let (p, cs) = equation_of_state(c, eos, c.part.rhop[i], c.part.TEp[i]);
        c.part.p[i] = p;
        c.part.cs[i] = cs;
        c.part.TEp[i] = c.part.TEo[i] + c.clock.dt2 * c.part.TEdot[i];
    }
}
