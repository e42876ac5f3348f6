//! The AAU wave flume (seed, Appendices B.4 and C): a description file and
//! the builder that turns it into a case folder for `sphysics2d`.
//!
//! A description is a small TOML file ([`Flume`]); every key is optional and
//! a missing key takes the default, which is the seed's value where the seed
//! gives one and an inferred value (documented on the field) where it does
//! not. [`init_text`] is that file with every default written out and
//! explained; [`build`] writes the case folder: the generator's files
//! (INDAT, IPART, NORMALS.init, wavemaker, ...) made by the generator itself
//! with the flume geometry of `gen::waveflume_aau` in place of its box, the
//! paddle's position series, and the probe list `PROBES`.
//!
//! The numerical options (cubic spline kernel, symplectic stepping, Shepard
//! filter every 30 steps, Tait equation of state, double-precision
//! positions) are those of the project's piston demonstration case (case 3);
//! the walls and the viscosity are `[numerics]` keys ([`FlumeNumerics`]):
//! by default the dynamic boundary with artificial viscosity α = 0.01,
//! which a measured study chose (docs/flume.md), and on request the seed's
//! repulsive-force walls (iBC = 1) with laminar + SPS viscosity.

pub mod series;

use crate::error::{Error, Result};
use crate::gen::waveflume_aau::FlumeGeometry;
use crate::gen::Gen;
use crate::solver::numerics::{self, Numerics};
use serde::{Deserialize, Serialize};
use series::{Layout, PaddleSeries};
use std::io::Write;
use std::path::Path;

/// The name of the paddle series the builder writes into the case folder.
pub const SERIES_FILE: &str = "paddle_series.txt";
/// The name of the probe list the builder writes into the case folder.
pub const PROBES_FILE: &str = "PROBES";

/// A flume description (FLUME.toml).
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Flume {
    /// Particle spacing, m (the same along x and z; seed: 0.01).
    pub dx: f64,
    /// Still-water depth, m. Inferred: the seed gives no depth, only that the
    /// platform (0.45 m) is above the still-water level and that dx = 0.01
    /// gives 75,669 particles; 0.43 m gives about that count with a 17 m
    /// long water body.
    pub depth: f64,
    /// Simulated time, s.
    pub tmax: f64,
    /// Interval between output frames, s.
    pub out: f64,
    /// Initial time step, s (the step is variable).
    pub dt: f64,
    /// CFL number of the variable time step.
    pub cfl: f64,
    /// h = h_coefficient * sqrt(dx^2 + dz^2).
    pub h_coefficient: f64,
    /// Coefficient of the speed of sound.
    pub sound_coefficient: f64,
    /// Samples per second of the gauges and transducers (`rate` in PROBES).
    pub probe_rate: f64,
    /// The piston paddle and its motion.
    pub paddle: Paddle,
    /// The structure at the end of the flume.
    pub structure: Structure,
    /// Wave gauges (Table C.3).
    pub gauge: Vec<Gauge>,
    /// Pressure transducers (Table C.2).
    pub transducer: Vec<Transducer>,
    /// The numerics the case runs with: the viscosity and the walls go into
    /// the generator's answers (INDAT), the rest into the case's `NUMERICS`,
    /// which `sphysics2d` reads (see [`crate::solver::numerics`]).
    pub numerics: FlumeNumerics,
}

/// The viscosity of a flume case: the generator's three kinds.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Viscosity {
    /// Monaghan's (1992) artificial viscosity, `alpha`.
    Artificial,
    /// Laminar viscosity (Morris et al. 1997; Lo & Shao 2002), `nu`.
    Laminar,
    /// Laminar + sub-particle-scale turbulence (Dalrymple & Rogers 2006),
    /// `nu`: what case 3 and the seed's runs use.
    LaminarSps,
}

impl Viscosity {
    /// The generator's answer to "Kind of viscosity".
    fn code(self) -> i32 {
        match self {
            Viscosity::Artificial => 1,
            Viscosity::Laminar => 2,
            Viscosity::LaminarSps => 3,
        }
    }
}

/// The smoothing kernel of a flume case: the generator's four kinds.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum KernelKind {
    /// Gaussian (Gingold & Monaghan 1977).
    Gaussian,
    /// Quadratic (Johnson, Stryk & Beissel 1996).
    Quadratic,
    /// Cubic spline (Monaghan & Lattanzio 1985): the seed's.
    Cubic,
    /// Quintic Wendland (Wendland 1995), as DualSPHysics' flumes use.
    Wendland,
}

impl KernelKind {
    /// The generator's answer to "Kernel" (INDAT's first line).
    fn code(self) -> i32 {
        match self {
            KernelKind::Gaussian => 1,
            KernelKind::Quadratic => 2,
            KernelKind::Cubic => 3,
            KernelKind::Wendland => 5,
        }
    }
}

/// The walls of a flume case: the generator's two boundary kinds.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Boundary {
    /// Monaghan & Kos (1999) repulsive-force walls, one row of particles
    /// with normals (the seed's).
    Repulsive,
    /// Dalrymple & Knio (2001) dynamic boundary: fixed particles in
    /// staggered rows deep enough for the kernel's reach, which take part
    /// in the sums as fluid does.
    Dynamic,
}

