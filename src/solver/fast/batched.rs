//! Fast mode's batched walk: the dynamic-boundary interaction over the
//! Verlet list for the runs without CSPH gradients (SPS) or vorticity
//! output and with the artificial or laminar viscosity, with the same
//! result bit for bit as the scalar walk of [`super::dalrymple`] (port of
//! the fluid body of celij_BC_Dalrymple_2D / self_BC_Dalrymple_2D, each
//! pair evaluated once).
//!
//! A block of places' pairs inside the support is packed with both sides'
//! values ([`Side`]) into fixed arrays ([`Batch`]), their terms are
//! computed in one loop the compiler turns into vector code, and they are
//! then added place by place in the scalar walk's order. Each lane performs
//! the scalar code's IEEE operations and no multiply-add is fused.
//!
//! Where the processor has AVX2 (chosen at run time) a worker range runs
//! in one AVX2-compiled function whose steps ([`lanes`]) pack eight
//! candidates at a time, bring j's values in and take the terms out
//! through 8 x 8 transposes and add the sums as vector lanes: the same
//! values and additions (`SPHYSICS_FAST_PORTABLE=1` runs the portable
//! steps; `tests/fast_mode.rs` compares the two, and the scalar walk with
//! `SPHYSICS_FAST_SCALAR=1`).
#![allow(non_snake_case)]

use crate::fortran::intrinsics::fmax;
use crate::solver::calc_viscosity::Viscosity;
use crate::solver::common::Common;
use crate::solver::kernels::{gradient, Kernel};
use crate::solver::particle_interaction::{approach, pair_start_with, Side, SphAcc};
use crate::solver::real::Real;
use crate::solver::sweep::{support, Par};

use super::scalar::{by_ranges, forces, pair_terms_from, put_six, visc_times, Delta, Six};
use super::verlet::{Later, Offset, Offsets, Verlet};

#[cfg(target_arch = "x86_64")]
pub(super) mod lanes;

/// The positions and [`Side`]s of the particles of a [`Verlet`] list in
/// its place order, so the walk reads them in order.
#[derive(Default)]
pub struct Places<X> {
    /// (x, z) side by side: the AVX2 packing loads a place's two in one.
    xz: Vec<[X; 2]>,
    sides: Vec<Row>,
}

/// Fills `p` for the list `v`: on the workers, a run of places each,
/// written where they belong (no copy joins the runs).
fn by_place<X: Real>(c: &Common<X>, v: &Verlet<X>, par: &Par, p: &mut Places<X>) {
    let n = v.order.len();
    p.xz.resize(n, [X::w(0.0); 2]);
    p.sides.resize(n, Row::default());
    let gather = |lo: usize, xz: &mut [[X; 2]], sides: &mut [Row]| {
        let ks = &v.order[lo..lo + xz.len()];
        let (xp, zp) = (&*c.part.xp, &*c.part.zp);
        for (k, p) in ks.iter().zip(xz) {
            *p = [xp[*k as usize], zp[*k as usize]];
        }
        for (k, s) in ks.iter().zip(sides) {
            *s = Row::of(c, *k as usize);
        }
    };
    super::by_place_runs(par, &mut p.xz, &mut p.sides, gather);
}

/// The viscosities whose pair terms read the state through the sides'
/// values only (not the SPS stresses by index), in the force form
/// `[f32; 4]`: those [`sweep_batched`] runs.
pub(super) trait ByValue: Viscosity<T = [f32; 4]> {}
impl ByValue for crate::solver::calc_viscosity::Artificial {}
impl ByValue for crate::solver::calc_viscosity::Laminar {}

/// Pairs per batch of [`sweep_batched`]: its arrays stay in the level-1
/// cache. A multiple of eight (the AVX2 lanes).
const BATCH: usize = 128;

/// A particle's [`Side`] as one row of eight lanes, field by field in
/// [`Side`]'s order, the eighth 1 for a fluid particle and 0 for a
/// boundary one ([`FLUID`]), aligned so that a row is one vector load.
#[derive(Clone, Copy, Default)]
#[repr(C, align(32))]
struct Row([f32; 8]);

