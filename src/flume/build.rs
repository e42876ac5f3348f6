//! `sphysics flume build`: the flume description turned into a case folder (the generator's case
//! file, the paddle series, the probes), its geometry in case coordinates and its size checked first.

use super::*;

/// Bytes the builder holds per particle (the generator's arrays) and per
/// sample of a designed paddle series (time and position, and the text).
const BUILD_BYTES_PER_SAMPLE: f64 = 64.0;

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
pub(super) fn rows_behind(f: &Flume) -> u32 {
    let h = f.h_coefficient * (2.0 * f.dx * f.dx).sqrt();
    let half = 0.5 * f.dx;
    ((2.0 * h - half) / half).ceil().max(1.0) as u32
}

/// The case text the generator reads for the flume: the answers to its
/// prompts, with the box geometry (1), which the flume replaces.
pub(super) fn case_text(f: &Flume, x_start: f64) -> String {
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
pub(super) struct Probes {
    rate: f64,
    still_water: f64,
    gauge: Vec<ProbeGauge>,
    transducer: Vec<ProbeTransducer>,
}

#[derive(Serialize)]
pub(super) struct ProbeGauge {
    name: String,
    x: f64,
}

#[derive(Serialize)]
pub(super) struct ProbeTransducer {
    name: String,
    x: f64,
    z: f64,
    diameter: f64,
    normal: [f64; 2],
}

/// A coordinate rounded to a nanometre, so that 18.3 - 4.14 is written as
/// 13.36 and not as its binary neighbour.
pub(super) fn tidy(v: f64) -> f64 {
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

pub(super) fn build_in(f: &Flume, base: &Path, dir: &Path) -> Result<Counts> {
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
    // the paddle waits for the damped start (NUMERICS' settle_time)
    let delayed = s.delayed(f.numerics.settle_time);
    crate::gen::write_atomic(&dir.join(SERIES_FILE), delayed.to_text(x_series).as_bytes())?;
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