/// The description's `[numerics]`: the solver's [`Numerics`] (written to
/// `NUMERICS`), the viscosity and the walls (written to INDAT through the
/// generator).
#[derive(Debug, Clone, Copy, PartialEq, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct FlumeNumerics {
    pub mode: numerics::Mode,
    pub density_diffusion: f64,
    pub density_diffusion_hydrostatic: bool,
    pub viscosity: Viscosity,
    /// α of the artificial viscosity (read with `viscosity = "artificial"`).
    pub alpha: f64,
    /// ν of the laminar viscosities, m²/s (water: 1e-6).
    pub nu: f64,
    /// The repulsive-force walls' viscosity (Monaghan & Kos 1999): a
    /// friction of the fluid particles within reach of a wall particle,
    /// pVol visc_wall (r·∇W)/(r² + η²) times their velocity relative to
    /// the wall (case 3's value 1e-5, which is negligible).
    pub wall_viscosity: f64,
    /// The walls (and the paddle): repulsive-force or dynamic boundary.
    pub boundary: Boundary,
    /// The smoothing kernel.
    pub kernel: KernelKind,
}

impl Default for FlumeNumerics {
    fn default() -> Self {
        let n = Numerics::default();
        FlumeNumerics {
            mode: n.mode,
            // with the dynamic boundary in fast mode (see
            // [`FlumeNumerics::settle_defaults`] for the other numerics):
            // the still flume's pressure noise halved, the waves as high
            // at dx = 0.02 (docs/flume.md)
            density_diffusion: 0.1,
            density_diffusion_hydrostatic: true,
            // the measured study of docs/flume.md ("Why the waves lose
            // height"): the dynamic boundary with a small artificial
            // viscosity keeps the designed wave best, and runs fastest
            viscosity: Viscosity::Artificial,
            alpha: 0.01,
            nu: 1.0e-6,
            wall_viscosity: 1.0e-5,
            boundary: Boundary::Dynamic,
            // the seed's; the Wendland kernel kept less of the wave at
            // dx = 0.04 (docs/flume.md, "What else the wave's height
            // depends on")
            kernel: KernelKind::Cubic,
        }
    }
}

impl FlumeNumerics {
    /// The defaults that follow the other choices, for a `[numerics]`
    /// table parsed from `text`: density diffusion runs with the dynamic
    /// boundary in fast mode only unless the table names it, so the
    /// faithful mode and the seed's repulsive-force numerics stay as they
    /// were (no diffusion) without a word.
    fn settle_defaults(&mut self, text: &str) {
        let written = |key: &str| {
            text.parse::<toml::Table>()
                .ok()
                .and_then(|t| t.get("numerics").and_then(|n| n.get(key)).map(|_| ()))
                .is_some()
        };
        let diffusion = self.mode == numerics::Mode::Fast && self.boundary == Boundary::Dynamic;
        if !diffusion && !written("density_diffusion") {
            self.density_diffusion = 0.0;
        }
        // the hydrostatic form goes with the diffusion it corrects
        if self.density_diffusion == 0.0 && !written("density_diffusion_hydrostatic") {
            self.density_diffusion_hydrostatic = false;
        }
    }

    /// What the case's `NUMERICS` holds.
    pub fn solver(&self) -> Numerics {
        Numerics {
            mode: self.mode,
            density_diffusion: self.density_diffusion,
            density_diffusion_hydrostatic: self.density_diffusion_hydrostatic,
        }
    }

    /// The generator's answers for the viscosity: its kind and its value.
    fn viscosity_answers(&self) -> (i32, f64) {
        let v = match self.viscosity {
            Viscosity::Artificial => self.alpha,
            Viscosity::Laminar | Viscosity::LaminarSps => self.nu,
        };
        (self.viscosity.code(), v)
    }
}

/// The piston paddle.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Paddle {
    /// A paddle position series (displacements in m, relative to `x`):
    /// one column at `rate`, or two columns (time, x). A relative path is
    /// taken from the folder of the description file.
    pub series: Option<String>,
    /// Regular waves instead of a series, designed with Biesel's transfer
    /// function for the still-water depth.
    pub regular: Option<Regular>,
    /// Samples per second of a one-column series (and of the designed one;
    /// the experiment logged the paddle at 1000 Hz).
    pub rate: f64,
    /// Rest position of the paddle from the left end of the domain, m
    /// (inferred: room for half a stroke behind it).
    pub x: f64,
    /// Distance from the paddle's rest position to the wall, m (seed:
    /// "approximately 17 m").
    pub distance: f64,
    /// Height of the paddle (and of the domain), m (inferred: well above
    /// the platform, so no water spills behind the paddle).
    pub top: f64,
}

/// Regular waves made by the piston.
#[derive(Debug, Clone, Copy, PartialEq, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Regular {
    /// Wave height, m.
    pub height: f64,
    /// Wave period, s.
    pub period: f64,
    /// Duration of the half-cosine ramp that starts the paddle, s.
    pub ramp: f64,
}

/// The structure: pebble toe, vertical wall and the platform reaching out
/// from the top of the wall toward the paddle.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Structure {
    /// Length of the toe of pebbles along the bed, m (seed: 0.30).
    pub toe_length: f64,
    /// Height of the toe, m (inferred).
    pub toe_height: f64,
    /// Flat crest of the toe in front of the wall, m (inferred; the rest
    /// of the toe's length is its slope).
    pub toe_crest: f64,
    /// Level of the platform's underside above the bed, m (seed: 0.45).
    pub platform_level: f64,
    /// How far the platform reaches out from the wall, m (inferred).
    pub platform_length: f64,
    /// Thickness of the wall and the platform, m (seed: 20 mm plywood).
    pub thickness: f64,
}

/// A wave gauge.
#[derive(Debug, Clone, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct Gauge {
    pub name: String,
    /// Distance from the wall toward the paddle, m (as Table C.3 measures).
    pub position: f64,
}

/// A pressure transducer on the wall or under the platform.
#[derive(Debug, Clone, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct Transducer {
    pub name: String,
    /// "wall" or "platform".
    pub on: String,
    /// Level above the bed, m (on the wall); ignored on the platform.
    #[serde(default)]
    pub level: f64,
    /// Distance from the wall along the platform, m (on the platform).
    #[serde(default)]
    pub distance: f64,
    /// Diameter of the sensing face, m.
    pub diameter: f64,
}

