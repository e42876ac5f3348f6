//! Fast mode's density diffusion of fluid-fluid pairs: a pair's additions
//! to its two particles' continuity sums, with the hydrostatic correction
//! or without it.

use crate::solver::common::Common;
use crate::solver::real::Real;

use super::Near;

#[derive(Clone, Copy)]
pub(in crate::solver::fast) struct Delta {
    dhc: f32,
    eta2: f32,
    /// The hydrostatic form's density difference; all zeros without it
    /// (the correction is then exactly 0, with no branch in the pair loop).
    hydro: Hydrostatic,
}

/// The density difference of water at rest between two heights (Tait's
/// equation): ρ^H(z_j) - ρ^H(z_i) = ρ0 ((1 + x)^(1/γ) - 1), x = ρ0 g
/// (z_i - z_j) / B, by the power's series to x³. Within a kernel's reach x
/// is small (about 0.01 in the flume at dx = 0.02), and the series leaves
/// an error of order x⁴ (1e-6 kg/m³ there, under the densities' f32
/// spacing), without a power per pair. The hydrostatic-corrected density
/// diffusion (Fourtakas et al. 2019) and the hydrostatic-corrected Shepard
/// filter ([`crate::solver::fast::filter`]) take it.
#[derive(Clone, Copy, Default)]
pub(in crate::solver::fast) struct Hydrostatic {
    /// ρ0, ρ0 g / B and the series' coefficients.
    rho0: f32,
    k: f32,
    series: [f32; 3],
}

impl Hydrostatic {
    /// The run's: ρ0, B, γ and the gravity's magnitude.
    #[inline(always)]
    pub(in crate::solver::fast) fn of<X: Real>(c: &Common<X>) -> Hydrostatic {
        let g = c.phys.grx.hypot(c.phys.grz);
        let a = 1.0 / c.phys.gamma;
        Hydrostatic {
            rho0: c.phys.rho0,
            k: c.phys.rho0 * g / c.phys.B,
            series: [a, 0.5 * a * (a - 1.0), a * (a - 1.0) * (a - 2.0) / 6.0],
        }
    }

    /// ρ^H(z_j) - ρ^H(z_i) for `dz` = z_i - z_j (0 for the zero value).
    #[inline(always)]
    pub(in crate::solver::fast) fn difference(&self, dz: f32) -> f32 {
        let [a1, a2, a3] = self.series;
        let x = self.k * dz;
        self.rho0 * (x * (a1 + x * (a2 + x * a3)))
    }
}

impl Delta {
    pub(in crate::solver::fast) fn of<X: Real>(
        d: crate::solver::numerics::DensityDiffusion,
        c: &Common<X>,
    ) -> Option<Delta> {
        (d.delta > 0.0).then(|| Delta {
            dhc: d.delta * c.kern.h * c.phys.cs0,
            eta2: 0.01 * c.kern.h * c.kern.h,
            hydro: if d.hydrostatic {
                Hydrostatic::of(c)
            } else {
                Hydrostatic::default()
            },
        })
    }

    /// The pair's additions to the continuity sums of i and j; `e` holds
    /// x_i - x_j and r², `fr` is ∇_i W.
    #[inline(always)]
    pub(super) fn terms<X: Real>(
        &self,
        c: &Common<X>,
        i: usize,
        j: usize,
        e: &Near<X>,
        fr: (f32, f32),
    ) -> (f32, f32) {
        self.terms_of(
            e,
            [c.part.rhop[i], c.part.rhop[j]],
            [c.part.pm[i], c.part.pm[j]],
            fr,
        )
    }

    /// [`Delta::terms_of`] of a batch's pair: its distance vector and r²,
    /// the two sides' densities and masses, ∇_i W.
    #[inline(always)]
    pub(in crate::solver::fast) fn batch_terms<X: Real>(
        &self,
        (drx, drz, rr2): (X, X, f32),
        rho: [f32; 2],
        pm: [f32; 2],
        fr: (f32, f32),
    ) -> (f32, f32) {
        let e = Near {
            b: 0,
            j: 0,
            drx,
            drz,
            rr2,
        };
        self.terms_of(&e, rho, pm, fr)
    }

    /// [`Delta::terms`] from the densities and masses of i and j.
    #[inline(always)]
    pub(in crate::solver::fast) fn terms_of<X: Real>(
        &self,
        e: &Near<X>,
        [ri, rj]: [f32; 2],
        [pmi, pmj]: [f32; 2],
        fr: (f32, f32),
    ) -> (f32, f32) {
        let (drx, drz) = (e.drx.r4(), e.drz.r4());
        let mut d = rj - ri;
        // ρ^H_j - ρ^H_i ([`Hydrostatic`]); without the hydrostatic form
        // it is 0 (d - 0 = d exactly).
        d -= self.hydro.difference(drz);
        // (x_j - x_i)·∇_i W ≥ 0
        let q = -(drx * fr.0 + drz * fr.1) / (e.rr2 + self.eta2);
        let t = self.dhc * 2.0 * d * q;
        (t * pmj / rj, -t * pmi / ri)
    }
}
