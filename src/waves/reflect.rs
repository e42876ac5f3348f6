//! Separation of incident and reflected waves from three or more wave gauges
//! along the flume (`sphysics reflect`).
//!
//! The method is the least-squares one of Mansard & Funke (1980), written for
//! any number N ≥ 3 of gauges as Zelt & Skjelbreia (1992) did: at one
//! frequency f with wavenumber k (linear dispersion at the given depth), the
//! complex amplitude A_n measured at gauge n, position x_n, is modelled as
//!
//!   A_n = Z_I e^{+ikx_n} + Z_R e^{−ikx_n}
//!
//! and the two unknowns Z_I, Z_R are the least-squares solution of these N
//! equations (a 2×2 Hermitian system). The sign convention is the seed's:
//! positions are distances from the structure end of the flume, so the
//! incident wave travels toward decreasing x; `toward_increasing_x` swaps
//! the two exponentials. Complex amplitudes are taken with the DFT sign
//! e^{−iωt}, so a cos(ωt + θ) has A = a e^{iθ} and the wave height is 2|Z|.
//!
//! The system is singular when every e^{2ikx_n} is the same, i.e. when all
//! spacings are whole multiples of half a wavelength. Its conditioning is
//! measured by c = 1 − |Σ e^{2ikx_n}|²/N² (c = sin²(kΔx) for two gauges;
//! 1 is best). Below [`NEAR_SINGULAR`] (a spacing within about L/20 of a
//! multiple of L/2) the results are unreliable and a warning is given.
//!
//! What is reported:
//!
//! * `Hi`, `Hr`, `Kr = Hr/Hi` at the dominant frequency f0: 1/T when a
//!   period is given, otherwise the peak of the summed gauge spectra,
//!   refined to the maximum of the Hann-windowed Fourier magnitude within
//!   one bin of that peak. The gauge amplitudes at f0 are the Hann-windowed
//!   single-frequency Fourier coefficients of the whole record (normalised
//!   by the window's sum), so a regular wave whose period does not fit the
//!   record a whole number of times is still measured without the
//!   scalloping loss of the nearest FFT bin, and other frequencies leak in
//!   only through the window's low sidelobes. This is H = 2|A| at the peak,
//!   not an energy sum over a band.
//! * With `--table`, the separation at every FFT bin (rectangular window,
//!   bins m·rate/N) whose summed gauge energy is at least [`TABLE_FRACTION`]
//!   of the largest.
//!
//! Each gauge's mean is removed first.

use super::fft::{dft_real, C};
use super::wavenumber;
use crate::error::{Error, Result};
use std::f64::consts::PI;
use std::path::Path;

/// Conditioning below which the separation is reported as near-singular.
pub const NEAR_SINGULAR: f64 = 0.1;

/// Bins in the `--table` output: summed energy at least this fraction of
/// the largest bin's.
pub const TABLE_FRACTION: f64 = 0.01;

/// A gauge record table: the `time` column and the named series.
#[derive(Debug, Clone, PartialEq)]
pub struct Records {
    pub names: Vec<String>,
    pub time: Vec<f64>,
    /// `series[j][i]`: column j + 1 at row i.
    pub series: Vec<Vec<f64>>,
}

