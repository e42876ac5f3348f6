//! Per-particle calculations: the equations of state (EoS_Tait/IdealGas/
//! Morris_2D), energy_2D, check_limits_2D, correct_2D, correct_SPS_2D,
//! variable_time_step_2D,
//! and the pair helpers gradients_calc_basic_2D, vorticity_2D,
//! periodicityCorrection_2D.

use super::calc_viscosity::Grad;
use super::common::{BoundaryNormals, Cells, Clock, Common, Moving, Particles, Physics, Viscous};
use super::output::Io;
use super::parameters::{Boundary, EquationOfState};
use super::real::Real;
use super::sweep::par::Par;
use crate::error::{Error, Result};
use crate::fortran::edit;
use crate::fortran::intrinsics::{fmax, fmin, int32, powc32, powi_rt32, powr32};
use crate::fortran::listwrite::Item;

mod limits;

pub use limits::check_limits_2D;

/// Port of energy_2D: one ENERGY record (kinetic, potential and thermal
/// energy of the fluid, then of the boundary).
pub fn energy<X: Real>(
    part: &Particles<X>,
    phys: &Physics,
    bp: &BoundaryNormals,
    clock: &Clock,
    io: &mut Io,
    g: f32,
) -> Result<()> {
    let mut Eki_b = 0f32;
    let mut Epo_b = 0f32;
    let mut TE_b = 0f32;
    for i in bp.nstart.max(1) as usize..=phys.nb as usize {
        Eki_b += 0.5 * part.pm[i] * (part.up[i] * part.up[i] + part.wp[i] * part.wp[i]);
        Epo_b = (X::w(Epo_b) + X::w(g * part.pm[i]) * part.zp[i]).r4();
        TE_b += part.TEp[i] * part.pm[i];
    }
    let mut Eki_p = 0f32;
    let mut Epo_p = 0f32;
    let mut TE_p = 0f32;
    for i in phys.nbp1 as usize..=phys.np as usize {
        Eki_p += 0.5 * part.pm[i] * (part.up[i] * part.up[i] + part.wp[i] * part.wp[i]);
        Epo_p = (X::w(Epo_p) + X::w(g * part.pm[i]) * part.zp[i]).r4();
        TE_p += part.TEp[i] * part.pm[i];
    }
    let rec: String = [clock.time, Eki_p, Epo_p, TE_p, Eki_b, Epo_b, TE_b]
        .iter()
        .map(|v| edit::e32(*v, 16, 8))
        .collect();
    match io.energy.as_mut() {
        Some(u) => u.rec(&rec),
        None => Ok(()),
    }
}

/// Port of correct_SPS_2D: correct_2D plus the sub-particle-scale
/// stresses (Smagorinsky eddy viscosity, Blin et al. isotropic part).
pub fn correct_SPS<X: Real>(
    part: &mut Particles<X>,
    visc: &mut Viscous,
    phys: &Physics,
    cells: &Cells,
    par: &Par,
) {
    correct_2D(part, phys, cells, par);
    for i in phys.nbp1 as usize..=phys.np as usize {
        let Prr = 2.0 * (powc32(visc.dudx_CSPH[i], 2) + powc32(visc.dwdz_CSPH[i], 2))
            + powc32(visc.dudz_CSPH[i] + visc.dwdx_CSPH[i], 2);
        let visc_SPS = visc.Smag * Prr.sqrt();
        let div_u = visc.dudx_CSPH[i] + visc.dwdz_CSPH[i];
        let sps_k = visc.twoThirds * visc_SPS * div_u;
        let sps_Blin_etal = visc.blin_const * Prr;
        let tau_xx = 2.0 * visc_SPS * visc.dudx_CSPH[i] - sps_k - sps_Blin_etal;
        let tau_xz = visc_SPS * (visc.dudz_CSPH[i] + visc.dwdx_CSPH[i]);
        let tau_zz = 2.0 * visc_SPS * visc.dwdz_CSPH[i] - sps_k - sps_Blin_etal;
        let uno_rho2 = 1.0 / part.rhop[i];
        visc.tau_xx_uno_rho2[i] = tau_xx * uno_rho2;
        visc.tau_xz_uno_rho2[i] = tau_xz * uno_rho2;
        visc.tau_zz_uno_rho2[i] = tau_zz * uno_rho2;
        if visc_SPS > visc.visc_SPS_max {
            visc.visc_SPS_max = visc_SPS;
        }
    }
}

