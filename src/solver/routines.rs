//! The routine choices the original's makefile fixes for each case, made
//! here from [`Options`](super::parameters::Options) at run time: which
//! `correct` and which `variable_time_step` a step calls (the plain, SPS or
//! conservative form).

use super::calculations::{correct_2D, correct_SPS, variable_time_step_2D};
use super::marching_conservative::{correct_Conservative, variable_time_step_Conservative};
use super::parameters::ViscosityKind;
use super::real::Real;
use super::Sph;

impl<X: Real> Sph<X> {
    /// `call correct`: correct_Conservative_2D in the conservative formulation,
    /// else correct_SPS_2D with the SPS viscosity, else correct_2D.
    pub fn correct(&mut self) {
        let c = &mut self.c;
        if self.opt.conservative {
            correct_Conservative(&mut c.part, &c.filter, &c.cons, &c.phys, &c.cells);
        } else if self.opt.viscosity == ViscosityKind::LaminarSps {
            correct_SPS(&mut c.part, &mut c.visc, &c.phys, &c.cells, &self.par);
        } else {
            correct_2D(&mut c.part, &c.phys, &c.cells, &self.par);
        }
    }

    /// `call variable_time_step`: variable_time_step_Conservative_2D in the
    /// conservative formulation, else variable_time_step_2D.
    pub fn variable_time_step(&mut self) {
        if self.opt.conservative {
            variable_time_step_Conservative(&mut self.c, self.opt.bc);
        } else {
            variable_time_step_2D(&mut self.c, self.opt.bc);
        }
    }
}
