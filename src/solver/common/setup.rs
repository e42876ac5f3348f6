//! The parts of the solver's state that hold the run's set-up and its
//! moving parts: time, cells, kernel, physics, moving walls and floating
//! bodies; each allocates the particle arrays it has.
#![allow(non_snake_case)]

use super::{PArr, NUM_FB_MAX};
use crate::solver::real::Real;

/// Time, the step and its controls, output times, step counters and restarts:
/// `/cctime/`, `/detailed/`, `/time_step/`, `/marching/`, `/savedata/`,
/// `/DBC/`, `/restartruns/` (38 variables).
#[derive(Debug, Clone, Default, serde::Serialize, serde::Deserialize)]
pub struct Clock {
    // /cctime/
    pub time: f32,
    pub dt: f32,
    pub dt2: f32,
    pub tmax: f32,
    pub out: f32,
    pub trec_ini: f32,
    pub ivar_dt: i32,
    pub visc_dt: f32,
    pub twavemaker: f32,
    pub tgate: f32,
    pub itime: i32,
    pub CFL_number: f32,
    // /detailed/
    pub dtrec_det: f32,
    pub t_sta_det: f32,
    pub t_end_det: f32,
    // /time_step/
    pub dt_1: f32,
    pub dt_2: f32,
    pub dt_new: f32,
    // /marching/
    pub ncall1: i32,
    pub ncall2: i32,
    pub ncall3: i32,
    pub ncall4: i32,
    pub ncall5: i32,
    pub ncall6: i32,
    pub ncall7: i32,
    pub ncall8: i32,
    pub ncall9: i32,
    pub ncall10: i32,
    pub ncall11: i32,
    pub ncall12: i32,
    pub ncall13: i32,
    // /savedata/
    pub ipoute: i32,
    // /DBC/
    pub nstep_DBC: i32,
    pub ndt_DBCPerform: i32,
    // /restartruns/
    pub ngrab: i32,
    pub grab_P: f32,
    pub grab_E: f32,
    pub i_restartRun: i32,
}

/// The domain, its cell grid and cell lists, the container and the geometry:
/// `/fast/`, `/keeplist/`, `/container/`, `/geometry/`, `/double_vars/`,
/// `/periodicBCs/`, `/fluidgrid/` (30 variables).
#[derive(Debug, Clone, Default, serde::Serialize, serde::Deserialize)]
pub struct Cells {
    // /fast/ (nc and ibox: see the module doc)
    pub xmin: f32,
    pub xmax: f32,
    pub zmin: f32,
    pub zmax: f32,
    pub ncx: i32,
    pub ncz: i32,
    pub nct: i32,
    /// `ibox(ii,kind,1:nc(ii,kind))` as `ibox[kind-1][ii]`.
    pub ibox: [Vec<Vec<u32>>; 2],
    // /keeplist/ (per cell, 1-based)
    pub keep_nc: Vec<i32>,
    // /container/
    pub xmax_container: f32,
    pub xmin_container: f32,
    pub zmin_container: f32,
    pub iflag: PArr<i32>,
    pub xtrash: f32,
    pub ytrash: f32,
    pub ztrash: f32,
    pub nct_ini: i32,
    pub zmax_ini: f32,
    pub ncz_ini: i32,
    pub zcontrol: f32,
    // /geometry/
    pub i_geometry: i32,
    pub vlx1: f32,
    pub vlx2: f32,
    pub vlx: f32,
    pub vlz: f32,
    // /double_vars/
    pub xmin_container_double: f64,
    pub xmax_container_double: f64,
    // /periodicBCs/: `i_periodicOBs(1:3)` as `i_periodicOBs[0..3]`
    pub i_periodicOBs: [i32; 3],
    // /fluidgrid/
    pub lattice: i32,
    pub vnorm_mass: f32,
}

/// The kernel's constants, the values a kernel call hands back, and the kernel
/// gradient correction: `/kern/`, `/val_kernel/`, `/KGC/` (43 variables).
#[derive(Debug, Clone, Default, serde::Serialize, serde::Deserialize)]
pub struct Kern {
    // /kern/
    pub h: f32,
    pub c1: f32,
    pub d1: f32,
    pub c2: f32,
    pub a1: f32,
    pub a2: f32,
    pub a24: f32,
    pub f1: f32,
    pub b1: f32,
    pub e1: f32,
    pub aa: f32,
    pub pi: f32,
    pub twopi: f32,
    pub od_Wdeltap: f32,
    pub h2: f32,
    pub fourh2: f32,
    pub Awen: f32,
    pub Bwen: f32,
    pub one_over_2h: f32,
    pub one_over_h: f32,
    pub two_h: f32,
    pub four_h: f32,
    pub six_h: f32,
    pub h_over_100: f32,
    pub h_over_1000: f32,
    // /val_kernel/ (Wab, frx, frz travel as values between the kernel and
    // the pair routines; the fields are kept for completeness)
    pub sum_wab: PArr<f32>,
    pub rhop_sum: PArr<f32>,
    pub Wab: f32,
    pub frx: f32,
    pub fry: f32,
    pub frz: f32,
    // /KGC/ (frxi.. travel as values between the kernel correction and the
    // pair routines; the fields are kept for completeness)
    pub frxi: f32,
    pub frzi: f32,
    pub frxj: f32,
    pub frzj: f32,
    pub aM_a11: PArr<f32>,
    pub aM_a12: PArr<f32>,
    pub aM_a21: PArr<f32>,
    pub aM_a22: PArr<f32>,
    pub aL_a11: PArr<f32>,
    pub aL_a12: PArr<f32>,
    pub aL_a21: PArr<f32>,
    pub aL_a22: PArr<f32>,
}

