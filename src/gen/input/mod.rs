//! Port of the main program SPHYSICSgen_2D (Input): the option prompts, INDAT, IPART, matlabin, RESTART and the precision record, and precisionWrite.
//!
//! The prompts are printed and the answers read in the original's order, so
//! any case file made for the original drives this port the same way.
//! Where the original stops on a bad answer this port returns an error
//! naming the line of the case file and the value; it also rejects the
//! option values the original accepts silently but that give a case the
//! solver cannot run (a kernel 4, a boundary type 3, ...).
//!
//! Deviations, all about files other than the case data: no SPHYSICS.mak is
//! written (the compiler choice is read and accepted), and instead of the
//! solver's precision include file a one-record file `PRECISION` is written
//! in the case folder.
#![allow(non_snake_case, clippy::too_many_arguments)]

use super::Gen;
use crate::error::{Error, Result};
use crate::fortran::edit::{e32, e64, es32, es64, f32_, i as ifmt};
use crate::fortran::intrinsics::{fmax, fmin, powc64, powr32};
use crate::fortran::{Item, Slot};

mod options;
mod write;

/// Name of the precision record written into the case folder.
pub const PRECISION_FILE: &str = "PRECISION";

/// The single record of [`PRECISION_FILE`] for kind 4 or 8.
pub fn precision_record(kind_XZ: i32) -> String {
    format!(
        "{}  kind_XZ: 4 = single, 8 = double precision positions (written by sphysicsgen2d)",
        kind_XZ
    )
}

/// Bytes the generator holds per particle: its arrays (grown by doubling)
/// and the text of IPART and its companions, built in memory and written at
/// the end. A round figure, only compared against the memory limit.
pub const GEN_BYTES_PER_PARTICLE: u64 = 256;

/// The main program's own values that one of its sections sets and a later
/// one reads (its locals in the original), passed from step to step.
#[derive(Default)]
struct MainLocals {
    /// Gravity, passed to the geometry routines.
    g: f32,
    /// 1 / gamma, passed to the geometry routines.
    expont: f32,
    /// The sound-speed coefficient (0 for the ideal gas).
    coef: f32,
    /// The initial TE (ideal gas only).
    TE0: f32,
    /// The wall viscosity of the repulsive-force boundaries.
    visc_wall: f32,
    /// The fixed eps written to INDAT.
    eps: f32,
    /// Steps between Verlet corrections, density filter passes and
    /// Hughes & Graham corrections (0 where not used).
    ndt_VerletPerform: i32,
    ndt_FilterPerform: i32,
    ndt_DBCPerform: i32,
    /// Vorticity printing (1 = yes).
    i_vort: i32,
    /// Particle spacings from the geometry routines.
    dx: f64,
    dy: f32,
    dz: f64,
    /// Variable time step (1 = yes).
    ivar_dt: i32,
    /// Detailed recording: interval, start and end.
    dtrec_det: f32,
    t_sta_det: f32,
    t_end_det: f32,
    /// h = coefficient * the diagonal of the spacing.
    coefficient: f32,
    /// The TVD slope limiter (0 without a Riemann solver).
    beta_lim: f32,
}

impl Gen {
    /// An error at the case-file line just read.
    pub(crate) fn bad_line(&self, message: String) -> Error {
        Error::at(self.inp.name(), self.inp.line().max(1), message)
    }

    /// A value just read that breaks `rule` ("must be ..."): the case file,
    /// its line and the value.
    pub(crate) fn require(&self, what: &str, value: f32, ok: bool, rule: &str) -> Result<()> {
        if ok && value.is_finite() {
            Ok(())
        } else {
            Err(self.bad_line(format!("{} = {}: it must be {}", what, value, rule)))
        }
    }

