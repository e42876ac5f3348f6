//! The parts of the solver's state that are per-particle arrays beyond the
//! positions: the conservative variables, the viscous stresses and gradients,
//! the older steps' values, the filters and the walls' normals (and the
//! particles themselves); each allocates its arrays.
#![allow(non_snake_case)]

use super::PArr;
use crate::solver::real::Real;

/// The particles: positions, velocities, densities and pressures now, at the
/// step before, their rates and the accelerations: `/ccloc/`, `/ccloc2/`,
/// `/ccold/`, `/cdot/`, `/newac/` (31 variables).
#[derive(Debug, Clone, Default, serde::Serialize, serde::Deserialize)]
#[serde(bound = "")]
pub struct Particles<X: Real> {
    // /ccloc/
    pub xp: PArr<X>,
    pub zp: PArr<X>,
    pub xo: PArr<X>,
    pub zo: PArr<X>,
    // /ccloc2/
    pub up: PArr<f32>,
    pub wp: PArr<f32>,
    pub rhop: PArr<f32>,
    pub p: PArr<f32>,
    pub pm: PArr<f32>,
    pub cs: PArr<f32>,
    pub TEp: PArr<f32>,
    // /ccold/
    pub uo: PArr<f32>,
    pub wo: PArr<f32>,
    pub rhoo: PArr<f32>,
    pub po: PArr<f32>,
    pub pr: PArr<f32>,
    pub TEo: PArr<f32>,
    // /cdot/
    pub xdot: PArr<f32>,
    pub zdot: PArr<f32>,
    pub udot: PArr<f32>,
    pub wdot: PArr<f32>,
    pub rdot: PArr<f32>,
    pub TEdot: PArr<f32>,
    // /newac/, /newac2/
    pub ax: PArr<f32>,
    pub az: PArr<f32>,
    pub ar: PArr<f32>,
    pub ux: PArr<f32>,
    pub wx: PArr<f32>,
    pub zx: PArr<f32>,
    pub aTE: PArr<f32>,
    pub aVol: PArr<f32>,
}

/// The conservative formulation's volume-weighted variables and the Riemann
/// solver's options: `/cdot2/`, `/Riemann/` (17 variables).
#[derive(Debug, Clone, Default, serde::Serialize, serde::Deserialize)]
pub struct Conservative {
    // /cdot2/ (conservative formulation)
    pub Volrudot: PArr<f32>,
    pub Volrwdot: PArr<f32>,
    pub Volrdot: PArr<f32>,
    pub VolrTotalEdot: PArr<f32>,
    pub Volrhou: PArr<f32>,
    pub Volrhow: PArr<f32>,
    pub Volrho: PArr<f32>,
    pub VolTotalE: PArr<f32>,
    pub Volrhoo: PArr<f32>,
    pub Volrhouo: PArr<f32>,
    pub Volrhowo: PArr<f32>,
    pub VolTotalEo: PArr<f32>,
    pub Volo: PArr<f32>,
    pub TotalE: PArr<f32>,
    // /Riemann/
    pub iRiemannSolver: i32,
    pub iTVD: i32,
    pub beta_lim: f32,
}

/// The sub-particle-scale stresses, the corrected (CSPH) gradients and the
/// vorticity: `/SPS/`, `/vorticity/`, `/CSPH/`, `/CSPHo/` (42 variables).
#[derive(Debug, Clone, Default, serde::Serialize, serde::Deserialize)]
pub struct Viscous {
    // /SPS/
    pub twoThirds: f32,
    pub blin_const: f32,
    pub Smag: f32,
    pub dp: f32,
    pub dpx: f32,
    pub dpy: f32,
    pub dpz: f32,
    pub tau_xx_uno_rho2: PArr<f32>,
    pub tau_xz_uno_rho2: PArr<f32>,
    pub tau_zz_uno_rho2: PArr<f32>,
    pub visc_SPS_max: f32,
    // /vorticity/
    pub i_vort: i32,
    pub curl3y_a: PArr<f32>,
    pub curl3y_b: PArr<f32>,
    // /CSPH/
    pub dudx_CSPH: PArr<f32>,
    pub dudz_CSPH: PArr<f32>,
    pub dwdx_CSPH: PArr<f32>,
    pub dwdz_CSPH: PArr<f32>,
    pub drhodx_CSPH: PArr<f32>,
    pub drhodz_CSPH: PArr<f32>,
    pub dTEdx_CSPH: PArr<f32>,
    pub dTEdz_CSPH: PArr<f32>,
    pub drhoudx_CSPH: PArr<f32>,
    pub drhoudz_CSPH: PArr<f32>,
    pub drhowdx_CSPH: PArr<f32>,
    pub drhowdz_CSPH: PArr<f32>,
    pub dTotalEdx_CSPH: PArr<f32>,
    pub dTotalEdz_CSPH: PArr<f32>,
    // /CSPHo/
    pub dudx_CSPHo: PArr<f32>,
    pub dudz_CSPHo: PArr<f32>,
    pub dwdx_CSPHo: PArr<f32>,
    pub dwdz_CSPHo: PArr<f32>,
    pub drhodx_CSPHo: PArr<f32>,
    pub drhodz_CSPHo: PArr<f32>,
    pub dTEdx_CSPHo: PArr<f32>,
    pub dTEdz_CSPHo: PArr<f32>,
    pub drhoudx_CSPHo: PArr<f32>,
    pub drhoudz_CSPHo: PArr<f32>,
    pub drhowdx_CSPHo: PArr<f32>,
    pub drhowdz_CSPHo: PArr<f32>,
    pub dTotalEdx_CSPHo: PArr<f32>,
    pub dTotalEdz_CSPHo: PArr<f32>,
}

