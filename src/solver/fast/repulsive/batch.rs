//! The batches of the repulsive-force walk: a block of pairs with both
//! sides' values in fixed arrays, and the loops that compute their
//! fluid-fluid and density-diffusion terms lane by lane.

use crate::solver::common::Common;
use crate::solver::kernels::{gradient, Kernel, Lanes};
use crate::solver::particle_interaction::{approach, pair_start_with, Side};
use crate::solver::real::Real;

use super::{ByTau, CS, FIELDS, P, PM, PR, RHOP, TXX, TXZ, TZZ, UP, VOL, WP};
use crate::solver::fast::scalar::{forces, pair_terms_from, Delta};

/// Pairs per batch: its arrays stay in the level-1 cache.
pub(super) const BATCH: usize = 128;

/// The fields of [`Batch::out`]: i's force (x, z), continuity, thermal
/// energy and XSPH terms (negated: x - y is x + (-y) in IEEE arithmetic),
/// the pair's visc_dt term, j's force, continuity, thermal energy and XSPH
/// terms, i's and j's four velocity gradients (each subtracted), i's and
/// j's density-diffusion terms, and the kernel gradient (for those).
pub(super) const O_FI: usize = 0;
pub(super) const O_VD: usize = 6;
pub(super) const O_FJ: usize = 7;
pub(super) const O_GI: usize = 13;
pub(super) const O_GJ: usize = 17;
pub(super) const O_DI: usize = 21;
pub(super) const O_DJ: usize = 22;
const O_FR: usize = 23;
const OUTS: usize = 25;

/// A batch of pairs, one fixed array per quantity.
#[repr(C)]
pub(super) struct Batch<X> {
    /// The pairs' j places, distance vectors and squared distances.
    pub(super) b: [u32; BATCH],
    pub(super) drx: [X; BATCH],
    pub(super) drz: [X; BATCH],
    pub(super) rr2: [f32; BATCH],
    pub(super) si: [[f32; BATCH]; FIELDS],
    pub(super) sj: [[f32; BATCH]; FIELDS],
    pub(super) out: [[f32; BATCH]; OUTS],
}

impl<X: Real> Batch<X> {
    pub(super) fn new() -> Box<Batch<X>> {
        Box::new(Batch {
            b: [0; BATCH],
            drx: [X::w(0.0); BATCH],
            drz: [X::w(0.0); BATCH],
            rr2: [0.0; BATCH],
            si: [[0.0; BATCH]; FIELDS],
            sj: [[0.0; BATCH]; FIELDS],
            out: [[0.0; BATCH]; OUTS],
        })
    }
}

#[inline(always)]
fn side_at(v: &[[f32; BATCH]; FIELDS], k: usize) -> Side {
    Side {
        up: v[UP][k],
        wp: v[WP][k],
        rhop: v[RHOP][k],
        cs: v[CS][k],
        pr: v[PR][k],
        p: v[P][k],
        pm: v[PM][k],
    }
}

#[inline(always)]
fn tau_at(v: &[[f32; BATCH]; FIELDS], k: usize) -> [f32; 3] {
    [v[TXX][k], v[TXZ][k], v[TZZ][k]]
}

/// The fluid-fluid terms of the batch's first `n` pairs (the wall pairs'
/// lanes too, which the additions ignore): the scalar walk's calls over
/// the batch's arrays.
#[inline(always)]
pub(super) fn batch_terms<X: Real, K: Kernel, V: ByTau, const GRAD: bool>(
    c: &Common<X>,
    bt: &mut Batch<X>,
    n: usize,
    avx2: bool,
) {
    // The arrays as separate borrows: the compiler then knows that no
    // store to `out` changes an input, and runs the loop on vector lanes
    // without run-time overlap checks (which it gives up on).
    let Batch {
        drx,
        drz,
        rr2,
        si,
        sj,
        out,
        ..
    } = bt;
    #[cfg(target_arch = "x86_64")]
    if avx2 {
        // SAFETY: the processor has AVX2.
        return unsafe { lanes_avx2::<X, K, V, GRAD>(c, drx, drz, rr2, si, sj, out, n) };
    }
    let _ = avx2;
    lanes::<X, K, V, GRAD>(c, drx, drz, rr2, si, sj, out, n)
}

/// [`lanes`] compiled for AVX2 (eight lanes), on its own: inlined into the
/// walk, the loop stays scalar.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
#[inline(never)]
#[allow(clippy::too_many_arguments)]
fn lanes_avx2<X: Real, K: Kernel, V: ByTau, const GRAD: bool>(
    c: &Common<X>,
    drx: &[X; BATCH],
    drz: &[X; BATCH],
    rr2: &[f32; BATCH],
    si: &[[f32; BATCH]; FIELDS],
    sj: &[[f32; BATCH]; FIELDS],
    out: &mut [[f32; BATCH]; OUTS],
    n: usize,
) {
    lanes::<X, K, V, GRAD>(c, drx, drz, rr2, si, sj, out, n)
}