impl Row {
    #[inline(always)]
    fn of<X: Real>(c: &Common<X>, k: usize) -> Row {
        let s = Side::of(c, k);
        let fluid = if k > c.phys.nb.max(0) as usize {
            1.0
        } else {
            0.0
        };
        Row([s.up, s.wp, s.rhop, s.cs, s.pr, s.p, s.pm, fluid])
    }
}

/// A batch of pairs, one fixed array per quantity in one block (so the
/// compiler sees that no two overlap, and the loop over them runs on
/// vector lanes): the inputs, then the terms.
#[repr(C)]
struct Batch<X> {
    /// The pairs' j places, distance vectors and squared distances: eight
    /// lanes more than a batch, the AVX2 packing storing eight at a time.
    b: [u32; BATCH + 8],
    drx: [X; BATCH + 8],
    drz: [X; BATCH + 8],
    rr2: [f32; BATCH + 8],
    /// The two sides' values, field by field (see [`Side`]); i's with
    /// eight lanes more, the AVX2 walk filling eight at a time.
    si: [[f32; BATCH + 8]; FIELDS],
    sj: [[f32; BATCH]; FIELDS],
    /// Each pair's terms as they are added ([`OUT_I`], [`OUT_J`]).
    out: [[f32; BATCH]; 13],
    /// Each pair's W, the kernel gradient's factor, ∇_i W (x, z) and r . u
    /// ([`batch_terms`]' first two loops).
    wab: [f32; BATCH],
    fac: [f32; BATCH],
    fr: [[f32; BATCH]; 2],
    dot: [f32; BATCH],
    /// The distance vector rounded to REAL(4), for [`batch_delta`] (whose
    /// loop then has no f64 lanes).
    dr4: [[f32; BATCH]; 2],
    /// `out` pair by pair (the AVX2 walk): i's seven, j's six.
    ri: [Row; BATCH],
    rj: [Row; BATCH],
}

/// The fields of a [`Row`] and of [`Batch::si`] and [`Batch::sj`].
const FIELDS: usize = 8;
/// The field that is 1 for a fluid particle, 0 for a boundary one.
const FLUID: usize = 7;

/// The fields of [`Batch::out`] from 0: i's additions to its [`Six`]
/// (ax, az, ar, aTE, ux, wx, in [`Six`]'s memory order; ux and wx as the
/// negated XSPH terms, x - y being x + (-y) in IEEE arithmetic) and the
/// pair's visc_dt term, then from `OUT_I` j's additions to its [`Six`].
const OUT_I: usize = 7;
/// The number of j's fields in [`Batch::out`] after [`OUT_I`].
const OUT_J: usize = 6;

/// A piece of a place's pairs in a batch: (place, first pair, end of its
/// pairs, whether the place's last pair is in it).
type Piece = (usize, usize, usize, bool);

/// The terms of a batch as rows and the pairs' j places, apart from the
/// batch's type (for [`lanes::add_pieces`], which is not generic).
#[cfg(target_arch = "x86_64")]
#[derive(Clone, Copy)]
struct Rows<'a> {
    ri: &'a [Row; BATCH],
    rj: &'a [Row; BATCH],
    b: &'a [u32; BATCH + 8],
}

impl<X: Real> Batch<X> {
    fn new() -> Box<Batch<X>> {
        Box::new(Batch {
            b: [0; BATCH + 8],
            drx: [X::w(0.0); BATCH + 8],
            drz: [X::w(0.0); BATCH + 8],
            rr2: [0.0; BATCH + 8],
            si: [[0.0; BATCH + 8]; FIELDS],
            sj: [[0.0; BATCH]; FIELDS],
            out: [[0.0; BATCH]; 13],
            wab: [0.0; BATCH],
            fac: [0.0; BATCH],
            fr: [[0.0; BATCH]; 2],
            dot: [0.0; BATCH],
            dr4: [[0.0; BATCH]; 2],
            ri: [Row::default(); BATCH],
            rj: [Row::default(); BATCH],
        })
    }
}