impl Default for Flume {
    fn default() -> Self {
        Flume {
            dx: 0.01,
            depth: 0.43,
            tmax: 30.0,
            out: 0.1,
            dt: 1.0e-4,
            cfl: 0.2,
            // 1.2, not the seed's 0.92: the kernel reaches 3.4 spacings
            // (about 36 neighbours, not 21), and the designed wave keeps
            // its height far better along the flume for 1.4 times the
            // time (measured, docs/flume.md, "the kernel's reach")
            h_coefficient: 1.2,
            // 12, not case 3's 16: 1.32 times fewer steps, the water's
            // density within 0.82 % of rho0 and the waves as high or higher
            // (measured, docs/performance.md)
            sound_coefficient: 12.0,
            probe_rate: 1000.0,
            paddle: Paddle::default(),
            structure: Structure::default(),
            gauge: default_gauges(),
            transducer: default_transducers(),
            numerics: FlumeNumerics::default(),
        }
    }
}

impl Default for Paddle {
    fn default() -> Self {
        Paddle {
            series: None,
            regular: None,
            rate: 1000.0,
            x: 0.5,
            distance: 17.0,
            top: 0.8,
        }
    }
}

impl Default for Regular {
    fn default() -> Self {
        Regular {
            height: 0.10,
            period: 2.0,
            ramp: 2.0,
        }
    }
}

impl Default for Structure {
    fn default() -> Self {
        Structure {
            toe_length: 0.30,
            toe_height: 0.10,
            toe_crest: 0.10,
            platform_level: 0.45,
            platform_length: 0.30,
            thickness: 0.02,
        }
    }
}

/// The nine gauges of Table C.3, three groups of three.
pub fn default_gauges() -> Vec<Gauge> {
    [
        ("G1A", 15.73),
        ("G1B", 15.63),
        ("G1C", 15.43),
        ("G2A", 11.73),
        ("G2B", 11.63),
        ("G2C", 11.43),
        ("G3A", 4.14),
        ("G3B", 4.04),
        ("G3C", 3.84),
    ]
    .iter()
    .map(|&(n, p)| Gauge {
        name: n.to_string(),
        position: p,
    })
    .collect()
}

/// The sixteen transducers of Table C.2: row AA (19 mm) and row BB (8 mm),
/// five levels on the wall and three places under the platform each. The
/// distances along the platform are not in the seed (inferred: 50, 100 and
/// 150 mm from the wall).
pub fn default_transducers() -> Vec<Transducer> {
    let aa = ["002", "003", "006", "007", "008", "009", "011", "012"];
    let bb = ["463", "465", "470", "471", "473", "475", "477", "479"];
    let levels = [0.140, 0.285, 0.335, 0.385, 0.435];
    let along = [0.05, 0.10, 0.15];
    let mut v = Vec::new();
    for (row, d) in [(aa, 0.019), (bb, 0.008)] {
        for (k, n) in row.iter().enumerate() {
            let (on, level, distance) = if k < 5 {
                ("wall", levels[k], 0.0)
            } else {
                ("platform", 0.0, along[k - 5])
            };
            v.push(Transducer {
                name: format!("P{}", n),
                on: on.to_string(),
                level,
                distance,
                diameter: d,
            });
        }
    }
    v
}

/// A flume description from its TOML text (`name` in errors).
pub fn parse(name: &str, text: &str) -> Result<Flume> {
    let mut f: Flume = toml::from_str(text).map_err(|e| Error::toml(name, text, &e))?;
    f.numerics.settle_defaults(text);
    f.check_text(name, Some(text))?;
    Ok(f)
}

/// Where a bad value of a flume description is: the file's name and, when
/// there is one, its text (for the line of the key).
struct Place<'a> {
    name: &'a str,
    text: Option<&'a str>,
}

impl Place<'_> {
    /// The error for the key `key` of table `table` (entry `index` of a
    /// list of tables): at its line where the text has it.
    fn at(&self, table: &str, index: Option<usize>, key: &str, msg: String) -> Error {
        match self.text.and_then(|t| key_line(t, table, index, key)) {
            Some(l) => Error::at(self.name, l, msg),
            None => Error::file(self.name, msg),
        }
    }

    /// [`Place::at`] for `what` written "key", "table.key" or
    /// "table.sub.key".
    fn locate(&self, what: &str, msg: String) -> Error {
        let (table, key) = match what.split_once('.') {
            Some((t, k)) => (t, k.rsplit('.').next().unwrap_or(k)),
            None => ("", what),
        };
        self.at(table, None, key, msg)
    }

    /// `what = v` is not valid, because `need`.
    fn bad(&self, what: &str, v: f64, need: &str) -> Result<()> {
        Err(self.locate(what, format!("{} = {} is not valid: {}", what, v, need)))
    }
}

/// The 1-based line where `key` is written in a TOML text: in the top level
/// (`table` ""), in `[table]`, or in the `index`-th (0-based) `[[table]]`;
/// that table's header line when the key is not written there (a default, or
/// an inline table); None when neither is found. Only for messages: the
/// values come from the parsed description.
fn key_line(text: &str, table: &str, index: Option<usize>, key: &str) -> Option<usize> {
    let mut count: std::collections::HashMap<String, usize> = Default::default();
    let mut here = table.is_empty() && index.is_none();
    let mut header = None;
    for (i, l) in text.lines().enumerate() {
        let t = l.trim();
        if let Some(h) = t.strip_prefix("[[").and_then(|r| r.split("]]").next()) {
            let h = h.trim();
            let n = count.entry(h.to_string()).or_insert(0);
            *n += 1;
            here = h == table && index == Some(*n - 1);
        } else if let Some(h) = t.strip_prefix('[').and_then(|r| r.split(']').next()) {
            here = h.trim() == table && index.is_none();
        } else if here {
            if let Some(rest) = t.strip_prefix(key) {
                if rest.trim_start().starts_with('=') {
                    return Some(i + 1);
                }
            }
            continue;
        } else {
            continue;
        }
        if here && header.is_none() {
            header = Some(i + 1);
        }
    }
    header
}

