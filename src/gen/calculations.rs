//! Calculations: port of pos_veloc, pressure, correct_p_boundaries, p_boundaries.
//!
//! `ZZmax`, `XXmin` ... and `dx`, `dz` are DOUBLE PRECISION in every routine
//! of the original (the precision include declares them); densities,
//! pressures and masses are REAL(4), so each formula below widens its f32
//! sub-products to f64 exactly where the original's mixed expressions do.
#![allow(non_snake_case, clippy::too_many_arguments)]

use super::Gen;
use crate::fortran::intrinsics::{powr32, powr64};

impl Gen {
    /// Port of pos_veloc: store particle `nn` (growing the arrays as needed).
    /// The y components are accepted and dropped, as in the 2-D original.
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
        let _ = (ypos, vveloc);
        let n = nn as usize;
        let c = &mut self.c;
        c.ensure_particle(n);
        c.part.xp[n] = xpos;
        c.part.zp[n] = zpos;
        c.part.up[n] = uveloc;
        c.part.wp[n] = wveloc;
    }

    /// Port of pressure: hydrostatic density, pressure and mass of particle
    /// `nn` below the free surface `ZZmax`.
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
        let _ = dy;
        let n = nn as usize;
        let c = &mut self.c;
        c.ensure_particle(n);
        c.part.rhop[n] = hydrostatic_rho(c.phys.rho0, g, ZZmax, c.part.zp[n], c.phys.B, expont);
        c.part.p[n] = c.phys.B * (powr32(c.part.rhop[n] / c.phys.rho0, c.phys.gamma) - 1.0);
        c.part.pm[n] = ((c.phys.vnorm_mass * c.part.rhop[n]) as f64 * dx * dz) as f32;
    }

    /// Port of correct_p_boundaries: hydrostatic density for the boundary
    /// particles inside the water box, rho0 elsewhere; masses from dx*dz.
    pub fn correct_p_boundaries(
        &mut self,
        expont: f32,
        g: f32,
        XXmin: f64,
        XXmax: f64,
        YYmin: f32,
        YYmax: f32,
        ZZmin: f64,
        ZZmax: f64,
        dx: f64,
        dy: f32,
        dz: f64,
    ) {
        let _ = (YYmin, YYmax, dy);
        let dr = (dx * dz) as f32;
        let c = &mut self.c;
        c.ensure_particle(c.domain.nb.max(0) as usize);
        for nn in 1..=c.domain.nb {
            let n = nn as usize;
            if c.part.xp[n] <= XXmax
                && c.part.xp[n] >= XXmin
                && c.part.zp[n] <= ZZmax
                && c.part.zp[n] >= ZZmin
            {
                c.part.rhop[n] =
                    hydrostatic_rho(c.phys.rho0, g, ZZmax, c.part.zp[n], c.phys.B, expont);
            } else {
                c.part.rhop[n] = c.phys.rho0;
            }
            c.part.p[n] = c.phys.B * (powr32(c.part.rhop[n] / c.phys.rho0, c.phys.gamma) - 1.0);
            boundary_mass(c, nn, dr);
        }
    }

    /// Port of p_boundaries: boundary particles at rest density, zero
    /// pressure; masses from dx*dz.
    pub fn p_boundaries(&mut self, dx: f64, dy: f32, dz: f64) {
        let _ = dy;
        let dr = (dx * dz) as f32;
        let c = &mut self.c;
        c.ensure_particle(c.domain.nb.max(0) as usize);
        for nn in 1..=c.domain.nb {
            let n = nn as usize;
            c.part.rhop[n] = c.phys.rho0;
            c.part.p[n] = 0.0;
            boundary_mass(c, nn, dr);
        }
    }
}

/// `rho0*(1.0+rho0*g*(ZZmax-z)/B)**expont`: the f32 product `rho0*g` widens
/// into the f64 depth term, and the power is taken in double precision.
fn hydrostatic_rho(rho0: f32, g: f32, ZZmax: f64, z: f64, B: f32, expont: f32) -> f32 {
    let base = 1.0f32 as f64 + (rho0 * g) as f64 * (ZZmax - z) / B as f64;
    (rho0 as f64 * powr64(base, expont as f64)) as f32
}

/// Mass of boundary particle `nn`: a full cell for repulsive boundaries and
/// for the single layer of floating-body faces, half a cell for the double
/// layer of Dalrymple boundaries. Other boundary types keep their mass.
fn boundary_mass(c: &mut super::common::Common, nn: i32, dr: f32) {
    let n = nn as usize;
    if c.normals.iBC == 1 {
        c.part.pm[n] = c.part.rhop[n] * dr;
    } else if c.normals.iBC == 2 {
        if nn > c.moving.nbfm {
            c.part.pm[n] = c.part.rhop[n] * dr;
        } else {
            c.part.pm[n] = 0.5 * c.part.rhop[n] * dr;
        }
    }
}
