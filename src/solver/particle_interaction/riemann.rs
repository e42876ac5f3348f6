//! The approximate Riemann solvers and the repulsive-force pair routines
//! that use them (iRiemannSolver = 1, 2):
//!
//! - approx_RiemannSolver_Conservative_2D (Vila 1999) with the
//!   self/celij_BC_Monaghan_RiemannConservative_2D routines and their
//!   `_FloatingBodies_` forms: the fluid carries volume, mass, momentum and
//!   total energy (pVol, Volrho, Volrhou, Volrhow, VolTotalE), and the pair
//!   terms are fluxes through the mid-point interface;
//! - approx_RiemannSolver_NonConservative_2D (Parshikov et al. 2000) with
//!   self/celij_BC_Monaghan_RiemannNonConservative_2D and their
//!   `_FloatingBodies_` forms: the usual SPH variables, with the interface
//!   pressure and velocity of the Riemann problem in the pressure and
//!   continuity terms;
//! - limiter_betaMinMod_2D, the beta-MinMod slope limiter of the MUSCL
//!   reconstruction (iTVD = 1).
//!
//! Both solvers are HLLC solvers in the frame of the pair axis. Slips of the
//! original kept here: the non-floating self routine of the
//! non-conservative form writes a debugging record to unit 146 (`fort.146`)
//! for the pair (8496, 8504) from step 29 on; the floating-body self routine
//! of that form computes the vorticity whether or not i_vort is set; in the
//! floating-body celij routine of that form the wall viscosity on a
//! floating wall particle takes the volume of the fluid particle, in the
//! self routine that of the wall particle.
//!
//! The kernel is a type parameter (the hot loop is compiled per kernel);
//! the viscosity and the floating-body form are chosen per pair at run time
//! to keep the number of compiled loops small.

use super::monaghan::{self, wall_visc, wall_wall_terms};
use super::monaghan_bc::BodyOps;
use super::{pair_start_terms, xsph_terms, AcGlobal, AxOps, PairStart, SphAcc};
use crate::accumulators;
use crate::fortran::intrinsics::{fmax, fmin, powi_rt32, powr32};
use crate::solver::calc_viscosity::{Artificial, Grad, Laminar, LaminarSps, ViscArgs, Viscosity};
use crate::solver::calculations::{equation_of_state, gradients_terms, vorticity_terms};
use crate::solver::common::Common;
use crate::solver::kernels::Kernel;
use crate::solver::parameters::{
    EquationOfState, KernelCorrection, Options, Riemann, ViscosityKind,
};
use crate::solver::real::Real;
use crate::solver::sweep::{terms, Kinds, Pair, PairKey, PairTerms, Par};

/// Port of limiter_betaMinMod_2D: the limited increments of one variable at
/// the two sides of the interface, `(del_phi_lim_i, del_phi_lim_j)`.
#[inline(always)]
pub fn limiter(beta_lim: f32, delphi_i: f32, delphi_j: f32, d_phi_ij: f32) -> (f32, f32) {
    let diff_factor = 0.5f32;
    if delphi_j > 0.0 {
        let del_phi_lim = fmax(
            fmax(0.0, fmin(beta_lim * delphi_i, delphi_j)),
            fmin(delphi_i, beta_lim * delphi_j),
        );
        if del_phi_lim > d_phi_ij && del_phi_lim.abs() > 0.0 {
            let (fi, fj) = if delphi_i > delphi_j {
                (diff_factor, 0.0)
            } else {
                (0.0, diff_factor)
            };
            (d_phi_ij * fi, d_phi_ij * fj)
        } else {
            (del_phi_lim, del_phi_lim)
        }
    } else {
        let del_phi_lim = fmin(
            fmin(0.0, fmax(beta_lim * delphi_i, delphi_j)),
            fmax(delphi_i, beta_lim * delphi_j),
        );
        if del_phi_lim < d_phi_ij && del_phi_lim.abs() > 0.0 {
            let (fi, fj) = if delphi_i < delphi_j {
                (diff_factor, 0.0)
            } else {
                (0.0, diff_factor)
            };
            (d_phi_ij * fi, d_phi_ij * fj)
        } else {
            (del_phi_lim, del_phi_lim)
        }
    }
}

/// `delphi = d/dx * dx + d/dz * dz` with the f64 distances of kind_XZ = 8.
#[inline(always)]
fn slope<X: Real>(ddx: f32, ddz: f32, dx: X, dz: X) -> f32 {
    (X::w(ddx) * dx + X::w(ddz) * dz).r4()
}

/// The interface offsets of the MUSCL reconstruction: (dx_i, dz_i, dx_j, dz_j).
#[inline(always)]
fn muscl_offsets<X: Real>(c: &Common<X>, i: usize, j: usize) -> (X, X, X, X) {
    let x_ij_av = X::w(0.5) * (c.part.xp[i] + c.part.xp[j]);
    let z_ij_av = X::w(0.5) * (c.part.zp[i] + c.part.zp[j]);
    let dx_i = x_ij_av - c.part.xp[i];
    let dz_i = z_ij_av - c.part.zp[i];
    let dx_j = -(x_ij_av - c.part.xp[j]);
    let dz_j = -(z_ij_av - c.part.zp[j]);
    (dx_i, dz_i, dx_j, dz_j)
}

/// The state of the left and right sides in the pair frame.
struct Sides {
    u_L: f32,
    w_L: f32,
    u_R: f32,
    w_R: f32,
    rho_L: f32,
    rho_R: f32,
    /// Total energy per volume of each side.
    E_L: f32,
    E_R: f32,
    /// Thermal energy the equation of state is called with on each side.
    TE_L: f32,
    TE_R: f32,
    u_0_R: f32,
}

