//! The cell-pair sweep every pair routine shares (ac_2D, ac_Conservative_2D,
//! ac_KGC_2D's pre-sweep, ac_Shepard_2D, ac_MLS_2D), in two phases so that
//! it can run on threads and still give the original's bits.
//!
//! 1. [`pair_list`] enumerates the pairs inside the kernel support in the
//!    order the original's sweep visits them: for kind_p1 = 1, 2 the cells
//!    row by row with their East, North, North-West and North-East
//!    neighbours (`celij`), then every cell with itself (`self`), then the
//!    periodic columns. Each pair carries the distance vector the original
//!    computes (periodic correction included), so nothing that follows
//!    needs the cell lists. The enumeration is cut into independent
//!    segments (rows, runs of cells) that threads fill and that are then
//!    concatenated in order.
//! 2. The pair terms are added to the particles. Each particle's sums
//!    (ax, az, ar, ...) must receive their terms in the global pair order,
//!    since floating-point addition is not associative. [`parallel`] gives
//!    each thread a range of particle indices; a thread walks the whole
//!    pair list in order, computes the terms of every pair that touches
//!    its range (a pure function of the state, [`PairTerms::compute`]) and
//!    adds them to its own particles only. A pair whose two particles
//!    belong to different threads is computed by both; each adds its side.
//!    So every sum sees exactly the original sequence of terms, at any
//!    thread count. Values that are not per particle (the visc_dt maximum,
//!    the floating-body sums) are collected by the thread owning i and
//!    combined afterwards in pair order ([`PairTerms::finish`]).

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
    /// Fast mode (`--fast`): the term phase of [`parallel`] is
    /// [`super::fast::parallel`] (same physics, the same bits at any
    /// thread count, not the faithful term arrangement).
    pub fast: bool,
    pool: Option<Arc<rayon::ThreadPool>>,
}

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
            .build()
            .map_err(|e| format!("cannot start {} worker threads: {}", n, e))?;
        Ok(Par {
            threads: n,
            fast: false,
            pool: Some(Arc::new(pool)),
        })
    }

    /// One thread, no pool.
    pub fn serial() -> Par {
        Par {
            threads: 1,
            fast: false,
            pool: None,
        }
    }

    /// `f(k)` for k in 0..n, on the pool when there is one; results in k
    /// order.
    pub fn map<R: Send>(&self, n: usize, f: impl Fn(usize) -> R + Sync + Send) -> Vec<R> {
        match &self.pool {
            Some(pool) if n > 1 => pool.install(|| (0..n).into_par_iter().map(&f).collect()),
            _ => (0..n).map(f).collect(),
        }
    }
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
    let rows_per = ((c.ncz + chunks - 1) / chunks).max(1);
    let cells_per = ((c.nct + chunks - 1) / chunks).max(1);
    for kind_p1 in 1..=2 {
        let mut lz = 1;
        while lz <= c.ncz {
            let lz1 = (lz + rows_per - 1).min(c.ncz);
            segs.push(Seg::Rows {
                kind_p1,
                lz0: lz,
                lz1,
            });
            lz = lz1 + 1;
        }
        let mut j = 1;
        while j <= c.nct {
            let j1 = (j + cells_per - 1).min(c.nct);
            segs.push(Seg::Cells { kind_p1, j0: j, j1 });
            j = j1 + 1;
        }
        if c.i_periodicOBs[0] == 1 {
            segs.push(Seg::Periodic { kind_p1 });
        }
    }
    segs
}

#[inline(always)]
fn nc(ibox: &Ibox, ii: i32, kind: i32) -> usize {
    ibox[(kind - 1) as usize][ii as usize].len()
}

/// The pairs of a `celij` call: every particle of cell j1 (kind kind_p1)
/// with every particle of cell j2 of the kinds kind_p2_start..=2.
#[inline(always)]
fn celij<X: Real>(
    c: &Common<X>,
    ibox: &Ibox,
    kinds: Kinds,
    (j1, j2, kind_p1, lx2): (i32, i32, i32, i32),
    out: &mut Vec<Pair<X>>,
) {
    for kind_p2 in kinds.kind_p2_start(kind_p1)..=2 {
        let l2 = &ibox[(kind_p2 - 1) as usize][j2 as usize];
        if l2.is_empty() {
            continue;
        }
        let l1 = &ibox[(kind_p1 - 1) as usize][j1 as usize];
        for &iu in l1.iter() {
            let i = iu as usize;
            let (xi, zi) = (c.xp[i], c.zp[i]);
            for &ju in l2.iter() {
                let j = ju as usize;
                let mut drx = xi - c.xp[j];
                let drz = zi - c.zp[j];
                periodicityCorrection(c, i, j, &mut drx, lx2);
                let rr2 = (drx * drx + drz * drz).r4();
                if rr2 < c.fourh2 && rr2 > 1.0e-18 {
                    out.push(Pair {
                        i: iu,
                        j: ju,
                        drx,
                        drz,
                        rr2,
                        celij: true,
                    });
                }
            }
        }
    }
}

