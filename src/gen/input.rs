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

    /// SPHYSICSgen_2D, kernel and time stepping: kernel, algorithm, Verlet correction interval.
    fn read_kernel_and_stepping(&mut self, m: &mut MainLocals) -> Result<()> {
        self.say_str("Choose KERNEL");
        self.say_str("Gaussian        = 1");
        self.say_str("Quadratic       = 2");
        self.say_str("Cubic- Spline   = 3");
        self.say_str("Quintic Wendland= 5");
        self.c.phys.i_kernel = self.read_option(
            "Choose KERNEL",
            "kernel",
            &[1, 2, 3, 5],
            "1 Gaussian, 2 quadratic, 3 cubic spline or 5 quintic Wendland",
        )?;
        self.say(&[Item::I(self.c.phys.i_kernel)]);

        self.say_str("Choose ALGORITHM");
        self.say_str("Predictor- Corrector = 1");
        self.say_str("Verlet               = 2");
        self.say_str("Symplectic           = 3");
        self.say_str("Beeman               = 4");
        self.c.phys.i_algorithm = self.read_option(
            "Choose ALGORITHM",
            "time-stepping algorithm",
            &[1, 2, 3, 4],
            "1 predictor-corrector, 2 Verlet, 3 symplectic or 4 Beeman",
        )?;
        self.say(&[Item::I(self.c.phys.i_algorithm)]);

        let mut ndt_VerletPerform = 0;
        if self.c.phys.i_algorithm == 2 {
            self.say_str(" ndt_VerletPerform ? ");
            self.read(
                &mut [Slot::I(&mut ndt_VerletPerform)],
                "ndt_VerletPerform ?",
            )?;
            if ndt_VerletPerform == 0 {
                return Err(self.bad_option(
                    "ndt_VerletPerform",
                    0,
                    "a non-zero number of steps between Verlet corrections",
                ));
            }
            self.say(&[Item::I(ndt_VerletPerform)]);
        }
        m.ndt_VerletPerform = ndt_VerletPerform;
        Ok(())
    }

    /// SPHYSICSgen_2D, density filter: none, Shepard or MLS, and how often it runs.
    fn read_density_filter(&mut self, m: &mut MainLocals) -> Result<()> {
        self.say_str(" Use Density filter (0=no, 1=Shepard, 2=MLS) ??");
        self.c.phys.i_DensityFilter = self.read_option(
            "Use Density filter (0=no, 1=Shepard, 2=MLS) ??",
            "density filter",
            &[0, 1, 2],
            "0 none, 1 Shepard or 2 MLS",
        )?;
        self.say(&[Item::I(self.c.phys.i_DensityFilter)]);
        let mut ndt_FilterPerform = 0;
        if self.c.phys.i_DensityFilter > 0 {
            self.say_str(" ndt_FilterPerform ? ");
            self.read(
                &mut [Slot::I(&mut ndt_FilterPerform)],
                "ndt_FilterPerform ?",
            )?;
            if ndt_FilterPerform == 0 {
                return Err(self.bad_option(
                    "ndt_FilterPerform",
                    0,
                    "a non-zero number of steps between density filter passes",
                ));
            }
            self.say(&[Item::I(ndt_FilterPerform)]);
        }
        m.ndt_FilterPerform = ndt_FilterPerform;
        Ok(())
    }

    /// SPHYSICSgen_2D, kernel correction: none, kernel or gradient kernel correction.
    fn read_kernel_correction(&mut self) -> Result<()> {
        self.say_str(" Use kernel & gradient correction ??");
        self.say_str(
            " 0=no, 1= Kernel correction,                           2= Gradient kernel correction",
        );
        self.c.phys.i_kernelcorrection = self.read_option(
            "Use kernel & gradient correction ??",
            "kernel correction",
            &[0, 1, 2],
            "0 none, 1 kernel correction or 2 gradient kernel correction",
        )?;
        self.say(&[Item::I(self.c.phys.i_kernelcorrection)]);
        Ok(())
    }

    /// SPHYSICSgen_2D, constants: gravity, pi and no periodic boundaries.
    fn set_constants(&mut self, m: &mut MainLocals) {
        m.g = 9.81;
        self.c.phys.pi = 4.0f32 * 1.0f32.atan();
        self.c.domain.i_periodicOBs = [0; 4];
    }

    /// SPHYSICSgen_2D, viscosity: its kind and its value (alpha or the laminar nu).
    fn read_viscosity(&mut self) -> Result<()> {
        self.say_str("Kind of viscosity  ??");
        self.say_str(" (1) Artificial (2) Laminar (3) Laminar +SPS");
        self.c.phys.i_viscos = self.read_option(
            "Kind of viscosity  ??",
            "viscosity treatment",
            &[1, 2, 3],
            "1 artificial, 2 laminar or 3 laminar + SPS",
        )?;
        self.say(&[Item::I(self.c.phys.i_viscos)]);
        let mut viscos_val = self.c.phys.viscos_val;
        if self.c.phys.i_viscos == 1 {
            self.say_str("Alpha  ??");
            self.read(&mut [Slot::R4(&mut viscos_val)], "Alpha  ??")?;
        } else {
            self.say_str("Laminar Viscosity Nu  ??");
            self.read(&mut [Slot::R4(&mut viscos_val)], "Laminar Viscosity Nu  ??")?;
        }
        self.c.phys.viscos_val = viscos_val;
        self.say(&[Item::R4(viscos_val)]);
        Ok(())
    }

    /// SPHYSICSgen_2D, vorticity: whether the solver prints it.
    fn read_vorticity(&mut self, m: &mut MainLocals) -> Result<()> {
        self.say_str("vorticity printing ? (1=yes)");
        let mut i_vort = 0;
        self.read(&mut [Slot::I(&mut i_vort)], "vorticity printing ? (1=yes)")?;
        self.say(&[Item::I(i_vort)]);
        m.i_vort = i_vort;
        Ok(())
    }

    /// SPHYSICSgen_2D, equation of state: its choice and the maximum depth h_SWL.
    fn read_eos_and_depth(&mut self) -> Result<()> {
        self.say(&[]);
        self.say_str(" Choose Equation of State (EoS)");
        self.say_str(" 1: Weakly Compressible Fluid (Taits equation)");
        self.say_str(" 2: Ideal Gas Equation");
        self.say_str(" 3: Weakly Compressible Fluid (Morris equation)");
        self.say_str(" 4: Incompressible Fluid (Poissons equation)");
        let mut i_EoS = 0;
        self.read(&mut [Slot::I(&mut i_EoS)], "Choose Equation of State (EoS)")?;
        self.c.phys.i_EoS = i_EoS;
        self.say(&[Item::S("i_EoS"), Item::I(i_EoS)]);
        if i_EoS > 3 {
            self.say_str("It is not avaliable yet");
        }
        if !(1..=3).contains(&i_EoS) {
            return Err(self.bad_option(
                "equation of state",
                i_EoS,
                "1 Tait, 2 ideal gas or 3 Morris; 4 (Poisson) is not available",
            ));
        }

        self.say_str(" Maximum Depth in the simulation, h_SWL");
        let mut h_SWL = self.c.domain.h_SWL;
        self.read(
            &mut [Slot::R4(&mut h_SWL)],
            "Maximum Depth in the simulation, h_SWL",
        )?;
        self.c.domain.h_SWL = h_SWL;
        self.say(&[Item::R4(h_SWL)]);
        Ok(())
    }

    /// SPHYSICSgen_2D, sound speed: B and the sound speed, or the ideal gas's initial TE.
    fn read_sound_speed(&mut self, m: &mut MainLocals) -> Result<()> {
        let h_SWL = self.c.domain.h_SWL;
        if self.c.phys.i_EoS == 1 || self.c.phys.i_EoS == 3 {
            self.say_str(" Coefficient of Speed of sound ( 10 , 40 ) ??");
            let mut coef = 0f32;
            self.read(
                &mut [Slot::R4(&mut coef)],
                "Coefficient of Speed of sound ( 10 , 40 ) ??",
            )?;
            self.say(&[Item::R4(coef)]);
            m.coef = coef;
            let coef2 = coef * coef;
            self.c.phys.rho0 = 1000.0;
            self.c.phys.gamma = 7.0;
            m.expont = 1.0 / self.c.phys.gamma;
            m.TE0 = 0.0;
            // B from the depth and the sound-speed coefficient
            self.c.phys.B = coef2 * self.c.phys.rho0 * m.g * self.c.domain.h_SWL / 7.0;
            let Co = powr32((self.c.phys.B * 7.0) / self.c.phys.rho0, 0.5);
            let B = self.c.phys.B;
            // Each value finite on its own can still overflow B in single
            // precision (coef = 1e30, or h_SWL = 1e35 with coef 10): every
            // pressure would then be Infinity.
            if !(B.is_finite() && Co.is_finite()) {
                return Err(self.bad_line(format!(
                    "the sound-speed coefficient {} with the maximum depth h_SWL = {} \
                     makes B = coef^2 rho0 g h_SWL / 7 = {} (beyond single precision): \
                     it must be a few tens (typically 10 to 40)",
                    coef, h_SWL, B
                )));
            }
            self.say(&[Item::S(" B=coef2*rho0*g*(h_SWL)/7.0 ="), Item::R4(B)]);
            self.say(&[
                Item::S(" Co="),
                Item::R4(coef),
                Item::S("*V="),
                Item::R4(Co),
            ]);
        } else {
            self.say_str(" B and coefficient of speed of sound are not used ");
            m.coef = 0.0;
            self.c.phys.rho0 = 1.0;
            self.c.phys.gamma = 1.4;
            m.expont = 1.0 / self.c.phys.gamma;
            self.say_str(" Set an intial value for TE ");
            let mut TE0 = 0f32;
            self.read(&mut [Slot::R4(&mut TE0)], "Set an intial value for TE")?;
            m.TE0 = TE0;
            self.say(&[Item::R4(TE0)]);
        }
        Ok(())
    }

    /// SPHYSICSgen_2D, boundary type: repulsive force (wall viscosity) or dynamic (DBC interval).
    fn read_boundary_type(&mut self, m: &mut MainLocals) -> Result<()> {
        self.say_str("Choose Boundary Type");
        self.say_str("Monaghan & Kos (1999) = 1");
        self.say_str("Dalrymple & Knio (2001) = 2");
        self.c.normals.iBC = self.read_option(
            "Choose Boundary Type",
            "boundary type",
            &[1, 2],
            "1 repulsive force (Monaghan & Kos) or 2 dynamic (Dalrymple & Knio)",
        )?;
        self.say(&[Item::I(self.c.normals.iBC)]);
        if self.c.normals.iBC == 1 {
            self.say_str(" Enter wall viscosity value for Monaghan & Kos (1999) ");
            let mut v = 0f32;
            self.read(
                &mut [Slot::R4(&mut v)],
                "Enter wall viscosity value for Monaghan & Kos (1999)",
            )?;
            m.visc_wall = v;
            self.say(&[Item::S(" visc_wall = "), Item::R4(m.visc_wall)]);
            return Ok(());
        }
        m.visc_wall = 0.0;
        self.say_str(" Use Hughes & Graham (2009) correction ?  ");
        self.say_str(" ndt_DBCPerform ? (1 means no correction) ");
        let mut ndt_DBCPerform = 0;
        self.read(
            &mut [Slot::I(&mut ndt_DBCPerform)],
            "ndt_DBCPerform ? (1 means no correction)",
        )?;
        if ndt_DBCPerform == 0 {
            ndt_DBCPerform = 1;
        }
        m.ndt_DBCPerform = ndt_DBCPerform;
        self.say(&[Item::I(ndt_DBCPerform)]);
        if self.c.phys.i_algorithm == 2 && ndt_DBCPerform != 1 {
            self.say_str(
                "Hughes & Graham (2009) correction is not          going to work for Verlet algorithm",
            );
            return Err(self.bad_line(format!(
                "ndt_DBCPerform = {}: the Hughes & Graham correction does not work with the Verlet algorithm (use 1)",
                ndt_DBCPerform
            )));
        } else if self.c.phys.i_algorithm == 2 {
            self.say_str(
                "Hughes & Graham (2009) correction is not          avaliable for Verlet algorithm",
            );
        }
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

    /// SPHYSICSgen_2D, Riemann solver: its choice, what it rules out, TVD, its Courant check.
    fn read_riemann_solver(&mut self, m: &mut MainLocals) -> Result<()> {
        self.say_str(" Choose Riemann Solver");
        self.say_str(" 0: None ");
        self.say_str(" 1: Conservative (Vila 1999)");
        self.say_str(" 2: Non-Conservative (Parshikov et al. 2000)");
        self.c.phys.iRiemannSolver = self.read_option(
            "Choose Riemann Solver",
            "Riemann solver",
            &[0, 1, 2],
            "0 none, 1 conservative (Vila) or 2 non-conservative (Parshikov)",
        )?;
        let iR = self.c.phys.iRiemannSolver;
        self.say(&[Item::S("iRiemannSolver "), Item::I(iR)]);
        self.c.phys.i_ConservativeFormulation = if iR == 1 { 1 } else { 0 };
        if iR == 0 {
            self.c.phys.iTVD = 0;
            m.beta_lim = 0.0;
            return Ok(());
        }
        if self.c.phys.i_viscos == 1 {
            self.say_str("Cannot have Riemann Solver and Artificial Viscosity");
            return Err(self.bad_line(format!(
                "Riemann solver {} cannot be used with artificial viscosity (viscosity treatment 1)",
                iR
            )));
        }
        if self.c.phys.i_DensityFilter > 0 {
            self.say(&[]);
            self.say_str("It is not advised to have a density filter");
            self.say_str("AND a Riemann Solver simultaneously");
            self.say_str("DISABLING density filter ");
            self.c.phys.i_DensityFilter = 0;
            self.say(&[Item::S("i_densityFilter ="), Item::I(0)]);
        }
        self.say_str(" Use TVD, slope limiter (beta_lim)?");
        let mut iTVD = 0;
        self.read(
            &mut [Slot::I(&mut iTVD), Slot::R4(&mut m.beta_lim)],
            "Use TVD, slope limiter (beta_lim)?",
        )?;
        self.c.phys.iTVD = iTVD;
        self.say(&[
            Item::S("iTVD, beta_lim "),
            Item::I(iTVD),
            Item::R4(m.beta_lim),
        ]);
        let (Cmax, dtmax_Riemann) = self.courant_dtmax(m);
        self.say(&[]);
        self.say_str("--- Riemann Courant Stability Check ---");
        self.say(&[
            Item::S("Courant No. Cr = "),
            Item::R4(self.c.clock.CFL_number),
        ]);
        self.say(&[Item::S("B    =           "), Item::R4(self.c.phys.B)]);
        self.say(&[Item::S("Cmax =           "), Item::R4(Cmax)]);
        self.say(&[Item::S("dtmax_Riemann:   "), Item::R4(dtmax_Riemann)]);
        if dtmax_Riemann < self.c.clock.dt {
            self.say_str("dt is TOO big!!!!");
            self.say(&[Item::S("suggest: "), Item::R4(dtmax_Riemann)]);
        }
        Ok(())
    }

    /// SPHYSICSgen_2D, INDAT: spacings, h and 47 values, one a record, in getdata's order.
    fn write_indat(&mut self, m: &mut MainLocals) {
        m.dy = 0.0;
        self.c.domain.dpx = m.dx as f32;
        self.c.domain.dpy = m.dy;
        self.c.domain.dpz = m.dz as f32;

        self.open(11, "INDAT");
        let c = &self.c;
        let head = [
            Item::I(c.phys.i_kernel),
            Item::I(c.phys.i_algorithm),
            Item::I(c.phys.i_DensityFilter),
            Item::I(c.phys.i_viscos),
            Item::I(c.normals.iBC),
            Item::I(c.domain.i_periodicOBs[1]),
            Item::I(c.domain.i_periodicOBs[2]),
            Item::I(c.domain.i_periodicOBs[3]),
            Item::I(c.phys.lattice),
            Item::I(c.phys.i_EoS),
            Item::R4(c.domain.h_SWL),
            Item::R4(c.phys.B),
            Item::R4(c.phys.gamma),
            Item::R4(m.coef),
            Item::R4(m.eps),
            Item::R4(c.phys.rho0),
            Item::R4(c.phys.viscos_val),
            Item::R4(m.visc_wall),
            Item::R4(c.domain.vlx),
            Item::R4(c.domain.vly),
            Item::R4(c.domain.vlz),
        ];
        for it in head {
            self.wr(11, &[it]);
        }
        let (dx, dz) = (m.dx, m.dz);
        self.wr_raw(11, &es64(dx, 13, 7));
        self.wr_raw(11, &es32(m.dy, 13, 7));
        self.wr_raw(11, &es64(dz, 13, 7));
        self.c.phys.h = (m.coefficient as f64 * (dx * dx + dz * dz).sqrt()) as f32;
        let c = &self.c;
        let tail = [
            Item::R4(c.phys.h),
            Item::I(c.domain.np),
            Item::I(c.domain.nb),
            Item::I(c.moving.nbf),
            Item::I(m.ivar_dt),
            Item::R4(c.clock.dt),
            Item::R4(c.clock.tmax),
            Item::R4(c.clock.out),
            Item::R4(c.clock.trec_ini),
            Item::R4(m.dtrec_det),
            Item::R4(m.t_sta_det),
            Item::R4(m.t_end_det),
            Item::I(c.clock.i_restartRun),
            Item::R4(c.clock.CFL_number),
            Item::R4(m.TE0),
            Item::I(c.phys.i_kernelcorrection),
            Item::I(c.phys.iRiemannSolver),
            Item::I(c.phys.iTVD),
            Item::R4(m.beta_lim),
            Item::I(m.i_vort),
            Item::I(m.ndt_VerletPerform),
            Item::I(m.ndt_FilterPerform),
            Item::I(m.ndt_DBCPerform),
        ];
        for it in tail {
            self.wr(11, &[it]);
        }
        self.close(11);
    }

    /// SPHYSICSgen_2D, after INDAT: domain bounds, position check, normals (repulsive force).
    fn check_particles(&mut self, m: &MainLocals) -> Result<()> {
        self.c.domain.xb_min = 0.0;
        self.c.domain.xb_max = self.c.domain.vlx;
        self.c.domain.yb_min = 0.0;
        self.c.domain.yb_max = self.c.domain.vly;
        self.c.domain.zb_min = 0.0;
        self.c.domain.zb_max = self.c.domain.vlz;

        // A case without fluid writes files the solver runs to the end with
        // nothing moving (a fluid block outside the tank, a spacing larger
        // than the block, a negative depth).
        if self.c.domain.np <= self.c.domain.nb {
            let show = |v: f64| {
                if v != 0.0 && (v.abs() >= 1e6 || v.abs() < 1e-4) {
                    format!("{:e}", v)
                } else {
                    format!("{}", v)
                }
            };
            return Err(Error::file(
                self.inp.name(),
                format!(
                    "the case makes no fluid particle (np = nb = {}): check the fluid blocks' \
                     corners against the tank and the spacing dx = {}, dz = {}",
                    self.c.domain.nb,
                    show(m.dx),
                    show(m.dz)
                ),
            ));
        }

        self.position_check(m.dx, m.dz)?;

        if self.c.normals.iBC == 1 {
            self.normals_Calc_2D();
            self.normals_FileWrite_2D();
        }
        Ok(())
    }

    /// SPHYSICSgen_2D, IPART: each particle's position, velocity, density, pressure and mass.
    fn write_ipart(&mut self) {
        self.say(&[]);
        self.say_str("Writing IPART file ...");
        self.say(&[]);

        self.open(13, "IPART");
        let np = self.c.domain.np.max(0) as usize;
        self.c.ensure_particle(np);
        let mut ipart = String::with_capacity(np * 113);
        for i in 1..=np {
            let c = &self.c;
            ipart.push_str(&e64(c.part.xp[i], 16, 8));
            ipart.push_str(&e64(c.part.zp[i], 16, 8));
            for v in [
                c.part.up[i],
                c.part.wp[i],
                c.part.rhop[i],
                c.part.p[i],
                c.part.pm[i],
            ] {
                ipart.push_str(&e32(v, 16, 8));
            }
            ipart.push('\n');
        }
        self.unit(13).extend_from_slice(ipart.as_bytes());
        self.close(13);
        self.say_str("IPART file written");
        self.say(&[]);
    }

    /// SPHYSICSgen_2D, matlabin (counts and sizes) and RESTART (step 0 with checkpointing).
    fn write_matlabin_and_restart(&mut self) {
        self.open(18, "matlabin");
        let c = &self.c;
        let m = [
            Item::I(c.domain.np),
            Item::R4(c.domain.vlx),
            Item::R4(c.domain.vly),
            Item::R4(c.domain.vlz),
            Item::R4(c.clock.out),
            Item::I(c.domain.nb),
            Item::I(c.moving.nbf),
        ];
        for it in m {
            self.wr(18, &[it]);
        }
        self.close(18);

        // a new run with checkpointing starts from step 0
        if self.c.clock.i_restartRun == 2 {
            self.open(44, "RESTART");
            let rec = format!(
                "{}{}{}{}",
                ifmt(0, 8),
                e32(0.0, 16, 8),
                ifmt(0, 8),
                e32(self.c.clock.dt, 16, 8)
            );
            self.wr_raw(44, &rec);
            self.close(44);
        }
    }

    /// SPHYSICSgen_2D, compiler and precision: compiler choice, routine check, precisionWrite.
    fn read_compiler_and_precision(&mut self) -> Result<()> {
        self.say_str("Which compiler is desired? ");
        self.say_str("Linux: 1 = gfortran, 2 = ifort");
        self.say_str("Windows: 3 = ifort, 4 = Silverfrost FTN95");
        let mut i_compile_opt = 0;
        self.read(
            &mut [Slot::I(&mut i_compile_opt)],
            "Which compiler is desired?",
        )?;
        self.say(&[Item::I(i_compile_opt)]);
        self.check_routine_choice()?;

        self.precisionWrite(i_compile_opt)
    }

    /// SPHYSICSgen_2D, closing: the particle counts and the generation-time line.
    fn print_summary(&mut self) {
        let c = &self.c;
        let (nbf, nbfm, nb, np) = (c.moving.nbf, c.moving.nbfm, c.domain.nb, c.domain.np);
        self.say(&[Item::S("nbf  "), Item::I(nbf)]);
        self.say(&[Item::S("nbfm "), Item::I(nbfm)]);
        self.say(&[Item::S("nb   "), Item::I(nb)]);
        self.say(&[Item::S("np   "), Item::I(np)]);
        // the generation time is not measured: it could never match
        let line = format!(
            "{:<15} {}{:<14} {}{:<8}",
            "Generated np = ",
            ifmt(np, 9),
            " particles in ",
            f32_(0.0, 5, 2),
            " seconds"
        );
        self.say_raw(&line);
    }

    /// The option combinations for which the original's routine selection
    /// (tocompile_*) stops: the conservative (Vila) formulation has no SPS,
    /// Verlet or Beeman variant.
    fn check_routine_choice(&mut self) -> Result<()> {
        if self.c.phys.i_ConservativeFormulation != 1 {
            return Ok(());
        }
        let what = if self.c.phys.i_viscos == 3 {
            "the laminar + SPS viscosity"
        } else if self.c.phys.i_algorithm == 2 {
            "the Verlet algorithm"
        } else if self.c.phys.i_algorithm == 4 {
            "the Beeman algorithm"
        } else {
            return Ok(());
        };
        self.say(&[]);
        self.say_str("Not a valid Option : ");
        self.say_str(&format!("{} in Conservative formulation", what));
        Err(Error::file(
            self.inp.name(),
            format!(
                "the conservative Riemann solver (Riemann solver 1) is not available with {}",
                what
            ),
        ))
    }

    /// Port of precisionWrite: the precision of the positions for the
    /// solver, written as the record of [`PRECISION_FILE`] in the case
    /// folder instead of the original's include file.
    pub fn precisionWrite(&mut self, i_compile_opt: i32) -> Result<()> {
        let _ = i_compile_opt;
        self.say(&[]);
        self.say_str("Enter Desired Precision of XYZ variables");
        self.say_str("1 = Single Precision ");
        self.say_str("2 = Double Precision ");
        let mut i_Precision = 0;
        self.read(
            &mut [Slot::I(&mut i_Precision)],
            "Enter Desired Precision of XYZ variables",
        )?;
        self.say(&[Item::I(i_Precision)]);
        let kind_XZ = if i_Precision == 1 {
            self.say(&[Item::S("Single Precision kind number is "), Item::I(4)]);
            4
        } else if i_Precision == 2 {
            self.say(&[Item::S("Double Precision kind number is "), Item::I(8)]);
            8
        } else {
            self.say_str("Invalid Choice for XYZ Precision");
            return Err(self.bad_option(
                "precision of XYZ variables",
                i_Precision,
                "1 single or 2 double",
            ));
        };
        self.say_str(&format!(
            "Writing {} (kind_XZ = {})",
            PRECISION_FILE, kind_XZ
        ));
        self.open(19, PRECISION_FILE);
        self.wr_raw(19, &precision_record(kind_XZ));
        self.close(19);
        self.say(&[]);
        Ok(())
    }
}
