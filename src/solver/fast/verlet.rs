//! The neighbour list of fast mode's dynamic-boundary kernel
//! ([`super::dalrymple`]): a half list (each pair once) in a cell-sorted
//! particle order, built straight from the positions on a grid of its own
//! and kept over several half steps (a Verlet list).
//!
//! Who meets whom is what the faithful sweep decides
//! ([`crate::solver::sweep`]): the particles filed in the cell lists
//! `ibox` (cells 1..=nct: those still in the domain), a boundary particle
//! only with fluid ones, fluid ones with every kind. The list keeps every
//! such pair closer than the support radius 2h plus a skin when it is
//! built; the kernel still applies the faithful support test r^2 < 4h^2
//! to every pair at every evaluation, so the results do not depend on the
//! skin. The list is rebuilt as soon as a particle may have come inside
//! another's support unseen: when twice the largest displacement since
//! the build reaches the skin (less a margin for rounding), or when the set
//! of filed particles changes. A change of thread count (a resumed run)
//! only recomputes the worker ranges: the list, and so every sum's order,
//! stays.
//!
//! Particles are ordered by the cell of the list's grid (cell side 2h plus
//! the skin, rows of cells in z, cells in x within a row, and particle
//! number within a cell), so each particle's later neighbours lie in its
//! own cell, the next one in x and three cells of the row above: two
//! consecutive runs of the order. Each particle keeps those neighbours in
//! ascending order. The order and the lists are a function of the
//! positions alone, never of the threads.

use super::balanced_ranges;
use crate::solver::common::Common;
use crate::solver::linklist::cell_of;
use crate::solver::real::Real;
use crate::solver::sweep::{support, Par};

/// The skin, as a fraction of the support radius 2h: a longer list per
/// evaluation against fewer rebuilds.
const SKIN: f64 = 0.15;

/// The share of the skin the particles may use up before a rebuild; the
/// rest covers the rounding of the single-precision support test.
const SKIN_USE: f64 = 0.98;

/// See the module doc. Saved in exact checkpoints
/// ([`crate::solver::checkpoint`]): the summation order follows the list,
/// so a resumed run must go on with the list it was using.
#[derive(serde::Serialize, serde::Deserialize)]
#[serde(bound = "")]
pub struct Verlet<X: Real> {
    /// The particle (1-based) at each place of the order.
    pub(super) order: Vec<u32>,
    /// Place a's later neighbours are the places a + d for the offsets d
    /// in `nb[start[a]..start[a + 1]]`.
    start: Vec<u32>,
    pub(super) nb: Offsets,
    /// Per worker thread: (the first place it walks, the first place it
    /// owns, the end of its places): see [`Verlet::fit_threads`].
    pub(super) ranges: Vec<(usize, usize, usize)>,
    /// The positions at the build, by place (in the positions' own
    /// precision: converted exactly to f64 where compared).
    x0: Vec<X>,
    z0: Vec<X>,
    /// Each particle's kind in the cell lists at the build (0: not filed).
    kind: Vec<u8>,
    threads: usize,
    /// The largest displacement allowed before a rebuild.
    max_disp: f64,
    /// The largest offset in `nb` (found again for a list read from a
    /// checkpoint, which does not hold it): see [`Verlet::far`].
    #[serde(skip)]
    far: std::sync::OnceLock<usize>,
}

/// The neighbour offsets of a [`Verlet`] list: two bytes each where every
/// offset fits (a neighbour lies at most a row of cells and two cells
/// further in the order, so they do unless a row of cells holds some 65,000
/// particles), four otherwise. Half the list's memory in practice; the two
/// kinds give the same pairs in the same order.
#[derive(serde::Serialize, serde::Deserialize)]
pub(super) enum Offsets {
    Narrow(Vec<u16>),
    Wide(Vec<u32>),
}

/// One stored offset (see [`Offsets`]).
pub(super) trait Offset: Copy + Send + Sync + 'static {
    fn get(self) -> usize;
    /// `d`, which the caller has checked fits.
    fn of(d: usize) -> Self;
}

impl Offset for u16 {
    #[inline(always)]
    fn get(self) -> usize {
        self as usize
    }
    #[inline(always)]
    fn of(d: usize) -> Self {
        d as u16
    }
}

