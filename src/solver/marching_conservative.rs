//! Time marching of the conservative formulation (iRiemannSolver = 1):
//! step_symplectic_Conservative_2D, step_predictor_corrector_Conservative_2D,
//! and the routines they call, correct_Conservative_2D and
//! variable_time_step_Conservative_2D.
//!
//! The fluid state is advanced in its conservative variables: volume pVol,
//! mass Volrho, momentum Volrhou/Volrhow and total energy VolTotalE; density,
//! velocity, thermal energy and pressure are derived from them after each
//! update. Positions move with the XSPH velocity as in the other schemes.

use super::calculations::{equation_of_state, variable_time_step_with};
use super::real::Real;
use super::Sph;
use crate::error::Result;
use crate::fortran::intrinsics::{powc32, powr32};

impl<X: Real> Sph<X> {
    /// Port of correct (correct_Conservative_2D): the rates per volume to
    /// rates of the particle's conservative variables, with gravity on the
    /// momentum, and the XSPH position rate.
    /// (Multiplication commutes bit for bit, so `*=` is the same product.)
    pub fn correct_Conservative(&mut self) {
        let c = &mut self.c;
        for i in c.nbp1 as usize..=c.np as usize {
            c.aVol[i] *= c.pVol[i];
            c.ar[i] *= c.pVol[i];
            c.ax[i] = c.pVol[i] * c.ax[i] + c.Volrho[i] * c.grx * (c.iflag[i] as f32);
            c.az[i] = c.pVol[i] * c.az[i] + c.Volrho[i] * c.grz * (c.iflag[i] as f32);
            c.aTE[i] *= c.pVol[i];
        }
        for i in c.nbp1 as usize..=c.np as usize {
            c.xdot[i] = c.up[i] + c.xcor[i];
            c.zdot[i] = c.wp[i] + c.zcor[i];
        }
    }

    /// Port of variable_time_step (variable_time_step_Conservative_2D): as
    /// variable_time_step_2D, with the force taken per unit mass (the rates
    /// here are momentum rates).
    pub fn variable_time_step_Conservative(&mut self) {
        let nstart_VTS = self.nstart_VTS();
        variable_time_step_with(
            &mut self.c,
            nstart_VTS,
            |c, i| {
                (powc32(c.ax[i] - c.Volrho[i] * c.grx, 2)
                    + powc32(c.az[i] - c.Volrho[i] * c.grz, 2))
                .sqrt()
            },
            |c, i| (powc32(c.ax[i], 2) + powc32(c.az[i], 2)).sqrt(),
            |c, k| powr32(powc32(c.ax[k], 2) + powc32(c.az[k], 2), 0.25) / c.Volrho[k].sqrt(),
        );
    }

    /// The start-of-step copies of both step routines.
    fn save_old_Conservative(&mut self) {
        let c = &mut self.c;
        super::marching::save_old(c, true);
    }

    /// Half a step from the saved state with the current rates (the
    /// predictor of both schemes).
    fn half_step_Conservative(&mut self) {
        let eos = self.opt.eos;
        let c = &mut self.c;
        for i in c.nstart.max(1) as usize..=c.np as usize {
            c.pVol[i] = c.Volo[i] + c.dt2 * c.aVol[i];
            c.Volrho[i] = c.Volrhoo[i] + c.dt2 * c.ar[i];
            c.rhop[i] = c.Volrho[i] / c.pVol[i];
        }
        for i in c.nbp1 as usize..=c.np as usize {
            c.xp[i] = c.xo[i] + X::w(c.dt2 * c.xdot[i]);
            c.zp[i] = c.zo[i] + X::w(c.dt2 * c.zdot[i]);
            c.Volrhou[i] = c.Volrhouo[i] + c.dt2 * c.ax[i];
            c.Volrhow[i] = c.Volrhowo[i] + c.dt2 * c.az[i];
            c.up[i] = c.Volrhou[i] / c.Volrho[i];
            c.wp[i] = c.Volrhow[i] / c.Volrho[i];
        }
        for i in c.nstart.max(1) as usize..=c.np as usize {
            c.VolTotalE[i] = c.VolTotalEo[i] + c.dt2 * c.aTE[i];
            c.TotalE[i] = c.VolTotalE[i] / c.pVol[i];
            c.TEp[i] = (c.TotalE[i] / c.rhop[i]) - 0.5 * (c.up[i] * c.up[i] + c.wp[i] * c.wp[i]);
            let (p, cs) = equation_of_state(c, eos, c.rhop[i], c.TEp[i]);
            c.p[i] = p;
            c.cs[i] = cs;
        }
    }