/// Reads a probe CSV (`time,NAME,...` header, one row per sample, SI units).
pub fn read_csv(path: &Path) -> Result<Records> {
    let file = path.display().to_string();
    let text = std::fs::read_to_string(path).map_err(|e| Error::io(path, e))?;
    let mut lines = text.lines().enumerate();
    let (_, header) = lines
        .next()
        .ok_or_else(|| Error::file(&file, "empty file: expected a header `time,NAME,...`"))?;
    let cols: Vec<String> = header.split(',').map(|s| s.trim().to_string()).collect();
    if cols.first().map(String::as_str) != Some("time") || cols.len() < 2 {
        return Err(Error::at(
            &file,
            1,
            format!("header {:?} is not `time,NAME,...`", header),
        ));
    }
    let names = cols[1..].to_vec();
    let mut time = Vec::new();
    let mut series = vec![Vec::new(); names.len()];
    for (i, line) in lines {
        if line.trim().is_empty() {
            continue;
        }
        let fields: Vec<&str> = line.split(',').collect();
        if fields.len() != cols.len() {
            return Err(Error::at(
                &file,
                i + 1,
                format!(
                    "{} fields where the header has {}: {:?}",
                    fields.len(),
                    cols.len(),
                    line
                ),
            ));
        }
        for (j, f) in fields.iter().enumerate() {
            let v: f64 = f.trim().parse().map_err(|_| {
                Error::at(
                    &file,
                    i + 1,
                    format!("column {} value {:?} is not a number", cols[j], f.trim()),
                )
            })?;
            if j == 0 {
                time.push(v);
            } else {
                series[j - 1].push(v);
            }
        }
    }
    Ok(Records {
        names,
        time,
        series,
    })
}

/// The sampling rate of a time column, which must be uniform (to 1e-6 of
/// a step, relative); Err gives the 0-based row where it is not.
pub fn uniform_rate(time: &[f64]) -> std::result::Result<f64, (usize, String)> {
    let n = time.len();
    if n < 8 {
        return Err((n, format!("{} samples are too few to analyse", n)));
    }
    let dt = (time[n - 1] - time[0]) / (n - 1) as f64;
    if dt.is_nan() || dt <= 0.0 {
        return Err((0, "time does not increase".into()));
    }
    for (i, &t) in time.iter().enumerate() {
        let want = time[0] + i as f64 * dt;
        if (t - want).abs() > 1e-6 * dt.max(1e-9) + 1e-9 * t.abs() {
            return Err((
                i,
                format!(
                    "time {} breaks the uniform step {} s (expected {})",
                    t, dt, want
                ),
            ));
        }
    }
    Ok(1.0 / dt)
}

/// Settings of one analysis.
#[derive(Debug, Clone, PartialEq)]
pub struct Setup {
    /// Gauge positions x_n (m), one per series.
    pub x: Vec<f64>,
    /// Still-water depth (m).
    pub depth: f64,
    /// Wave period (s) of the dominant frequency, when known.
    pub period: Option<f64>,
    /// Incident waves travel toward increasing x (default: decreasing, the
    /// seed's convention).
    pub toward_increasing_x: bool,
}

/// The separation at one frequency.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Separated {
    /// Frequency (Hz).
    pub f: f64,
    /// Wavenumber (rad/m).
    pub k: f64,
    /// Complex incident and reflected amplitudes at x = 0.
    pub zi: C,
    pub zr: C,
    /// Conditioning 1 − |Σ e^{2ikx_n}|²/N² (0 singular, 1 best).
    pub cond: f64,
}

impl Separated {
    pub fn hi(&self) -> f64 {
        2.0 * self.zi.norm()
    }
    pub fn hr(&self) -> f64 {
        2.0 * self.zr.norm()
    }
    pub fn kr(&self) -> f64 {
        self.hr() / self.hi()
    }
    pub fn wavelength(&self) -> f64 {
        2.0 * PI / self.k
    }
}

/// Least-squares separation of the gauge amplitudes `a` (one per position
/// of `s.x`) at frequency `f`.
pub fn separate_at(f: f64, a: &[C], s: &Setup) -> Separated {
    let k = wavenumber(2.0 * PI * f, s.depth);
    let sign = if s.toward_increasing_x { -1.0 } else { 1.0 };
    let n = a.len() as f64;
    // e_n = e^{±ikx_n}; columns e_n (incident) and conj(e_n) (reflected).
    let mut s_ee = C::default(); // Σ e_n²
    let mut r_i = C::default(); // Σ conj(e_n) A_n
    let mut r_r = C::default(); // Σ e_n A_n
    for (&x, &an) in s.x.iter().zip(a) {
        let e = C::cis(sign * k * x);
        s_ee += e * e;
        r_i += e.conj() * an;
        r_r += e * an;
    }
    let det = n * n - s_ee.norm_sqr();
    let zi = (r_i.scale(n) - s_ee.conj() * r_r).scale(1.0 / det);
    let zr = (r_r.scale(n) - s_ee * r_i).scale(1.0 / det);
    Separated {
        f,
        k,
        zi,
        zr,
        cond: det / (n * n),
    }
}