    /// Refuse a piece of the case that would make more particles than the
    /// memory limit holds (see [`crate::solver::limits`]), before any is
    /// made: `what` names the piece and its values; the error is on the
    /// line just read.
    pub(crate) fn check_count(&self, what: &str, count: f64) -> Result<()> {
        if let Some((lim, whose)) = crate::solver::limits::limit()? {
            let bytes = count * GEN_BYTES_PER_PARTICLE as f64;
            // A NaN count is refused too.
            if bytes.is_nan() || bytes > lim as f64 {
                return Err(self.bad_line(format!(
                    "{} makes about {:.1e} particles, which need about {}, more than {} ({})",
                    what,
                    count,
                    crate::solver::limits::human(bytes.min(u64::MAX as f64) as u64),
                    whose,
                    crate::solver::limits::human(lim)
                )));
            }
        }
        Ok(())
    }

    /// An option read from the case file that is out of range.
    pub(crate) fn bad_option(&self, what: &str, value: i32, allowed: &str) -> Error {
        self.bad_line(format!(
            "{} = {} is not a valid option (expected {})",
            what, value, allowed
        ))
    }

    /// Read one INTEGER option and check it against `allowed`.
    fn read_option(
        &mut self,
        prompt: &str,
        what: &str,
        allowed: &[i32],
        names: &str,
    ) -> Result<i32> {
        let mut v = 0;
        self.read(&mut [Slot::I(&mut v)], prompt)?;
        // The table of input values has already checked the option; this
        // only guards a prompt missing from it.
        if !allowed.contains(&v) {
            return Err(self.bad_option(what, v, names));
        }
        Ok(v)
    }

    /// Port of the main program SPHYSICSgen_2D.
    pub fn main_program(&mut self) -> Result<()> {
        let mut m = MainLocals::default();
        self.print_banner();
        self.read_starting_options()?;
        self.read_kernel_and_stepping(&mut m)?;
        self.read_density_filter(&mut m)?;
        self.read_kernel_correction()?;
        self.set_constants(&mut m);
        self.read_viscosity()?;
        self.read_vorticity(&mut m)?;
        self.read_eos_and_depth()?;
        self.read_sound_speed(&mut m)?;
        self.read_boundary_type(&mut m)?;
        self.read_geometry(&mut m)?;
        self.read_output_times(&mut m)?;
        self.read_time_step(&mut m)?;
        self.print_stability_checks(&m);
        self.read_riemann_solver(&mut m)?;
        self.write_indat(&mut m);
        self.check_particles(&m)?;
        self.write_ipart();
        self.write_matlabin_and_restart();
        self.read_compiler_and_precision()?;
        self.print_summary();
        Ok(())
    }

    /// SPHYSICSgen_2D, opening: the licence notice and the program's title.
    fn print_banner(&mut self) {
        self.say(&[]);
        self.say_str("<SPHYSICS>  Copyright (C) <2009>");
        self.say_str("<Prof. Robert Dalrymple, Prof. M. Gomez Gesteira, ");
        self.say_str("Dr Benedict Rogers, Dr Alejandro Crespo, ");
        self.say_str("Dr Muthukumar Narayanaswamy, Dr Shan Zou, & Dr Andrea Panizzo >");
        self.say_str("This program comes with ABSOLUTELY NO WARRANTY;    ");
        self.say_str("This is free software, and you are welcome to      ");
        self.say_str("redistribute it under conditions stated in         ");
        self.say_str("the GPL License;                                   ");
        self.say(&[]);
        self.say_str(" ---    SPHYSICSgen_2D.F     ---");
        self.say_str(" ---   GENERATING GEOMETRY   ---");
        self.say_str(" ---   Distributed under     ---");
        self.say_str(" ---    the GPL License      ---");
        self.say(&[]);
    }

    /// SPHYSICSgen_2D, starting options: new run or restart, with or without checkpointing.
    fn read_starting_options(&mut self) -> Result<()> {
        self.say_str("Choose Starting options:   Start new RUN = 0 ");
        self.say_str("                       : Restart old RUN = 1 ");
        self.say_str("     with CheckPointing:   Start new RUN = 2 ");
        self.say_str("                       : Restart old RUN = 3 ");
        self.c.clock.i_restartRun = self.read_option(
            "Choose Starting options",
            "starting option",
            &[0, 1, 2, 3],
            "0 new run, 1 restart, 2 new run with checkpointing, 3 restart with checkpointing",
        )?;
        self.say(&[Item::I(self.c.clock.i_restartRun)]);
        Ok(())
    }