/// The Verlet and Beeman schemes' values of earlier steps: `/verlet/`,
/// `/Beeman/` (13 variables).
#[derive(Debug, Clone, Default, serde::Serialize, serde::Deserialize)]
pub struct Marching {
    // /verlet/
    pub rhom1: PArr<f32>,
    pub ndt_VerletPerform: i32,
    pub um1: PArr<f32>,
    pub wm1: PArr<f32>,
    pub dtsq: f32,
    pub TEm1: PArr<f32>,
    pub nstep_verlet: i32,
    // /Beeman/
    pub udotm1: PArr<f32>,
    pub wdotm1: PArr<f32>,
    pub udoto: PArr<f32>,
    pub wdoto: PArr<f32>,
    pub rdotm1: PArr<f32>,
    pub rdoto: PArr<f32>,
}

/// The density filters: Shepard and moving least squares: `/density_filter/`,
/// `/Shepard/`, `/MovingLeastSquares/` (13 variables).
#[derive(Debug, Clone, Default, serde::Serialize, serde::Deserialize)]
pub struct Filters {
    // /density_filter/
    pub index_tensile: i32,
    pub adh: f32,
    pub pVol: PArr<f32>,
    pub ndt_FilterPerform: i32,
    pub one_over_rhop: PArr<f32>,
    // /Shepard/
    pub nstart_Shepard: i32,
    // /MovingLeastSquares/, allocated only while the filter runs
    // ([`Filters::alloc_mls`]).
    pub nstart_MLS: i32,
    pub i_MLS_part: i32,
    pub beta0_MLS: PArr<f32>,
    pub beta1x_MLS: PArr<f32>,
    pub beta1z_MLS: PArr<f32>,
    pub rhop_sum_MLS: PArr<f32>,
    /// `A_MLS(i,1:3,1:3)`, symmetric, as its upper triangle
    /// `A_MLS[i] = [A(1,1), A(1,2), A(1,3), A(2,2), A(2,3), A(3,3)]`: the
    /// original fills the lower triangle from it just before the matrix
    /// is inverted, which the filter does on a copy (24 bytes a particle
    /// instead of 36).
    pub A_MLS: PArr<[f32; 6]>,
}

/// The repulsive-force walls' normals and the particles' pointers to their wall
/// pieces: `/BP_Normals/`, `/BP_normalInfo/`, `/BP_correctionInfo/` (13
/// variables).
#[derive(Debug, Clone, Default, serde::Serialize, serde::Deserialize)]
pub struct BoundaryNormals {
    // /BP_Normals/
    pub nstart: i32,
    pub nstart_minus1: i32,
    pub xnb: PArr<f32>,
    pub znb: PArr<f32>,
    pub xtb: PArr<f32>,
    pub ztb: PArr<f32>,
    /// `deltaptb(i,1:2)` as `deltaptb[i][0..2]`.
    pub deltaptb: PArr<[f32; 2]>,
    // /BP_normalInfo/
    /// `iBP_Pointer_Info(i,1:4)` as `iBP_Pointer_Info[i][0..4]`.
    pub iBP_Pointer_Info: PArr<[i32; 4]>,
    /// `BP_xz_Data(i,1:2)` as `BP_xz_Data[i][0..2]`.
    pub BP_xz_Data: PArr<[f32; 2]>,
    // /BP_correctionInfo/
    pub two_alpha_h: f32,
    pub rNum_h: f32,
    pub one_over_rNum_h: f32,
    pub one_over_r_ij_dot_n: f32,
}