impl Offset for u32 {
    #[inline(always)]
    fn get(self) -> usize {
        self as usize
    }
    #[inline(always)]
    fn of(d: usize) -> Self {
        d as u32
    }
}

/// A list's offsets of one kind with their starts: place a's later
/// neighbours.
#[derive(Clone, Copy)]
pub(super) struct Later<'a, D> {
    start: &'a [u32],
    nb: &'a [D],
}

impl<D: Offset> Later<'_, D> {
    /// The offsets of place a's later neighbours, ascending.
    #[inline(always)]
    pub(super) fn of(&self, a: usize) -> &[D] {
        &self.nb[self.start[a] as usize..self.start[a + 1] as usize]
    }

    /// The offsets of place a's later neighbours that the worker owning
    /// the places lo..hi walks: for an earlier place (a < lo) those in
    /// lo..hi only (the pairs whose j side it owns), for its own places
    /// all of them (j may lie past hi: then it adds i's side only).
    #[inline(always)]
    pub(super) fn walked(&self, a: usize, lo: usize, hi: usize) -> &[D] {
        let later = self.of(a);
        if a < lo {
            let first = later.partition_point(|&d| a + d.get() < lo);
            let last = later.partition_point(|&d| a + d.get() < hi);
            &later[first..last]
        } else {
            later
        }
    }
}

/// A pair inside the support met by [`Verlet::owned_pairs`]: places
/// a < b, their particles i and j, the distance vector from j to i and
/// r², and which sides the walking worker owns.
#[derive(Clone, Copy)]
pub(super) struct Met<X> {
    pub(super) a: usize,
    pub(super) b: usize,
    pub(super) i: usize,
    pub(super) j: usize,
    pub(super) drx: X,
    pub(super) drz: X,
    pub(super) rr2: f32,
    /// The worker owns place a (i's side is its to add).
    pub(super) own_i: bool,
    /// The worker owns place b (j's side is its to add).
    pub(super) own_j: bool,
}

impl<X: Real> Verlet<X> {
    /// The pairs worker range r walks inside the support, in the order of
    /// one walk over all places (see [`Later::walked`]): `met` for each,
    /// with the sides the worker owns. A place whose particle fails
    /// `row(i)` is skipped whole, a pair failing `pair(i, j)` before its
    /// distance is computed. For the walks that add the sums of some pairs
    /// only (the density filters', the extrapolated wall pressure's).
    #[inline(always)]
    pub(super) fn owned_pairs<D: Offset>(
        &self,
        c: &Common<X>,
        l: Later<D>,
        r: usize,
        row: impl Fn(usize) -> bool,
        pair: impl Fn(usize, usize) -> bool,
        mut met: impl FnMut(Met<X>),
    ) {
        let (walk, lo, hi) = self.ranges[r];
        for a in walk..hi {
            let i = self.order[a] as usize;
            if !row(i) {
                continue;
            }
            for &d in l.walked(a, lo, hi) {
                let b = a + d.get();
                let j = self.order[b] as usize;
                if !pair(i, j) {
                    continue;
                }
                let drx = c.part.xp[i] - c.part.xp[j];
                let drz = c.part.zp[i] - c.part.zp[j];
                let (rr2, within) = support(c, drx, drz);
                if !within {
                    continue;
                }
                met(Met {
                    a,
                    b,
                    i,
                    j,
                    drx,
                    drz,
                    rr2,
                    own_i: a >= lo,
                    own_j: b < hi,
                });
            }
        }
    }
}

/// Each particle's kind (1: boundary, 2: fluid) as filed in the cell lists
/// 1..=nct now, 0 for the particles in none.
pub fn filed_kinds<X: Real>(c: &Common<X>) -> Vec<u8> {
    let np = c.phys.np.max(0) as usize;
    let nct = c.cells.nct.max(0) as usize;
    let mut kind = vec![0u8; np + 1];
    for (k, cells) in c.cells.ibox.iter().enumerate() {
        for cell in cells.iter().take(nct + 1).skip(1) {
            for &p in cell {
                kind[p as usize] = k as u8 + 1;
            }
        }
    }
    kind
}

