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
        let t = self.c.clock.time * 1.0 / 1000.0;
        if t == int32(t) as f32 {
            let time = self.c.clock.time;
            self.io
                .say(&[Item::S("In step:   time = "), Item::R4(time)]);
        }

        self.rates()?;
        if self.c.clock.ivar_dt == 1 {
            self.variable_time_step();
            self.c.clock.dt = self.c.clock.dt_new;
        }

        let eos = self.opt.eos;
        let c = &mut self.c;
        let dtsq_05 = 0.5 * c.clock.dt * c.clock.dt;
        let two_dt = 2.0 * c.clock.dt;
        for i in c.bp.nstart.max(1) as usize..=c.phys.np as usize {
            c.march.um1[i] = c.part.uo[i];
            c.march.wm1[i] = c.part.wo[i];
            c.part.xo[i] = c.part.xp[i];
            c.part.zo[i] = c.part.zp[i];
            c.part.uo[i] = c.part.up[i];
            c.part.wo[i] = c.part.wp[i];
            c.march.rhom1[i] = c.part.rhoo[i];
            c.part.rhoo[i] = c.part.rhop[i];
            c.march.TEm1[i] = c.part.TEo[i];
            c.part.TEo[i] = c.part.TEp[i];
        }

        c.march.nstep_verlet += 1;
        let mut imix = 0;
        // (ndt_VerletPerform = 0 is refused by getdata.)
        if c.march.nstep_verlet % c.march.ndt_VerletPerform == 0 {
            imix = 1;
            c.march.nstep_verlet = 0;
        }

        let dt = c.clock.dt;
        for i in c.phys.nbp1 as usize..=c.phys.np as usize {
            c.part.xp[i] =
                c.part.xo[i] + X::w(c.part.xdot[i] * dt) + X::w(c.part.udot[i] * dtsq_05);
            c.part.zp[i] =
                c.part.zo[i] + X::w(c.part.zdot[i] * dt) + X::w(c.part.wdot[i] * dtsq_05);
            if imix == 0 {
                c.part.up[i] = c.march.um1[i] + two_dt * c.part.udot[i];
                c.part.wp[i] = c.march.wm1[i] + two_dt * c.part.wdot[i];
            } else {
                c.part.up[i] = c.part.uo[i] + c.part.udot[i] * dt;
                c.part.wp[i] = c.part.wo[i] + c.part.wdot[i] * dt;
            }
        }

        for i in c.bp.nstart.max(1) as usize..=c.phys.np as usize {
            if imix == 0 {
                c.part.rhop[i] = c.march.rhom1[i] + two_dt * c.part.rdot[i];
                c.filter.pVol[i] = c.part.pm[i] / c.part.rhop[i];
                c.part.TEp[i] = c.march.TEm1[i] + two_dt * c.part.TEdot[i];
            } else {
                c.part.rhop[i] = c.part.rhoo[i] + dt * c.part.rdot[i];
                c.filter.pVol[i] = c.part.pm[i] / c.part.rhop[i];
                c.part.TEp[i] = c.part.TEo[i] + dt * c.part.TEdot[i];
            }
            let (p, cs) = equation_of_state(c, eos, c.part.rhop[i], c.part.TEp[i]);
            c.part.p[i] = p;
            c.part.cs[i] = cs;
        }

        self.movingObjects(1)
    }
}