impl Flume {
    /// Values the builder cannot work with.
    pub fn check(&self, name: &str) -> Result<()> {
        self.check_text(name, None)
    }

    /// [`Flume::check`], with the description's text (when there is one)
    /// to name the line of a bad value. Everything the builder writes that
    /// the generator or the solver would refuse (or run on wrongly) is
    /// refused here, in one place, before anything is written.
    pub fn check_text(&self, name: &str, text: Option<&str>) -> Result<()> {
        let p = Place { name, text };
        self.check_numerics(&p)?;
        self.check_structure(&p)?;
        self.check_paddle(&p)?;
        self.check_probe_names(&p)?;
        self.check_probes(&p)
    }

    /// check_text: the numerical options: the solver's, alpha, the wall viscosity and nu.
    fn check_numerics(&self, p: &Place) -> Result<()> {
        self.numerics.solver().check(p.name, p.text, "numerics.")?;
        let n = &self.numerics;
        if !(n.alpha.is_finite() && n.alpha > 0.0 && n.alpha <= 1.0) {
            return p.bad("numerics.alpha", n.alpha, "the artificial viscosity's alpha must be above 0 and at most 1 (0.01 to 0.1 are usual)");
        }
        if !(n.wall_viscosity.is_finite() && (0.0..=1.0).contains(&n.wall_viscosity)) {
            return p.bad(
                "numerics.wall_viscosity",
                n.wall_viscosity,
                "the wall viscosity must be from 0 to 1",
            );
        }
        if !(n.nu.is_finite() && n.nu > 0.0 && n.nu <= 1.0) {
            return p.bad(
                "numerics.nu",
                n.nu,
                "the laminar viscosity nu must be above 0 and at most 1 m^2/s (water: 1e-6)",
            );
        }
        Ok(())
    }

    /// check_text: the structure's dimensions against each other, the paddle's distance and the depth.
    fn check_structure(&self, p: &Place) -> Result<()> {
        let s = &self.structure;
        for (what, v) in [
            ("dx", self.dx),
            ("depth", self.depth),
            ("tmax", self.tmax),
            ("out", self.out),
            ("dt", self.dt),
            ("cfl", self.cfl),
            ("h_coefficient", self.h_coefficient),
            ("sound_coefficient", self.sound_coefficient),
            ("probe_rate", self.probe_rate),
            ("paddle.rate", self.paddle.rate),
            ("paddle.distance", self.paddle.distance),
            ("paddle.top", self.paddle.top),
            ("structure.platform_level", s.platform_level),
        ] {
            if !(v > 0.0 && v.is_finite()) {
                return p.bad(what, v, "it must be a positive number");
            }
        }
        for (what, v) in [
            ("paddle.x", self.paddle.x),
            ("structure.toe_length", s.toe_length),
            ("structure.toe_height", s.toe_height),
            ("structure.toe_crest", s.toe_crest),
            ("structure.platform_length", s.platform_length),
            ("structure.thickness", s.thickness),
        ] {
            if !(v >= 0.0 && v.is_finite()) {
                return p.bad(what, v, "it must be zero or positive");
            }
        }
        if s.toe_length >= self.paddle.distance {
            return p.bad(
                "structure.toe_length",
                s.toe_length,
                "the toe must be shorter than the paddle's distance to the wall",
            );
        }
        if s.toe_height >= self.depth {
            return p.bad(
                "structure.toe_height",
                s.toe_height,
                "the toe must stay under the still-water level",
            );
        }
        if s.platform_level <= s.toe_height {
            return p.bad(
                "structure.platform_level",
                s.platform_level,
                "the platform must be above the toe",
            );
        }
        if self.depth >= s.platform_level {
            return p.bad(
                "depth",
                self.depth,
                &format!(
                    "the still-water level must be under the platform \
                     (structure.platform_level = {})",
                    s.platform_level
                ),
            );
        }
        Ok(())
    }

    /// check_text: the CFL number and the paddle: its height, and one motion (a series or a regular wave) with sensible values.
    fn check_paddle(&self, p: &Place) -> Result<()> {
        // Above 1 the variable step outruns the CFL condition it is named
        // after; the solver would still run, on a step the physics cannot
        // follow.
        if self.cfl > 1.0 {
            return p.bad("cfl", self.cfl, "the CFL number must be at most 1");
        }
        if self.paddle.top <= self.depth {
            return p.bad(
                "paddle.top",
                self.paddle.top,
                "the paddle must reach above the still-water level",
            );
        }
        if self.paddle.series.is_some() && self.paddle.regular.is_some() {
            return Err(Error::file(
                p.name,
                "[paddle] has both series and regular: give one of them",
            ));
        }
        if let Some(r) = self.paddle.regular {
            for (what, v) in [
                ("paddle.regular.height", r.height),
                ("paddle.regular.period", r.period),
            ] {
                if !(v > 0.0 && v.is_finite()) {
                    return p.bad(what, v, "it must be a positive number");
                }
            }
            if !(r.ramp >= 0.0 && r.ramp.is_finite()) {
                return p.bad("paddle.regular.ramp", r.ramp, "it must be zero or positive");
            }
        }
        Ok(())
    }

