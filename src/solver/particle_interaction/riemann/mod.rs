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

mod solvers;

pub use solvers::{
    approx_RiemannSolver_Conservative, approx_RiemannSolver_NonConservative, limiter,
};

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
