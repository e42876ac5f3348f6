//! The viscous pair terms: viscosity_artificial_2D, viscosity_laminar_2D,
//! viscosity_laminar+SPS_2D. Each gives its force on both particles (added
//! to ax/az in the original's order) and (term2i, term2j) for the
//! thermal-energy equation.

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
    /// The masses pm(i) and pm(j).
    pub pmi: f32,
    pub pmj: f32,
}

/// A viscosity model, in two parts: the pair's terms from the state
/// (`terms`), and how they are added to ax/az of i and of j (`add_i`,
/// `add_j`, in the original's statement order for each particle).
pub trait Viscosity: Send + Sync {
    /// The force terms of one pair.
    type T: Copy + Send + Sync + 'static;
    /// Whether a run with this viscosity reads the CSPH velocity gradients
    /// the pair sweeps sum (the SPS stresses of correct_SPS_2D do; nothing
    /// else outside the Riemann solver reads them).
    const READS_VELOCITY_GRADIENTS: bool = false;
    /// The terms, and (term2i, term2j) for the thermal-energy equation.
    fn terms<X: Real>(
        c: &Common<X>,
        a: &ViscArgs<X>,
        i: usize,
        j: usize,
        g: &Grad,
    ) -> (Self::T, f32, f32);
    /// Add the terms to particle i's acceleration.
    fn add_i(ax: &mut f32, az: &mut f32, t: &Self::T);
    /// Add the terms to particle j's acceleration.
    fn add_j(ax: &mut f32, az: &mut f32, t: &Self::T);
    /// The terms times `s` (fast mode's factor of the viscosity between
    /// the water and the dynamic boundary; the faithful mode never calls
    /// it).
    fn scaled(t: Self::T, s: f32) -> Self::T;
}

/// Each of four terms times `s`.
#[inline(always)]
fn times4(t: [f32; 4], s: f32) -> [f32; 4] {
    [t[0] * s, t[1] * s, t[2] * s, t[3] * s]
}

/// Port of viscosity_artificial_2D (Monaghan 1994).
pub struct Artificial;
impl Viscosity for Artificial {
    /// (ax_i, az_i, ax_j, az_j) magnitudes: i loses them, j gains them.
    type T = [f32; 4];
    #[inline(always)]
    fn terms<X: Real>(
        c: &Common<X>,
        a: &ViscArgs<X>,
        _i: usize,
        _j: usize,
        g: &Grad,
    ) -> ([f32; 4], f32, f32) {
        // Computed for every pair and then chosen without a branch
        // (approaching and receding pairs mix unpredictably); the value
        // chosen is the one of the original's IF.
        let amubar = c.kern.h * a.dot / (a.rr2 + c.phys.eta2);
        let approaching = -c.phys.viscos_val * a.cbar * amubar / a.robar;
        let pi_visc = std::hint::select_unpredictable(a.dot <= 0.0, approaching, 0.0);
        let t = [
            a.pmj * pi_visc * g.frxi,
            a.pmj * pi_visc * g.frzi,
            a.pmi * pi_visc * g.frxj,
            a.pmi * pi_visc * g.frzj,
        ];
        let term2i = 0.5 * pi_visc * (g.frxi * a.dux + g.frzi * a.duz);
        let term2j = 0.5 * pi_visc * (g.frxj * a.dux + g.frzj * a.duz);
        (t, term2i, term2j)
    }
    #[inline(always)]
    fn add_i(ax: &mut f32, az: &mut f32, t: &[f32; 4]) {
        *ax -= t[0];
        *az -= t[1];
    }
    #[inline(always)]
    fn add_j(ax: &mut f32, az: &mut f32, t: &[f32; 4]) {
        *ax += t[2];
        *az += t[3];
    }
    #[inline(always)]
    fn scaled(t: [f32; 4], s: f32) -> [f32; 4] {
        times4(t, s)
    }
}

/// The laminar part shared by the laminar and SPS routines.
#[inline(always)]
fn laminar_temps<X: Real>(c: &Common<X>, a: &ViscArgs<X>, g: &Grad) -> (f32, f32) {
    let den = X::w(a.rr2 + c.phys.eta2);
    let k = 2.0 * c.phys.viscos_val * a.one_over_rhobar;
    let tempi = (X::w(k) * ((a.drx * X::w(g.frxi) + a.drz * X::w(g.frzi)) / den)).r4();
    let tempj = (X::w(k) * ((a.drx * X::w(g.frxj) + a.drz * X::w(g.frzj)) / den)).r4();
    (tempi, tempj)
}

/// The laminar force terms (i gains, j loses).
#[inline(always)]
fn laminar_force<X: Real>(a: &ViscArgs<X>, tempi: f32, tempj: f32) -> [f32; 4] {
    [
        a.pmj * tempi * a.dux,
        a.pmj * tempi * a.duz,
        a.pmi * tempj * a.dux,
        a.pmi * tempj * a.duz,
    ]
}

