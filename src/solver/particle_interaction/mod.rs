//! The particle interactions: ac_NONE_2D / ac_2D (`ac`, `ac_main`),
//! ac_Conservative_2D, and the pair routines of each boundary condition
//! ([`dalrymple`], [`monaghan`], [`riemann`]) with their shared pieces
//! ([`correction`], [`monaghan_bc`]).
//!
//! Every sweep visits its pairs in the original's order through
//! [`crate::solver::sweep::terms`]; see that module for how the terms are
//! added, on threads, in the same order for every particle.

pub mod correction;
pub mod dalrymple;
pub mod monaghan;
pub mod monaghan_bc;
pub mod riemann;

use super::calculations::GradSums;
use super::common::Common;
use super::parameters::{Boundary, KernelCorrection, Riemann};
use super::real::Real;
use super::sweep::{terms, Kinds, PairKey};
use super::Sph;
use crate::accumulators;
use crate::error::{Error, Result};

/// The ordered (ax, az) updates of one particle in one pair, for the pair
/// bodies whose updates depend on the pair's branch (fluid-wall, wall-wall):
/// each entry is added in turn, as the original's statements do.
///
/// A subtraction is kept as the addition of the negated value: `a - b` and
/// `a + (-b)` are the same IEEE operation (negation is exact), zero signs
/// included. The slots are named, not indexed by the count, so that the
/// compiler can keep a pair's updates in registers (an array indexed by a
/// run-time count has to live in memory, and copying it dominated the
/// repulsive-force sweeps).
#[derive(Clone, Copy, Debug, Default)]
pub struct AxOps {
    n: u8,
    s0: (f32, f32),
    s1: (f32, f32),
    s2: (f32, f32),
    s3: (f32, f32),
}

impl AxOps {
    /// `ax += x; az += z`.
    #[inline(always)]
    pub fn add(&mut self, x: f32, z: f32) {
        match self.n {
            0 => self.s0 = (x, z),
            1 => self.s1 = (x, z),
            2 => self.s2 = (x, z),
            // A pair routine makes at most four updates of one particle.
            _ => self.s3 = (x, z),
        }
        self.n += 1;
    }
    /// `ax -= x; az -= z`.
    #[inline(always)]
    pub fn sub(&mut self, x: f32, z: f32) {
        self.add(-x, -z)
    }
    /// Apply the updates in order.
    #[inline(always)]
    pub fn apply(&self, ax: &mut f32, az: &mut f32) {
        for (k, s) in [self.s0, self.s1, self.s2, self.s3].iter().enumerate() {
            if k < self.n as usize {
                *ax += s.0;
                *az += s.1;
            }
        }
    }
}

/// What the repulsive-force pair routines (plain and Riemann) compute
/// first for a pair within 2h: the velocity difference, the kernel and its
/// corrected gradients, the mean density and sound speed, the viscosity
/// arguments, KC's Shepard terms and the pair's visc_dt term.
pub struct PairStart<X: Real> {
    pub dux: f32,
    pub duz: f32,
    pub Wab: f32,
    pub g: super::calc_viscosity::Grad,
    pub one_over_rhobar: f32,
    pub visc: super::calc_viscosity::ViscArgs<X>,
    pub kc: [Option<(f32, f32)>; 2],
    pub visc_dt: f32,
}

/// The state of one particle of a pair as the pair formulas read it,
/// taken by value: the formulas then need no index into the state, so fast
/// mode can run them over packed copies in a loop the compiler vectorises
/// ([`crate::solver::fast::dalrymple`]). The faithful routines load it from
/// the arrays ([`Side::of`]); the values, and so the bits, are the same.
#[derive(Debug, Clone, Copy, Default)]
pub struct Side {
    pub up: f32,
    pub wp: f32,
    pub rhop: f32,
    pub cs: f32,
    /// p / rho^2 (`pr`, set at the start of `ac`).
    pub pr: f32,
    pub p: f32,
    pub pm: f32,
}

