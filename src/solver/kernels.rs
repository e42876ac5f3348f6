//! The smoothing kernels (kernel_gaussian/quadratic/cubic/wendland5_2D).
//!
//! Each kernel is a zero-sized type; `kernel` returns the COMMON values it
//! sets: (Wab, frx, frz), from W and the gradient's factor (`w_fac`) and
//! [`gradient`]. The pair loops take [`AnyKernel`], which picks the run's
//! kernel pair by pair (one compiled copy of each loop); fast mode's
//! vectorised terms take the kernel's own type (`with_kernel_static!`).

use super::common::Common;
use super::real::Real;

/// A smoothing kernel.
pub trait Kernel: Send + Sync {
    /// The `index_tensile` value the kernel routine sets (1: the pair
    /// routines add Monaghan's tensile correction).
    fn tensile<X: Real>(c: &Common<X>) -> bool;
    /// W(r) and the gradient's factor `fac` (grad W = fac (drx, drz)) for
    /// r^2 = rr2: the kernel routine up to its last two products.
    fn w_fac<X: Real>(c: &Common<X>, rr2: f32) -> (f32, f32);
    /// [`Kernel::w_fac`] with the same operations and without a branch
    /// (each branch computed, the one the test picks selected), for fast
    /// mode's loops on vector lanes.
    #[inline(always)]
    fn w_fac_lanes<X: Real>(c: &Common<X>, rr2: f32) -> (f32, f32) {
        Self::w_fac(c, rr2)
    }
    /// W(r) and grad W for the pair vector (drx, drz) with r^2 = rr2.
    #[inline(always)]
    fn kernel<X: Real>(c: &Common<X>, drx: X, drz: X, rr2: f32) -> (f32, f32, f32) {
        let (Wab, fac) = Self::w_fac(c, rr2);
        let (frx, frz) = gradient(fac, drx, drz);
        (Wab, frx, frz)
    }
}

/// The kernel routines' last step: grad W = fac (drx, drz), each product
/// in the positions' precision and rounded to REAL(4).
#[inline(always)]
pub fn gradient<X: Real>(fac: f32, drx: X, drz: X) -> (f32, f32) {
    ((X::w(fac) * drx).r4(), (X::w(fac) * drz).r4())
}

/// `K` with [`Kernel::w_fac_lanes`] as its kernel.
pub struct Lanes<K>(std::marker::PhantomData<K>);
impl<K: Kernel> Kernel for Lanes<K> {
    #[inline(always)]
    fn tensile<X: Real>(c: &Common<X>) -> bool {
        K::tensile(c)
    }
    #[inline(always)]
    fn w_fac<X: Real>(c: &Common<X>, rr2: f32) -> (f32, f32) {
        K::w_fac_lanes(c, rr2)
    }
}

/// Port of kernel_gaussian_2D.
pub struct Gaussian;
impl Kernel for Gaussian {
    #[inline(always)]
    fn tensile<X: Real>(_c: &Common<X>) -> bool {
        true
    }
    #[inline(always)]
    fn w_fac<X: Real>(c: &Common<X>, rr2: f32) -> (f32, f32) {
        let gauss = 1.0f32;
        let gauss2 = gauss * gauss;
        let rad = rr2.sqrt();
        let qq = rad / c.kern.h;
        let Wab = c.kern.a2 * (-qq * qq / gauss2).exp();
        let fac = c.kern.f1 * qq * (-qq * qq / gauss2).exp() / rad;
        (Wab, fac)
    }
}

/// Port of kernel_quadratic_2D.
pub struct Quadratic;
impl Kernel for Quadratic {
    #[inline(always)]
    fn tensile<X: Real>(_c: &Common<X>) -> bool {
        false
    }
    #[inline(always)]
    fn w_fac<X: Real>(c: &Common<X>, rr2: f32) -> (f32, f32) {
        let rad = rr2.sqrt();
        let qq = rad / c.kern.h;
        let Wab = c.kern.b1 * (0.25 * qq * qq - qq + 1.0);
        let fac = c.kern.e1 * (0.5 * qq - 1.0) / rad;
        (Wab, fac)
    }
}