#[inline(always)]
fn side_at<const L: usize>(v: &[[f32; L]; FIELDS], k: usize) -> Side {
    Side {
        up: v[0][k],
        wp: v[1][k],
        rhop: v[2][k],
        cs: v[3][k],
        pr: v[4][k],
        p: v[5][k],
        pm: v[6][k],
    }
}

/// Row `s` on the lanes `r` of the fields `v`.
#[inline(always)]
fn fill_side(v: &mut [[f32; BATCH + 8]; FIELDS], r: std::ops::Range<usize>, s: &Row) {
    for (f, x) in v.iter_mut().zip(s.0) {
        f[r.clone()].fill(x);
    }
}

/// The `Terms` of [`super::scalar`] of the batch's first `n` pairs: the same
/// operations as the scalar walk's pair, over the batch's arrays, in loops
/// without branches or indexed reads that the compiler turns into vector
/// code. Three loops, so that each runs in one precision where it can: the
/// kernel (REAL(4)), then the products with the distance vector (in the
/// positions' precision: with double-precision positions one loop mixing
/// the two was left scalar by the compiler's cost model), then the terms.
/// Each pair's kernel gradient stays in `fr` (for [`batch_delta`]).
#[inline(always)]
fn batch_terms<X: Real, K: Kernel, V: ByValue, const BOUND: bool>(
    c: &Common<X>,
    bt: &mut Batch<X>,
    n: usize,
    visc_bound: f32,
) {
    let n = n.min(BATCH);
    for k in 0..n {
        let (w, fac) = K::w_fac_lanes(c, bt.rr2[k]);
        bt.wab[k] = w;
        bt.fac[k] = fac;
    }
    for k in 0..n {
        let (drx, drz) = (bt.drx[k], bt.drz[k]);
        let (frx, frz) = gradient(bt.fac[k], drx, drz);
        bt.fr[0][k] = frx;
        bt.fr[1][k] = frz;
        bt.dr4[0][k] = drx.r4();
        bt.dr4[1][k] = drz.r4();
        bt.dot[k] = approach(&side_at(&bt.si, k), &side_at(&bt.sj, k), drx, drz);
    }
    for k in 0..n {
        let (a, b) = (side_at(&bt.si, k), side_at(&bt.sj, k));
        let (drx, drz, rr2) = (bt.drx[k], bt.drz[k], bt.rr2[k]);
        let kern = (bt.wab[k], bt.fr[0][k], bt.fr[1][k]);
        let st = pair_start_with(c, &a, &b, drx, drz, rr2, kern, bt.dot[k]);
        // The factor of the viscosity between water and boundary, chosen
        // without a branch (1 between two water particles); `BOUND`: it is
        // not 1 (a copy of the loop without the products otherwise).
        let both = bt.si[FLUID][k] > 0.0 && bt.sj[FLUID][k] > 0.0;
        let s = if both { 1.0 } else { visc_bound };
        let (t, _) = pair_terms_from::<X, K, V::T>(c, &a, &b, st, |va, g| {
            let v = V::terms(c, va, 0, 0, g);
            if BOUND {
                visc_times::<V>(v, s)
            } else {
                v
            }
        });
        let f = forces::<V>(&t);
        let o = &mut bt.out;
        o[0][k] = f[0];
        o[1][k] = f[1];
        o[2][k] = t.ar[0];
        o[3][k] = t.te[0];
        o[4][k] = -t.xsph[0];
        o[5][k] = -t.xsph[1];
        o[6][k] = t.vd;
        o[OUT_I][k] = f[2];
        o[OUT_I + 1][k] = f[3];
        o[OUT_I + 2][k] = t.ar[1];
        o[OUT_I + 3][k] = t.te[1];
        o[OUT_I + 4][k] = t.xsph[2];
        o[OUT_I + 5][k] = t.xsph[3];
    }
}