impl Side {
    /// Particle k's values.
    #[inline(always)]
    pub fn of<X: Real>(c: &Common<X>, k: usize) -> Side {
        Side {
            up: c.part.up[k],
            wp: c.part.wp[k],
            rhop: c.part.rhop[k],
            cs: c.part.cs[k],
            pr: c.part.pr[k],
            p: c.part.p[k],
            pm: c.part.pm[k],
        }
    }

    /// Particle k's values that [`pair_start_values`] reads (the others
    /// zero): the faithful routines load no more than before.
    #[inline(always)]
    pub fn start<X: Real>(c: &Common<X>, k: usize) -> Side {
        Side {
            up: c.part.up[k],
            wp: c.part.wp[k],
            rhop: c.part.rhop[k],
            cs: c.part.cs[k],
            pm: c.part.pm[k],
            ..Side::default()
        }
    }

    /// Particle k's values that the pressure term reads (the others zero).
    #[inline(always)]
    pub fn pressure<X: Real>(c: &Common<X>, k: usize) -> Side {
        Side {
            pr: c.part.pr[k],
            p: c.part.p[k],
            ..Side::default()
        }
    }
}

/// See [`PairStart`]; reads the state only.
#[inline(always)]
pub fn pair_start_terms<X: Real, K: super::kernels::Kernel>(
    c: &Common<X>,
    corr: KernelCorrection,
    i: usize,
    j: usize,
    drx: X,
    drz: X,
    rr2: f32,
) -> PairStart<X> {
    let mut s = pair_start_values::<X, K>(c, &Side::start(c, i), &Side::start(c, j), drx, drz, rr2);
    if corr == KernelCorrection::Kc {
        s.kc = correction::kc_terms(c, i, j, s.Wab);
    }
    // Uncorrected, g holds the kernel gradient itself.
    s.g = correction::corrected_gradient(c, corr, i, j, s.g.frxi, s.g.frzi);
    s
}

/// [`pair_start_terms`] of the pair (a, b) from its two sides' values,
/// without kernel correction (`g` the kernel gradient, no KC terms).
#[inline(always)]
pub fn pair_start_values<X: Real, K: super::kernels::Kernel>(
    c: &Common<X>,
    a: &Side,
    b: &Side,
    drx: X,
    drz: X,
    rr2: f32,
) -> PairStart<X> {
    let kern = K::kernel(c, drx, drz, rr2);
    let dot = approach(a, b, drx, drz);
    pair_start_with(c, a, b, drx, drz, rr2, kern, dot)
}

/// The pair's r . (u_a - u_b) in the positions' precision, rounded to
/// REAL(4) (the `dot` of the viscosity and visc_dt).
#[inline(always)]
pub fn approach<X: Real>(a: &Side, b: &Side, drx: X, drz: X) -> f32 {
    (drx * X::w(a.up - b.up) + drz * X::w(a.wp - b.wp)).r4()
}

/// [`pair_start_values`] with the kernel's (Wab, frx, frz) and the pair's
/// [`approach`] given: fast mode's batched walks compute those in loops of
/// their own (each loop of one precision, which the compiler vectorises).
#[inline(always)]
#[allow(clippy::too_many_arguments)]
pub fn pair_start_with<X: Real>(
    c: &Common<X>,
    a: &Side,
    b: &Side,
    drx: X,
    drz: X,
    rr2: f32,
    (Wab, frx, frz): (f32, f32, f32),
    dot: f32,
) -> PairStart<X> {
    let dux = a.up - b.up;
    let duz = a.wp - b.wp;
    let g = super::calc_viscosity::Grad {
        frxi: frx,
        frzi: frz,
        frxj: frx,
        frzj: frz,
    };

    let robar = 0.5 * (a.rhop + b.rhop);
    let one_over_rhobar = 2.0 / (a.rhop + b.rhop);
    let cbar = 0.5 * (a.cs + b.cs);

    PairStart {
        dux,
        duz,
        Wab,
        g,
        one_over_rhobar,
        visc: super::calc_viscosity::ViscArgs {
            dot,
            drx,
            drz,
            dux,
            duz,
            rr2,
            cbar,
            robar,
            one_over_rhobar,
            pmi: a.pm,
            pmj: b.pm,
        },
        kc: [None, None],
        visc_dt: dot / (rr2 + c.phys.eta2),
    }
}