/// The HLLC state at x/t = u_0_R, rotated back: (rho_a, u_a, w_a, E_a, p_a, TE_a)
/// after the star-region estimate of the chosen equation of state. `None`
/// where no wave pattern matches (NaN input): the original stops there.
#[inline(always)]
fn hllc<X: Real>(
    c: &Common<X>,
    eos: EquationOfState,
    s: &Sides,
    cos_theta: f32,
    sin_theta: f32,
) -> Option<(f32, f32, f32, f32, f32, f32)> {
    let (u_L, w_L, u_R, w_R) = (s.u_L, s.w_L, s.u_R, s.w_R);
    let (rho_L, rho_R, E_L, E_R) = (s.rho_L, s.rho_R, s.E_L, s.E_R);
    let (p_L, cs_L) = equation_of_state(c, eos, rho_L, s.TE_L);
    let (p_R, cs_R) = equation_of_state(c, eos, rho_R, s.TE_R);
    let mut rho_star = 0.0f32;
    let (u_star, p_star) = match eos {
        EquationOfState::Tait => {
            let u_star = 0.5 * (u_L + u_R) + (cs_L - cs_R) / (c.phys.gamma - 1.0);
            let cs_star = 0.5 * (cs_L + cs_R) + 0.25 * (c.phys.gamma - 1.0) * (u_L - u_R);
            let rho_star_over_rho0 = powr32(cs_star / c.phys.cs0, 1.0f32 / 3.0f32);
            rho_star = rho_star_over_rho0 * c.phys.rho0;
            let p_star = c.phys.B * (powi_rt32(rho_star_over_rho0, c.phys.i_gamma) - 1.0);
            (u_star, p_star)
        }
        EquationOfState::Morris => {
            let u_star = (u_R * rho_R * cs_R + u_L * rho_L * cs_L - p_R + p_L)
                / (rho_L * cs_L + rho_R * cs_R);
            let p_star = (p_R * rho_L * cs_L + p_L * rho_R * cs_R
                - rho_L * cs_L * rho_R * cs_R * (u_R - u_L))
                / (rho_L * cs_L + rho_R * cs_R);
            rho_star = ((p_star - 0.0) / (c.phys.cs0 * c.phys.cs0)) + c.phys.rho0;
            (u_star, p_star)
        }
        EquationOfState::IdealGas => {
            // The original first takes the mean-value estimate and then
            // overwrites it with the acoustic one; only the latter counts.
            let p_star = (p_R * rho_L * cs_L + p_L * rho_R * cs_R
                - rho_L * cs_L * rho_R * cs_R * (u_R - u_L))
                / (rho_L * cs_L + rho_R * cs_R);
            let u_star = (u_R * rho_R * cs_R + u_L * rho_L * cs_L - p_R + p_L)
                / (rho_L * cs_L + rho_R * cs_R);
            (u_star, p_star)
        }
    };
    let wave = |p_K: f32, rho_K: f32, cs_K: f32| -> f32 {
        if p_star < p_K {
            1.0
        } else if p_star > 1.0 * p_K {
            if eos == EquationOfState::IdealGas {
                let rho_starK = rho_K * powr32(p_star / p_K, 1.0 / c.phys.gamma);
                (((p_K - p_star) / ((rho_K / rho_starK) - 1.0)) / (c.phys.gamma * p_K)).sqrt()
            } else {
                let d_rho_starK = rho_K - rho_star;
                if d_rho_starK > 0.0 {
                    ((rho_star / rho_K) * (p_star - p_K) / d_rho_starK).sqrt() / cs_K
                } else {
                    1.0
                }
            }
        } else {
            1.0
        }
    };
    let q_L = wave(p_L, rho_L, cs_L);
    let S_L = u_L - cs_L * q_L;
    let q_R = wave(p_R, rho_R, cs_R);
    let S_R = u_R + cs_R * q_R;
    let S_star = u_star;
    let x_over_t = s.u_0_R;
    let star = |rho_K: f32, u_K: f32, w_K: f32, E_K: f32, p_K: f32, S_K: f32| {
        let Q_factor = rho_K * ((S_K - u_K) / (S_K - S_star));
        let rho_HLLC = Q_factor;
        let rho_u_HLLC = S_star * Q_factor;
        let rho_w_HLLC = w_K * Q_factor;
        let E_HLLC =
            Q_factor * ((E_K / rho_K) + (S_star - u_K) * (S_star + p_K / (rho_K * (S_K - u_K))));
        (
            rho_HLLC,
            rho_u_HLLC / rho_HLLC,
            rho_w_HLLC / rho_HLLC,
            E_HLLC,
        )
    };
    let (rho_HLLC, u_HLLC, w_HLLC, E_HLLC) = if S_L > x_over_t {
        (rho_L, u_L, w_L, E_L)
    } else if S_star >= x_over_t {
        star(rho_L, u_L, w_L, E_L, p_L, S_L)
    } else if S_R >= x_over_t {
        star(rho_R, u_R, w_R, E_R, p_R, S_R)
    } else if S_R < x_over_t {
        (rho_R, u_R, w_R, E_R)
    } else {
        return None;
    };
    let rho_a = rho_HLLC;
    let u_a = u_HLLC * cos_theta - w_HLLC * sin_theta;
    let w_a = u_HLLC * sin_theta + w_HLLC * cos_theta;
    let E_a = E_HLLC;
    let TE_a = E_a / rho_a - 0.5 * (u_a * u_a + w_a * w_a);
    let (p_a, _cs_a) = equation_of_state(c, eos, rho_a, TE_a);
    Some((rho_a, u_a, w_a, E_a, p_a, TE_a))
}

