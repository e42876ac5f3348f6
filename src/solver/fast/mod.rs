//! Fast mode (`sphysics2d --fast`): the same physics as the faithful mode,
//! with the pair sweeps arranged for speed instead of for the original's
//! bits, and still the same output bytes at every thread count.
//!
//! What fast mode changes is the particle interaction `ac` of the dynamic
//! boundary and of the repulsive-force walls without floating bodies,
//! kernel correction or Riemann solver ([`dalrymple`], over the Verlet list
//! of [`verlet`]): each pair evaluated once from a neighbour list kept over
//! several half steps (for the dynamic boundary without SPS, in batches
//! compiled to vector code), each particle's sums in an order fixed by the
//! positions alone. Where the interaction walks that list, the Shepard
//! and MLS density filters walk it too ([`filter`]), and the cell lists
//! are not filed. Every other pair routine (the Riemann interactions,
//! floating bodies, the kernel-correction pre-sweep, and the filters of
//! those runs) runs on the faithful two-phase sweep
//! ([`crate::solver::sweep::terms`]) in fast mode too, which gives the
//! faithful bits at any thread count.
//!
//! Those routines stay on the faithful sweep because it is the fastest
//! form found for them: storing each pair's terms once and gathering them
//! per particle makes the stored terms leave the caches, and recomputing
//! them from both ends costs twice the pair formulas (the measurements are
//! in docs/performance.md, "Fast mode").

pub mod batched;
pub mod dalrymple;
pub mod filter;
pub mod verlet;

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
