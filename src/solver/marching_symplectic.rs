//! Port of step_symplectic_2D: the symplectic position-Verlet scheme
//! (Leimkuhler 1996) with the density from its exact exponential form
//! (Monaghan 2005): half a step with the accelerations at the start, the
//! accelerations at the midpoint, then the full step.

use super::calculations::equation_of_state;
use super::real::Real;
use super::Sph;
use crate::error::Result;

impl<X: Real> Sph<X> {
    /// Port of step_symplectic_2D.
    pub fn step_symplectic(&mut self) -> Result<()> {
        // First half step.
        self.predictor_rates()?;

        let eos = self.opt.eos;
        let dbc = self.opt.bc == crate::solver::parameters::Boundary::Dalrymple;
        let c = &mut self.c;
        super::marching::save_old(c, false);
        for i in c.nbp1 as usize..=c.np as usize {
            c.rhop[i] = c.rhoo[i] + c.dt2 * c.rdot[i];
            c.pVol[i] = c.pm[i] / c.rhop[i];
            c.TEp[i] = c.TEo[i] + c.dt2 * c.TEdot[i];
            let (p, cs) = equation_of_state(c, eos, c.rhop[i], c.TEp[i]);
            c.p[i] = p;
            c.cs[i] = cs;
        }

        // iDBC: 0 unless the dynamic boundary updates this step (see
        // PORTING.md on the uninitialised slot).
        let mut iDBC = 0;
        if dbc {
            c.nstep_DBC += 1;
            if c.nstep_DBC % c.ndt_DBCPerform == 0 {
                for i in 1..=c.nb as usize {
                    c.rhop[i] = c.rhoo[i] + c.dt2 * c.rdot[i];
                    if c.rhop[i] < c.rho0 {
                        c.rhop[i] = c.rho0;
                    }
                    c.pVol[i] = c.pm[i] / c.rhop[i];
                    c.TEp[i] = c.TEo[i] + c.dt2 * c.TEdot[i];
                    let (p, cs) = equation_of_state(c, eos, c.rhop[i], c.TEp[i]);
                    c.p[i] = p;
                    c.cs[i] = cs;
                }
                iDBC = 1;
                c.nstep_DBC = 0;
            }
        }

        for i in c.nbp1 as usize..=c.np as usize {
            c.xp[i] = c.xo[i] + X::w(c.dt2 * c.xdot[i]);
            c.zp[i] = c.zo[i] + X::w(c.dt2 * c.zdot[i]);
            c.up[i] = c.uo[i] + c.dt2 * c.udot[i];
            c.wp[i] = c.wo[i] + c.dt2 * c.wdot[i];
        }

        self.movingObjects(0)?;

        // Accelerations at the midpoint.
        self.rates()?;

        // Full step.
        let c = &mut self.c;
        for i in c.nbp1 as usize..=c.np as usize {
            let epsilon_rdot = -c.rdot[i] / c.rhop[i];
            c.rhop[i] = c.rhoo[i] * (2.0 - epsilon_rdot * c.dt) / (2.0 + epsilon_rdot * c.dt);
            c.pVol[i] = c.pm[i] / c.rhop[i];
            c.TEp[i] += c.dt2 * c.TEdot[i];
            let (p, cs) = equation_of_state(c, eos, c.rhop[i], c.TEp[i]);
            c.p[i] = p;
            c.cs[i] = cs;
        }
        if iDBC == 1 {
            for i in 1..=c.nb as usize {
                let epsilon_rdot = -c.rdot[i] / c.rhop[i];
                c.rhop[i] = c.rhoo[i] * (2.0 - epsilon_rdot * c.dt) / (2.0 + epsilon_rdot * c.dt);
                if c.rhop[i] < c.rho0 {
                    c.rhop[i] = c.rho0;
                }
                c.pVol[i] = c.pm[i] / c.rhop[i];
                c.TEp[i] += c.dt2 * c.TEdot[i];
                let (p, cs) = equation_of_state(c, eos, c.rhop[i], c.TEp[i]);
                c.p[i] = p;
                c.cs[i] = cs;
            }
        }
        for i in c.nbp1 as usize..=c.np as usize {
            c.up[i] = c.uo[i] + c.dt * c.udot[i];
            c.wp[i] = c.wo[i] + c.dt * c.wdot[i];
            c.xp[i] = c.xo[i] + X::w(c.dt2 * (c.uo[i] + c.up[i]));
            c.zp[i] = c.zo[i] + X::w(c.dt2 * (c.wo[i] + c.wp[i]));
        }

        self.movingObjects(1)?;

        self.corrector_dt();
        Ok(())
    }
}
