//! Fast mode (`sphysics2d --fast`): the same physics as the faithful mode,
//! with the pair sweeps arranged for speed instead of for the original's
//! bits, and still the same output bytes at every thread count.
//!
//! The seam is the sweep of every two-phase pair routine
//! ([`crate::solver::sweep::terms`]): when the run's [`Par`] is in fast
//! mode, that function enumerates the pairs into a list and hands over to
//! [`parallel`] here, so the particle
//! interaction (`ac`, dynamic and repulsive walls, every kernel and
//! viscosity), the kernel-correction pre-sweep and the Shepard / MLS filter
//! sweeps all take this path with the faithful pair bodies
//! ([`PairTerms::compute`], `apply_i`, `apply_j`) unchanged: no formula is
//! copied here.
//!
//! What differs from the faithful term phase:
//!
//! 1. Each pair's terms are computed exactly once, by whichever thread owns
//!    the pair's chunk of the pair list (the faithful sweep has every
//!    thread walk the whole sweep and computes the pairs that straddle two
//!    threads twice).
//! 2. The terms are then gathered per particle: each particle walks its
//!    own incidence list (the places of its pairs, ascending) and adds its
//!    side. Threads own disjoint particle ranges, so there is no scatter,
//!    no atomic and no sum whose order depends on thread timing.
//!
//! The incidence lists hold each particle's pairs in pair-list order, so
//! every particle receives its terms in the same sequence as in the faithful
//! sweep: with the same pair list the sums are bit for bit those of the
//! faithful mode. What is not per particle (the visc_dt maximum, floating
//! bodies) is collected per chunk in list order and combined in chunk
//! order, as the [`PairTerms`] contract asks.
//!
//! The output bytes therefore depend neither on the thread count nor on
//! the run: the chunking only decides who computes a term, never the order
//! in which any sum receives its terms.

pub mod dalrymple;
pub mod verlet;

use super::common::Common;
use super::real::Real;
use super::sweep::{Pair, PairKey, PairTerms, Par};

/// Chunks of the pair list per worker thread in the compute phase: enough
/// to even out uneven pair costs (wall pairs are cheaper) between threads.
const CHUNKS_PER_THREAD: usize = 8;

/// The incidence lists of a pair list: for particle k, the entries
/// `idx[start[k]..start[k + 1]]`, each a pair's place times 2 plus its side
/// (0: k is the pair's i, 1: its j), ascending by place.
pub struct Incidence {
    start: Vec<u32>,
    idx: Vec<u32>,
}

impl Incidence {
    /// The incidence lists of `pairs` over particles 0..=np (counting sort:
    /// one pass to count, one pass in pair order to fill, so each list is
    /// in pair order by construction).
    pub fn new<X: Real>(pairs: &[Pair<X>], np: usize, par: &Par) -> Incidence {
        let n = np + 2;
        let mut start = par.buffer::<u32>();
        start.resize(n + 1, 0);
        for p in pairs {
            start[p.i as usize + 1] += 1;
            start[p.j as usize + 1] += 1;
        }
        for k in 0..n {
            start[k + 1] += start[k];
        }
        let mut fill: Vec<u32> = start[..n].to_vec();
        let mut idx = par.buffer::<u32>();
        idx.resize(2 * pairs.len(), 0);
        for (k, p) in pairs.iter().enumerate() {
            let (i, j) = (p.i as usize, p.j as usize);
            idx[fill[i] as usize] = 2 * k as u32;
            fill[i] += 1;
            idx[fill[j] as usize] = 2 * k as u32 + 1;
            fill[j] += 1;
        }
        Incidence { start, idx }
    }

    /// Hands the arrays back to `par` for the next sweep.
    fn recycle(self, par: &Par) {
        par.recycle(self.start);
        par.recycle(self.idx);
    }

    /// Particle k's entries.
    #[inline(always)]
    fn of(&self, k: usize) -> &[u32] {
        &self.idx[self.start[k] as usize..self.start[k + 1] as usize]
    }
}

/// `n` consecutive ranges of the particles 0..start.len()-1 with about
/// equal entry counts (`start`: the prefix sums of the per-particle
/// counts), so each worker thread gets about the same work.
pub(crate) fn balanced_ranges(start: &[u32], n: usize) -> Vec<(usize, usize)> {
    let np1 = start.len() - 1;
    let total = *start.last().unwrap() as u64;
    let mut out = Vec::with_capacity(n);
    let mut lo = 0usize;
    for t in 1..n as u64 {
        let target = (total * t / n as u64) as u32;
        let hi = start.partition_point(|&s| s < target).clamp(lo, np1);
        out.push((lo, hi));
        lo = hi;
    }
    out.push((lo, np1));
    out
}

/// The fast term phase of a two-phase pair routine over `pairs` (see the
/// module doc): the same bits at any thread count.
pub fn parallel<X: Real, P: PairTerms<X>>(c: &mut Common<X>, pairs: &[Pair<X>], p: &P, par: &Par) {
    let acc = p.take(c);
    let np = c.np.max(0) as usize;
    let gs = {
        let cr: &Common<X> = c;
        let n = pairs.len();
        let chunks = if par.threads <= 1 {
            1
        } else {
            (CHUNKS_PER_THREAD * par.threads).min(n.max(1))
        };
        let per = n.div_ceil(chunks).max(1);
        // Compute phase: the terms of each chunk, and what the chunk
        // collects that is not per particle, in list order.
        let (terms, gs): (Vec<Vec<P::T>>, Vec<P::G>) = par
            .map(chunks, |k| {
                let lo = (k * per).min(n);
                let hi = (lo + per).min(n);
                let mut g = p.new_global();
                let mut v = par.buffer::<P::T>();
                v.reserve(hi - lo);
                for (off, pr) in pairs[lo..hi].iter().enumerate() {
                    let t = p.compute(cr, pr);
                    p.global(&mut g, (lo + off) as PairKey, pr, &t);
                    v.push(t);
                }
                (v, g)
            })
            .into_iter()
            .unzip();
        let inc = Incidence::new(pairs, np, par);
        let acc = &acc;
        let tm = &terms;
        let gather = |(lo, hi): (usize, usize)| {
            for k in lo..hi {
                for &e in inc.of(k) {
                    let place = (e >> 1) as usize;
                    let t = &tm[place / per][place % per];
                    let pr = &pairs[place];
                    // SAFETY: the ranges are disjoint and particle k's
                    // entries name pairs in which k is the side applied,
                    // so only this thread touches index k.
                    unsafe {
                        if e & 1 == 0 {
                            p.apply_i(acc, pr, t);
                        } else {
                            p.apply_j(acc, pr, t);
                        }
                    }
                }
            }
        };
        if par.threads <= 1 {
            gather((0, np + 2));
        } else {
            let rs = balanced_ranges(&inc.start, par.threads);
            par.map(rs.len(), |k| gather(rs[k]));
        }
        inc.recycle(par);
        for v in terms {
            par.recycle(v);
        }
        gs
    };
    p.restore(c, acc);
    p.finish(c, gs);
}
