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

/// The thread setting of a run: how many workers, and their pool.
#[derive(Clone, Default)]
pub struct Par {
    /// 1: everything on the calling thread.
    pub threads: usize,
    /// Fast mode (`--fast`): the dynamic-boundary ac sweep takes
    /// [`super::fast::dalrymple`] (same physics, the same bits at any
    /// thread count, not the faithful term order).
    pub fast: bool,
    /// Fast mode's dynamic-boundary kernel on its scalar pair loop instead
    /// of the batched, vectorised one (environment `SPHYSICS_FAST_SCALAR=1`):
    /// the same bits, slower; there so the tests can show the two agree.
    pub fast_scalar: bool,
    /// Fast mode's neighbour list with four-byte offsets even where two
    /// would do (environment `SPHYSICS_FAST_WIDE=1`): the same bits; there
    /// so the tests can show the two kinds agree.
    pub fast_wide: bool,
    /// Fast mode's batched walk without its AVX2 steps, as on a processor
    /// without AVX2 (environment `SPHYSICS_FAST_PORTABLE=1`): the same
    /// bits; there so the tests can show the two agree.
    pub fast_portable: bool,
    /// Fast mode's density diffusion (see
    /// [`super::numerics::DensityDiffusion`]); off by default.
    pub delta: super::numerics::DensityDiffusion,
    pool: Option<Arc<rayon::ThreadPool>>,
    /// Pair-list buffers of finished sweeps, kept for the next ones: a
    /// fresh list of that size costs page faults and regrowth copies on
    /// every sweep.
    spare: Spare,
}

/// Spare buffers, any element type (see [`Par::buffer`]).
type Spare = Arc<std::sync::Mutex<Vec<Box<dyn std::any::Any + Send>>>>;

impl std::fmt::Debug for Par {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "Par {{ threads: {}, fast: {} }}",
            self.threads, self.fast
        )
    }
}

impl Par {
    /// `threads` workers; 0: the `SPHYSICS_THREADS` environment variable
    /// if set, else one per core.
    pub fn new(threads: usize) -> std::result::Result<Par, String> {
        let n = if threads == 0 {
            match std::env::var("SPHYSICS_THREADS") {
                Ok(v) if !v.trim().is_empty() => v.trim().parse::<usize>().map_err(|_| {
                    format!("SPHYSICS_THREADS = {:?} is not a number of threads", v)
                })?,
                _ => 0,
            }
        } else {
            threads
        };
        let n = if n == 0 {
            std::thread::available_parallelism()
                .map(|n| n.get())
                .unwrap_or(1)
        } else {
            n
        };
        if n <= 1 {
            return Ok(Par::serial());
        }
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(n)
            .thread_name(|k| format!("sphysics-{}", k))
            // The main program runs on a worker (see `install`): the main
            // thread's stack size, not a spawned thread's default.
            .stack_size(8 << 20)
            .build()
            .map_err(|e| format!("cannot start {} worker threads: {}", n, e))?;
        Ok(Par {
            threads: n,
            fast: false,
            fast_scalar: false,
            fast_wide: false,
            fast_portable: false,
            delta: Default::default(),
            pool: Some(Arc::new(pool)),
            spare: Spare::default(),
        })
    }

    /// `f` on one of the pool's workers (the calling thread waits): the
    /// parallel parts `f` starts then run from inside the pool, without a
    /// hand-over from an outside thread and back each time, and the serial
    /// parts on a worker whose caches hold what it just computed. On the
    /// calling thread without a pool.
    pub fn install<R: Send>(&self, f: impl FnOnce() -> R + Send) -> R {
        match &self.pool {
            Some(pool) => pool.install(f),
            None => f(),
        }
    }

    /// How many pieces an element-by-element loop over `len` particles is
    /// cut into ([`par_slices!`]): one per worker, or one where the loop is
    /// too short to be worth a hand-over.
    pub fn parts(&self, len: usize) -> usize {
        if self.pool.is_some() && len >= PAR_SLICES_MIN {
            self.threads
        } else {
            1
        }
    }

    /// One thread, no pool.
    pub fn serial() -> Par {
        Par {
            threads: 1,
            fast: false,
            fast_scalar: false,
            fast_wide: false,
            fast_portable: false,
            delta: Default::default(),
            pool: None,
            spare: Spare::default(),
        }
    }

