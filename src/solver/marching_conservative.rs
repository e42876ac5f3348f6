//! Time marching of the conservative formulation (iRiemannSolver = 1):
//! step_symplectic_Conservative_2D, step_predictor_corrector_Conservative_2D,
//! and the routines they call, correct_Conservative_2D and
//! variable_time_step_Conservative_2D.
//!
//! The fluid state is advanced in its conservative variables: volume pVol,
//! mass Volrho, momentum Volrhou/Volrhow and total energy VolTotalE; density,
//! velocity, thermal energy and pressure are derived from them after each
//! update. Positions move with the XSPH velocity as in the other schemes.

use super::calculations::{equation_of_state, nstart_VTS, variable_time_step_with, Eos};
use super::common::{
    BoundaryNormals, Cells, Clock, Common, Conservative, Filters, Particles, Physics,
};
use super::parameters::{Boundary, EquationOfState};
use super::real::Real;
use super::Sph;
use crate::error::Result;
use crate::fortran::intrinsics::{powc32, powr32};

/// Port of correct (correct_Conservative_2D): the rates per volume to
/// rates of the particle's conservative variables, with gravity on the
/// momentum, and the XSPH position rate.
/// (Multiplication commutes bit for bit, so `*=` is the same product.)
pub fn correct_Conservative<X: Real>(
    part: &mut Particles<X>,
    filter: &Filters,
    cons: &Conservative,
    phys: &Physics,
    cells: &Cells,
) {
    for i in phys.nbp1 as usize..=phys.np as usize {
        part.aVol[i] *= filter.pVol[i];
        part.ar[i] *= filter.pVol[i];
        part.ax[i] =
            filter.pVol[i] * part.ax[i] + cons.Volrho[i] * phys.grx * (cells.iflag[i] as f32);
        part.az[i] =
            filter.pVol[i] * part.az[i] + cons.Volrho[i] * phys.grz * (cells.iflag[i] as f32);
        part.aTE[i] *= filter.pVol[i];
    }
    for i in phys.nbp1 as usize..=phys.np as usize {
        part.xdot[i] = part.up[i] + phys.xcor[i];
        part.zdot[i] = part.wp[i] + phys.zcor[i];
    }
}

/// Port of variable_time_step (variable_time_step_Conservative_2D): as
/// variable_time_step_2D, with the force taken per unit mass (the rates
/// here are momentum rates).
pub fn variable_time_step_Conservative<X: Real>(c: &mut Common<X>, bc: Boundary) {
    let nstart_VTS = nstart_VTS(bc, &c.bp, &c.phys);
    variable_time_step_with(
        c,
        nstart_VTS,
        |c, i| {
            (powc32(c.part.ax[i] - c.cons.Volrho[i] * c.phys.grx, 2)
                + powc32(c.part.az[i] - c.cons.Volrho[i] * c.phys.grz, 2))
            .sqrt()
        },
        |c, i| (powc32(c.part.ax[i], 2) + powc32(c.part.az[i], 2)).sqrt(),
        |c, k| {
            powr32(powc32(c.part.ax[k], 2) + powc32(c.part.az[k], 2), 0.25)
                / c.cons.Volrho[k].sqrt()
        },
    );
}

/// The start-of-step copies of both step routines.
fn save_old_Conservative<X: Real>(c: &mut Common<X>) {
    super::marching::save_old(c, true, true);
}