/// The pair axis: (cos_theta, sin_theta) of the direction from i to j.
#[inline(always)]
fn axis<X: Real>(drx: X, drz: X, rr2: f32) -> (f32, f32) {
    let one_over_rad = 1.0 / rr2.sqrt();
    let sin_theta = (-(drz * X::w(one_over_rad))).r4();
    let cos_theta = (-(drx * X::w(one_over_rad))).r4();
    (cos_theta, sin_theta)
}

/// Port of approx_RiemannSolver (approx_RiemannSolver_Conservative_2D):
/// (u_a, w_a, rho_a, p_a, E_a, u_0, w_0) at the interface of i and j.
#[inline(always)]
pub fn approx_RiemannSolver_Conservative<X: Real>(
    c: &Common<X>,
    eos: EquationOfState,
    i: usize,
    j: usize,
    drx: X,
    drz: X,
    rr2: f32,
    drho: f32,
    drhou: f32,
    drhow: f32,
    dTotalE: f32,
) -> Option<[f32; 7]> {
    let (cos_theta, sin_theta) = axis(drx, drz, rr2);
    let (u_ij, w_ij, u_ji, w_ji, rho_ij, rho_ji, E_ij, E_ji);
    if c.cons.iTVD != 1 {
        u_ij = c.part.up[i];
        w_ij = c.part.wp[i];
        u_ji = c.part.up[j];
        w_ji = c.part.wp[j];
        rho_ij = c.part.rhop[i];
        rho_ji = c.part.rhop[j];
        E_ij = c.cons.TotalE[i];
        E_ji = c.cons.TotalE[j];
    } else {
        let (dx_i, dz_i, dx_j, dz_j) = muscl_offsets(c, i, j);
        let delrhou_i = slope(c.visc.drhoudx_CSPHo[i], c.visc.drhoudz_CSPHo[i], dx_i, dz_i);
        let delrhow_i = slope(c.visc.drhowdx_CSPHo[i], c.visc.drhowdz_CSPHo[i], dx_i, dz_i);
        let delrho_i = slope(c.visc.drhodx_CSPHo[i], c.visc.drhodz_CSPHo[i], dx_i, dz_i);
        let delrhou_j = slope(c.visc.drhoudx_CSPHo[j], c.visc.drhoudz_CSPHo[j], dx_j, dz_j);
        let delrhow_j = slope(c.visc.drhowdx_CSPHo[j], c.visc.drhowdz_CSPHo[j], dx_j, dz_j);
        let delrho_j = slope(c.visc.drhodx_CSPHo[j], c.visc.drhodz_CSPHo[j], dx_j, dz_j);
        let delE_i = slope(
            c.visc.dTotalEdx_CSPHo[i],
            c.visc.dTotalEdz_CSPHo[i],
            dx_i,
            dz_i,
        );
        let delE_j = slope(
            c.visc.dTotalEdx_CSPHo[j],
            c.visc.dTotalEdz_CSPHo[j],
            dx_j,
            dz_j,
        );
        let b = c.cons.beta_lim;
        let (rhou_i, rhou_j) = limiter(b, delrhou_i, delrhou_j, -drhou);
        let (rhow_i, rhow_j) = limiter(b, delrhow_i, delrhow_j, -drhow);
        let (e_i, e_j) = limiter(b, delE_i, delE_j, -dTotalE);
        let (r_i, r_j) = limiter(b, delrho_i, delrho_j, -drho);
        rho_ij = c.part.rhop[i] + r_i;
        rho_ji = c.part.rhop[j] - r_j;
        u_ij = c.part.up[i] + rhou_i / rho_ij;
        w_ij = c.part.wp[i] + rhow_i / rho_ij;
        u_ji = c.part.up[j] - rhou_j / rho_ji;
        w_ji = c.part.wp[j] - rhow_j / rho_ji;
        E_ij = c.cons.TotalE[i] + e_i;
        E_ji = c.cons.TotalE[j] - e_j;
    }
    let u_L = u_ij * cos_theta + w_ij * sin_theta;
    let w_L = -u_ij * sin_theta + w_ij * cos_theta;
    let u_R = u_ji * cos_theta + w_ji * sin_theta;
    let w_R = -u_ji * sin_theta + w_ji * cos_theta;
    let (rho_L, rho_R, E_L, E_R) = (rho_ij, rho_ji, E_ij, E_ji);
    let u_0 = 0.5 * (u_ij + u_ji);
    let w_0 = 0.5 * (w_ij + w_ji);
    let u_0_R = u_0 * cos_theta + w_0 * sin_theta;
    // Water: the equation of state is called with the total energy in the
    // thermal-energy slot (the Tait and Morris forms ignore it); the ideal
    // gas gets the thermal energy of each side.
    let (TE_L, TE_R) = if eos != EquationOfState::IdealGas {
        (E_L, E_R)
    } else {
        (
            E_L / rho_L - 0.5 * (u_L * u_L + w_L * w_L),
            E_R / rho_R - 0.5 * (u_R * u_R + w_R * w_R),
        )
    };
    let s = Sides {
        u_L,
        w_L,
        u_R,
        w_R,
        rho_L,
        rho_R,
        E_L,
        E_R,
        TE_L,
        TE_R,
        u_0_R,
    };
    let (rho_a, u_a, w_a, E_a, p_a, _TE_a) = hllc(c, eos, &s, cos_theta, sin_theta)?;
    Some([u_a, w_a, rho_a, p_a, E_a, u_0, w_0])
}

