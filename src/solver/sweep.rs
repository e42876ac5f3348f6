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
//!    segments (rows, runs of cells) that threads fill; the segments in
//!    order are the list ([`PairList`]).
//! 2. The pair terms are added to the particles. Each particle's sums
//!    (ax, az, ar, ...) must receive their terms in the global pair order,
//!    since floating-point addition is not associative. [`parallel`] gives
//!    each particle to one thread (by the cell column it sits in, see
//!    [`owners`]); a thread walks the whole pair list in order, computes
//!    the terms of every pair that touches one of its particles (a pure
//!    function of the state, [`PairTerms::compute`]) and adds them to its
//!    own particles only. A pair whose two particles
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
            .build()
            .map_err(|e| format!("cannot start {} worker threads: {}", n, e))?;
        Ok(Par {
            threads: n,
            fast: false,
            pool: Some(Arc::new(pool)),
            spare: Spare::default(),
        })
    }

    /// One thread, no pool.
    pub fn serial() -> Par {
        Par {
            threads: 1,
            fast: false,
            pool: None,
            spare: Spare::default(),
        }
    }

    /// An empty buffer, from the spare ones when there is one of that type.
    fn buffer<T: Send + 'static>(&self) -> Vec<T> {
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
/// `cols[lx]` counts the pairs whose first cell is in column lx (for
/// [`owners`]).
fn enumerate<X: Real>(
    c: &Common<X>,
    ibox: &Ibox,
    kinds: Kinds,
    seg: Seg,
    out: &mut Vec<Pair<X>>,
    cols: &mut [u32],
) {
    let ncx = c.ncx;
    let ncz = c.ncz;
    let before = out.len();
    let col = |j1: i32| ((j1 - 1) % ncx + 1) as usize;
    match seg {
        Seg::Rows { kind_p1, lz0, lz1 } => {
            for lz in lz0..=lz1 {
                for lx in 1..=ncx {
                    let j1 = lx + (lz - 1) * ncx;
                    if nc(ibox, j1, kind_p1) == 0 {
                        continue;
                    }
                    let lx2 = lx + 1;
                    let n0 = out.len();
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
                    cols[lx as usize] += (out.len() - n0) as u32;
                }
            }
        }
        Seg::Cells { kind_p1, j0, j1 } => {
            for j in j0..=j1 {
                if nc(ibox, j, kind_p1) > 0 {
                    let n0 = out.len();
                    self_(c, ibox, kinds, j, kind_p1, out);
                    cols[col(j)] += (out.len() - n0) as u32;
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
            // Counted in half at each edge column.
            let n = (out.len() - before) as u32;
            cols[ncx as usize] += n / 2;
            cols[1] += n - n / 2;
        }
    }
}

/// Every pair of a sweep, in the original's order (see the module doc), as
/// the segments the threads filled (kept apart: joining them would copy
/// every pair once more on the calling thread), with the particles' owners
/// for the term phase.
pub struct PairList<X: Real> {
    segs: Vec<Vec<Pair<X>>>,
    len: usize,
    /// owner[k]: the thread that adds particle k's terms in [`parallel`].
    owner: Vec<u16>,
    /// Where the segments go when the list is dropped.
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
    let ibox = &c.ibox;
    let ncx = c.ncx.max(0) as usize;
    let np = c.np.max(0) as usize;
    if par.threads <= 1 {
        let mut out = par.buffer();
        let mut cols = vec![0u32; ncx + 1];
        for seg in segments(c, 1) {
            enumerate(c, ibox, kinds, seg, &mut out, &mut cols);
        }
        return PairList {
            len: out.len(),
            segs: vec![out],
            owner: vec![0; np + 2],
            spare: par.spare.clone(),
        };
    }
    let segs = segments(c, 4 * par.threads as i32);
    let bufs: Vec<std::sync::Mutex<Vec<Pair<X>>>> = (0..segs.len())
        .map(|_| std::sync::Mutex::new(par.buffer()))
        .collect();
    let parts = par.map(segs.len(), |k| {
        let mut out = std::mem::take(&mut *bufs[k].lock().unwrap_or_else(|e| e.into_inner()));
        let mut cols = vec![0u32; ncx + 1];
        enumerate(c, ibox, kinds, segs[k], &mut out, &mut cols);
        (out, cols)
    });
    let mut cols = vec![0u64; ncx + 1];
    for (_, pc) in &parts {
        for (a, &b) in cols.iter_mut().zip(pc) {
            *a += b as u64;
        }
    }
    let owner = owners(c, &cols, par.threads);
    let segs: Vec<Vec<Pair<X>>> = parts.into_iter().map(|(v, _)| v).collect();
    PairList {
        len: segs.iter().map(Vec::len).sum(),
        segs,
        owner,
        spare: par.spare.clone(),
    }
}

/// Which thread adds each particle's terms: the cell columns are cut into
/// `n` runs holding about equal numbers of pairs (`cols[lx]`: the pairs
/// whose first particle's cell is in column lx), and a particle belongs to
/// the run of its cell's column. Neighbours are at most one column apart,
/// so only the pairs at the few cuts straddle two threads (and are
/// computed by both); an index split would make every wall-fluid pair
/// straddle, as the wall particles come first. The owners decide only who
/// computes what, never the order of any sum.
fn owners<X: Real>(c: &Common<X>, cols: &[u64], n: usize) -> Vec<u16> {
    let np = c.np.max(0) as usize;
    let ncx = c.ncx.max(0) as usize;
    let total: u64 = cols.iter().sum();
    let mut col_owner = vec![0u16; ncx + 1];
    let mut acc = 0u64;
    for lx in 1..=ncx {
        let t = ((acc * n as u64) / total.max(1)).min(n as u64 - 1);
        col_owner[lx] = t as u16;
        acc += cols[lx];
    }
    let mut owner = vec![0u16; np + 2];
    if ncx == 0 {
        return owner;
    }
    for list in c.ibox.iter() {
        for (cell, parts) in list.iter().enumerate().skip(1) {
            let o = col_owner[(cell - 1) % ncx + 1];
            for &k in parts {
                owner[k as usize] = o;
            }
        }
    }
    owner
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

/// The term phase of a two-phase pair routine over `pairs` (see the module
/// doc): the same bits at any thread count.
pub fn parallel<X: Real, P: PairTerms<X>>(
    c: &mut Common<X>,
    pairs: &PairList<X>,
    p: &P,
    par: &Par,
) {
    if par.fast {
        return super::fast::parallel(c, &pairs.flat(), p, par);
    }
    let acc = p.take(c);
    let gs = {
        let cr: &Common<X> = c;
        let acc = &acc;
        let owner = &pairs.owner;
        let run = |me: u16| {
            let mut g = p.new_global();
            for (k, pr) in pairs.iter().enumerate() {
                let (i, j) = (pr.i as usize, pr.j as usize);
                let oi = owner[i] == me;
                let oj = owner[j] == me;
                if !(oi || oj) {
                    continue;
                }
                let t = p.compute(cr, pr);
                // SAFETY: each particle has one owner, so only this
                // thread touches the particles it owns.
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
            vec![run(0)]
        } else {
            par.map(par.threads, |k| run(k as u16))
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