    /// check_text: the gauges' and transducers' names: the solver's rules for PROBES' names, over both lists together.
    fn check_probe_names(&self, p: &Place) -> Result<()> {
        // Gauges and transducers share one list of names in PROBES and in
        // the probe CSV's header, so the solver's rules for names apply
        // to both together.
        let mut names: Vec<(&str, &str, usize)> = Vec::new();
        let entries = self
            .gauge
            .iter()
            .enumerate()
            .map(|(k, g)| ("gauge", k, g.name.as_str()))
            .chain(
                self.transducer
                    .iter()
                    .enumerate()
                    .map(|(k, t)| ("transducer", k, t.name.as_str())),
            );
        for (table, k, n) in entries {
            let err = |msg: String| Err(p.at(table, Some(k), "name", msg));
            if n.is_empty() || n.contains([',', '"', '\n', '\r']) || n != n.trim() {
                return err(format!(
                    "{} name {:?} must be non-empty, without commas, quotes or surrounding blanks",
                    table, n
                ));
            }
            if n == "time" {
                return err(format!(
                    "{} name \"time\" is taken by the time column of the probe records",
                    table
                ));
            }
            if let Some((_, t2, k2)) = names.iter().find(|(m, _, _)| *m == n) {
                return err(format!(
                    "{} name {:?} is already used by {} number {}",
                    table,
                    n,
                    t2,
                    k2 + 1
                ));
            }
            names.push((n, table, k));
        }
        Ok(())
    }

    /// check_text: the gauges inside the flume, the transducers on the wall's face or under the platform.
    fn check_probes(&self, p: &Place) -> Result<()> {
        let s = &self.structure;
        let d = self.paddle.distance;
        for (k, g) in self.gauge.iter().enumerate() {
            if !(g.position.is_finite() && g.position > 0.0 && g.position < d) {
                return Err(p.at(
                    "gauge",
                    Some(k),
                    "position",
                    format!(
                        "gauge {}: position = {} is outside the flume: it must be between \
                         the wall (0) and the paddle (paddle.distance = {})",
                        g.name, g.position, d
                    ),
                ));
            }
        }
        for (k, t) in self.transducer.iter().enumerate() {
            let bad_t = |key: &str, msg: String| {
                Err(p.at(
                    "transducer",
                    Some(k),
                    key,
                    format!("transducer {}: {}", t.name, msg),
                ))
            };
            if t.on != "wall" && t.on != "platform" {
                return bad_t(
                    "on",
                    format!("on = \"{}\" must be \"wall\" or \"platform\"", t.on),
                );
            }
            if !(t.diameter.is_finite() && t.diameter >= 0.0) {
                return bad_t(
                    "diameter",
                    format!("diameter = {} must be zero or positive", t.diameter),
                );
            }
            // The wall's face runs from the toe's top to the platform's
            // underside; the platform's underside from the wall to its edge.
            if t.on == "wall"
                && !(t.level.is_finite() && t.level >= s.toe_height && t.level <= s.platform_level)
            {
                return bad_t(
                    "level",
                    format!(
                        "level = {} is off the wall's face, which runs from the toe \
                         (structure.toe_height = {}) up to the platform \
                         (structure.platform_level = {})",
                        t.level, s.toe_height, s.platform_level
                    ),
                );
            }
            if t.on == "platform"
                && !(t.distance.is_finite() && t.distance >= 0.0 && t.distance <= s.platform_length)
            {
                return bad_t(
                    "distance",
                    format!(
                        "distance = {} is off the platform, which reaches \
                         structure.platform_length = {} from the wall",
                        t.distance, s.platform_length
                    ),
                );
            }
        }
        Ok(())
    }

    /// The regular waves the paddle makes: the ones given, or the default
    /// when no series is given either.
    pub fn regular(&self) -> Option<Regular> {
        match (&self.paddle.series, self.paddle.regular) {
            (None, None) => Some(Regular::default()),
            (_, r) => r,
        }
    }
}

/// The paddle displacement for regular waves on `depth`, sampled at `rate`
/// for `duration` seconds: the Biesel design of `sphysics paddle regular`
/// ([`crate::waves::biesel::paddle_regular`]).
pub fn regular_series(r: Regular, depth: f64, rate: f64, duration: f64) -> Result<PaddleSeries> {
    let d = crate::waves::biesel::paddle_regular(&crate::waves::biesel::RegularPaddle {
        height: r.height,
        period: r.period,
        depth,
        rate,
        duration,
        ramp: r.ramp,
    })
    .map_err(|e| Error::file("flume description", format!("[paddle] regular: {}", e)))?;
    // The series is still built (as `sphysics paddle regular` does), but a
    // wave past the breaking limit is not what the flume will show.
    for w in &d.warnings {
        let _ = writeln!(
            std::io::stderr(),
            "sphysics flume build: warning: [paddle] regular: {}",
            w
        );
    }
    let time = (0..d.positions.len()).map(|i| i as f64 / rate).collect();
    Ok(PaddleSeries::new(Layout::Rate(rate), time, d.positions))
}

