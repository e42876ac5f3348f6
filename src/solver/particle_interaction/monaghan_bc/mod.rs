//! The repulsive force of a wall particle on a particle near it (Monaghan &
//! Kos 1999, SPHysics guide eq. 2.12-2.18): monaghanBC_2D,
//! monaghanBC_FloatingBodies_2D and the two angular-momentum-correction
//! variants (monaghanBC_AngMomCorrection_2D,
//! monaghanBC_FloatingBodies_AngMomCorrection_2D).
//!
//! Each variant is a zero-sized type so the pair loops are compiled per
//! variant. `bc(c, iip, jjp, drx, drz, duxp, duzp)` returns (fxbp, fzbp),
//! the force per unit mass on `iip` from the wall particle `jjp`; drx, drz
//! point from jjp to iip (REAL(kind_XZ), as in the original), duxp, duzp are
//! the velocity differences. The floating-body variants also add friction to
//! the per-body sums (X_Friction, nb_inFriction, ...): they record those
//! additions in a [`BodyOps`], which the sweep applies in pair order.

use crate::fortran::intrinsics::fmin;
use crate::solver::common::Common;
use crate::solver::real::Real;
use std::mem::MaybeUninit;

mod floating;

pub use floating::{FloatingBodies, FloatingBodiesAngMom};

/// A per-body sum the floating-body wall routines add to.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum BodySum {
    #[default]
    XFriction,
    ZFriction,
    BigWdot,
    /// nb_inFriction (counts one per push).
    NbInFriction,
}

/// The per-body additions of one wall-routine call, in the order the
/// original makes them: they are applied to [`Common`] later, in pair
/// order, so the pair terms can be computed on any thread.
///
/// Every pair's terms carry one, and most pairs record nothing, so a new
/// one initialises only the count: the slots are written by `push` before
/// the count covers them (zeroing all six on every pair cost more than the
/// wall force itself).
#[derive(Clone, Copy)]
pub struct BodyOps {
    n: u8,
    ops: [MaybeUninit<(BodySum, u32, bool, f32)>; 6],
}

impl Default for BodyOps {
    #[inline(always)]
    fn default() -> Self {
        BodyOps {
            n: 0,
            ops: [MaybeUninit::uninit(); 6],
        }
    }
}

impl std::fmt::Debug for BodyOps {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_list().entries(self.recorded()).finish()
    }
}

impl BodyOps {
    /// Record `sum[body] += v` (or `-= v` when `sub`).
    #[inline(always)]
    pub fn push(&mut self, sum: BodySum, body: usize, sub: bool, v: f32) {
        // One wall call adds to at most two bodies, three sums each; the
        // index check stays, so a seventh push panics instead of writing
        // past the slots.
        self.ops[self.n as usize] = MaybeUninit::new((sum, body as u32, sub, v));
        self.n += 1;
    }

    /// Whether nothing was recorded.
    #[inline(always)]
    pub fn is_empty(&self) -> bool {
        self.n == 0
    }

    /// The recorded additions, in order.
    fn recorded(&self) -> impl Iterator<Item = (BodySum, u32, bool, f32)> + '_ {
        // SAFETY: `push` wrote slots 0..n before raising n.
        self.ops[..self.n as usize]
            .iter()
            .map(|o| unsafe { o.assume_init() })
    }

    /// Add the recorded values to the body sums.
    pub fn apply<X: Real>(&self, c: &mut Common<X>) {
        for (sum, body, sub, v) in self.recorded() {
            let b = body as usize;
            let target = match sum {
                BodySum::XFriction => &mut c.rigid.X_Friction[b],
                BodySum::ZFriction => &mut c.rigid.Z_Friction[b],
                BodySum::BigWdot => &mut c.rigid.BigWdot[b],
                BodySum::NbInFriction => {
                    c.rigid.nb_inFriction[b] += 1;
                    continue;
                }
            };
            if sub {
                *target -= v;
            } else {
                *target += v;
            }
        }
    }
}

/// A repulsive-force wall routine (`subroutine monaghanBC`).
///
/// Each variant's `bc` is `#[inline(never)]`: the wall routines do not
/// depend on the kernel or the viscosity, so one copy per position type
/// serves every pair loop (inlining them into each loop multiplied the
/// build time).
pub trait MonaghanBc {
    fn bc<X: Real>(
        c: &Common<X>,
        fr: &mut BodyOps,
        iip: usize,
        jjp: usize,
        drx: X,
        drz: X,
        duxp: f32,
        duzp: f32,
    ) -> (f32, f32);
}

