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
use super::real::Real;
use super::Sph;
use crate::error::Result;
use crate::fortran::intrinsics::fmin;

impl<X: Real> Sph<X> {
    /// Port of step_beeman_2D (with the dt deviation of the module doc).
    pub fn step_beeman(&mut self) -> Result<()> {
        if self.ddt_p > 0.0 && self.ddt_c > 0.0 {
            self.c.dt = fmin(self.ddt_p, self.ddt_c);
        }
        let c = &mut self.c;
        c.dt2 = 0.5 * c.dt;
        let dt_sq = c.dt * c.dt;
        self.step_banner()?;

        self.lists()?;
        let c = &mut self.c;
        for i in c.nstart.max(1) as usize..=c.np as usize {
            c.udotm1[i] = c.udoto[i];
            c.wdotm1[i] = c.wdoto[i];
            c.rdotm1[i] = c.rdoto[i];
            c.xo[i] = c.xp[i];
            c.zo[i] = c.zp[i];
            c.uo[i] = c.up[i];
            c.wo[i] = c.wp[i];
            c.po[i] = c.p[i];
            c.rhoo[i] = c.rhop[i];
            c.TEo[i] = c.TEp[i];
        }

        // Predictor.
        self.interact()?;
        self.correct();
        if self.c.ivar_dt == 1 {
            self.variable_time_step();
            self.ddt_p = self.c.dt_new;
        }

        let eos = self.opt.eos;
        let dbc = self.opt.bc == crate::solver::parameters::Boundary::Dalrymple;
        let c = &mut self.c;
        let dt = c.dt;
        for i in c.nbp1 as usize..=c.np as usize {
            // Left to right from the REAL(kind_XZ) xo: each f32 term is
            // widened and added on its own.
            c.xp[i] = c.xo[i] + X::w(c.xdot[i] * dt) + X::w(2.0 * c.udot[i] * dt_sq / 3.0)
                - X::w(c.udotm1[i] * dt_sq / 6.0);
            c.zp[i] = c.zo[i] + X::w(c.zdot[i] * dt) + X::w(2.0 * c.wdot[i] * dt_sq / 3.0)
                - X::w(c.wdotm1[i] * dt_sq / 6.0);
            c.up[i] = c.uo[i] + 1.5 * c.udot[i] * dt - 0.5 * c.udotm1[i] * dt;
            c.wp[i] = c.wo[i] + 1.5 * c.wdot[i] * dt - 0.5 * c.wdotm1[i] * dt;
            c.udoto[i] = c.udot[i];
            c.wdoto[i] = c.wdot[i];
        }
        for i in c.nbp1 as usize..=c.np as usize {
            c.rhop[i] = c.rhoo[i] + 1.5 * c.rdot[i] * dt - 0.5 * c.rdotm1[i] * dt;
            c.pVol[i] = c.pm[i] / c.rhop[i];
            let (p, cs) = equation_of_state(c, eos, c.rhop[i], c.TEp[i]);
            c.p[i] = p;
            c.cs[i] = cs;
            c.TEp[i] = c.TEo[i] + c.dt2 * c.TEdot[i];
            c.rdoto[i] = c.rdot[i];
        }

        // iDBC: 0 unless the dynamic boundary updates this step.
        let mut iDBC = 0;
        if dbc {
            c.nstep_DBC += 1;
            if c.nstep_DBC % c.ndt_DBCPerform == 0 {
                for i in 1..=c.nb as usize {
                    c.rhop[i] = c.rhoo[i] + 1.5 * c.rdot[i] * dt - 0.5 * c.rdotm1[i] * dt;
                    if c.rhop[i] < c.rho0 {
                        c.rhop[i] = c.rho0;
                    }
                    c.pVol[i] = c.pm[i] / c.rhop[i];
                    let (p, cs) = equation_of_state(c, eos, c.rhop[i], c.TEp[i]);
                    c.p[i] = p;
                    c.cs[i] = cs;
                    c.TEp[i] = c.TEo[i] + c.dt2 * c.TEdot[i];
                    c.rdoto[i] = c.rdot[i];
                }
                iDBC = 1;
                c.nstep_DBC = 0;
            }
        }

        // Corrector.
        self.rates()?;
        if self.c.ivar_dt == 1 {
            self.variable_time_step();
            self.ddt_c = self.c.dt_new;
        }

        let c = &mut self.c;
        for i in c.nbp1 as usize..=c.np as usize {
            c.xp[i] = c.xo[i]
                + X::w(dt * c.xdot[i])
                + X::w(c.udot[i] * dt_sq / 6.0)
                + X::w(c.udoto[i] * dt_sq / 3.0);
            c.zp[i] = c.zo[i]
                + X::w(dt * c.zdot[i])
                + X::w(c.wdot[i] * dt_sq / 6.0)
                + X::w(c.wdoto[i] * dt_sq / 3.0);
            c.up[i] = c.uo[i] + (5.0 * c.udot[i] + 8.0 * c.udoto[i] - c.udotm1[i]) * dt / 12.0;
            c.wp[i] = c.wo[i] + (5.0 * c.wdot[i] + 8.0 * c.wdoto[i] - c.wdotm1[i]) * dt / 12.0;
        }
        for i in c.nbp1 as usize..=c.np as usize {
            c.rhop[i] = c.rhoo[i] + (5.0 * c.rdot[i] + 8.0 * c.rdoto[i] - c.rdotm1[i]) * dt / 12.0;
            c.pVol[i] = c.pm[i] / c.rhop[i];
            let (p, cs) = equation_of_state(c, eos, c.rhop[i], c.TEp[i]);
            c.p[i] = p;
            c.cs[i] = cs;
            c.TEp[i] = c.TEo[i] + c.dt2 * c.TEdot[i];
        }
        if iDBC == 1 {
            for i in 1..=c.nb as usize {
                c.rhop[i] =
                    c.rhoo[i] + (5.0 * c.rdot[i] + 8.0 * c.rdoto[i] - c.rdotm1[i]) * dt / 12.0;
                if c.rhop[i] < c.rho0 {
                    c.rhop[i] = c.rho0;
                }
                c.pVol[i] = c.pm[i] / c.rhop[i];
                let (p, cs) = equation_of_state(c, eos, c.rhop[i], c.TEp[i]);
                c.p[i] = p;
                c.cs[i] = cs;
                c.TEp[i] = c.TEo[i] + c.dt2 * c.TEdot[i];
            }
        }

        self.movingObjects(1)
    }
}