/// The XSPH terms of a fluid pair: (ux, wx) taken from i, weighed with
/// pm(j), and given to j, weighed with `pmi` (pm(i), except where a
/// routine of the original weighs it otherwise).
#[inline(always)]
pub fn xsph_terms<X: Real>(c: &Common<X>, j: usize, s: &PairStart<X>, pmi: f32) -> [f32; 4] {
    let pmj_Wab_over_rhobar = c.part.pm[j] * s.Wab * s.one_over_rhobar;
    let pmi_Wab_over_rhobar = pmi * s.Wab * s.one_over_rhobar;
    [
        s.dux * pmj_Wab_over_rhobar,
        s.duz * pmj_Wab_over_rhobar,
        s.dux * pmi_Wab_over_rhobar,
        s.duz * pmi_Wab_over_rhobar,
    ]
}

accumulators!(
    /// The per-particle sums of the ac sweep's pair bodies (dynamic and
    /// repulsive-force boundaries).
    SphAcc {
        part.ax, part.az, part.ar, part.aTE, part.ux, part.wx,
        visc.dudx_CSPH, visc.dudz_CSPH, visc.dwdx_CSPH, visc.dwdz_CSPH,
        visc.drhodx_CSPH, visc.drhodz_CSPH, visc.dTEdx_CSPH, visc.dTEdz_CSPH,
        visc.curl3y_a, visc.curl3y_b, kern.sum_wab, kern.rhop_sum,
    }
);

impl SphAcc {
    /// Particle k's gradient sums.
    ///
    /// # Safety
    /// The caller owns index k.
    #[inline(always)]
    pub unsafe fn grads(&self, k: usize) -> GradSums<'_> {
        GradSums {
            dudx: self.dudx_CSPH.at(k),
            dudz: self.dudz_CSPH.at(k),
            dwdx: self.dwdx_CSPH.at(k),
            dwdz: self.dwdz_CSPH.at(k),
            drhodx: self.drhodx_CSPH.at(k),
            drhodz: self.drhodz_CSPH.at(k),
            dTEdx: self.dTEdx_CSPH.at(k),
            dTEdz: self.dTEdz_CSPH.at(k),
        }
    }

    /// Add KC's Shepard terms to particle k when there are some.
    ///
    /// # Safety
    /// The caller owns index k.
    #[inline(always)]
    pub unsafe fn add_kc(&self, k: usize, t: Option<(f32, f32)>) {
        if let Some((w, r)) = t {
            *self.sum_wab.at(k) += w;
            *self.rhop_sum.at(k) += r;
        }
    }
}

/// What a thread collects in the ac sweep besides the particle sums: the
/// largest visc_dt term, and the floating-body additions of its pairs with
/// their place in the pair list.
pub struct AcGlobal {
    pub visc_dt: f32,
    pub bodies: Vec<(PairKey, monaghan_bc::BodyOps)>,
    /// The first pair (place, i, j) whose Riemann problem had no solution.
    pub problem: Option<(PairKey, usize, usize)>,
    /// The places of the pairs that write the unit-146 debugging record.
    pub fort146: Vec<PairKey>,
}

impl Default for AcGlobal {
    fn default() -> Self {
        AcGlobal {
            visc_dt: f32::NEG_INFINITY,
            bodies: Vec::new(),
            problem: None,
            fort146: Vec::new(),
        }
    }
}

impl AcGlobal {
    /// Fold one pair in.
    #[inline(always)]
    pub fn add(&mut self, k: PairKey, visc_dt: f32, body: &monaghan_bc::BodyOps) {
        self.visc_dt = crate::fortran::intrinsics::fmax(visc_dt, self.visc_dt);
        if !body.is_empty() {
            self.bodies.push((k, *body));
        }
    }