/// The flume description file with every default and what it means.
pub fn init_text() -> String {
    let d = Flume::default();
    let p = &d.paddle;
    let s = &d.structure;
    let r = Regular::default();
    let mut t = format!(
        r#"# The AAU wave flume (Appendix C of the seed thesis), for `sphysics flume build`.
# Every key is optional: a missing key takes the value written here.
# Lengths in metres, times in seconds. x runs along the flume from the left end
# of the domain (behind the paddle) toward the structure, z up from the bed.
# Values marked "inferred" are not given by the thesis and were chosen here.

dx = {dx:?}            # particle spacing (dx = dz); the thesis used 0.01
depth = {depth:?}         # still-water depth (inferred; the platform at 0.45 is above it)
tmax = {tmax:?}          # simulated time
out = {out:?}            # interval between output frames
dt = {dt:?}           # initial time step (the step is variable)
cfl = {cfl:?}            # CFL number
h_coefficient = {hc:?}  # h = h_coefficient * sqrt(dx^2 + dz^2)
sound_coefficient = {sc:?}  # coefficient of the speed of sound
probe_rate = {pr:?}   # samples per second of the gauges and transducers

[paddle]
# The paddle motion: a position series (displacements from x, in m), or
# regular waves designed with Biesel's transfer function.
# Give one of the two; with neither, the regular waves shown are made.
# series = "paddle.txt"   # one column at `rate`, or two columns: time, x
# regular = {{ height = {rh:?}, period = {rp:?}, ramp = {rr:?} }}   # inferred wave
rate = {rate:?}     # samples per second of a one-column series (and of the designed one)
x = {px:?}           # rest position of the paddle from the left end (inferred)
distance = {pd:?}   # paddle to wall ("approximately 17 m")
top = {pt:?}         # height of the paddle: no water spills behind it (inferred)

[structure]
toe_length = {tl:?}       # the toe of pebbles (stones about 20 mm)
toe_height = {th:?}       # inferred
toe_crest = {tc:?}        # flat top of the toe in front of the wall (inferred)
platform_level = {pl:?}   # underside of the platform above the bed
platform_length = {plen:?}  # how far the platform reaches out from the wall (inferred)
thickness = {thk:?}       # wall and platform (20 mm plywood)

[numerics]
# What the case runs with. The mode and density diffusion go to the case's
# NUMERICS file, which sphysics2d reads (--fast / --faithful choose the mode
# over it); the viscosity and the walls go to the generator (INDAT). The
# defaults come from a measured wave-height study (docs/flume.md); the
# seed's numerics: boundary = "repulsive", viscosity = "laminar_sps".
mode = "{mode}"         # "fast" or "faithful" (the original's numerics, byte for byte)
density_diffusion = {dd:?}  # delta of Molteni & Colagrossi (2009), 0 to 1; 0: off; fast mode only
                          # (left out: 0.1 with the dynamic boundary in fast mode, else 0)
density_diffusion_hydrostatic = {ddh}  # the hydrostatic-corrected form (Fourtakas et al. 2019)
viscosity = "{visc}"  # "laminar_sps" (the seed's), "laminar" or "artificial"
alpha = {alpha:?}        # alpha of the artificial viscosity (Monaghan 1992)
nu = {nu:?}          # nu of the laminar viscosities, m^2/s
wall_viscosity = {wv:?}  # friction of the repulsive-force walls (Monaghan & Kos 1999)
boundary = "{bc}"  # "repulsive" (Monaghan & Kos 1999, the seed's) or "dynamic" (Dalrymple & Knio 2001)
kernel = "{kernel}"   # "cubic" (Monaghan & Lattanzio 1985, the seed's), "wendland" (Wendland 1995), "quadratic", "gaussian"

# Wave gauges of Table C.3; position = distance from the wall toward the paddle.
"#,
        mode = if d.numerics.mode == numerics::Mode::Fast {
            "fast"
        } else {
            "faithful"
        },
        dd = d.numerics.density_diffusion,
        ddh = d.numerics.density_diffusion_hydrostatic,
        visc = match d.numerics.viscosity {
            Viscosity::Artificial => "artificial",
            Viscosity::Laminar => "laminar",
            Viscosity::LaminarSps => "laminar_sps",
        },
        alpha = d.numerics.alpha,
        nu = d.numerics.nu,
        wv = d.numerics.wall_viscosity,
        bc = match d.numerics.boundary {
            Boundary::Repulsive => "repulsive",
            Boundary::Dynamic => "dynamic",
        },
        kernel = match d.numerics.kernel {
            KernelKind::Gaussian => "gaussian",
            KernelKind::Quadratic => "quadratic",
            KernelKind::Cubic => "cubic",
            KernelKind::Wendland => "wendland",
        },
        dx = d.dx,
        depth = d.depth,
        tmax = d.tmax,
        out = d.out,
        dt = d.dt,
        cfl = d.cfl,
        hc = d.h_coefficient,
        sc = d.sound_coefficient,
        pr = d.probe_rate,
        rh = r.height,
        rp = r.period,
        rr = r.ramp,
        rate = p.rate,
        px = p.x,
        pd = p.distance,
        pt = p.top,
        tl = s.toe_length,
        th = s.toe_height,
        tc = s.toe_crest,
        pl = s.platform_level,
        plen = s.platform_length,
        thk = s.thickness,
    );
    for g in &d.gauge {
        t.push_str(&format!(
            "[[gauge]]\nname = \"{}\"\nposition = {:?}\n\n",
            g.name, g.position
        ));
    }
    t.push_str(
        "# Pressure transducers of Table C.2: row AA (diameter 19 mm) and row BB (8 mm).\n\
         # On the wall: level above the bed. Under the platform: distance from the wall\n\
         # (inferred; the thesis gives only their order, nearest the wall first).\n",
    );
    for x in &d.transducer {
        if x.on == "wall" {
            t.push_str(&format!(
                "[[transducer]]\nname = \"{}\"\non = \"wall\"\nlevel = {:?}\ndiameter = {:?}\n\n",
                x.name, x.level, x.diameter
            ));
        } else {
            t.push_str(&format!(
                "[[transducer]]\nname = \"{}\"\non = \"platform\"\ndistance = {:?}\ndiameter = {:?}\n\n",
                x.name, x.distance, x.diameter
            ));
        }
    }
    t
}

/// The geometry in case coordinates for a paddle that starts at `x_start`.
pub fn geometry(f: &Flume, x_start: f64) -> FlumeGeometry {
    let s = &f.structure;
    FlumeGeometry {
        dx: f.dx,
        dz: f.dx,
        x_paddle: x_start,
        x_wall: f.paddle.x + f.paddle.distance,
        depth: f.depth,
        toe_length: s.toe_length,
        toe_height: s.toe_height,
        toe_crest: s.toe_crest,
        platform_z: s.platform_level,
        platform_length: s.platform_length,
        thickness: s.thickness,
        paddle_top: f.paddle.top,
        rows_behind: rows_behind(f),
    }
}