/// Density diffusion of the batch's fluid-fluid pairs joined to their
/// continuity terms (as the scalar walk joins them): one loop without
/// branches computes every pair's term and keeps it where both sides'
/// [`FLUID`] fields are 1.
#[inline(always)]
fn batch_delta<X: Real>(d: &Delta, bt: &mut Batch<X>, n: usize) {
    const RHOP: usize = 2;
    const PM: usize = 6;
    for k in 0..n.min(BATCH) {
        // The f32 distance vector: Delta::terms_of rounds it so first.
        let (ai, aj) = d.batch_terms(
            (bt.dr4[0][k], bt.dr4[1][k], bt.rr2[k]),
            [bt.si[RHOP][k], bt.sj[RHOP][k]],
            [bt.si[PM][k], bt.sj[PM][k]],
            (bt.fr[0][k], bt.fr[1][k]),
        );
        let both = bt.si[FLUID][k] > 0.0 && bt.sj[FLUID][k] > 0.0;
        let (oi, oj) = (bt.out[2][k], bt.out[OUT_I + 2][k]);
        bt.out[2][k] = if both { oi + ai } else { oi };
        bt.out[OUT_I + 2][k] = if both { oj + aj } else { oj };
    }
}

/// [`batch_terms`] compiled for AVX2 (eight lanes): every lane does the
/// scalar code's IEEE operations (no fused multiply-add), so the terms are
/// bit for bit those of the plain build.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn batch_terms_avx2<X: Real, K: Kernel, V: ByValue>(
    c: &Common<X>,
    bt: &mut Batch<X>,
    n: usize,
    visc_bound: f32,
) {
    if visc_bound == 1.0 {
        batch_terms::<X, K, V, false>(c, bt, n, visc_bound)
    } else {
        batch_terms::<X, K, V, true>(c, bt, n, visc_bound)
    }
}

/// The fast dynamic-boundary sweep for the runs without CSPH gradients or
/// vorticity and with a [`ByValue`] viscosity, with the same result bit
/// for bit as the scalar walk (`scalar::sweep_verlet`): the same pairs
/// and terms, added in the same order. The places are taken in blocks: the
/// block's pairs inside the support are packed into a [`Batch`] with both
/// sides' values, their terms computed in one vectorised loop, then added
/// place by place in the scalar walk's order. A worker keeps the six sums
/// of the places it owns in one array ([`Six`]) and writes them into `acc`
/// at the end. The largest visc_dt term. With `delta` the fluid-fluid
/// pairs' continuity terms carry the density diffusion, as the scalar
/// walk's do; the viscous terms of the pairs of water with boundary
/// particles are multiplied by `visc_bound` (1: the original's).
pub(super) fn sweep_batched<X: Real, K: Kernel, V: ByValue>(
    c: &Common<X>,
    v: &Verlet<X>,
    par: &Par,
    acc: &SphAcc,
    places: &mut Places<X>,
    (delta, visc_bound): (Option<Delta>, f32),
) -> f32 {
    let terms = (delta, visc_bound);
    match &v.nb {
        Offsets::Narrow(nb) => {
            batched_walk::<X, K, V, _>(c, v, v.later(nb), par, acc, places, terms)
        }
        Offsets::Wide(nb) => batched_walk::<X, K, V, _>(c, v, v.later(nb), par, acc, places, terms),
    }
}

