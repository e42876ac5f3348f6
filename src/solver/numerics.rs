//! The numerics a case folder asks for: the file `NUMERICS` (TOML), which
//! `sphysics flume build` writes from the description's `[numerics]` table,
//! so that `sphysics2d` / `sphysics run` in a flume case runs the numerics
//! the flume was described with, without flags, and says which on stderr.
//!
//! A folder without the file runs as the original would (the faithful mode
//! unless `--fast`): the original's cases never have one. The flags still
//! choose over the file: `--fast` runs fast mode, `--faithful` the faithful
//! mode (refused where the file asks for physics only fast mode has).
//!
//! Keys (all optional):
//! - `mode`: `"fast"` (default) or `"faithful"`;
//! - `density_diffusion`: δ of the Molteni & Colagrossi (2009) density
//!   diffusion term, 0 (default: off) to 1 (DualSPHysics' usual 0.1);
//! - `density_diffusion_hydrostatic`: the hydrostatic-corrected form of
//!   Fourtakas et al. (2019) (needs δ > 0);
//! - `wall_pressure`: `"continuity"` (default: the dynamic boundary's
//!   particles follow the continuity equation, as the original's do) or
//!   `"extrapolated"` (their pressure from the fluid within reach, Adami,
//!   Hu & Adams 2012: [`WallPressure`]);
//! - `density_filter_hydrostatic`: the Shepard filter's sums taken of the
//!   density's departure from the hydrostatic profile (fast mode's walk:
//!   `crate::solver::fast::filter::ShepardHydrostatic`); false by default;
//! - `boundary_viscosity_factor`: the factor of the viscosity between the
//!   water and the dynamic boundary's particles (DualSPHysics'
//!   `ViscoBoundFactor`): 1 (default) the original's, 0 a wall without
//!   friction (fast mode's dynamic-boundary walk);
//! - `settle_time`: seconds of a damped start, 0 (default: none) or more
//!   (fast mode): the fluid's velocities decay at
//!   [`crate::solver::settle::DAMPING`] per second until then, so that the
//!   water at rest settles onto its boundary without ringing
//!   ([`crate::solver::settle`]); a flume's paddle waits for it.
//!
//! The environment's `SPHYSICS_FAST_DELTA` / `SPHYSICS_FAST_DELTA_HYDROSTATIC`
//! are the way to try a δ on a folder without the file; with the file they
//! are refused, so that a run never takes two answers to one question.

use crate::error::{Error, Result};
use serde::{Deserialize, Serialize};
use std::path::Path;

/// The file's name in a case folder.
pub const FILE: &str = "NUMERICS";

/// Density diffusion (delta-SPH) in fast mode's two Verlet-list walks (the
/// dynamic boundary's and the repulsive-force walls'), off by default:
/// NUMERICS' `density_diffusion`, or environment `SPHYSICS_FAST_DELTA=δ`
/// (δ > 0, commonly 0.1), adds to each fluid particle's continuity sum the
/// term of Molteni & Colagrossi (2009),
/// δ h c0 Σ_j 2 (ρ_j - ρ_i) (x_j - x_i)·∇_i W_ij / (r_ij² + 0.01 h²) m_j / ρ_j,
/// over fluid-fluid pairs (as DualSPHysics applies it); the hydrostatic
/// form (`SPHYSICS_FAST_DELTA_HYDROSTATIC=1`) takes the hydrostatic density
/// difference out of ρ_j - ρ_i first (Fourtakas et al. 2019),
/// ρ^H_ji = ρ0 ((1 + ρ0 g (z_i - z_j) / B)^(1/γ) - 1) (its series to third
/// order), so that water at rest is not diffused toward uniform density. It changes the physics, so
/// the outputs are no longer the faithful mode's; the faithful mode never
/// reads it.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct DensityDiffusion {
    /// δ; 0: off.
    pub delta: f32,
    /// The hydrostatic-corrected form.
    pub hydrostatic: bool,
}

