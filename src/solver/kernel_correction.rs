//! Kernel corrections: the pair part (kernel_correction_NC/KC/KGC_2D) and
//! the `ac` drivers of the corrected variants (ac_KC_2D, ac_KGC_2D with its
//! pre-sweep pre_self_KGC_2D / pre_celij_KGC_2D).
//!
//! KC (kernel correction) normalises the XSPH term by the Shepard sum of
//! the kernel; KGC (kernel gradient correction) multiplies each particle's
//! kernel gradient by the inverse of its matrix M = -sum V_j grad W (x)
//! r_ij.
#![allow(non_snake_case)]

use super::calc_viscosity::Grad;
use super::common::Common;
use super::kernels::Kernel;
use super::parameters::KernelCorrection;
use super::particle_interaction::{celij_loop, cell_sweep, self_loop, CellPairs, Ibox};
use super::real::Real;
use super::Sph;
use crate::error::Result;

/// The `kernel_correction(i,j)` routine the pair routines call after the
/// kernel: the gradients used for i and for j.
pub trait Correction {
    fn kernel_correction<X: Real>(
        c: &mut Common<X>,
        i: usize,
        j: usize,
        Wab: f32,
        frx: f32,
        frz: f32,
    ) -> Grad;
}

/// Port of kernel_correction_NC_2D: the plain gradient for both.
pub struct Nc;
impl Correction for Nc {
    #[inline(always)]
    fn kernel_correction<X: Real>(
        _c: &mut Common<X>,
        _i: usize,
        _j: usize,
        _Wab: f32,
        frx: f32,
        frz: f32,
    ) -> Grad {
        Grad {
            frxi: frx,
            frzi: frz,
            frxj: frx,
            frzj: frz,
        }
    }
}

/// Port of kernel_correction_KC_2D: the plain gradient, and the Shepard
/// sums of the fluid neighbours (sum_wab, rhop_sum) on the way.
pub struct Kc;
impl Correction for Kc {
    #[inline(always)]
    fn kernel_correction<X: Real>(
        c: &mut Common<X>,
        i: usize,
        j: usize,
        Wab: f32,
        frx: f32,
        frz: f32,
    ) -> Grad {
        let nb = c.nb as usize;
        if j > nb {
            let V_j = c.pVol[j];
            c.sum_wab[i] += Wab * V_j;
            c.rhop_sum[i] += c.pm[j] * Wab;
        }
        if i > nb {
            let V_i = c.pVol[i];
            c.sum_wab[j] += Wab * V_i;
            c.rhop_sum[j] += c.pm[i] * Wab;
        }
        Grad {
            frxi: frx,
            frzi: frz,
            frxj: frx,
            frzj: frz,
        }
    }
}

/// Port of kernel_correction_KGC_2D: each particle's gradient times its
/// correction matrix L (aL_a11..aL_a22; zero for particles whose L the
/// sweep never set, as in the original).
pub struct Kgc;
impl Correction for Kgc {
    #[inline(always)]
    fn kernel_correction<X: Real>(
        c: &mut Common<X>,
        i: usize,
        j: usize,
        _Wab: f32,
        frx: f32,
        frz: f32,
    ) -> Grad {
        Grad {
            frxi: c.aL_a11[i] * frx + c.aL_a12[i] * frz,
            frzi: c.aL_a21[i] * frx + c.aL_a22[i] * frz,
            frxj: c.aL_a11[j] * frx + c.aL_a12[j] * frz,
            frzj: c.aL_a21[j] * frx + c.aL_a22[j] * frz,
        }
    }
}

/// `call kernel_correction(i,j)` for the correction chosen at run time.
#[inline(always)]
pub fn kernel_correction<X: Real>(
    c: &mut Common<X>,
    corr: KernelCorrection,
    i: usize,
    j: usize,
    Wab: f32,
    frx: f32,
    frz: f32,
) -> Grad {
    match corr {
        KernelCorrection::None => Nc::kernel_correction(c, i, j, Wab, frx, frz),
        KernelCorrection::Kc => Kc::kernel_correction(c, i, j, Wab, frx, frz),
        KernelCorrection::Kgc => Kgc::kernel_correction(c, i, j, Wab, frx, frz),
    }
}

/// `call kernel_correction(i,j)` for the routine i_kernelcorrection
/// selects (the dynamic-boundary pair routines use this form).
#[inline(always)]
pub fn kernel_correction_of<X: Real>(
    c: &mut Common<X>,
    i: usize,
    j: usize,
    Wab: f32,
    frx: f32,
    frz: f32,
) -> Grad {
    match c.i_kernelcorrection {
        1 => Kc::kernel_correction(c, i, j, Wab, frx, frz),
        2 => Kgc::kernel_correction(c, i, j, Wab, frx, frz),
        _ => Nc::kernel_correction(c, i, j, Wab, frx, frz),
    }
}

/// Run `$body` with the type alias `$C` bound to the correction type chosen
/// by `$kind` (a [`super::parameters::KernelCorrection`]).
#[macro_export]
macro_rules! with_correction {
    ($kind:expr, $C:ident => $body:expr) => {
        match $kind {
            $crate::solver::parameters::KernelCorrection::None => {
                type $C = $crate::solver::kernel_correction::Nc;
                $body
            }
            $crate::solver::parameters::KernelCorrection::Kc => {
                type $C = $crate::solver::kernel_correction::Kc;
                $body
            }
            $crate::solver::parameters::KernelCorrection::Kgc => {
                type $C = $crate::solver::kernel_correction::Kgc;
                $body
            }
        }
    };
}

