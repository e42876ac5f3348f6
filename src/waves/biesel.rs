//! First-order piston wavemaker theory (Biesel's transfer function) and the
//! paddle position series for regular waves that `sphysics paddle regular`
//! writes.
//!
//! A piston paddle moving as x(t) = (S/2) sin(ωt) in water of depth h makes,
//! to first order, a progressive wave of height H with
//! H/S = 2(cosh 2kh − 1)/(sinh 2kh + 2kh), k from the dispersion relation
//! ([`super::wavenumber`]). The ratio tends to kh in shallow water (the
//! paddle pushes the whole column) and to 2 in deep water.
//!
//! The series starts at rest: the sinusoid is multiplied by a half-cosine
//! ramp ½(1 − cos(πt/ramp)) over the first `ramp` seconds, so position and
//! velocity are continuous at t = 0 and the solver does not see an impulsive
//! start.

use super::wavenumber;
use std::f64::consts::PI;

/// H/S of a piston wavemaker at relative depth `kh`.
pub fn biesel_h_over_s(kh: f64) -> f64 {
    // Past 2kh ≈ 40 the ratio equals its deep-water limit to f64 precision,
    // and cosh/sinh would overflow a little further on.
    if kh > 20.0 {
        return 2.0;
    }
    // 2(cosh 2x − 1) = 4 sinh² x avoids the cancellation of cosh 2x − 1
    // at small kh.
    let s = kh.sinh();
    4.0 * s * s / ((2.0 * kh).sinh() + 2.0 * kh)
}

/// What a regular-wave paddle series is made from.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RegularPaddle {
    /// Wave height H (m).
    pub height: f64,
    /// Wave period T (s).
    pub period: f64,
    /// Still-water depth at the paddle h (m).
    pub depth: f64,
    /// Samples per second of the series.
    pub rate: f64,
    /// Length of the series (s); the last sample is at t = duration.
    pub duration: f64,
    /// Length of the start-up ramp (s); 0 for none.
    pub ramp: f64,
}

/// A designed series and the numbers it was designed with.
#[derive(Debug, Clone, PartialEq)]
pub struct PaddleSeries {
    /// Wavenumber k (rad/m).
    pub k: f64,
    /// Wavelength 2π/k (m).
    pub wavelength: f64,
    /// H/S from Biesel's transfer function.
    pub h_over_s: f64,
    /// Stroke S (m): the full excursion, twice the amplitude of x(t).
    pub stroke: f64,
    /// Paddle positions (m) at t = i / rate, i = 0, 1, ...
    pub positions: Vec<f64>,
    /// Why the wave may not be what was asked for (e.g. past the breaking
    /// limit); the series is still designed.
    pub warnings: Vec<String>,
}

/// Miche's limit of steepness for a regular wave of wavenumber `k` on
/// `depth`: H/L at most 0.142 tanh(kh). Deep water: H/L < 1/7; shallow:
/// H < 0.89 h (0.142 * 2 pi).
pub const MICHE: f64 = 0.142;

/// A warning when a wave of `height` and wavenumber `k` on `depth` is past
/// Miche's breaking limit: it breaks, so the paddle does not make it.
pub fn breaking_warning(height: f64, k: f64, depth: f64) -> Option<String> {
    let l = 2.0 * PI / k;
    let limit = MICHE * (k * depth).tanh();
    (height / l > limit).then(|| {
        format!(
            "H/L = {:.4} is past the breaking limit {:.4} (Miche: H/L <= 0.142 tanh kh, \
             kh = {:.4}): a wave of height {} m breaks (highest H = {:.4} m for this period \
             and depth)",
            height / l,
            limit,
            k * depth,
            height,
            limit * l
        )
    })
}

/// The paddle series for `p`; Err names the bad parameter.
pub fn paddle_regular(p: &RegularPaddle) -> Result<PaddleSeries, String> {
    let positive = [
        ("height", p.height),
        ("period", p.period),
        ("depth", p.depth),
        ("rate", p.rate),
    ];
    for (name, v) in positive {
        if !(v.is_finite() && v > 0.0) {
            return Err(format!("{} = {} must be a positive number", name, v));
        }
    }
    for (name, v) in [("duration", p.duration), ("ramp", p.ramp)] {
        if !(v.is_finite() && v >= 0.0) {
            return Err(format!("{} = {} must be a number >= 0", name, v));
        }
    }
    let omega = 2.0 * PI / p.period;
    let k = wavenumber(omega, p.depth);
    let h_over_s = biesel_h_over_s(k * p.depth);
    let stroke = p.height / h_over_s;
    let n = (p.duration * p.rate).round() as usize + 1;
    let positions = (0..n)
        .map(|i| {
            let t = i as f64 / p.rate;
            0.5 * stroke * (omega * t).sin() * ramp(t, p.ramp)
        })
        .collect();
    Ok(PaddleSeries {
        k,
        wavelength: 2.0 * PI / k,
        h_over_s,
        stroke,
        positions,
        warnings: breaking_warning(p.height, k, p.depth).into_iter().collect(),
    })
}

/// The half-cosine start-up factor: 0 at t = 0, 1 from t = `ramp` on.
pub fn ramp(t: f64, ramp: f64) -> f64 {
    if t >= ramp {
        1.0
    } else if t <= 0.0 {
        0.0
    } else {
        0.5 * (1.0 - (PI * t / ramp).cos())
    }
}
