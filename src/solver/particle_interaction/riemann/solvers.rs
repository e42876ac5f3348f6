//! The approximate Riemann solvers (approx_RiemannSolver_Conservative and _NonConservative):
//! the MUSCL reconstruction with its slope limiter, and the HLLC flux between two particles.

use super::*;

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
pub(super) fn slope<X: Real>(ddx: f32, ddz: f32, dx: X, dz: X) -> f32 {
    (X::w(ddx) * dx + X::w(ddz) * dz).r4()
}

/// The interface offsets of the MUSCL reconstruction: (dx_i, dz_i, dx_j, dz_j).
#[inline(always)]
pub(super) fn muscl_offsets<X: Real>(c: &Common<X>, i: usize, j: usize) -> (X, X, X, X) {
    let x_ij_av = X::w(0.5) * (c.part.xp[i] + c.part.xp[j]);
    let z_ij_av = X::w(0.5) * (c.part.zp[i] + c.part.zp[j]);
    let dx_i = x_ij_av - c.part.xp[i];
    let dz_i = z_ij_av - c.part.zp[i];
    let dx_j = -(x_ij_av - c.part.xp[j]);
    let dz_j = -(z_ij_av - c.part.zp[j]);
    (dx_i, dz_i, dx_j, dz_j)
}

