//! The pair routines of the repulsive-force boundary (iBC = 1):
//! self_BC_Monaghan_2D, celij_BC_Monaghan_2D and their floating-body forms
//! self_BC_Monaghan_FloatingBodies_2D, celij_BC_Monaghan_FloatingBodies_2D.
//!
//! Fluid-fluid pairs get the full SPH terms; a fluid particle near a wall
//! particle gets the wall force of the chosen `monaghanBC` routine
//! ([`super::monaghan_bc`]) and the wall viscosity. In the floating-body
//! form a floating wall particle also gets the opposite force (mass
//! weighted), and wall particles of different bodies repel each other.
//!
//! The floating-body self and celij routines of the original differ in
//! three slips, kept here (`CELIJ` selects): self adds `term2j` to aTE(i);
//! celij weighs the XSPH term of j with pm(j) and the wall viscosity on a
//! floating j with pVol(i).
//!
//! The angular-momentum-correction forms of monaghanBC exist in the
//! original's sources but no generated makefile links them (the lines are
//! commented out in the generator); they are selected here only by
//! [`crate::solver::parameters::Options`]' `monaghan_ang_mom` (the
//! `--monaghan-ang-mom-correction` switch of sphysics2d).

use super::monaghan_bc::{
    AngMom, BodyOps, FloatingBodies, FloatingBodiesAngMom, MonaghanBc, Plain,
};
use super::{pair_start_terms, xsph_terms, AcGlobal, AxOps, Side, SphAcc};
use crate::solver::calc_viscosity::Viscosity;
use crate::solver::calculations::{velocity_gradients_terms, vorticity_terms};
use crate::solver::common::Common;
use crate::solver::kernels::Kernel;
use crate::solver::parameters::{KernelCorrection, Options};
use crate::solver::real::Real;
use crate::solver::sweep::{terms, Kinds, Pair, PairKey, PairTerms, Par};

/// `p_v` with Monaghan's tensile correction when the kernel asks for it.
#[inline(always)]
pub(crate) fn pressure_term<X: Real, K: Kernel>(
    c: &Common<X>,
    i: usize,
    j: usize,
    Wab: f32,
) -> f32 {
    pressure_term_values::<X, K>(c, &Side::pressure(c, i), &Side::pressure(c, j), Wab)
}

/// [`pressure_term`] from the two sides' values.
#[inline(always)]
pub(crate) fn pressure_term_values<X: Real, K: Kernel>(
    c: &Common<X>,
    a: &Side,
    b: &Side,
    Wab: f32,
) -> f32 {
    let mut p_v = a.pr + b.pr;
    if K::tensile(c) {
        let mut fab = Wab * c.kern.od_Wdeltap;
        fab = fab * fab;
        fab = fab * fab;
        let Ra = if a.p > 0.0 {
            0.01 * a.pr
        } else {
            0.2 * a.pr.abs()
        };
        let Rb = if b.p > 0.0 {
            0.01 * b.pr
        } else {
            0.2 * b.pr.abs()
        };
        p_v += (Ra + Rb) * fab;
    }
    p_v
}

/// The wall viscosity coefficient `pVol(k)*visc_wall*((drx*frx+drz*frz)/(rr2+eta2))`.
#[inline(always)]
pub(super) fn wall_visc<X: Real>(
    c: &Common<X>,
    k: usize,
    drx: X,
    drz: X,
    frx: f32,
    frz: f32,
    rr2: f32,
) -> f32 {
    (X::w(c.filter.pVol[k] * c.phys.visc_wall)
        * ((drx * X::w(frx) + drz * X::w(frz)) / X::w(rr2 + c.phys.eta2)))
    .r4()
}

/// `call MonaghanBC(...)`: the variant for the floating-body flag and the
/// angular-momentum switch; the floating-body friction goes to `fr`.
#[inline(always)]
pub(super) fn wall_force<X: Real>(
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
    match (fb, amc) {
        (false, false) => Plain::bc(c, fr, iip, jjp, drx, drz, duxp, duzp),
        (false, true) => AngMom::bc(c, fr, iip, jjp, drx, drz, duxp, duzp),
        (true, false) => FloatingBodies::bc(c, fr, iip, jjp, drx, drz, duxp, duzp),
        (true, true) => FloatingBodiesAngMom::bc(c, fr, iip, jjp, drx, drz, duxp, duzp),
    }
}

