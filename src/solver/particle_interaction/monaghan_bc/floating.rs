//! The floating bodies' repulsive-force wall routines (monaghanBC_FloatingBodies_2D and its
//! angular-momentum form): boundary-boundary contacts with static and dynamic friction.

use super::*;

/// -1, 0 or 1.
#[inline(always)]
pub(super) fn sign3(x: f32) -> f32 {
    if x > 0.0 {
        1.0
    } else if x < 0.0 {
        -1.0
    } else {
        0.0
    }
}

/// Port of monaghanBC_FloatingBodies_2D: also boundary-boundary contacts
/// (iip a floating-body particle), with static/dynamic friction between
/// sliding faces.
pub struct FloatingBodies;
impl MonaghanBc for FloatingBodies {
    // Not inlined: the wall routines do not depend on the kernel or the
    // viscosity, so one copy per position type serves every pair loop
    // (inlining them into each loop multiplied the build time).
    #[inline(never)]
    fn bc<X: Real>(
        c: &Common<X>,
        fr: &mut BodyOps,
        iip: usize,
        jjp: usize,
        drx: X,
        drz: X,
        duxp: f32,
        duzp: f32,
    ) -> (f32, f32) {
        let nb = c.phys.nb as usize;
        let nbp1 = c.phys.nbp1 as usize;
        let nbfm = c.moving.nbfm.max(0) as usize;
        let (pdot3, xpp, deltappt) = wall_geometry(c, jjp, drx, drz);
        let Prx = xpp.abs() / deltappt;
        let mut q = wall_q(c, pdot3);
        if !(q < 1.0 && xpp.abs() < deltappt && ((iip > nb && pdot3 > 0.0) || iip < nbp1)) {
            return (0.0, 0.0);
        }
        let u_normal = duxp * c.bp.xnb[jjp] + duzp * c.bp.znb[jjp];
        let i_minus1 = c.bp.iBP_Pointer_Info[jjp][2] as usize;
        let i_plus1 = c.bp.iBP_Pointer_Info[jjp][3] as usize;
        let App = if iip > nb {
            app_fluid(c, c.part.cs[iip], u_normal)
        } else {
            let cs_i = c.phys.cs0;
            let App = if u_normal > 0.0 {
                let cs2_diff = 0.5 * (cs_i * cs_i).abs();
                (0.01 * cs2_diff * c.phys.one_over_beta_coef2
                    - cs_i * u_normal * c.phys.one_over_beta_coef)
                    * c.kern.one_over_h
            } else {
                let cs2_diff = 0.0f32;
                let repulsion_factor = 10.0f32;
                (0.01 * cs2_diff * c.phys.one_over_beta_coef2
                    - repulsion_factor * cs_i * u_normal * c.phys.one_over_beta_coef)
                    * c.kern.one_over_h
            };
            // A wall particle that crossed the wall (not at a corner of
            // jjp) counts as at h/1000, squared.
            if q < 0.2 && jjp != i_minus1 && jjp != i_plus1 {
                q = c.kern.h * 1.0e-3 * c.kern.one_over_2h;
                q *= q;
            }
            App
        };
        let eps_min = 0.02f32;
        let epsilon_Z = if iip > nb {
            depth_correction(c, iip, jjp)
        } else {
            let (_, dyn_head) = depth_terms(c, jjp);
            1.0 + dyn_head
        };
        let _ = eps_min;
        let epsilon_dyn = velocity_correction(c, u_normal);
        let Appc = App * (epsilon_Z + epsilon_dyn);
        let Q_fn = (1.0 - q) / q.sqrt();
        let facp = 0.5
            * (1.0 + (c.kern.pi * xpp.abs() / deltappt).cos())
            * (Appc * Q_fn)
            * c.cells.vnorm_mass;
        let mut fxbp = c.bp.xnb[jjp] * facp;
        let mut fzbp = c.bp.znb[jjp] * facp;

        if iip < nbp1 {
            let fmax = Appc * Q_fn * c.cells.vnorm_mass;
            let chi_X = 1.0 - Prx;
            let xtb_r = c.bp.xtb[jjp];
            let ztb_r = c.bp.ztb[jjp];
            let abs_t_dot_t = (c.bp.xtb[iip] * xtb_r + c.bp.ztb[iip] * ztb_r).abs();
            let id_num_FB_i = c.rigid.i_FB_Pointer_Info[iip] as usize;
            let mut pmu = c.rigid.friction_coeff[id_num_FB_i];
            let facp_F;
            if abs_t_dot_t < 0.6 {
                pmu = 0.0;
                fxbp = 0.0;
                fzbp = 0.0;
                facp_F = 0.0;
            } else {
                facp_F = fmax;
            }
            let u_parallel = duxp * xtb_r + duzp * ztb_r;
            let sign_u_parallel = sign3(u_parallel);
            let F_Static_i = c.rigid.X_nonFriction[id_num_FB_i] * xtb_r
                + c.rigid.Z_nonFriction[id_num_FB_i] * ztb_r;
            let F_Static_i_abs = F_Static_i.abs();
            if iip > nbfm {
                let F_Dynamic = pmu * facp_F * c.part.pm[iip];
                let u_parallel_ratio = u_parallel.abs() * c.rigid.one_over_u_parallel_max;
                let f_temp = if u_parallel_ratio < 1.0 {
                    -sign_u_parallel * chi_X * fmin(F_Dynamic, F_Static_i_abs)
                } else if u_parallel_ratio < 2.0 {
                    let F_SD =
                        F_Static_i_abs + (F_Dynamic - F_Static_i_abs) * (u_parallel_ratio - 1.0);
                    -sign_u_parallel * chi_X * fmin(F_Dynamic, F_SD)
                } else {
                    -sign_u_parallel * chi_X * F_Dynamic
                };
                let F_fb_x_i = f_temp * xtb_r;
                let F_fb_z_i = f_temp * ztb_r;
                fr.push(BodySum::XFriction, id_num_FB_i, false, F_fb_x_i);
                fr.push(BodySum::ZFriction, id_num_FB_i, false, F_fb_z_i);
                fxbp += F_fb_x_i / c.part.pm[iip];
                fzbp += F_fb_z_i / c.part.pm[iip];
                if chi_X > 0.5 && abs_t_dot_t > 0.6 {
                    fr.push(BodySum::NbInFriction, id_num_FB_i, false, 0.0);
                }
                if jjp > nbfm {
                    let id_num_FB_j = c.rigid.i_FB_Pointer_Info[jjp] as usize;
                    fr.push(BodySum::XFriction, id_num_FB_j, true, F_fb_x_i);
                    fr.push(BodySum::ZFriction, id_num_FB_j, true, F_fb_z_i);
                    if chi_X > 0.5 && abs_t_dot_t > 0.6 {
                        fr.push(BodySum::NbInFriction, id_num_FB_j, false, 0.0);
                    }
                }
            }
        }
        (fxbp, fzbp)
    }
}

