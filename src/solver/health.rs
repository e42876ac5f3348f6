//! Numerical health of a running case, checked after every step, and the
//! clean stop on an interrupt.
//!
//! The original runs on whatever the arithmetic gives: a NaN sound speed or
//! a zero time step runs to tmax with NaN frames, or never reaches tmax at
//! all. These checks only fire where a run has already gone wrong in that
//! way, so a run the original completes with finite values writes the same
//! bytes as before:
//! - a NaN or infinite value in a particle field stops the run before a
//!   frame with it is written, naming step, time, particle, field and value;
//! - a time step that is NaN or infinite, or a fixed one that is not
//!   positive, stops it at once (time would never pass tmax);
//! - a simulated time that has not changed for [`STALL_STEPS`] steps in a
//!   row (dt below the resolution of the binary32 time) stops it;
//! - fluid particles lost from the box are counted on stderr, which is no
//!   output file of the run, and so is a run that would need more than
//!   [`CRAWL_STEPS`] more steps (a note only: it would still finish);
//! - a first step (of a run from IPART) that goes past tmax without a frame
//!   stops the run, naming dt or CFL_number: the whole run would be that
//!   one step (a fixed step is checked before it is taken);
//! - a step longer than the output interval is a warning, once (frames are
//!   skipped), and so is a run that ends without a frame (see the main
//!   program).

use super::common::{Cells, Clock, Particles, Physics};
use super::real::Real;
use crate::error::{Error, Result};
use std::io::Write;

/// Steps in a row without the simulated time changing before the run is
/// called stalled. A variable dt that dips below the time's resolution
/// (a thousandth of a usual step at t = 1 s) does not stay there for a
/// hundred steps in a run that goes well, and while it does the particles
/// move with the time standing still; a fixed dt below it never recovers.
pub const STALL_STEPS: u32 = 100;

/// Steps still needed to reach tmax above which the run is said to crawl
/// (a note on stderr, once: the original would complete it, only in days).
pub const CRAWL_STEPS: f64 = 1e7;

/// What the health checks remember between steps.
#[derive(Debug, Default, Clone, serde::Serialize, serde::Deserialize)]
pub struct Health {
    stalled: u32,
    lost_reported: usize,
    crawl_noted: bool,
    long_step_noted: bool,
    /// The interrupt's checkpoint could not be written.
    pub checkpoint_failed: bool,
}

/// check_health: every particle's position, velocity, density, pressure
/// and mass finite, or an error naming the first that is not.
fn check_finite<X: Real>(
    part: &Particles<X>,
    np: usize,
    where_: &dyn Fn() -> String,
) -> Result<()> {
    let fields: [(&str, &dyn Fn(usize) -> f64); 7] = [
        ("x", &|i| part.xp[i].dble()),
        ("z", &|i| part.zp[i].dble()),
        ("u", &|i| part.up[i] as f64),
        ("w", &|i| part.wp[i] as f64),
        ("rho", &|i| part.rhop[i] as f64),
        ("p", &|i| part.p[i] as f64),
        ("mass", &|i| part.pm[i] as f64),
    ];
    // Every value first, in loops without an early exit (they run on
    // vector lanes; this check follows every step), then the field by
    // field search only when one is not finite.
    let finite = |v: &[f32]| v.iter().fold(true, |ok, x| ok & x.is_finite());
    let r = 1..np + 1;
    let all_finite = (1..=np).fold(true, |ok, i| {
        ok & part.xp[i].dble().is_finite() & part.zp[i].dble().is_finite()
    }) && finite(&(*part.up)[r.clone()])
        && finite(&(*part.wp)[r.clone()])
        && finite(&(*part.rhop)[r.clone()])
        && finite(&(*part.p)[r.clone()])
        && finite(&(*part.pm)[r]);
    for (name, get) in fields.iter() {
        if all_finite {
            break;
        }
        for i in 1..=np {
            let v = get(i);
            if !v.is_finite() {
                return Err(Error::file(
                    "sph.out",
                    format!(
                        "the run went numerically wrong at {}: particle {} has {} = {} \
                         (no frame with it was written; check B, CFL_number, dt, h and the \
                         wavemaker settings in the case file)",
                        where_(),
                        i,
                        name,
                        v
                    ),
                ));
            }
        }
    }
    Ok(())
}