/// The dynamic boundary's rows behind each fixed face (half a spacing
/// apart): enough that a water particle half a spacing off the face finds
/// boundary particles wherever its kernel reaches, 2h. The original's two
/// staggered rows (one behind the face) are half a spacing thick; against
/// the 2.6 dx of the default kernel they leave the wall's kernel sums
/// short, the water at the wall out of balance, and the still flume rings
/// (measured, short still flume at dx = 0.02: the wall transducers'
/// standard deviation 5-7 % of rho g (h - z) with one row behind, 4-5 %
/// with three, 2.0-2.3 % with five; docs/flume.md).
fn rows_behind(f: &Flume) -> u32 {
    let h = f.h_coefficient * (2.0 * f.dx * f.dx).sqrt();
    let half = 0.5 * f.dx;
    ((2.0 * h - half) / half).ceil().max(1.0) as u32
}

/// The case text the generator reads for the flume: the answers to its
/// prompts, with the box geometry (1), which the flume replaces.
fn case_text(f: &Flume, x_start: f64) -> String {
    format!(
        "0\n{kernel}\n3\n1\n30\n0\n{vk}\n{vv:?}\n0\n1\n{depth}\n{sc}\n{bc}\n1\n1\n\
         0\n1\n3\n{xp}\n{series}\n{depth}\n{zmin},{top}\n0.0\n1\n0.0\n1.0\n0\n0\n0\n\
         0\n0\n\
         {tmax},{out}\n0.0\n0.0,1.0,-1.0\n{dt},1\n{cfl}\n{hc}\n0\n1\n2\n",
        kernel = f.numerics.kernel.code(),
        vk = f.numerics.viscosity_answers().0,
        vv = f.numerics.viscosity_answers().1,
        bc = match f.numerics.boundary {
            // the wall viscosity follows the boundary kind's answer
            Boundary::Repulsive => format!("1\n{:?}", f.numerics.wall_viscosity),
            // no Hughes & Graham correction (1: none)
            Boundary::Dynamic => "2\n1".to_string(),
        },
        depth = f.depth,
        sc = f.sound_coefficient,
        // The dynamic boundary's paddle row at the bed: from z = 0 exactly
        // the generator leaves that row's staggered particle at x = 0, as
        // the original does; a start a hair below the bed keeps it.
        xp = x_start,
        zmin = match f.numerics.boundary {
            Boundary::Repulsive => "0.0",
            Boundary::Dynamic => "-1e-9",
        },
        series = SERIES_FILE,
        top = f.paddle.top,
        tmax = f.tmax,
        out = f.out,
        dt = f.dt,
        cfl = f.cfl,
        hc = f.h_coefficient,
    )
}

/// What [`build`] made.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Counts {
    /// All particles.
    pub np: i32,
    /// Boundary particles (fixed + paddle).
    pub nb: i32,
    /// Fixed boundary particles.
    pub nbf: i32,
    /// Paddle particles.
    pub paddle: i32,
    /// Water particles.
    pub water: i32,
    /// Samples of the paddle series.
    pub samples: usize,
}

/// The PROBES file's contents.
#[derive(Serialize)]
struct Probes {
    rate: f64,
    still_water: f64,
    gauge: Vec<ProbeGauge>,
    transducer: Vec<ProbeTransducer>,
}

#[derive(Serialize)]
struct ProbeGauge {
    name: String,
    x: f64,
}

#[derive(Serialize)]
struct ProbeTransducer {
    name: String,
    x: f64,
    z: f64,
    diameter: f64,
    normal: [f64; 2],
}

/// A coordinate rounded to a nanometre, so that 18.3 - 4.14 is written as
/// 13.36 and not as its binary neighbour.
fn tidy(v: f64) -> f64 {
    (v * 1e9).round() / 1e9
}

/// The probe list in case coordinates: gauges by their distance from the
/// wall; transducers on the wall face (normal toward the paddle) or on the
/// platform's underside (normal down).
pub fn probes_text(f: &Flume, geo: &FlumeGeometry) -> String {
    let p = Probes {
        rate: f.probe_rate,
        still_water: f.depth,
        gauge: f
            .gauge
            .iter()
            .map(|g| ProbeGauge {
                name: g.name.clone(),
                x: tidy(geo.x_wall - g.position),
            })
            .collect(),
        transducer: f
            .transducer
            .iter()
            .map(|t| {
                let (x, z, normal) = if t.on == "wall" {
                    (geo.x_wall, t.level, [-1.0, 0.0])
                } else {
                    (geo.x_wall - t.distance, geo.platform_z, [0.0, -1.0])
                };
                ProbeTransducer {
                    name: t.name.clone(),
                    x: tidy(x),
                    z: tidy(z),
                    diameter: t.diameter,
                    normal,
                }
            })
            .collect(),
    };
    toml::to_string(&p).unwrap_or_default()
}

/// The paddle displacement series of a description (`base` is the folder
/// of the description file, for a relative series path).
pub fn paddle_series(f: &Flume, base: &Path) -> Result<PaddleSeries> {
    if let Some(r) = f.regular() {
        return regular_series(r, f.depth, f.paddle.rate, f.tmax);
    }
    let name = f.paddle.series.clone().unwrap_or_default();
    let path = base.join(&name);
    let text = std::fs::read_to_string(&path).map_err(|e| Error::io(&path, e))?;
    series::parse_series(&path.display().to_string(), &text, Some(f.paddle.rate))
}

