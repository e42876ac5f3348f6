//! Fast mode (`sphysics2d --fast`): the same physics as the faithful mode,
//! with the pair sweeps arranged for speed instead of for the original's
//! bits, and still the same output bytes at every thread count.
//!
//! What fast mode changes is the particle interaction `ac` of the dynamic
//! boundary and of the repulsive-force walls without floating bodies,
//! kernel correction or Riemann solver ([`dalrymple`], over the Verlet list
//! of [`verlet`]): each pair evaluated once from a neighbour list kept over
//! several half steps (in batches compiled to vector code: [`batched`] for
//! the dynamic boundary without SPS, [`repulsive`] for the repulsive-force
//! walls with any viscosity; both with or without density diffusion), each
//! particle's sums in an order fixed by the positions alone. Where the interaction walks that list, the Shepard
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
pub mod repulsive;
pub mod scalar;
pub mod verlet;
pub mod wall_pressure;

/// Fast mode's caches, kept by the solver from step to step (one field of
/// [`crate::solver::Sph`]); the faithful mode leaves them empty.
pub struct State<X: crate::solver::real::Real> {
    /// The neighbour list, kept from one half step to the next (see
    /// [`verlet`]); the checkpoint saves it (the sums follow its order).
    pub list: Option<verlet::Verlet<X>>,
    /// The particle values in the list's order, refilled at every sweep
    /// (kept so no sweep allocates them).
    pub places: batched::Places<X>,
    /// The repulsive-force walk's values by place.
    pub wall_places: repulsive::WallPlaces<X>,
    /// Each particle's kind in the cell lists as the last list rebuild
    /// filed them, or would have (see [`crate::solver::Sph::lists`]); None
    /// before the first.
    pub kind: Option<Vec<u8>>,
}

impl<X: crate::solver::real::Real> Default for State<X> {
    fn default() -> Self {
        State {
            list: None,
            places: Default::default(),
            wall_places: Default::default(),
            kind: None,
        }
    }
}

impl<X: crate::solver::real::Real> State<X> {
    /// Frees the place-ordered values (only kept so that the sweeps do not
    /// allocate them each time: the next sweep fills them again). Done
    /// before the list is rebuilt and before a density filter, the two
    /// moments that need room for arrays of their own, so those arrays do
    /// not add to them at the run's peak memory.
    pub(crate) fn release_places(&mut self) {
        self.places = Default::default();
        self.wall_places = Default::default();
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

/// Fills two place-ordered arrays of the same length with `fill(lo, a, b)`
/// over consecutive runs of places (`lo`: the run's first place), one run
/// per worker thread where the list is large enough: each run is written
/// where it belongs, so no copy joins them. The batched walks' values by
/// place are filled so.
pub(crate) fn by_place_runs<A: Send, B: Send>(
    par: &crate::solver::sweep::Par,
    a: &mut [A],
    b: &mut [B],
    fill: impl Fn(usize, &mut [A], &mut [B]) + Sync,
) {
    let n = a.len();
    debug_assert_eq!(n, b.len());
    if par.threads <= 1 || n < 4096 {
        fill(0, a, b);
        return;
    }
    let t = par.threads;
    let mut parts = Vec::with_capacity(t);
    let (mut ra, mut rb) = (a, b);
    for r in 0..t {
        let m = n * (r + 1) / t - n * r / t;
        let (x, xr) = ra.split_at_mut(m);
        let (y, yr) = rb.split_at_mut(m);
        parts.push(std::sync::Mutex::new((n * r / t, x, y)));
        (ra, rb) = (xr, yr);
    }
    par.map(t, |r| {
        let mut g = parts[r].lock().expect("one worker per part");
        let (lo, x, y) = &mut *g;
        fill(*lo, x, y);
    });
}