/// The corner partner of wall particle jjp on one side (`step` -1: the
/// i-1 side, +1: the i+1 side): the particle lying on top of jjp (the
/// neighbour in index order, or for a floating body its first particle,
/// whose partner is then taken as the next one), else `j_side` itself.
/// Index 0 reads the zero slot (the original reads past the array start).
#[inline(always)]
pub(super) fn corner_partner<X: Real>(
    c: &Common<X>,
    jjp: usize,
    step: isize,
    j_side: usize,
) -> usize {
    let near = |a: usize, b: usize| -> bool {
        (c.part.xp[a] - c.part.xp[b]).abs() < X::w(c.kern.h_over_100)
            && (c.part.zp[a] - c.part.zp[b]).abs() < X::w(c.kern.h_over_100)
    };
    let nb_adj = (jjp as isize + step) as usize;
    if near(nb_adj, jjp) {
        nb_adj
    } else if jjp as i32 > c.moving.nbfm {
        let id_num_FB_j = c.rigid.i_FB_Pointer_Info[jjp] as usize;
        let i_FB_start = if id_num_FB_j == 1 {
            (c.moving.nbfm + 1) as usize
        } else {
            (c.rigid.nb_FB[id_num_FB_j - 1] + 1) as usize
        };
        if near(i_FB_start, jjp) {
            i_FB_start + 1
        } else {
            j_side
        }
    } else {
        j_side
    }
}