/// Port of approx_RiemannSolver (approx_RiemannSolver_NonConservative_2D):
/// (u_a, w_a, rho_a, p_a, TE_a) at the interface of i and j.
#[inline(always)]
pub fn approx_RiemannSolver_NonConservative<X: Real>(
    c: &Common<X>,
    eos: EquationOfState,
    i: usize,
    j: usize,
    drx: X,
    drz: X,
    rr2: f32,
) -> Option<[f32; 5]> {
    let (cos_theta, sin_theta) = axis(drx, drz, rr2);
    let (u_ij, w_ij, u_ji, w_ji, rho_ij, rho_ji, TE_ij, TE_ji);
    if c.cons.iTVD != 1 {
        u_ij = c.part.up[i];
        w_ij = c.part.wp[i];
        u_ji = c.part.up[j];
        w_ji = c.part.wp[j];
        rho_ij = c.part.rhop[i];
        rho_ji = c.part.rhop[j];
        TE_ij = c.part.TEp[i];
        TE_ji = c.part.TEp[j];
    } else {
        let (dx_i, dz_i, dx_j, dz_j) = muscl_offsets(c, i, j);
        let delu_i = slope(c.visc.dudx_CSPHo[i], c.visc.dudz_CSPHo[i], dx_i, dz_i);
        let delw_i = slope(c.visc.dwdx_CSPHo[i], c.visc.dwdz_CSPHo[i], dx_i, dz_i);
        let delrho_i = slope(c.visc.drhodx_CSPHo[i], c.visc.drhodz_CSPHo[i], dx_i, dz_i);
        let delu_j = slope(c.visc.dudx_CSPHo[j], c.visc.dudz_CSPHo[j], dx_j, dz_j);
        let delw_j = slope(c.visc.dwdx_CSPHo[j], c.visc.dwdz_CSPHo[j], dx_j, dz_j);
        let delrho_j = slope(c.visc.drhodx_CSPHo[j], c.visc.drhodz_CSPHo[j], dx_j, dz_j);
        let delTE_i = slope(c.visc.dTEdx_CSPHo[i], c.visc.dTEdz_CSPHo[i], dx_i, dz_i);
        let delTE_j = slope(c.visc.dTEdx_CSPHo[j], c.visc.dTEdz_CSPHo[j], dx_j, dz_j);
        let d_rho_ij = c.part.rhop[j] - c.part.rhop[i];
        let d_u_ij = c.part.up[j] - c.part.up[i];
        let d_w_ij = c.part.wp[j] - c.part.wp[i];
        let d_TE_ij = c.part.TEp[j] - c.part.TEp[i];
        let b = c.cons.beta_lim;
        let (u_i, u_j) = limiter(b, delu_i, delu_j, d_u_ij);
        let (w_i, w_j) = limiter(b, delw_i, delw_j, d_w_ij);
        let (te_i, te_j) = limiter(b, delTE_i, delTE_j, d_TE_ij);
        let (r_i, r_j) = limiter(b, delrho_i, delrho_j, d_rho_ij);
        rho_ij = c.part.rhop[i] + r_i;
        rho_ji = c.part.rhop[j] - r_j;
        u_ij = c.part.up[i] + u_i;
        w_ij = c.part.wp[i] + w_i;
        u_ji = c.part.up[j] - u_j;
        w_ji = c.part.wp[j] - w_j;
        TE_ij = c.part.TEp[i] + te_i;
        TE_ji = c.part.TEp[j] - te_j;
    }
    let u_L = u_ij * cos_theta + w_ij * sin_theta;
    let w_L = -u_ij * sin_theta + w_ij * cos_theta;
    let u_R = u_ji * cos_theta + w_ji * sin_theta;
    let w_R = -u_ji * sin_theta + w_ji * cos_theta;
    let (rho_L, rho_R, TE_L, TE_R) = (rho_ij, rho_ji, TE_ij, TE_ji);
    let TotalE_L = rho_L * (TE_L + 0.5 * (u_L * u_L + w_L * w_L));
    let TotalE_R = rho_R * (TE_R + 0.5 * (u_R * u_R + w_R * w_R));
    let u_0 = 0.5 * (u_ij + u_ji);
    let w_0 = 0.5 * (w_ij + w_ji);
    let u_0_R = u_0 * cos_theta + w_0 * sin_theta;
    let s = Sides {
        u_L,
        w_L,
        u_R,
        w_R,
        rho_L,
        rho_R,
        E_L: TotalE_L,
        E_R: TotalE_R,
        TE_L,
        TE_R,
        u_0_R,
    };
    let (rho_a, u_a, w_a, _TotalE_a, p_a, TE_a) = hllc(c, eos, &s, cos_theta, sin_theta)?;
    Some([u_a, w_a, rho_a, p_a, TE_a])
}

/// The viscous terms of the model chosen at run time.
#[derive(Clone, Copy)]
enum ViscT {
    Artificial([f32; 4]),
    Laminar([f32; 4]),
    LaminarSps([[f32; 4]; 2]),
}

