//! The cell-pair sweep every pair routine shares (ac_2D, ac_Conservative_2D,
//! ac_KGC_2D's pre-sweep, ac_Shepard_2D, ac_MLS_2D), arranged so that it can
//! run on threads and still give the original's bits.
//!
//! The sweep visits the cell pairs in the original's order (`visit`: for
//! kind_p1 = 1, 2 the cells row by row with their East, North, North-West
//! and North-East neighbours (`celij`), then every cell with itself
//! (`self`), then the periodic columns), and within a cell pair the pairs
//! inside the kernel support in the original's order (`pairs_of`), each
//! with the distance vector the original computes (periodic correction
//! included).
//!
//! A pair routine ([`PairTerms`]) is split in two: the pair's terms as a
//! pure function of the state ([`PairTerms::compute`]), and their addition
//! to each particle (`apply_i`, `apply_j`). Each particle's sums (ax, az,
//! ar, ...) must receive their terms in the original's pair order, since
//! floating-point addition is not associative. [`terms`] gives each
//! particle to one thread, by the cell column it sits in (`col_owners`);
//! every thread walks the whole sweep in order, skips the cell pairs with
//! no particle of its own, and for the others computes each pair's terms
//! and adds them to its own particles only. A pair whose two particles
//! belong to different threads (only at the column cuts) is computed by
//! both; each adds its side. So every sum sees exactly the original
//! sequence of terms, at any thread count. Values that are not per
//! particle (the visc_dt maximum, the floating-body sums) are collected by
//! the thread owning i with the pair's place in the sweep ([`PairKey`]) and
//! combined afterwards in that order ([`PairTerms::finish`]).
//!
//! Fast mode's own interactions ([`super::fast`]) walk a neighbour list of
//! their own, not this sweep; [`pair_list`] (the sweep's pairs enumerated
//! in order, segments of rows and cells filled on threads) serves only its
//! dynamic-boundary gather through a periodic boundary, where the distance
//! must be corrected as this sweep corrects it. Every other pair routine
//! takes this sweep in both modes.

use super::calculations::periodicityCorrection;
use super::common::{Common, PArr};
use super::real::Real;
use rayon::prelude::*;
use std::sync::Arc;

pub mod par;

use pairs::*;
pub use par::Par;
mod pairs;

/// The cell lists, `ibox[kind-1][cell]` (see [`Common::ibox`]).
pub type Ibox = [Vec<Vec<u32>>; 2];

/// One interacting pair: particles i and j (1-based), the distance vector
/// from j to i (through the periodic boundary where the original corrects
/// it), r^2 in REAL(4), and whether a `celij` routine (neighbour cell) or a
/// `self` routine (same cell) met it: a few routines of the original differ
/// between the two.
#[derive(Clone, Copy, Debug)]
pub struct Pair<X: Real> {
    pub i: u32,
    pub j: u32,
    pub drx: X,
    pub drz: X,
    pub rr2: f32,
    pub celij: bool,
}

/// Which kinds a sweep pairs. Particles of kind 1 (boundary) meet only
/// kind 2 (fluid), except in the floating-body routines, where kind 1 also
/// meets kind 1; kind 2 meets both.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub struct Kinds {
    pub boundary_boundary: bool,
}

impl Kinds {
    /// The first kind_p2 a celij/self routine visits for kind_p1.
    #[inline(always)]
    fn kind_p2_start(self, kind_p1: i32) -> i32 {
        if self.boundary_boundary && kind_p1 == 1 {
            1
        } else {
            kind_p1 % 2 + 1
        }
    }
}

/// Spare buffers, any element type (see [`Par::buffer`]).
type Spare = Arc<std::sync::Mutex<Vec<Box<dyn std::any::Any + Send>>>>;

/// The support test of the pair sweeps (fast mode applies it too): r^2 in
/// REAL(4) for the distance vector (drx, drz), and whether it is below
/// (2h)^2 and not that of a particle with itself.
#[inline(always)]
pub fn support<X: Real>(c: &Common<X>, drx: X, drz: X) -> (f32, bool) {
    let rr2 = (drx * drx + drz * drz).r4();
    (rr2, rr2 < c.kern.fourh2 && rr2 > 1.0e-18)
}

/// Every pair of a sweep, in the original's order (see the module doc), as
/// the segments the threads filled (kept apart: joining them would copy
/// every pair once more on the calling thread).
pub struct PairList<X: Real> {
    segs: Vec<Vec<Pair<X>>>,
    len: usize,
    /// Where the buffers go when the list is dropped.
    spare: Spare,
}