/// What [`filed_kinds`] gives after this half step's filing of the cell
/// lists (`rebuild_lists`), found without filing them: the fixed boundary
/// particles kept in the kind-1 lists since the start, and the moving
/// boundary particles (for a case that moves them) and fluid particles
/// still in the domain, in the cells divide_2D would put them in. None
/// when one of those lies outside the cell grid (divide's error, which the
/// filing itself then reports).
pub fn unfiled_kinds<X: Real>(c: &Common<X>, par: &Par) -> Option<Vec<u8>> {
    let np = c.phys.np.max(0) as usize;
    let nct = c.cells.nct.max(0) as usize;
    let mut kind = vec![0u8; np + 1];
    for (cell, &kept) in c.cells.ibox[0]
        .iter()
        .zip(&c.cells.keep_nc)
        .take(nct + 1)
        .skip(1)
    {
        for &p in &cell[..(kept.max(0) as usize).min(cell.len())] {
            kind[p as usize] = 1;
        }
    }
    // A piece of the particles per worker (see par_slices!); whether one
    // lies off the grid does not depend on which.
    let off = std::sync::atomic::AtomicBool::new(false);
    let mut file = |lo: i32, hi: i32, k_p: u8| {
        let lo = lo.max(1) as usize;
        let r = lo..(hi.max(0) as usize + 1).max(lo);
        crate::par_slices!(par, r, at k0, mut [kind], [], {
            for (n, kd) in kind.iter_mut().enumerate() {
                let k = k0 + n;
                if c.cells.iflag[k] != 0 {
                    let (ii, _, _) = cell_of(c, k);
                    if ii < 1 || ii > c.cells.nct {
                        off.store(true, std::sync::atomic::Ordering::Relaxed);
                    }
                    *kd = k_p;
                }
            }
        });
    };
    file(c.phys.nbp1, c.phys.np, 2);
    if c.moving.iopt_movingObject == 1 {
        file(c.moving.nbfp1, c.phys.nb, 1);
    }
    (!off.into_inner()).then_some(kind)
}

/// Worker ranges of about equal pair counts; each also walks the earlier
/// places with a neighbour in its range. Which thread adds a term never
/// changes the order of any particle's sum, so these depend on the thread
/// count while the results do not.
fn worker_ranges<D: Offset>(l: Later<D>, threads: usize) -> Vec<(usize, usize, usize)> {
    balanced_ranges(l.start, threads)
        .into_iter()
        .map(|(lo, hi)| {
            let walk = (0..lo)
                .find(|&a| l.of(a).last().is_some_and(|d| a + d.get() >= lo))
                .unwrap_or(lo);
            (walk, lo, hi)
        })
        .collect()
}

impl<X: Real> Verlet<X> {
    /// The worker ranges for `par`'s thread count (a run resumed at
    /// another one keeps its list: rebuilding it would change the order of
    /// the sums).
    pub fn fit_threads(&mut self, par: &Par) {
        let t = par.threads.max(1);
        if t != self.threads {
            self.ranges = match &self.nb {
                Offsets::Narrow(nb) => worker_ranges(self.later(nb), t),
                Offsets::Wide(nb) => worker_ranges(self.later(nb), t),
            };
            self.threads = t;
        }
    }

    /// Whether the list still holds every pair inside the support for the
    /// current positions and filing (see the module doc).
    /// A piece of the places per worker ([`Par::parts`]); the answer does
    /// not depend on how they are cut.
    pub fn valid(&self, c: &Common<X>, kind: &[u8], par: &Par) -> bool {
        if self.kind != kind {
            return false;
        }
        let lim = self.max_disp * self.max_disp;
        let within = |places: std::ops::Range<usize>| {
            places.into_iter().all(|a| {
                let k = self.order[a] as usize;
                let dx = c.part.xp[k].dble() - self.x0[a].dble();
                let dz = c.part.zp[k].dble() - self.z0[a].dble();
                dx * dx + dz * dz < lim
            })
        };
        let n = self.order.len();
        let parts = par.parts(n);
        if parts <= 1 {
            within(0..n)
        } else {
            par.map(parts, |t| within(n * t / parts..n * (t + 1) / parts))
                .into_iter()
                .all(|ok| ok)
        }
    }

    /// The list for the current positions of the particles `kind` files.
    pub fn build(c: &Common<X>, kind: Vec<u8>, par: &Par) -> Verlet<X> {
        Self::build_with(c, kind, par, par.fast_wide)
    }