/// Half a step from the saved state with the current rates (the
/// predictor of both schemes).
fn half_step_Conservative<X: Real>(
    part: &mut Particles<X>,
    cons: &mut Conservative,
    filter: &mut Filters,
    clock: &Clock,
    phys: &Physics,
    bp: &BoundaryNormals,
    eos: EquationOfState,
) {
    for i in bp.nstart.max(1) as usize..=phys.np as usize {
        filter.pVol[i] = cons.Volo[i] + clock.dt2 * part.aVol[i];
        cons.Volrho[i] = cons.Volrhoo[i] + clock.dt2 * part.ar[i];
        part.rhop[i] = cons.Volrho[i] / filter.pVol[i];
    }
    for i in phys.nbp1 as usize..=phys.np as usize {
        part.xp[i] = part.xo[i] + X::w(clock.dt2 * part.xdot[i]);
        part.zp[i] = part.zo[i] + X::w(clock.dt2 * part.zdot[i]);
        cons.Volrhou[i] = cons.Volrhouo[i] + clock.dt2 * part.ax[i];
        cons.Volrhow[i] = cons.Volrhowo[i] + clock.dt2 * part.az[i];
        part.up[i] = cons.Volrhou[i] / cons.Volrho[i];
        part.wp[i] = cons.Volrhow[i] / cons.Volrho[i];
    }
    for i in bp.nstart.max(1) as usize..=phys.np as usize {
        cons.VolTotalE[i] = cons.VolTotalEo[i] + clock.dt2 * part.aTE[i];
        cons.TotalE[i] = cons.VolTotalE[i] / filter.pVol[i];
        part.TEp[i] = (cons.TotalE[i] / part.rhop[i])
            - 0.5 * (part.up[i] * part.up[i] + part.wp[i] * part.wp[i]);
        let (p, cs) = Eos::from_phys(phys, eos).eval(part.rhop[i], part.TEp[i]);
        part.p[i] = p;
        part.cs[i] = cs;
    }
}

impl<X: Real> Sph<X> {
    /// Port of step (step_symplectic_Conservative_2D).
    pub fn step_symplectic_Conservative(&mut self) -> Result<()> {
        self.predictor_rates()?;

        save_old_Conservative(&mut self.c);
        let c = &mut self.c;
        let (part, cons, filter) = (&mut c.part, &mut c.cons, &mut c.filter);
        half_step_Conservative(part, cons, filter, &c.clock, &c.phys, &c.bp, self.opt.eos);

        self.movingObjects(0)?;

        self.rates()?;

        // The full step: volume and mass in the implicit (exponential-like)
        // form of the symplectic scheme, momentum explicitly.
        let eos = self.opt.eos;
        let c = &mut self.c;
        let dt = c.clock.dt;
        for i in c.bp.nstart.max(1) as usize..=c.phys.np as usize {
            let epsilon_Voldot = c.part.aVol[i] / c.filter.pVol[i];
            c.filter.pVol[i] =
                c.cons.Volo[i] * (2.0 + epsilon_Voldot * dt) / (2.0 - epsilon_Voldot * dt);
            c.cons.Volrho[i] = c.cons.Volrhoo[i] * (2.0 * c.cons.Volrho[i] + c.part.ar[i] * dt)
                / (2.0 * c.cons.Volrho[i] - c.part.ar[i] * dt);
            c.part.rhop[i] = c.cons.Volrho[i] / c.filter.pVol[i];
        }
        for i in c.phys.nbp1 as usize..=c.phys.np as usize {
            c.cons.Volrhou[i] = c.cons.Volrhouo[i] + dt * c.part.ax[i];
            c.cons.Volrhow[i] = c.cons.Volrhowo[i] + dt * c.part.az[i];
            c.part.up[i] = c.cons.Volrhou[i] / c.cons.Volrho[i];
            c.part.wp[i] = c.cons.Volrhow[i] / c.cons.Volrho[i];

            c.part.xp[i] = c.part.xo[i] + X::w(c.clock.dt2 * (c.part.uo[i] + c.part.up[i]));
            c.part.zp[i] = c.part.zo[i] + X::w(c.clock.dt2 * (c.part.wo[i] + c.part.wp[i]));
        }
        for i in c.bp.nstart.max(1) as usize..=c.phys.np as usize {
            // From the mid-step energy, not the saved one (as the original).
            c.cons.VolTotalE[i] += c.clock.dt2 * c.part.aTE[i];
            c.cons.TotalE[i] = c.cons.VolTotalE[i] / c.filter.pVol[i];
            c.part.TEp[i] = c.cons.TotalE[i] / c.part.rhop[i]
                - 0.5 * (c.part.up[i] * c.part.up[i] + c.part.wp[i] * c.part.wp[i]);
            let (p, cs) = equation_of_state(c, eos, c.part.rhop[i], c.part.TEp[i]);
            c.part.p[i] = p;
            c.part.cs[i] = cs;
        }

        self.movingObjects(1)?;

        self.corrector_dt();
        Ok(())
    }

