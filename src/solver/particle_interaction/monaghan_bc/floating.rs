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

/// One wall call's pair: iip near the wall particle jjp, drx, drz from jjp
/// to iip, duxp, duzp the velocity difference.
#[derive(Clone, Copy)]
struct Pair<X> {
    iip: usize,
    jjp: usize,
    drx: X,
    drz: X,
    duxp: f32,
    duzp: f32,
}

/// What a contact of two wall particles knows when its friction is summed:
/// the tangent it slides along (xtb_r, ztb_r), the share chi_X of the force,
/// |t_i . t_j| (faces far from parallel slide without friction), the sliding
/// velocity and the static force the body's other forces press along it.
#[derive(Clone, Copy)]
struct Sliding {
    chi_X: f32,
    xtb_r: f32,
    ztb_r: f32,
    abs_t_dot_t: f32,
    u_parallel: f32,
    F_Static_abs: f32,
}

impl Sliding {
    /// The friction force along the tangent, against the sliding: the static
    /// force (at most the dynamic one) below u_parallel_max, the dynamic one
    /// above twice that, the two blended linearly between.
    #[inline(always)]
    fn f_temp(&self, F_Dynamic: f32, u_parallel_ratio: f32) -> f32 {
        let sign_u_parallel = sign3(self.u_parallel);
        let chi_X = self.chi_X;
        if u_parallel_ratio < 1.0 {
            -sign_u_parallel * chi_X * fmin(F_Dynamic, self.F_Static_abs)
        } else if u_parallel_ratio < 2.0 {
            let F_SD =
                self.F_Static_abs + (F_Dynamic - self.F_Static_abs) * (u_parallel_ratio - 1.0);
            -sign_u_parallel * chi_X * fmin(F_Dynamic, F_SD)
        } else {
            -sign_u_parallel * chi_X * F_Dynamic
        }
    }
}

/// The friction coefficient of body id_i and the force scale of its
/// friction: both 0, and the normal force (fxbp, fzbp) dropped, where the
/// two faces are far from parallel.
#[inline(always)]
fn friction_scale<X: Real>(
    c: &Common<X>,
    id_num_FB_i: usize,
    abs_t_dot_t: f32,
    fmax: f32,
    f: &mut (f32, f32),
) -> (f32, f32) {
    let pmu = c.rigid.friction_coeff[id_num_FB_i];
    if abs_t_dot_t < 0.6 {
        *f = (0.0, 0.0);
        (0.0, 0.0)
    } else {
        (pmu, fmax)
    }
}

/// The sliding friction on body id_i (particle iip): added to its sums in
/// `fr` (X_Friction, Z_Friction and, for a contact over half a face,
/// nb_inFriction); returns the force, whose part per unit mass the caller
/// adds to iip.
#[inline(always)]
fn body_i_friction<X: Real>(
    c: &Common<X>,
    fr: &mut BodyOps,
    id_num_FB_i: usize,
    F_Dynamic: f32,
    s: &Sliding,
) -> (f32, f32) {
    let u_parallel_ratio = s.u_parallel.abs() * c.rigid.one_over_u_parallel_max;
    let f_temp = s.f_temp(F_Dynamic, u_parallel_ratio);
    let F_fb_x_i = f_temp * s.xtb_r;
    let F_fb_z_i = f_temp * s.ztb_r;
    fr.push(BodySum::XFriction, id_num_FB_i, false, F_fb_x_i);
    fr.push(BodySum::ZFriction, id_num_FB_i, false, F_fb_z_i);
    if s.chi_X > 0.5 && s.abs_t_dot_t > 0.6 {
        fr.push(BodySum::NbInFriction, id_num_FB_i, false, 0.0);
    }
    (F_fb_x_i, F_fb_z_i)
}