/// Port of correct_2D: gravity and the XSPH velocity.
pub fn correct_2D<X: Real>(part: &mut Particles<X>, phys: &Physics, cells: &Cells, par: &Par) {
    let r = phys.nbp1.max(1) as usize..(phys.np.max(0) as usize + 1).max(phys.nbp1.max(1) as usize);
    let (grx, grz) = (phys.grx, phys.grz);
    // Over slices, a piece per worker (see par_slices!).
    let (udot, wdot, xdot, zdot) = (
        &mut *part.udot,
        &mut *part.wdot,
        &mut *part.xdot,
        &mut *part.zdot,
    );
    let (iflag, up, wp, xcor, zcor) = (
        &*cells.iflag,
        &*part.up,
        &*part.wp,
        &*phys.xcor,
        &*phys.zcor,
    );
    crate::par_slices!(par, r, mut [udot, wdot, xdot, zdot], [iflag, up, wp, xcor, zcor], {
        for i in 0..udot.len() {
            udot[i] += grx * (iflag[i] as f32);
            wdot[i] += grz * (iflag[i] as f32);
        }
        for i in 0..xdot.len() {
            xdot[i] = up[i] + xcor[i];
            zdot[i] = wp[i] + zcor[i];
        }
    });
}

/// The first particle the time-step limits look at: with repulsive-force
/// walls the wall particles count too (their forces are fluid-like),
/// with dynamic boundaries only the fluid.
pub fn nstart_VTS(bc: Boundary, bp: &BoundaryNormals, phys: &Physics) -> i32 {
    match bc {
        Boundary::Monaghan => bp.nstart,
        Boundary::Dalrymple => phys.nbp1,
    }
}

/// Port of variable_time_step_2D (Monaghan 1989; Monaghan & Kos 1999):
/// sets dt_1 (force), dt_2 (sound speed and viscosity), dt_new.
pub fn variable_time_step_2D<X: Real>(c: &mut Common<X>, bc: Boundary) {
    let nstart_VTS = nstart_VTS(bc, &c.bp, &c.phys);
    variable_time_step_with(
        c,
        nstart_VTS,
        |c, i| (c.part.ax[i] * c.part.ax[i] + c.part.az[i] * c.part.az[i]).sqrt(),
        |c, i| (powc32(c.part.ax[i], 2) + powc32(c.part.az[i], 2)).sqrt() / c.part.pm[i],
        |c, k| {
            powr32(
                powc32(c.part.ax[k] + c.phys.grx, 2) + powc32(c.part.az[k] + c.phys.grz, 2),
                0.25,
            )
        },
    );
}

/// The body of variable_time_step_2D and variable_time_step_Conservative_2D,
/// which differ only in how they measure the force: `fluid_fa(c, i)` for
/// the fluid (and the walls with repulsive-force boundaries),
/// `body_fa(c, i)` for floating-body particles, and `fa_sqrt(c, k)`, the
/// fourth root of the force per mass of the particle k with the largest one.
#[inline(always)]
pub fn variable_time_step_with<X: Real>(
    c: &mut Common<X>,
    nstart_VTS: i32,
    fluid_fa: impl Fn(&Common<X>, usize) -> f32,
    body_fa: impl Fn(&Common<X>, usize) -> f32,
    fa_sqrt: impl Fn(&Common<X>, usize) -> f32,
) {
    let mut Fa_max = -1000f32;
    let mut cs_max = -1000f32;
    let mut i_fa: i32 = -1000;
    for i in nstart_VTS.max(1) as usize..=c.phys.np as usize {
        let Fa = fluid_fa(c, i);
        if Fa >= Fa_max {
            i_fa = i as i32;
            Fa_max = Fa;
        }
        if c.part.cs[i] >= cs_max {
            cs_max = c.part.cs[i];
        }
    }
    if c.rigid.num_FB > 0 {
        for i in (c.moving.nbfm + 1).max(1) as usize..=c.phys.nb as usize {
            let Fa = body_fa(c, i);
            if Fa >= Fa_max {
                i_fa = i as i32;
                Fa_max = Fa;
            }
            if c.part.cs[i] >= cs_max {
                cs_max = c.part.cs[i];
            }
            let vel_magnitude = (c.part.up[i] * c.part.up[i] + c.part.wp[i] * c.part.wp[i]).sqrt();
            if vel_magnitude >= cs_max {
                cs_max = vel_magnitude;
            }
        }
        // NaN counts as "not > 0" here, as in the original.
        #[allow(clippy::neg_cmp_op_on_partial_ord)]
        if !(Fa_max.abs() > 0.0) {
            i_fa = 0;
        }
    }
    let Fa_sqrt = if i_fa > 0 {
        fa_sqrt(c, i_fa as usize)
    } else {
        powr32(powc32(c.phys.grx, 2) + powc32(c.phys.grz, 2), 0.25)
    };
    c.clock.dt_1 = c.kern.h.sqrt() / Fa_sqrt;
    if cs_max > 0.0 {
        c.clock.dt_2 = c.kern.h / (cs_max + c.kern.h * c.clock.visc_dt);
    } else {
        c.clock.dt_2 = c.clock.dt_1;
    }
    c.clock.dt_new = c.clock.CFL_number * fmin(c.clock.dt_1, c.clock.dt_2);
}

