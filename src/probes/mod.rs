//! Wave gauges and pressure transducers sampled during a solver run.
//!
//! A case folder that holds a file `PROBES` makes `sphysics2d` sample the
//! probes it lists and write `gauges.csv` and `pressure.csv` beside the
//! standard outputs. Without the file nothing changes; with it every standard
//! output stays byte-identical, because the probes only read the solver
//! state ([`crate::solver::Common`]) after each step and write only their own
//! two files.
//!
//! # The `PROBES` file
//!
//! TOML (the flume builder writes it, users may edit it):
//!
//! ```toml
//! rate = 1000.0            # samples per second (default 1000)
//! still_water = 0.40       # z (m) of the still-water level the gauges measure from
//! [[gauge]]
//! name = "G1A"
//! x = 5.0                  # m, in the case's x coordinate
//! [[transducer]]
//! name = "P002"
//! x = 6.0                  # m, a point on a wall or platform surface
//! z = 0.14
//! diameter = 0.019         # m, face diameter (0: a single point)
//! normal = [-1.0, 0.0]     # outward normal of the surface, into the fluid
//! ```
//!
//! `still_water` defaults to the case's still-water depth h_SWL (INDAT),
//! which is the level when the floor is at z = 0. Names must be unique,
//! non-empty and free of commas and quotes. A gauge or transducer outside the
//! box of the boundary particles, a transducer point farther than 2h from
//! every boundary particle, a normal that is not a unit vector (to 1e-3),
//! a value of the wrong type or an unknown key is an error naming `PROBES`,
//! the line and the value.
//!
//! # What is measured
//!
//! Both use the Wendland C2 kernel of support 2h (h: the case's smoothing
//! length) and the fluid particles only (nb+1..np), each with its volume
//! m/ρ. The kernel is the probes' own, whatever the case's kernel is: it
//! only weights neighbours for the interpolation.
//!
//! * Gauge: the fluid fraction c(z) = Σ_j V_j W(x − x_j, z − z_j) along the
//!   vertical at the gauge's x is about 1 inside the water and 0 above it;
//!   the free surface is taken where it falls through 0.5, searched from
//!   above (from 2h over the highest fluid particle within 2h of the
//!   column, down in steps of h/4, then bisected to h/16384), so the highest crossing
//!   counts and a lone droplet (c at most about 1/3) does not. For a flat
//!   lattice surface it lies half a spacing above the top particle row, the
//!   level the particles' volumes fill to. Written: that z minus
//!   `still_water` (m). A column with no fluid particle within 2h gives NaN.
//!   Within 2h of a vertical wall the kernel loses the part of its support
//!   beyond the wall (boundary particles are not counted), so the fraction
//!   is lower there and the surface reads low: keep gauges at least 2h from
//!   walls and the paddle.
//! * Transducer: the mean over 5 points spread evenly across the face
//!   diameter (along the surface tangent) of each point's pressure, 0 for a
//!   dry point. A point is wet when the fluid fraction Σ_j V_j W at the face
//!   point is at least half of what a full lattice gives there (fluid from
//!   one spacing off the face on, the spacing √(m/ρ0) of the fluid
//!   particles): the level the gauges take as the free surface. A wet
//!   point's pressure is the Shepard-normalised Σ_j p_j V_j W / Σ_j V_j W at
//!   the point 2h along the normal from it, moved to the face's height with
//!   the hydrostatic gradient ρ0 |g| from the kernel-weighted mean height of
//!   the particles summed: the first fluid column of a repulsive-force wall
//!   is held above the hydrostatic pressure by the wall's force, and 2h off
//!   the kernel only grazes it; the weighted mean height removes the
//!   Shepard mean's bias near a free surface (it reads the pressure at the
//!   mean height of the water below the point) and brings a floor's or a
//!   ceiling's sample back to the face. Written in Pa relative to the
//!   solver's zero (atmospheric).
//!
//! # Sampling
//!
//! Sample k is at time k/rate exactly (the `time` column is k/rate printed
//! as the shortest decimal of that f64). The solver's steps are variable, so
//! each sample time passed by a step is linearly interpolated between the
//! values after the previous step and after this one. To save time the
//! probes are evaluated only after steps that end within 2 dt of the next
//! sample time or pass it; should dt more than double in one step, the
//! interpolation spans the last evaluated step instead of the previous one. The first sample is the first k/rate at or
//! after the start (time 0 for a new run). A restart run (run type 1 or 3)
//! goes on from the last frame, which may lie before the first run's last
//! samples: it keeps the existing files' rows before its start time (when
//! their header matches) and writes its own after them, so each k appears
//! once.
//!
//! # Output
//!
//! `gauges.csv` (m) and `pressure.csv` (Pa): header `time,NAME,...`, one row
//! per sample, values as `{:.6e}`. Each file is written only when its list
//! is non-empty, and flushed at every frame (PART file) and at the end.