impl DensityDiffusion {
    /// The switch from the environment (see the type).
    pub fn from_env() -> std::result::Result<DensityDiffusion, String> {
        let delta = match std::env::var("SPHYSICS_FAST_DELTA") {
            Ok(v) if !v.trim().is_empty() => {
                let d: f32 = v
                    .trim()
                    .parse()
                    .map_err(|_| format!("SPHYSICS_FAST_DELTA = {:?} is not a number", v))?;
                if !(d.is_finite() && d >= 0.0) {
                    return Err(format!(
                        "SPHYSICS_FAST_DELTA = {:?} must be zero or positive",
                        v
                    ));
                }
                d
            }
            _ => 0.0,
        };
        let hydrostatic =
            std::env::var("SPHYSICS_FAST_DELTA_HYDROSTATIC").is_ok_and(|v| v.trim() == "1");
        Ok(DensityDiffusion { delta, hydrostatic })
    }
}

/// The solver mode a case asks for.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Mode {
    /// The original's numerics, byte for byte.
    Faithful,
    /// Fast mode (`--fast`): the same physics arranged for speed, and the
    /// new physics options.
    Fast,
}

/// How the dynamic boundary's particles get their pressure in fast mode.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Deserialize, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum WallPressure {
    /// Dalrymple & Knio (2001): their density follows the continuity
    /// equation, as the fluid's does (the original's dynamic boundary).
    #[default]
    Continuity,
    /// Adami, Hu & Adams (2012): set before every interaction from the
    /// fluid within reach, with the fluid's weight for the distance
    /// (`crate::solver::fast::wall_pressure`). Fast mode's dynamic boundary
    /// only.
    Extrapolated,
}

impl WallPressure {
    /// The key's value as NUMERICS writes it.
    pub fn name(self) -> &'static str {
        match self {
            WallPressure::Continuity => "continuity",
            WallPressure::Extrapolated => "extrapolated",
        }
    }
}

/// The contents of `NUMERICS` (see the module doc).
#[derive(Debug, Clone, Copy, PartialEq, Deserialize, Serialize)]
#[serde(default, deny_unknown_fields)]
pub struct Numerics {
    pub mode: Mode,
    /// δ of the density diffusion (0: off).
    pub density_diffusion: f64,
    /// The hydrostatic-corrected form of the density diffusion.
    pub density_diffusion_hydrostatic: bool,
    /// The dynamic boundary's pressure.
    pub wall_pressure: WallPressure,
    /// The Shepard filter hydrostatic-corrected (fast mode).
    pub density_filter_hydrostatic: bool,
    /// The factor of the viscosity between the water and the dynamic
    /// boundary (fast mode; 1: the original's).
    pub boundary_viscosity_factor: f64,
    /// Seconds of a damped start (fast mode; 0: none).
    pub settle_time: f64,
}

impl Default for Numerics {
    fn default() -> Self {
        Numerics {
            mode: Mode::Fast,
            density_diffusion: 0.0,
            density_diffusion_hydrostatic: false,
            wall_pressure: WallPressure::Continuity,
            density_filter_hydrostatic: false,
            boundary_viscosity_factor: 1.0,
            settle_time: 0.0,
        }
    }
}

/// The 1-based line of `key = ...` in `text`, for messages.
fn line_of(text: &str, key: &str) -> Option<usize> {
    text.lines()
        .position(|l| {
            l.trim_start()
                .strip_prefix(key)
                .is_some_and(|r| r.trim_start().starts_with('='))
        })
        .map(|i| i + 1)
}