impl Health {
    /// check_health's notes, each given once: a run that will take very
    /// many more steps, a step longer than the output interval, and fluid
    /// particles newly lost from the box.
    fn note(&mut self, clock: &Clock, phys: &Physics, cells: &Cells, where_: &dyn Fn() -> String) {
        let (itime, time, dt) = (clock.itime, clock.time, clock.dt);
        let np = phys.np as usize;
        // After a few steps, when a variable dt has left its start value.
        let remaining = (clock.tmax as f64 - time as f64) / dt as f64;
        if !self.crawl_noted && itime >= 10 && dt > 0.0 && remaining > CRAWL_STEPS {
            self.crawl_noted = true;
            let _ = writeln!(
                std::io::stderr(),
                "sphysics2d: note: at dt = {:e} the run needs about {:.1e} more steps to reach \
                 tmax = {:e} (at {}); check dt, CFL_number and tmax in the case file",
                dt,
                remaining,
                clock.tmax,
                where_()
            );
        }
        // At most one frame is written per step: a step longer than the
        // output interval skips frames, which the original does silently.
        if !self.long_step_noted && clock.out > 0.0 && dt > clock.out {
            self.long_step_noted = true;
            let _ = writeln!(
                std::io::stderr(),
                "sphysics2d: warning: the time step dt = {:e} at {} is longer than the output \
                 interval out = {:e}: at most one frame is written per step, so frames are \
                 skipped (check dt, CFL_number and out in the case file)",
                dt,
                where_(),
                clock.out
            );
        }
        let lost = (phys.nbp1.max(1) as usize..=np)
            .filter(|&i| cells.iflag[i] == 0)
            .count();
        if lost > self.lost_reported {
            self.lost_reported = lost;
            let _ = writeln!(
                std::io::stderr(),
                "sphysics2d: note: {} of {} fluid particles have left the box by {}",
                lost,
                np.saturating_sub(phys.nb as usize),
                where_()
            );
        }
    }

    /// The checks after a step (`time_before`: the time before it). Called
    /// by the main loop after `time += dt`, before any frame is written.
    pub fn check_health<X: Real>(
        &mut self,
        clock: &Clock,
        part: &Particles<X>,
        phys: &Physics,
        cells: &Cells,
        time_before: f32,
    ) -> Result<()> {
        let (itime, time, dt) = (clock.itime, clock.time, clock.dt);
        let where_ = || format!("step {} (time {:e})", itime, time);
        // A variable step recomputes dt every step, so only a NaN or a
        // fixed step that is not positive is hopeless at once; a zero dt
        // otherwise is caught as a stall below.
        if !dt.is_finite() || (clock.ivar_dt == 0 && dt <= 0.0) {
            return Err(Error::file(
                "sph.out",
                format!(
                    "the time step is dt = {:e} at {}: time would never reach tmax = {:e} \
                     (check CFL_number, dt and the sound speed coefficient in the case file)",
                    dt,
                    where_(),
                    clock.tmax
                ),
            ));
        }
        check_finite(part, phys.np as usize, &where_)?;
        if time == time_before {
            self.stalled += 1;
            if self.stalled >= STALL_STEPS {
                return Err(Error::file(
                    "sph.out",
                    format!(
                        "the simulated time has stayed at {:e} for {} steps (dt = {:e} is below \
                         the resolution of the time there): the run would never reach tmax = {:e}",
                        time, STALL_STEPS, dt, clock.tmax
                    ),
                ));
            }
        } else {
            self.stalled = 0;
        }
        self.note(clock, phys, cells, &where_);
        Ok(())
    }
}

/// Whether the first step of a run from IPART (time `after` once it is
/// done) passes tmax without writing a frame: the whole run would be
/// that one step, with nothing but EPART to show for it. An error
/// naming the INDAT value that made the step so long.
pub fn check_first_step(
    clock: &Clock,
    indat_reals: &[(&'static str, usize, f32)],
    after: f32,
) -> Result<()> {
    let frame = (clock.time - clock.trec_ini) - clock.out * (clock.ngrab as f32) >= clock.out;
    if clock.itime != 0 || frame || after <= clock.tmax || clock.time >= clock.tmax {
        return Ok(());
    }
    let (what, why) = if clock.ivar_dt == 1 {
        (
            "CFL_number",
            "the variable time step CFL_number * min(sqrt(h/|a|), h/c)",
        )
    } else {
        ("dt", "the fixed time step (ivar_dt = 0)")
    };
    let (line, v) = indat_reals
        .iter()
        .find(|(w, _, _)| *w == what)
        .map(|&(_, l, v)| (l, v))
        .unwrap_or((0, f32::NAN));
    Err(Error::at(
        "INDAT",
        line,
        format!(
            "{} = {} makes the first step dt = {:e} go from time {} past tmax = {}: \
             the run would be that one step and write no frame ({}; check dt, \
             CFL_number and tmax in the case file)",
            what,
            v,
            after - clock.time,
            clock.time,
            clock.tmax,
            why
        ),
    ))
}