impl ViscT {
    /// `call viscosity(...)`: the terms and (term2i, term2j).
    #[inline(always)]
    fn terms<X: Real>(
        kind: ViscosityKind,
        c: &Common<X>,
        a: &ViscArgs<X>,
        i: usize,
        j: usize,
        g: &Grad,
    ) -> ViscT {
        match kind {
            ViscosityKind::Artificial => ViscT::Artificial(Artificial::terms(c, a, i, j, g).0),
            ViscosityKind::Laminar => ViscT::Laminar(Laminar::terms(c, a, i, j, g).0),
            ViscosityKind::LaminarSps => ViscT::LaminarSps(LaminarSps::terms(c, a, i, j, g).0),
        }
    }
    #[inline(always)]
    fn add_i(&self, ax: &mut f32, az: &mut f32) {
        match self {
            ViscT::Artificial(t) => Artificial::add_i(ax, az, t),
            ViscT::Laminar(t) => Laminar::add_i(ax, az, t),
            ViscT::LaminarSps(t) => LaminarSps::add_i(ax, az, t),
        }
    }
    #[inline(always)]
    fn add_j(&self, ax: &mut f32, az: &mut f32) {
        match self {
            ViscT::Artificial(t) => Artificial::add_j(ax, az, t),
            ViscT::Laminar(t) => Laminar::add_j(ax, az, t),
            ViscT::LaminarSps(t) => LaminarSps::add_j(ax, az, t),
        }
    }
}

/// `call MonaghanBC(...)` of the floating-body form chosen at run time.
#[inline(always)]
fn wall_force<X: Real>(
    c: &Common<X>,
    fr: &mut BodyOps,
    fb: bool,
    amc: bool,
    iip: usize,
    jjp: usize,
    drx: X,
    drz: X,
    duxp: f32,
    duzp: f32,
) -> (f32, f32) {
    monaghan::wall_force(c, fr, fb, amc, iip, jjp, drx, drz, duxp, duzp)
}

/// Run-time choices of a Riemann sweep.
#[derive(Clone, Copy)]
struct Choice {
    corr: KernelCorrection,
    amc: bool,
    fb: bool,
    eos: EquationOfState,
    visc: ViscosityKind,
}

/// `x += v` (`sub` false) or `x -= v`.
#[derive(Clone, Copy, Default)]
struct SOp(bool, f32);

impl SOp {
    #[inline(always)]
    fn apply(self, x: &mut f32) {
        if self.0 {
            *x -= self.1;
        } else {
            *x += self.1;
        }
    }
}

/// The fluid-fluid part of a Riemann pair's terms (after the pressure
/// flux, which is in the (ax, az) updates).
#[derive(Clone, Copy)]
struct RiemannFluid {
    /// CSPH gradients (subtracted): conservative form drho, drhou, drhow,
    /// dTotalE; non-conservative form the basic du, dw, drho, dTE.
    grad: [[f32; 8]; 2],
    visc: ViscT,
    ar: [SOp; 2],
    aTE: [SOp; 2],
    /// Conservative form: the volume rates (subtracted).
    aVol: Option<[f32; 2]>,
    /// XSPH: (ux, wx) taken from i, then given to j.
    xsph: [f32; 4],
    curl: Option<[f32; 4]>,
}

/// What one pair of the Riemann routines adds.
#[derive(Clone, Copy)]
pub struct RiemannT {
    ops_i: AxOps,
    ops_j: AxOps,
    fluid: Option<RiemannFluid>,
    kc: [Option<(f32, f32)>; 2],
    visc_dt: f32,
    body: BodyOps,
    /// The Riemann solver found no wave pattern for this pair.
    problem: bool,
    /// The unit-146 debugging record of the non-conservative self routine.
    fort146: bool,
}

accumulators!(
    /// The sums only the Riemann pair bodies add to.
    RiemannExtraAcc {
        part.aVol,
        visc.drhoudx_CSPH, visc.drhoudz_CSPH, visc.drhowdx_CSPH, visc.drhowdz_CSPH,
        visc.dTotalEdx_CSPH, visc.dTotalEdz_CSPH,
    }
);

/// The sums of the Riemann pair bodies.
pub struct RiemannAcc {
    base: SphAcc,
    extra: RiemannExtraAcc,
}

/// The pair body of self/celij_BC_Monaghan[_FloatingBodies]_Riemann
/// [Non]Conservative_2D (the pair's `celij` flag selects the routine).
struct RiemannTerms<K, const CONSERVATIVE: bool> {
    ch: Choice,
    _k: std::marker::PhantomData<K>,
}