    /// Combine the threads' collections into `c`: the body additions in
    /// pair order. The visc_dt maximum does not depend on the order its
    /// terms arrive in: a NaN term never wins `fmax`, equal non-zero floats
    /// have the same bits, and visc_dt starts every step at +0, which a -0
    /// term cannot displace.
    pub fn finish<X: Real>(c: &mut Common<X>, gs: Vec<AcGlobal>) {
        let mut bodies = Vec::new();
        let mut problem: Option<(PairKey, usize, usize)> = None;
        let mut n146 = 0;
        for g in gs {
            c.clock.visc_dt = crate::fortran::intrinsics::fmax(g.visc_dt, c.clock.visc_dt);
            bodies.extend(g.bodies);
            if let Some(p) = g.problem {
                if problem.is_none_or(|q| p.0 < q.0) {
                    problem = Some(p);
                }
            }
            n146 += g.fort146.len();
        }
        bodies.sort_by_key(|b| b.0);
        for (_, b) in bodies {
            b.apply(c);
        }
        if let Some((_, i, j)) = problem {
            c.riemann_problem.get_or_insert((c.clock.itime, i, j));
        }
        // The debugging record holds the pair's densities, which no pair
        // term changes.
        for _ in 0..n146 {
            let (i, j) = (8496, 8504);
            let rec = crate::fortran::listwrite::record(&[
                crate::fortran::listwrite::Item::S("antes"),
                crate::fortran::listwrite::Item::I(c.clock.itime),
                crate::fortran::listwrite::Item::R4(c.part.rhop[i]),
                crate::fortran::listwrite::Item::R4(c.part.rhop[j]),
            ]);
            c.fort146.push(rec);
        }
    }
}

/// The floating-body sums the pair routines accumulate, zeroed at the
/// start of each ac sweep.
fn clear_body_sums<X: Real>(c: &mut Common<X>) {
    for v in [
        &mut c.rigid.BigUdot,
        &mut c.rigid.BigWdot,
        &mut c.rigid.X_Friction,
        &mut c.rigid.Z_Friction,
    ] {
        v.iter_mut().for_each(|x| *x = 0.0);
    }
    c.rigid.nb_inFriction.iter_mut().for_each(|x| *x = 0);
}

/// The particles lo..=hi as a slice range (empty when hi < lo).
fn span(lo: usize, hi: usize) -> std::ops::Range<usize> {
    if hi < lo {
        0..0
    } else {
        lo..hi + 1
    }
}

/// Zero the named arrays of `c` over the range.
macro_rules! zero {
    ($c:ident, $r:expr, $($g:ident . $a:ident),+ $(,)?) => {
        $( (*$c.$g.$a)[$r.clone()].fill(0.0); )+
    };
}

/// pr = p / rhop^2 and 1/rhop over the range (ac_2D's start).
fn pressure_terms<X: Real>(c: &mut Common<X>, r: std::ops::Range<usize>) {
    for i in r {
        c.part.pr[i] = c.part.p[i] / (c.part.rhop[i] * c.part.rhop[i]);
        c.filter.one_over_rhop[i] = 1.0 / c.part.rhop[i];
    }
}

/// Keep the CSPH gradients of the last sweep over the range (the `_CSPHo`
/// arrays the MUSCL reconstruction reads) and clear them for the next one;
/// `conservative`: also those of momentum and total energy.
fn save_and_clear_gradients<X: Real>(
    c: &mut Common<X>,
    r: std::ops::Range<usize>,
    conservative: bool,
) {
    macro_rules! keep_clear {
        ($($gn:ident . $now:ident => $go:ident . $old:ident),* $(,)?) => {
            $(
                (*c.$go.$old)[r.clone()].copy_from_slice(&(*c.$gn.$now)[r.clone()]);
                (*c.$gn.$now)[r.clone()].fill(0.0);
            )*
        };
    }
    keep_clear!(
        visc.dudx_CSPH => visc.dudx_CSPHo,
        visc.dudz_CSPH => visc.dudz_CSPHo,
        visc.dwdx_CSPH => visc.dwdx_CSPHo,
        visc.dwdz_CSPH => visc.dwdz_CSPHo,
        visc.dTEdx_CSPH => visc.dTEdx_CSPHo,
        visc.dTEdz_CSPH => visc.dTEdz_CSPHo,
        visc.drhodx_CSPH => visc.drhodx_CSPHo,
        visc.drhodz_CSPH => visc.drhodz_CSPHo,
    );
    if conservative {
        keep_clear!(
            visc.drhoudx_CSPH => visc.drhoudx_CSPHo,
            visc.drhoudz_CSPH => visc.drhoudz_CSPHo,
            visc.drhowdx_CSPH => visc.drhowdx_CSPHo,
            visc.drhowdz_CSPH => visc.drhowdz_CSPHo,
            visc.dTotalEdx_CSPH => visc.dTotalEdx_CSPHo,
            visc.dTotalEdz_CSPH => visc.dTotalEdz_CSPHo,
        );
    }
}