/// The pairs of a `self` call: the pairs inside cell j1, each once (for
/// equal kinds the partner starts past i's place in the list; kind_p1 >
/// kind_p2 gives nothing, as the original starts that loop past
/// nplink_max).
#[inline(always)]
fn self_<X: Real>(
    c: &Common<X>,
    ibox: &Ibox,
    kinds: Kinds,
    j1: i32,
    kind_p1: i32,
    out: &mut Vec<Pair<X>>,
) {
    for kind_p2 in kinds.kind_p2_start(kind_p1)..=2 {
        if kind_p1 > kind_p2 {
            continue;
        }
        let l1 = &ibox[(kind_p1 - 1) as usize][j1 as usize];
        let l2 = &ibox[(kind_p2 - 1) as usize][j1 as usize];
        let mut jj_start = 0usize;
        for &iu in l1.iter() {
            if kind_p1 == kind_p2 {
                jj_start += 1;
            }
            let i = iu as usize;
            let (xi, zi) = (c.xp[i], c.zp[i]);
            for &ju in &l2[jj_start.min(l2.len())..] {
                let j = ju as usize;
                let drx = xi - c.xp[j];
                let drz = zi - c.zp[j];
                let rr2 = (drx * drx + drz * drz).r4();
                if rr2 < c.fourh2 && rr2 > 1.0e-18 {
                    out.push(Pair {
                        i: iu,
                        j: ju,
                        drx,
                        drz,
                        rr2,
                        celij: false,
                    });
                }
            }
        }
    }
}

/// The pairs of one segment, appended to `out` in the original order.
fn enumerate<X: Real>(c: &Common<X>, ibox: &Ibox, kinds: Kinds, seg: Seg, out: &mut Vec<Pair<X>>) {
    let ncx = c.ncx;
    let ncz = c.ncz;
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
                        celij(c, ibox, kinds, (j1, j1 + 1, kind_p1, lx2), out); // East
                    }
                    if lz < ncz {
                        celij(c, ibox, kinds, (j1, j1 + ncx, kind_p1, lx2), out); // North
                        if lx2 > 2 {
                            celij(c, ibox, kinds, (j1, j1 + ncx - 1, kind_p1, lx2), out);
                            // North-West
                        }
                        if lx2 <= ncx {
                            celij(c, ibox, kinds, (j1, j1 + ncx + 1, kind_p1, lx2), out);
                            // North-East
                        }
                    }
                }
            }
        }
        Seg::Cells { kind_p1, j0, j1 } => {
            for j in j0..=j1 {
                if nc(ibox, j, kind_p1) > 0 {
                    self_(c, ibox, kinds, j, kind_p1, out);
                }
            }
        }
        Seg::Periodic { kind_p1 } => {
            // Right column: East and North-East through the boundary.
            let lx = ncx;
            let lx2 = lx + 1;
            for lz in 1..=ncz - 1 {
                let j1 = lx + (lz - 1) * ncx;
                celij(c, ibox, kinds, (j1, j1 + c.ncall11, kind_p1, lx2), out);
                celij(c, ibox, kinds, (j1, j1 + c.ncall13, kind_p1, lx2), out);
            }
            // Top right corner: East only.
            let j1 = lx + (ncz - 1) * ncx;
            celij(c, ibox, kinds, (j1, j1 + c.ncall11, kind_p1, lx2), out);
            // Left column: North-West through the boundary.
            let lx = 1;
            let lx2 = lx + 1;
            for lz in 1..=ncz - 1 {
                let j1 = lx + (lz - 1) * ncx;
                celij(c, ibox, kinds, (j1, j1 + c.ncall12, kind_p1, lx2), out);
            }
        }
    }
}