impl<K: Kernel, const CONSERVATIVE: bool> RiemannTerms<K, CONSERVATIVE> {
    /// Body of self/celij_BC_Monaghan[_FloatingBodies]_RiemannConservative_2D.
    #[inline(always)]
    fn conservative<X: Real>(&self, c: &Common<X>, p: &Pair<X>) -> RiemannT {
        let ch = self.ch;
        let (i, j) = (p.i as usize, p.j as usize);
        let (drx, drz, rr2) = (p.drx, p.drz, p.rr2);
        let st = pair_start_terms::<X, K>(c, ch.corr, i, j, drx, drz, rr2);
        let (dux, duz, g) = (st.dux, st.duz, st.g);
        let (frxi, frzi, frxj, frzj) = (g.frxi, g.frzi, g.frxj, g.frzj);
        // The tensile-correction terms the original computes here are never
        // used by these routines.
        // Separate locals, put together at the end (see the Monaghan routine).
        let (mut ops_i, mut ops_j) = (AxOps::default(), AxOps::default());
        let mut fluid = None;
        let mut body = BodyOps::default();

        let nb = c.phys.nb as usize;
        let nbfm = c.moving.nbfm.max(0) as usize;
        if i > nb && j > nb {
            let drho = c.part.rhop[i] - c.part.rhop[j];
            let drhou = c.cons.Volrhou[i] / c.filter.pVol[i] - c.cons.Volrhou[j] / c.filter.pVol[j];
            let drhow = c.cons.Volrhow[i] / c.filter.pVol[i] - c.cons.Volrhow[j] / c.filter.pVol[j];
            let dTotalE = c.cons.TotalE[i] - c.cons.TotalE[j];
            let Some([u_a, w_a, rho_a, p_a, TotalE_a, u_0, w_0]) =
                approx_RiemannSolver_Conservative(
                    c, ch.eos, i, j, drx, drz, rr2, drho, drhou, drhow, dTotalE,
                )
            else {
                return RiemannT::new(&st, Default::default(), None, body, (true, false));
            };
            let p_v_x1 = rho_a * u_a * (u_a - u_0) + p_a;
            let p_v_x3 = rho_a * w_a * (u_a - u_0);
            let p_v_z1 = rho_a * u_a * (w_a - w_0);
            let p_v_z3 = rho_a * w_a * (w_a - w_0) + p_a;
            let frx_tmpj = c.filter.pVol[j] * 2.0 * frxi;
            let frz_tmpj = c.filter.pVol[j] * 2.0 * frzi;
            let frx_tmpi = c.filter.pVol[i] * 2.0 * frxj;
            let frz_tmpi = c.filter.pVol[i] * 2.0 * frzj;
            ops_i.sub(
                p_v_x1 * frx_tmpj + p_v_x3 * frz_tmpj,
                p_v_z1 * frx_tmpj + p_v_z3 * frz_tmpj,
            );
            ops_j.add(
                p_v_x1 * frx_tmpi + p_v_x3 * frz_tmpi,
                p_v_z1 * frx_tmpi + p_v_z3 * frz_tmpi,
            );

            let grad = gradients_terms_Conservative(c, i, j, drho, drhou, drhow, dTotalE, &g);
            let visc = ViscT::terms(ch.visc, c, &st.visc, i, j, &g);

            let dot2ai = (u_a - u_0) * frx_tmpi + (w_a - w_0) * frz_tmpi;
            let dot2aj = (u_a - u_0) * frx_tmpj + (w_a - w_0) * frz_tmpj;
            let dot2i = dux * frxi + duz * frzi;
            let dot2j = dux * frxj + duz * frzj;
            fluid = Some(RiemannFluid {
                grad,
                visc,
                ar: [SOp(true, rho_a * dot2aj), SOp(false, rho_a * dot2ai)],
                aTE: [
                    SOp(
                        true,
                        TotalE_a * dot2aj + p_a * (u_a * frx_tmpj + w_a * frz_tmpj),
                    ),
                    SOp(
                        false,
                        TotalE_a * dot2ai + p_a * (u_a * frx_tmpi + w_a * frz_tmpi),
                    ),
                ],
                aVol: Some([dot2i * c.filter.pVol[j], dot2j * c.filter.pVol[i]]),
                xsph: xsph_terms(c, j, &st, c.part.pm[i]),
                curl: if c.clock.ipoute == 1 && c.visc.i_vort == 1 {
                    Some(vorticity_terms(c, i, j, dux, duz, &g))
                } else {
                    None
                },
            });
        } else if i > nb && j <= nb {
            let (fxbMON, fzbMON) =
                wall_force(c, &mut body, ch.fb, ch.amc, i, j, drx, drz, dux, duz);
            ops_i.add(fxbMON * c.part.rhop[i], fzbMON * c.part.rhop[i]);
            if ch.fb && j > nbfm {
                ops_j.sub(fxbMON * c.cons.Volrho[i], fzbMON * c.cons.Volrho[i]);
            }
        } else if j > nb && i <= nb {
            let (fxbMON, fzbMON) =
                wall_force(c, &mut body, ch.fb, ch.amc, j, i, -drx, -drz, -dux, -duz);
            ops_j.add(fxbMON * c.part.rhop[j], fzbMON * c.part.rhop[j]);
            if ch.fb && i > nbfm {
                ops_i.sub(fxbMON * c.cons.Volrho[j], fzbMON * c.cons.Volrho[j]);
            }
        } else if ch.fb {
            (ops_i, ops_j) = wall_wall_terms(c, &mut body, ch.amc, i, j, drx, drz, dux, duz);
        }
        RiemannT::new(&st, (ops_i, ops_j), fluid, body, (false, false))
    }