/// The particle counts, the repulsive force, the equation of state, gravity,
/// viscosity and XSPH constants, and the compiled options: `/bcs/`, `/cvis/`,
/// `/state/`, `/damp/`, `/body/`, `/xsph/`, `/compiling_options/` (43
/// variables).
#[derive(Debug, Clone, Default, serde::Serialize, serde::Deserialize)]
pub struct Physics {
    // /bcs/
    pub D: f32,
    pub r0: f32,
    pub ip1: i32,
    pub ip2: i32,
    pub nb: i32,
    pub nbp1: i32,
    pub np: i32,
    pub nb1: i32,
    pub nb2: i32,
    pub nb3: i32,
    // /cvis/
    pub viscos_val: f32,
    pub eta: f32,
    pub eta2: f32,
    pub visc_wall: f32,
    // /state/
    pub B: f32,
    pub gamma: f32,
    pub rho0: f32,
    pub cs0: f32,
    pub TE0: f32,
    pub i_gamma: i32,
    pub h_SWL: f32,
    pub i_EoS: i32,
    pub one_over_beta_coef2: f32,
    pub one_over_beta_coef: f32,
    // /damp/
    pub gg: f32,
    pub damp: f32,
    // /body/
    pub grx: f32,
    pub grz: f32,
    pub thetam: f32,
    pub omega: f32,
    pub gx: f32,
    pub gy: f32,
    pub stheta: f32,
    pub orig: f32,
    // /xsph/
    pub xcor: PArr<f32>,
    pub zcor: PArr<f32>,
    pub eps: f32,
    // /compiling_options/
    pub i_viscos: i32,
    pub i_kernel: i32,
    pub i_algorithm: i32,
    pub iBC: i32,
    pub i_DensityFilter: i32,
    pub i_kernelcorrection: i32,
}

/// The moving walls: wavemaker, gate, wedge and moving-object counts: `/wbc/`,
/// `/mobilgate/`, `/wave_maker/`, `/RaichlenWedge_Vars/`, `/mobilparticles/`
/// (44 variables).
#[derive(Debug, Clone, Default, serde::Serialize, serde::Deserialize)]
pub struct Moving {
    // /wbc/
    pub mw1: i32,
    pub mw2: i32,
    pub xamp: f32,
    pub xfreq: f32,
    pub h0: f32,
    pub xorig: PArr<f32>,
    pub iwmcase: i32,
    // /mobilgate/
    pub iopt_gate: i32,
    pub ngate_ini: i32,
    pub ngate_end: i32,
    pub VXgate: f32,
    pub VZgate: f32,
    // /wave_maker/ (Period etc. are 0-based like their Fortran bounds 0:1000;
    // time_paddle etc. 1-based; all grow to fit)
    pub iopt_wavemaker: i32,
    pub i_paddleType: i32,
    pub nwavemaker_ini: i32,
    pub Xwavemaker: f32,
    pub nwavemaker_end: i32,
    pub Nfreq: i32,
    pub ind_wm: i32,
    pub ind1_wm: i32,
    pub Period: Vec<f32>,
    pub A_wavemaker: Vec<f32>,
    pub phase: Vec<f32>,
    pub twinitial: Vec<f32>,
    pub flap_length: f32,
    pub paddle_SWL: f32,
    pub stroke: f32,
    pub X_PaddleCentre: f32,
    pub xp_ini: PArr<f32>,
    pub n_paddleData: i32,
    pub time_paddle: Vec<f32>,
    pub x_paddle: Vec<f32>,
    pub u_paddle: Vec<f32>,
    // /RaichlenWedge_Vars/ (RBtime, RBxpos 1-based, grow to fit)
    pub iopt_RaichlenWedge: i32,
    pub bslope: f32,
    pub i_RBend: i32,
    pub RBtime: Vec<f32>,
    pub RBxpos: Vec<f32>,
    pub xp_Wedge_initial: PArr<f32>,
    pub zp_Wedge_initial: PArr<f32>,
    // /mobilparticles/
    pub nbf: i32,
    pub nbfp1: i32,
    pub nbfm: i32,
    pub iopt_movingObject: i32,
}

