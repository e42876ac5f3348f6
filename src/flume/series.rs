//! Sampled piston paddle: a measured (or designed) series of paddle positions.
//!
//! The AAU flume's paddle was logged as positions only, 1000 samples a
//! second. The solver needs a velocity for the repulsive-force wall as well,
//! so it is taken from the positions by a central difference (seed, eq. B.1),
//! one-sided at the two ends, and both position and velocity are interpolated
//! linearly between samples because the solver's time step does not fall on
//! the sample times.
//!
//! Two layouts of the numbers are read:
//! - one column, x in metres, one sample a line, at a given rate (samples per
//!   second; the first sample is at t = 0);
//! - two columns, time in seconds and x in metres, times strictly increasing.
//!
//! A file the flume builder writes into a case folder starts with a header
//! line that says which layout follows, so the solver needs no other input:
//! `position-series rate=1000` or `position-series time,x`. A file without
//! that header (e.g. the output of `sphysics paddle regular`) is given to
//! [`parse_series`] with the rate from elsewhere; its layout is taken from the
//! number of values on its first line. Blank lines and lines starting with `#`
//! are skipped; values may be separated by blanks, tabs or a comma.

use crate::error::{Error, Result};

/// The first word of the header line of a case-folder paddle series.
pub const HEADER: &str = "position-series";

/// How the samples of a series are laid out.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub enum Layout {
    /// One column of x, `rate` samples per second from t = 0.
    Rate(f64),
    /// Two columns: time, x.
    Time,
}

/// A paddle position series with its central-difference velocities.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct PaddleSeries {
    /// How the file gave the samples (the rate is kept for writing it back).
    pub layout: Layout,
    /// Sample times, s (strictly increasing).
    pub time: Vec<f64>,
    /// Paddle positions, m.
    pub x: Vec<f64>,
    /// Paddle velocities, m/s, from the positions (eq. B.1).
    pub u: Vec<f64>,
}

/// Position and velocity of the paddle at one time.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PaddleState {
    pub x: f64,
    pub u: f64,
    /// True when the time is after the last sample (the paddle holds still).
    pub past_end: bool,
}

/// True when `text` starts (after blank lines) with the series header line.
pub fn has_header(text: &str) -> bool {
    text.lines()
        .map(str::trim)
        .find(|l| !l.is_empty())
        .is_some_and(|l| l.split_whitespace().next() == Some(HEADER))
}

fn parse_number(name: &str, line: usize, tok: &str, what: &str) -> Result<f64> {
    match tok.parse::<f64>() {
        Ok(v) if v.is_finite() => Ok(v),
        _ => Err(Error::at(
            name,
            line,
            format!("{} '{}' is not a finite number", what, tok),
        )),
    }
}

fn parse_header(name: &str, line: usize, l: &str) -> Result<Layout> {
    let rest: Vec<&str> = l.split_whitespace().skip(1).collect();
    let bad = || {
        Error::at(
            name,
            line,
            format!(
                "the series header '{}' must be '{} rate=R' (one column of x) or '{} time,x'",
                l, HEADER, HEADER
            ),
        )
    };
    match rest.as_slice() {
        [w] if *w == "time,x" => Ok(Layout::Time),
        [w] if w.starts_with("rate=") => {
            let r = parse_number(name, line, &w[5..], "the rate")?;
            check_rate(name, Some(line), r)?;
            Ok(Layout::Rate(r))
        }
        _ => Err(bad()),
    }
}

fn check_rate(name: &str, line: Option<usize>, r: f64) -> Result<()> {
    if r > 0.0 && r.is_finite() {
        return Ok(());
    }
    let msg = format!("the sample rate must be positive, found {}", r);
    Err(match line {
        Some(l) => Error::at(name, l, msg),
        None => Error::file(name, msg),
    })
}

/// parse_series without a header: the layout the first row's number of
/// values gives (one needs `rate`, two are time and x).
fn layout_of_first_row(
    name: &str,
    line: usize,
    l: &str,
    n_values: usize,
    rate: Option<f64>,
) -> Result<Layout> {
    Ok(match n_values {
        1 => match rate {
            Some(r) => {
                check_rate(name, None, r)?;
                Layout::Rate(r)
            }
            None => {
                return Err(Error::at(
                    name,
                    line,
                    "a one-column position series needs a sample rate \
                     (samples per second)",
                ))
            }
        },
        2 => Layout::Time,
        n => {
            return Err(Error::at(
                name,
                line,
                format!(
                    "a paddle position series has one column (x) or two \
                     (time, x), found {} values in '{}'",
                    n, l
                ),
            ))
        }
    })
}

