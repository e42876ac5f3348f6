//! Particle shifting (NUMERICS' `shifting`), after Lind, Xu, Stansby &
//! Rogers (2012), "Incompressible smoothed particle hydrodynamics for
//! free-surface flows: a generalised diffusion-based algorithm for
//! stability and validations for impulsive flows and propagating waves",
//! J. Comput. Phys. 231, 1499-1523, in the explicit form of Skillen, Lind,
//! Stansby & Rogers (2013), Comput. Methods Appl. Mech. Engrg. 265, 163-173
//! (the form DualSPHysics applies):
//!
//! δr_i = -A h |u_i| dt ∇C_i,   ∇C_i = Σ_j (m_j / ρ_j) ∇_i W_ij,
//!
//! a small step of each water particle down the gradient of the particle
//! concentration, so the particles keep an even arrangement instead of the
//! clumps and gaps that add noise to the pressure (and, in a long run,
//! take energy from the flow). Near the free surface the concentration
//! falls off because the kernel is cut, not because the particles are
//! disordered: there the shift is damped by the divergence of position,
//! ∇·r_i = -Σ_j (m_j / ρ_j) (x_i - x_j)·∇_i W_ij (about 2 inside the water
//! in two dimensions, less where the kernel is cut), as DualSPHysics does
//! (its `ShiftTFS`): zero below the threshold `shifting_surface`, growing
//! linearly to the full shift at 2. A water particle within reach of a
//! boundary particle is not shifted (as DualSPHysics' modes without the
//! boundary do): counted in the sums, the boundary's rows (half a spacing
//! apart, at half the water's mass) meet the water's lattice with a step in
//! the concentration that shifting turned into a steady push against the
//! walls (the still flume's wall pressure +5 %, docs/flume.md). Boundary
//! particles are never moved. Each shift is capped at 0.05 h (about a tenth
//! of a spacing, DualSPHysics' cap).
//!
//! Where it is applied (our choices): the sums are taken at the symplectic
//! step's midpoint, right after its interaction (over fast mode's Verlet
//! list, so the positions are those the list was checked against), with the
//! midpoint velocity and the step's dt; the shift is added to the positions
//! after the full step. The density and velocity are left as they are (no
//! correction by the gradient), as in DualSPHysics. At rest |u| = 0 and no
//! particle moves. Each particle's sums are taken in the order of one walk
//! over the whole list whatever the number of workers (as
//! [`super::wall_pressure`]'s are), so the result is the same at any thread
//! count.

use crate::solver::common::Common;
use crate::solver::kernels::Kernel;
use crate::solver::real::Real;
use crate::solver::sweep::Par;

use super::verlet::{Later, Offset, Offsets, Verlet};

/// Fast mode's particle shifting (NUMERICS' `shifting`,
/// `shifting_surface`); off when `coefficient` is 0.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Shifting {
    /// A of the module doc (DualSPHysics' `ShiftCoef` is -A); 0: off.
    pub coefficient: f32,
    /// The divergence of position under which a particle is taken to be
    /// at the free surface and not shifted (0: no such test).
    pub surface: f32,
}

impl Shifting {
    /// Whether it is on.
    pub fn on(&self) -> bool {
        self.coefficient > 0.0
    }
}

/// A particle's sums: ∇C (x, z) and ∇·r; and whether a boundary particle
/// is within reach.
#[derive(Clone, Copy, Default)]
struct Sums([f64; 3], bool);

impl Sums {
    #[inline(always)]
    fn add(&mut self, vol: f64, fac: f64, drx: f64, drz: f64) {
        // drx, drz: from the neighbour to this particle; grad W = fac dr.
        self.0[0] += vol * fac * drx;
        self.0[1] += vol * fac * drz;
        self.0[2] -= vol * fac * (drx * drx + drz * drz);
    }
}

