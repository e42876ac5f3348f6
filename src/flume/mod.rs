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

mod build;
mod check;
mod init;

pub use build::{build, build_file, geometry, paddle_series, probes_text, Counts};
use check::key_line;
pub use init::init_text;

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
    /// The dynamic boundary's pressure: the continuity equation, or
    /// extrapolated from the fluid (Adami et al. 2012; fast mode's dynamic
    /// boundary only).
    pub wall_pressure: numerics::WallPressure,
    /// The Shepard filter with the hydrostatic profile taken out of its
    /// sums (fast mode only).
    pub density_filter_hydrostatic: bool,
    /// The factor of the viscosity between the water and the dynamic
    /// boundary's particles (DualSPHysics' ViscoBoundFactor; fast mode's
    /// dynamic boundary only): 1 the original's, 0 walls and bed without
    /// friction.
    pub boundary_viscosity_factor: f64,
    /// Seconds of a damped start before the paddle moves (fast mode only:
    /// [`crate::solver::settle`]); 0: none.
    pub settle_time: f64,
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
            wall_pressure: numerics::WallPressure::Continuity,
            density_filter_hydrostatic: false,
            // with the dynamic boundary in fast mode (settled as the
            // diffusion is): the water slides along the bed and the walls
            // without the artificial viscosity's friction, which took
            // most of the waves' height along the flume (docs/flume.md,
            // "Where the height goes")
            boundary_viscosity_factor: 0.0,
            // with the dynamic boundary in fast mode (settled as the
            // diffusion is): the still flume's water column rings in its
            // acoustic mode for a second without it, past the 3 %
            // (docs/flume.md, "A damped start")
            settle_time: 0.3,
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
    /// table parsed from `text`: density diffusion and the walls without
    /// the viscosity's friction run with the dynamic boundary in fast mode
    /// only unless the table names them, so the faithful mode and the
    /// seed's repulsive-force numerics stay as they were (no diffusion,
    /// the original's viscosity at the walls) without a word.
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
        // the walls without friction: the same runs as the diffusion
        if !diffusion && !written("boundary_viscosity_factor") {
            self.boundary_viscosity_factor = 1.0;
        }
        // the damped start: the same runs again
        if !diffusion && !written("settle_time") {
            self.settle_time = 0.0;
        }
    }

    /// What the case's `NUMERICS` holds.
    pub fn solver(&self) -> Numerics {
        Numerics {
            mode: self.mode,
            density_diffusion: self.density_diffusion,
            density_diffusion_hydrostatic: self.density_diffusion_hydrostatic,
            wall_pressure: self.wall_pressure,
            density_filter_hydrostatic: self.density_filter_hydrostatic,
            boundary_viscosity_factor: self.boundary_viscosity_factor,
            settle_time: self.settle_time,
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
/// from the top of the wall toward the paddle; or, with `kind = "wall"`, the
/// wall alone.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Structure {
    /// Which structure: [`STRUCTURE_AAU`] (the thesis's toe, wall and
    /// platform, the default) or [`STRUCTURE_WALL`] (a plain vertical wall
    /// from the bed up to `platform_level`: no toe, no platform; the four
    /// toe and platform lengths are 0, and a non-zero one is refused).
    pub kind: String,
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

/// `[structure] kind` of the thesis's structure: toe, wall and platform.
pub const STRUCTURE_AAU: &str = "aau";
/// `[structure] kind` of a plain vertical wall: no toe, no platform.
pub const STRUCTURE_WALL: &str = "wall";

impl Structure {
    /// The four lengths a plain wall has none of, by key.
    pub fn wall_zero_values(&self) -> [(&'static str, f64); 4] {
        [
            ("toe_length", self.toe_length),
            ("toe_height", self.toe_height),
            ("toe_crest", self.toe_crest),
            ("platform_length", self.platform_length),
        ]
    }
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
            kind: STRUCTURE_AAU.to_string(),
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
    f.settle_structure(text);
    f.check_text(name, Some(text))?;
    Ok(f)
}

impl Flume {
    /// The preset of `[structure] kind = "wall"` for a description parsed
    /// from `text`: the toe and platform lengths it does not write become 0
    /// (one it writes keeps its value, and [`Flume::check`] refuses it
    /// unless it is 0), and where it writes no `[[transducer]]` the default
    /// list keeps only its wall transducers (the platform ones have no
    /// platform to sit on).
    fn settle_structure(&mut self, text: &str) {
        if self.structure.kind != STRUCTURE_WALL {
            return;
        }
        let table = text.parse::<toml::Table>().ok();
        let written = |key: &str| {
            table
                .as_ref()
                .and_then(|t| t.get("structure").and_then(|s| s.get(key)))
                .is_some()
        };
        let s = &mut self.structure;
        for (key, v) in [
            ("toe_length", &mut s.toe_length),
            ("toe_height", &mut s.toe_height),
            ("toe_crest", &mut s.toe_crest),
            ("platform_length", &mut s.platform_length),
        ] {
            if !written(key) {
                *v = 0.0;
            }
        }
        if !table.as_ref().is_some_and(|t| t.contains_key("transducer")) {
            self.transducer.retain(|t| t.on == "wall");
        }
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

impl Flume {}