/// Port of monaghanBC_FloatingBodies_2D: also boundary-boundary contacts
/// (iip a floating-body particle), with static/dynamic friction between
/// sliding faces.
pub struct FloatingBodies;
impl MonaghanBc for FloatingBodies {
    #[inline(never)] // see MonaghanBc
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
        let (pdot3, xpp, deltappt) = wall_geometry(c, jjp, drx, drz);
        let Prx = xpp.abs() / deltappt;
        let mut q = wall_q(c, pdot3);
        if !(q < 1.0 && xpp.abs() < deltappt && ((iip > nb && pdot3 > 0.0) || iip < nbp1)) {
            return (0.0, 0.0);
        }
        let u_normal = duxp * c.bp.xnb[jjp] + duzp * c.bp.znb[jjp];
        let App = fb_app(c, iip, jjp, u_normal, &mut q);
        let epsilon_Z = if iip > nb {
            depth_correction(c, iip, jjp)
        } else {
            let (_, dyn_head) = depth_terms(c, jjp);
            1.0 + dyn_head
        };
        let epsilon_dyn = velocity_correction(c, u_normal);
        let Appc = App * (epsilon_Z + epsilon_dyn);
        let Q_fn = (1.0 - q) / q.sqrt();
        let facp = 0.5
            * (1.0 + (c.kern.pi * xpp.abs() / deltappt).cos())
            * (Appc * Q_fn)
            * c.cells.vnorm_mass;
        let fxbp = c.bp.xnb[jjp] * facp;
        let fzbp = c.bp.znb[jjp] * facp;
        if iip < nbp1 {
            let fmax = Appc * Q_fn * c.cells.vnorm_mass;
            let p = Pair {
                iip,
                jjp,
                drx,
                drz,
                duxp,
                duzp,
            };
            return fb_wall_friction(c, fr, &p, 1.0 - Prx, fmax, (fxbp, fzbp));
        }
        (fxbp, fzbp)
    }
}

/// monaghanBC_FloatingBodies_2D's force factor App: the fluid one for a
/// fluid iip; for a wall particle of a body, the sound-speed one with ten
/// times the push when approaching, and one that crossed the wall (not at
/// a corner of jjp) counted as at h/1000 (q, squared).
#[inline(always)]
fn fb_app<X: Real>(c: &Common<X>, iip: usize, jjp: usize, u_normal: f32, q: &mut f32) -> f32 {
    if iip > c.phys.nb as usize {
        return app_fluid(c, c.part.cs[iip], u_normal);
    }
    let i_minus1 = c.bp.iBP_Pointer_Info[jjp][2] as usize;
    let i_plus1 = c.bp.iBP_Pointer_Info[jjp][3] as usize;
    let cs_i = c.phys.cs0;
    let App = if u_normal > 0.0 {
        let cs2_diff = 0.5 * (cs_i * cs_i).abs();
        (0.01 * cs2_diff * c.phys.one_over_beta_coef2 - cs_i * u_normal * c.phys.one_over_beta_coef)
            * c.kern.one_over_h
    } else {
        let cs2_diff = 0.0f32;
        let repulsion_factor = 10.0f32;
        (0.01 * cs2_diff * c.phys.one_over_beta_coef2
            - repulsion_factor * cs_i * u_normal * c.phys.one_over_beta_coef)
            * c.kern.one_over_h
    };
    if *q < 0.2 && jjp != i_minus1 && jjp != i_plus1 {
        *q = c.kern.h * 1.0e-3 * c.kern.one_over_2h;
        *q *= *q;
    }
    App
}