/// Hann-windowed complex amplitude of `x` (sampled at `rate`, first sample
/// at t = 0) at frequency `f`.
pub fn amplitude_at(x: &[f64], rate: f64, f: f64) -> C {
    let n = x.len();
    let w = |j: usize| 0.5 - 0.5 * (2.0 * PI * j as f64 / (n - 1) as f64).cos();
    let mut sum = C::default();
    let mut wsum = 0.0;
    // e^{−iωt_j} by recurrence, re-anchored every 1024 samples so rounding
    // does not accumulate over long records.
    let step = C::cis(-2.0 * PI * f / rate);
    let mut rot = C::new(1.0, 0.0);
    for (j, &v) in x.iter().enumerate() {
        if j % 1024 == 0 {
            rot = C::cis(-2.0 * PI * f * j as f64 / rate);
        }
        let wj = w(j);
        sum += rot.scale(wj * v);
        wsum += wj;
        rot *= step;
    }
    sum.scale(2.0 / wsum)
}

/// The whole analysis.
#[derive(Debug, Clone, PartialEq)]
pub struct Analysis {
    /// At the dominant frequency.
    pub peak: Separated,
    /// Per FFT bin, for the table.
    pub bins: Vec<Separated>,
    /// Warnings (near-singular spacing, ...).
    pub warnings: Vec<String>,
}

/// Gauges closer than this (m) are one place: their records hold no
/// information on the phase between the two waves (the system is singular).
pub const COINCIDENT: f64 = 1e-6;

/// The gauge positions must be finite numbers, no two at one place; Err
/// names the positions (1-based) and values.
pub fn check_positions(x: &[f64]) -> std::result::Result<(), String> {
    for (i, v) in x.iter().enumerate() {
        if !v.is_finite() {
            return Err(format!("position {} = {} is not a finite number", i + 1, v));
        }
    }
    for i in 0..x.len() {
        for j in i + 1..x.len() {
            if (x[i] - x[j]).abs() < COINCIDENT {
                return Err(format!(
                    "positions {} and {} ({} and {}) coincide: the gauges must stand at \
                     different places",
                    i + 1,
                    j + 1,
                    x[i],
                    x[j]
                ));
            }
        }
    }
    Ok(())
}

/// analyse's inputs: at least three gauges, one position each, usable
/// positions and a positive depth.
fn check_setup(series: &[Vec<f64>], s: &Setup) -> std::result::Result<(), String> {
    if series.len() < 3 {
        return Err(format!(
            "{} gauges given: at least 3 are needed",
            series.len()
        ));
    }
    if series.len() != s.x.len() {
        return Err(format!(
            "{} gauges but {} positions",
            series.len(),
            s.x.len()
        ));
    }
    if !(s.depth > 0.0 && s.depth.is_finite()) {
        return Err(format!("depth {} must be a positive number", s.depth));
    }
    check_positions(&s.x)?;
    Ok(())
}

/// analyse's frequency: 1/period when one is given, else the spectrum's
/// peak (bin `f_bin`) refined; below the Nyquist frequency.
fn analysis_frequency(
    period: Option<f64>,
    demeaned: &[Vec<f64>],
    rate: f64,
    f_bin: f64,
    df: f64,
) -> std::result::Result<f64, String> {
    let f0 = match period {
        Some(t) => {
            if !(t > 0.0 && t.is_finite()) {
                return Err(format!("period {} must be a positive number", t));
            }
            1.0 / t
        }
        None => refine_peak(demeaned, rate, f_bin, df),
    };
    if f0 >= 0.5 * rate {
        return Err(format!(
            "frequency {} Hz is at or above the Nyquist frequency {} Hz",
            f0,
            0.5 * rate
        ));
    }
    Ok(f0)
}