    /// [`Verlet::build`], with four-byte offsets whether they are needed
    /// or not when `wide` (so the tests can show the two kinds agree).
    fn build_with(c: &Common<X>, kind: Vec<u8>, par: &Par, wide: bool) -> Verlet<X> {
        let support = (c.kern.fourh2 as f64).sqrt();
        let side = support * (1.0 + SKIN);
        let side2 = side * side;
        // The particles of the list are those `kind` files, taken in
        // ascending number wherever they are walked (no list of them is
        // kept: the build's own arrays are most of its peak memory).
        let members = || (1..kind.len() as u32).filter(|&k| kind[k as usize] != 0);
        let (mut xlo, mut zlo) = (f64::INFINITY, f64::INFINITY);
        let (mut xhi, mut zhi) = (f64::NEG_INFINITY, f64::NEG_INFINITY);
        for k in members() {
            let (x, z) = (c.part.xp[k as usize].dble(), c.part.zp[k as usize].dble());
            xlo = xlo.min(x);
            xhi = xhi.max(x);
            zlo = zlo.min(z);
            zhi = zhi.max(z);
        }
        let cells_along = |lo: f64, hi: f64| -> usize {
            if hi >= lo {
                (((hi - lo) / side) as usize).saturating_add(1)
            } else {
                1
            }
        };
        let (nx, nz) = (cells_along(xlo, xhi), cells_along(zlo, zhi));
        // Each place's cell is kept in four bytes (a grid of 2^32 cells
        // or more could not be held anyway: its starts alone are 16 GiB).
        let ncells = u32::try_from(nx * nz).expect("a Verlet grid of fewer than 2^32 cells");
        let cell_of = |k: u32| -> u32 {
            let (x, z) = (c.part.xp[k as usize].dble(), c.part.zp[k as usize].dble());
            let cx = (((x - xlo) / side) as usize).min(nx - 1);
            let cz = (((z - zlo) / side) as usize).min(nz - 1);
            (cx + cz * nx) as u32
        };
        // Counting sort by cell, stable in particle number (each
        // particle's cell found again in the second pass rather than
        // kept).
        let mut cell_start = vec![0u32; ncells as usize + 1];
        for k in members() {
            cell_start[cell_of(k) as usize + 1] += 1;
        }
        for k in 0..ncells as usize {
            cell_start[k + 1] += cell_start[k];
        }
        let n = cell_start[ncells as usize] as usize;
        let mut order = vec![0u32; n];
        let mut cell_at = vec![0u32; n];
        {
            let mut fill = cell_start.clone();
            for k in members() {
                let cl = cell_of(k);
                let f = &mut fill[cl as usize];
                order[*f as usize] = k;
                cell_at[*f as usize] = cl;
                *f += 1;
            }
        }
        let x0: Vec<X> = order.iter().map(|&k| c.part.xp[k as usize]).collect();
        let z0: Vec<X> = order.iter().map(|&k| c.part.zp[k as usize]).collect();
        let kp: Vec<u8> = order.iter().map(|&k| kind[k as usize]).collect();

        // Place a's candidates: the rest of its cell and the next cell in
        // x (consecutive places), then the three cells above it (consecutive
        // too); those of them inside the list's radius.
        let later = |a: usize| {
            let cl = cell_at[a] as usize;
            let (cx, cz) = (cl % nx, cl / nx);
            let end1 = cell_start[if cx + 1 < nx { cl + 2 } else { cl + 1 }] as usize;
            let mut runs = [(a + 1, end1), (0, 0)];
            if cz + 1 < nz {
                let lo = cl + nx - usize::from(cx > 0);
                let hi = cl + nx + usize::from(cx + 1 < nx);
                runs[1] = (cell_start[lo] as usize, cell_start[hi + 1] as usize);
            }
            let (xa, za, ka) = (x0[a].dble(), z0[a].dble(), kp[a]);
            let (x0, z0, kp) = (&x0, &z0, &kp);
            runs.into_iter()
                .flat_map(|(lo, hi)| lo..hi)
                .filter(move |&b| {
                    let (dx, dz) = (xa - x0[b].dble(), za - z0[b].dble());
                    !(ka == 1 && kp[b] == 1) && dx * dx + dz * dz < side2
                })
                .map(|b| b as u32)
        };
        // Two passes, so the list is allocated once at its exact size (a
        // list per worker joined afterwards held it twice): the counts, then
        // each worker's run of places written into its own part of `nb`.
        let threads = par.threads.max(1);
        let chunks = threads.min(n.max(1));
        let per = n.div_ceil(chunks).max(1);
        let span = |t: usize| (t * per).min(n)..((t + 1) * per).min(n);
        // Each place's count written where the prefix sum then runs (no
        // list of counts beside `start`), and the largest offset (each
        // place's last one).
        let mut start = vec![0u32; n + 1];
        let far = {
            let mut parts = Vec::with_capacity(chunks);
            let mut rest = &mut start[1..];
            for t in 0..chunks {
                let (part, tail) = rest.split_at_mut(span(t).len());
                parts.push(std::sync::Mutex::new(part));
                rest = tail;
            }
            par.map(chunks, |t| {
                let mut part = parts[t].lock().expect("one worker per part");
                let mut far = 0usize;
                for (m, a) in part.iter_mut().zip(span(t)) {
                    let (count, last) = later(a).fold((0u32, a), |(m, _), b| (m + 1, b as usize));
                    far = far.max(last - a);
                    *m = count;
                }
                far
            })
            .into_iter()
            .max()
            .unwrap_or(0)
        };
        for a in 0..n {
            start[a + 1] += start[a];
        }
        fn fill<D: Offset, I: Iterator<Item = u32>>(
            start: &[u32],
            chunks: usize,
            span: impl Fn(usize) -> std::ops::Range<usize> + Sync,
            later: impl Fn(usize) -> I + Sync,
            par: &Par,
        ) -> Vec<D> {
            let mut nb = vec![D::of(0); start[start.len() - 1] as usize];
            let mut parts = Vec::with_capacity(chunks);
            let mut rest = &mut nb[..];
            for t in 0..chunks {
                let r = span(t);
                let (part, tail) = rest.split_at_mut((start[r.end] - start[r.start]) as usize);
                parts.push(std::sync::Mutex::new(part));
                rest = tail;
            }
            par.map(chunks, |t| {
                let mut part = parts[t].lock().expect("one worker per part");
                let offsets = span(t).flat_map(|a| later(a).map(move |b| D::of(b as usize - a)));
                for (d, o) in part.iter_mut().zip(offsets) {
                    *d = o;
                }
            });
            nb
        }
        let nb = if wide || far > u16::MAX as usize {
            Offsets::Wide(fill(&start, chunks, span, later, par))
        } else {
            Offsets::Narrow(fill(&start, chunks, span, later, par))
        };
        let ranges = match &nb {
            Offsets::Narrow(d) => worker_ranges(
                Later {
                    start: &start,
                    nb: d,
                },
                threads,
            ),
            Offsets::Wide(d) => worker_ranges(
                Later {
                    start: &start,
                    nb: d,
                },
                threads,
            ),
        };
        Verlet {
            order,
            start,
            nb,
            ranges,
            x0,
            z0,
            kind,
            threads,
            max_disp: 0.5 * SKIN_USE * SKIN * support,
            far: far.into(),
        }
    }

