//! Time marching: the `step` routine of the chosen scheme
//! (step_predictor_corrector_2D here; the other schemes are selected here
//! too).

use super::common::Common;
use super::parameters::TimeStepping;
use super::real::Real;
use super::Sph;
use crate::error::Result;
use crate::fortran::intrinsics::{fmin, int32};
use crate::fortran::listwrite::Item;

impl<X: Real> Sph<X> {
    /// `call step`.
    pub fn step(&mut self) -> Result<()> {
        if self.opt.conservative {
            // Options::select admits only these two schemes here.
            return match self.opt.stepping {
                TimeStepping::Symplectic => self.step_symplectic_Conservative(),
                _ => self.step_predictor_corrector_Conservative(),
            };
        }
        match self.opt.stepping {
            TimeStepping::PredictorCorrector => self.step_predictor_corrector(),
            TimeStepping::Symplectic => self.step_symplectic(),
            TimeStepping::Verlet => self.step_verlet(),
            TimeStepping::Beeman => self.step_beeman(),
        }
    }

    /// The neighbour lists for the current positions (the block every step
    /// routine starts its half steps with).
    pub fn rebuild_lists(&mut self) -> Result<()> {
        self.check_limits_2D()?;
        self.ini_divide(2);
        self.divide(self.c.nbp1, self.c.np, 2)?;
        if self.c.iopt_movingObject == 1 {
            self.recover_list();
            self.divide(self.c.nbfp1, self.c.nb, 1)?;
        }
        Ok(())
    }

    /// Lists, pair sweep and `correct`: the rates at the current state (the
    /// block each half step of every scheme starts with).
    pub fn rates(&mut self) -> Result<()> {
        self.rebuild_lists()?;
        self.ac()?;
        self.correct();
        Ok(())
    }

    /// The start of the predictor-corrector and symplectic steps (plain and
    /// conservative): dt2, the banner, the rates, and the first time-step
    /// estimate ddt_p.
    pub fn predictor_rates(&mut self) -> Result<()> {
        self.c.dt2 = 0.5 * self.c.dt;
        self.step_banner()?;
        self.rates()?;
        if self.c.ivar_dt == 1 {
            self.variable_time_step();
            self.ddt_p = self.c.dt_new;
        }
        Ok(())
    }

    /// The second time-step estimate ddt_c and the dt of the next step,
    /// the smaller of the two.
    pub fn corrector_dt(&mut self) {
        if self.c.ivar_dt == 1 {
            self.variable_time_step();
            self.ddt_c = self.c.dt_new;
            self.c.dt = fmin(self.ddt_p, self.ddt_c);
        }
    }

    /// The "In step" line printed when time/1000 is a whole number (in
    /// practice at time 0).
    pub fn step_banner(&mut self) -> Result<()> {
        let t = self.c.time * 1.0 / 1000.0;
        if t == int32(t) as f32 {
            let (time, itime) = (self.c.time, self.c.itime);
            self.io.both(&[
                Item::S("In step:   time = "),
                Item::R4(time),
                Item::S(" itime = "),
                Item::I(itime),
            ])?;
        }
        Ok(())
    }