/// The shift of every water particle (by particle number, 1-based; zero
/// for the boundary and for particles with no pair in the list), from the
/// positions and velocities now and the step `dt` (see the module doc).
pub(crate) fn shifts<X: Real, K: Kernel>(
    c: &Common<X>,
    v: &Verlet<X>,
    par: &Par,
    s: Shifting,
    dt: f32,
) -> Vec<(f32, f32)> {
    let np = c.phys.np.max(0) as usize;
    let nb = c.phys.nb.max(0) as usize;
    let found = match &v.nb {
        Offsets::Narrow(d) => walk::<X, K, _>(c, v, v.later(d), par),
        Offsets::Wide(d) => walk::<X, K, _>(c, v, v.later(d), par),
    };
    let h = c.kern.h as f64;
    let cap = 0.05 * h;
    let a = s.coefficient as f64;
    let tfs = s.surface as f64;
    let mut out = vec![(0.0f32, 0.0f32); np + 1];
    for part in found {
        for (k, sums) in part {
            let k = k as usize;
            if k <= nb || k > np || sums.1 {
                continue;
            }
            let [gx, gz, div] = sums.0;
            let damp = if tfs > 0.0 {
                ((div - tfs) / (2.0 - tfs)).clamp(0.0, 1.0)
            } else {
                1.0
            };
            if damp == 0.0 {
                continue;
            }
            let (u, w) = (c.part.up[k] as f64, c.part.wp[k] as f64);
            let f = -a * h * (u * u + w * w).sqrt() * dt as f64 * damp;
            let (mut dx, mut dz) = (f * gx, f * gz);
            let len = (dx * dx + dz * dz).sqrt();
            if len > cap {
                dx *= cap / len;
                dz *= cap / len;
            }
            out[k] = (dx as f32, dz as f32);
        }
    }
    out
}

/// Each worker's particles (by particle number) with their sums, over the
/// places it owns; in range order.
fn walk<X: Real, K: Kernel, D: Offset>(
    c: &Common<X>,
    v: &Verlet<X>,
    l: Later<D>,
    par: &Par,
) -> Vec<Vec<(u32, Sums)>> {
    let nb = c.phys.nb.max(0) as usize;
    let vol = |k: usize| c.part.pm[k] as f64 / c.part.rhop[k] as f64;
    let run = |r: usize| {
        let (_, lo, hi) = v.ranges[r];
        let mut own = vec![Sums::default(); hi - lo];
        // Only the water's sums are read; the list holds no
        // boundary-boundary pair.
        v.owned_pairs(
            c,
            l,
            r,
            |_| true,
            |_, _| true,
            |m| {
                let (_, fac) = K::w_fac(c, m.rr2);
                let (fac, drx, drz) = (fac as f64, m.drx.dble(), m.drz.dble());
                if m.own_i && m.i > nb {
                    let s = &mut own[m.a - lo];
                    s.add(vol(m.j), fac, drx, drz);
                    s.1 |= m.j <= nb;
                }
                if m.own_j && m.j > nb {
                    let s = &mut own[m.b - lo];
                    s.add(vol(m.i), fac, -drx, -drz);
                    s.1 |= m.i <= nb;
                }
            },
        );
        v.order[lo..hi]
            .iter()
            .zip(own)
            .filter(|(k, _)| (**k as usize) > nb)
            .map(|(k, s)| (*k, s))
            .collect::<Vec<_>>()
    };
    if v.ranges.len() <= 1 {
        vec![run(0)]
    } else {
        par.map(v.ranges.len(), run)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sums_of_a_symmetric_pair_cancel_and_the_divergence_is_positive() {
        // Two neighbours on either side: the concentration's gradient
        // cancels, the divergence adds (fac < 0 for a kernel's slope).
        let mut s = Sums::default();
        s.add(1.0e-4, -2.0e3, 0.01, 0.0);
        s.add(1.0e-4, -2.0e3, -0.01, 0.0);
        assert_eq!(s.0[0], 0.0);
        assert_eq!(s.0[1], 0.0);
        assert!(s.0[2] > 0.0);
        // One neighbour to the right (drx < 0: from j to i points left):
        // the gradient points at it, so the shift (against it) points away.
        let mut t = Sums::default();
        t.add(1.0e-4, -2.0e3, -0.01, 0.0);
        assert!(t.0[0] > 0.0);
    }
}