/// monaghanBC_FloatingBodies_2D's friction of a wall-wall contact (iip a
/// body's wall particle): on body i, and for a contact with another body
/// the same force on body j, opposite; returns (fxbp, fzbp) with it.
#[inline(always)]
fn fb_wall_friction<X: Real>(
    c: &Common<X>,
    fr: &mut BodyOps,
    p: &Pair<X>,
    chi_X: f32,
    fmax: f32,
    f: (f32, f32),
) -> (f32, f32) {
    let (iip, jjp) = (p.iip, p.jjp);
    let nbfm = c.moving.nbfm.max(0) as usize;
    let xtb_r = c.bp.xtb[jjp];
    let ztb_r = c.bp.ztb[jjp];
    let abs_t_dot_t = (c.bp.xtb[iip] * xtb_r + c.bp.ztb[iip] * ztb_r).abs();
    let id_num_FB_i = c.rigid.i_FB_Pointer_Info[iip] as usize;
    let mut f = f;
    let (pmu, facp_F) = friction_scale(c, id_num_FB_i, abs_t_dot_t, fmax, &mut f);
    let (mut fxbp, mut fzbp) = f;
    let F_Static_i =
        c.rigid.X_nonFriction[id_num_FB_i] * xtb_r + c.rigid.Z_nonFriction[id_num_FB_i] * ztb_r;
    let s = Sliding {
        chi_X,
        xtb_r,
        ztb_r,
        abs_t_dot_t,
        u_parallel: p.duxp * xtb_r + p.duzp * ztb_r,
        F_Static_abs: F_Static_i.abs(),
    };
    if iip > nbfm {
        let F_Dynamic = pmu * facp_F * c.part.pm[iip];
        let (F_fb_x_i, F_fb_z_i) = body_i_friction(c, fr, id_num_FB_i, F_Dynamic, &s);
        fxbp += F_fb_x_i / c.part.pm[iip];
        fzbp += F_fb_z_i / c.part.pm[iip];
        if jjp > nbfm {
            let id_num_FB_j = c.rigid.i_FB_Pointer_Info[jjp] as usize;
            fr.push(BodySum::XFriction, id_num_FB_j, true, F_fb_x_i);
            fr.push(BodySum::ZFriction, id_num_FB_j, true, F_fb_z_i);
            if chi_X > 0.5 && abs_t_dot_t > 0.6 {
                fr.push(BodySum::NbInFriction, id_num_FB_j, false, 0.0);
            }
        }
    }
    (fxbp, fzbp)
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
    #[inline(never)] // see MonaghanBc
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
        let (pdot3, xpp, deltappt) = wall_geometry(c, jjp, drx, drz);
        let xpp = off_the_edge(c, jjp, xpp, deltappt, (0.999, 0.001));
        let Prx = xpp.abs() / deltappt;
        let q = wall_q(c, pdot3);
        if !(q < 1.0 && ((iip > nb && pdot3 > 0.0) || iip < nbp1)) {
            return (0.0, 0.0);
        }
        let p = Pair {
            iip,
            jjp,
            drx,
            drz,
            duxp,
            duzp,
        };
        let t = contact_frame(c, &p, pdot3, xpp, Prx, q);
        if !(t.chi_X > 0.0 && t.Q_fn > 0.0) {
            return (0.0, 0.0);
        }
        let App = ang_mom_app(c, &p, &t);
        let mut epsilon_Z = depth_correction(c, iip, jjp);
        let epsilon_dyn = if t.u_normal > 0.0 {
            0.0
        } else {
            fmin(1.0, 40.0 * t.u_normal.abs() / c.phys.cs0)
        };
        if iip < nbp1 {
            epsilon_Z = 1.0;
        }
        let Appc = App * (epsilon_Z + epsilon_dyn);
        let fmax = Appc * t.Q_fn * c.cells.vnorm_mass;
        let facp = t.chi_X * fmax;
        let mut fxbp = c.bp.xnb[jjp] * facp;
        let mut fzbp = c.bp.znb[jjp] * facp;
        if iip > nb && jjp < nbp1 {
            let g_dot_t = c.phys.grx * t.xtb_r + c.phys.grz * t.ztb_r;
            let f_tb = ang_mom_f_tb(c, iip, g_dot_t, xpp, fmax, deltappt);
            fxbp += t.xtb_r * f_tb;
            fzbp += t.ztb_r * f_tb;
        }
        if iip < nbp1 {
            return ang_mom_wall_friction(c, fr, &p, &t, fmax, (fxbp, fzbp));
        }
        (fxbp, fzbp)
    }
}

/// The frame of one contact of monaghanBC_FloatingBodies_AngMomCorrection_2D:
/// the force share chi_X, Q_fn, the normal velocity, q and the tangent
/// (xtb_r, ztb_r). All 0 (no force) where neither case applies, as the
/// original leaves them.
#[derive(Clone, Copy, Default)]
struct Frame {
    chi_X: f32,
    Q_fn: f32,
    u_normal: f32,
    q_r: f32,
    xtb_r: f32,
    ztb_r: f32,
}