/// [`sweep_batched`] over the list's offsets of one kind.
fn batched_walk<X: Real, K: Kernel, V: ByValue, D: Offset>(
    c: &Common<X>,
    v: &Verlet<X>,
    l: Later<D>,
    par: &Par,
    acc: &SphAcc,
    places: &mut Places<X>,
    (delta, visc_bound): (Option<Delta>, f32),
) -> f32 {
    #[cfg(target_arch = "x86_64")]
    let avx2 = !par.fast_portable && std::arch::is_x86_feature_detected!("avx2");
    // The positions and sides by place, so the walk reads them in order
    // (gathered on the workers, a run of places each).
    by_place(c, v, par, places);
    let Places { xz, sides } = std::mem::take(places);
    let w = Walk {
        c,
        v,
        l,
        xz: &xz,
        rows: &sides,
        acc,
        delta,
        visc_bound,
    };
    let run = |r: usize| {
        #[cfg(target_arch = "x86_64")]
        if avx2 {
            // SAFETY (both): the processor has AVX2.
            return match delta {
                None => unsafe { batched_range_avx2::<X, K, V, D, false>(&w, r) },
                Some(_) => unsafe { batched_range_avx2::<X, K, V, D, true>(&w, r) },
            };
        }
        match delta {
            None => batched_range::<X, K, V, D, false, false>(&w, r),
            Some(_) => batched_range::<X, K, V, D, false, true>(&w, r),
        }
    };
    let vd = by_ranges(v, par, run);
    *places = Places { xz, sides };
    vd
}

/// What every worker range of [`batched_walk`] reads.
struct Walk<'a, X: Real, D> {
    c: &'a Common<X>,
    v: &'a Verlet<X>,
    l: Later<'a, D>,
    xz: &'a [[X; 2]],
    rows: &'a [Row],
    acc: &'a SphAcc,
    /// The density diffusion, where it is on.
    delta: Option<Delta>,
    /// The factor of the viscosity between water and boundary.
    visc_bound: f32,
}

/// [`batched_range`] compiled for AVX2, with its AVX2 steps.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn batched_range_avx2<X: Real, K: Kernel, V: ByValue, D: Offset, const DELTA: bool>(
    w: &Walk<X, D>,
    r: usize,
) -> f32 {
    batched_range::<X, K, V, D, true, DELTA>(w, r)
}

/// The place being added across the batches of a range, and the largest
/// visc_dt term so far.
#[derive(Clone, Copy)]
struct Open {
    si: Six,
    open: bool,
    vd: f32,
}