    /// SPHYSICSgen_2D, geometry of the zone: its choice, the lattice, the routine that builds it.
    fn read_geometry(&mut self, m: &mut MainLocals) -> Result<()> {
        self.say_str(" Geometry of the zone");
        self.say_str(" (1) BOX ");
        self.say_str(" (2) BEACH ");
        self.say_str(" (3) EXTERNALLY FIXED GEOMETRY ");
        let mut i_geometry = 0;
        self.read(&mut [Slot::I(&mut i_geometry)], "Geometry of the zone")?;
        self.c.domain.i_geometry = i_geometry;
        self.say(&[Item::I(i_geometry)]);
        if !(1..=3).contains(&i_geometry) {
            self.say(&[Item::I(i_geometry), Item::S(" is not a valid Geometry")]);
            return Err(self.bad_option(
                "geometry of the zone",
                i_geometry,
                "1 box, 2 beach or 3 externally fixed geometry",
            ));
        }
        if i_geometry != 3 {
            self.say_str("Fluid Particle Lattice Structure ??");
            self.say_str(" (1) SC; (2) BCC");
            self.c.phys.lattice = self.read_option(
                "Fluid Particle Lattice Structure ??",
                "lattice",
                &[1, 2],
                "1 SC or 2 BCC",
            )?;
            self.say(&[Item::S("Lattice Type = "), Item::I(self.c.phys.lattice)]);
            self.c.phys.vnorm_mass = if self.c.phys.lattice == 1 { 1.0 } else { 0.5 };
        }

        let (g, expont) = (m.g, m.expont);
        let (dx, dy, dz) = (&mut m.dx, &mut m.dy, &mut m.dz);
        match i_geometry {
            // the AAU flume (crate::flume) replaces the box
            1 => match self.flume.clone() {
                Some(geo) => self.flume_geometry(&geo, g, expont, dx, dy, dz)?,
                None => self.box_(g, expont, dx, dy, dz)?,
            },
            2 => self.beach(g, expont, dx, dy, dz)?,
            _ => self.external_geometry(dx, dy, dz)?,
        }
        Ok(())
    }

    /// SPHYSICSgen_2D, output times: tmax, out, first recording time, detailed recording.
    fn read_output_times(&mut self, m: &mut MainLocals) -> Result<()> {
        m.eps = 0.5;

        self.say_str(" please input the tmax and out:");
        let (mut tmax, mut out) = (0f32, 0f32);
        self.read(
            &mut [Slot::R4(&mut tmax), Slot::R4(&mut out)],
            "please input the tmax and out:",
        )?;
        self.c.clock.tmax = tmax;
        self.c.clock.out = out;
        self.say(&[Item::R4(tmax), Item::R4(out)]);
        self.say_str(" initial recording time");
        let mut trec_ini = 0f32;
        self.read(&mut [Slot::R4(&mut trec_ini)], "initial recording time")?;
        self.c.clock.trec_ini = trec_ini;
        self.say(&[Item::R4(trec_ini)]);
        self.say_str(" For detailed recording during RUN");
        self.say_str(" step, start, end");
        self.read(
            &mut [
                Slot::R4(&mut m.dtrec_det),
                Slot::R4(&mut m.t_sta_det),
                Slot::R4(&mut m.t_end_det),
            ],
            "For detailed recording during RUN: step, start, end",
        )?;
        self.say(&[
            Item::R4(m.dtrec_det),
            Item::R4(m.t_sta_det),
            Item::R4(m.t_end_det),
        ]);
        Ok(())
    }