impl<X: Real> Drop for PairList<X> {
    fn drop(&mut self) {
        let mut spare = self.spare.lock().unwrap_or_else(|e| e.into_inner());
        // A few lists are alive at once at most; keep no more than that.
        for seg in self.segs.drain(..) {
            if spare.len() < 64 {
                spare.push(Box::new(seg));
            }
        }
    }
}

impl<X: Real> PairList<X> {
    /// The number of pairs.
    pub fn len(&self) -> usize {
        self.len
    }

    /// Whether there is no pair.
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// The pairs in order.
    pub fn iter(&self) -> impl Iterator<Item = &Pair<X>> + Clone {
        self.segs.iter().flatten()
    }

    /// The pairs as one slice (a copy only when the list has several
    /// segments, i.e. was filled on threads).
    pub fn flat(&self) -> std::borrow::Cow<'_, [Pair<X>]> {
        match self.segs.len() {
            0 => std::borrow::Cow::Borrowed(&[]),
            1 => std::borrow::Cow::Borrowed(&self.segs[0]),
            _ => std::borrow::Cow::Owned(self.segs.concat()),
        }
    }
}

/// Every pair of the sweep, in the original's order (see the module doc).
pub fn pair_list<X: Real>(c: &Common<X>, kinds: Kinds, par: &Par) -> PairList<X> {
    let segs: Vec<Vec<Pair<X>>> = if par.threads <= 1 {
        let mut out = par.buffer();
        for seg in segments(c, 1) {
            enumerate(c, kinds, seg, &mut out);
        }
        vec![out]
    } else {
        let segs = segments(c, 4 * par.threads as i32);
        let bufs: Vec<std::sync::Mutex<Vec<Pair<X>>>> = (0..segs.len())
            .map(|_| std::sync::Mutex::new(par.buffer()))
            .collect();
        par.map(segs.len(), |k| {
            let mut out = std::mem::take(&mut *bufs[k].lock().unwrap_or_else(|e| e.into_inner()));
            enumerate(c, kinds, segs[k], &mut out);
            out
        })
    };
    PairList {
        len: segs.iter().map(Vec::len).sum(),
        segs,
        spare: par.spare.clone(),
    }
}

/// Which thread adds the terms of the particles of each cell column
/// (`[lx]`, 1..=ncx): the columns are cut into `n` runs of about equal work,
/// estimated from the particle counts (a cell's pairs are about its
/// particles times those of its 3x3 block, of the kinds it meets).
/// Neighbours are at most one column apart, so only the pairs at the few
/// cuts straddle two threads (and are computed by both); an index split
/// would make every wall-fluid pair straddle, as the wall particles come
/// first. The owners decide only who computes what, never the order of
/// any sum.
fn col_owners<X: Real>(c: &Common<X>, kinds: Kinds, n: usize) -> Vec<u16> {
    let ncx = c.cells.ncx.max(0) as usize;
    let ncz = c.cells.ncz.max(0) as usize;
    let mut co = vec![0u16; ncx + 1];
    let count = |kind: usize, lx: usize, lz: usize| -> u64 {
        c.cells.ibox[kind]
            .get(lx + (lz - 1) * ncx)
            .map_or(0, |v| v.len() as u64)
    };
    let mut w = vec![0u64; ncx + 1];
    for lz in 1..=ncz {
        for lx in 1..=ncx {
            let (nb, nf) = (count(0, lx, lz), count(1, lx, lz));
            if nb + nf == 0 {
                continue;
            }
            let (mut b9, mut f9) = (0, 0);
            for z in lz.saturating_sub(1).max(1)..=(lz + 1).min(ncz) {
                for x in lx.saturating_sub(1).max(1)..=(lx + 1).min(ncx) {
                    b9 += count(0, x, z);
                    f9 += count(1, x, z);
                }
            }
            let bb = if kinds.boundary_boundary { b9 } else { 0 };
            w[lx] += nf * (f9 + b9) + nb * (f9 + bb);
        }
    }
    let total: u64 = w.iter().sum();
    let mut acc = 0u64;
    for lx in 1..=ncx {
        let t = ((acc * n as u64) / total.max(1)).min(n as u64 - 1);
        co[lx] = t as u16;
        acc += w[lx];
    }
    co
}

/// A per-particle array taken out of [`Common`] for the term phase, so the
/// threads can add to their own particles while the rest of the state is
/// shared read-only.
pub struct Col<T> {
    arr: PArr<T>,
    ptr: *mut T,
    len: usize,
}

// SAFETY: a Col is written only through `at`, whose contract gives each
// index to one thread at a time (the particle's owner).
unsafe impl<T: Send> Send for Col<T> {}
unsafe impl<T: Send> Sync for Col<T> {}