/// Build the case folder `dir` for the description in the file `toml_path`.
pub fn build_file(toml_path: &Path, dir: &Path) -> Result<Counts> {
    let text = std::fs::read_to_string(toml_path).map_err(|e| Error::io(toml_path, e))?;
    let name = toml_path.display().to_string();
    let f = parse(&name, &text)?;
    f.check_size(&name, Some(&text))?;
    let base = toml_path.parent().unwrap_or(Path::new("."));
    build(&f, base, dir)
}

/// Bytes the builder holds per particle (the generator's arrays) and per
/// sample of a designed paddle series (time and position, and the text).
const BUILD_BYTES_PER_SAMPLE: f64 = 64.0;

impl Flume {
    /// About how many particles the description makes (the water body and
    /// the boundary chains) and how many samples its designed paddle series
    /// has (0 for a series file, which is as long as the file).
    pub fn estimate(&self) -> (f64, f64) {
        let s = &self.structure;
        let length = self.paddle.x + self.paddle.distance + s.thickness;
        let water = self.depth * self.paddle.distance / (self.dx * self.dx);
        let boundary =
            (2.0 * length + 2.0 * self.paddle.top + 2.0 * s.platform_length + s.toe_length)
                / self.dx;
        let samples = if self.regular().is_some() {
            self.tmax * self.paddle.rate
        } else {
            0.0
        };
        (water + boundary, samples)
    }

    /// Refuse a description whose build would need more memory than the
    /// process may use (the memory available, `ulimit -v`, the cgroup's
    /// limit, `SPHYSICS_MAX_MEMORY`: see [`crate::solver::limits`]), naming
    /// the value responsible, before anything is written.
    pub fn check_size(&self, name: &str, text: Option<&str>) -> Result<()> {
        let Some((lim, whose)) = crate::solver::limits::limit()? else {
            return Ok(());
        };
        let (np, samples) = self.estimate();
        let particles = np * crate::gen::input::GEN_BYTES_PER_PARTICLE as f64;
        let series = samples * BUILD_BYTES_PER_SAMPLE;
        let human = |b: f64| crate::solver::limits::human(b.min(u64::MAX as f64) as u64);
        let refuse = |table: &str, key: &str, msg: String| match text
            .and_then(|t| key_line(t, table, None, key))
        {
            Some(l) => Err(Error::at(name, l, msg)),
            None => Err(Error::file(name, msg)),
        };
        if particles.is_nan() || particles > lim as f64 {
            return refuse(
                "",
                "dx",
                format!(
                    "dx = {} makes about {:.1e} particles, which need about {} to build, more \
                     than {} ({})",
                    self.dx,
                    np,
                    human(particles),
                    whose,
                    crate::solver::limits::human(lim)
                ),
            );
        }
        if series.is_nan() || particles + series > lim as f64 {
            return refuse(
                "",
                "tmax",
                format!(
                    "tmax = {} at paddle.rate = {} makes a paddle series of about {:.1e} \
                     samples, which need about {}, more than {} ({})",
                    self.tmax,
                    self.paddle.rate,
                    samples,
                    human(series),
                    whose,
                    crate::solver::limits::human(lim)
                ),
            );
        }
        Ok(())
    }
}

/// Build the case folder `dir` for the flume `f` (`base`: where a relative
/// series path starts). The generator's screen output goes to `gen.log`.
/// Nothing is left of a build that fails: a folder it made is removed, and
/// in a folder that was there the files it wrote before the generator's
/// commit are.
pub fn build(f: &Flume, base: &Path, dir: &Path) -> Result<Counts> {
    f.check_size("flume description", None)?;
    let existed = dir.exists();
    let r = build_in(f, base, dir);
    if r.is_err() {
        if existed {
            for name in [SERIES_FILE, "gen.log"] {
                let _ = std::fs::remove_file(dir.join(name));
            }
        } else {
            let _ = std::fs::remove_dir_all(dir);
        }
    }
    r
}

fn build_in(f: &Flume, base: &Path, dir: &Path) -> Result<Counts> {
    let s = paddle_series(f, base)?;
    let x_start = f.paddle.x + s.x[0];
    if x_start - f.dx < 0.0 {
        return Err(Error::file(
            SERIES_FILE,
            format!(
                "the paddle starts at x = {} m, behind the left end of the domain: \
                 make paddle.x larger",
                x_start
            ),
        ));
    }
    std::fs::create_dir_all(dir).map_err(|e| Error::io(dir, e))?;
    // the dynamic boundary's paddle stands half a spacing back (see
    // case_text), and the series gives its positions
    let x_series = match f.numerics.boundary {
        Boundary::Repulsive => f.paddle.x,
        Boundary::Dynamic => f.paddle.x - 0.5 * f.dx,
    };
    crate::gen::write_atomic(&dir.join(SERIES_FILE), s.to_text(x_series).as_bytes())?;
    let geo = geometry(f, x_start);
    let log = std::fs::File::create(dir.join("gen.log")).map_err(|e| Error::io(dir, e))?;
    let mut g = Gen::new(
        "flume case",
        &case_text(f, x_start),
        Box::new(std::io::BufWriter::new(log)),
        dir,
    );
    g.flume = Some(geo.clone());
    g.main_program()?;
    g.commit()?;
    crate::gen::write_atomic(&dir.join(PROBES_FILE), probes_text(f, &geo).as_bytes())?;
    crate::gen::write_atomic(
        &dir.join(numerics::FILE),
        f.numerics.solver().to_text().as_bytes(),
    )?;
    let c = &g.c;
    Ok(Counts {
        np: c.domain.np,
        nb: c.domain.nb,
        nbf: c.moving.nbf,
        paddle: c.domain.nb - c.moving.nbf,
        water: c.domain.np - c.domain.nb,
        samples: s.len(),
    })
}
