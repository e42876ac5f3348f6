//! Fast mode's batched walk for the repulsive-force walls (Monaghan 1994;
//! golden cases 3 and 4, the AAU flume), with the laminar + SPS viscosity
//! or another, and with fast mode's density diffusion: the same result bit
//! for bit as the scalar walk of [`super::dalrymple`] (its `pair` and
//! `sweep_verlet`), each pair evaluated once.
//!
//! A block of places' pairs inside the support is packed with both sides'
//! values ([`Row`]: the dynamic boundary's [`Side`] and, for the SPS
//! viscosity, the SPS stresses per unit rho^2 and the volume) into fixed
//! arrays ([`Batch`]); the fluid-fluid terms of every pair, the four CSPH
//! velocity gradients the SPS stresses read and the density-diffusion
//! terms are computed in loops without branches or indexed reads, each of
//! one precision (see `lanes` in [`batch`]), which the compiler turns into vector code (compiled for AVX2 where the processor
//! has it, in a function of its own: inlined into the walk, or with the
//! batch's arrays reached through one borrow, the loop stays scalar, the
//! compiler giving up on the checks that its stores change no input); then the pairs are added place by place in the scalar walk's
//! order. A pair of a wall particle with a fluid one is left to the scalar
//! walk's `pair` at its place in that order (it reads the wall's normals by
//! index, and walls are a small share of the pairs).
//!
//! What is summed is what the run reads: of the eight CSPH gradients only
//! the velocity ones (the SPS stresses' input; the density and energy ones
//! are read by the Riemann solver only, which does not run here), and no
//! vorticity (frames that write it run the scalar walk).
//!
//! The batch and the loops over it are in [`batch`].
#![allow(non_snake_case)]

use crate::error::Result;
use crate::fortran::intrinsics::fmax;
use crate::solver::calc_viscosity::{Artificial, Grad, Laminar, LaminarSps, ViscArgs, Viscosity};
use crate::solver::common::Common;
use crate::solver::kernels::Kernel;
use crate::solver::parameters::{Boundary, KernelCorrection, Options, Riemann, ViscosityKind};
use crate::solver::particle_interaction::{ac_direct_end, ac_fast_repulsive_start};
use crate::solver::particle_interaction::{ac_main_spans, swap_direct_rates};
use crate::solver::particle_interaction::{Side, SphAcc};
use crate::solver::real::Real;
use crate::solver::sweep::{support, Par};
use crate::solver::Sph;

use super::batched::Window;
use super::scalar::{by_ranges, pair, put_sums, Near, Reads, Sums};
use super::scalar::{current_list, sweep_verlet, Delta};
use super::verlet::{Later, Offset, Offsets, Verlet};

#[cfg(target_arch = "x86_64")]
mod avx2;
mod batch;

use batch::{batch_delta, batch_terms, Batch, BATCH, O_DI, O_DJ, O_FI, O_FJ, O_GI, O_GJ, O_VD};

/// The viscosities of the batched walk: their terms from the values the
/// batch carries (the SPS stresses of both sides) instead of by index. The
/// default is for the viscosities that read nothing by index.
pub(super) trait ByTau: Viscosity {
    /// [`Viscosity::terms`] with the SPS stresses per unit rho^2 (xx, xz,
    /// zz) of i and of j.
    #[inline(always)]
    fn terms_tau<X: Real>(
        c: &Common<X>,
        a: &ViscArgs<X>,
        g: &Grad,
        _ti: [f32; 3],
        _tj: [f32; 3],
    ) -> (Self::T, f32, f32) {
        Self::terms(c, a, 0, 0, g)
    }
}

impl ByTau for Artificial {}
impl ByTau for Laminar {}