    /// Port of step_predictor_corrector_2D.
    pub fn step_predictor_corrector(&mut self) -> Result<()> {
        // Predictor.
        self.predictor_rates()?;

        let dbc = self.opt.bc == crate::solver::parameters::Boundary::Dalrymple;
        let c = &mut self.c;
        super::marching::save_old(c, false);

        let eos = self.opt.eos;
        for i in c.nbp1 as usize..=c.np as usize {
            c.rhop[i] = c.rhoo[i] + c.dt2 * c.rdot[i];
            c.pVol[i] = c.pm[i] / c.rhop[i];
            c.TEp[i] = c.TEo[i] + c.dt2 * c.TEdot[i];
            let (p, cs) = super::calculations::equation_of_state(c, eos, c.rhop[i], c.TEp[i]);
            c.p[i] = p;
            c.cs[i] = cs;
        }

        // iDBC is set only for the dynamic boundary; 0 otherwise (see
        // PORTING.md: an uninitialised slot that reads 0).
        let mut iDBC = 0;
        if dbc {
            c.nstep_DBC += 1;
            iDBC = 0;
            if c.nstep_DBC % c.ndt_DBCPerform == 0 {
                for i in 1..=c.nb as usize {
                    c.rhop[i] = c.rhoo[i] + c.dt2 * c.rdot[i];
                    if c.rhop[i] < c.rho0 {
                        c.rhop[i] = c.rho0;
                    }
                    c.pVol[i] = c.pm[i] / c.rhop[i];
                    c.TEp[i] = c.TEo[i] + c.dt2 * c.TEdot[i];
                    let (p, cs) =
                        super::calculations::equation_of_state(c, eos, c.rhop[i], c.TEp[i]);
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

        // Corrector.
        self.rates()?;

        self.corrector_dt();

        let c = &mut self.c;
        for i in c.nbp1 as usize..=c.np as usize {
            c.rhop[i] = c.rhoo[i] + c.dt2 * c.rdot[i];
            c.TEp[i] = c.TEo[i] + c.dt2 * c.TEdot[i];
        }
        if iDBC == 1 {
            for i in 1..=c.nb as usize {
                c.rhop[i] = c.rhoo[i] + c.dt2 * c.rdot[i];
                if c.rhop[i] < c.rho0 {
                    c.rhop[i] = c.rho0;
                }
                c.TEp[i] = c.TEo[i] + c.dt2 * c.TEdot[i];
            }
        }
        for i in c.nbp1 as usize..=c.np as usize {
            c.xp[i] = c.xo[i] + X::w(c.dt2 * c.xdot[i]);
            c.zp[i] = c.zo[i] + X::w(c.dt2 * c.zdot[i]);
            c.up[i] = c.uo[i] + c.dt2 * c.udot[i];
            c.wp[i] = c.wo[i] + c.dt2 * c.wdot[i];
        }

        for i in c.nbp1 as usize..=c.np as usize {
            c.rhop[i] = 2.0 * c.rhop[i] - c.rhoo[i];
            c.pVol[i] = c.pm[i] / c.rhop[i];
            c.TEp[i] = 2.0 * c.TEp[i] - c.TEo[i];
            let (p, cs) = super::calculations::equation_of_state(c, eos, c.rhop[i], c.TEp[i]);
            c.p[i] = p;
            c.cs[i] = cs;
        }
        if iDBC == 1 {
            for i in 1..=c.nb as usize {
                c.rhop[i] = 2.0 * c.rhop[i] - c.rhoo[i];
                if c.rhop[i] < c.rho0 {
                    c.rhop[i] = c.rho0;
                }
                c.pVol[i] = c.pm[i] / c.rhop[i];
                c.TEp[i] = 2.0 * c.TEp[i] - c.TEo[i];
                let (p, cs) = super::calculations::equation_of_state(c, eos, c.rhop[i], c.TEp[i]);
                c.p[i] = p;
                c.cs[i] = cs;
            }
        }
        for i in c.nbp1 as usize..=c.np as usize {
            c.xp[i] = X::w(2.0) * c.xp[i] - c.xo[i];
            c.zp[i] = X::w(2.0) * c.zp[i] - c.zo[i];
            c.up[i] = 2.0 * c.up[i] - c.uo[i];
            c.wp[i] = 2.0 * c.wp[i] - c.wo[i];
        }

        self.movingObjects(1)?;
        Ok(())
    }
}

/// The start-of-step copies of the predictor-corrector and symplectic
/// schemes (xo = xp, ..., for particles nstart..np; `conservative`: the
/// volume-weighted conserved variables too), array by array (a single loop
/// over all the arrays at once was several times slower).
pub fn save_old<X: Real>(c: &mut Common<X>, conservative: bool) {
    let (lo, hi) = (c.nstart.max(1) as usize, c.np as usize);
    if hi < lo {
        return;
    }
    let r = lo..hi + 1;
    macro_rules! keep {
        ($($now:ident => $old:ident),+) => {
            $( (*c.$old)[r.clone()].copy_from_slice(&(*c.$now)[r.clone()]); )+
        };
    }
    keep!(xp => xo, zp => zo, up => uo, wp => wo, p => po, rhop => rhoo, TEp => TEo);
    if conservative {
        keep!(pVol => Volo, Volrho => Volrhoo, Volrhou => Volrhouo, Volrhow => Volrhowo, VolTotalE => VolTotalEo);
    }
}
