//! The COMMON blocks of SPHYSICS_2D (`common.2D`) as the solver's state.
//!
//! [`Common`] holds them in twelve parts, each a struct of whole COMMON
//! blocks named in its doc (`/kern/`, `/val_kernel/` and `/KGC/` are
//! [`Kern`], `c.kern`; the particle arrays of `/ccloc/` to `/newac/` are
//! [`Particles`], `c.part`; ...), so a routine can be handed the parts it
//! reads and writes. Inside a part every variable keeps its Fortran name.
//!
//! Conventions:
//! * every variable keeps its Fortran name and type (implicit typing: i..n
//!   INTEGER(4), others REAL(4); positions REAL(kind_XZ) = `X`);
//! * particle arrays are 1-based: index 0 is an unused slot, so `xp[i]` is
//!   `xp(i)`; they are [`PArr`]s allocated to np+1 by [`Common::alloc`] (no
//!   npar or nb_max limit); the few arrays that grow with an input file
//!   (wavemaker frequencies, paddle and wedge records) and the per-body
//!   arrays (num_FB_max + 1 slots) are plain `Vec`s;
//! * the cell lists `nc`/`ibox` are one growable list per cell and kind
//!   (`ibox[kind-1][ii]`, cells 1-based), so there is no nct_max or
//!   nplink_max limit; `nc(ii,kind)` is the length of that list;
//! * everything starts at zero, as COMMON storage does (the original relies
//!   on it: `time` is never assigned in a new run).

use super::real::Real;
use std::ops::{Deref, DerefMut, Index, IndexMut};

/// A per-particle array of fixed length (np + 1, slot 0 unused).
///
/// Indexing is branch-free: the storage is rounded up to a power of two and
/// an index is masked into it, so an access can never leave the allocation
/// (the hot pair loops index some 50 arrays per pair, and the bounds checks
/// of `Vec` cost more than a tenth of the run time). An index beyond the
/// logical length is a port bug: debug builds (and the tests) catch it with
/// an assertion. `Deref` gives the logical slice, so iteration and `len()`
/// work as on a `Vec`.
#[derive(Clone, Debug)]
pub struct PArr<T> {
    data: Box<[T]>,
    len: usize,
    mask: usize,
}

impl<T: Copy + Default> PArr<T> {
    /// `n` zero (default) values.
    pub fn zeroed(n: usize) -> Self {
        let cap = n.max(1).next_power_of_two();
        PArr {
            data: vec![T::default(); cap].into_boxed_slice(),
            len: n,
            mask: cap - 1,
        }
    }
}

impl<T: Copy + Default> Default for PArr<T> {
    fn default() -> Self {
        Self::zeroed(0)
    }
}

impl<T> Index<usize> for PArr<T> {
    type Output = T;
    #[inline(always)]
    fn index(&self, i: usize) -> &T {
        debug_assert!(i < self.len, "particle index {} out of 0..{}", i, self.len);
        // SAFETY: data.len() == mask + 1 (a power of two, set in `zeroed`
        // and never changed), so `i & mask` is always in bounds.
        unsafe { self.data.get_unchecked(i & self.mask) }
    }
}

impl<T> IndexMut<usize> for PArr<T> {
    #[inline(always)]
    fn index_mut(&mut self, i: usize) -> &mut T {
        debug_assert!(i < self.len, "particle index {} out of 0..{}", i, self.len);
        // SAFETY: as in `index`.
        unsafe { self.data.get_unchecked_mut(i & self.mask) }
    }
}

impl<T> Deref for PArr<T> {
    type Target = [T];
    fn deref(&self) -> &[T] {
        &self.data[..self.len]
    }
}

/// Saved as its logical values (slot 0 .. len), read back into a fresh
/// masked array of that length.
impl<T: serde::Serialize> serde::Serialize for PArr<T> {
    fn serialize<S: serde::Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        self.data[..self.len].serialize(s)
    }
}

impl<'de, T: Copy + Default + serde::Deserialize<'de>> serde::Deserialize<'de> for PArr<T> {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> std::result::Result<Self, D::Error> {
        let v = Vec::<T>::deserialize(d)?;
        let mut a = PArr::zeroed(v.len());
        a.data[..v.len()].copy_from_slice(&v);
        Ok(a)
    }
}

impl<T> DerefMut for PArr<T> {
    fn deref_mut(&mut self) -> &mut [T] {
        &mut self.data[..self.len]
    }
}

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
    // /MovingLeastSquares/: `A_MLS(i,1:3,1:3)` as `A_MLS[i][0..3][0..3]`
    pub nstart_MLS: i32,
    pub i_MLS_part: i32,
    pub beta0_MLS: PArr<f32>,
    pub beta1x_MLS: PArr<f32>,
    pub beta1z_MLS: PArr<f32>,
    pub rhop_sum_MLS: PArr<f32>,
    pub A_MLS: PArr<[[f32; 3]; 3]>,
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

/// All COMMON blocks of common.2D, in twelve parts (each part's doc names
/// its blocks; inside a part every variable keeps its Fortran name).
///
/// Serialisable as a whole for the exact checkpoints of
/// [`super::checkpoint`]: a field added to a part is saved with no further
/// work.
#[derive(Debug, Clone, Default, serde::Serialize, serde::Deserialize)]
#[serde(bound = "")]
pub struct Common<X: Real> {
    pub part: Particles<X>,
    pub cons: Conservative,
    pub clock: Clock,
    pub cells: Cells,
    pub kern: Kern,
    pub phys: Physics,
    pub visc: Viscous,
    pub march: Marching,
    pub filter: Filters,
    pub bp: BoundaryNormals,
    pub moving: Moving,
    pub rigid: RigidBodies<X>,