/// Port of kernel_cubic_2D.
pub struct Cubic;
impl Kernel for Cubic {
    #[inline(always)]
    fn tensile<X: Real>(_c: &Common<X>) -> bool {
        true
    }
    #[inline(always)]
    fn w_fac<X: Real>(c: &Common<X>, rr2: f32) -> (f32, f32) {
        let rad = rr2.sqrt();
        let qq = rad / c.kern.h;
        if rr2 > c.kern.h2 {
            let tmq = 2.0 - qq;
            let tm2 = tmq * tmq;
            let tm3 = tm2 * tmq;
            (c.kern.a24 * tm3, c.kern.c2 * tm2 / rad)
        } else {
            let q2 = qq * qq;
            let q3 = q2 * qq;
            (
                c.kern.a2 * (1.0 - 1.5 * q2 + 0.75 * q3),
                (c.kern.c1 * qq + c.kern.d1 * q2) / rad,
            )
        }
    }
    #[inline(always)]
    fn w_fac_lanes<X: Real>(c: &Common<X>, rr2: f32) -> (f32, f32) {
        let rad = rr2.sqrt();
        let qq = rad / c.kern.h;
        let tmq = 2.0 - qq;
        let tm2 = tmq * tmq;
        let tm3 = tm2 * tmq;
        let q2 = qq * qq;
        let q3 = q2 * qq;
        let outer = rr2 > c.kern.h2;
        let Wab = if outer {
            c.kern.a24 * tm3
        } else {
            c.kern.a2 * (1.0 - 1.5 * q2 + 0.75 * q3)
        };
        let fac = if outer {
            c.kern.c2 * tm2 / rad
        } else {
            (c.kern.c1 * qq + c.kern.d1 * q2) / rad
        };
        (Wab, fac)
    }
}

/// Port of kernel_wendland5_2D.
pub struct Wendland5;
impl Kernel for Wendland5 {
    #[inline(always)]
    fn tensile<X: Real>(_c: &Common<X>) -> bool {
        false
    }
    #[inline(always)]
    fn w_fac<X: Real>(c: &Common<X>, rr2: f32) -> (f32, f32) {
        let rad = rr2.sqrt();
        let qq = rad / c.kern.h;
        let wqq = 2.0 * qq + 1.0;
        let wqq1 = 1.0 - 0.5 * qq;
        let wqq2 = wqq1 * wqq1;
        let wqq3 = wqq2 * wqq1;
        let wqq4 = wqq3 * wqq1;
        let Wab = c.kern.Awen * wqq * wqq4;
        let fac = c.kern.Bwen * qq * wqq3 / rad;
        (Wab, fac)
    }
}

/// The kernel the run chose (`i_kernel` of the state), picked pair by pair:
/// the pair loops are compiled once for all four kernels instead of once
/// per kernel, which takes most of the optimised build's time off those
/// loops, for one well-predicted branch per pair. The operations of each
/// kernel are those of its own type, so the bits are the same.
pub struct AnyKernel;
impl Kernel for AnyKernel {
    #[inline(always)]
    fn tensile<X: Real>(c: &Common<X>) -> bool {
        match c.phys.i_kernel {
            1 => Gaussian::tensile(c),
            2 => Quadratic::tensile(c),
            3 => Cubic::tensile(c),
            _ => Wendland5::tensile(c),
        }
    }
    #[inline(always)]
    fn w_fac<X: Real>(c: &Common<X>, rr2: f32) -> (f32, f32) {
        // i_kernel is one of 1, 2, 3, 5 (Options::new refuses the others).
        match c.phys.i_kernel {
            1 => Gaussian::w_fac(c, rr2),
            2 => Quadratic::w_fac(c, rr2),
            3 => Cubic::w_fac(c, rr2),
            _ => Wendland5::w_fac(c, rr2),
        }
    }
}

/// Run `$body` with the type alias `$K` bound to [`AnyKernel`] (`$kind`,
/// a [`super::parameters::KernelKind`], is the run's choice, which
/// AnyKernel reads from the state): one compiled copy of the body.
#[macro_export]
macro_rules! with_kernel {
    ($kind:expr, $K:ident => $body:expr) => {{
        let _ = $kind;
        type $K = $crate::solver::kernels::AnyKernel;
        $body
    }};
}

/// Run `$body` with the type alias `$K` bound to the kernel type chosen by
/// `$kind` (a [`super::parameters::KernelKind`]): one compiled copy per
/// kernel, for the loops that run on vector lanes (fast mode's batched
/// terms), where a choice per pair would stop the vectorisation.
#[macro_export]
macro_rules! with_kernel_static {
    ($kind:expr, $K:ident => $body:expr) => {
        match $kind {
            $crate::solver::parameters::KernelKind::Gaussian => {
                type $K = $crate::solver::kernels::Gaussian;
                $body
            }
            $crate::solver::parameters::KernelKind::Quadratic => {
                type $K = $crate::solver::kernels::Quadratic;
                $body
            }
            $crate::solver::parameters::KernelKind::Cubic => {
                type $K = $crate::solver::kernels::Cubic;
                $body
            }
            $crate::solver::parameters::KernelKind::Wendland5 => {
                type $K = $crate::solver::kernels::Wendland5;
                $body
            }
        }
    };
}
