//! Port of SPHYSICS_2D, the solver of SPHysics 2D v2.2.000, in faithful mode:
//! run in a case folder it reads INDAT, IPART and the companion files and
//! writes the same files as the original, bit for bit.
//!
//! The original links one routine file per option (kernel, time stepping,
//! boundary condition, filter, ...); here the choice is made once at
//! start-up ([`parameters::Options`]) and matched outside the hot pair loop.
//! The modules follow the documented F95 rewrite of SPHysics:
//! [`parameters`], [`getdata`], [`linklist`], [`kernels`],
//! [`calc_viscosity`], [`calculations`], [`density_filter`], [`marching`],
//! [`particle_interaction`], [`moving_obj`], [`output`].
//!
//! The state is [`common::Common`], generic over the position type
//! ([`real::Real`]: f32 for kind_XZ = 4, f64 for 8), chosen by [`run`].
#![allow(non_snake_case)]
// Ported loops keep the Fortran index form and argument lists so the two
// read side by side.
#![allow(
    clippy::too_many_arguments,
    clippy::needless_range_loop,
    clippy::manual_range_contains
)]

pub mod backend;
pub mod calc_viscosity;
pub mod calculations;
pub mod checkpoint;
pub mod common;
pub mod density_filter;
pub mod fast;
pub mod getdata;
pub mod health;
pub mod kernel_correction;
pub mod kernels;
pub mod limits;
pub mod linklist;
pub mod marching;
pub mod marching_beeman;
pub mod marching_conservative;
pub mod marching_symplectic;
pub mod marching_verlet;
pub mod moving_obj;
pub mod numerics;
pub mod observer;
pub mod output;
pub mod parameters;
pub mod particle_interaction;
pub mod real;
pub mod routines;
pub mod settle;
pub mod sweep;

use crate::error::{Error, Result};
use crate::fortran::listwrite::Item;
use crate::fortran::{ListReader, Slot};
use std::io::Write;
use std::path::{Path, PathBuf};

mod start;

pub use common::Common;
pub use parameters::Options;
pub use real::Real;