/// The floating bodies: `/rigidbody/`, `/rigidbody_Dbles/` (42 variables).
#[derive(Debug, Clone, Default, serde::Serialize, serde::Deserialize)]
#[serde(bound = "")]
pub struct RigidBodies<X: Real> {
    // /rigidbody/ (per-body arrays 1-based, sized num_FB_max + 1)
    pub iopt_FloatingBodies: i32,
    pub num_FB: i32,
    pub nb_FB: Vec<i32>,
    pub i_FB_Pointer_Info: PArr<i32>,
    pub XcylinderDimension: Vec<f32>,
    pub ZcylinderDimension: Vec<f32>,
    pub bigMass: Vec<f32>,
    pub bigInertiaYY: Vec<f32>,
    pub cylinderDensity: Vec<f32>,
    pub FB_SpecificWeight: Vec<f32>,
    pub SpecificWeight: f32,
    pub friction_coeff: Vec<f32>,
    pub bigU: Vec<f32>,
    pub bigW: Vec<f32>,
    pub bigOmegaX: Vec<f32>,
    pub OmegaXdot: Vec<f32>,
    pub bigOmegaY: Vec<f32>,
    pub OmegaYdot: Vec<f32>,
    pub bigOmegaZ: Vec<f32>,
    pub OmegaZdot: Vec<f32>,
    pub BigUdot: Vec<f32>,
    pub BigWdot: Vec<f32>,
    pub BodyForce_x: f32,
    pub BodyForce_z: f32,
    pub X_nonFriction: Vec<f32>,
    pub Z_nonFriction: Vec<f32>,
    pub X_Friction: Vec<f32>,
    pub Z_Friction: Vec<f32>,
    pub nb_inFriction: Vec<i32>,
    pub u_parallel_max: f32,
    pub one_over_u_parallel_max: f32,
    pub bigU_old: Vec<f32>,
    pub bigW_old: Vec<f32>,
    pub bigOmegaY_old: Vec<f32>,
    // /rigidbody_Dbles/
    pub Box_XC: Vec<X>,
    pub Box_ZC: Vec<X>,
    pub Box_XC_old: Vec<X>,
    pub Box_ZC_old: Vec<X>,
    pub xp_minus_R0: PArr<X>,
    pub zp_minus_R0: PArr<X>,
    pub rp_minus_R0_2: PArr<X>,
    pub rp_minus_R0_2_init: PArr<X>,
}

impl Cells {
    /// Zero the per-particle arrays for `n` slots.
    pub(super) fn alloc(&mut self, n: usize) {
        zeroed_p!(self, n, iflag);
    }

    /// Make the cell lists cover cells 1..=n (new cells empty).
    pub fn ensure_cells(&mut self, n: usize) {
        for k in 0..2 {
            if self.ibox[k].len() < n + 1 {
                self.ibox[k].resize_with(n + 1, Vec::new);
            }
        }
        if self.keep_nc.len() < n + 1 {
            self.keep_nc.resize(n + 1, 0);
        }
    }

    /// `nc(ii,kind)`.
    #[inline(always)]
    pub fn nc(&self, ii: i32, kind: i32) -> i32 {
        self.ibox[(kind - 1) as usize][ii as usize].len() as i32
    }
}

impl Kern {
    /// Zero the per-particle arrays for `n` slots.
    pub(super) fn alloc(&mut self, n: usize) {
        zeroed_p!(
            self, n, sum_wab, rhop_sum, aM_a11, aM_a12, aM_a21, aM_a22, aL_a11, aL_a12, aL_a21,
            aL_a22
        );
    }
}

impl Physics {
    /// Zero the per-particle arrays for `n` slots.
    pub(super) fn alloc(&mut self, n: usize) {
        zeroed_p!(self, n, xcor, zcor);
    }
}

impl Moving {
    /// Zero the per-particle arrays for `n` slots.
    pub(super) fn alloc(&mut self, n: usize) {
        zeroed_p!(self, n, xorig, xp_ini, xp_Wedge_initial, zp_Wedge_initial);
    }
}

impl<X: Real> RigidBodies<X> {
    /// Zero the per-particle arrays for `n` slots and the per-body arrays
    /// for the original's fixed number of bodies.
    pub(super) fn alloc(&mut self, n: usize) {
        zeroed_p!(
            self,
            n,
            i_FB_Pointer_Info,
            xp_minus_R0,
            zp_minus_R0,
            rp_minus_R0_2,
            rp_minus_R0_2_init
        );
        let nfb = NUM_FB_MAX as usize + 1;
        zeroed!(
            self,
            nfb,
            nb_FB,
            XcylinderDimension,
            ZcylinderDimension,
            bigMass,
            bigInertiaYY,
            cylinderDensity,
            FB_SpecificWeight,
            friction_coeff,
            bigU,
            bigW,
            bigOmegaX,
            OmegaXdot,
            bigOmegaY,
            OmegaYdot,
            bigOmegaZ,
            OmegaZdot,
            BigUdot,
            BigWdot,
            X_nonFriction,
            Z_nonFriction,
            X_Friction,
            Z_Friction,
            nb_inFriction,
            bigU_old,
            bigW_old,
            bigOmegaY_old,
            Box_XC,
            Box_ZC,
            Box_XC_old,
            Box_ZC_old
        );
    }
}