/// Read a paddle series from `text` (named `name` in errors).
///
/// With the header line the layout comes from it; without, a one-column
/// file needs `rate` (samples per second) and a two-column file is (time, x).
/// Every error names the file and the line: a non-numeric or missing value,
/// a line with a different number of values than the first, times that do
/// not increase, a file without samples.
pub fn parse_series(name: &str, text: &str, rate: Option<f64>) -> Result<PaddleSeries> {
    let mut layout: Option<Layout> = None;
    let mut time = Vec::new();
    let mut x = Vec::new();
    for (i, raw) in text.lines().enumerate() {
        let line = i + 1;
        let l = raw.trim();
        if l.is_empty() || l.starts_with('#') {
            continue;
        }
        if layout.is_none() && l.split_whitespace().next() == Some(HEADER) {
            layout = Some(parse_header(name, line, l)?);
            continue;
        }
        let toks: Vec<&str> = l
            .split(|c: char| c.is_whitespace() || c == ',')
            .filter(|t| !t.is_empty())
            .collect();
        let lay = match layout {
            Some(lay) => lay,
            None => {
                let lay = layout_of_first_row(name, line, l, toks.len(), rate)?;
                layout = Some(lay);
                lay
            }
        };
        match lay {
            Layout::Rate(r) => {
                if toks.len() != 1 {
                    return Err(Error::at(
                        name,
                        line,
                        format!("expected one value (x) on each line, found '{}'", l),
                    ));
                }
                let v = parse_number(name, line, toks[0], "the paddle position")?;
                time.push(x.len() as f64 / r);
                x.push(v);
            }
            Layout::Time => {
                if toks.len() != 2 {
                    return Err(Error::at(
                        name,
                        line,
                        format!("expected two values (time, x) on each line, found '{}'", l),
                    ));
                }
                let t = parse_number(name, line, toks[0], "the time")?;
                let v = parse_number(name, line, toks[1], "the paddle position")?;
                if let Some(&prev) = time.last() {
                    if t <= prev {
                        return Err(Error::at(
                            name,
                            line,
                            format!(
                                "times must increase: {} follows {} on the line before",
                                toks[0], prev
                            ),
                        ));
                    }
                }
                time.push(t);
                x.push(v);
            }
        }
    }
    let Some(layout) = layout.filter(|_| !x.is_empty()) else {
        return Err(Error::file(
            name,
            "the paddle position series has no samples",
        ));
    };
    Ok(PaddleSeries::new(layout, time, x))
}

impl PaddleSeries {
    /// A series from its samples; the velocities are the central differences
    /// of the positions, one-sided at the first and last sample, and zero for
    /// a single sample.
    pub fn new(layout: Layout, time: Vec<f64>, x: Vec<f64>) -> Self {
        let n = x.len();
        let mut u = vec![0.0; n];
        if n >= 2 {
            u[0] = (x[1] - x[0]) / (time[1] - time[0]);
            u[n - 1] = (x[n - 1] - x[n - 2]) / (time[n - 1] - time[n - 2]);
            for i in 1..n - 1 {
                u[i] = (x[i + 1] - x[i - 1]) / (time[i + 1] - time[i - 1]);
            }
        }
        PaddleSeries { layout, time, x, u }
    }

    /// Number of samples.
    pub fn len(&self) -> usize {
        self.x.len()
    }

    /// True without samples (never, for a parsed series).
    pub fn is_empty(&self) -> bool {
        self.x.is_empty()
    }

    /// The paddle at time `t`: linear in time between samples; at rest at the
    /// first position before the first sample and at the last position after
    /// the last one.
    pub fn at(&self, t: f64) -> PaddleState {
        let n = self.len();
        if t <= self.time[0] {
            let u = if t == self.time[0] { self.u[0] } else { 0.0 };
            return PaddleState {
                x: self.x[0],
                u,
                past_end: false,
            };
        }
        if t > self.time[n - 1] {
            return PaddleState {
                x: self.x[n - 1],
                u: 0.0,
                past_end: true,
            };
        }
        // first sample at or after t (t is inside, so 1 <= j <= n-1)
        let j = self.time.partition_point(|&s| s < t);
        let i = j - 1;
        let f = (t - self.time[i]) / (self.time[j] - self.time[i]);
        PaddleState {
            x: self.x[i] + f * (self.x[j] - self.x[i]),
            u: self.u[i] + f * (self.u[j] - self.u[i]),
            past_end: false,
        }
    }

    /// The series `by` seconds later: the paddle holds its first position
    /// until then (a flume's damped start, [`crate::solver::settle`]). A
    /// series at a rate gets that many seconds of its first sample in
    /// front (rounded to whole samples); a (time, x) series its times moved
    /// on, the paddle resting at its first position before them.
    pub fn delayed(&self, by: f64) -> PaddleSeries {
        if by <= 0.0 {
            return self.clone();
        }
        match self.layout {
            Layout::Rate(r) => {
                let n = (by * r).round() as usize;
                let mut x = vec![self.x[0]; n];
                x.extend_from_slice(&self.x);
                let time = (0..x.len()).map(|k| k as f64 / r).collect();
                PaddleSeries::new(self.layout, time, x)
            }
            Layout::Time => {
                let time = self.time.iter().map(|t| t + by).collect();
                PaddleSeries::new(self.layout, time, self.x.clone())
            }
        }
    }

    /// The series as a case-folder file: the header line, then the samples
    /// in the layout they came in (shifted by `offset` metres), each written
    /// so that it reads back to the same f64.
    pub fn to_text(&self, offset: f64) -> String {
        let mut s = String::with_capacity(self.len() * 24 + 32);
        match self.layout {
            Layout::Rate(r) => {
                s.push_str(&format!("{} rate={}\n", HEADER, r));
                for &v in &self.x {
                    s.push_str(&format!("{}\n", v + offset));
                }
            }
            Layout::Time => {
                s.push_str(&format!("{} time,x\n", HEADER));
                for (t, v) in self.time.iter().zip(&self.x) {
                    s.push_str(&format!("{} {}\n", t, v + offset));
                }
            }
        }
        s
    }
}
