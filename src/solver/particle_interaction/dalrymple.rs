//! The pair routines of the dynamic boundary (Dalrymple & Knio 2001):
//! self_BC_Dalrymple_2D, celij_BC_Dalrymple_2D and their floating-body
//! forms self/celij_BC_Dalrymple_FloatingBodies_2D, which share one pair
//! body ([`DalrympleTerms`]) in the two-phase form of
//! [`crate::solver::sweep`].
//!
//! The self and celij routines of the original have the same body; the
//! floating-body forms also pair boundary particles with each other
//! ([`crate::solver::sweep::Kinds`]) and apply the pressure force only to
//! fluid particles and, mass-weighted, to floating ones.

use super::monaghan::pressure_term;
use super::{pair_start_terms, AcGlobal, SphAcc};
use crate::solver::calc_viscosity::Viscosity;
use crate::solver::calculations::{velocity_gradients_terms, vorticity_terms};
use crate::solver::common::Common;
use crate::solver::kernels::Kernel;
use crate::solver::parameters::KernelCorrection;
use crate::solver::real::Real;
use crate::solver::sweep::{Pair, PairKey, PairTerms};

/// The pair body of self/celij_BC_Dalrymple(_FloatingBodies): momentum,
/// energy, continuity and XSPH terms of particles i and j. `fb` selects the
/// floating-body form of the pressure force.
pub struct DalrympleTerms<K, V> {
    pub corr: KernelCorrection,
    pub fb: bool,
    pub _t: std::marker::PhantomData<(K, V)>,
}

/// What one pair adds (see [`DalrympleTerms`]); `*_i` to i, `*_j` to j.
#[derive(Clone, Copy)]
pub struct DalrympleT<VT> {
    /// Pressure force (ax, az) taken from i, given to j; absent on the
    /// fixed boundary particles of the floating-body form.
    press_i: Option<(f32, f32)>,
    press_j: Option<(f32, f32)>,
    visc: VT,
    /// The CSPH velocity gradients' terms (zero where the viscosity does
    /// not read them: [`Viscosity::READS_VELOCITY_GRADIENTS`]).
    grad: [[f32; 4]; 2],
    aTE: [f32; 2],
    ar: [f32; 2],
    /// XSPH (ux, wx): taken from i, given to j.
    xsph_i: (f32, f32),
    xsph_j: (f32, f32),
    curl: Option<[f32; 4]>,
    kc: [Option<(f32, f32)>; 2],
    visc_dt: f32,
}

impl<X: Real, K: Kernel, V: Viscosity> PairTerms<X> for DalrympleTerms<K, V> {
    type T = DalrympleT<V::T>;
    type Acc = SphAcc;
    type G = AcGlobal;

    fn take(&self, c: &mut Common<X>) -> SphAcc {
        SphAcc::take(c)
    }
    fn restore(&self, c: &mut Common<X>, acc: SphAcc) {
        acc.restore(c)
    }
    fn new_global(&self) -> AcGlobal {
        AcGlobal::default()
    }