    /// The largest offset of a neighbour from its place (the batched walk
    /// keeps its sums in a window of places that long: see
    /// [`super::batched`]).
    pub(super) fn far(&self) -> usize {
        fn largest<D: Offset>(l: Later<D>, n: usize) -> usize {
            (0..n)
                .filter_map(|a| l.of(a).last().map(|d| d.get()))
                .max()
                .unwrap_or(0)
        }
        let n = self.order.len();
        *self.far.get_or_init(|| match &self.nb {
            Offsets::Narrow(nb) => largest(self.later(nb), n),
            Offsets::Wide(nb) => largest(self.later(nb), n),
        })
    }

    /// The particles 1..=np in no cell list at the build (not in the
    /// list).
    pub(super) fn absent(&self) -> impl Iterator<Item = usize> + '_ {
        self.kind
            .iter()
            .enumerate()
            .skip(1)
            .filter(|&(_, &k)| k == 0)
            .map(|(p, _)| p)
    }

    /// The later neighbours by place over this list's offsets `nb` (one
    /// kind of [`Verlet::nb`]).
    #[inline(always)]
    pub(super) fn later<'a, D: Offset>(&'a self, nb: &'a [D]) -> Later<'a, D> {
        Later {
            start: &self.start,
            nb,
        }
    }
}