/// Port of EoS_Tait_2D, EoS_IdealGas_2D and EoS_Morris_2D: (p, cs) for a
/// density and thermal energy.
#[inline(always)]
pub fn equation_of_state<X: Real>(
    c: &Common<X>,
    eos: EquationOfState,
    rho_EoS: f32,
    TE_EoS: f32,
) -> (f32, f32) {
    Eos::of(c, eos).eval(rho_EoS, TE_EoS)
}

/// The equation of state with its constants copied out of [`Common`], so
/// that a loop writing the particle arrays can evaluate it
/// ([`equation_of_state`] is `Eos::of(c, eos).eval(..)`).
#[derive(Clone, Copy)]
pub struct Eos {
    eos: EquationOfState,
    rho0: f32,
    B: f32,
    i_gamma: i32,
    cs0: f32,
    gamma: f32,
}

impl Eos {
    #[inline(always)]
    pub fn of<X: Real>(c: &Common<X>, eos: EquationOfState) -> Eos {
        Eos::from_phys(&c.phys, eos)
    }

    /// [`Eos::of`] from the one part it reads.
    #[inline(always)]
    pub fn from_phys(phys: &Physics, eos: EquationOfState) -> Eos {
        Eos {
            eos,
            rho0: phys.rho0,
            B: phys.B,
            i_gamma: phys.i_gamma,
            cs0: phys.cs0,
            gamma: phys.gamma,
        }
    }

    /// Pressure and sound speed at density `rho_EoS` and thermal energy
    /// `TE_EoS`.
    #[inline(always)]
    pub fn eval(&self, rho_EoS: f32, TE_EoS: f32) -> (f32, f32) {
        let c = self;
        match c.eos {
            EquationOfState::Tait => {
                let r = rho_EoS / c.rho0;
                let press_EoS = c.B * (powi_rt32(r, c.i_gamma) - 1.0);
                let cs_EoS = c.cs0 * powc32(r, 3);
                (press_EoS, cs_EoS)
            }
            EquationOfState::IdealGas => {
                let press_EoS = rho_EoS * (c.gamma - 1.0) * TE_EoS;
                let cs_EoS = (c.gamma * press_EoS / rho_EoS).sqrt();
                (press_EoS, cs_EoS)
            }
            EquationOfState::Morris => {
                let cs_EoS = c.cs0;
                let cs0_2 = powc32(cs_EoS, 2);
                let backgroundPressure = 0.0f32;
                let press_EoS = backgroundPressure + cs0_2 * (rho_EoS - c.rho0);
                (press_EoS, cs_EoS)
            }
        }
    }
}

/// Port of gradients_calc_basic_2D: the CSPH gradient terms of a pair, for
/// i and for j, in the order
/// dudx, dudz, dwdx, dwdz, drhodx, drhodz, dTEdx, dTEdz; each is
/// subtracted from the particle's sum.
#[inline(always)]
pub fn gradients_terms<X: Real>(
    c: &Common<X>,
    i: usize,
    j: usize,
    dux: f32,
    duz: f32,
    g: &Grad,
) -> [[f32; 8]; 2] {
    let [vi, vj] = velocity_gradients_terms(c, i, j, dux, duz, g);
    let drho = c.part.rhop[i] - c.part.rhop[j];
    let dTE = c.part.TEp[i] - c.part.TEp[j];
    // One side: its velocity terms, then the density and energy terms
    // with the other particle's volume times this side's gradient.
    let side = |v: [f32; 4], vol: f32, frx: f32, frz: f32| {
        let (frx_norm, frz_norm) = (vol * frx, vol * frz);
        [
            v[0],
            v[1],
            v[2],
            v[3],
            drho * frx_norm,
            drho * frz_norm,
            dTE * frx_norm,
            dTE * frz_norm,
        ]
    };
    [
        side(vi, c.filter.pVol[j], g.frxi, g.frzi),
        side(vj, c.filter.pVol[i], g.frxj, g.frzj),
    ]
}