/// The fluid-fluid terms of the first `n` pairs of the batch whose arrays
/// these are: the scalar walk's calls, lane by lane.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
fn lanes<X: Real, K: Kernel, V: ByTau, const GRAD: bool>(
    c: &Common<X>,
    drx: &[X; BATCH],
    drz: &[X; BATCH],
    rr2: &[f32; BATCH],
    si: &[[f32; BATCH]; FIELDS],
    sj: &[[f32; BATCH]; FIELDS],
    out: &mut [[f32; BATCH]; OUTS],
    n: usize,
) {
    let n = n.min(BATCH);
    // Three loops, each of one precision: one loop mixing the f64
    // positions of the flume and case 3 with the f32 terms is one LLVM
    // leaves scalar ("vectorization is not beneficial"). The kernel's W and
    // gradient factor (f32), then the gradient and r . (u_i - u_j) in the
    // positions' precision, then the rest from those.
    let mut wab = [0.0f32; BATCH];
    let mut fac = [0.0f32; BATCH];
    for k in 0..n {
        (wab[k], fac[k]) = K::w_fac_lanes(c, rr2[k]);
    }
    let mut fr = [[0.0f32; BATCH]; 2];
    let mut dot = [0.0f32; BATCH];
    for k in 0..n {
        (fr[0][k], fr[1][k]) = gradient(fac[k], drx[k], drz[k]);
        dot[k] = approach(&side_at(si, k), &side_at(sj, k), drx[k], drz[k]);
    }
    for k in 0..n {
        let (ti, tj) = (tau_at(si, k), tau_at(sj, k));
        let (a, b) = (side_at(si, k), side_at(sj, k));
        let kern = (wab[k], fr[0][k], fr[1][k]);
        let st = pair_start_with(c, &a, &b, drx[k], drz[k], rr2[k], kern, dot[k]);
        let (t, st) = pair_terms_from::<X, Lanes<K>, V::T>(c, &a, &b, st, |va, g| {
            V::terms_tau(c, va, g, ti, tj)
        });
        let f = forces::<V>(&t);
        let o = &mut *out;
        o[O_FI][k] = f[0];
        o[O_FI + 1][k] = f[1];
        o[O_FI + 2][k] = t.ar[0];
        o[O_FI + 3][k] = t.te[0];
        o[O_FI + 4][k] = -t.xsph[0];
        o[O_FI + 5][k] = -t.xsph[1];
        o[O_VD][k] = t.vd;
        o[O_FJ][k] = f[2];
        o[O_FJ + 1][k] = f[3];
        o[O_FJ + 2][k] = t.ar[1];
        o[O_FJ + 3][k] = t.te[1];
        o[O_FJ + 4][k] = t.xsph[2];
        o[O_FJ + 5][k] = t.xsph[3];
        if GRAD {
            // gradients_terms' velocity part, from the volumes carried
            let (dux, duz, g) = (st.dux, st.duz, st.g);
            let (fxi, fzi) = (sj[VOL][k] * g.frxi, sj[VOL][k] * g.frzi);
            let (fxj, fzj) = (si[VOL][k] * g.frxj, si[VOL][k] * g.frzj);
            o[O_GI][k] = dux * fxi;
            o[O_GI + 1][k] = dux * fzi;
            o[O_GI + 2][k] = duz * fxi;
            o[O_GI + 3][k] = duz * fzi;
            o[O_GJ][k] = dux * fxj;
            o[O_GJ + 1][k] = dux * fzj;
            o[O_GJ + 2][k] = duz * fxj;
            o[O_GJ + 3][k] = duz * fzj;
        }
        // stored for every run: a store under a run-time flag would keep
        // the loop off the vector lanes
        o[O_FR][k] = st.g.frxi;
        o[O_FR + 1][k] = st.g.frzi;
    }
}

/// The density-diffusion terms of the batch's first `n` pairs (a loop of
/// its own: joined to the pair loop it was measured slower on the dynamic
/// boundary's walk, docs/performance.md).
#[inline(always)]
pub(super) fn batch_delta<X: Real>(d: &Delta, bt: &mut Batch<X>, n: usize) {
    for k in 0..n.min(BATCH) {
        let o = &mut bt.out;
        let (ai, aj) = d.batch_terms(
            (bt.drx[k], bt.drz[k], bt.rr2[k]),
            [bt.si[RHOP][k], bt.sj[RHOP][k]],
            [bt.si[PM][k], bt.sj[PM][k]],
            (o[O_FR][k], o[O_FR + 1][k]),
        );
        o[O_DI][k] = ai;
        o[O_DJ][k] = aj;
    }
}