use crate::error::{Error, Result};
use crate::solver::{Common, Real};
use serde::Deserialize;
use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::Path;
use toml::Spanned;

mod list;
mod sample;

use sample::*;

/// Name of the probe list in the case folder.
pub const FILE: &str = "PROBES";
/// Points across a transducer face.
pub const FACE_POINTS: usize = 5;

/// A wave gauge: a vertical line at x.
#[derive(Debug, Clone, PartialEq)]
pub struct Gauge {
    pub name: String,
    pub x: f64,
}

/// A pressure transducer: the face centre, its diameter and the outward
/// unit normal of the surface it sits on.
#[derive(Debug, Clone, PartialEq)]
pub struct Transducer {
    pub name: String,
    pub x: f64,
    pub z: f64,
    pub diameter: f64,
    pub normal: [f64; 2],
}

/// The parsed probe list, before it meets a solver state.
#[derive(Debug, Clone, PartialEq)]
pub struct ProbeList {
    pub rate: f64,
    pub still_water: Option<f64>,
    pub gauges: Vec<Gauge>,
    pub transducers: Vec<Transducer>,
    /// 1-based line of each gauge's x and each transducer's position, for
    /// the checks against the particles.
    gauge_lines: Vec<usize>,
    transducer_lines: Vec<usize>,
}

/// How far along the normal from the face a transducer's pressure is
/// sampled, in h. At one h (the first version) the kernel leaned on the
/// first fluid column of a repulsive-force wall, which the wall's force
/// holds some 12 % above the hydrostatic pressure (measured in a still flume
/// at dx = 0.02: +250 to +300 Pa at z = 0.15 to 0.27 m in that column, the
/// next columns within 50 Pa); at 2h the kernel only grazes it.
pub const SAMPLE_OFFSET: f64 = 2.0;

/// A face point is wet when the fluid fraction there is at least this part
/// of a full lattice's (the level the gauges take as the free surface).
pub const WET_FRACTION: f64 = 0.5;

/// One output file and the values of its previous evaluation.
struct Series {
    out: BufWriter<File>,
    path: String,
}

