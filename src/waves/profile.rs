//! Incident wave height along the flume (`sphysics flume profile`): the
//! gauges of a run taken in stations of three neighbours, each station's
//! incident height separated from the reflected wave ([`super::reflect`])
//! over a window in which the designed wave has its full height there and
//! the paddle has not yet re-reflected the structure's wave.
//!
//! Stations: the gauges sorted along the flume form clusters where
//! neighbours stand less than a quarter wavelength apart (the AAU flume's
//! three groups of three; a user's evenly spaced row is one cluster), and
//! each run of three neighbours in a cluster is a station, reported at the
//! mean of its positions. A cluster of fewer than three gauges is reported
//! as such (two gauges cannot separate two waves by least squares).
//!
//! Windows, by linear theory: the full-height wave leaves the paddle at the
//! end of its ramp and its energy travels at the group velocity cg, so it
//! has passed the station's farthest gauge at `ramp + d_far / cg`; one
//! period of margin, then `waves` periods. The wave the structure reflects
//! comes back to the paddle, which reflects it again; that reaches the
//! station at `(2 L + d_near) / cg` (L: paddle to wall), and the window
//! must end before it. These are the windows of `scripts/flume_study.sh`.
//! Both are counted from the paddle's start, which a flume's damped start
//! (`settle_time`, [`crate::solver::settle`]) puts that late in the run.

use super::reflect::{analyse, Records, Separated, Setup};
use super::{wavenumber, G};
use std::f64::consts::PI;

/// The designed wave and the flume it runs in.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Design {
    /// Designed wave height (m), if known (the ratio column needs it).
    pub height: Option<f64>,
    /// Wave period (s).
    pub period: f64,
    /// When the paddle starts, s of the run (the flume's `settle_time`).
    pub start: f64,
    /// Duration of the paddle's start-up ramp (s).
    pub ramp: f64,
    /// Still-water depth (m).
    pub depth: f64,
    /// Distance from the paddle's rest position to the wall (m).
    pub paddle_to_wall: f64,
}

impl Design {
    /// Wavenumber (rad/m) at the designed period.
    pub fn k(&self) -> f64 {
        wavenumber(2.0 * PI / self.period, self.depth)
    }
    /// Wavelength (m).
    pub fn wavelength(&self) -> f64 {
        2.0 * PI / self.k()
    }
    /// Group velocity (m/s) of linear waves at the designed period.
    pub fn cg(&self) -> f64 {
        let (k, h) = (self.k(), self.depth);
        let c = (G / k * (k * h).tanh()).sqrt();
        0.5 * c * (1.0 + 2.0 * k * h / (2.0 * k * h).sinh())
    }
    /// The window (start, end) in s for gauges from `d_near` to `d_far`
    /// metres from the paddle, `waves` periods long; Err when it would reach
    /// the paddle's re-reflection.
    pub fn window(&self, d_near: f64, d_far: f64, waves: f64) -> Result<(f64, f64), String> {
        let cg = self.cg();
        let t0 = self.start + self.ramp + d_far / cg + self.period;
        let t1 = t0 + waves * self.period;
        let back = self.start + (2.0 * self.paddle_to_wall + d_near) / cg;
        if t1 >= back {
            return Err(format!(
                "its window ({:.2} to {:.2} s) reaches the wave the paddle reflects back, \
                 there at {:.2} s: ask for fewer periods",
                t0, t1, back
            ));
        }
        Ok((t0, t1))
    }
}

/// A gauge: its name (a column of the records) and its distance from the
/// wall (m), as the flume description gives it.
#[derive(Debug, Clone, PartialEq)]
pub struct At {
    pub name: String,
    pub position: f64,
}

/// One station's result.
#[derive(Debug, Clone, PartialEq)]
pub struct Station {
    /// Its gauges, nearest the paddle first.
    pub names: Vec<String>,
    /// Mean distance of its gauges from the paddle (m).
    pub from_paddle: f64,
    /// The analysed window (s), when one could be set.
    pub window: Option<(f64, f64)>,
    /// The separation at the designed frequency, or why there is none.
    pub result: Result<Separated, String>,
}