/// Every pair of the sweep, in the original's order (see the module doc).
pub fn pair_list<X: Real>(c: &Common<X>, kinds: Kinds, par: &Par) -> Vec<Pair<X>> {
    let ibox = &c.ibox;
    if par.threads <= 1 {
        let mut out = Vec::new();
        for seg in segments(c, 1) {
            enumerate(c, ibox, kinds, seg, &mut out);
        }
        return out;
    }
    let segs = segments(c, 4 * par.threads as i32);
    let parts = par.map(segs.len(), |k| {
        let mut out = Vec::new();
        enumerate(c, ibox, kinds, segs[k], &mut out);
        out
    });
    let mut out = Vec::with_capacity(parts.iter().map(Vec::len).sum());
    for p in parts {
        out.extend_from_slice(&p);
    }
    out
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
// index to one thread at a time (the owner of the particle's range).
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
    type T: Send + Sync;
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

    /// Collect what is not per particle; `k` is the pair's place in the
    /// list. Called once per pair, in list order within a thread.
    fn global(&self, g: &mut Self::G, k: usize, p: &Pair<X>, t: &Self::T);

    /// Combine the threads' collections (in thread order; each holds its
    /// pairs in list order) into the state.
    fn finish(&self, c: &mut Common<X>, gs: Vec<Self::G>);
}

/// Split 0..=np into `n` ranges of particle indices holding about equal
/// numbers of pair ends.
fn ranges<X: Real>(pairs: &[Pair<X>], np: usize, n: usize) -> Vec<(usize, usize)> {
    let mut deg = vec![0u32; np + 2];
    for p in pairs {
        deg[p.i as usize] += 1;
        deg[p.j as usize] += 1;
    }
    let total: u64 = 2 * pairs.len() as u64;
    let mut out = Vec::with_capacity(n);
    let mut lo = 0usize;
    let mut acc = 0u64;
    let mut k = 1u64;
    for (idx, &d) in deg.iter().enumerate() {
        acc += d as u64;
        if out.len() + 1 < n && acc * (n as u64) >= k * total {
            out.push((lo, idx + 1));
            lo = idx + 1;
            k += 1;
        }
    }
    out.push((lo, usize::MAX));
    out
}

/// The term phase of a two-phase pair routine over `pairs` (see the module
/// doc): the same bits at any thread count.
pub fn parallel<X: Real, P: PairTerms<X>>(c: &mut Common<X>, pairs: &[Pair<X>], p: &P, par: &Par) {
    if par.fast {
        return super::fast::parallel(c, pairs, p, par);
    }
    let acc = p.take(c);
    let gs = {
        let cr: &Common<X> = c;
        let acc = &acc;
        let run = |(lo, hi): (usize, usize)| {
            let mut g = p.new_global();
            for (k, pr) in pairs.iter().enumerate() {
                let (i, j) = (pr.i as usize, pr.j as usize);
                let oi = lo <= i && i < hi;
                let oj = lo <= j && j < hi;
                if !(oi || oj) {
                    continue;
                }
                let t = p.compute(cr, pr);
                // SAFETY: the ranges are disjoint, so only this thread
                // touches particles lo..hi.
                unsafe {
                    if oi {
                        p.apply_i(acc, pr, &t);
                        p.global(&mut g, k, pr, &t);
                    }
                    if oj {
                        p.apply_j(acc, pr, &t);
                    }
                }
            }
            g
        };
        if par.threads <= 1 {
            vec![run((0, usize::MAX))]
        } else {
            let rs = ranges(pairs, cr.np.max(0) as usize, par.threads);
            par.map(rs.len(), |k| run(rs[k]))
        }
    };
    p.restore(c, acc);
    p.finish(c, gs);
}

/// Take and put back a list of [`Common`] arrays as one accumulator set.
#[macro_export]
macro_rules! accumulators {
    ($(#[$m:meta])* $name:ident { $($f:ident),+ $(,)? }) => {
        $(#[$m])*
        pub struct $name {
            $(pub $f: $crate::solver::sweep::Col<f32>,)+
        }
        impl $name {
            pub fn take<X: $crate::solver::real::Real>(c: &mut $crate::solver::common::Common<X>) -> Self {
                $name { $($f: $crate::solver::sweep::Col::take(&mut c.$f),)+ }
            }
            pub fn restore<X: $crate::solver::real::Real>(self, c: &mut $crate::solver::common::Common<X>) {
                $(c.$f = self.$f.into_inner();)+
            }
        }
    };
}