    /// Body of self/celij_BC_Monaghan[_FloatingBodies]_RiemannNonConservative_2D
    /// (the celij and self forms differ, see the module doc).
    #[inline(always)]
    fn nonconservative<X: Real>(&self, c: &Common<X>, p: &Pair<X>) -> RiemannT {
        let ch = self.ch;
        let (i, j) = (p.i as usize, p.j as usize);
        let (drx, drz, rr2) = (p.drx, p.drz, p.rr2);
        let celij = p.celij;
        let st = pair_start_terms::<X, K>(c, ch.corr, i, j, drx, drz, rr2);
        let (dux, duz, g) = (st.dux, st.duz, st.g);
        let (frxi, frzi, frxj, frzj) = (g.frxi, g.frzi, g.frxj, g.frzj);
        // Separate locals, put together at the end (see the Monaghan routine).
        let (mut ops_i, mut ops_j) = (AxOps::default(), AxOps::default());
        let mut fluid = None;
        let mut body = BodyOps::default();

        let fort146 = !celij && !ch.fb && c.clock.itime >= 29 && i == 8496 && j == 8504;

        let nb = c.phys.nb as usize;
        let nbfm = c.moving.nbfm.max(0) as usize;
        if i > nb && j > nb {
            let Some([u_a, w_a, _rho_a, p_a, _TE_a]) =
                approx_RiemannSolver_NonConservative(c, ch.eos, i, j, drx, drz, rr2)
            else {
                return RiemannT::new(&st, Default::default(), None, body, (true, fort146));
            };
            let frx_tmpj = c.filter.pVol[j] * 2.0 * frxi;
            let frz_tmpj = c.filter.pVol[j] * 2.0 * frzi;
            let frx_tmpi = c.filter.pVol[i] * 2.0 * frxj;
            let frz_tmpi = c.filter.pVol[i] * 2.0 * frzj;
            let p_v_x1 = p_a;
            let p_v_z1 = p_a;
            ops_i.sub(
                p_v_x1 * frx_tmpj * c.filter.one_over_rhop[i],
                p_v_z1 * frz_tmpj * c.filter.one_over_rhop[i],
            );
            ops_j.add(
                p_v_x1 * frx_tmpi * c.filter.one_over_rhop[j],
                p_v_z1 * frz_tmpi * c.filter.one_over_rhop[j],
            );

            let grad = gradients_terms(c, i, j, dux, duz, &g);
            let visc = ViscT::terms(ch.visc, c, &st.visc, i, j, &g);

            let dot2ai = (u_a - c.part.up[j]) * frx_tmpi + (w_a - c.part.wp[j]) * frz_tmpi;
            let dot2aj = (u_a - c.part.up[i]) * frx_tmpj + (w_a - c.part.wp[i]) * frz_tmpj;

            // The floating-body self routine skips the i_vort test.
            let vort = if ch.fb && !celij {
                c.clock.ipoute == 1
            } else {
                c.clock.ipoute == 1 && c.visc.i_vort == 1
            };
            fluid = Some(RiemannFluid {
                grad,
                visc,
                ar: [
                    SOp(true, c.part.rhop[i] * dot2aj),
                    SOp(false, c.part.rhop[j] * dot2ai),
                ],
                aTE: [
                    SOp(true, p_a * dot2aj * c.filter.one_over_rhop[i]),
                    SOp(false, p_a * dot2ai * c.filter.one_over_rhop[j]),
                ],
                aVol: None,
                xsph: xsph_terms(c, j, &st, c.part.pm[i]),
                curl: if vort {
                    Some(vorticity_terms(c, i, j, dux, duz, &g))
                } else {
                    None
                },
            });
        } else if i > nb && j <= nb {
            let (fxbMON, fzbMON) =
                wall_force(c, &mut body, ch.fb, ch.amc, i, j, drx, drz, dux, duz);
            ops_i.add(fxbMON, fzbMON);
            let temp = wall_visc(c, i, drx, drz, frxi, frzi, rr2);
            ops_i.add(temp * dux, temp * duz);
            if ch.fb && j > nbfm {
                ops_j.sub(fxbMON * c.part.pm[i], fzbMON * c.part.pm[i]);
                let k = if celij { i } else { j };
                let temp = wall_visc(c, k, drx, drz, frxj, frzj, rr2);
                ops_j.sub(temp * dux * c.part.pm[i], temp * duz * c.part.pm[i]);
            }
        } else if j > nb && i <= nb {
            let (fxbMON, fzbMON) =
                wall_force(c, &mut body, ch.fb, ch.amc, j, i, -drx, -drz, -dux, -duz);
            ops_j.add(fxbMON, fzbMON);
            let temp = wall_visc(c, j, drx, drz, frxj, frzj, rr2);
            ops_j.sub(temp * dux, temp * duz);
            if ch.fb && i > nbfm {
                ops_i.sub(fxbMON * c.part.pm[j], fzbMON * c.part.pm[j]);
                let k = if celij { j } else { i };
                let temp = wall_visc(c, k, drx, drz, frxi, frzi, rr2);
                ops_i.add(temp * dux * c.part.pm[j], temp * duz * c.part.pm[j]);
            }
        } else if ch.fb {
            (ops_i, ops_j) = wall_wall_terms(c, &mut body, ch.amc, i, j, drx, drz, dux, duz);
        }
        RiemannT::new(&st, (ops_i, ops_j), fluid, body, (false, fort146))
    }
}

impl RiemannT {
    /// The terms of a pair: KC's and visc_dt from the pair's start, then
    /// what its branch computed; `flags`: (problem, fort146).
    #[inline(always)]
    fn new<X: Real>(
        st: &PairStart<X>,
        (ops_i, ops_j): (AxOps, AxOps),
        fluid: Option<RiemannFluid>,
        body: BodyOps,
        (problem, fort146): (bool, bool),
    ) -> RiemannT {
        RiemannT {
            ops_i,
            ops_j,
            fluid,
            kc: st.kc,
            visc_dt: st.visc_dt,
            body,
            problem,
            fort146,
        }
    }
}