    // Beyond the COMMON blocks: what a pair routine hands to the caller.
    /// Records the non-conservative Riemann self routine writes to unit 146
    /// (`fort.146`, a debugging write left in the original), appended to
    /// that file after the sweep.
    pub fort146: Vec<String>,
    /// The first pair (itime, i, j) for which the Riemann solver found no
    /// wave pattern (the original prints diagnostics and stops).
    pub riemann_problem: Option<(i32, usize, usize)>,
}

/// The original's fixed number of floating bodies (`num_FB_max`): the body
/// arrays are sized to it and getdata stops beyond it, as the original does.
pub const NUM_FB_MAX: i32 = 21;

macro_rules! zeroed {
    ($self:ident, $n:expr, $($f:ident),* $(,)?) => {
        $( $self.$f = vec![Default::default(); $n]; )*
    };
}

macro_rules! zeroed_p {
    ($self:ident, $n:expr, $($f:ident),* $(,)?) => {
        $( $self.$f = PArr::zeroed($n); )*
    };
}

impl<X: Real> Particles<X> {
    /// Zero the per-particle arrays for `n` slots.
    fn alloc(&mut self, n: usize) {
        zeroed_p!(
            self, n, xp, zp, xo, zo, up, wp, rhop, p, pm, cs, TEp, uo, wo, rhoo, po, pr, TEo, xdot,
            zdot, udot, wdot, rdot, TEdot, ax, az, ar, ux, wx, zx, aTE, aVol
        );
    }
}

impl Conservative {
    /// Zero the per-particle arrays for `n` slots.
    fn alloc(&mut self, n: usize) {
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

impl Cells {
    /// Zero the per-particle arrays for `n` slots.
    fn alloc(&mut self, n: usize) {
        zeroed_p!(self, n, iflag);
    }
}

impl Kern {
    /// Zero the per-particle arrays for `n` slots.
    fn alloc(&mut self, n: usize) {
        zeroed_p!(
            self, n, sum_wab, rhop_sum, aM_a11, aM_a12, aM_a21, aM_a22, aL_a11, aL_a12, aL_a21,
            aL_a22
        );
    }
}

impl Physics {
    /// Zero the per-particle arrays for `n` slots.
    fn alloc(&mut self, n: usize) {
        zeroed_p!(self, n, xcor, zcor);
    }
}

impl Viscous {
    /// Zero the per-particle arrays for `n` slots.
    fn alloc(&mut self, n: usize) {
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
    fn alloc(&mut self, n: usize) {
        zeroed_p!(self, n, rhom1, um1, wm1, TEm1, udotm1, wdotm1, udoto, wdoto, rdotm1, rdoto);
    }
}

impl Filters {
    /// Zero the per-particle arrays for `n` slots.
    fn alloc(&mut self, n: usize) {
        zeroed_p!(
            self,
            n,
            pVol,
            one_over_rhop,
            beta0_MLS,
            beta1x_MLS,
            beta1z_MLS,
            rhop_sum_MLS,
            A_MLS
        );
    }
}

impl BoundaryNormals {
    /// Zero the per-particle arrays for `n` slots.
    fn alloc(&mut self, n: usize) {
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

impl Moving {
    /// Zero the per-particle arrays for `n` slots.
    fn alloc(&mut self, n: usize) {
        zeroed_p!(self, n, xorig, xp_ini, xp_Wedge_initial, zp_Wedge_initial);
    }
}

impl<X: Real> RigidBodies<X> {
    /// Zero the per-particle arrays for `n` slots and the per-body arrays
    /// for the original's fixed number of bodies.
    fn alloc(&mut self, n: usize) {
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

impl<X: Real> Common<X> {
    /// Zero-initialised state (no particles yet).
    pub fn new() -> Self {
        Self::default()
    }

    /// Allocate the particle arrays for `np` particles (1-based: np + 1
    /// slots), all zero; the boundary-only arrays get the same size so any
    /// boundary index is valid.
    pub fn alloc(&mut self, np: usize) {
        let n = np + 1;
        self.part.alloc(n);
        self.cons.alloc(n);
        self.cells.alloc(n);
        self.kern.alloc(n);
        self.phys.alloc(n);
        self.visc.alloc(n);
        self.march.alloc(n);
        self.filter.alloc(n);
        self.bp.alloc(n);
        self.moving.alloc(n);
        self.rigid.alloc(n);
    }

    /// Make the cell lists cover cells 1..=n (new cells empty).
    pub fn ensure_cells(&mut self, n: usize) {
        for k in 0..2 {
            if self.cells.ibox[k].len() < n + 1 {
                self.cells.ibox[k].resize_with(n + 1, Vec::new);
            }
        }
        if self.cells.keep_nc.len() < n + 1 {
            self.cells.keep_nc.resize(n + 1, 0);
        }
    }

    /// `nc(ii,kind)`.
    #[inline(always)]
    pub fn nc(&self, ii: i32, kind: i32) -> i32 {
        self.cells.ibox[(kind - 1) as usize][ii as usize].len() as i32
    }
}