/// Separates incident and reflected waves in `series` (one per gauge,
/// equal lengths, sampled at `rate`).
pub fn analyse(series: &[Vec<f64>], rate: f64, s: &Setup) -> std::result::Result<Analysis, String> {
    check_setup(series, s)?;
    let n = series[0].len();
    let demeaned: Vec<Vec<f64>> = series
        .iter()
        .map(|x| {
            let m = x.iter().sum::<f64>() / n as f64;
            x.iter().map(|v| v - m).collect()
        })
        .collect();
    if demeaned.iter().flatten().any(|v| !v.is_finite()) {
        return Err("a gauge record holds a value that is not a finite number".into());
    }
    let spectra: Vec<Vec<C>> = demeaned.iter().map(|x| dft_real(x)).collect();
    let half = n / 2;
    let df = rate / n as f64;
    let energy: Vec<f64> = (0..=half)
        .map(|m| spectra.iter().map(|sp| sp[m].norm_sqr()).sum())
        .collect();
    let (m_peak, e_max) =
        energy.iter().enumerate().skip(1).fold(
            (1, 0.0),
            |best, (m, &e)| if e > best.1 { (m, e) } else { best },
        );
    if e_max.is_nan() || e_max <= 0.0 {
        return Err("the gauge records are constant: no wave to analyse".into());
    }
    let amp_scale = 2.0 / n as f64;
    let bins: Vec<Separated> = (1..=half)
        .filter(|&m| energy[m] >= TABLE_FRACTION * e_max)
        .map(|m| {
            let a: Vec<C> = spectra.iter().map(|sp| sp[m].scale(amp_scale)).collect();
            separate_at(m as f64 * df, &a, s)
        })
        .collect();

    let f0 = analysis_frequency(s.period, &demeaned, rate, m_peak as f64 * df, df)?;
    let a: Vec<C> = demeaned.iter().map(|x| amplitude_at(x, rate, f0)).collect();
    let peak = separate_at(f0, &a, s);
    let mut warnings = Vec::new();
    if peak.cond < NEAR_SINGULAR {
        warnings.push(format!(
            "gauge spacing is near-singular at f = {:.6} Hz (L = {:.4} m): conditioning {:.3} < {} \
             (a spacing close to a multiple of L/2 = {:.4} m); Hi, Hr and Kr are unreliable",
            f0,
            peak.wavelength(),
            peak.cond,
            NEAR_SINGULAR,
            0.5 * peak.wavelength()
        ));
    }
    Ok(Analysis {
        peak,
        bins,
        warnings,
    })
}

/// The frequency within one bin of `f_bin` where the summed Hann-windowed
/// magnitude is largest (golden-section search; the Hann main lobe is two
/// bins wide, so it has one maximum there).
fn refine_peak(series: &[Vec<f64>], rate: f64, f_bin: f64, df: f64) -> f64 {
    let power = |f: f64| -> f64 {
        series
            .iter()
            .map(|x| amplitude_at(x, rate, f).norm_sqr())
            .sum()
    };
    let g = 0.5 * (5f64.sqrt() - 1.0);
    let (mut a, mut b) = ((f_bin - df).max(0.25 * df), f_bin + df);
    let mut c = b - g * (b - a);
    let mut d = a + g * (b - a);
    let (mut pc, mut pd) = (power(c), power(d));
    for _ in 0..40 {
        if pc > pd {
            b = d;
            d = c;
            pd = pc;
            c = b - g * (b - a);
            pc = power(c);
        } else {
            a = c;
            c = d;
            pc = pd;
            d = a + g * (b - a);
            pd = power(d);
        }
    }
    0.5 * (a + b)
}