/// What ac_2D does before its sweep: the walls' and the other particles'
/// pressure terms, their sums zeroed, the CSPH gradients saved and
/// cleared, the floating-body sums zeroed. (The walls are the moving ones,
/// nbfm+1..=nb; the others nstart..=np.)
pub(crate) fn ac_main_start<X: Real>(c: &mut Common<X>) {
    clear_body_sums(c);

    // Array by array: one loop over some thirty arrays at once ran at
    // a fraction of the memory bandwidth. Each element gets the same
    // operations as in the original's loop.
    let [walls, all] = ac_main_spans(c);
    pressure_terms(c, walls.clone());
    zero!(c, walls, part.ax, part.az, part.ar, part.ux, part.wx, part.aTE);
    let clear_vort = c.clock.ipoute == 1 && c.visc.i_vort == 1;
    pressure_terms(c, all.clone());
    zero!(
        c,
        all,
        part.ax,
        part.az,
        part.ar,
        part.ux,
        part.wx,
        part.aTE,
        kern.sum_wab,
        kern.rhop_sum
    );
    save_and_clear_gradients(c, all.clone(), false);
    if clear_vort {
        zero!(c, all, visc.curl3y_a, visc.curl3y_b);
    }
}

/// What ac_2D does after its sweep: the rates the time stepping reads.
pub(crate) fn ac_main_end<X: Real>(c: &mut Common<X>) {
    let r = span(c.bp.nstart.max(1) as usize, c.phys.np as usize);
    // Array by array over slices: the same values as the original's one
    // loop, without reloading every array through Common per element.
    (*c.part.udot)[r.clone()].copy_from_slice(&(*c.part.ax)[r.clone()]);
    (*c.part.wdot)[r.clone()].copy_from_slice(&(*c.part.az)[r.clone()]);
    (*c.part.rdot)[r.clone()].copy_from_slice(&(*c.part.ar)[r.clone()]);
    (*c.part.TEdot)[r.clone()].copy_from_slice(&(*c.part.aTE)[r.clone()]);
    let eps = c.phys.eps;
    for (d, u) in (*c.phys.xcor)[r.clone()]
        .iter_mut()
        .zip(&(*c.part.ux)[r.clone()])
    {
        *d = eps * u;
    }
    for (d, w) in (*c.phys.zcor)[r.clone()].iter_mut().zip(&(*c.part.wx)[r]) {
        *d = eps * w;
    }
}

/// The particles ac_2D zeroes and sums for: the moving walls
/// nbfm+1..=nb, then nstart..=np (see [`ac_main_start`]).
pub(crate) fn ac_main_spans<X: Real>(c: &Common<X>) -> [std::ops::Range<usize>; 2] {
    [
        span((c.moving.nbfm + 1).max(1) as usize, c.phys.nb as usize),
        span(c.bp.nstart.max(1) as usize, c.phys.np as usize),
    ]
}

impl<X: Real> Sph<X> {
    /// Port of ac_NONE_2D (`ac` without kernel correction); the corrected
    /// variants (ac_KC, ac_KGC) are selected here too. The step routines
    /// reach it through [`Sph::interact`], where fast mode may take over.
    pub fn ac(&mut self) -> Result<()> {
        match self.opt.correction {
            KernelCorrection::None => self.ac_main(),
            KernelCorrection::Kc => self.ac_KC(),
            KernelCorrection::Kgc => self.ac_KGC(),
        }
    }