impl ByTau for LaminarSps {
    #[inline(always)]
    fn terms_tau<X: Real>(
        c: &Common<X>,
        a: &ViscArgs<X>,
        g: &Grad,
        ti: [f32; 3],
        tj: [f32; 3],
    ) -> ([[f32; 4]; 2], f32, f32) {
        // i's stress plus j's, as the faithful routine adds them
        let tau_c = [ti[0] + tj[0], ti[1] + tj[1], ti[2] + tj[2]];
        LaminarSps::terms_of(c, a, g, tau_c)
    }
}

/// The fields of a [`Row`]: [`Side`]'s, then the SPS stresses per unit
/// rho^2, the particle volume and whether it is a wall particle.
const UP: usize = 0;
const WP: usize = 1;
const RHOP: usize = 2;
const CS: usize = 3;
const PR: usize = 4;
const P: usize = 5;
const PM: usize = 6;
const TXX: usize = 7;
const TXZ: usize = 8;
const TZZ: usize = 9;
const VOL: usize = 10;
/// 1 for a wall particle, 0 for a fluid one.
const WALL: usize = 11;
/// The number of fields of a [`Row`].
const FIELDS: usize = 12;

/// A particle's values as the walk reads them, by place.
#[derive(Clone, Copy, Default)]
#[repr(C, align(16))]
pub(super) struct Row([f32; 12]);

impl Row {
    #[inline(always)]
    fn of<X: Real>(c: &Common<X>, k: usize, sps: bool) -> Row {
        let s = Side::of(c, k);
        let (txx, txz, tzz, vol) = if sps {
            (
                c.visc.tau_xx_uno_rho2[k],
                c.visc.tau_xz_uno_rho2[k],
                c.visc.tau_zz_uno_rho2[k],
                c.filter.pVol[k],
            )
        } else {
            (0.0, 0.0, 0.0, 0.0)
        };
        let wall = if k <= c.phys.nb as usize { 1.0 } else { 0.0 };
        Row([
            s.up, s.wp, s.rhop, s.cs, s.pr, s.p, s.pm, txx, txz, tzz, vol, wall,
        ])
    }
}

/// The positions and [`Row`]s of the particles of a [`Verlet`] list in its
/// place order, kept between calls (their buffers are reused).
#[derive(Default)]
pub struct WallPlaces<X> {
    xz: Vec<[X; 2]>,
    rows: Vec<Row>,
}

/// Fills `p` for the list `v`: on the workers, a run of places each.
fn by_place<X: Real>(c: &Common<X>, v: &Verlet<X>, par: &Par, sps: bool, p: &mut WallPlaces<X>) {
    let n = v.order.len();
    p.xz.resize(n, [X::w(0.0); 2]);
    p.rows.resize(n, Row::default());
    let gather = |lo: usize, xz: &mut [[X; 2]], rows: &mut [Row]| {
        let ks = &v.order[lo..lo + xz.len()];
        for ((k, x), r) in ks.iter().zip(xz).zip(rows) {
            let k = *k as usize;
            *x = [c.part.xp[k], c.part.zp[k]];
            *r = Row::of(c, k, sps);
        }
    };
    super::by_place_runs(par, &mut p.xz, &mut p.rows, gather);
}

/// A piece of a place's pairs in a batch: (place, first pair, end of its
/// pairs, whether the place's last pair is in it).
type Piece = (usize, usize, usize, bool);

/// What every worker range reads.
struct Walk<'a, X: Real, D> {
    c: &'a Common<X>,
    v: &'a Verlet<X>,
    l: Later<'a, D>,
    xz: &'a [[X; 2]],
    rows: &'a [Row],
    acc: &'a SphAcc,
    rd: Reads,
    first: usize,
    /// The processor has AVX2 and the portable steps are not asked for.
    avx2: bool,
}