impl Frame {
    /// The conventional contact: along jjp's normal, its tangent, the share
    /// falling off along the segment.
    #[inline(always)]
    fn conventional<X: Real>(c: &Common<X>, p: &Pair<X>, q: f32, Prx: f32) -> Frame {
        let jjp = p.jjp;
        Frame {
            Q_fn: (1.0 - q) / q.sqrt(),
            u_normal: p.duxp * c.bp.xnb[jjp] + p.duzp * c.bp.znb[jjp],
            chi_X: 1.0 - Prx,
            q_r: q,
            xtb_r: c.bp.xtb[jjp],
            ztb_r: c.bp.ztb[jjp],
        }
    }

    /// A corner contact (another wall particle on top of jjp): radial, along
    /// the line from jjp to iip; none where iip lies on the inner side of
    /// the partner's face.
    #[inline(always)]
    fn corner<X: Real>(c: &Common<X>, p: &Pair<X>, partner: usize, pdot3: f32) -> Frame {
        let (jjp, drx, drz) = (p.jjp, p.drx, p.drz);
        let drp = (drx * drx + drz * drz).sqrt().r4();
        let one_over_drp = 1.0 / (drp + c.kern.h_over_1000);
        let q_r = drp * c.kern.one_over_2h;
        let mut Q_fn = if q_r < 1.0 {
            (1.0 - q_r) / q_r.sqrt()
        } else {
            0.0
        };
        let u_normal = ((X::w(p.duxp) * drx + X::w(p.duzp) * drz) * X::w(one_over_drp)).r4();
        let chi_X = pdot3 * one_over_drp;
        let vn1_dot_n2 = c.bp.xnb[jjp] * c.bp.xnb[partner] + c.bp.znb[jjp] * c.bp.znb[partner];
        let vn1_dot_rij =
            ((X::w(c.bp.xnb[jjp]) * drx + X::w(c.bp.znb[jjp]) * drz) * X::w(one_over_drp)).r4();
        if vn1_dot_rij < vn1_dot_n2 {
            Q_fn = 0.0;
        }
        Frame {
            chi_X,
            Q_fn,
            u_normal,
            q_r,
            xtb_r: (drz * X::w(one_over_drp)).r4(),
            ztb_r: (-drx * X::w(one_over_drp)).r4(),
        }
    }
}

/// The contact's frame: a corner one where iip lies beyond the end of jjp
/// at which jjp is its own neighbour and a partner sits on top of it, else
/// the conventional one (beyond an end without a partner, or within the
/// segment).
#[inline(always)]
fn contact_frame<X: Real>(
    c: &Common<X>,
    p: &Pair<X>,
    pdot3: f32,
    xpp: f32,
    Prx: f32,
    q: f32,
) -> Frame {
    let jjp = p.jjp;
    let j_minus1 = c.bp.iBP_Pointer_Info[jjp][2] as usize;
    let j_plus1 = c.bp.iBP_Pointer_Info[jjp][3] as usize;
    let corner_side = if xpp < 0.0 && jjp == j_minus1 {
        Some((-1isize, j_minus1))
    } else if xpp >= 0.0 && jjp == j_plus1 {
        Some((1isize, j_plus1))
    } else {
        None
    };
    match corner_side {
        Some((step, j_side)) => {
            let partner = corner_partner(c, jjp, step, j_side);
            if partner != j_side {
                Frame::corner(c, p, partner, pdot3)
            } else {
                Frame::conventional(c, p, q, Prx)
            }
        }
        None if Prx.abs() < 1.0 => Frame::conventional(c, p, q, Prx),
        None => Frame::default(),
    }
}