impl<T: Copy + bytemuck::Zeroable> Col<T> {
    /// Take `a` out of its place (leaving an empty array there).
    pub fn take(a: &mut PArr<T>) -> Col<T> {
        let mut arr = std::mem::take(a);
        let len = arr.len();
        let ptr = arr.as_mut_ptr();
        Col { arr, ptr, len }
    }

    /// The array, to put back.
    pub fn into_inner(self) -> PArr<T> {
        self.arr
    }

    /// Element i for writing.
    ///
    /// # Safety
    /// No other thread may access element i while the reference lives: the
    /// term phase calls this only for the particles of the calling thread's
    /// range.
    #[inline(always)]
    #[allow(clippy::mut_from_ref)]
    pub unsafe fn at(&self, i: usize) -> &mut T {
        assert!(i < self.len, "particle index {} out of 0..{}", i, self.len);
        &mut *self.ptr.add(i)
    }
}

/// A pair routine in the two-phase form: its terms as a pure function of
/// the state, and how they are added to each particle.
pub trait PairTerms<X: Real>: Sync {
    /// What one pair contributes (plain data: fast mode keeps the terms
    /// of a whole sweep and reads them from any thread).
    type T: Send + Sync + 'static;
    /// The arrays the routine adds to, taken out of [`Common`] during the
    /// term phase.
    type Acc: Sync;
    /// What one thread collects that is not per particle.
    type G: Send;

    fn take(&self, c: &mut Common<X>) -> Self::Acc;
    fn restore(&self, c: &mut Common<X>, acc: Self::Acc);
    fn new_global(&self) -> Self::G;

    /// The terms of pair `p`; reads the state, writes nothing.
    fn compute(&self, c: &Common<X>, p: &Pair<X>) -> Self::T;

    /// Add the terms to particle i (index p.i only).
    ///
    /// # Safety
    /// The caller owns index p.i of every array in `acc`.
    unsafe fn apply_i(&self, acc: &Self::Acc, p: &Pair<X>, t: &Self::T);

    /// Add the terms to particle j (index p.j only).
    ///
    /// # Safety
    /// The caller owns index p.j of every array in `acc`.
    unsafe fn apply_j(&self, acc: &Self::Acc, p: &Pair<X>, t: &Self::T);

    /// Collect what is not per particle; `k` orders the pairs as the
    /// original visits them ([`PairKey`]). Called once per pair, in that
    /// order within a thread.
    fn global(&self, g: &mut Self::G, k: PairKey, p: &Pair<X>, t: &Self::T);

    /// Combine the threads' collections (in thread order; each holds its
    /// pairs in list order) into the state.
    fn finish(&self, c: &mut Common<X>, gs: Vec<Self::G>);
}

/// Where a pair stands in the sweep, for putting together in the
/// original order what the threads collect that is not per particle: the
/// cell pair's place in the sweep (high 64 bits), then the pair's place in
/// its cell pair (see `pairs_of`). Only the order of the keys means
/// anything.
pub type PairKey = u128;

/// A pair routine over the sweep (see the module doc): the same bits at
/// any thread count, in both modes (see [`super::fast`] on why fast mode
/// runs the pair routines other than its own kernel on this sweep).
pub fn terms<X: Real, P: PairTerms<X>>(c: &mut Common<X>, kinds: Kinds, p: &P, par: &Par) {
    let co = if par.threads <= 1 {
        vec![0u16; c.cells.ncx.max(0) as usize + 1]
    } else {
        col_owners(c, kinds, par.threads)
    };
    let segs = segments(c, 1);
    let acc = p.take(c);
    let gs = {
        let cr: &Common<X> = c;
        let (acc, co, segs) = (&acc, &co, &segs);
        let ncx = cr.cells.ncx.max(1);
        let own = move |j: i32| co[((j - 1).rem_euclid(ncx) + 1) as usize];
        let run = |me: u16| {
            let mut g = p.new_global();
            let mut seq: u64 = 0;
            for &seg in segs {
                visit(cr, seg, &mut |cp| {
                    seq += 1;
                    let base = (seq as PairKey) << 64;
                    // SAFETY: each particle belongs to the thread of its
                    // cell's column, and this thread adds only to the sides
                    // whose cell is in one of its columns.
                    unsafe {
                        // Two compiled copies of the pair loop: both sides
                        // (nearly every cell pair), and one side chosen at
                        // run time for the cell pairs that straddle two
                        // threads' columns.
                        match (own(cp.j1) == me, own(cp.j2) == me) {
                            (true, true) => {
                                cell_terms(cr, kinds, cp, p, acc, &mut g, base, true, true)
                            }
                            (false, false) => {}
                            (add_i, add_j) => {
                                cell_terms(cr, kinds, cp, p, acc, &mut g, base, add_i, add_j)
                            }
                        }
                    }
                });
            }
            g
        };
        if par.threads <= 1 {
            vec![run(0)]
        } else {
            par.map(par.threads, |k| run(k as u16))
        }
    };
    p.restore(c, acc);
    p.finish(c, gs);
}