/// The updates of fluid particle f's (ax, az) from wall particle w (the
/// distance vector from w to f, the velocity difference u_f - u_w and the
/// kernel gradient of f's side): the wall force of the chosen monaghanBC
/// routine, then the wall viscosity; also the wall force itself, which a
/// floating wall receives with the opposite sign. Fast mode's repulsive
/// walls ([`crate::solver::fast::dalrymple`]) take it too.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
pub fn fluid_wall_ops<X: Real>(
    c: &Common<X>,
    body: &mut BodyOps,
    fb: bool,
    amc: bool,
    f: usize,
    w: usize,
    drx: X,
    drz: X,
    rr2: f32,
    dux: f32,
    duz: f32,
    frx: f32,
    frz: f32,
) -> (AxOps, f32, f32) {
    let mut ops = AxOps::default();
    let (fxbMON, fzbMON) = wall_force(c, body, fb, amc, f, w, drx, drz, dux, duz);
    ops.add(fxbMON, fzbMON);
    let temp = wall_visc(c, f, drx, drz, frx, frz, rr2);
    ops.add(temp * dux, temp * duz);
    (ops, fxbMON, fzbMON)
}

/// What one pair of the repulsive-force routines adds: the ordered (ax,
/// az) updates of i and j, the fluid-fluid sums, KC's terms, the visc_dt
/// term and the floating-body additions.
#[derive(Clone, Copy)]
pub struct MonaghanT<VT> {
    ops_i: AxOps,
    ops_j: AxOps,
    fluid: Option<FluidT<VT>>,
    kc: [Option<(f32, f32)>; 2],
    visc_dt: f32,
    body: BodyOps,
}

/// The fluid-fluid part of [`MonaghanT`] (after the pressure force, which
/// is in the (ax, az) updates).
#[derive(Clone, Copy)]
struct FluidT<VT> {
    visc: VT,
    /// The CSPH velocity gradients' terms (zero where the viscosity does
    /// not read them: [`Viscosity::READS_VELOCITY_GRADIENTS`]).
    grad: [[f32; 4]; 2],
    ar: [f32; 2],
    aTE: [f32; 2],
    /// XSPH: (ux, wx) taken from i, then given to j.
    xsph: [f32; 4],
    curl: Option<[f32; 4]>,
}

/// The pair body of self/celij_BC_Monaghan_2D and their floating-body
/// forms. `fb`: floating-body form; the pair's `celij` flag selects the
/// celij form of the floating-body routine (see the module doc). The
/// kernel correction and the monaghanBC variant are chosen at run time
/// (`corr`, `amc`) to keep the number of compiled loops small.
pub struct MonaghanTerms<K, V> {
    pub corr: KernelCorrection,
    pub fb: bool,
    pub amc: bool,
    pub _t: std::marker::PhantomData<(K, V)>,
}

impl<X: Real, K: Kernel, V: Viscosity> PairTerms<X> for MonaghanTerms<K, V> {
    type T = MonaghanT<V::T>;
    type Acc = SphAcc;
    type G = AcGlobal;

    fn take(&self, c: &mut Common<X>) -> SphAcc {
        SphAcc::take(c)
    }
    fn restore(&self, c: &mut Common<X>, acc: SphAcc) {
        acc.restore(c)
    }
    fn new_global(&self) -> AcGlobal {
        AcGlobal::default()
    }