/// The geometry every variant starts with: the distance of iip from the
/// wall along the normal of jjp (pdot3, REAL(4)), the tangential offset
/// (xpp) and the wall spacing on that side (deltappt).
#[inline(always)]
fn wall_geometry<X: Real>(c: &Common<X>, jjp: usize, drx: X, drz: X) -> (f32, f32, f32) {
    let pdot3 = (drx * X::w(c.bp.xnb[jjp]) + drz * X::w(c.bp.znb[jjp])).r4();
    let drx_proj = (drx - X::w(pdot3 * c.bp.xnb[jjp])).r4();
    let drz_proj = (drz - X::w(pdot3 * c.bp.znb[jjp])).r4();
    let xpp = drx_proj * c.bp.xtb[jjp] + drz_proj * c.bp.ztb[jjp];
    let deltappt = if xpp > 0.0 {
        c.bp.deltaptb[jjp][1]
    } else {
        c.bp.deltaptb[jjp][0]
    };
    (pdot3, xpp, deltappt)
}

/// The normalised wall distance q (a particle behind the wall counts at a
/// fifth of its distance, one on the wall at h/1000).
#[inline(always)]
fn wall_q<X: Real>(c: &Common<X>, pdot3: f32) -> f32 {
    if pdot3 > 0.0 {
        pdot3 * c.kern.one_over_2h
    } else if pdot3 < 0.0 {
        0.2 * pdot3.abs() * c.kern.one_over_2h
    } else {
        c.kern.h * 1.0e-3 * c.kern.one_over_2h
    }
}

/// App of a fluid particle (eq. 2.14), with the sound speed `cs_i`.
#[inline(always)]
fn app_fluid<X: Real>(c: &Common<X>, cs_i: f32, u_normal: f32) -> f32 {
    if u_normal > 0.0 {
        (0.01 * cs_i * cs_i * c.phys.one_over_beta_coef2
            - cs_i * u_normal * c.phys.one_over_beta_coef)
            * c.kern.one_over_h
    } else {
        0.01 * (cs_i * cs_i * c.phys.one_over_beta_coef2) * c.kern.one_over_h
    }
}

/// epsilon_Z before its depth cases, and the dynamic head (eq. 2.17).
#[inline(always)]
fn depth_terms<X: Real>(c: &Common<X>, jjp: usize) -> (f32, f32) {
    let epsilon_Z = (X::w(1.0) - c.part.zp[jjp] / X::w(c.phys.h_SWL)).abs().r4();
    let dyn_head = (c.part.up[jjp] * c.part.up[jjp] + c.part.wp[jjp] * c.part.wp[jjp])
        / (2.0 * c.phys.grz.abs() * c.phys.h_SWL);
    (epsilon_Z, dyn_head)
}

/// The depth correction of a fluid particle iip (eq. 2.17).
#[inline(always)]
fn depth_correction<X: Real>(c: &Common<X>, iip: usize, jjp: usize) -> f32 {
    let eps_min = 0.02f32;
    let (epsilon_Z, dyn_head) = depth_terms(c, jjp);
    if epsilon_Z > 1.0 - eps_min {
        1.0
    } else if c.part.zp[iip] > X::w(c.phys.h_SWL) {
        eps_min + dyn_head
    } else {
        eps_min + epsilon_Z + dyn_head
    }
}

/// The velocity correction (eq. 2.18), at most 1.
#[inline(always)]
fn velocity_correction<X: Real>(c: &Common<X>, u_normal: f32) -> f32 {
    let epsilon_dyn = if u_normal > 0.0 {
        0.0
    } else {
        40.0 * u_normal.abs() / c.phys.cs0
    };
    if epsilon_dyn > 1.0 {
        1.0
    } else {
        epsilon_dyn
    }
}

/// Port of monaghanBC_2D.
pub struct Plain;
impl MonaghanBc for Plain {
    #[inline(never)] // see MonaghanBc
    fn bc<X: Real>(
        c: &Common<X>,
        _fr: &mut BodyOps,
        iip: usize,
        jjp: usize,
        drx: X,
        drz: X,
        duxp: f32,
        duzp: f32,
    ) -> (f32, f32) {
        let (pdot3, xpp, deltappt) = wall_geometry(c, jjp, drx, drz);
        let q = wall_q(c, pdot3);
        if q < 1.0 && pdot3 > 0.0 && xpp.abs() < deltappt {
            let u_normal = duxp * c.bp.xnb[jjp] + duzp * c.bp.znb[jjp];
            let App = app_fluid(c, c.part.cs[iip], u_normal);
            let epsilon_Z = depth_correction(c, iip, jjp);
            let epsilon_dyn = velocity_correction(c, u_normal);
            let Appc = App * (epsilon_Z + epsilon_dyn);
            let facp = 0.5
                * (1.0 + (c.kern.pi * xpp.abs() / deltappt).cos())
                * (Appc * (1.0 - q) / q.sqrt());
            (c.bp.xnb[jjp] * facp, c.bp.znb[jjp] * facp)
        } else {
            (0.0, 0.0)
        }
    }
}