/// The scalar walk's result (`scalar::sweep_verlet` with `rd`, whose
/// `walls` is set and `curl` is not), batched: every listed particle's
/// sums from particle `first` on written into `acc`; the largest visc_dt
/// term.
#[allow(clippy::too_many_arguments)]
pub(super) fn sweep_repulsive<X: Real, K: Kernel, V: ByTau>(
    c: &Common<X>,
    v: &Verlet<X>,
    par: &Par,
    rd: Reads,
    acc: &SphAcc,
    first: usize,
    places: &mut WallPlaces<X>,
) -> f32 {
    debug_assert!(rd.walls.is_some() && !rd.curl);
    match &v.nb {
        Offsets::Narrow(nb) => walk::<X, K, V, _>(c, v, v.later(nb), par, rd, acc, first, places),
        Offsets::Wide(nb) => walk::<X, K, V, _>(c, v, v.later(nb), par, rd, acc, first, places),
    }
}

#[allow(clippy::too_many_arguments)]
fn walk<X: Real, K: Kernel, V: ByTau, D: Offset>(
    c: &Common<X>,
    v: &Verlet<X>,
    l: Later<D>,
    par: &Par,
    rd: Reads,
    acc: &SphAcc,
    first: usize,
    places: &mut WallPlaces<X>,
) -> f32 {
    #[cfg(target_arch = "x86_64")]
    let avx2 = !par.fast_portable && std::arch::is_x86_feature_detected!("avx2");
    #[cfg(not(target_arch = "x86_64"))]
    let avx2 = false;
    by_place(c, v, par, rd.grad, places);
    let w = Walk {
        c,
        v,
        l,
        xz: &places.xz,
        rows: &places.rows,
        acc,
        rd,
        first,
        avx2,
    };
    let run = |r: usize| {
        #[cfg(target_arch = "x86_64")]
        if avx2 {
            // SAFETY: the processor has AVX2.
            return unsafe { range_avx2::<X, K, V, D>(&w, r) };
        }
        range::<X, K, V, D>(&w, r)
    };
    by_ranges(v, par, run)
}

/// [`range`] compiled for AVX2: every lane does the scalar code's IEEE
/// operations (no multiply-add is fused), so the terms are bit for bit
/// those of the plain build.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn range_avx2<X: Real, K: Kernel, V: ByTau, D: Offset>(w: &Walk<X, D>, r: usize) -> f32 {
    range::<X, K, V, D>(w, r)
}

/// Worker range r: its pairs in batches, the sums of the places it owns
/// written into `acc` (from particle `first` on); its largest visc_dt term.
#[inline(always)]
fn range<X: Real, K: Kernel, V: ByTau, D: Offset>(w: &Walk<X, D>, r: usize) -> f32 {
    let (c, v, l, rows) = (w.c, w.v, w.l, w.rows);
    let (walk, lo, hi) = v.ranges[r];
    // The sums of the places being added, in a window of places (the
    // dynamic boundary's [`Window`]: written out as each place is done),
    // and one more slot where the pairs with a later range's places put
    // j's terms (dropped).
    let window = Window::new(v.far(), hi - lo);
    let mut own = vec![Sums::default(); window.len() + 1];
    let mut bt = Batch::<X>::new();
    let mut pieces: Vec<Piece> = Vec::new();
    let mut st = Open {
        si: Sums::default(),
        open: false,
        vd: f32::NEG_INFINITY,
    };
    let mut a = walk;
    let mut from = 0usize;
    while a < hi {
        pieces.clear();
        let mut n = 0usize;
        while a < hi && n < BATCH {
            let cand = l.walked(a, lo, hi);
            let take = (cand.len() - from).min(BATCH - n);
            let n0 = n;
            n = pack(c, w.xz, a, &cand[from..from + take], &mut bt, n);
            let s = &rows[a].0;
            for (f, x) in bt.si.iter_mut().zip(s) {
                f[n0..n].fill(*x);
            }
            from += take;
            let done = from == cand.len();
            pieces.push((a, n0, n, done));
            if done {
                a += 1;
                from = 0;
            }
        }
        sj_in(w, &mut bt, n);
        if w.rd.grad {
            batch_terms::<X, K, V, true>(c, &mut bt, n, w.avx2);
        } else {
            batch_terms::<X, K, V, false>(c, &mut bt, n, w.avx2);
        }
        if let Some(d) = &w.rd.delta {
            batch_delta(d, &mut bt, n);
        }
        add_pieces::<X, K, V, D>(w, &bt, &pieces, &mut own, window, lo, hi, &mut st);
    }
    st.vd
}