/// The state of the left and right sides in the pair frame.
pub(super) struct Sides {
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
pub(super) fn hllc<X: Real>(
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
    let (u_star, p_star, rho_star) = star_estimate(c, eos, s, (p_L, cs_L), (p_R, cs_R));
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

/// The star region's velocity, pressure and density (u_star, p_star,
/// rho_star) of the chosen equation of state: Tait from the characteristic
/// (two-rarefaction) estimate, Morris and the ideal gas from the acoustic
/// one (the ideal gas leaves rho_star at 0; it uses p_star instead).
#[inline(always)]
fn star_estimate<X: Real>(
    c: &Common<X>,
    eos: EquationOfState,
    s: &Sides,
    (p_L, cs_L): (f32, f32),
    (p_R, cs_R): (f32, f32),
) -> (f32, f32, f32) {
    let (u_L, u_R, rho_L, rho_R) = (s.u_L, s.u_R, s.rho_L, s.rho_R);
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
    (u_star, p_star, rho_star)
}

/// A velocity in the pair frame: (normal, tangential) components along the
/// axis (cos_theta, sin_theta).
#[inline(always)]
fn to_pair_frame(u: f32, w: f32, cos_theta: f32, sin_theta: f32) -> (f32, f32) {
    (
        u * cos_theta + w * sin_theta,
        -u * sin_theta + w * cos_theta,
    )
}

/// The pair axis: (cos_theta, sin_theta) of the direction from i to j.
#[inline(always)]
pub(super) fn axis<X: Real>(drx: X, drz: X, rr2: f32) -> (f32, f32) {
    let one_over_rad = 1.0 / rr2.sqrt();
    let sin_theta = (-(drz * X::w(one_over_rad))).r4();
    let cos_theta = (-(drx * X::w(one_over_rad))).r4();
    (cos_theta, sin_theta)
}

/// The two sides' states at the interface of i and j: velocity, density
/// and the energy variable (the total energy per volume in the conservative
/// form, the thermal energy in the non-conservative one); the particles'
/// own values, or with iTVD = 1 the limited MUSCL reconstruction.
struct Interface {
    u_ij: f32,
    w_ij: f32,
    u_ji: f32,
    w_ji: f32,
    rho_ij: f32,
    rho_ji: f32,
    e_ij: f32,
    e_ji: f32,
}

impl Interface {
    /// The two sides in the pair frame, with the energies `energies` gives
    /// from the rotated velocities (u_L, w_L, u_R, w_R) as [E_L, E_R, TE_L,
    /// TE_R], and the mean velocity (u_0, w_0) whose normal part is the
    /// HLLC's sampling speed.
    #[inline(always)]
    fn sides(
        &self,
        cos_theta: f32,
        sin_theta: f32,
        energies: impl FnOnce(f32, f32, f32, f32) -> [f32; 4],
    ) -> (Sides, f32, f32) {
        let (u_L, w_L) = to_pair_frame(self.u_ij, self.w_ij, cos_theta, sin_theta);
        let (u_R, w_R) = to_pair_frame(self.u_ji, self.w_ji, cos_theta, sin_theta);
        let u_0 = 0.5 * (self.u_ij + self.u_ji);
        let w_0 = 0.5 * (self.w_ij + self.w_ji);
        let (u_0_R, _) = to_pair_frame(u_0, w_0, cos_theta, sin_theta);
        let [E_L, E_R, TE_L, TE_R] = energies(u_L, w_L, u_R, w_R);
        let s = Sides {
            u_L,
            w_L,
            u_R,
            w_R,
            rho_L: self.rho_ij,
            rho_R: self.rho_ji,
            E_L,
            E_R,
            TE_L,
            TE_R,
            u_0_R,
        };
        (s, u_0, w_0)
    }
}

/// approx_RiemannSolver_Conservative_2D's interface states, from the
/// conserved variables' gradients (the differences `d` = drho, drhou,
/// drhow, dTotalE of j minus i).
#[inline(always)]
fn conservative_interface<X: Real>(c: &Common<X>, i: usize, j: usize, d: [f32; 4]) -> Interface {
    let [drho, drhou, drhow, dTotalE] = d;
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
    Interface {
        u_ij,
        w_ij,
        u_ji,
        w_ji,
        rho_ij,
        rho_ji,
        e_ij: E_ij,
        e_ji: E_ji,
    }
}

/// approx_RiemannSolver_NonConservative_2D's interface states, from the
/// primitive variables' gradients.
#[inline(always)]
fn nonconservative_interface<X: Real>(c: &Common<X>, i: usize, j: usize) -> Interface {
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
    Interface {
        u_ij,
        w_ij,
        u_ji,
        w_ji,
        rho_ij,
        rho_ji,
        e_ij: TE_ij,
        e_ji: TE_ji,
    }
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
    let f = conservative_interface(c, i, j, [drho, drhou, drhow, dTotalE]);
    // Water: the equation of state is called with the total energy in the
    // thermal-energy slot (the Tait and Morris forms ignore it); the ideal
    // gas gets the thermal energy of each side.
    let (s, u_0, w_0) = f.sides(cos_theta, sin_theta, |u_L, w_L, u_R, w_R| {
        let (rho_L, rho_R, E_L, E_R) = (f.rho_ij, f.rho_ji, f.e_ij, f.e_ji);
        let (TE_L, TE_R) = if eos != EquationOfState::IdealGas {
            (E_L, E_R)
        } else {
            (
                E_L / rho_L - 0.5 * (u_L * u_L + w_L * w_L),
                E_R / rho_R - 0.5 * (u_R * u_R + w_R * w_R),
            )
        };
        [E_L, E_R, TE_L, TE_R]
    });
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
    let f = nonconservative_interface(c, i, j);
    let (s, _, _) = f.sides(cos_theta, sin_theta, |u_L, w_L, u_R, w_R| {
        let (rho_L, rho_R, TE_L, TE_R) = (f.rho_ij, f.rho_ji, f.e_ij, f.e_ji);
        let TotalE_L = rho_L * (TE_L + 0.5 * (u_L * u_L + w_L * w_L));
        let TotalE_R = rho_R * (TE_R + 0.5 * (u_R * u_R + w_R * w_R));
        [TotalE_L, TotalE_R, TE_L, TE_R]
    });
    let (rho_a, u_a, w_a, _TotalE_a, p_a, TE_a) = hllc(c, eos, &s, cos_theta, sin_theta)?;
    Some([u_a, w_a, rho_a, p_a, TE_a])
}