/// Port of viscosity_laminar_2D.
pub struct Laminar;
impl Viscosity for Laminar {
    /// (ax_i, az_i, ax_j, az_j) magnitudes: i gains them, j loses them.
    type T = [f32; 4];
    #[inline(always)]
    fn terms<X: Real>(
        c: &Common<X>,
        a: &ViscArgs<X>,
        _i: usize,
        _j: usize,
        g: &Grad,
    ) -> ([f32; 4], f32, f32) {
        let (tempi, tempj) = laminar_temps(c, a, g);
        let t = laminar_force(a, tempi, tempj);
        let term2i = -0.5 * tempi * (a.dux * a.dux + a.duz * a.duz);
        let term2j = -0.5 * tempj * (a.dux * a.dux + a.duz * a.duz);
        (t, term2i, term2j)
    }
    #[inline(always)]
    fn add_i(ax: &mut f32, az: &mut f32, t: &[f32; 4]) {
        *ax += t[0];
        *az += t[1];
    }
    #[inline(always)]
    fn add_j(ax: &mut f32, az: &mut f32, t: &[f32; 4]) {
        *ax -= t[2];
        *az -= t[3];
    }
    #[inline(always)]
    fn scaled(t: [f32; 4], s: f32) -> [f32; 4] {
        times4(t, s)
    }
}

/// Port of viscosity_laminar+SPS_2D.
pub struct LaminarSps;
impl Viscosity for LaminarSps {
    const READS_VELOCITY_GRADIENTS: bool = true;
    /// The SPS stress terms, then the laminar ones (i gains, j loses).
    type T = [[f32; 4]; 2];
    #[inline(always)]
    fn terms<X: Real>(
        c: &Common<X>,
        a: &ViscArgs<X>,
        i: usize,
        j: usize,
        g: &Grad,
    ) -> ([[f32; 4]; 2], f32, f32) {
        let tau_c = [
            c.visc.tau_xx_uno_rho2[i] + c.visc.tau_xx_uno_rho2[j],
            c.visc.tau_xz_uno_rho2[i] + c.visc.tau_xz_uno_rho2[j],
            c.visc.tau_zz_uno_rho2[i] + c.visc.tau_zz_uno_rho2[j],
        ];
        LaminarSps::terms_of(c, a, g, tau_c)
    }
    #[inline(always)]
    fn add_i(ax: &mut f32, az: &mut f32, t: &[[f32; 4]; 2]) {
        *ax += t[0][0];
        *az += t[0][1];
        *ax += t[1][0];
        *az += t[1][1];
    }
    #[inline(always)]
    fn add_j(ax: &mut f32, az: &mut f32, t: &[[f32; 4]; 2]) {
        *ax -= t[0][2];
        *az -= t[0][3];
        *ax -= t[1][2];
        *az -= t[1][3];
    }
    #[inline(always)]
    fn scaled(t: [[f32; 4]; 2], s: f32) -> [[f32; 4]; 2] {
        [times4(t[0], s), times4(t[1], s)]
    }
}

impl LaminarSps {
    /// [`Viscosity::terms`] from the pair's summed SPS stresses per unit
    /// rho^2, `tau_c` = (xx, xz, zz) of i plus those of j: fast mode's
    /// batched walk carries them with the sides' values instead of reading
    /// them by index.
    #[inline(always)]
    pub fn terms_of<X: Real>(
        c: &Common<X>,
        a: &ViscArgs<X>,
        g: &Grad,
        tau_c: [f32; 3],
    ) -> ([[f32; 4]; 2], f32, f32) {
        let [tau_xx_c, tau_xz_c, tau_zz_c] = tau_c;
        let sps = [
            a.pmj * (tau_xx_c * g.frxi + tau_xz_c * g.frzi),
            a.pmj * (tau_xz_c * g.frxi + tau_zz_c * g.frzi),
            a.pmi * (tau_xx_c * g.frxj + tau_xz_c * g.frzj),
            a.pmi * (tau_xz_c * g.frxj + tau_zz_c * g.frzj),
        ];
        let (tempi, tempj) = laminar_temps(c, a, g);
        let lam = laminar_force(a, tempi, tempj);

        let term2i = -0.5 * tempi * (a.dux * a.dux + a.duz * a.duz)
            - 0.5
                * (a.dux * (tau_xx_c * g.frxi + tau_xz_c * g.frzi)
                    + a.duz * (tau_xz_c * g.frxi + tau_zz_c * g.frzi));
        let term2j = -0.5 * tempj * (a.dux * a.dux + a.duz * a.duz)
            - 0.5
                * (a.dux * (tau_xx_c * g.frxj + tau_xz_c * g.frzj)
                    + a.duz * (tau_xz_c * g.frxj + tau_zz_c * g.frzj));
        ([sps, lam], term2i, term2j)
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