/// j's values of the batch's first `n` pairs, from the rows of their places
/// (with AVX2 by transposes, [`avx2::rows_in`]).
#[inline(always)]
fn sj_in<X: Real, D>(w: &Walk<X, D>, bt: &mut Batch<X>, n: usize) {
    #[cfg(target_arch = "x86_64")]
    if w.avx2 {
        // SAFETY: the processor has AVX2.
        return unsafe { avx2::rows_in(bt, w.rows, n) };
    }
    for k in 0..n {
        let s = &w.rows[bt.b[k] as usize].0;
        for (f, x) in bt.sj.iter_mut().zip(s) {
            f[k] = *x;
        }
    }
}

/// Place a's candidates `cs` inside the support packed into the batch from
/// pair n on; the new number of pairs.
#[inline(always)]
fn pack<X: Real, D: Offset>(
    c: &Common<X>,
    xz: &[[X; 2]],
    a: usize,
    cs: &[D],
    bt: &mut Batch<X>,
    mut n: usize,
) -> usize {
    let [xi, zi] = xz[a];
    for &d in cs {
        let b = a + d.get();
        let drx = xi - xz[b][0];
        let drz = zi - xz[b][1];
        let (rr2, within) = support(c, drx, drz);
        bt.b[n] = b as u32;
        bt.drx[n] = drx;
        bt.drz[n] = drz;
        bt.rr2[n] = rr2;
        n += usize::from(within);
    }
    n
}

/// The place being added across the batches of a range, and the largest
/// visc_dt term so far.
struct Open {
    si: Sums,
    open: bool,
    vd: f32,
}

/// Adds the batch's pairs place by place in the scalar walk's order; a
/// wall pair through the scalar walk's `pair`, a fluid pair from the
/// batch's terms in the order `pair` adds them. A place's sums are
/// written out to its particle (from particle `first` on) after its last
/// pair, and its slot of the window cleared.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
fn add_pieces<X: Real, K: Kernel, V: ByTau, D: Offset>(
    w: &Walk<X, D>,
    bt: &Batch<X>,
    pieces: &[Piece],
    own: &mut [Sums],
    window: Window,
    lo: usize,
    hi: usize,
    st: &mut Open,
) {
    let (c, order, rd) = (w.c, &w.v.order, w.rd);
    let nb = c.phys.nb as usize;
    let o = &bt.out;
    for &(a, k0, k1, done) in pieces {
        if !st.open {
            st.si = if a >= lo {
                own[window.slot(a, lo, hi)]
            } else {
                Sums::default()
            };
        }
        st.open = !done;
        let i = order[a] as usize;
        let i_wall = i <= nb;
        for k in k0..k1 {
            let b = bt.b[k] as usize;
            let sj = &mut own[window.slot(b, lo, hi)];
            let si = &mut st.si;
            if i_wall || bt.sj[WALL][k] != 0.0 {
                let e = Near {
                    b: b as u32,
                    j: order[b],
                    drx: bt.drx[k],
                    drz: bt.drz[k],
                    rr2: bt.rr2[k],
                };
                pair::<X, K, V>(c, i, &e, si, sj, &mut st.vd, rd);
                continue;
            }
            st.vd = fmax(o[O_VD][k], st.vd);
            if rd.grad {
                for q in 0..4 {
                    si.grad[q] -= o[O_GI + q][k];
                    sj.grad[q] -= o[O_GJ + q][k];
                }
            }
            si.six.ax += o[O_FI][k];
            si.six.az += o[O_FI + 1][k];
            sj.six.ax += o[O_FJ][k];
            sj.six.az += o[O_FJ + 1][k];
            si.six.aTE += o[O_FI + 3][k];
            sj.six.aTE += o[O_FJ + 3][k];
            si.six.ar += o[O_FI + 2][k];
            sj.six.ar += o[O_FJ + 2][k];
            si.six.ux += o[O_FI + 4][k];
            si.six.wx += o[O_FI + 5][k];
            sj.six.ux += o[O_FJ + 4][k];
            sj.six.wx += o[O_FJ + 5][k];
            if rd.delta.is_some() {
                si.six.ar += o[O_DI][k];
                sj.six.ar += o[O_DJ][k];
            }
        }
        if done && a >= lo {
            own[window.slot(a, lo, hi)] = Sums::default();
            let k = order[a] as usize;
            if k >= w.first {
                // SAFETY: each place, and so each particle, has one owner.
                unsafe { put_sums(w.acc, k, &st.si, rd) };
            }
        }
    }
}