    #[inline(always)]
    fn compute(&self, c: &Common<X>, p: &Pair<X>) -> DalrympleT<V::T> {
        let (i, j) = (p.i as usize, p.j as usize);
        let (drx, drz, rr2) = (p.drx, p.drz, p.rr2);
        let st = pair_start_terms::<X, K>(c, self.corr, i, j, drx, drz, rr2);
        let (dux, duz, Wab, g) = (st.dux, st.duz, st.Wab, st.g);
        let (frxi, frzi, frxj, frzj) = (g.frxi, g.frzi, g.frxj, g.frzj);
        let (one_over_rhobar, kc, visc_dt) = (st.one_over_rhobar, st.kc, st.visc_dt);
        let p_v = pressure_term::<X, K>(c, i, j, Wab);

        let plain_i = (c.part.pm[j] * p_v * frxi, c.part.pm[j] * p_v * frzi);
        let plain_j = (c.part.pm[i] * p_v * frxj, c.part.pm[i] * p_v * frzj);
        let (press_i, press_j) = if self.fb {
            let nb = c.phys.nb as usize;
            let nbfm = c.moving.nbfm as usize;
            let side = |k: usize, plain: (f32, f32), fx: f32, fz: f32, pmo: f32| {
                if k > nb {
                    Some(plain)
                } else if k > nbfm {
                    Some((pmo * p_v * fx * c.part.pm[k], pmo * p_v * fz * c.part.pm[k]))
                } else {
                    None
                }
            };
            (
                side(i, plain_i, frxi, frzi, c.part.pm[j]),
                side(j, plain_j, frxj, frzj, c.part.pm[i]),
            )
        } else {
            (Some(plain_i), Some(plain_j))
        };

        let grad = if V::READS_VELOCITY_GRADIENTS {
            velocity_gradients_terms(c, i, j, dux, duz, &g)
        } else {
            [[0.0; 4]; 2]
        };

        let (visc, term2i, term2j) = V::terms(c, &st.visc, i, j, &g);

        let term1i = 0.5 * p_v * (frxi * dux + frzi * duz);
        let term1j = 0.5 * p_v * (frxj * dux + frzj * duz);
        let aTE = [
            c.part.pm[j] * (term1i + term2i),
            c.part.pm[i] * (term1j + term2j),
        ];

        let dot2i = dux * frxi + duz * frzi;
        let dot2j = dux * frxj + duz * frzj;
        let ar = [c.part.pm[j] * dot2i, c.part.pm[i] * dot2j];

        let pmj_Wab_over_rhobar = c.part.pm[j] * Wab * one_over_rhobar;
        let pmi_Wab_over_rhobar = c.part.pm[i] * Wab * one_over_rhobar;

        let nb = c.phys.nb as usize;
        let curl = if c.clock.ipoute == 1 && c.visc.i_vort == 1 && i > nb && j > nb {
            Some(vorticity_terms(c, i, j, dux, duz, &g))
        } else {
            None
        };
        DalrympleT {
            press_i,
            press_j,
            visc,
            grad,
            aTE,
            ar,
            xsph_i: (dux * pmj_Wab_over_rhobar, duz * pmj_Wab_over_rhobar),
            xsph_j: (dux * pmi_Wab_over_rhobar, duz * pmi_Wab_over_rhobar),
            curl,
            kc,
            visc_dt,
        }
    }

    #[inline(always)]
    unsafe fn apply_i(&self, a: &SphAcc, p: &Pair<X>, t: &DalrympleT<V::T>) {
        let i = p.i as usize;
        let (ax, az) = (a.ax.at(i), a.az.at(i));
        if let Some((x, z)) = t.press_i {
            *ax -= x;
            *az -= z;
        }
        if V::READS_VELOCITY_GRADIENTS {
            a.grads(i).sub_velocity(&t.grad[0]);
        }
        V::add_i(ax, az, &t.visc);
        *a.aTE.at(i) += t.aTE[0];
        *a.ar.at(i) += t.ar[0];
        *a.ux.at(i) -= t.xsph_i.0;
        *a.wx.at(i) -= t.xsph_i.1;
        if let Some(cu) = t.curl {
            *a.curl3y_a.at(i) += cu[0];
            *a.curl3y_b.at(i) += cu[1];
        }
        a.add_kc(i, t.kc[0]);
    }

    #[inline(always)]
    unsafe fn apply_j(&self, a: &SphAcc, p: &Pair<X>, t: &DalrympleT<V::T>) {
        let j = p.j as usize;
        let (ax, az) = (a.ax.at(j), a.az.at(j));
        if let Some((x, z)) = t.press_j {
            *ax += x;
            *az += z;
        }
        if V::READS_VELOCITY_GRADIENTS {
            a.grads(j).sub_velocity(&t.grad[1]);
        }
        V::add_j(ax, az, &t.visc);
        *a.aTE.at(j) += t.aTE[1];
        *a.ar.at(j) += t.ar[1];
        *a.ux.at(j) += t.xsph_j.0;
        *a.wx.at(j) += t.xsph_j.1;
        if let Some(cu) = t.curl {
            *a.curl3y_a.at(j) += cu[2];
            *a.curl3y_b.at(j) += cu[3];
        }
        a.add_kc(j, t.kc[1]);
    }

    #[inline(always)]
    fn global(&self, g: &mut AcGlobal, k: PairKey, _p: &Pair<X>, t: &DalrympleT<V::T>) {
        g.add(k, t.visc_dt, &Default::default());
    }

    fn finish(&self, c: &mut Common<X>, gs: Vec<AcGlobal>) {
        AcGlobal::finish(c, gs)
    }
}
