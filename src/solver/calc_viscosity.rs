//! The viscous pair terms: viscosity_artificial_2D, viscosity_laminar_2D,
//! viscosity_laminar+SPS_2D. Each adds its force to ax/az of both particles
//! and returns (term2i, term2j) for the thermal-energy equation.
#![allow(non_snake_case)]

use super::common::Common;
use super::real::Real;

/// The corrected kernel gradients of a pair (COMMON /KGC/ frxi..frzj).
#[derive(Debug, Clone, Copy)]
pub struct Grad {
    pub frxi: f32,
    pub frzi: f32,
    pub frxj: f32,
    pub frzj: f32,
}

/// The pair quantities the viscosity routines receive as arguments.
#[derive(Debug, Clone, Copy)]
pub struct ViscArgs<X: Real> {
    pub dot: f32,
    pub drx: X,
    pub drz: X,
    pub dux: f32,
    pub duz: f32,
    pub rr2: f32,
    pub cbar: f32,
    pub robar: f32,
    pub one_over_rhobar: f32,
}

/// A viscosity model.
pub trait Viscosity {
    /// The pair term for particles i and j.
    fn viscosity<X: Real>(
        c: &mut Common<X>,
        a: &ViscArgs<X>,
        i: usize,
        j: usize,
        g: &Grad,
    ) -> (f32, f32);
}

/// Port of viscosity_artificial_2D (Monaghan 1994).
pub struct Artificial;
impl Viscosity for Artificial {
    #[inline(always)]
    fn viscosity<X: Real>(
        c: &mut Common<X>,
        a: &ViscArgs<X>,
        i: usize,
        j: usize,
        g: &Grad,
    ) -> (f32, f32) {
        let pi_visc = if a.dot <= 0.0 {
            let amubar = c.h * a.dot / (a.rr2 + c.eta2);
            -c.viscos_val * a.cbar * amubar / a.robar
        } else {
            0.0
        };
        c.ax[i] -= c.pm[j] * pi_visc * g.frxi;
        c.az[i] -= c.pm[j] * pi_visc * g.frzi;
        c.ax[j] += c.pm[i] * pi_visc * g.frxj;
        c.az[j] += c.pm[i] * pi_visc * g.frzj;
        let term2i = 0.5 * pi_visc * (g.frxi * a.dux + g.frzi * a.duz);
        let term2j = 0.5 * pi_visc * (g.frxj * a.dux + g.frzj * a.duz);
        (term2i, term2j)
    }
}

/// The laminar part shared by the laminar and SPS routines.
#[inline(always)]
fn laminar_temps<X: Real>(c: &Common<X>, a: &ViscArgs<X>, g: &Grad) -> (f32, f32) {
    let den = X::w(a.rr2 + c.eta2);
    let k = 2.0 * c.viscos_val * a.one_over_rhobar;
    let tempi = (X::w(k) * ((a.drx * X::w(g.frxi) + a.drz * X::w(g.frzi)) / den)).r4();
    let tempj = (X::w(k) * ((a.drx * X::w(g.frxj) + a.drz * X::w(g.frzj)) / den)).r4();
    (tempi, tempj)
}

/// Port of viscosity_laminar_2D.
pub struct Laminar;
impl Viscosity for Laminar {
    #[inline(always)]
    fn viscosity<X: Real>(
        c: &mut Common<X>,
        a: &ViscArgs<X>,
        i: usize,
        j: usize,
        g: &Grad,
    ) -> (f32, f32) {
        let (tempi, tempj) = laminar_temps(c, a, g);
        c.ax[i] += c.pm[j] * tempi * a.dux;
        c.az[i] += c.pm[j] * tempi * a.duz;
        c.ax[j] -= c.pm[i] * tempj * a.dux;
        c.az[j] -= c.pm[i] * tempj * a.duz;
        let term2i = -0.5 * tempi * (a.dux * a.dux + a.duz * a.duz);
        let term2j = -0.5 * tempj * (a.dux * a.dux + a.duz * a.duz);
        (term2i, term2j)
    }
}

/// Port of viscosity_laminar+SPS_2D.
pub struct LaminarSps;
impl Viscosity for LaminarSps {
    #[inline(always)]
    fn viscosity<X: Real>(
        c: &mut Common<X>,
        a: &ViscArgs<X>,
        i: usize,
        j: usize,
        g: &Grad,
    ) -> (f32, f32) {
        let tau_xx_c = c.tau_xx_uno_rho2[i] + c.tau_xx_uno_rho2[j];
        let tau_xz_c = c.tau_xz_uno_rho2[i] + c.tau_xz_uno_rho2[j];
        let tau_zz_c = c.tau_zz_uno_rho2[i] + c.tau_zz_uno_rho2[j];
        c.ax[i] += c.pm[j] * (tau_xx_c * g.frxi + tau_xz_c * g.frzi);
        c.az[i] += c.pm[j] * (tau_xz_c * g.frxi + tau_zz_c * g.frzi);
        c.ax[j] -= c.pm[i] * (tau_xx_c * g.frxj + tau_xz_c * g.frzj);
        c.az[j] -= c.pm[i] * (tau_xz_c * g.frxj + tau_zz_c * g.frzj);

        let (tempi, tempj) = laminar_temps(c, a, g);
        c.ax[i] += c.pm[j] * tempi * a.dux;
        c.az[i] += c.pm[j] * tempi * a.duz;
        c.ax[j] -= c.pm[i] * tempj * a.dux;
        c.az[j] -= c.pm[i] * tempj * a.duz;

        let term2i = -0.5 * tempi * (a.dux * a.dux + a.duz * a.duz)
            - 0.5
                * (a.dux * (tau_xx_c * g.frxi + tau_xz_c * g.frzi)
                    + a.duz * (tau_xz_c * g.frxi + tau_zz_c * g.frzi));
        let term2j = -0.5 * tempj * (a.dux * a.dux + a.duz * a.duz)
            - 0.5
                * (a.dux * (tau_xx_c * g.frxj + tau_xz_c * g.frzj)
                    + a.duz * (tau_xz_c * g.frxj + tau_zz_c * g.frzj));
        (term2i, term2j)
    }
}

/// Run `$body` with the type alias `$V` bound to the viscosity type chosen
/// by `$kind` (a [`super::parameters::ViscosityKind`]).
#[macro_export]
macro_rules! with_viscosity {
    ($kind:expr, $V:ident => $body:expr) => {
        match $kind {
            $crate::solver::parameters::ViscosityKind::Artificial => {
                type $V = $crate::solver::calc_viscosity::Artificial;
                $body
            }
            $crate::solver::parameters::ViscosityKind::Laminar => {
                type $V = $crate::solver::calc_viscosity::Laminar;
                $body
            }
            $crate::solver::parameters::ViscosityKind::LaminarSps => {
                type $V = $crate::solver::calc_viscosity::LaminarSps;
                $body
            }
        }
    };
}