/// The angular-momentum-correction term of the AngMomCorrection variants:
/// a tangential force proportional to the gravity component along the wall,
/// faded out near and above the still water level.
#[inline(always)]
fn ang_mom_f_tb<X: Real>(
    c: &Common<X>,
    iip: usize,
    g_dot_t: f32,
    xpp: f32,
    fmax: f32,
    deltappt: f32,
) -> f32 {
    let g_dot_t_normalised = g_dot_t.abs() / c.phys.grz.abs();
    let mut f_tb = if xpp > 0.0 {
        c.bp.two_alpha_h * g_dot_t_normalised * fmax * (0.25 * deltappt * c.bp.one_over_r_ij_dot_n)
    } else {
        -c.bp.two_alpha_h * g_dot_t_normalised * fmax * (0.25 * deltappt * c.bp.one_over_r_ij_dot_n)
    };
    let h_SWL_minus_zp = (X::w(c.phys.h_SWL) - c.part.zp[iip]).r4();
    if h_SWL_minus_zp < 0.0 {
        f_tb = 0.0;
    } else if h_SWL_minus_zp < c.bp.rNum_h {
        let mut epsilon_Z_AMC = h_SWL_minus_zp * c.bp.one_over_rNum_h;
        if epsilon_Z_AMC < 0.90 {
            epsilon_Z_AMC += 0.10;
        }
        f_tb *= epsilon_Z_AMC;
    }
    f_tb
}

/// The angular-momentum variants' nudge of the projection xpp of iip on
/// the wall: a particle at or beyond an end of jjp's segment (on the side
/// gravity points along the wall) is scaled by `shrink`, one exactly on the
/// normal moved by `step` of the spacing towards the downhill side.
/// monaghanBC_AngMomCorrection_2D nudges by a hundredth (0.99, 0.01), its
/// floating-body form by a thousandth (0.999, 0.001).
#[inline(always)]
fn off_the_edge<X: Real>(
    c: &Common<X>,
    jjp: usize,
    mut xpp: f32,
    deltappt: f32,
    (shrink, step): (f32, f32),
) -> f32 {
    let g_dot_t = c.phys.grx * c.bp.xtb[jjp] + c.phys.grz * c.bp.ztb[jjp];
    #[allow(clippy::neg_cmp_op_on_partial_ord)]
    if !(xpp.abs() < deltappt) {
        if g_dot_t > 0.0 {
            if xpp > 0.0 {
                xpp *= shrink;
            }
        } else if xpp < 0.0 {
            xpp *= shrink;
        }
    } else if !(xpp.abs() > 0.0) {
        if g_dot_t > 0.0 {
            xpp -= step * deltappt;
        } else {
            xpp += step * deltappt;
        }
    }
    xpp
}

/// Port of monaghanBC_AngMomCorrection_2D (no generated makefile links it;
/// see [`crate::solver::particle_interaction::monaghan`]).
pub struct AngMom;
impl MonaghanBc for AngMom {
    #[inline(never)] // see MonaghanBc
    fn bc<X: Real>(
        c: &Common<X>,
        _fr: &mut BodyOps,
        iip: usize,
        jjp: usize,
        drx: X,
        drz: X,
        duxp: f32,
        duzp: f32,
    ) -> (f32, f32) {
        let (pdot3, xpp, deltappt) = wall_geometry(c, jjp, drx, drz);
        let g_dot_t = c.phys.grx * c.bp.xtb[jjp] + c.phys.grz * c.bp.ztb[jjp];
        let xpp = off_the_edge(c, jjp, xpp, deltappt, (0.99, 0.01));
        let q = wall_q(c, pdot3);
        if q < 1.0 && pdot3 > 0.0 && xpp.abs() < deltappt {
            let u_normal = duxp * c.bp.xnb[jjp] + duzp * c.bp.znb[jjp];
            let App = app_fluid(c, c.part.cs[iip], u_normal);
            let epsilon_Z = depth_correction(c, iip, jjp);
            let epsilon_dyn = velocity_correction(c, u_normal);
            let Appc = App * (epsilon_Z + epsilon_dyn);
            let Prx = xpp.abs() / deltappt;
            let chi_X = 1.0 - Prx;
            let Q_fn = (1.0 - q) / q.sqrt();
            let fmax = Appc * Q_fn;
            let facp = chi_X * fmax;
            let mut fxbp = c.bp.xnb[jjp] * facp;
            let mut fzbp = c.bp.znb[jjp] * facp;
            let f_tb = ang_mom_f_tb(c, iip, g_dot_t, xpp, fmax, deltappt);
            fxbp += c.bp.xtb[jjp] * f_tb;
            fzbp += c.bp.ztb[jjp] * f_tb;
            (fxbp, fzbp)
        } else {
            (0.0, 0.0)
        }
    }
}