/// The solver: COMMON state, the routine selection and the output units.
pub struct Sph<X: Real> {
    /// All COMMON blocks.
    pub c: Common<X>,
    /// Routine selection (set by getdata).
    pub opt: Options,
    /// Output units.
    pub io: output::Io,
    /// Locals of the step routines, kept here so those routines can be split
    /// into functions. The predictor-corrector, symplectic and Verlet steps
    /// assign them before use in every step; Beeman reads them from the step
    /// before (see [`marching_beeman`] for that deliberate deviation).
    pub ddt_p: f32,
    pub ddt_c: f32,
    /// Run switches beyond the case files (see [`parameters::Switches`]).
    pub switches: parameters::Switches,
    /// The worker threads of the pair sweeps (see [`sweep`]).
    pub par: sweep::Par,
    /// Called after every step with (time, tmax, itime), e.g. for a progress
    /// line on stderr; it sees the state but writes nothing of the run.
    pub progress: Option<Progress>,
    /// The sampled piston series, when the paddle file is a position series.
    pub sampled_paddle: Option<moving_obj::SampledPaddle>,
    /// State of the after-step checks (see [`health`]).
    pub health: health::Health,
    /// The real INDAT values as read, with their line (for messages).
    pub indat_reals: Vec<(&'static str, usize, f32)>,
    /// The line of each integer INDAT value (for messages).
    pub indat_lines: Vec<(&'static str, usize)>,
    /// INDAT's values as read, checked against the table of input values
    /// ([`crate::inputs`]).
    pub indat_seen: crate::inputs::Seen,
    /// Fast mode's caches (its neighbour list and the values it walks),
    /// empty in the faithful mode: see [`backend`], the one place that
    /// chooses between the two.
    pub fast: fast::State<X>,
}

/// A step observer: (simulated time, tmax, step number).
pub type Progress = Box<dyn FnMut(f32, f32, i32) + Send>;

impl<X: Real> Sph<X> {
    /// A solver working in `dir`, screen output to `scr`.
    pub fn new(dir: impl Into<PathBuf>, scr: Box<dyn Write + Send>) -> Self {
        Sph {
            c: Common::new(),
            opt: Options {
                kernel: parameters::KernelKind::Wendland5,
                stepping: parameters::TimeStepping::PredictorCorrector,
                bc: parameters::Boundary::Dalrymple,
                floating_bodies: false,
                filter: parameters::DensityFilter::None,
                viscosity: parameters::ViscosityKind::Artificial,
                eos: parameters::EquationOfState::Tait,
                correction: parameters::KernelCorrection::None,
                riemann: parameters::Riemann::None,
                conservative: false,
                monaghan_ang_mom: false,
            },
            io: output::Io::new(dir, scr),
            ddt_p: 0.0,
            ddt_c: 0.0,
            switches: parameters::Switches::default(),
            par: sweep::Par::serial(),
            progress: None,
            sampled_paddle: None,
            health: health::Health::default(),
            indat_reals: Vec::new(),
            indat_lines: Vec::new(),
            indat_seen: Default::default(),
            fast: Default::default(),
        }
    }

    /// Port of the main program SPHYSICS (SPHYSICS_2D.f), without the CPU
    /// timing, which the caller adds; with `--resume`, the same from the
    /// state of an exact checkpoint (see [`checkpoint`]).
    pub fn main_program<O: observer::Observers>(&mut self, obs: &O) -> Result<()> {
        let g = 9.81f32;
        let (mut probes, mut main_loop) = if self.switches.resume {
            self.resume_start(obs)?
        } else {
            (self.fresh_start(g, obs)?, checkpoint::LoopState::default())
        };
        let frames_before = self.c.clock.ngrab;
        self.main_loop(g, &mut probes, &mut main_loop)?;
        if let Some(p) = probes.as_mut() {
            p.flush()?;
        }
        // A resumed run's frames before the interrupt count as its own.
        let wrote =
            self.c.clock.ngrab != frames_before || (self.switches.resume && self.c.clock.ngrab > 0);
        if !wrote {
            let _ = writeln!(
                std::io::stderr(),
                "sphysics2d: warning: the run reached time {:e} (tmax = {:e}) without writing a \
                 frame (out = {:e}, {} steps): its state is only in EPART",
                self.c.clock.time,
                self.c.clock.tmax,
                self.c.clock.out,
                self.c.clock.itime
            );
        }

        output::poute(&self.c, self.opt.conservative, &mut self.io, 33, "EPART")?;
        self.io.both(&[Item::S("End ")])?;
        self.remove_checkpoint()
    }

    /// The main loop of SPHYSICS, from the state between two steps to tmax
    /// (or to an interrupt, which saves a checkpoint).
    fn main_loop(
        &mut self,
        g: f32,
        probes: &mut observer::Observed<X>,
        main_loop: &mut checkpoint::LoopState,
    ) -> Result<()> {
        let checkpoint::LoopState {
            mut tdetail,
            mut ngrabdet,
        } = *main_loop;
        while self.c.clock.time < self.c.clock.tmax {
            self.c.clock.visc_dt = 0.0;
            let c = &mut self.c;
            c.clock.ipoute = if (c.clock.time - c.clock.trec_ini)
                - c.clock.out * (c.clock.ngrab as f32)
                >= c.clock.out
            {
                1
            } else {
                0
            };

            let time_before = self.c.clock.time;
            self.step_checked()?;
            settle::damp(&mut self.c, self.par.settle_time, time_before);

            self.c.clock.itime += 1;
            self.c.clock.time += self.c.clock.dt;
            if let Some(p) = self.progress.as_mut() {
                p(self.c.clock.time, self.c.clock.tmax, self.c.clock.itime);
            }
            let c = &self.c;
            self.health
                .check_health(&c.clock, &c.part, &c.phys, &c.cells, time_before)?;

            self.write_frame_or_count()?;

            if self.c.phys.i_DensityFilter > 0
                && self.c.clock.itime / self.c.filter.ndt_FilterPerform
                    * self.c.filter.ndt_FilterPerform
                    == self.c.clock.itime
            {
                self.make_room_for_filter();
                self.density_filter()?;
            }

            if self.c.clock.grab_E > self.c.clock.out || self.c.clock.time == self.c.clock.trec_ini
            {
                let c = &self.c;
                calculations::energy(&c.part, &c.phys, &c.bp, &c.clock, &mut self.io, g)?;
                self.c.clock.grab_E = 0.0;
            } else {
                self.c.clock.grab_E += self.c.clock.dt;
            }

            self.detailed_frame(&mut tdetail, &mut ngrabdet)?;

            if let Some(p) = probes.as_mut() {
                p.after_step(&self.c, self.c.clock.ipoute == 1)?;
            }
            if let Some(sig) = crate::signals::pending() {
                *main_loop = checkpoint::LoopState { tdetail, ngrabdet };
                return self.stop_interrupted(sig, probes, *main_loop);
            }
            if self
                .switches
                .stop_after
                .is_some_and(|n| self.c.clock.itime >= n)
            {
                break;
            }
        }
        *main_loop = checkpoint::LoopState { tdetail, ngrabdet };
        Ok(())
    }

    /// One step, refused when its first time step is one the run cannot
    /// take (`health::check_first_step`): a fixed step is known before it
    /// is taken, a variable one once the step has computed it (before
    /// anything of it is written).
    fn step_checked(&mut self) -> Result<()> {
        if self.c.clock.ivar_dt == 0 {
            health::check_first_step(
                &self.c.clock,
                &self.indat_reals,
                self.c.clock.time + self.c.clock.dt,
            )?;
        }
        self.step()?;
        health::check_first_step(
            &self.c.clock,
            &self.indat_reals,
            self.c.clock.time + self.c.clock.dt,
        )
    }

    /// The main loop after a step: a frame (PART_nnnn, and VORT_nnnn with
    /// the vorticity) with its RESTART record when one is due, else the
    /// time since the last frame counted on.
    fn write_frame_or_count(&mut self) -> Result<()> {
        if self.c.clock.ipoute == 1 {
            self.c.clock.ngrab += 1;
            let supp = crate::fortran::edit::im(self.c.clock.ngrab, 4, 4);
            let name = format!("PART_{}", supp);
            let name40 = format!("{:<40}", name);
            self.io.log(&[Item::S(&name40)])?;
            self.io.say(&[Item::S(&name40)]);
            if self.c.visc.i_vort == 1 {
                self.io.open_unit(24, &format!("VORT_{}", supp))?;
            }
            output::poute(&self.c, self.opt.conservative, &mut self.io, 23, &name)?;
            self.io.close_unit(24)?;

            let restart = format!(
                "{}{}{}{}\n",
                crate::fortran::edit::i(self.c.clock.itime, 8),
                crate::fortran::edit::e32(self.c.clock.time, 16, 8),
                crate::fortran::edit::i(self.c.clock.ngrab, 8),
                crate::fortran::edit::e32(self.c.clock.dt, 16, 8)
            );
            self.io.write_file("RESTART", restart.as_bytes())?;
            self.c.clock.grab_P = 0.0;
        } else {
            self.c.clock.grab_P += self.c.clock.dt;
        }
        Ok(())
    }

    /// The main loop after a step: a detailed frame (DETPART_nnnn) when the
    /// detailed interval is due within its window.
    fn detailed_frame(&mut self, tdetail: &mut f32, ngrabdet: &mut i32) -> Result<()> {
        *tdetail += self.c.clock.dt;
        if self.c.clock.time >= self.c.clock.t_sta_det
            && self.c.clock.time <= self.c.clock.t_end_det
            && *tdetail >= self.c.clock.dtrec_det
        {
            *tdetail = 0.0;
            *ngrabdet += 1;
            let name = format!("DETPART_{}", crate::fortran::edit::im(*ngrabdet, 4, 4));
            self.io.say(&[Item::S(&format!("{:<40}", name))]);
            output::poute(&self.c, self.opt.conservative, &mut self.io, 53, &name)?;
        }
        Ok(())
    }

    /// The main loop on an interrupt: the probes flushed, the checkpoint
    /// written, and the interrupt's error (always an `Err`).
    fn stop_interrupted(
        &mut self,
        sig: i32,
        probes: &mut observer::Observed<X>,
        main_loop: checkpoint::LoopState,
    ) -> Result<()> {
        if let Some(p) = probes.as_mut() {
            p.flush()?;
        }
        let st = probes.as_ref().map(|p| p.state());
        // Without its checkpoint the run can still restart from its
        // last frame: say so, and still stop as interrupted.
        if let Err(e) = self.write_checkpoint(main_loop, st) {
            let _ = writeln!(std::io::stderr(), "sphysics2d: error: {}", e);
            self.health.checkpoint_failed = true;
        }
        Err(self.interrupted(sig))
    }

    /// The closing CPU-time lines (`time_begin`, `time_end`, `Time of
    /// operation`) to sph.out and the screen.
    pub fn cpu_time_lines(&mut self, time_begin: f32, time_end: f32) -> Result<()> {
        let lines: [(&str, f32); 3] = [
            ("time_begin", time_begin),
            ("time_end", time_end),
            ("Time of operation was", time_end - time_begin),
        ];
        for (s, t) in lines {
            self.io
                .log(&[Item::S(s), Item::R4(t), Item::S("seconds")])?;
        }
        for (s, t) in lines {
            self.io.say(&[Item::S(s), Item::R4(t), Item::S("seconds")]);
        }
        Ok(())
    }
}

/// kind_XZ of a case: `--precision` if given, else the first record of the
/// case's `PRECISION` file (read list-directed).
pub fn precision_of(dir: &Path, cli: Option<i32>) -> Result<i32> {
    let k = match cli {
        Some(k) => k,
        None => {
            let p = dir.join("PRECISION");
            if !p.exists() {
                return Err(Error::file(
                    "PRECISION",
                    "no PRECISION file in the case folder and no --precision 4|8 given: \
                     the position precision (kind_XZ) is unknown (the generator \
                     sphysicsgen2d writes PRECISION)",
                ));
            }
            let mut r = ListReader::open(&p)?;
            let mut k = 0i32;
            r.read(&mut [Slot::I(&mut k)], "kind_XZ (4 or 8)")
                .map_err(|e| Error {
                    file: "PRECISION".into(),
                    ..e
                })?;
            k
        }
    };
    if k != 4 && k != 8 {
        return Err(Error::file(
            "PRECISION",
            format!("kind_XZ = {} is not a valid precision (4 or 8)", k),
        ));
    }
    Ok(k)
}

/// `CPU_TIME`: the CPU seconds (user + system) of this process. Linux:
/// from /proc/self/stat (clock ticks of 1/100 s); elsewhere the wall-clock
/// time since `start`.
fn cpu_time(start: std::time::Instant) -> f32 {
    let from_proc = || -> Option<f32> {
        let s = std::fs::read_to_string("/proc/self/stat").ok()?;
        let rest = &s[s.rfind(')')? + 1..];
        let f: Vec<&str> = rest.split_whitespace().collect();
        let utime: u64 = f.get(11)?.parse().ok()?;
        let stime: u64 = f.get(12)?.parse().ok()?;
        Some((utime + stime) as f32 / 100.0)
    };
    from_proc().unwrap_or_else(|| start.elapsed().as_secs_f32())
}

fn run_kind<X: Real, O: observer::Observers>(
    dir: &Path,
    scr: Box<dyn Write + Send>,
    sw: parameters::Switches,
    progress: Option<Progress>,
    obs: &O,
) -> Result<()> {
    let start = std::time::Instant::now();
    let time_begin = cpu_time(start);
    let mut s: Sph<X> = Sph::new(dir, scr);
    s.switches = sw;
    s.par = sweep::Par::new(sw.threads).map_err(|e| Error::file("sphysics2d", e))?;
    // The mode and density diffusion: the flags, the folder's NUMERICS
    // (a flume case's), the environment.
    let chosen = numerics::choose(dir, sw.fast, sw.faithful)?;
    if let Some(line) = &chosen.line {
        let _ = writeln!(std::io::stderr(), "sphysics2d: {line}");
    }
    s.switches.fast = chosen.fast;
    s.par.fast = chosen.fast;
    s.par.delta = chosen.delta;
    s.par.wall_pressure = chosen.wall_pressure;
    s.par.filter_hydrostatic = chosen.filter_hydrostatic;
    s.par.visc_bound = chosen.visc_bound;
    s.par.settle_time = chosen.settle_time;
    s.par.fast_scalar = std::env::var("SPHYSICS_FAST_SCALAR").is_ok_and(|v| v.trim() == "1");
    s.par.fast_wide = std::env::var("SPHYSICS_FAST_WIDE").is_ok_and(|v| v.trim() == "1");
    s.par.fast_portable = std::env::var("SPHYSICS_FAST_PORTABLE").is_ok_and(|v| v.trim() == "1");
    s.progress = progress;
    let par = s.par.clone();
    let r = par.install(|| s.main_program(obs));
    match r {
        Ok(()) => {
            let time_end = cpu_time(start);
            s.cpu_time_lines(time_begin, time_end)?;
            s.io.flush_all()
        }
        Err(e) => {
            let _ = s.io.flush_all();
            Err(e)
        }
    }
}

/// Run the solver in the case folder `dir`, with position precision
/// `kind_xz` (4 or 8), screen output to `scr`.
pub fn run(dir: &Path, kind_xz: i32, scr: Box<dyn Write + Send>) -> Result<()> {
    run_with(dir, kind_xz, scr, parameters::Switches::default())
}

/// [`run`] with run switches (see [`parameters::Switches`]).
pub fn run_with(
    dir: &Path,
    kind_xz: i32,
    scr: Box<dyn Write + Send>,
    sw: parameters::Switches,
) -> Result<()> {
    run_observed(dir, kind_xz, scr, sw, None, &observer::Unobserved)
}

/// [`run_with`] with a progress hook (see [`Sph::progress`]) and the
/// maker of the run's observer (the probes: `crate::probes::InFolder`;
/// see [`observer`]).
pub fn run_observed<O: observer::Observers>(
    dir: &Path,
    kind_xz: i32,
    scr: Box<dyn Write + Send>,
    sw: parameters::Switches,
    progress: Option<Progress>,
    obs: &O,
) -> Result<()> {
    match kind_xz {
        4 => run_kind::<f32, O>(dir, scr, sw, progress, obs),
        8 => run_kind::<f64, O>(dir, scr, sw, progress, obs),
        k => Err(Error::file(
            "PRECISION",
            format!("kind_XZ = {} is not a valid precision (4 or 8)", k),
        )),
    }
}
