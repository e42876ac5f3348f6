//! Port of correct_SPS_2D: correct_2D plus the sub-particle-scale stresses
//! (Smagorinsky eddy viscosity with Blin et al.'s isotropic part) that
//! viscosity_laminar+SPS_2D uses in the next sweep.
#![allow(non_snake_case)]

use super::real::Real;
use super::Sph;

impl<X: Real> Sph<X> {
    /// Port of correct_SPS_2D (`correct` when i_viscos = 3).
    pub fn correct_SPS(&mut self) {
        let c = &mut self.c;
        for i in c.nbp1 as usize..=c.np as usize {
            c.udot[i] += c.grx * (c.iflag[i] as f32);
            c.wdot[i] += c.grz * (c.iflag[i] as f32);
        }
        for i in c.nbp1 as usize..=c.np as usize {
            c.xdot[i] = c.up[i] + c.xcor[i];
            c.zdot[i] = c.wp[i] + c.zcor[i];
        }
        for i in c.nbp1 as usize..=c.np as usize {
            let dudx = c.dudx_CSPH[i];
            let dwdz = c.dwdz_CSPH[i];
            let shear = c.dudz_CSPH[i] + c.dwdx_CSPH[i];
            let Prr = 2.0 * (dudx * dudx + dwdz * dwdz) + shear * shear;
            let visc_SPS = c.Smag * Prr.sqrt();
            let div_u = dudx + dwdz;
            let sps_k = c.twoThirds * visc_SPS * div_u;
            let sps_Blin_etal = c.blin_const * Prr;
            let tau_xx = 2.0 * visc_SPS * dudx - sps_k - sps_Blin_etal;
            let tau_xz = visc_SPS * (c.dudz_CSPH[i] + c.dwdx_CSPH[i]);
            let tau_zz = 2.0 * visc_SPS * dwdz - sps_k - sps_Blin_etal;
            let uno_rho2 = 1.0 / c.rhop[i];
            c.tau_xx_uno_rho2[i] = tau_xx * uno_rho2;
            c.tau_xz_uno_rho2[i] = tau_xz * uno_rho2;
            c.tau_zz_uno_rho2[i] = tau_zz * uno_rho2;
            if visc_SPS > c.visc_SPS_max {
                c.visc_SPS_max = visc_SPS;
            }
        }
    }
}