impl Series {
    /// Opens `name` in `dir` for writing. `resume_from`: a restart from
    /// that time, which keeps an existing file's rows before it (the run
    /// goes on from its last frame, which may lie before the previous run's
    /// last samples) when its header is the same, and appends after them.
    fn open(dir: &Path, name: &str, header: &[String], resume_from: Option<f64>) -> Result<Series> {
        let p = dir.join(name);
        let head = format!("time,{}", header.join(","));
        let mut kept = String::new();
        if let (Some(t0), true) = (resume_from, p.exists()) {
            let old = std::fs::read_to_string(&p).map_err(|e| Error::io(&p, e))?;
            let mut lines = old.lines();
            if lines.next() == Some(head.as_str()) {
                for l in lines {
                    let t: f64 = match l.split(',').next().and_then(|f| f.parse().ok()) {
                        Some(t) => t,
                        None => break,
                    };
                    if t >= t0 {
                        break;
                    }
                    kept.push_str(l);
                    kept.push('\n');
                }
            }
        }
        let f = File::create(&p).map_err(|e| Error::io(&p, e))?;
        let mut s = Series {
            out: BufWriter::new(f),
            path: p.display().to_string(),
        };
        s.line(&head)?;
        write!(s.out, "{}", kept).map_err(|e| Error::file(&s.path, e.to_string()))?;
        Ok(s)
    }
    fn line(&mut self, l: &str) -> Result<()> {
        writeln!(self.out, "{}", l).map_err(|e| Error::file(&self.path, e.to_string()))
    }
    fn row(&mut self, t: f64, v: &[f64]) -> Result<()> {
        let mut l = format!("{}", t);
        for x in v {
            l.push_str(&format!(",{:.6e}", x));
        }
        self.line(&l)
    }
    fn flush(&mut self) -> Result<()> {
        self.out
            .flush()
            .map_err(|e| Error::file(&self.path, e.to_string()))
    }
}

/// The sampling state of [`Probes`] (saved in an exact checkpoint): the
/// next sample's index, the previous evaluation's time and values.
pub type ProbeState = crate::solver::observer::ObserverState;

/// The probes as the solver's observer: made from the case folder's PROBES
/// file, if it has one (pass `&InFolder` to [`crate::solver::run_observed`]).
pub struct InFolder;

impl crate::solver::observer::Observers for InFolder {
    fn open<X: Real>(
        &self,
        dir: &Path,
        c: &Common<X>,
    ) -> Result<Option<Box<dyn crate::solver::observer::Observer<X>>>> {
        Ok(Probes::open(dir, c)?.map(|p| Box::new(p) as _))
    }
    fn resume<X: Real>(
        &self,
        dir: &Path,
        c: &Common<X>,
        st: &ProbeState,
    ) -> Result<Option<Box<dyn crate::solver::observer::Observer<X>>>> {
        Ok(Probes::resume(dir, c, st)?.map(|p| Box::new(p) as _))
    }
    /// A row each 1/rate to tmax, at least two bytes a value.
    fn output_bytes<X: Real>(
        &self,
        dir: &Path,
        c: &Common<X>,
        span: f64,
    ) -> Result<Option<(f64, &'static str, String)>> {
        Ok(ProbeList::read(dir, c)?.map(|l| {
            let rows = (span * l.rate).floor();
            let columns = (2 + l.gauges.len() + l.transducers.len()) as f64;
            (
                rows * columns * 2.0,
                "PROBES",
                format!(
                    "rate = {} samples per second over the {span:e} s to tmax",
                    l.rate
                ),
            )
        }))
    }
}

impl<X: Real> crate::solver::observer::Observer<X> for Probes {
    fn after_step(&mut self, c: &Common<X>, frame: bool) -> Result<()> {
        Probes::after_step(self, c, frame)
    }
    fn flush(&mut self) -> Result<()> {
        Probes::flush(self)
    }
    fn state(&self) -> ProbeState {
        Probes::state(self)
    }
}

/// The probes of a run: what to measure, where to write, and the sampling
/// state.
pub struct Probes {
    list: ProbeList,
    still_water: f64,
    gauges: Option<Series>,
    pressure: Option<Series>,
    /// Index k of the next sample, at time k / rate.
    next: i64,
    /// Time and values (gauges then transducers) after the previous step.
    prev: (f64, Vec<f64>),
    near: Vec<Near>,
    /// Each transducer's fluid fraction at its face under full water (see
    /// [`full_fraction`]), for the wetness test.
    full: Vec<f64>,
}

