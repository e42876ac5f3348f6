//! The start of a run, up to the main loop: a fresh start from INDAT and IPART (or RESTART) with the
//! banner, the input read and the outputs checked to fit, or a resume from the checkpoint.
#![allow(non_snake_case)]

use super::*;

/// The original's licence banner, as sph.out and the screen show it.
const BANNER: [&str; 12] = [
    "<SPHYSICS>  Copyright (C) <2009>",
    "<Prof. Robert Dalrymple, Prof. M. Gomez Gesteira, ",
    "Dr Benedict Rogers, Dr Alejandro Crespo, ",
    "Dr Muthukumar Narayanaswamy, Dr Shan Zou, & Dr Andrea Panizzo >",
    "This program comes with ABSOLUTELY NO WARRANTY;    ",
    "This is free software, and you are welcome to      ",
    "redistribute it under conditions stated in         ",
    "the GPL License;                                   ",
    " ",
    " ---     SPHYSICS_2D.F       ---",
    " ---   Distributed under     ---",
    " ---    the GPL License      ---",
];

impl<X: Real> Sph<X> {
    /// The licence banner: to sph.out after a blank line, then to the screen
    /// after an empty record and followed by a blank line.
    pub(super) fn banner(&mut self) -> Result<()> {
        self.io.log(&[Item::S(" ")])?;
        for s in BANNER {
            self.io.log(&[Item::S(s)])?;
        }
        self.io.log(&[])?;
        self.io.say(&[]);
        for s in BANNER.iter().chain(&[" "]) {
            self.io.say(&[Item::S(s)]);
        }
        Ok(())
    }

    /// The start of a run from INDAT and IPART (or from RESTART, as the
    /// original restarts): up to the main loop.
    pub(super) fn fresh_start<O: observer::Observers>(
        &mut self,
        g: f32,
        obs: &O,
    ) -> Result<observer::Observed<X>> {
        self.io.open_sph()?;
        self.remove_checkpoint()?;
        self.banner()?;

        // DT is (re)opened below, MovingBodyHistory.out now, ENERGY once
        // the input is read: opening it truncates it, and a restart that
        // then fails on its input would have lost the records for nothing.
        self.io.open_unit_keep(54, "MovingBodyHistory.out")?;

        self.c.kern.pi = 4.0f32 * 1.0f32.atan();

        self.getdata()?;
        if (self.c.clock.i_restartRun == 1 || self.c.clock.i_restartRun == 3)
            && self.c.clock.itime > 0
        {
            self.keep_energy_before_restart()?;
        }
        self.io.open_energy()?;
        let c = &self.c;
        calculations::energy(&c.part, &c.phys, &c.bp, &c.clock, &mut self.io, g)?;
        self.outputs_fit(obs)?;
        // The observer (the wave gauges and pressure transducers of a case
        // with a PROBES file): it only reads the state.
        let probes = obs.open(&self.io.dir, &self.c)?;

        let c = &mut self.c;
        linklist::ini_divide(&mut c.cells, 1);
        let nbf = c.moving.nbf;
        linklist::divide(
            &mut c.cells,
            &c.part,
            &c.kern,
            &c.clock,
            &mut self.io,
            1,
            nbf,
            1,
        )?;
        linklist::keep_list(&mut self.c.cells);

        if self.c.clock.i_restartRun == 1 || self.c.clock.i_restartRun == 3 {
            self.io.dt_unit()?;
        } else {
            let rec = crate::fortran::listwrite::record(&[Item::S("time dt1 dt2 dt_new")]);
            self.io.dt_new()?.rec(&rec)?;
        }

        self.c.clock.grab_P = 0.0;
        self.c.clock.grab_E = 0.0;
        self.c.phys.grx = 0.0;
        let _gry = 0.0f32;
        self.c.phys.grz = -g;
        Ok(probes)
    }

    /// The least the run will write, its frames (one each `out` from the
    /// start time to tmax) and probe series (a row each 1/rate, two bytes a
    /// value at least), refused where it exceeds the disk's free space
    /// (see [`limits::check_disk`]): a frame interval or probe rate far too
    /// fine for the run's length is caught before the disk fills.
    pub(super) fn outputs_fit<O: observer::Observers>(&self, obs: &O) -> Result<()> {
        let c = &self.c;
        let span = (c.clock.tmax as f64 - c.clock.time as f64).max(0.0);
        let frames = if c.clock.out > 0.0 {
            (span / c.clock.out as f64).floor()
        } else {
            0.0
        };
        let frame_bytes =
            frames * c.phys.np.max(0) as f64 * limits::BYTES_PER_FRAME_PARTICLE as f64;
        let observed = obs.output_bytes(&self.io.dir, c, span)?;
        let probe_bytes = observed.as_ref().map_or(0.0, |o| o.0);
        let (file, what) = match observed {
            Some((bytes, file, what)) if bytes > frame_bytes => (file, what),
            _ => (
                "INDAT",
                format!(
                    "{frames:e} frames of {} particles (out = {:e}, tmax = {:e})",
                    c.phys.np, c.clock.out, c.clock.tmax
                ),
            ),
        };
        limits::check_disk(&self.io.dir, frame_bytes + probe_bytes, file, &what)
    }

    /// A restart from a frame starts ENERGY anew, as the original does (so
    /// ENERGY keeps the original's bytes), which would lose the records of
    /// the runs before it (after a SIGKILL there is no checkpoint to resume
    /// from instead). They are appended to `ENERGY.before-restart` first,
    /// written whole or not at all, and stderr says so.
    pub(super) fn keep_energy_before_restart(&mut self) -> Result<()> {
        const KEPT: &str = "ENERGY.before-restart";
        let dir = self.io.dir.clone();
        let old = match std::fs::read(dir.join("ENERGY")) {
            Ok(b) if !b.is_empty() => b,
            _ => return Ok(()),
        };
        let mut all = match std::fs::read(dir.join(KEPT)) {
            Ok(b) => b,
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => Vec::new(),
            Err(e) => return Err(Error::file(KEPT, format!("cannot read it: {}", e))),
        };
        all.extend_from_slice(&old);
        output::write_atomic(&dir, KEPT, &all)?;
        let lines = old.iter().filter(|&&b| b == b'\n').count();
        let _ = writeln!(
            std::io::stderr(),
            "sphysics2d: note: a restart starts ENERGY anew; its {} earlier records are kept \
             in {}",
            lines,
            KEPT
        );
        Ok(())
    }

    /// The start of a run resumed from its checkpoint: the state, the logs
    /// reopened where they stood, the probes' sampling.
    pub(super) fn resume_start<O: observer::Observers>(
        &mut self,
        obs: &O,
    ) -> Result<(observer::Observed<X>, checkpoint::LoopState)> {
        let (main_loop, probe_state) = self.read_checkpoint()?;
        let probes = match probe_state {
            Some(st) => obs.resume(&self.io.dir, &self.c, &st)?,
            None => None,
        };
        let _ = writeln!(
            std::io::stderr(),
            "sphysics2d: resuming from {} at simulated time {:e} (step {})",
            checkpoint::FILE,
            self.c.clock.time,
            self.c.clock.itime
        );
        Ok((probes, main_loop))
    }
}