/// The M-matrix terms of one pair (the body of pre_self/pre_celij_KGC).
#[inline(always)]
fn kgc_pair<X: Real, K: Kernel>(c: &mut Common<X>, i: usize, j: usize, drx: X, drz: X, rr2: f32) {
    let (_Wab, frx, frz) = K::kernel(c, drx, drz, rr2);
    let V_j = c.pVol[j];
    let frxh = V_j * frx;
    let frzh = V_j * frz;
    c.aM_a11[i] = (X::w(c.aM_a11[i]) - X::w(frxh) * drx).r4();
    c.aM_a12[i] = (X::w(c.aM_a12[i]) - X::w(frxh) * drz).r4();
    c.aM_a21[i] = (X::w(c.aM_a21[i]) - X::w(frzh) * drx).r4();
    c.aM_a22[i] = (X::w(c.aM_a22[i]) - X::w(frzh) * drz).r4();
    let V_i = c.pVol[i];
    let frxh = V_i * frx;
    let frzh = V_i * frz;
    c.aM_a11[j] = (X::w(c.aM_a11[j]) - X::w(frxh) * drx).r4();
    c.aM_a12[j] = (X::w(c.aM_a12[j]) - X::w(frxh) * drz).r4();
    c.aM_a21[j] = (X::w(c.aM_a21[j]) - X::w(frzh) * drx).r4();
    c.aM_a22[j] = (X::w(c.aM_a22[j]) - X::w(frzh) * drz).r4();
}

/// pre_celij_KGC / pre_self_KGC for the shared sweep.
struct KgcPairs<K>(std::marker::PhantomData<K>);

impl<X: Real, K: Kernel> CellPairs<X> for KgcPairs<K> {
    /// Port of pre_celij_KGC_2D.
    #[inline(always)]
    fn celij(
        &mut self,
        c: &mut Common<X>,
        ibox: &Ibox,
        j1: i32,
        j2: i32,
        kind_p1: i32,
        ini_kind_p2: i32,
        lx2: i32,
    ) {
        celij_loop(c, ibox, j1, j2, kind_p1, ini_kind_p2, lx2, kgc_pair::<X, K>);
    }

    /// Port of pre_self_KGC_2D.
    #[inline(always)]
    fn self_(&mut self, c: &mut Common<X>, ibox: &Ibox, j1: i32, kind_p1: i32, ini_kind_p2: i32) {
        self_loop(c, ibox, j1, kind_p1, ini_kind_p2, kgc_pair::<X, K>);
    }
}

impl<X: Real> Sph<X> {
    /// Port of ac_KC_2D: ac_main, then the XSPH velocity divided by the
    /// Shepard sum (with the particle's own contribution).
    pub fn ac_KC(&mut self) -> Result<()> {
        self.ac_main()?;
        let c = &mut self.c;
        for i in c.nbp1 as usize..=c.np as usize {
            c.sum_wab[i] += c.adh * c.pm[i] / c.rhop[i];
            let one_over_sum_wab = if c.sum_wab[i] < 0.1 {
                1.0
            } else {
                1.0 / c.sum_wab[i]
            };
            c.xcor[i] = c.eps * c.ux[i] * one_over_sum_wab;
            c.zcor[i] = c.eps * c.wx[i] * one_over_sum_wab;
        }
        Ok(())
    }

    /// Port of ac_KGC_2D: the correction matrices of all fluid particles
    /// from a pre-sweep, then ac_main with the corrected gradients.
    pub fn ac_KGC(&mut self) -> Result<()> {
        let c = &mut self.c;
        for i in c.nstart.max(1) as usize..=c.np as usize {
            c.aM_a11[i] = 0.0;
            c.aM_a12[i] = 0.0;
            c.aM_a21[i] = 0.0;
            c.aM_a22[i] = 0.0;
            c.aL_a11[i] = 0.0;
            c.aL_a12[i] = 0.0;
            c.aL_a21[i] = 0.0;
            c.aL_a22[i] = 0.0;
        }
        let ibox = std::mem::take(&mut self.c.ibox);
        crate::with_kernel!(self.opt.kernel, K => {
            cell_sweep(&mut self.c, &ibox, &mut KgcPairs::<K>(Default::default()));
        });
        self.c.ibox = ibox;

        let c = &mut self.c;
        let nb = c.nb as usize;
        for i in c.nstart.max(1) as usize..=c.np as usize {
            let mut corrected = false;
            if i > nb && c.iflag[i] > 0 {
                c.aM_a12[i] = 0.5 * (c.aM_a12[i] + c.aM_a21[i]);
                c.aM_a21[i] = c.aM_a12[i];
                let detM = c.aM_a11[i] * c.aM_a22[i] - c.aM_a12[i] * c.aM_a21[i];
                if detM.abs() > 0.01 && c.aM_a11[i].abs() > 0.25 && c.aM_a22[i].abs() > 0.25 {
                    let one_over_detM = 1.0 / detM;
                    c.aL_a11[i] = c.aM_a22[i] * one_over_detM;
                    c.aL_a22[i] = c.aM_a11[i] * one_over_detM;
                    c.aL_a12[i] = -c.aM_a12[i] * one_over_detM;
                    c.aL_a21[i] = -c.aM_a21[i] * one_over_detM;
                    corrected = true;
                }
            }
            if !corrected {
                c.aL_a11[i] = 1.0;
                c.aL_a12[i] = 0.0;
                c.aL_a21[i] = 0.0;
                c.aL_a22[i] = 1.0;
            }
        }
        self.ac_main()
    }
}