impl Probes {
    /// The probes of the case in `dir`, None when it has no `PROBES` file.
    /// Call once the initial state is read (after getdata); writes the
    /// headers and the sample at the start time when it falls on k/rate.
    pub fn open<X: Real>(dir: &Path, c: &Common<X>) -> Result<Option<Probes>> {
        let Some(list) = ProbeList::read(dir, c)? else {
            return Ok(None);
        };
        let rate = list.rate;
        let t0 = c.clock.time as f64;
        // The first k with k/rate >= t0. The solver's time is single
        // precision, so a restart time meant as k/rate may sit a little off
        // it: within a thousandth of a sample interval counts as on it.
        let tol = 1e-3 / rate;
        let mut k = (t0 * rate).ceil() as i64;
        if ((k - 1) as f64 / rate - t0).abs() <= tol {
            k -= 1;
        }
        let restart = c.clock.i_restartRun == 1 || c.clock.i_restartRun == 3;
        let resume_from = restart.then(|| (k as f64 - 0.5) / rate);
        let mut pr = Probes::with_files(dir, c, list, resume_from)?;
        let v0 = pr.measure(c);
        if (k as f64 / rate - t0).abs() <= tol {
            pr.write(k as f64 / rate, &v0)?;
            k += 1;
        }
        pr.next = k;
        pr.prev = (t0, v0);
        Ok(Some(pr))
    }

    /// The sampling state, for an exact checkpoint: the next sample's
    /// index, the previous evaluation's time and values.
    pub fn state(&self) -> ProbeState {
        ProbeState {
            next: self.next,
            prev_time: self.prev.0,
            prev: self.prev.1.clone(),
        }
    }

    /// The probes of a run resumed from a checkpoint with state `st`: the
    /// files keep their rows before sample `st.next` and go on after them.
    pub fn resume<X: Real>(dir: &Path, c: &Common<X>, st: &ProbeState) -> Result<Option<Probes>> {
        let Some(list) = ProbeList::read(dir, c)? else {
            return Ok(None);
        };
        let from = (st.next as f64 - 0.5) / list.rate;
        let mut pr = Probes::with_files(dir, c, list, Some(from))?;
        pr.next = st.next;
        pr.prev = (st.prev_time, st.prev.clone());
        Ok(Some(pr))
    }

    /// The probes of `list` with their output files (see [`Series::open`]
    /// for `resume_from`); the sampling state still to be set.
    fn with_files<X: Real>(
        dir: &Path,
        c: &Common<X>,
        list: ProbeList,
        resume_from: Option<f64>,
    ) -> Result<Probes> {
        let names = |v: Vec<&String>| v.into_iter().cloned().collect::<Vec<_>>();
        let gauges = if list.gauges.is_empty() {
            None
        } else {
            Some(Series::open(
                dir,
                "gauges.csv",
                &names(list.gauges.iter().map(|g| &g.name).collect()),
                resume_from,
            )?)
        };
        let pressure = if list.transducers.is_empty() {
            None
        } else {
            Some(Series::open(
                dir,
                "pressure.csv",
                &names(list.transducers.iter().map(|t| &t.name).collect()),
                resume_from,
            )?)
        };
        let still_water = list.still_water.unwrap_or(c.phys.h_SWL as f64);
        let full = {
            // the lattice spacing from the fluid particles' mean volume at
            // the reference density, m / ρ0 (the solver keeps no spacing;
            // the masses do not change, so a resumed run gets the same
            // value); a case without fluid gets h
            let (nb, np) = (c.phys.nb.max(0) as usize, c.phys.np.max(0) as usize);
            let m: f64 = (nb + 1..=np).map(|j| c.part.pm[j] as f64).sum();
            let s = if np > nb && c.phys.rho0 > 0.0 {
                (m / (np - nb) as f64 / c.phys.rho0 as f64).sqrt()
            } else {
                c.kern.h as f64
            };
            list.transducers
                .iter()
                .map(|t| full_fraction(t, s, c.kern.h as f64))
                .collect()
        };
        Ok(Probes {
            list,
            still_water,
            gauges,
            pressure,
            next: 0,
            prev: (0.0, Vec::new()),
            near: Vec::new(),
            full,
        })
    }