    #[inline(always)]
    fn compute(&self, c: &Common<X>, p: &Pair<X>) -> MonaghanT<V::T> {
        let (i, j) = (p.i as usize, p.j as usize);
        let (drx, drz, rr2) = (p.drx, p.drz, p.rr2);
        let amc = self.amc;
        let st = pair_start_terms::<X, K>(c, self.corr, i, j, drx, drz, rr2);
        let (dux, duz, Wab, g) = (st.dux, st.duz, st.Wab, st.g);
        let (frxi, frzi, frxj, frzj) = (g.frxi, g.frzi, g.frxj, g.frzj);

        let p_v = pressure_term::<X, K>(c, i, j, Wab);

        // Separate locals, put together at the end: the compiler keeps
        // them apart (in registers where they fit) instead of building and
        // copying one large record.
        let mut ops_i = AxOps::default();
        let mut ops_j = AxOps::default();
        let mut fluid = None;
        let mut body = BodyOps::default();
        let nb = c.phys.nb as usize;
        let nbfm = c.moving.nbfm.max(0) as usize;
        if i > nb && j > nb {
            ops_i.sub(c.part.pm[j] * p_v * frxi, c.part.pm[j] * p_v * frzi);
            ops_j.add(c.part.pm[i] * p_v * frxj, c.part.pm[i] * p_v * frzj);

            let grad = if V::READS_VELOCITY_GRADIENTS {
                velocity_gradients_terms(c, i, j, dux, duz, &g)
            } else {
                [[0.0; 4]; 2]
            };

            let (visc, term2i, term2j) = V::terms(c, &st.visc, i, j, &g);

            let dot2i = dux * frxi + duz * frzi;
            let dot2j = dux * frxj + duz * frzj;
            let ar = [c.part.pm[j] * dot2i, c.part.pm[i] * dot2j];

            let term1i = 0.5 * p_v * (frxi * dux + frzi * duz);
            let term1j = 0.5 * p_v * (frxj * dux + frzj * duz);
            // The floating-body self routine adds term2j to particle i.
            let t2i = if self.fb && !p.celij { term2j } else { term2i };
            let aTE = [
                c.part.pm[j] * (term1i + t2i),
                c.part.pm[i] * (term1j + term2j),
            ];

            // The floating-body celij routine weighs j's term with pm(j).
            let pmi = if self.fb && p.celij {
                c.part.pm[j]
            } else {
                c.part.pm[i]
            };
            let xsph = xsph_terms(c, j, &st, pmi);

            let curl = if c.clock.ipoute == 1 && c.visc.i_vort == 1 {
                Some(vorticity_terms(c, i, j, dux, duz, &g))
            } else {
                None
            };
            fluid = Some(FluidT {
                visc,
                grad,
                ar,
                aTE,
                xsph,
                curl,
            });
        } else if i > nb && j <= nb {
            let (fxbMON, fzbMON);
            (ops_i, fxbMON, fzbMON) = fluid_wall_ops(
                c, &mut body, self.fb, amc, i, j, drx, drz, rr2, dux, duz, frxi, frzi,
            );
            if self.fb && j > nbfm {
                // The opposite force on the floating body (not per unit mass).
                ops_j.sub(fxbMON * c.part.pm[i], fzbMON * c.part.pm[i]);
                let k = if p.celij { i } else { j };
                let temp = wall_visc(c, k, drx, drz, frxj, frzj, rr2);
                ops_j.sub(temp * dux * c.part.pm[i], temp * duz * c.part.pm[i]);
            }
        } else if j > nb && i <= nb {
            let (fxbMON, fzbMON) =
                wall_force(c, &mut body, self.fb, amc, j, i, -drx, -drz, -dux, -duz);
            ops_j.add(fxbMON, fzbMON);
            let temp = wall_visc(c, j, drx, drz, frxj, frzj, rr2);
            ops_j.sub(temp * dux, temp * duz);
            if self.fb && i > nbfm {
                ops_i.sub(fxbMON * c.part.pm[j], fzbMON * c.part.pm[j]);
                let temp = wall_visc(c, i, drx, drz, frxi, frzi, rr2);
                ops_i.add(temp * dux * c.part.pm[j], temp * duz * c.part.pm[j]);
            }
        } else if self.fb && i <= nb && j <= nb {
            // Wall particles of a floating body against other walls.
            (ops_i, ops_j) = wall_wall_terms(c, &mut body, amc, i, j, drx, drz, dux, duz);
        }
        MonaghanT {
            ops_i,
            ops_j,
            fluid,
            kc: st.kc,
            visc_dt: st.visc_dt,
            body,
        }
    }

    #[inline(always)]
    unsafe fn apply_i(&self, a: &SphAcc, p: &Pair<X>, t: &MonaghanT<V::T>) {
        let i = p.i as usize;
        let (ax, az) = (a.ax.at(i), a.az.at(i));
        t.ops_i.apply(ax, az);
        if let Some(f) = &t.fluid {
            if V::READS_VELOCITY_GRADIENTS {
                a.grads(i).sub_velocity(&f.grad[0]);
            }
            V::add_i(ax, az, &f.visc);
            *a.ar.at(i) += f.ar[0];
            *a.aTE.at(i) += f.aTE[0];
            *a.ux.at(i) -= f.xsph[0];
            *a.wx.at(i) -= f.xsph[1];
            if let Some(cu) = f.curl {
                *a.curl3y_a.at(i) += cu[0];
                *a.curl3y_b.at(i) += cu[1];
            }
        }
        a.add_kc(i, t.kc[0]);
    }

