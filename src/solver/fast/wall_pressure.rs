//! The dynamic boundary's pressure extrapolated from the fluid (NUMERICS'
//! `wall_pressure = "extrapolated"`), after Adami, Hu & Adams (2012), "A
//! generalized wall boundary condition for smoothed particle hydrodynamics",
//! J. Comput. Phys. 231, 7057-7075, eq. 27:
//!
//! p_w = (Σ_f p_f W_wf + (g - a_w) · Σ_f ρ_f (x_w - x_f) W_wf) / Σ_f W_wf,
//!
//! the Shepard mean of the fluid pressure within reach of boundary particle
//! w, moved to w's place with the fluid's own weight. The dynamic boundary
//! (Dalrymple & Knio 2001) lets its particles' density follow the
//! continuity equation instead; at rest that leaves the water next to a
//! wall a little lighter than the water beside it, and the wall's
//! transducers reading 1-4 % under the hydrostatic pressure
//! (docs/flume.md, "The dynamic boundary's pressure extrapolated").
//!
//! How it is applied here (our choices, measured there): before every
//! particle interaction each fixed boundary particle (1..=nbf) whose
//! extrapolated pressure is higher than its own gets it for that
//! interaction (its density by the inverse of Tait's equation, its sound
//! speed by the equation), and its own values are put back afterwards, so
//! its continuity equation goes on as the dynamic boundary's. Replacing
//! the walls' pressure outright let the water out through the toe's
//! corners of the still flume within 0.3 s: there a few boundary particles
//! hold back a water particle that the Shepard mean, taken over its calmer
//! neighbours, does not see pressing. The paddle (the moving particles,
//! one column thick) keeps its own values: a wall thinner than the kernel's
//! reach cannot hold water with the fluid's pressure alone. The wall's
//! acceleration a_w is taken as zero (the fixed walls').
//!
//! The sums are taken over fast mode's half Verlet list in the order of one
//! walk over the whole list, whatever the number of workers (as
//! [`super::scalar::sweep_verlet`] does), so the result is the same at any
//! thread count.

use crate::error::{Error, Result};
use crate::solver::calculations::Eos;
use crate::solver::common::Common;
use crate::solver::kernels::Kernel;
use crate::solver::parameters::EquationOfState;
use crate::solver::real::Real;
use crate::solver::sweep::Par;

use super::verlet::{Later, Offset, Offsets, Verlet};

/// A boundary particle's sums: Σ W, Σ p_f W, Σ ρ_f (g · (x_w - x_f)) W.
#[derive(Clone, Copy, Default)]
struct Sums([f64; 3]);

impl Sums {
    #[inline(always)]
    fn add<X: Real>(&mut self, c: &Common<X>, f: usize, w: f32, drx: X, drz: X) {
        let w = w as f64;
        let g = c.phys.grx as f64 * drx.dble() + c.phys.grz as f64 * drz.dble();
        self.0[0] += w;
        self.0[1] += c.part.p[f] as f64 * w;
        self.0[2] += c.part.rhop[f] as f64 * g * w;
    }
}

/// The continuity equation's density, pressure and sound speed of the
/// boundary particles that [`raise`] raised, to be put back after the
/// interaction ([`Kept::restore`]).
#[derive(Default)]
pub(super) struct Kept(Vec<(u32, f32, f32, f32)>);

impl Kept {
    /// Puts back what [`raise`] replaced.
    pub(super) fn restore<X: Real>(self, c: &mut Common<X>) {
        for (k, rho, p, cs) in self.0 {
            let k = k as usize;
            c.part.rhop[k] = rho;
            c.part.p[k] = p;
            c.part.cs[k] = cs;
        }
    }
}

/// For the interaction that follows, raises the density, pressure and
/// sound speed of every fixed boundary particle in the list `v` to the
/// values extrapolated from the fluid within reach where those are higher
/// (see the module doc); returns the values replaced. The equation of
/// state must be Tait's (its inverse gives the density).
pub(super) fn raise<X: Real, K: Kernel>(
    c: &mut Common<X>,
    v: &Verlet<X>,
    par: &Par,
    eos: EquationOfState,
) -> Result<Kept> {
    if eos != EquationOfState::Tait {
        return Err(Error::file(
            "NUMERICS",
            "wall_pressure = \"extrapolated\" needs Tait's equation of state (i_EoS = 1)",
        ));
    }
    let found = match &v.nb {
        Offsets::Narrow(nb) => walk::<X, K, _>(c, v, v.later(nb), par),
        Offsets::Wide(nb) => walk::<X, K, _>(c, v, v.later(nb), par),
    };
    let e = Eos::of(c, eos);
    let (rho0, b, inv_gamma) = (
        c.phys.rho0 as f64,
        c.phys.B as f64,
        1.0 / c.phys.gamma as f64,
    );
    let mut kept = Kept::default();
    for part in found {
        for (k, s) in part {
            let k = k as usize;
            let [sw, spw, srgw] = s.0;
            if sw <= 0.0 {
                continue;
            }
            let pw = (spw + srgw) / sw;
            let rho = (rho0 * (1.0 + pw / b).powf(inv_gamma)) as f32;
            if rho <= c.part.rhop[k] {
                continue;
            }
            kept.0
                .push((k as u32, c.part.rhop[k], c.part.p[k], c.part.cs[k]));
            let (p, cs) = e.eval(rho, c.part.TEp[k]);
            c.part.rhop[k] = rho;
            c.part.p[k] = p;
            c.part.cs[k] = cs;
        }
    }
    Ok(kept)
}

/// Each worker's boundary particles (by particle number) with their sums,
/// over the places it owns; in range order.
fn walk<X: Real, K: Kernel, D: Offset>(
    c: &Common<X>,
    v: &Verlet<X>,
    l: Later<D>,
    par: &Par,
) -> Vec<Vec<(u32, Sums)>> {
    let nb = c.phys.nb.max(0) as usize;
    // Only the fixed boundary particles (1..=nbf) are set; see the module
    // doc for the moving ones.
    let nbf = (c.moving.nbf.max(0) as usize).min(nb);
    let run = |r: usize| {
        let (_, lo, hi) = v.ranges[r];
        let mut own = vec![Sums::default(); hi - lo];
        // The list holds no boundary-boundary pair; a fluid-fluid one adds
        // nothing here.
        v.owned_pairs(
            c,
            l,
            r,
            |_| true,
            |i, j| (i <= nb) != (j <= nb),
            |m| {
                let (w, _) = K::w_fac(c, m.rr2);
                if m.i <= nb {
                    if m.own_i {
                        own[m.a - lo].add(c, m.j, w, m.drx, m.drz);
                    }
                } else if m.own_j {
                    own[m.b - lo].add(c, m.i, w, -m.drx, -m.drz);
                }
            },
        );
        v.order[lo..hi]
            .iter()
            .zip(own)
            .filter(|(k, _)| (**k as usize) <= nbf)
            .map(|(k, s)| (*k, s))
            .collect::<Vec<_>>()
    };
    if v.ranges.len() <= 1 {
        vec![run(0)]
    } else {
        par.map(v.ranges.len(), run)
    }
}
