//! Linear wave tools for the wave flume: the dispersion relation, first-order
//! piston wavemaker theory ([`biesel`]), paddle position series for regular
//! waves ([`paddle_regular`]), and the separation of incident and reflected
//! waves from gauge records ([`reflect`]).
//!
//! Everything here is in SI units (m, s) and double precision; none of it
//! touches the solver, so faithful runs are unaffected.

pub mod biesel;
pub mod fft;
pub mod profile;
pub mod reflect;

pub use biesel::{biesel_h_over_s, breaking_warning, paddle_regular, RegularPaddle};

/// Gravity used by the wave tools (the solver's value).
pub const G: f64 = 9.81;

/// Wavenumber k (rad/m) of a linear wave of angular frequency `omega`
/// (rad/s) in water of depth `depth` (m): the root of ω² = g k tanh(kh).
///
/// Newton's method on f(k) = g k tanh(kh) − ω², kept inside a bracket so
/// it cannot wander off where f bends over (large kh): both the deep-water
/// value ω²/g and the shallow-water value ω/√(gh) give f ≤ 0 (tanh x ≤ 1
/// and tanh x ≤ x), and k = (ω²/g)/tanh(ω²h/g) gives f ≥ 0 (tanh grows
/// with k). A Newton step that leaves the bracket is replaced by
/// bisection. Returns NaN for a non-positive or non-finite depth or
/// frequency.
pub fn wavenumber(omega: f64, depth: f64) -> f64 {
    if !(omega > 0.0 && depth > 0.0 && omega.is_finite() && depth.is_finite()) {
        return f64::NAN;
    }
    let w2 = omega * omega;
    let k_deep = w2 / G;
    let mut lo = k_deep.max(omega / (G * depth).sqrt());
    let mut hi = k_deep / (k_deep * depth).tanh();
    if hi < lo {
        hi = lo;
    }
    let mut k = 0.5 * (lo + hi);
    for _ in 0..200 {
        let t = (k * depth).tanh();
        let fk = G * k * t - w2;
        if fk == 0.0 {
            return k;
        }
        if fk < 0.0 {
            lo = k;
        } else {
            hi = k;
        }
        // d/dk [g k tanh(kh)] = g tanh(kh) + g k h sech²(kh)
        let df = G * t + G * k * depth * (1.0 - t * t);
        let mut next = k - fk / df;
        if !(next > lo && next < hi) {
            next = 0.5 * (lo + hi);
        }
        if (next - k).abs() <= 4.0 * f64::EPSILON * k {
            return next;
        }
        k = next;
    }
    k
}

/// Wavelength L = 2π/k (m) of a linear wave of period `period` (s) in depth
/// `depth` (m).
pub fn wavelength(period: f64, depth: f64) -> f64 {
    2.0 * std::f64::consts::PI / wavenumber(2.0 * std::f64::consts::PI / period, depth)
}