/// monaghanBC_FloatingBodies_AngMomCorrection_2D's force factor App: the
/// fluid one for a fluid iip; for a body's wall particle the sound-speed one
/// whose push grows as q_r falls (to 1000 times when approaching), halved,
/// and halved again for iip a corner partner of its own neighbours.
#[inline(always)]
fn ang_mom_app<X: Real>(c: &Common<X>, p: &Pair<X>, t: &Frame) -> f32 {
    let cs_i = c.phys.cs0;
    let (u_normal, q_r) = (t.u_normal, t.q_r);
    if p.iip > c.phys.nb as usize {
        return app_fluid(c, cs_i, u_normal);
    }
    let i_minus1 = c.bp.iBP_Pointer_Info[p.iip][2] as usize;
    let i_plus1 = c.bp.iBP_Pointer_Info[p.iip][3] as usize;
    let App = if u_normal > 0.0 {
        let cs2_diff = 1.0 * (cs_i * cs_i).abs();
        let q2 = q_r * q_r;
        let f_of_q = -2.0 * (q_r * q2) + 3.0 * q2;
        // The original writes the factor as lo + (hi - lo) * ..., with
        // hi = lo; the product is kept so NaN/Inf behave the same.
        let (hi, lo) = (10.0f32, 10.0f32);
        let repulsion_factor = lo + std::hint::black_box(hi - lo) * (1.0 - f_of_q) / f_of_q.sqrt();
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
    // (The original also sets q = q_r**2 here; q is not used after this
    // point.)
    let mut App = App * 0.5;
    if p.iip == i_plus1 || p.iip == i_minus1 {
        // Corner particles on top of each other count half.
        App *= 0.5;
    }
    App
}

/// monaghanBC_FloatingBodies_AngMomCorrection_2D's friction of a wall-wall
/// contact (iip a body's wall particle): none between two moving blocks;
/// on body i with body 1's static force (both branches of the original use
/// it), and on body j (its z part off bigWdot, as the original takes it);
/// returns (fxbp, fzbp) with it.
#[inline(always)]
fn ang_mom_wall_friction<X: Real>(
    c: &Common<X>,
    fr: &mut BodyOps,
    p: &Pair<X>,
    t: &Frame,
    fmax: f32,
    f: (f32, f32),
) -> (f32, f32) {
    let (iip, jjp) = (p.iip, p.jjp);
    let nbfm = c.moving.nbfm.max(0) as usize;
    let (xtb_r, ztb_r, chi_X) = (t.xtb_r, t.ztb_r, t.chi_X);
    let abs_t_dot_t = (c.bp.xtb[iip] * xtb_r + c.bp.ztb[iip] * ztb_r).abs();
    let id_num_FB_i = c.rigid.i_FB_Pointer_Info[iip] as usize;
    let mut f = f;
    let (mut pmu, facp_F) = friction_scale(c, id_num_FB_i, abs_t_dot_t, fmax, &mut f);
    let (mut fxbp, mut fzbp) = f;
    if jjp > nbfm {
        pmu = 0.0;
    }
    let F_Static = c.rigid.X_nonFriction[1] * xtb_r + c.rigid.Z_nonFriction[1] * ztb_r;
    let s = Sliding {
        chi_X,
        xtb_r,
        ztb_r,
        abs_t_dot_t,
        u_parallel: p.duxp * xtb_r + p.duzp * ztb_r,
        F_Static_abs: F_Static.abs(),
    };
    if iip > nbfm {
        let F_Dynamic = pmu * facp_F * c.part.pm[iip];
        let (F_fb_x, F_fb_z) = body_i_friction(c, fr, id_num_FB_i, F_Dynamic, &s);
        fxbp += F_fb_x / c.part.pm[iip];
        fzbp += F_fb_z / c.part.pm[iip];
    }
    if jjp > nbfm {
        let id_num_FB_j = c.rigid.i_FB_Pointer_Info[jjp] as usize;
        let F_Dynamic = pmu * facp_F * c.part.pm[iip];
        let sign_u_parallel = sign3(s.u_parallel);
        let F_fb_x = -sign_u_parallel * chi_X * xtb_r * fmin(F_Dynamic, s.F_Static_abs);
        let F_fb_z = -sign_u_parallel * chi_X * ztb_r * fmin(F_Dynamic, s.F_Static_abs);
        fr.push(BodySum::XFriction, id_num_FB_j, true, F_fb_x);
        fr.push(BodySum::BigWdot, id_num_FB_j, true, F_fb_z);
        if chi_X > 0.5 && abs_t_dot_t > 0.6 {
            fr.push(BodySum::NbInFriction, id_num_FB_j, false, 0.0);
        }
    }
    (fxbp, fzbp)
}