/// The first four of [`gradients_terms`] for each side (dudx, dudz, dwdx,
/// dwdz), with the same operations: the velocity gradients, all that the
/// repulsive-force and dynamic-boundary sweeps' runs read (the SPS stresses;
/// the density and energy gradients are read by the Riemann solver only,
/// whose sweep has pair terms of its own).
#[inline(always)]
pub fn velocity_gradients_terms<X: Real>(
    c: &Common<X>,
    i: usize,
    j: usize,
    dux: f32,
    duz: f32,
    g: &Grad,
) -> [[f32; 4]; 2] {
    let Vj = c.filter.pVol[j];
    let frx_norm_i = Vj * g.frxi;
    let frz_norm_i = Vj * g.frzi;
    let Vi = c.filter.pVol[i];
    let frx_norm_j = Vi * g.frxj;
    let frz_norm_j = Vi * g.frzj;
    [
        [
            dux * frx_norm_i,
            dux * frz_norm_i,
            duz * frx_norm_i,
            duz * frz_norm_i,
        ],
        [
            dux * frx_norm_j,
            dux * frz_norm_j,
            duz * frx_norm_j,
            duz * frz_norm_j,
        ],
    ]
}

/// The eight CSPH gradient sums of one particle.
pub struct GradSums<'a> {
    pub dudx: &'a mut f32,
    pub dudz: &'a mut f32,
    pub dwdx: &'a mut f32,
    pub dwdz: &'a mut f32,
    pub drhodx: &'a mut f32,
    pub drhodz: &'a mut f32,
    pub dTEdx: &'a mut f32,
    pub dTEdz: &'a mut f32,
}

impl GradSums<'_> {
    /// Subtract one side of [`gradients_terms`].
    #[inline(always)]
    pub fn sub(self, t: &[f32; 8]) {
        *self.dudx -= t[0];
        *self.dudz -= t[1];
        *self.dwdx -= t[2];
        *self.dwdz -= t[3];
        *self.drhodx -= t[4];
        *self.drhodz -= t[5];
        *self.dTEdx -= t[6];
        *self.dTEdz -= t[7];
    }

    /// Subtract one side of [`velocity_gradients_terms`].
    #[inline(always)]
    pub fn sub_velocity(self, t: &[f32; 4]) {
        *self.dudx -= t[0];
        *self.dudz -= t[1];
        *self.dwdx -= t[2];
        *self.dwdz -= t[3];
    }
}

/// Port of vorticity_calc (vorticity_2D): the vorticity terms of a pair,
/// (curl3y_a, curl3y_b) of i, then of j, each added to the particle's sum.
#[inline(always)]
pub fn vorticity_terms<X: Real>(
    c: &Common<X>,
    i: usize,
    j: usize,
    dux: f32,
    duz: f32,
    g: &Grad,
) -> [f32; 4] {
    let pmj_over_rhoi = c.part.pm[j] / c.part.rhop[i];
    let pmi_over_rhoj = c.part.pm[i] / c.part.rhop[j];
    [
        duz * g.frxi * pmj_over_rhoi,
        dux * g.frzi * pmj_over_rhoi,
        duz * g.frxj * pmi_over_rhoj,
        dux * g.frzj * pmi_over_rhoj,
    ]
}

/// Port of periodicityCorrection_2D: for a pair across the periodic X
/// boundary, the distance through the boundary. `lx2` is the column the
/// neighbour cell would have without periodicity.
#[inline(always)]
pub fn periodicityCorrection<X: Real>(c: &Common<X>, i: usize, j: usize, drx: &mut X, lx2: i32) {
    if lx2 > c.cells.ncx {
        if *drx > X::w(c.kern.four_h) {
            let dxp_dble1 = c.cells.xmax_container_double - c.part.xp[i].dble();
            let dxp_dble2 = c.part.xp[j].dble() - c.cells.xmin_container_double;
            *drx = X::w(-((dxp_dble1 + dxp_dble2) as f32));
        }
    } else if lx2 < 3 && *drx < X::w(-c.kern.four_h) {
        let dxp_dble1 = c.part.xp[i].dble() - c.cells.xmin_container_double;
        let dxp_dble2 = c.cells.xmax_container_double - c.part.xp[j].dble();
        *drx = X::w((dxp_dble1 + dxp_dble2) as f32);
    }
}

/// `max(a, b)` on REAL(4) as the pair routines use it for visc_dt.
#[inline(always)]
pub fn max4(a: f32, b: f32) -> f32 {
    fmax(a, b)
}