/// Whether [`Sph::ac_fast_repulsive`] runs this case's `ac`: the
/// repulsive-force boundary without floating bodies, kernel correction,
/// Riemann solver or periodic boundary (with those fast mode runs the
/// faithful sweep).
pub fn supports_repulsive<X: Real>(opt: &Options, c: &Common<X>) -> bool {
    opt.bc == Boundary::Monaghan
        && !opt.floating_bodies
        && opt.correction == KernelCorrection::None
        && opt.riemann == Riemann::None
        && !opt.conservative
        && c.cells.i_periodicOBs[0] != 1
}

impl<X: Real> Sph<X> {
    /// Fast-mode `ac` for the repulsive-force walls ([`supports_repulsive`]):
    /// ac_2D's set-up and ending, and between them the scalar walk over the
    /// Verlet list instead of the faithful sweep. Fluid-fluid pairs have
    /// the dynamic boundary's terms (the repulsive-force routines' fluid
    /// body is the same), a fluid-wall pair gives the fluid particle the
    /// wall force and the wall viscosity ([`fluid_wall_ops`]); the walls
    /// receive nothing, as in the faithful routine.
    pub fn ac_fast_repulsive(&mut self) -> Result<()> {
        // ar, aTE, ux and wx summed in rdot's, TEdot's, xcor's and zcor's
        // buffers: four arrays fewer written (16 bytes a particle)
        swap_direct_rates(&mut self.c);
        ac_fast_repulsive_start(&mut self.c);
        let grad = self.opt.viscosity == ViscosityKind::LaminarSps;
        let curl = self.c.clock.ipoute == 1 && self.c.visc.i_vort == 1;
        let rd = Reads {
            grad,
            curl,
            walls: Some(self.opt.monaghan_ang_mom),
            delta: Delta::of(self.par.delta, &self.c),
            // the walls' friction is their own (wall_viscosity)
            visc_bound: 1.0,
        };
        let cur = current_list(&mut self.fast, &self.c, &self.par);
        let (v, places) = (cur.v, cur.wall_places);
        // The walls receive no term, and ac_fast_repulsive_start zeroed every sum
        // (the sums start from +0 too): only the particles from the start
        // of ac_2D's second span on are written, those in no cell list
        // keep their zeros.
        let [_, all] = ac_main_spans(&self.c);
        let acc = SphAcc::take(&mut self.c);
        let visc_dt = if curl || self.par.fast_scalar {
            crate::with_kernel!(self.opt.kernel, K => crate::with_viscosity!(
                self.opt.viscosity,
                V => sweep_verlet::<X, K, V>(&self.c, v, &self.par, rd, &acc, all.start)
            ))
        } else {
            crate::with_kernel_static!(self.opt.kernel, K => crate::with_viscosity!(
                self.opt.viscosity,
                V => sweep_repulsive::<X, K, V>(&self.c, v, &self.par, rd, &acc, all.start, places)
            ))
        };
        acc.restore(&mut self.c);
        let c = &mut self.c;
        c.clock.visc_dt = fmax(visc_dt, c.clock.visc_dt);
        swap_direct_rates(c);
        ac_direct_end(c);
        Ok(())
    }
}