/// Indices of `gauges` in stations of three neighbours (nearest the paddle
/// first), and the clusters too small to make one (as lists of indices).
pub fn stations(gauges: &[At], wavelength: f64) -> (Vec<[usize; 3]>, Vec<Vec<usize>>) {
    let mut order: Vec<usize> = (0..gauges.len()).collect();
    // Farthest from the wall (nearest the paddle) first.
    order.sort_by(|&a, &b| gauges[b].position.total_cmp(&gauges[a].position));
    let mut clusters: Vec<Vec<usize>> = Vec::new();
    for &i in &order {
        match clusters.last_mut() {
            Some(c) if gauges[c[c.len() - 1]].position - gauges[i].position < wavelength / 4.0 => {
                c.push(i)
            }
            _ => clusters.push(vec![i]),
        }
    }
    let mut out = Vec::new();
    let mut small = Vec::new();
    for c in clusters {
        if c.len() < 3 {
            small.push(c);
        } else {
            out.extend(c.windows(3).map(|w| [w[0], w[1], w[2]]));
        }
    }
    (out, small)
}

/// The incident height at each station of `gauges` in `rec`, over windows of
/// `waves` periods (see the module doc). A station whose window the records
/// do not cover, or in which a gauge is dry, carries the reason instead.
pub fn profile(rec: &Records, gauges: &[At], d: &Design, waves: f64) -> Vec<Station> {
    let (sts, _) = stations(gauges, d.wavelength());
    let t_end = rec.time.last().copied().unwrap_or(f64::NEG_INFINITY);
    sts.iter()
        .map(|ix| {
            let g: Vec<&At> = ix.iter().map(|&i| &gauges[i]).collect();
            let names: Vec<String> = g.iter().map(|a| a.name.clone()).collect();
            let from: Vec<f64> = g.iter().map(|a| d.paddle_to_wall - a.position).collect();
            let from_paddle = from.iter().sum::<f64>() / 3.0;
            let (near, far) = (from[0].min(from[2]), from[0].max(from[2]));
            let win = d.window(near, far, waves);
            let result = win.clone().and_then(|(t0, t1)| {
                if t1 > t_end {
                    return Err(format!(
                        "the records end at {:.2} s, before its window's end ({:.2} s)",
                        t_end, t1
                    ));
                }
                separate(rec, &g, d, t0, t1)
            });
            Station {
                names,
                from_paddle,
                window: win.ok(),
                result,
            }
        })
        .collect()
}