impl<X: Real> Particles<X> {
    /// Zero the per-particle arrays for `n` slots.
    pub(super) fn alloc(&mut self, n: usize) {
        zeroed_p!(
            self, n, xp, zp, xo, zo, up, wp, rhop, p, pm, cs, TEp, uo, wo, rhoo, po, pr, TEo, xdot,
            zdot, udot, wdot, rdot, TEdot, ax, az, ar, ux, wx, zx, aTE, aVol
        );
    }
}

impl Conservative {
    /// Zero the per-particle arrays for `n` slots.
    pub(super) fn alloc(&mut self, n: usize) {
        zeroed_p!(
            self,
            n,
            Volrudot,
            Volrwdot,
            Volrdot,
            VolrTotalEdot,
            Volrhou,
            Volrhow,
            Volrho,
            VolTotalE,
            Volrhoo,
            Volrhouo,
            Volrhowo,
            VolTotalEo,
            Volo,
            TotalE
        );
    }
}

impl Viscous {
    /// Zero the per-particle arrays for `n` slots.
    pub(super) fn alloc(&mut self, n: usize) {
        zeroed_p!(
            self,
            n,
            tau_xx_uno_rho2,
            tau_xz_uno_rho2,
            tau_zz_uno_rho2,
            curl3y_a,
            curl3y_b,
            dudx_CSPH,
            dudz_CSPH,
            dwdx_CSPH,
            dwdz_CSPH,
            drhodx_CSPH,
            drhodz_CSPH,
            dTEdx_CSPH,
            dTEdz_CSPH,
            drhoudx_CSPH,
            drhoudz_CSPH,
            drhowdx_CSPH,
            drhowdz_CSPH,
            dTotalEdx_CSPH,
            dTotalEdz_CSPH,
            dudx_CSPHo,
            dudz_CSPHo,
            dwdx_CSPHo,
            dwdz_CSPHo,
            drhodx_CSPHo,
            drhodz_CSPHo,
            dTEdx_CSPHo,
            dTEdz_CSPHo,
            drhoudx_CSPHo,
            drhoudz_CSPHo,
            drhowdx_CSPHo,
            drhowdz_CSPHo,
            dTotalEdx_CSPHo,
            dTotalEdz_CSPHo
        );
    }
}

impl Marching {
    /// Zero the per-particle arrays for `n` slots.
    pub(super) fn alloc(&mut self, n: usize) {
        zeroed_p!(self, n, rhom1, um1, wm1, TEm1, udotm1, wdotm1, udoto, wdoto, rdotm1, rdoto);
    }
}

impl Filters {
    /// Zero the per-particle arrays for `n` slots (the MLS filter's
    /// allocates its own: [`Filters::alloc_mls`]).
    pub(super) fn alloc(&mut self, n: usize) {
        zeroed_p!(self, n, pVol, one_over_rhop);
    }

    /// The MLS filter's arrays (moments, coefficients, corrected sums),
    /// zero, for `n` slots, where they are not of that size already (a
    /// checkpoint may hold them). The filter clears or computes every
    /// value it reads of them each time, from the fluid's first particle
    /// on (the slots before it stay zero), so they need not live from one
    /// filtering to the next: [`Filters::free_mls`] frees them after each,
    /// and the run's memory between filterings (when the neighbour list is
    /// rebuilt, say) is some 52 bytes a particle smaller.
    pub fn alloc_mls(&mut self, n: usize) {
        if self.A_MLS.len() != n {
            zeroed_p!(
                self,
                n,
                beta0_MLS,
                beta1x_MLS,
                beta1z_MLS,
                rhop_sum_MLS,
                A_MLS
            );
        }
    }

    /// Frees what [`Filters::alloc_mls`] allocated.
    pub fn free_mls(&mut self) {
        self.beta0_MLS = PArr::default();
        self.beta1x_MLS = PArr::default();
        self.beta1z_MLS = PArr::default();
        self.rhop_sum_MLS = PArr::default();
        self.A_MLS = PArr::default();
    }
}

impl BoundaryNormals {
    /// Zero the per-particle arrays for `n` slots.
    pub(super) fn alloc(&mut self, n: usize) {
        zeroed_p!(
            self,
            n,
            xnb,
            znb,
            xtb,
            ztb,
            deltaptb,
            iBP_Pointer_Info,
            BP_xz_Data
        );
    }
}
