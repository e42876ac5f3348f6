//! Kernel corrections: the `ac` drivers of the corrected variants (ac_KC_2D,
//! ac_KGC_2D with its pre-sweep pre_self_KGC_2D / pre_celij_KGC_2D). The
//! per-pair part (kernel_correction_NC/KC/KGC_2D) sits with the pair bodies
//! in [`super::particle_interaction::correction`].
//!
//! KC (kernel correction) normalises the XSPH term by the Shepard sum of
//! the kernel; KGC (kernel gradient correction) multiplies each particle's
//! kernel gradient by the inverse of its matrix M = -sum V_j grad W (x)
//! r_ij.

use super::common::Common;
use super::kernels::Kernel;
use super::real::Real;
use super::sweep::{terms, Kinds, Pair, PairKey, PairTerms};
use super::Sph;
use crate::accumulators;
use crate::error::Result;

/// The M-matrix terms of one pair (the body of pre_self/pre_celij_KGC):
/// for i and for j, the products subtracted from a11, a12, a21, a22 (in
/// REAL(kind_XZ), the sums rounded back to REAL(4)).
struct KgcTerms<K>(std::marker::PhantomData<K>);

accumulators!(
    /// The M matrices, summed by the KGC pre-sweep.
    KgcAcc { kern.aM_a11, kern.aM_a12, kern.aM_a21, kern.aM_a22 }
);

impl<X: Real, K: Kernel> PairTerms<X> for KgcTerms<K> {
    type T = [[X; 4]; 2];
    type Acc = KgcAcc;
    type G = ();

    fn take(&self, c: &mut Common<X>) -> KgcAcc {
        KgcAcc::take(c)
    }
    fn restore(&self, c: &mut Common<X>, acc: KgcAcc) {
        acc.restore(c)
    }
    fn new_global(&self) {}

    #[inline(always)]
    fn compute(&self, c: &Common<X>, p: &Pair<X>) -> [[X; 4]; 2] {
        let (i, j) = (p.i as usize, p.j as usize);
        let (drx, drz) = (p.drx, p.drz);
        let (_Wab, frx, frz) = K::kernel(c, drx, drz, p.rr2);
        let side = |V: f32| {
            let frxh = V * frx;
            let frzh = V * frz;
            [
                X::w(frxh) * drx,
                X::w(frxh) * drz,
                X::w(frzh) * drx,
                X::w(frzh) * drz,
            ]
        };
        [side(c.filter.pVol[j]), side(c.filter.pVol[i])]
    }

    #[inline(always)]
    unsafe fn apply_i(&self, a: &KgcAcc, p: &Pair<X>, t: &[[X; 4]; 2]) {
        kgc_add(a, p.i as usize, &t[0]);
    }
    #[inline(always)]
    unsafe fn apply_j(&self, a: &KgcAcc, p: &Pair<X>, t: &[[X; 4]; 2]) {
        kgc_add(a, p.j as usize, &t[1]);
    }
    fn global(&self, _g: &mut (), _k: PairKey, _p: &Pair<X>, _t: &[[X; 4]; 2]) {}
    fn finish(&self, _c: &mut Common<X>, _gs: Vec<()>) {}
}

/// Subtract one side's terms from particle k's M.
///
/// # Safety
/// The caller owns index k (see [`PairTerms::apply_i`]).
#[inline(always)]
unsafe fn kgc_add<X: Real>(a: &KgcAcc, k: usize, t: &[X; 4]) {
    for (m, tv) in [&a.aM_a11, &a.aM_a12, &a.aM_a21, &a.aM_a22]
        .into_iter()
        .zip(t)
    {
        let v = m.at(k);
        *v = (X::w(*v) - *tv).r4();
    }
}

impl<X: Real> Sph<X> {
    /// Port of ac_KC_2D: ac_main, then the XSPH velocity divided by the
    /// Shepard sum (with the particle's own contribution).
    pub fn ac_KC(&mut self) -> Result<()> {
        self.ac_main()?;
        let c = &mut self.c;
        for i in c.phys.nbp1 as usize..=c.phys.np as usize {
            c.kern.sum_wab[i] += c.filter.adh * c.part.pm[i] / c.part.rhop[i];
            let one_over_sum_wab = if c.kern.sum_wab[i] < 0.1 {
                1.0
            } else {
                1.0 / c.kern.sum_wab[i]
            };
            c.phys.xcor[i] = c.phys.eps * c.part.ux[i] * one_over_sum_wab;
            c.phys.zcor[i] = c.phys.eps * c.part.wx[i] * one_over_sum_wab;
        }
        Ok(())
    }

    /// Port of ac_KGC_2D: the correction matrices of all fluid particles
    /// from a pre-sweep, then ac_main with the corrected gradients.
    pub fn ac_KGC(&mut self) -> Result<()> {
        let c = &mut self.c;
        for i in c.bp.nstart.max(1) as usize..=c.phys.np as usize {
            c.kern.aM_a11[i] = 0.0;
            c.kern.aM_a12[i] = 0.0;
            c.kern.aM_a21[i] = 0.0;
            c.kern.aM_a22[i] = 0.0;
            c.kern.aL_a11[i] = 0.0;
            c.kern.aL_a12[i] = 0.0;
            c.kern.aL_a21[i] = 0.0;
            c.kern.aL_a22[i] = 0.0;
        }
        crate::with_kernel!(self.opt.kernel, K => {
            terms(&mut self.c, Kinds::default(), &KgcTerms::<K>(Default::default()), &self.par);
        });

        let c = &mut self.c;
        let nb = c.phys.nb as usize;
        for i in c.bp.nstart.max(1) as usize..=c.phys.np as usize {
            let mut corrected = false;
            if i > nb && c.cells.iflag[i] > 0 {
                c.kern.aM_a12[i] = 0.5 * (c.kern.aM_a12[i] + c.kern.aM_a21[i]);
                c.kern.aM_a21[i] = c.kern.aM_a12[i];
                let detM =
                    c.kern.aM_a11[i] * c.kern.aM_a22[i] - c.kern.aM_a12[i] * c.kern.aM_a21[i];
                if detM.abs() > 0.01
                    && c.kern.aM_a11[i].abs() > 0.25
                    && c.kern.aM_a22[i].abs() > 0.25
                {
                    let one_over_detM = 1.0 / detM;
                    c.kern.aL_a11[i] = c.kern.aM_a22[i] * one_over_detM;
                    c.kern.aL_a22[i] = c.kern.aM_a11[i] * one_over_detM;
                    c.kern.aL_a12[i] = -c.kern.aM_a12[i] * one_over_detM;
                    c.kern.aL_a21[i] = -c.kern.aM_a21[i] * one_over_detM;
                    corrected = true;
                }
            }
            if !corrected {
                c.kern.aL_a11[i] = 1.0;
                c.kern.aL_a12[i] = 0.0;
                c.kern.aL_a21[i] = 0.0;
                c.kern.aL_a22[i] = 1.0;
            }
        }
        self.ac_main()
    }
}