/// One side's CSPH gradient sums in the Riemann accumulators.
///
/// # Safety
/// The caller owns index k.
#[inline(always)]
unsafe fn riemann_side<const CONSERVATIVE: bool>(
    a: &RiemannAcc,
    k: usize,
    side: usize,
    t: &RiemannT,
) {
    let (b, e) = (&a.base, &a.extra);
    let (ax, az) = (b.ax.at(k), b.az.at(k));
    if side == 0 {
        t.ops_i.apply(ax, az);
    } else {
        t.ops_j.apply(ax, az);
    }
    if let Some(f) = &t.fluid {
        let gr = &f.grad[side];
        if CONSERVATIVE {
            for (col, v) in [
                &b.drhodx_CSPH,
                &b.drhodz_CSPH,
                &e.drhoudx_CSPH,
                &e.drhoudz_CSPH,
                &e.drhowdx_CSPH,
                &e.drhowdz_CSPH,
                &e.dTotalEdx_CSPH,
                &e.dTotalEdz_CSPH,
            ]
            .into_iter()
            .zip(gr)
            {
                *col.at(k) -= v;
            }
        } else {
            b.grads(k).sub(gr);
        }
        if side == 0 {
            f.visc.add_i(ax, az);
        } else {
            f.visc.add_j(ax, az);
        }
        f.ar[side].apply(b.ar.at(k));
        if let Some(v) = f.aVol {
            *e.aVol.at(k) -= v[side];
        }
        f.aTE[side].apply(b.aTE.at(k));
        if side == 0 {
            *b.ux.at(k) -= f.xsph[0];
            *b.wx.at(k) -= f.xsph[1];
        } else {
            *b.ux.at(k) += f.xsph[2];
            *b.wx.at(k) += f.xsph[3];
        }
        if let Some(cu) = f.curl {
            *b.curl3y_a.at(k) += cu[2 * side];
            *b.curl3y_b.at(k) += cu[2 * side + 1];
        }
    }
    b.add_kc(k, t.kc[side]);
}

impl<X: Real, K: Kernel, const CONSERVATIVE: bool> PairTerms<X> for RiemannTerms<K, CONSERVATIVE> {
    type T = RiemannT;
    type Acc = RiemannAcc;
    type G = AcGlobal;

    fn take(&self, c: &mut Common<X>) -> RiemannAcc {
        RiemannAcc {
            base: SphAcc::take(c),
            extra: RiemannExtraAcc::take(c),
        }
    }
    fn restore(&self, c: &mut Common<X>, acc: RiemannAcc) {
        acc.base.restore(c);
        acc.extra.restore(c);
    }
    fn new_global(&self) -> AcGlobal {
        AcGlobal::default()
    }

    #[inline(always)]
    fn compute(&self, c: &Common<X>, p: &Pair<X>) -> RiemannT {
        if CONSERVATIVE {
            self.conservative(c, p)
        } else {
            self.nonconservative(c, p)
        }
    }

    #[inline(always)]
    unsafe fn apply_i(&self, a: &RiemannAcc, p: &Pair<X>, t: &RiemannT) {
        riemann_side::<CONSERVATIVE>(a, p.i as usize, 0, t);
    }
    #[inline(always)]
    unsafe fn apply_j(&self, a: &RiemannAcc, p: &Pair<X>, t: &RiemannT) {
        riemann_side::<CONSERVATIVE>(a, p.j as usize, 1, t);
    }

    #[inline(always)]
    fn global(&self, g: &mut AcGlobal, k: PairKey, p: &Pair<X>, t: &RiemannT) {
        g.add(k, t.visc_dt, &t.body);
        if t.problem && g.problem.is_none() {
            g.problem = Some((k, p.i as usize, p.j as usize));
        }
        if t.fort146 {
            g.fort146.push(k);
        }
    }

    fn finish(&self, c: &mut Common<X>, gs: Vec<AcGlobal>) {
        AcGlobal::finish(c, gs)
    }
}

/// The CSPH gradient terms of a conservative pair (the body of
/// gradients_calc_Conservative_2D), for i and for j, in the order drhodx,
/// drhodz, drhoudx, drhoudz, drhowdx, drhowdz, dTotalEdx, dTotalEdz; each
/// is subtracted from the particle's sum.
#[inline(always)]
pub fn gradients_terms_Conservative<X: Real>(
    c: &Common<X>,
    i: usize,
    j: usize,
    drho: f32,
    drhou: f32,
    drhow: f32,
    dTotalE: f32,
    g: &Grad,
) -> [[f32; 8]; 2] {
    let side = |V: f32, frx: f32, frz: f32| {
        let frx_norm = V * frx;
        let frz_norm = V * frz;
        [
            drho * frx_norm,
            drho * frz_norm,
            drhou * frx_norm,
            drhou * frz_norm,
            drhow * frx_norm,
            drhow * frz_norm,
            dTotalE * frx_norm,
            dTotalE * frz_norm,
        ]
    };
    [
        side(c.filter.pVol[j], g.frxi, g.frzi),
        side(c.filter.pVol[i], g.frxj, g.frzj),
    ]
}

/// The pair sweep of ac_2D / ac_Conservative_2D with the Riemann routines
/// the options select (repulsive-force walls).
pub fn sweep_riemann<X: Real>(c: &mut Common<X>, kinds: Kinds, opt: &Options, par: &Par) {
    let ch = Choice {
        corr: opt.correction,
        amc: opt.monaghan_ang_mom,
        fb: opt.floating_bodies,
        eos: opt.eos,
        visc: opt.viscosity,
    };
    crate::with_kernel!(opt.kernel, K => {
        if opt.riemann == Riemann::Conservative {
            let p = RiemannTerms::<K, true> { ch, _k: std::marker::PhantomData };
            terms(c, kinds, &p, par);
        } else {
            let p = RiemannTerms::<K, false> { ch, _k: std::marker::PhantomData };
            terms(c, kinds, &p, par);
        }
    });
}