/// The separation of gauges `g` over the rows of `rec` from `t0` to `t1`
/// (inclusive, as `sphysics reflect --start --end` takes them).
fn separate(rec: &Records, g: &[&At], d: &Design, t0: f64, t1: f64) -> Result<Separated, String> {
    let rows: Vec<usize> = (0..rec.time.len())
        .filter(|&i| rec.time[i] >= t0 && rec.time[i] <= t1)
        .collect();
    let time: Vec<f64> = rows.iter().map(|&i| rec.time[i]).collect();
    let rate = super::reflect::uniform_rate(&time).map_err(|(_, m)| m)?;
    let mut series = Vec::new();
    for a in g {
        let j = rec
            .names
            .iter()
            .position(|n| *n == a.name)
            .ok_or_else(|| format!("the records have no column {:?}", a.name))?;
        let s: Vec<f64> = rows.iter().map(|&i| rec.series[j][i]).collect();
        if let Some(k) = s.iter().position(|v| !v.is_finite()) {
            return Err(format!(
                "gauge {} reads {} at {:.3} s (dry?)",
                a.name, s[k], time[k]
            ));
        }
        series.push(s);
    }
    let setup = Setup {
        x: g.iter().map(|a| a.position).collect(),
        depth: d.depth,
        period: Some(d.period),
        toward_increasing_x: false,
    };
    Ok(analyse(&series, rate, &setup)?.peak)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn design() -> Design {
        Design {
            height: Some(0.1),
            period: 2.0,
            start: 0.0,
            ramp: 2.0,
            depth: 0.43,
            paddle_to_wall: 17.0,
        }
    }

    fn at(name: &str, position: f64) -> At {
        At {
            name: name.into(),
            position,
        }
    }

    /// Clusters split where neighbours are a quarter wavelength apart or
    /// more, whatever order the gauges are given in; runs of three.
    #[test]
    fn stations_of_three_neighbours() {
        let l = design().wavelength();
        assert!((l - 3.8).abs() < 0.1, "L = {}", l);
        let g = vec![
            at("b2", 11.63),
            at("a1", 15.73),
            at("a2", 15.63),
            at("a3", 15.43),
            at("a4", 15.23),
            at("b1", 11.73),
            at("c1", 4.0),
        ];
        let (st, small) = stations(&g, l);
        assert_eq!(st, vec![[1, 2, 3], [2, 3, 4]]);
        assert_eq!(small, vec![vec![5, 0], vec![6]]);
    }

    /// The AAU groups' windows: as `scripts/flume_study.sh` computes them
    /// (G1 from 1.27 to 1.57 m: ramp + 1.57 / cg + T; the wall 17 m away).
    #[test]
    fn windows_from_linear_theory() {
        let d = design();
        let cg = d.cg();
        // cg at kh = 0.71: between shallow (√(gh) = 2.05) and half of it.
        assert!(cg > 1.4 && cg < 1.8, "cg = {}", cg);
        let (t0, t1) = d.window(1.27, 1.57, 3.0).unwrap();
        assert!((t0 - (2.0 + 1.57 / cg + 2.0)).abs() < 1e-12);
        assert!((t1 - t0 - 6.0).abs() < 1e-12);
        let e = d.window(1.27, 1.57, 30.0).unwrap_err();
        assert!(e.contains("reflects back"), "{}", e);
        // a damped start moves the window by its length
        let late = Design { start: 0.3, ..d };
        let (s0, s1) = late.window(1.27, 1.57, 3.0).unwrap();
        assert!((s0 - t0 - 0.3).abs() < 1e-12 && (s1 - t1 - 0.3).abs() < 1e-12);
    }

    /// Records of an incident wave whose height falls linearly along the
    /// flume plus a reflected one, sampled at 100 Hz: each station's Hi is
    /// the incident height at its mean position, Kr the given one.
    #[test]
    fn decaying_wave_measured_station_by_station() {
        let d = design();
        let k = d.k();
        let w = 2.0 * PI / d.period;
        let hi_at = |x: f64| 0.1 * (1.0 - 0.02 * (17.0 - x));
        let kr = 0.3;
        let g = vec![
            at("A", 15.73),
            at("B", 15.63),
            at("C", 15.43),
            at("D", 11.73),
            at("E", 11.63),
            at("F", 11.43),
            at("G", 11.2),
        ];
        let rate = 100.0;
        let n = 4000;
        let time: Vec<f64> = (0..n).map(|i| i as f64 / rate).collect();
        // Incident toward decreasing position, each gauge with the height
        // at its own position.
        let series = g
            .iter()
            .map(|a| {
                let hi = hi_at(a.position);
                time.iter()
                    .map(|&t| {
                        0.5 * hi * (w * t + k * a.position).cos()
                            + 0.5 * kr * hi * (w * t - k * a.position + 0.4).cos()
                    })
                    .collect()
            })
            .collect();
        let rec = Records {
            names: g.iter().map(|a| a.name.clone()).collect(),
            time,
            series,
        };
        let p = profile(&rec, &g, &d, 3.0);
        assert_eq!(p.len(), 3);
        for s in &p {
            let r = s.result.as_ref().expect("separated");
            let want = hi_at(17.0 - s.from_paddle);
            // A station's gauges see heights up to 0.6 % apart (the model
            // has one); measured: Hi within 0.17 % of the height at the
            // station's mean position, Kr within 0.0036.
            assert!(
                (r.hi() / want - 1.0).abs() < 5e-3,
                "{:?}: {} vs {}",
                s.names,
                r.hi(),
                want
            );
            assert!((r.kr() - kr).abs() < 5e-3, "{:?}: Kr {}", s.names, r.kr());
        }
        // Records cut short: the farther stations say why, none panics.
        let mut short = rec.clone();
        short.time.truncate(1200);
        for s in short.series.iter_mut() {
            s.truncate(1200);
        }
        let p = profile(&short, &g, &d, 3.0);
        assert!(p[0].result.is_ok(), "{:?}", p[0].result);
        let e = p[1].result.as_ref().unwrap_err();
        assert!(e.contains("records end at 11.99 s"), "{}", e);
    }

    /// A dry sample (NaN) in a station's window is that station's error.
    #[test]
    fn a_dry_gauge_is_named() {
        let d = design();
        let g = vec![at("A", 15.73), at("B", 15.63), at("C", 15.43)];
        let time: Vec<f64> = (0..2000).map(|i| i as f64 / 100.0).collect();
        let mut series: Vec<Vec<f64>> = (0..3)
            .map(|j| time.iter().map(|&t| (t + j as f64).sin()).collect())
            .collect();
        series[1][900] = f64::NAN;
        let rec = Records {
            names: vec!["A".into(), "B".into(), "C".into()],
            time,
            series,
        };
        let p = profile(&rec, &g, &d, 3.0);
        let e = p[0].result.as_ref().unwrap_err();
        assert!(e.contains("gauge B reads NaN at 9.000 s"), "{}", e);
    }
}