    /// Port of step (step_symplectic_Conservative_2D).
    pub fn step_symplectic_Conservative(&mut self) -> Result<()> {
        self.predictor_rates()?;

        self.save_old_Conservative();
        self.half_step_Conservative();

        self.movingObjects(0)?;

        self.rates()?;

        // The full step: volume and mass in the implicit (exponential-like)
        // form of the symplectic scheme, momentum explicitly.
        let eos = self.opt.eos;
        let c = &mut self.c;
        let dt = c.dt;
        for i in c.nstart.max(1) as usize..=c.np as usize {
            let epsilon_Voldot = c.aVol[i] / c.pVol[i];
            c.pVol[i] = c.Volo[i] * (2.0 + epsilon_Voldot * dt) / (2.0 - epsilon_Voldot * dt);
            c.Volrho[i] = c.Volrhoo[i] * (2.0 * c.Volrho[i] + c.ar[i] * dt)
                / (2.0 * c.Volrho[i] - c.ar[i] * dt);
            c.rhop[i] = c.Volrho[i] / c.pVol[i];
        }
        for i in c.nbp1 as usize..=c.np as usize {
            c.Volrhou[i] = c.Volrhouo[i] + dt * c.ax[i];
            c.Volrhow[i] = c.Volrhowo[i] + dt * c.az[i];
            c.up[i] = c.Volrhou[i] / c.Volrho[i];
            c.wp[i] = c.Volrhow[i] / c.Volrho[i];

            c.xp[i] = c.xo[i] + X::w(c.dt2 * (c.uo[i] + c.up[i]));
            c.zp[i] = c.zo[i] + X::w(c.dt2 * (c.wo[i] + c.wp[i]));
        }
        for i in c.nstart.max(1) as usize..=c.np as usize {
            // From the mid-step energy, not the saved one (as the original).
            c.VolTotalE[i] += c.dt2 * c.aTE[i];
            c.TotalE[i] = c.VolTotalE[i] / c.pVol[i];
            c.TEp[i] = c.TotalE[i] / c.rhop[i] - 0.5 * (c.up[i] * c.up[i] + c.wp[i] * c.wp[i]);
            let (p, cs) = equation_of_state(c, eos, c.rhop[i], c.TEp[i]);
            c.p[i] = p;
            c.cs[i] = cs;
        }

        self.movingObjects(1)?;

        self.corrector_dt();
        Ok(())
    }

    /// Port of step (step_predictor_corrector_Conservative_2D).
    pub fn step_predictor_corrector_Conservative(&mut self) -> Result<()> {
        // Predictor.
        self.predictor_rates()?;

        self.save_old_Conservative();
        self.half_step_Conservative();

        self.movingObjects(0)?;

        // Corrector.
        self.rates()?;
        self.corrector_dt();

        let eos = self.opt.eos;
        let c = &mut self.c;
        for i in c.nstart.max(1) as usize..=c.np as usize {
            c.pVol[i] = c.Volo[i] + c.dt2 * c.aVol[i];
            c.Volrho[i] = c.Volrhoo[i] + c.dt2 * c.ar[i];
            c.VolTotalE[i] = c.VolTotalEo[i] + c.dt2 * c.aTE[i];
        }
        for i in c.nbp1 as usize..=c.np as usize {
            c.xp[i] = c.xo[i] + X::w(c.dt2 * c.xdot[i]);
            c.zp[i] = c.zo[i] + X::w(c.dt2 * c.zdot[i]);
            c.Volrhou[i] = c.Volrhouo[i] + c.dt2 * c.ax[i];
            c.Volrhow[i] = c.Volrhowo[i] + c.dt2 * c.az[i];
        }
        for i in c.nstart.max(1) as usize..=c.np as usize {
            c.pVol[i] = 2.0 * c.pVol[i] - c.Volo[i];
            c.Volrho[i] = 2.0 * c.Volrho[i] - c.Volrhoo[i];
            c.rhop[i] = c.Volrho[i] / c.pVol[i];
        }
        for i in c.nbp1 as usize..=c.np as usize {
            c.xp[i] = X::w(2.0) * c.xp[i] - c.xo[i];
            c.zp[i] = X::w(2.0) * c.zp[i] - c.zo[i];
            c.Volrhou[i] = 2.0 * c.Volrhou[i] - c.Volrhouo[i];
            c.Volrhow[i] = 2.0 * c.Volrhow[i] - c.Volrhowo[i];
            c.up[i] = c.Volrhou[i] / c.Volrho[i];
            c.wp[i] = c.Volrhow[i] / c.Volrho[i];
        }
        for i in c.nstart.max(1) as usize..=c.np as usize {
            c.VolTotalE[i] = 2.0 * c.VolTotalE[i] - c.VolTotalEo[i];
            c.TotalE[i] = c.VolTotalE[i] / c.pVol[i];
            c.TEp[i] = c.TotalE[i] / c.rhop[i] - 0.5 * (c.up[i] * c.up[i] + c.wp[i] * c.wp[i]);
            let (p, cs) = equation_of_state(c, eos, c.rhop[i], c.TEp[i]);
            c.p[i] = p;
            c.cs[i] = cs;
        }

        self.movingObjects(1)?;
        Ok(())
    }
}