    /// Every probe's value in the state `c`: gauges, then transducers.
    pub fn measure<X: Real>(&mut self, c: &Common<X>) -> Vec<f64> {
        let h = c.kern.h as f64;
        let reach = 2.0 * h;
        let mut v = Vec::with_capacity(self.list.gauges.len() + self.list.transducers.len());
        let mut near = std::mem::take(&mut self.near);
        for g in &self.list.gauges {
            fluid_near(c, |x, _| (x - g.x).abs() < reach, &mut near);
            v.push(surface_at(&near, g.x, h) - self.still_water);
        }
        let off = SAMPLE_OFFSET * h;
        let rho_g = c.phys.rho0 as f64 * (c.phys.grx as f64).hypot(c.phys.grz as f64);
        for (t, &full) in self.list.transducers.iter().zip(&self.full) {
            let faces = face_points(t, 0.0);
            let samples = face_points(t, off);
            // the box around the face and sample points and their supports
            let r = reach + 0.5 * (off + t.diameter);
            let (cx, cz) = (t.x + 0.5 * off * t.normal[0], t.z + 0.5 * off * t.normal[1]);
            fluid_near(
                c,
                |x, z| (x - cx).abs() < r && (z - cz).abs() < r,
                &mut near,
            );
            // a dry face point adds 0: the mean is over the whole face
            let sum: f64 = faces
                .iter()
                .zip(&samples)
                .filter(|(&(fx, fz), _)| fraction_at(&near, fx, fz, h) >= WET_FRACTION * full)
                .filter_map(|(&(_, fz), &s)| pressure_at(&near, s, fz, h, rho_g))
                .sum();
            v.push(sum / faces.len() as f64);
        }
        self.near = near;
        v
    }

    fn write(&mut self, t: f64, v: &[f64]) -> Result<()> {
        let ng = self.list.gauges.len();
        if let Some(s) = &mut self.gauges {
            s.row(t, &v[..ng])?;
        }
        if let Some(s) = &mut self.pressure {
            s.row(t, &v[ng..])?;
        }
        Ok(())
    }

    /// After a step: the samples whose times this step reached or passed,
    /// interpolated between the previous step's values and this state's;
    /// `flush` (a frame was written) flushes the files.
    pub fn after_step<X: Real>(&mut self, c: &Common<X>, flush: bool) -> Result<()> {
        let t1 = c.clock.time as f64;
        let rate = self.list.rate;
        // Evaluating is as costly as a good part of a step, so steps that
        // end more than two steps' length before the next sample time are
        // skipped: the step before the one that passes it is still
        // evaluated unless dt more than doubles in one step, and if it
        // does the interpolation simply spans the last evaluated step.
        if (self.next as f64 / rate) > t1 + 2.0 * c.clock.dt as f64 {
            if flush {
                self.flush()?;
            }
            return Ok(());
        }
        let v1 = self.measure(c);
        let (t0, v0) = std::mem::take(&mut self.prev);
        loop {
            let ts = self.next as f64 / rate;
            if ts > t1 {
                break;
            }
            let w = if t1 > t0 {
                ((ts - t0) / (t1 - t0)).clamp(0.0, 1.0)
            } else {
                1.0
            };
            let v: Vec<f64> = v0.iter().zip(&v1).map(|(a, b)| a + w * (b - a)).collect();
            self.write(ts, &v)?;
            self.next += 1;
        }
        self.prev = (t1, v1);
        if flush {
            self.flush()?;
        }
        Ok(())
    }

    /// Flushes both files.
    pub fn flush(&mut self) -> Result<()> {
        if let Some(s) = &mut self.gauges {
            s.flush()?;
        }
        if let Some(s) = &mut self.pressure {
            s.flush()?;
        }
        Ok(())
    }
}