    #[inline(always)]
    unsafe fn apply_j(&self, a: &SphAcc, p: &Pair<X>, t: &MonaghanT<V::T>) {
        let j = p.j as usize;
        let (ax, az) = (a.ax.at(j), a.az.at(j));
        t.ops_j.apply(ax, az);
        if let Some(f) = &t.fluid {
            if V::READS_VELOCITY_GRADIENTS {
                a.grads(j).sub_velocity(&f.grad[1]);
            }
            V::add_j(ax, az, &f.visc);
            *a.ar.at(j) += f.ar[1];
            *a.aTE.at(j) += f.aTE[1];
            *a.ux.at(j) += f.xsph[2];
            *a.wx.at(j) += f.xsph[3];
            if let Some(cu) = f.curl {
                *a.curl3y_a.at(j) += cu[2];
                *a.curl3y_b.at(j) += cu[3];
            }
        }
        a.add_kc(j, t.kc[1]);
    }

    #[inline(always)]
    fn global(&self, g: &mut AcGlobal, k: PairKey, _p: &Pair<X>, t: &MonaghanT<V::T>) {
        g.add(k, t.visc_dt, &t.body);
    }

    fn finish(&self, c: &mut Common<X>, gs: Vec<AcGlobal>) {
        AcGlobal::finish(c, gs)
    }
}

/// Wall particles of floating bodies against other wall particles (the
/// same in every repulsive-force floating-body pair routine, Riemann forms
/// included): the pair force weighted with the partner's mass, as the
/// ordered (ax, az) updates of i and of j.
#[inline(always)]
pub(super) fn wall_wall_terms<X: Real>(
    c: &Common<X>,
    fr: &mut BodyOps,
    amc: bool,
    i: usize,
    j: usize,
    drx: X,
    drz: X,
    dux: f32,
    duz: f32,
) -> (AxOps, AxOps) {
    let (mut oi, mut oj) = (AxOps::default(), AxOps::default());
    let nbfm = c.moving.nbfm.max(0) as usize;
    if i > nbfm {
        if j > nbfm {
            if c.rigid.num_FB > 1 && c.rigid.i_FB_Pointer_Info[i] != c.rigid.i_FB_Pointer_Info[j] {
                let (fxbMON, fzbMON) = wall_force(c, fr, true, amc, i, j, drx, drz, dux, duz);
                oi.add(fxbMON * c.part.pm[j], fzbMON * c.part.pm[j]);
                oj.sub(fxbMON * c.part.pm[j], fzbMON * c.part.pm[j]);
            }
        } else {
            let (fxbMON, fzbMON) = wall_force(c, fr, true, amc, i, j, drx, drz, dux, duz);
            oi.add(fxbMON * c.part.pm[j], fzbMON * c.part.pm[j]);
        }
    } else if j > nbfm {
        let (fxbMON, fzbMON) = wall_force(c, fr, true, amc, j, i, -drx, -drz, -dux, -duz);
        oj.add(fxbMON * c.part.pm[i], fzbMON * c.part.pm[i]);
    }
    (oi, oj)
}

/// The pair sweep of ac_2D with the repulsive-force routines the options
/// select: self_BC_Monaghan_2D / celij_BC_Monaghan_2D and their
/// floating-body forms (the pair's `celij` flag picks the routine).
pub fn sweep_monaghan<X: Real>(c: &mut Common<X>, kinds: Kinds, opt: &Options, par: &Par) {
    let (corr, amc) = (opt.correction, opt.monaghan_ang_mom);
    // One compiled copy per kernel: these two sweeps (with the dynamic
    // boundary's, in `ac_main`) are most of a faithful run, and choosing
    // the kernel pair by pair cost golden case 3 about a sixth of its time
    // (ARCHITECTURE.md, "Compile time").
    crate::with_kernel_static!(opt.kernel, K => crate::with_viscosity!(opt.viscosity, V => {
        let fb = opt.floating_bodies;
        let p = MonaghanTerms::<K, V> { corr, fb, amc, _t: std::marker::PhantomData };
        terms(c, kinds, &p, par);
    }));
}