/// The terms of the pairs of cell pair `cp`, added to side i when `add_i`,
/// to side j when `add_j`; `base`: the cell pair's key. Always inlined, so
/// a call with constant sides compiles to a loop without the tests.
///
/// # Safety
/// The caller owns the particles of the sides it adds to.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
unsafe fn cell_terms<X: Real, P: PairTerms<X>>(
    c: &Common<X>,
    kinds: Kinds,
    cp: CellPair,
    p: &P,
    acc: &P::Acc,
    g: &mut P::G,
    base: PairKey,
    add_i: bool,
    add_j: bool,
) {
    pairs_of(c, kinds, cp, &mut |w, pr| {
        let t = p.compute(c, &pr);
        // SAFETY: as the caller's.
        unsafe {
            if add_i {
                p.apply_i(acc, &pr, &t);
                p.global(g, base | w as PairKey, &pr, &t);
            }
            if add_j {
                p.apply_j(acc, &pr, &t);
            }
        }
    });
}

/// The shortest element-by-element loop [`par_slices!`] shares out.
pub const PAR_SLICES_MIN: usize = 2048;

/// An element-by-element loop over the particles `r` of some arrays, cut
/// into [`Par::parts`] consecutive pieces run on the workers: `body` sees
/// each array's piece as a slice under the array's name (`mut` ones
/// mutable), indexed from 0. Each element gets the same operations
/// whichever piece it falls in, so the bits do not depend on the threads.
///
/// `par_slices!(par, r, mut [a, b], [x, y], { for i in 0..a.len() { .. } })`
#[macro_export]
macro_rules! par_slices {
    ($par:expr, $r:expr, mut [$($m:ident),+ $(,)?], [$($s:ident),* $(,)?], $body:block) => {
        $crate::par_slices!($par, $r, at _at, mut [$($m),+], [$($s),*], $body)
    };
    // `at k0`: k0 is the particle of each piece's element 0.
    ($par:expr, $r:expr, at $at:ident, mut [$($m:ident),+ $(,)?], [$($s:ident),* $(,)?], $body:block) => {{
        let r: std::ops::Range<usize> = $r;
        let par: &$crate::solver::sweep::Par = $par;
        let parts = par.parts(r.len());
        $( let $m: &mut [_] = &mut $m[r.clone()]; )+
        $( let $s: &[_] = &$s[r.clone()]; )*
        if parts <= 1 {
            let $at: usize = r.start;
            $body
        } else {
            let len = r.len();
            let mut pieces = Vec::with_capacity(parts);
            $( let mut $m = Some($m); )+
            $( let mut $s = Some($s); )*
            for t in 0..parts {
                let m = len * (t + 1) / parts - len * t / parts;
                $( let (head, tail) = $m.take().expect("split above").split_at_mut(m); $m = Some(tail); let $m = head; )+
                $( let (head, tail) = $s.take().expect("split above").split_at(m); $s = Some(tail); let $s = head; )*
                pieces.push(std::sync::Mutex::new((r.start + len * t / parts, $($m,)+ $($s,)*)));
            }
            par.map(parts, |t| {
                let mut g = pieces[t].lock().unwrap_or_else(|e| e.into_inner());
                let (at, $($m,)+ $($s,)*) = &mut *g;
                let $at: usize = *at;
                $( let $m: &mut [_] = &mut **$m; )+
                $( let $s: &[_] = &**$s; )*
                $body
            });
        }
    }};
}

/// Take and put back a list of [`Common`] arrays as one accumulator set.
#[macro_export]
macro_rules! accumulators {
    ($(#[$m:meta])* $name:ident { $($g:ident . $f:ident),+ $(,)? }) => {
        $(#[$m])*
        pub struct $name {
            $(pub $f: $crate::solver::sweep::Col<f32>,)+
        }
        impl $name {
            pub fn take<X: $crate::solver::real::Real>(c: &mut $crate::solver::common::Common<X>) -> Self {
                $name { $($f: $crate::solver::sweep::Col::take(&mut c.$g.$f),)+ }
            }
            pub fn restore<X: $crate::solver::real::Real>(self, c: &mut $crate::solver::common::Common<X>) {
                $(c.$g.$f = self.$f.into_inner();)+
            }
        }
    };
}