    /// An empty buffer, from the spare ones when there is one of that type.
    pub(crate) fn buffer<T: Send + 'static>(&self) -> Vec<T> {
        let mut spare = self.spare.lock().unwrap_or_else(|e| e.into_inner());
        match spare.iter().position(|b| b.is::<Vec<T>>()) {
            Some(k) => {
                let mut v = *spare
                    .swap_remove(k)
                    .downcast::<Vec<T>>()
                    .unwrap_or_default();
                v.clear();
                v
            }
            None => Vec::new(),
        }
    }

    /// `f(k)` for k in 0..n, on the pool when there is one; results in k
    /// order.
    ///
    /// The pool sees the closure only as a `dyn Fn` ([`map_on`]): handing
    /// every caller's closure type to rayon would instantiate rayon's job
    /// machinery once per pair routine, kernel, viscosity and precision,
    /// about a third of the optimised binary and of its compile time; this
    /// way it is instantiated once per result type. One indirect call per
    /// worker task costs nothing next to the sweep it runs.
    pub fn map<R: Send>(&self, n: usize, f: impl Fn(usize) -> R + Sync + Send) -> Vec<R> {
        match &self.pool {
            Some(pool) if n > 1 => map_on(pool, n, &f),
            _ => (0..n).map(f).collect(),
        }
    }
}

/// `f(k)` for k in 0..n on `pool`, results in k order (see [`Par::map`]).
fn map_on<R: Send>(pool: &rayon::ThreadPool, n: usize, f: &(dyn Fn(usize) -> R + Sync)) -> Vec<R> {
    pool.install(|| (0..n).into_par_iter().map(f).collect())
}

/// A segment of the sweep: its pairs do not depend on any other segment's,
/// and the segments in order give the whole sweep.
#[derive(Clone, Copy, Debug)]
enum Seg {
    /// celij of the cells of rows lz0..=lz1 with their E, N, NW, NE
    /// neighbours.
    Rows { kind_p1: i32, lz0: i32, lz1: i32 },
    /// self of cells j0..=j1.
    Cells { kind_p1: i32, j0: i32, j1: i32 },
    /// The periodic columns.
    Periodic { kind_p1: i32 },
}

/// The segments of a sweep, in order, about `per` pairs' worth of cells
/// each (rows for celij, cells for self).
fn segments<X: Real>(c: &Common<X>, chunks: i32) -> Vec<Seg> {
    let mut segs = Vec::new();
    let rows_per = ((c.cells.ncz + chunks - 1) / chunks).max(1);
    let cells_per = ((c.cells.nct + chunks - 1) / chunks).max(1);
    for kind_p1 in 1..=2 {
        let mut lz = 1;
        while lz <= c.cells.ncz {
            let lz1 = (lz + rows_per - 1).min(c.cells.ncz);
            segs.push(Seg::Rows {
                kind_p1,
                lz0: lz,
                lz1,
            });
            lz = lz1 + 1;
        }
        let mut j = 1;
        while j <= c.cells.nct {
            let j1 = (j + cells_per - 1).min(c.cells.nct);
            segs.push(Seg::Cells { kind_p1, j0: j, j1 });
            j = j1 + 1;
        }
        if c.cells.i_periodicOBs[0] == 1 {
            segs.push(Seg::Periodic { kind_p1 });
        }
    }
    segs
}

#[inline(always)]
fn nc(ibox: &Ibox, ii: i32, kind: i32) -> usize {
    ibox[(kind - 1) as usize][ii as usize].len()
}

/// One `celij` call (cell j1's particles of kind kind_p1 with those of the
/// neighbour cell j2) or `self` call (j2 == j1, `same`) of the sweep.
#[derive(Clone, Copy, Debug)]
struct CellPair {
    j1: i32,
    j2: i32,
    kind_p1: i32,
    lx2: i32,
    same: bool,
}

/// The cell pairs of segment `seg`, in the original's order.
#[inline(always)]
fn visit<X: Real>(c: &Common<X>, seg: Seg, f: &mut impl FnMut(CellPair)) {
    let ibox = &c.cells.ibox;
    let ncx = c.cells.ncx;
    let ncz = c.cells.ncz;
    let mut cp = |j1: i32, j2: i32, kind_p1: i32, lx2: i32, same: bool| {
        f(CellPair {
            j1,
            j2,
            kind_p1,
            lx2,
            same,
        })
    };
    match seg {
        Seg::Rows { kind_p1, lz0, lz1 } => {
            for lz in lz0..=lz1 {
                for lx in 1..=ncx {
                    let j1 = lx + (lz - 1) * ncx;
                    if nc(ibox, j1, kind_p1) == 0 {
                        continue;
                    }
                    let lx2 = lx + 1;
                    if lx2 <= ncx {
                        cp(j1, j1 + 1, kind_p1, lx2, false); // East
                    }
                    if lz < ncz {
                        cp(j1, j1 + ncx, kind_p1, lx2, false); // North
                        if lx2 > 2 {
                            cp(j1, j1 + ncx - 1, kind_p1, lx2, false); // North-West
                        }
                        if lx2 <= ncx {
                            cp(j1, j1 + ncx + 1, kind_p1, lx2, false); // North-East
                        }
                    }
                }
            }
        }
        Seg::Cells { kind_p1, j0, j1 } => {
            for j in j0..=j1 {
                if nc(ibox, j, kind_p1) > 0 {
                    cp(j, j, kind_p1, 0, true);
                }
            }
        }
        Seg::Periodic { kind_p1 } => {
            // Right column: East and North-East through the boundary.
            let lx = ncx;
            let lx2 = lx + 1;
            for lz in 1..=ncz - 1 {
                let j1 = lx + (lz - 1) * ncx;
                cp(j1, j1 + c.clock.ncall11, kind_p1, lx2, false);
                cp(j1, j1 + c.clock.ncall13, kind_p1, lx2, false);
            }
            // Top right corner: East only.
            let j1 = lx + (ncz - 1) * ncx;
            cp(j1, j1 + c.clock.ncall11, kind_p1, lx2, false);
            // Left column: North-West through the boundary.
            let lx = 1;
            let lx2 = lx + 1;
            for lz in 1..=ncz - 1 {
                let j1 = lx + (lz - 1) * ncx;
                cp(j1, j1 + c.clock.ncall12, kind_p1, lx2, false);
            }
        }
    }
}