impl Numerics {
    /// Values no run can use, refused with the line that gives them
    /// (`text`: the file's text, when there is one; `table`: the prefix of
    /// the keys in messages, e.g. "numerics." in a flume description).
    pub fn check(&self, name: &str, text: Option<&str>, table: &str) -> Result<()> {
        let err = |key: &str, msg: String| match text.and_then(|t| line_of(t, key)) {
            Some(l) => Error::at(name, l, msg),
            None => Error::file(name, msg),
        };
        let d = self.density_diffusion;
        if !(d.is_finite() && (0.0..=1.0).contains(&d)) {
            return Err(err(
                "density_diffusion",
                format!(
                    "{table}density_diffusion = {d} is not valid: δ must be from 0 (off) to 1 \
                     (0.1 is the usual value)"
                ),
            ));
        }
        if self.density_diffusion_hydrostatic && d == 0.0 {
            return Err(err(
                "density_diffusion_hydrostatic",
                format!(
                    "{table}density_diffusion_hydrostatic = true needs {table}density_diffusion \
                     above 0 (the correction is of the diffusion term)"
                ),
            ));
        }
        if self.mode == Mode::Faithful && d > 0.0 {
            return Err(err(
                "density_diffusion",
                format!(
                    "{table}density_diffusion = {d} needs {table}mode = \"fast\": the faithful \
                     mode runs the original's numerics only"
                ),
            ));
        }
        if self.mode == Mode::Faithful && self.wall_pressure != WallPressure::Continuity {
            return Err(err(
                "wall_pressure",
                format!(
                    "{table}wall_pressure = \"{}\" needs {table}mode = \"fast\": the faithful \
                     mode runs the original's numerics only",
                    self.wall_pressure.name()
                ),
            ));
        }
        let f = self.boundary_viscosity_factor;
        if !(f.is_finite() && f >= 0.0) {
            return Err(err(
                "boundary_viscosity_factor",
                format!(
                    "{table}boundary_viscosity_factor = {f} is not valid: the factor must be 0 \
                     (no friction at the walls) or more (1: the original's)"
                ),
            ));
        }
        if self.mode == Mode::Faithful && f != 1.0 {
            return Err(err(
                "boundary_viscosity_factor",
                format!(
                    "{table}boundary_viscosity_factor = {f} needs {table}mode = \"fast\": the \
                     faithful mode runs the original's numerics only"
                ),
            ));
        }
        if self.mode == Mode::Faithful && self.density_filter_hydrostatic {
            return Err(err(
                "density_filter_hydrostatic",
                format!(
                    "{table}density_filter_hydrostatic = true needs {table}mode = \"fast\": the \
                     faithful mode runs the original's numerics only"
                ),
            ));
        }
        let st = self.settle_time;
        if !(st.is_finite() && st >= 0.0) {
            return Err(err(
                "settle_time",
                format!(
                    "{table}settle_time = {st} is not valid: the damped start lasts 0 (none) \
                     or more seconds"
                ),
            ));
        }
        if self.mode == Mode::Faithful && st > 0.0 {
            return Err(err(
                "settle_time",
                format!(
                    "{table}settle_time = {st} needs {table}mode = \"fast\": the faithful mode \
                     runs the original's numerics only"
                ),
            ));
        }
        Ok(())
    }

    /// The file's text parsed and checked (`name` for messages).
    pub fn parse(name: &str, text: &str) -> Result<Numerics> {
        let n: Numerics = toml::from_str(text).map_err(|e| Error::toml(name, text, &e))?;
        n.check(name, Some(text), "")?;
        Ok(n)
    }

    /// The folder's `NUMERICS`, if it has one.
    pub fn read(dir: &Path) -> Result<Option<Numerics>> {
        let path = dir.join(FILE);
        match std::fs::read_to_string(&path) {
            Ok(t) => Numerics::parse(FILE, &t).map(Some),
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => Ok(None),
            Err(e) => Err(Error::io(&path, e)),
        }
    }

    /// The file as the flume builder writes it.
    pub fn to_text(&self) -> String {
        let mode = match self.mode {
            Mode::Fast => "fast",
            Mode::Faithful => "faithful",
        };
        format!(
            "# The numerics of this case (written by `sphysics flume build` from the\n\
             # description's [numerics] table); sphysics2d reads it. --fast and\n\
             # --faithful choose the mode over it.\n\
             mode = \"{mode}\"\n\
             density_diffusion = {:?}   # delta of Molteni & Colagrossi (2009); 0: off\n\
             density_diffusion_hydrostatic = {}   # Fourtakas et al. (2019) form\n\
             wall_pressure = \"{}\"   # continuity, or extrapolated (Adami et al. 2012)\n",
            self.density_diffusion,
            self.density_diffusion_hydrostatic,
            self.wall_pressure.name()
        ) + if self.density_filter_hydrostatic {
            // written only when set, so that the files of before stay as
            // they were
            "density_filter_hydrostatic = true   # the Shepard filter hydrostatic-corrected\n"
        } else {
            ""
        } + &if self.boundary_viscosity_factor != 1.0 {
            // the same
            format!(
                "boundary_viscosity_factor = {:?}   # the viscosity between water and boundary, \
                 times\n",
                self.boundary_viscosity_factor
            )
        } else {
            String::new()
        } + &if self.settle_time > 0.0 {
            // the same
            format!(
                "settle_time = {:?}   # s of a damped start (the water settles, the paddle \
                 waits)\n",
                self.settle_time
            )
        } else {
            String::new()
        }
    }