/// Worker range r of [`batched_walk`]: its pairs in batches, the sums of
/// the places it owns written into `acc`; its largest visc_dt term. With
/// `AVX2` (only where the processor has it) j's values come into the batch
/// and the terms go out of it eight pairs at a time through 8 x 8
/// transposes instead of value by value; the values and the additions are
/// the same. `DELTA`: `w.delta` is set.
#[inline(always)]
fn batched_range<X: Real, K: Kernel, V: ByValue, D: Offset, const AVX2: bool, const DELTA: bool>(
    w: &Walk<X, D>,
    r: usize,
) -> f32 {
    let (c, v, l, xz, rows) = (w.c, w.v, w.l, w.xz, w.rows);
    let (walk, lo, hi) = v.ranges[r];
    // The sums of the places being added, in a window of places (see
    // [`Window`]), and one more slot where the pairs with a later range's
    // places put j's terms (dropped).
    let window = Window::new(v.far(), hi - lo);
    let mut own = vec![Six::default(); window.len() + 1];
    let out = Out {
        acc: w.acc,
        order: &v.order,
        window,
    };
    let mut bt = Batch::<X>::new();
    // The pieces of places in the batch. A place whose candidates do not
    // fit goes on in the next batch.
    let mut pieces: Vec<Piece> = Vec::new();
    let mut st = Open {
        si: Six::default(),
        open: false,
        vd: f32::NEG_INFINITY,
    };
    let mut a = walk;
    let mut from = 0usize; // the next candidate of place a
    while a < hi {
        pieces.clear();
        let mut n = 0usize;
        while a < hi && n < BATCH {
            let cand = l.walked(a, lo, hi);
            let take = (cand.len() - from).min(BATCH - n);
            let n0 = n;
            let cs = &cand[from..from + take];
            #[cfg(target_arch = "x86_64")]
            let packed = if AVX2 {
                // SAFETY: AVX2 is set only where the processor has it.
                if let Some((xz, b)) = as_real::<X, f32>(xz, &mut bt) {
                    unsafe { lanes::pack(b, xz, a, cs, c.kern.fourh2, n) }
                } else if let Some((xz, b)) = as_real::<X, f64>(xz, &mut bt) {
                    unsafe { lanes::pack64(b, xz, a, cs, c.kern.fourh2, n) }
                } else {
                    None
                }
            } else {
                None
            };
            #[cfg(not(target_arch = "x86_64"))]
            let packed = None;
            if let Some(m) = packed {
                n = m;
            } else {
                n = pack(c, xz, a, cs, &mut bt, n);
            }
            // i's values are the same on every lane of the piece: filled
            // field by field (vector stores; with AVX2 eight lanes at a
            // time, the lanes after the piece filled again by the next).
            #[cfg(target_arch = "x86_64")]
            if AVX2 {
                // SAFETY: AVX2 is set only where the processor has it.
                unsafe { lanes::fill_side(&mut bt.si, n0..n, &rows[a]) };
            } else {
                fill_side(&mut bt.si, n0..n, &rows[a]);
            }
            #[cfg(not(target_arch = "x86_64"))]
            fill_side(&mut bt.si, n0..n, &rows[a]);
            from += take;
            let done = from == cand.len();
            pieces.push((a, n0, n, done));
            if done {
                a += 1;
                from = 0;
            }
        }
        #[cfg(target_arch = "x86_64")]
        if AVX2 {
            // SAFETY (all three): AVX2 is set only where the processor has
            // it.
            unsafe {
                lanes::rows_in(&mut bt, rows, n);
                batch_terms_avx2::<X, K, V>(c, &mut bt, n, w.visc_bound);
                if let (true, Some(d)) = (DELTA, &w.delta) {
                    batch_delta(d, &mut bt, n);
                }
                lanes::rows_out(&mut bt, n);
                let rows = Rows {
                    ri: &bt.ri,
                    rj: &bt.rj,
                    b: &bt.b,
                };
                // Called through an opaque pointer: the compiler inlined it
                // (ignoring its inline(never)) and then kept the place's
                // sums on the stack.
                let add: AddPieces = lanes::add_pieces;
                std::hint::black_box(add)(rows, &pieces, &mut own, &out, lo, hi, &mut st);
            }
            continue;
        }
        for k in 0..n {
            let s = &rows[bt.b[k] as usize].0;
            for (f, x) in bt.sj.iter_mut().zip(s) {
                f[k] = *x;
            }
        }
        if w.visc_bound == 1.0 {
            batch_terms::<X, K, V, false>(c, &mut bt, n, w.visc_bound);
        } else {
            batch_terms::<X, K, V, true>(c, &mut bt, n, w.visc_bound);
        }
        if let (true, Some(d)) = (DELTA, &w.delta) {
            batch_delta(d, &mut bt, n);
        }
        add_pieces(&bt, &pieces, &mut own, &out, lo, hi, &mut st);
    }
    st.vd
}

/// The AVX2 [`lanes::add_pieces`], as the opaque pointer
/// [`batched_range`] calls it through.
#[cfg(target_arch = "x86_64")]
type AddPieces = unsafe fn(Rows, &[Piece], &mut [Six], &Out, usize, usize, &mut Open);

/// Where [`batched_range`] keeps the sums of its places while they are
/// added: a ring of slots, place a's at `(a - lo) & mask`. A place receives
/// terms only from itself and from earlier places at most the list's
/// largest offset before it (the list holds later neighbours only), so
/// once the walk is done with a place its sums are final: they are written
/// out to the particle arrays then and the slot cleared for the place a
/// ring's length later. The ring needs only more slots than the largest
/// offset (a row of cells of the list's grid, a few thousand places),
/// instead of one per place of the range (24 bytes a particle, at the
/// run's peak memory).
#[derive(Clone, Copy)]
pub(super) struct Window {
    mask: usize,
}

