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

/// Density diffusion (delta-SPH) in fast mode's two Verlet-list walks (the
/// dynamic boundary's and the repulsive-force walls'), off by default:
/// NUMERICS' `density_diffusion`, or environment `SPHYSICS_FAST_DELTA=δ`
/// (δ > 0, commonly 0.1), adds to each fluid particle's continuity sum the
/// term of Molteni & Colagrossi (2009),
/// δ h c0 Σ_j 2 (ρ_j - ρ_i) (x_j - x_i)·∇_i W_ij / (r_ij² + 0.01 h²) m_j / ρ_j,
/// over fluid-fluid pairs (as DualSPHysics applies it); the hydrostatic
/// form (`SPHYSICS_FAST_DELTA_HYDROSTATIC=1`) takes the hydrostatic density
/// difference out of ρ_j - ρ_i first (Fourtakas et al. 2019),
/// ρ^H_ji = ρ0 ((1 + ρ0 g (z_i - z_j) / B)^(1/γ) - 1) (its series to third
/// order), so that water at rest is not diffused toward uniform density. It changes the physics, so
/// the outputs are no longer the faithful mode's; the faithful mode never
/// reads it.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct DensityDiffusion {
    /// δ; 0: off.
    pub delta: f32,
    /// The hydrostatic-corrected form.
    pub hydrostatic: bool,
}

impl DensityDiffusion {
    /// The switch from the environment (see the type).
    pub fn from_env() -> std::result::Result<DensityDiffusion, String> {
        let delta = match std::env::var("SPHYSICS_FAST_DELTA") {
            Ok(v) if !v.trim().is_empty() => {
                let d: f32 = v
                    .trim()
                    .parse()
                    .map_err(|_| format!("SPHYSICS_FAST_DELTA = {:?} is not a number", v))?;
                if !(d.is_finite() && d >= 0.0) {
                    return Err(format!(
                        "SPHYSICS_FAST_DELTA = {:?} must be zero or positive",
                        v
                    ));
                }
                d
            }
            _ => 0.0,
        };
        let hydrostatic =
            std::env::var("SPHYSICS_FAST_DELTA_HYDROSTATIC").is_ok_and(|v| v.trim() == "1");
        Ok(DensityDiffusion { delta, hydrostatic })
    }
}

pub mod batched;
pub mod dalrymple;
pub mod filter;
pub mod repulsive;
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