    /// The density diffusion switch of fast mode.
    pub fn diffusion(&self) -> DensityDiffusion {
        DensityDiffusion {
            delta: self.density_diffusion as f32,
            hydrostatic: self.density_diffusion_hydrostatic,
        }
    }
}

/// What a run takes from the flags, the folder's `NUMERICS` and the
/// environment ([`choose`]).
#[derive(Debug, Clone, PartialEq)]
pub struct Chosen {
    /// Fast mode.
    pub fast: bool,
    pub delta: DensityDiffusion,
    pub wall_pressure: WallPressure,
    /// The Shepard filter hydrostatic-corrected (fast mode).
    pub filter_hydrostatic: bool,
    /// The factor of the viscosity between water and the dynamic boundary.
    pub visc_bound: f32,
    /// Seconds of the damped start (fast mode; 0: none).
    pub settle_time: f32,
    /// The line that says so (None: a folder without `NUMERICS`, where
    /// nothing new is said).
    pub line: Option<String>,
}

/// The mode, the density diffusion and the wall pressure a run takes, from
/// the flags (`--fast`, `--faithful`), the folder's `NUMERICS` and the
/// environment (see [`Chosen`]).
pub fn choose(dir: &Path, fast_flag: bool, faithful_flag: bool) -> Result<Chosen> {
    if fast_flag && faithful_flag {
        return Err(Error::file(
            "sphysics2d",
            "--fast and --faithful: choose one mode",
        ));
    }
    let env = || DensityDiffusion::from_env().map_err(|e| Error::file("sphysics2d", e));
    let Some(n) = Numerics::read(dir)? else {
        let fast = fast_flag;
        let d = if fast { env()? } else { Default::default() };
        return Ok(Chosen {
            fast,
            delta: d,
            wall_pressure: WallPressure::Continuity,
            filter_hydrostatic: false,
            visc_bound: 1.0,
            settle_time: 0.0,
            line: None,
        });
    };
    if std::env::var_os("SPHYSICS_FAST_DELTA").is_some()
        || std::env::var_os("SPHYSICS_FAST_DELTA_HYDROSTATIC").is_some()
    {
        return Err(Error::file(
            FILE,
            "the folder's NUMERICS sets the density diffusion: unset SPHYSICS_FAST_DELTA \
             and SPHYSICS_FAST_DELTA_HYDROSTATIC, or edit NUMERICS",
        ));
    }
    let fast = if fast_flag {
        true
    } else if faithful_flag {
        if n.wall_pressure != WallPressure::Continuity {
            return Err(Error::file(
                FILE,
                format!(
                    "wall_pressure = \"{}\" needs fast mode: run without --faithful, or set \
                     wall_pressure = \"continuity\" in NUMERICS",
                    n.wall_pressure.name()
                ),
            ));
        }
        if n.density_filter_hydrostatic {
            return Err(Error::file(
                FILE,
                "density_filter_hydrostatic = true needs fast mode: run without --faithful, or \
                 set density_filter_hydrostatic = false in NUMERICS",
            ));
        }
        if n.boundary_viscosity_factor != 1.0 {
            return Err(Error::file(
                FILE,
                format!(
                    "boundary_viscosity_factor = {} needs fast mode: run without --faithful, or \
                     set boundary_viscosity_factor = 1 in NUMERICS",
                    n.boundary_viscosity_factor
                ),
            ));
        }
        if n.density_diffusion > 0.0 {
            return Err(Error::file(
                FILE,
                format!(
                    "density_diffusion = {} needs fast mode: run without --faithful, or set \
                     density_diffusion = 0 in NUMERICS",
                    n.density_diffusion
                ),
            ));
        }
        if n.settle_time > 0.0 {
            return Err(Error::file(
                FILE,
                format!(
                    "settle_time = {} needs fast mode: run without --faithful, or set \
                     settle_time = 0 in NUMERICS",
                    n.settle_time
                ),
            ));
        }
        false
    } else {
        n.mode == Mode::Fast
    };
    let d = if fast {
        n.diffusion()
    } else {
        Default::default()
    };
    let how = if fast_flag || faithful_flag {
        "the flag over NUMERICS"
    } else {
        "from NUMERICS"
    };
    let mut line = format!(
        "numerics {how}: {} mode",
        if fast { "fast" } else { "faithful" }
    );
    if d.delta > 0.0 {
        line.push_str(&format!(
            ", density diffusion δ = {} ({})",
            d.delta,
            if d.hydrostatic {
                "Molteni & Colagrossi 2009, hydrostatic-corrected as Fourtakas et al. 2019"
            } else {
                "Molteni & Colagrossi 2009"
            }
        ));
    } else {
        line.push_str(", no density diffusion");
    }
    let wall_pressure = if fast {
        n.wall_pressure
    } else {
        WallPressure::Continuity
    };
    if wall_pressure == WallPressure::Extrapolated {
        line.push_str(
            ", the dynamic boundary's pressure extrapolated from the fluid (Adami et al. 2012)",
        );
    }
    let filter_hydrostatic = fast && n.density_filter_hydrostatic;
    if filter_hydrostatic {
        line.push_str(", the Shepard filter hydrostatic-corrected");
    }
    let visc_bound = if fast {
        n.boundary_viscosity_factor as f32
    } else {
        1.0
    };
    if visc_bound != 1.0 {
        line.push_str(&format!(
            ", the viscosity between water and boundary times {visc_bound}"
        ));
    }
    let settle_time = if fast { n.settle_time as f32 } else { 0.0 };
    if settle_time > 0.0 {
        line.push_str(&format!(
            ", a damped start of {settle_time} s (velocities decay at {}/s)",
            crate::solver::settle::DAMPING
        ));
    }
    Ok(Chosen {
        fast,
        delta: d,
        wall_pressure,
        filter_hydrostatic,
        visc_bound,
        settle_time,
        line: Some(line),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_and_round_trip() {
        let n = Numerics::parse("NUMERICS", "").unwrap();
        assert_eq!(n, Numerics::default());
        let m = Numerics {
            mode: Mode::Fast,
            density_diffusion: 0.1,
            density_diffusion_hydrostatic: true,
            wall_pressure: WallPressure::Extrapolated,
            density_filter_hydrostatic: true,
            boundary_viscosity_factor: 0.0,
            settle_time: 0.3,
        };
        assert_eq!(Numerics::parse("NUMERICS", &m.to_text()).unwrap(), m);
        // written only when set: the files of before keep their bytes
        let d = Numerics::default().to_text();
        assert!(!d.contains("density_filter_hydrostatic"));
        assert!(!d.contains("boundary_viscosity_factor"));
        assert!(!d.contains("settle_time"));
    }

    #[test]
    fn bad_values_name_their_line() {
        for (text, line, what) in [
            (
                "mode = \"fast\"\ndensity_diffusion = 2.0\n",
                2,
                "density_diffusion = 2",
            ),
            ("density_diffusion = -0.1\n", 1, "density_diffusion = -0.1"),
            (
                "mode = \"fast\"\n\ndensity_diffusion_hydrostatic = true\n",
                3,
                "needs density_diffusion",
            ),
            (
                "mode = \"faithful\"\ndensity_diffusion = 0.1\n",
                2,
                "needs mode = \"fast\"",
            ),
            (
                "mode = \"faithful\"\nwall_pressure = \"extrapolated\"\n",
                2,
                "needs mode = \"fast\"",
            ),
            (
                "mode = \"faithful\"\ndensity_filter_hydrostatic = true\n",
                2,
                "needs mode = \"fast\"",
            ),
            (
                "mode = \"faithful\"\nboundary_viscosity_factor = 0.0\n",
                2,
                "needs mode = \"fast\"",
            ),
            (
                "\nboundary_viscosity_factor = -1.0\n",
                2,
                "boundary_viscosity_factor = -1 is not valid",
            ),
            (
                "mode = \"faithful\"\nsettle_time = 0.3\n",
                2,
                "needs mode = \"fast\"",
            ),
            (
                "\n\nsettle_time = -0.1\n",
                3,
                "settle_time = -0.1 is not valid",
            ),
            ("wall_pressure = \"mirror\"\n", 1, "unknown variant"),
            ("mode = \"quick\"\n", 1, "unknown variant"),
            ("\nspeed = 1\n", 2, "unknown field"),
        ] {
            let e = Numerics::parse("NUMERICS", text).unwrap_err();
            assert_eq!(e.line, Some(line), "{text:?}: {e}");
            assert!(e.to_string().contains(what), "{text:?}: {e}");
        }
    }
}
