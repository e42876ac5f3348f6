//! Calculations: port of pos_veloc, pressure, correct_p_boundaries, p_boundaries.
#![allow(non_snake_case, clippy::too_many_arguments)]

use super::Gen;
use crate::error::Result;

impl Gen {
    /// Port of pos_veloc: store particle `nn` (growing the arrays as needed).
    pub fn pos_veloc(
        &mut self,
        nn: i32,
        xpos: f64,
        ypos: f32,
        zpos: f64,
        uveloc: f32,
        vveloc: f32,
        wveloc: f32,
    ) {
        let _ = (nn, xpos, ypos, zpos, uveloc, vveloc, wveloc);
        todo!("pos_veloc")
    }

    /// Port of pressure: hydrostatic pressure and density of particle `nn`.
    pub fn pressure(
        &mut self,
        nn: i32,
        ZZmax: f64,
        dx: f64,
        dy: f32,
        dz: f64,
        expont: f32,
        g: f32,
    ) {
        let _ = (nn, ZZmax, dx, dy, dz, expont, g);
        todo!("pressure")
    }
}