    /// SPHYSICSgen_2D, time step: dt (fixed or variable), CFL number, smoothing-length coefficient.
    fn read_time_step(&mut self, m: &mut MainLocals) -> Result<()> {
        self.c.clock.time = 0.0;
        self.say_str("input dt:, Variable time step (1=y)");
        let mut dt = 0f32;
        let mut ivar_dt = 0;
        self.read(
            &mut [Slot::R4(&mut dt), Slot::I(&mut ivar_dt)],
            "input dt:, Variable time step (1=y)",
        )?;
        self.c.clock.dt = dt;
        m.ivar_dt = ivar_dt;
        self.say(&[Item::R4(dt), Item::I(ivar_dt)]);

        self.say_str("CFL number (0.1 - 0.5)");
        let mut CFL_number = 0f32;
        self.read(&mut [Slot::R4(&mut CFL_number)], "CFL number (0.1 - 0.5)")?;
        self.c.clock.CFL_number = CFL_number;
        self.say(&[Item::R4(CFL_number)]);

        self.say_str(" h=coefficient*sqrt(dx*dx+dy*dy+dz*dz)");
        self.say_str(" Coefficient ??");
        let mut coefficient = 0f32;
        self.read(
            &mut [Slot::R4(&mut coefficient)],
            "h=coefficient*sqrt(dx*dx+dy*dy+dz*dz): Coefficient ??",
        )?;
        m.coefficient = coefficient;
        self.say(&[Item::R4(coefficient)]);
        Ok(())
    }

    /// SPHYSICSgen_2D, stability checks: the Courant and viscous limits on dt (advice only).
    fn print_stability_checks(&mut self, m: &MainLocals) {
        let (dx, dz, dt) = (m.dx, m.dz, self.c.clock.dt);
        let Cr = self.c.clock.CFL_number;
        let (Cmax, dtmax) = self.courant_dtmax(m);
        self.say(&[]);
        self.say_str("--- Courant Stability Check ---");
        self.say(&[Item::S("Courant No. Cr = "), Item::R4(Cr)]);
        self.say(&[Item::S("B    =           "), Item::R4(self.c.phys.B)]);
        self.say(&[Item::S("Cmax =           "), Item::R4(Cmax)]);
        self.say(&[Item::S("dtmax: "), Item::R4(dtmax)]);
        if dtmax < dt {
            self.say_str("dt is TOO big!!!!");
            self.say(&[Item::S("suggest: "), Item::R4(dtmax)]);
        }
        self.say(&[]);
        self.say_str("--- Viscous Stability Check ---");
        self.say(&[Item::S("Kinematic Viscosity"), Item::R4(1.0e-6)]);
        self.say(&[Item::S("Visc =           "), Item::R4(1.0e-6)]);
        let dtmax = ((Cr as f64 * powc64(fmin(dx, dz), 2)) / (101.0f32 * 1.0e-6f32) as f64) as f32;
        self.say(&[Item::S("dtmax: "), Item::R4(dtmax)]);
        if dtmax < dt {
            self.say_str("dt is TOO big!!!!");
            self.say(&[Item::S("suggest: "), Item::R4(dtmax)]);
        }
        self.say(&[]);
        self.say(&[Item::S("dt: "), Item::R4(dt)]);
        self.say(&[]);
    }

    /// The largest sound speed and the Courant limit on dt from the CFL
    /// number, B and the spacing (the original computes them twice, before
    /// and after the Riemann solver is read, the same way).
    fn courant_dtmax(&self, m: &MainLocals) -> (f32, f32) {
        let (B, gamma, rho0) = (self.c.phys.B, self.c.phys.gamma, self.c.phys.rho0);
        let Cr = self.c.clock.CFL_number;
        let Cmax = (B * gamma / rho0).sqrt();
        let Vmax = fmax(1.1f32 * Cmax, Cmax);
        let dtmax = ((Cr as f64 * fmin(m.dx, m.dz)) / Vmax as f64) as f32;
        (Cmax, dtmax)
    }
}