    /// Port of ac_2D (`ac_main`): zero the accumulators, sweep all pairs,
    /// and hand the accelerations to the time stepping.
    pub fn ac_main(&mut self) -> Result<()> {
        if self.opt.conservative {
            return self.ac_main_Conservative();
        }
        ac_main_start(&mut self.c);
        let fb = self.opt.floating_bodies;
        let kinds = Kinds {
            boundary_boundary: fb,
        };
        match self.opt.bc {
            Boundary::Dalrymple => {
                let corr = self.opt.correction;
                crate::with_kernel!(self.opt.kernel, K => crate::with_viscosity!(self.opt.viscosity, V => {
                    let p = dalrymple::DalrympleTerms::<K, V> { corr, fb, _t: Default::default() };
                    terms(&mut self.c, kinds, &p, &self.par);
                }));
            }
            Boundary::Monaghan => {
                if self.opt.riemann == Riemann::None {
                    monaghan::sweep_monaghan(&mut self.c, kinds, &self.opt, &self.par);
                } else {
                    riemann::sweep_riemann(&mut self.c, kinds, &self.opt, &self.par);
                }
            }
        }
        self.after_riemann_sweep()?;
        ac_main_end(&mut self.c);
        Ok(())
    }

    /// What the Riemann pair routines leave for the caller: the unit-146
    /// debugging records, and the stop when the solver found no wave
    /// pattern for a pair.
    fn after_riemann_sweep(&mut self) -> Result<()> {
        if !self.c.fort146.is_empty() {
            let recs = std::mem::take(&mut self.c.fort146);
            // gfortran opens an unconnected unit as fort.<n> on first use,
            // from the start of the file.
            if !self.io.has_unit(146) {
                self.io.open_unit(146, "fort.146")?;
            }
            for r in recs {
                self.io.unit_rec(146, &r)?;
            }
        }
        if let Some((itime, i, j)) = self.c.riemann_problem.take() {
            self.io.say(&[]);
            self.io.say(&[crate::fortran::listwrite::Item::S(
                "Problem in Riemann Solver",
            )]);
            return Err(Error::file(
                "sphysics2d",
                format!(
                "Problem in Riemann Solver at itime {}: no HLLC wave pattern for particles {} and {} \
                 (NaN in the pair state); the original stops here too",
                    itime, i, j
                ),
            ));
        }
        Ok(())
    }

    /// Port of ac_main of ac_Conservative_2D: zero the accumulators of the
    /// conservative variables (aVol and the momentum/energy gradients too),
    /// sweep all pairs with the conservative Riemann routines, and the XSPH
    /// correction. The rates stay in ax, az, ar, aVol, aTE for
    /// correct_Conservative.
    pub fn ac_main_Conservative(&mut self) -> Result<()> {
        let c = &mut self.c;
        clear_body_sums(c);

        let walls = span((c.moving.nbfm + 1).max(1) as usize, c.phys.nb as usize);
        zero!(c, walls, part.ax, part.az, part.ar, part.aVol, part.aTE);
        let clear_vort = c.clock.ipoute == 1 && c.visc.i_vort == 1;
        let all = span(c.bp.nstart.max(1) as usize, c.phys.np as usize);
        zero!(
            c,
            all,
            part.ax,
            part.az,
            part.ar,
            part.aVol,
            part.aTE,
            part.ux,
            part.wx,
            kern.sum_wab,
            kern.rhop_sum
        );
        save_and_clear_gradients(c, all.clone(), true);
        if clear_vort {
            zero!(c, all, visc.curl3y_a, visc.curl3y_b);
        }

        // getdata refuses the dynamic boundary with this formulation, so
        // the sweep is always the repulsive-force Riemann one.
        let kinds = Kinds {
            boundary_boundary: self.opt.floating_bodies,
        };
        riemann::sweep_riemann(&mut self.c, kinds, &self.opt, &self.par);
        self.after_riemann_sweep()?;

        let c = &mut self.c;
        for i in c.bp.nstart.max(1) as usize..=c.phys.np as usize {
            // The original computes 1/sum_wab here but leaves the XSPH
            // term unnormalised.
            c.phys.xcor[i] = c.phys.eps * c.part.ux[i];
            c.phys.zcor[i] = c.phys.eps * c.part.wx[i];
        }
        Ok(())
    }
}