impl Window {
    /// A ring for offsets up to `far` over `m` places.
    pub(super) fn new(far: usize, m: usize) -> Window {
        let n = (far + 1)
            .next_power_of_two()
            .min(m.max(1).next_power_of_two());
        Window { mask: n - 1 }
    }

    /// The number of slots.
    pub(super) fn len(&self) -> usize {
        self.mask + 1
    }

    /// The slot of place `b` of a range from `lo` to `hi`: the ring's
    /// extra slot (dropped terms) for a place after the range.
    #[inline(always)]
    pub(super) fn slot(&self, b: usize, lo: usize, hi: usize) -> usize {
        if b < hi {
            (b - lo) & self.mask
        } else {
            self.mask + 1
        }
    }
}

/// Where a range's finished sums go: the particle arrays, by the list's
/// order, through the range's [`Window`].
pub(super) struct Out<'a> {
    acc: &'a SphAcc,
    order: &'a [u32],
    pub(super) window: Window,
}

impl Out<'_> {
    /// Place a's sums `s`, final: written to its particle.
    ///
    /// # Safety
    /// Place a belongs to the calling worker's range.
    #[inline(always)]
    pub(super) unsafe fn put(&self, a: usize, s: &Six) {
        put_six(self.acc, self.order[a] as usize, s);
    }
}

/// Place a's candidates `cs` inside the support packed into the batch from
/// pair n on (their places, distance vectors from j to i and squared
/// distances); the new number of pairs.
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

/// The positions and the batch as `T`'s, where X is T (for
/// [`lanes::pack`] and [`lanes::pack64`]).
#[cfg(target_arch = "x86_64")]
#[inline(always)]
fn as_real<'a, X: Real, T: 'static>(
    xz: &'a [[X; 2]],
    bt: &'a mut Batch<X>,
) -> Option<(&'a [[T; 2]], &'a mut Batch<T>)> {
    if std::any::TypeId::of::<X>() != std::any::TypeId::of::<T>() {
        return None;
    }
    // SAFETY: X is T, so these are the same types.
    unsafe {
        Some((
            std::slice::from_raw_parts(xz.as_ptr().cast::<[T; 2]>(), xz.len()),
            &mut *(bt as *mut Batch<X>).cast::<Batch<T>>(),
        ))
    }
}

/// Adds the batch's pairs place by place in order: a place starts from its
/// sums so far (j's terms of the earlier places' pairs, in its slot of
/// `own`; nothing for a place of an earlier range) unless it goes on from
/// the previous batch (`st`), and its sums are written out after its last
/// pair ([`Window`]). The last slot of `own` takes the j terms of the
/// places after the range.
#[inline(always)]
fn add_pieces<X>(
    bt: &Batch<X>,
    pieces: &[Piece],
    own: &mut [Six],
    out: &Out,
    lo: usize,
    hi: usize,
    st: &mut Open,
) {
    let o = &bt.out;
    let w = out.window;
    for &(a, k0, k1, done) in pieces {
        if !st.open {
            st.si = if a >= lo {
                own[w.slot(a, lo, hi)]
            } else {
                Six::default()
            };
        }
        st.open = !done;
        for k in k0..k1 {
            let si = &mut st.si;
            si.ax += o[0][k];
            si.az += o[1][k];
            si.ar += o[2][k];
            si.aTE += o[3][k];
            si.ux += o[4][k];
            si.wx += o[5][k];
            st.vd = fmax(o[6][k], st.vd);
            let b = bt.b[k] as usize;
            let sj = &mut own[w.slot(b, lo, hi)];
            sj.ax += o[OUT_I][k];
            sj.az += o[OUT_I + 1][k];
            sj.ar += o[OUT_I + 2][k];
            sj.aTE += o[OUT_I + 3][k];
            sj.ux += o[OUT_I + 4][k];
            sj.wx += o[OUT_I + 5][k];
        }
        if done && a >= lo {
            own[w.slot(a, lo, hi)] = Six::default();
            // SAFETY: a is one of this range's places (lo..hi).
            unsafe { out.put(a, &st.si) };
        }
    }
}