/// The pairs of cell pair `cp` inside the kernel support, in the original
/// order, as `f(w, pair)`: `w` orders the pairs within the cell pair
/// (kind_p2, then the places of i and j in their cell lists, which hold
/// fewer than 2^31 particles).
///
/// celij: every particle of cell j1 (kind kind_p1) with every particle of
/// cell j2 of the kinds kind_p2_start..=2. self: the pairs inside cell j1,
/// each once (for equal kinds the partner starts past i's place in the
/// list; kind_p1 > kind_p2 gives nothing, as the original starts that loop
/// past nplink_max).
#[inline(always)]
fn pairs_of<X: Real>(c: &Common<X>, kinds: Kinds, cp: CellPair, f: &mut impl FnMut(u64, Pair<X>)) {
    let ibox = &c.cells.ibox;
    let kind_p1 = cp.kind_p1;
    for kind_p2 in kinds.kind_p2_start(kind_p1)..=2 {
        let l1 = &ibox[(kind_p1 - 1) as usize][cp.j1 as usize];
        let l2 = &ibox[(kind_p2 - 1) as usize][cp.j2 as usize];
        let wk = (kind_p2 as u64) << 62;
        if cp.same {
            if kind_p1 > kind_p2 {
                continue;
            }
            let mut jj_start = 0usize;
            for (a, &iu) in l1.iter().enumerate() {
                if kind_p1 == kind_p2 {
                    jj_start += 1;
                }
                let i = iu as usize;
                let (xi, zi) = (c.part.xp[i], c.part.zp[i]);
                let jj0 = jj_start.min(l2.len());
                for (b, &ju) in l2[jj0..].iter().enumerate() {
                    let j = ju as usize;
                    let drx = xi - c.part.xp[j];
                    let drz = zi - c.part.zp[j];
                    let w = wk | (a as u64) << 31 | (jj0 + b) as u64;
                    within(c, (w, iu, ju), drx, drz, false, f);
                }
            }
        } else {
            if l2.is_empty() {
                continue;
            }
            for (a, &iu) in l1.iter().enumerate() {
                let i = iu as usize;
                let (xi, zi) = (c.part.xp[i], c.part.zp[i]);
                for (b, &ju) in l2.iter().enumerate() {
                    let j = ju as usize;
                    let mut drx = xi - c.part.xp[j];
                    let drz = zi - c.part.zp[j];
                    periodicityCorrection(c, i, j, &mut drx, cp.lx2);
                    let w = wk | (a as u64) << 31 | b as u64;
                    within(c, (w, iu, ju), drx, drz, true, f);
                }
            }
        }
    }
}

/// The support test of every celij and self routine: r^2 in REAL(4)
/// below (2h)^2 and not a particle with itself; a pair inside is passed on
/// with its key `w`.
#[inline(always)]
fn within<X: Real>(
    c: &Common<X>,
    (w, i, j): (u64, u32, u32),
    drx: X,
    drz: X,
    celij: bool,
    f: &mut impl FnMut(u64, Pair<X>),
) {
    let (rr2, inside) = support(c, drx, drz);
    if inside {
        f(
            w,
            Pair {
                i,
                j,
                drx,
                drz,
                rr2,
                celij,
            },
        );
    }
}

/// The support test of the pair sweeps (fast mode applies it too): r^2 in
/// REAL(4) for the distance vector (drx, drz), and whether it is below
/// (2h)^2 and not that of a particle with itself.
#[inline(always)]
pub fn support<X: Real>(c: &Common<X>, drx: X, drz: X) -> (f32, bool) {
    let rr2 = (drx * drx + drz * drz).r4();
    (rr2, rr2 < c.kern.fourh2 && rr2 > 1.0e-18)
}

/// The pairs of one segment, appended to `out` in the original order.
fn enumerate<X: Real>(c: &Common<X>, kinds: Kinds, seg: Seg, out: &mut Vec<Pair<X>>) {
    visit(c, seg, &mut |cp| {
        pairs_of(c, kinds, cp, &mut |_, pr| out.push(pr))
    });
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

impl<T: Copy + Default> Col<T> {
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