/// Port of monaghanBC_FloatingBodies_AngMomCorrection_2D (no generated
/// makefile links it; see [`crate::solver::particle_interaction::monaghan`]).
/// Corner particles (two wall particles on one spot) push radially, and
/// fluid particles get the angular-momentum correction.
pub struct FloatingBodiesAngMom;
impl MonaghanBc for FloatingBodiesAngMom {
    // Not inlined: the wall routines do not depend on the kernel or the
    // viscosity, so one copy per position type serves every pair loop
    // (inlining them into each loop multiplied the build time).
    #[inline(never)]
    fn bc<X: Real>(
        c: &Common<X>,
        fr: &mut BodyOps,
        iip: usize,
        jjp: usize,
        drx: X,
        drz: X,
        duxp: f32,
        duzp: f32,
    ) -> (f32, f32) {
        let nb = c.phys.nb as usize;
        let nbp1 = c.phys.nbp1 as usize;
        let nbfm = c.moving.nbfm.max(0) as usize;
        let (pdot3, mut xpp, deltappt) = wall_geometry(c, jjp, drx, drz);
        let g_dot_t = c.phys.grx * c.bp.xtb[jjp] + c.phys.grz * c.bp.ztb[jjp];
        #[allow(clippy::neg_cmp_op_on_partial_ord)]
        if !(xpp.abs() < deltappt) {
            if g_dot_t > 0.0 {
                if xpp > 0.0 {
                    xpp *= 0.999;
                }
            } else if xpp < 0.0 {
                xpp *= 0.999;
            }
        } else if !(xpp.abs() > 0.0) {
            if g_dot_t > 0.0 {
                xpp -= 0.001 * deltappt;
            } else {
                xpp += 0.001 * deltappt;
            }
        }
        let Prx = xpp.abs() / deltappt;
        let mut chi_X = 0.0f32;
        let mut Q_fn = 0.0f32;
        let q = wall_q(c, pdot3);
        if !(q < 1.0 && ((iip > nb && pdot3 > 0.0) || iip < nbp1)) {
            return (0.0, 0.0);
        }
        let i_minus1 = c.bp.iBP_Pointer_Info[iip][2] as usize;
        let i_plus1 = c.bp.iBP_Pointer_Info[iip][3] as usize;
        let j_minus1 = c.bp.iBP_Pointer_Info[jjp][2] as usize;
        let j_plus1 = c.bp.iBP_Pointer_Info[jjp][3] as usize;
        // (Left unset by the original when neither case applies; then
        // chi_X = Q_fn = 0 and they are not used.)
        let mut u_normal = 0.0f32;
        let mut q_r = 0.0f32;
        let mut xtb_r = 0.0f32;
        let mut ztb_r = 0.0f32;
        let corner_side = if xpp < 0.0 && jjp == j_minus1 {
            Some((-1isize, j_minus1))
        } else if xpp >= 0.0 && jjp == j_plus1 {
            Some((1isize, j_plus1))
        } else {
            None
        };
        let conventional = |c: &Common<X>,
                            chi_X: &mut f32,
                            Q_fn: &mut f32,
                            u_normal: &mut f32,
                            q_r: &mut f32,
                            xtb_r: &mut f32,
                            ztb_r: &mut f32| {
            *Q_fn = (1.0 - q) / q.sqrt();
            *u_normal = duxp * c.bp.xnb[jjp] + duzp * c.bp.znb[jjp];
            *chi_X = 1.0 - Prx;
            *q_r = q;
            *xtb_r = c.bp.xtb[jjp];
            *ztb_r = c.bp.ztb[jjp];
        };
        match corner_side {
            Some((step, j_side)) => {
                let partner = corner_partner(c, jjp, step, j_side);
                if partner != j_side {
                    let drp = (drx * drx + drz * drz).sqrt().r4();
                    let one_over_drp = 1.0 / (drp + c.kern.h_over_1000);
                    q_r = drp * c.kern.one_over_2h;
                    Q_fn = if q_r < 1.0 {
                        (1.0 - q_r) / q_r.sqrt()
                    } else {
                        0.0
                    };
                    u_normal = ((X::w(duxp) * drx + X::w(duzp) * drz) * X::w(one_over_drp)).r4();
                    chi_X = pdot3 * one_over_drp;
                    let vn1_dot_n2 =
                        c.bp.xnb[jjp] * c.bp.xnb[partner] + c.bp.znb[jjp] * c.bp.znb[partner];
                    let vn1_dot_rij = ((X::w(c.bp.xnb[jjp]) * drx + X::w(c.bp.znb[jjp]) * drz)
                        * X::w(one_over_drp))
                    .r4();
                    if vn1_dot_rij < vn1_dot_n2 {
                        Q_fn = 0.0;
                    }
                    xtb_r = (drz * X::w(one_over_drp)).r4();
                    ztb_r = (-drx * X::w(one_over_drp)).r4();
                } else {
                    conventional(
                        c,
                        &mut chi_X,
                        &mut Q_fn,
                        &mut u_normal,
                        &mut q_r,
                        &mut xtb_r,
                        &mut ztb_r,
                    );
                }
            }
            None => {
                if Prx.abs() < 1.0 {
                    conventional(
                        c,
                        &mut chi_X,
                        &mut Q_fn,
                        &mut u_normal,
                        &mut q_r,
                        &mut xtb_r,
                        &mut ztb_r,
                    );
                }
            }
        }
        if !(chi_X > 0.0 && Q_fn > 0.0) {
            return (0.0, 0.0);
        }
        let cs_i = c.phys.cs0;
        let App = if iip > nb {
            app_fluid(c, cs_i, u_normal)
        } else {
            let App = if u_normal > 0.0 {
                let cs2_diff = 1.0 * (cs_i * cs_i).abs();
                let q2 = q_r * q_r;
                let f_of_q = -2.0 * (q_r * q2) + 3.0 * q2;
                // The original writes the factor as lo + (hi - lo) * ..., with
                // hi = lo; the product is kept so NaN/Inf behave the same.
                let (hi, lo) = (10.0f32, 10.0f32);
                let repulsion_factor =
                    lo + std::hint::black_box(hi - lo) * (1.0 - f_of_q) / f_of_q.sqrt();
                (0.01 * cs2_diff * c.phys.one_over_beta_coef2
                    + repulsion_factor * cs_i * u_normal * c.phys.one_over_beta_coef)
                    * c.kern.one_over_h
            } else {
                let cs2_diff = (cs_i * cs_i).abs();
                let q2 = q_r * q_r;
                let f_of_q = -2.0 * (q_r * q2) + 3.0 * q2;
                let repulsion_factor = 10.0 + (1000.0f32 - 10.0) * (1.0 - f_of_q) / f_of_q.sqrt();
                (0.01 * cs2_diff * c.phys.one_over_beta_coef2
                    - repulsion_factor * cs_i * u_normal * c.phys.one_over_beta_coef)
                    * c.kern.one_over_h
            };
            // (The original also sets q = q_r**2 here; q is not used
            // after this point.)
            let mut App = App * 0.5;
            if iip == i_plus1 || iip == i_minus1 {
                // Corner particles on top of each other count half.
                App *= 0.5;
            }
            App
        };
        let mut epsilon_Z = depth_correction(c, iip, jjp);
        let epsilon_dyn = if u_normal > 0.0 {
            0.0
        } else {
            fmin(1.0, 40.0 * u_normal.abs() / c.phys.cs0)
        };
        if iip < nbp1 {
            epsilon_Z = 1.0;
        }
        let Appc = App * (epsilon_Z + epsilon_dyn);
        let fmax = Appc * Q_fn * c.cells.vnorm_mass;
        let facp = chi_X * fmax;
        let mut fxbp = c.bp.xnb[jjp] * facp;
        let mut fzbp = c.bp.znb[jjp] * facp;
        if iip > nb && jjp < nbp1 {
            let g_dot_t = c.phys.grx * xtb_r + c.phys.grz * ztb_r;
            let f_tb = ang_mom_f_tb(c, iip, g_dot_t, xpp, fmax, deltappt);
            fxbp += xtb_r * f_tb;
            fzbp += ztb_r * f_tb;
        }
        let abs_t_dot_t = (c.bp.xtb[iip] * xtb_r + c.bp.ztb[iip] * ztb_r).abs();
        if iip < nbp1 {
            let id_num_FB_i = c.rigid.i_FB_Pointer_Info[iip] as usize;
            let mut pmu = c.rigid.friction_coeff[id_num_FB_i];
            let facp_F;
            if abs_t_dot_t < 0.6 {
                pmu = 0.0;
                fxbp = 0.0;
                fzbp = 0.0;
                facp_F = 0.0;
            } else {
                facp_F = fmax;
            }
            if jjp > nbfm {
                // No friction between two moving blocks.
                pmu = 0.0;
            }
            let u_parallel = duxp * xtb_r + duzp * ztb_r;
            let sign_u_parallel = sign3(u_parallel);
            // Both branches of the original use body 1's forces.
            let F_Static = c.rigid.X_nonFriction[1] * xtb_r + c.rigid.Z_nonFriction[1] * ztb_r;
            let F_Static_abs = F_Static.abs();
            if iip > nbfm {
                let F_Dynamic = pmu * facp_F * c.part.pm[iip];
                let u_parallel_ratio = u_parallel.abs() * c.rigid.one_over_u_parallel_max;
                let f_temp = if u_parallel_ratio < 1.0 {
                    -sign_u_parallel * chi_X * fmin(F_Dynamic, F_Static_abs)
                } else if u_parallel_ratio < 2.0 {
                    let F_SD = F_Static_abs + (F_Dynamic - F_Static_abs) * (u_parallel_ratio - 1.0);
                    -sign_u_parallel * chi_X * fmin(F_Dynamic, F_SD)
                } else {
                    -sign_u_parallel * chi_X * F_Dynamic
                };
                let F_fb_x = f_temp * xtb_r;
                let F_fb_z = f_temp * ztb_r;
                fr.push(BodySum::XFriction, id_num_FB_i, false, F_fb_x);
                fr.push(BodySum::ZFriction, id_num_FB_i, false, F_fb_z);
                fxbp += F_fb_x / c.part.pm[iip];
                fzbp += F_fb_z / c.part.pm[iip];
                if chi_X > 0.5 && abs_t_dot_t > 0.6 {
                    fr.push(BodySum::NbInFriction, id_num_FB_i, false, 0.0);
                }
            }
            if jjp > nbfm {
                let id_num_FB_j = c.rigid.i_FB_Pointer_Info[jjp] as usize;
                let F_Dynamic = pmu * facp_F * c.part.pm[iip];
                let F_fb_x = -sign_u_parallel * chi_X * xtb_r * fmin(F_Dynamic, F_Static_abs);
                let F_fb_z = -sign_u_parallel * chi_X * ztb_r * fmin(F_Dynamic, F_Static_abs);
                fr.push(BodySum::XFriction, id_num_FB_j, true, F_fb_x);
                // The original takes the z part off bigWdot, not Z_Friction.
                fr.push(BodySum::BigWdot, id_num_FB_j, true, F_fb_z);
                if chi_X > 0.5 && abs_t_dot_t > 0.6 {
                    fr.push(BodySum::NbInFriction, id_num_FB_j, false, 0.0);
                }
            }
        }
        (fxbp, fzbp)
    }
}