    /// Port of step (step_predictor_corrector_Conservative_2D).
    pub fn step_predictor_corrector_Conservative(&mut self) -> Result<()> {
        // Predictor.
        self.predictor_rates()?;

        save_old_Conservative(&mut self.c);
        let c = &mut self.c;
        let (part, cons, filter) = (&mut c.part, &mut c.cons, &mut c.filter);
        half_step_Conservative(part, cons, filter, &c.clock, &c.phys, &c.bp, self.opt.eos);

        self.movingObjects(0)?;

        // Corrector.
        self.rates()?;
        self.corrector_dt();

        let eos = self.opt.eos;
        let c = &mut self.c;
        for i in c.bp.nstart.max(1) as usize..=c.phys.np as usize {
            c.filter.pVol[i] = c.cons.Volo[i] + c.clock.dt2 * c.part.aVol[i];
            c.cons.Volrho[i] = c.cons.Volrhoo[i] + c.clock.dt2 * c.part.ar[i];
            c.cons.VolTotalE[i] = c.cons.VolTotalEo[i] + c.clock.dt2 * c.part.aTE[i];
        }
        for i in c.phys.nbp1 as usize..=c.phys.np as usize {
            c.part.xp[i] = c.part.xo[i] + X::w(c.clock.dt2 * c.part.xdot[i]);
            c.part.zp[i] = c.part.zo[i] + X::w(c.clock.dt2 * c.part.zdot[i]);
            c.cons.Volrhou[i] = c.cons.Volrhouo[i] + c.clock.dt2 * c.part.ax[i];
            c.cons.Volrhow[i] = c.cons.Volrhowo[i] + c.clock.dt2 * c.part.az[i];
        }
        for i in c.bp.nstart.max(1) as usize..=c.phys.np as usize {
            c.filter.pVol[i] = 2.0 * c.filter.pVol[i] - c.cons.Volo[i];
            c.cons.Volrho[i] = 2.0 * c.cons.Volrho[i] - c.cons.Volrhoo[i];
            c.part.rhop[i] = c.cons.Volrho[i] / c.filter.pVol[i];
        }
        for i in c.phys.nbp1 as usize..=c.phys.np as usize {
            c.part.xp[i] = X::w(2.0) * c.part.xp[i] - c.part.xo[i];
            c.part.zp[i] = X::w(2.0) * c.part.zp[i] - c.part.zo[i];
            c.cons.Volrhou[i] = 2.0 * c.cons.Volrhou[i] - c.cons.Volrhouo[i];
            c.cons.Volrhow[i] = 2.0 * c.cons.Volrhow[i] - c.cons.Volrhowo[i];
            c.part.up[i] = c.cons.Volrhou[i] / c.cons.Volrho[i];
            c.part.wp[i] = c.cons.Volrhow[i] / c.cons.Volrho[i];
        }
        for i in c.bp.nstart.max(1) as usize..=c.phys.np as usize {
            c.cons.VolTotalE[i] = 2.0 * c.cons.VolTotalE[i] - c.cons.VolTotalEo[i];
            c.cons.TotalE[i] = c.cons.VolTotalE[i] / c.filter.pVol[i];
            c.part.TEp[i] = c.cons.TotalE[i] / c.part.rhop[i]
                - 0.5 * (c.part.up[i] * c.part.up[i] + c.part.wp[i] * c.part.wp[i]);
            let (p, cs) = equation_of_state(c, eos, c.part.rhop[i], c.part.TEp[i]);
            c.part.p[i] = p;
            c.part.cs[i] = cs;
        }

        self.movingObjects(1)?;
        Ok(())
    }
}
