//! Port of step_verlet_2D: the leapfrog Verlet scheme (Verlet 1967) with a
//! forward-Euler step every ndt_VerletPerform steps to keep the odd and
//! even solutions together.

use super::calculations::equation_of_state;
use super::real::Real;
use super::Sph;
use crate::error::Result;
use crate::fortran::intrinsics::int32;
use crate::fortran::listwrite::Item;

impl<X: Real> Sph<X> {
    /// Port of step_verlet_2D. Unlike the other schemes it announces a
    /// whole thousandth of time on the screen only, and it never sets dt2
    /// (so floating bodies move with the dt2 left in COMMON, zero in a
    /// Verlet run, as in the original).
    pub fn step_verlet(&mut self) -> Result<()> {
        let t = self.c.time * 1.0 / 1000.0;
        if t == int32(t) as f32 {
            let time = self.c.time;
            self.io
                .say(&[Item::S("In step:   time = "), Item::R4(time)]);
        }

        self.rates()?;
        if self.c.ivar_dt == 1 {
            self.variable_time_step();
            self.c.dt = self.c.dt_new;
        }

        let eos = self.opt.eos;
        let c = &mut self.c;
        let dtsq_05 = 0.5 * c.dt * c.dt;
        let two_dt = 2.0 * c.dt;
        for i in c.nstart.max(1) as usize..=c.np as usize {
            c.um1[i] = c.uo[i];
            c.wm1[i] = c.wo[i];
            c.xo[i] = c.xp[i];
            c.zo[i] = c.zp[i];
            c.uo[i] = c.up[i];
            c.wo[i] = c.wp[i];
            c.rhom1[i] = c.rhoo[i];
            c.rhoo[i] = c.rhop[i];
            c.TEm1[i] = c.TEo[i];
            c.TEo[i] = c.TEp[i];
        }

        c.nstep_verlet += 1;
        let mut imix = 0;
        // (ndt_VerletPerform = 0 is refused by getdata.)
        if c.nstep_verlet % c.ndt_VerletPerform == 0 {
            imix = 1;
            c.nstep_verlet = 0;
        }

        let dt = c.dt;
        for i in c.nbp1 as usize..=c.np as usize {
            c.xp[i] = c.xo[i] + X::w(c.xdot[i] * dt) + X::w(c.udot[i] * dtsq_05);
            c.zp[i] = c.zo[i] + X::w(c.zdot[i] * dt) + X::w(c.wdot[i] * dtsq_05);
            if imix == 0 {
                c.up[i] = c.um1[i] + two_dt * c.udot[i];
                c.wp[i] = c.wm1[i] + two_dt * c.wdot[i];
            } else {
                c.up[i] = c.uo[i] + c.udot[i] * dt;
                c.wp[i] = c.wo[i] + c.wdot[i] * dt;
            }
        }

        for i in c.nstart.max(1) as usize..=c.np as usize {
            if imix == 0 {
                c.rhop[i] = c.rhom1[i] + two_dt * c.rdot[i];
                c.pVol[i] = c.pm[i] / c.rhop[i];
                c.TEp[i] = c.TEm1[i] + two_dt * c.TEdot[i];
            } else {
                c.rhop[i] = c.rhoo[i] + dt * c.rdot[i];
                c.pVol[i] = c.pm[i] / c.rhop[i];
                c.TEp[i] = c.TEo[i] + dt * c.TEdot[i];
            }
            let (p, cs) = equation_of_state(c, eos, c.rhop[i], c.TEp[i]);
            c.p[i] = p;
            c.cs[i] = cs;
        }

        self.movingObjects(1)
    }
}
