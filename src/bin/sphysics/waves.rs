//! `sphysics paddle`, `sphysics reflect`, `sphysics flume` (init, build,
//! profile).

use clap::{Args, Subcommand};
use std::path::PathBuf;
use std::process::ExitCode;

#[derive(Subcommand)]
pub enum PaddleCmd {
    /// Regular waves by first-order piston wavemaker theory (Biesel)
    ///
    /// Writes one paddle position (m) per line, sampled at --rate Hz from
    /// t = 0 to --duration, and prints the stroke and wavelength used.
    Regular {
        /// Wave height H (m)
        #[arg(long, allow_negative_numbers = true)]
        height: f64,
        /// Wave period T (s)
        #[arg(long, allow_negative_numbers = true)]
        period: f64,
        /// Still-water depth at the paddle h (m)
        #[arg(long, allow_negative_numbers = true)]
        depth: f64,
        /// Samples per second
        #[arg(long, default_value_t = 1000.0, allow_negative_numbers = true)]
        rate: f64,
        /// Length of the series (s)
        #[arg(long, default_value_t = 30.0, allow_negative_numbers = true)]
        duration: f64,
        /// Half-cosine start-up ramp (s); default two periods
        #[arg(long, allow_negative_numbers = true)]
        ramp: Option<f64>,
        /// Output file (default: standard output)
        #[arg(short, long)]
        o: Option<PathBuf>,
    },
}

#[derive(Args)]
pub struct ReflectArgs {
    /// Probe CSV (header `time,NAME,...`, SI units), e.g. a run's gauges.csv
    pub file: PathBuf,
    /// Names of three or more gauge columns
    #[arg(long, value_delimiter = ',', required = true)]
    pub gauges: Vec<String>,
    /// Their positions (m), in the same order: distance from the structure
    /// end (incident waves travel toward decreasing x) unless
    /// --toward-increasing-x
    #[arg(
        long,
        value_delimiter = ',',
        required = true,
        allow_negative_numbers = true
    )]
    pub x: Vec<f64>,
    /// Still-water depth (m)
    #[arg(long, allow_negative_numbers = true)]
    pub depth: f64,
    /// Wave period (s) of the dominant frequency; default: the spectral peak
    #[arg(long, allow_negative_numbers = true)]
    pub period: Option<f64>,
    /// Also print the separation at every significant FFT bin
    #[arg(long)]
    pub table: bool,
    /// Incident waves travel toward increasing x
    #[arg(long)]
    pub toward_increasing_x: bool,
    /// Analyse only rows from this time (s) on, e.g. after the paddle's
    /// ramp and before reflections from the paddle come back
    #[arg(long, allow_negative_numbers = true)]
    pub start: Option<f64>,
    /// Analyse only rows up to this time (s)
    #[arg(long, allow_negative_numbers = true)]
    pub end: Option<f64>,
}

#[derive(Subcommand)]
pub enum FlumeCmd {
    /// Write a flume description file with the seed's defaults
    Init {
        /// File to write (default FLUME.toml); an existing file is kept
        file: Option<PathBuf>,
    },
    /// Build a case folder for sphysics2d from a flume description
    Build {
        /// The flume description (TOML)
        file: PathBuf,
        /// Case folder to write (created if missing)
        dir: PathBuf,
    },
    /// Incident wave height along the flume after a run, against the design
    ///
    /// Takes the gauges of the description in stations of three neighbours
    /// (less than a quarter wavelength apart), separates each station's
    /// incident wave from the reflected one over a window of --waves
    /// periods in which the designed wave has its full height there and the
    /// paddle has not re-reflected the structure's wave (linear theory),
    /// and prints one CSV row per station.
    Profile {
        /// The flume description the case was built from (TOML)
        file: PathBuf,
        /// The case folder, holding the run's gauges.csv
        dir: PathBuf,
        /// Periods analysed per station
        #[arg(long, default_value_t = 3.0, allow_negative_numbers = true)]
        waves: f64,
        /// Wave period (s); default: the description's regular wave
        #[arg(long, allow_negative_numbers = true)]
        period: Option<f64>,
        /// Designed wave height (m); default: the description's regular wave
        #[arg(long, allow_negative_numbers = true)]
        height: Option<f64>,
        /// The paddle's start-up ramp (s); default: the description's
        #[arg(long, allow_negative_numbers = true)]
        ramp: Option<f64>,
        /// Also draw the profile into this PNG file
        #[arg(short, long)]
        o: Option<PathBuf>,
    },
}

pub fn paddle(a: PaddleCmd) -> ExitCode {
    match paddle_run(a) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("sphysics paddle: {}", e);
            ExitCode::from(1)
        }
    }
}

fn paddle_run(a: PaddleCmd) -> Result<(), String> {
    let PaddleCmd::Regular {
        height,
        period,
        depth,
        rate,
        duration,
        ramp,
        o,
    } = a;
    let p = sphysics::waves::RegularPaddle {
        height,
        period,
        depth,
        rate,
        duration,
        ramp: ramp.unwrap_or(2.0 * period),
    };
    let s = sphysics::waves::paddle_regular(&p)?;
    for w in &s.warnings {
        eprintln!("sphysics paddle: warning: {}", w);
    }
    let mut text = String::with_capacity(s.positions.len() * 14);
    for x in &s.positions {
        text.push_str(&format!("{:.9}\n", x));
    }
    let summary = format!(
        "stroke S = {:.6} m (H/S = {:.6}, kh = {:.6}), wavelength L = {:.6} m, {} samples at {} Hz",
        s.stroke,
        s.h_over_s,
        s.k * depth,
        s.wavelength,
        s.positions.len(),
        rate
    );
    match o {
        Some(path) => {
            std::fs::write(&path, text).map_err(|e| format!("{}: {}", path.display(), e))?;
            println!("{}", summary);
        }
        None => {
            // The series goes to stdout, so the summary goes to stderr.
            crate::stdio::out_bytes(text.as_bytes());
            eprintln!("{}", summary);
        }
    }
    Ok(())
}

pub fn reflect(a: ReflectArgs) -> ExitCode {
    match reflect_run(a) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("sphysics reflect: {}", e);
            ExitCode::from(1)
        }
    }
}

/// reflect's arguments: one position per gauge, positions the analysis can
/// use, no gauge named twice.
fn check_reflect_gauges(a: &ReflectArgs) -> Result<(), String> {
    use sphysics::waves::reflect;
    if a.gauges.len() != a.x.len() {
        return Err(format!(
            "{} gauges but {} positions in --x",
            a.gauges.len(),
            a.x.len()
        ));
    }
    reflect::check_positions(&a.x).map_err(|e| format!("--x: {}", e))?;
    for (i, g) in a.gauges.iter().enumerate() {
        if let Some(j) = a.gauges[..i].iter().position(|h| h == g) {
            return Err(format!(
                "--gauges: {:?} is given twice (gauges {} and {})",
                g,
                j + 1,
                i + 1
            ));
        }
    }
    Ok(())
}

/// reflect's result: the incident and reflected heights and Kr at the
/// dominant frequency, and with `--table` every frequency bin.
fn print_reflection(r: &sphysics::waves::reflect::Analysis, table: bool) {
    use sphysics::waves::reflect;
    println!("Hi = {:.6} m", r.peak.hi());
    println!("Hr = {:.6} m", r.peak.hr());
    println!("Kr = {:.6}", r.peak.kr());
    if table {
        println!("f_Hz,L_m,Hi_m,Hr_m,Kr,conditioning");
        for b in &r.bins {
            println!(
                "{:.6},{:.6},{:.6},{:.6},{:.6},{:.4}",
                b.f,
                b.wavelength(),
                b.hi(),
                b.hr(),
                b.kr(),
                b.cond
            );
            if b.cond < reflect::NEAR_SINGULAR {
                eprintln!(
                    "sphysics reflect: warning: near-singular gauge spacing at {:.6} Hz (conditioning {:.3})",
                    b.f, b.cond
                );
            }
        }
    }
}

fn reflect_run(a: ReflectArgs) -> Result<(), String> {
    use sphysics::waves::reflect;
    let file = a.file.display().to_string();
    check_reflect_gauges(&a)?;
    let rec = reflect::read_csv(&a.file).map_err(|e| e.to_string())?;
    // rows inside --start .. --end (row i of the table is line i + 2)
    let lo = a.start.unwrap_or(f64::NEG_INFINITY);
    let hi = a.end.unwrap_or(f64::INFINITY);
    let rows: Vec<usize> = (0..rec.time.len())
        .filter(|&i| rec.time[i] >= lo && rec.time[i] <= hi)
        .collect();
    let mut series = Vec::new();
    for g in &a.gauges {
        let j = rec.names.iter().position(|n| n == g).ok_or_else(|| {
            format!(
                "{}: no column {:?} (columns: {})",
                file,
                g,
                rec.names.join(",")
            )
        })?;
        series.push(rows.iter().map(|&i| rec.series[j][i]).collect::<Vec<f64>>());
    }
    let time: Vec<f64> = rows.iter().map(|&i| rec.time[i]).collect();
    let line_of = |k: usize| rows.get(k).map_or(rec.time.len() + 1, |&i| i + 2);
    let rate =
        reflect::uniform_rate(&time).map_err(|(k, m)| format!("{}:{}: {}", file, line_of(k), m))?;
    for (g, s) in a.gauges.iter().zip(&series) {
        if let Some(k) = s.iter().position(|v| !v.is_finite()) {
            return Err(format!(
                "{}:{}: gauge {} reads {} (a dry gauge?); choose --start/--end around it",
                file,
                line_of(k),
                g,
                s[k]
            ));
        }
    }
    let setup = reflect::Setup {
        x: a.x.clone(),
        depth: a.depth,
        period: a.period,
        toward_increasing_x: a.toward_increasing_x,
    };
    let r = reflect::analyse(&series, rate, &setup).map_err(|e| format!("{}: {}", file, e))?;
    for w in &r.warnings {
        eprintln!("sphysics reflect: warning: {}", w);
    }
    eprintln!(
        "sphysics reflect: dominant frequency {:.6} Hz (T = {:.6} s, L = {:.6} m), conditioning {:.3}",
        r.peak.f,
        1.0 / r.peak.f,
        r.peak.wavelength(),
        r.peak.cond
    );
    print_reflection(&r, a.table);
    Ok(())
}

pub fn flume(a: FlumeCmd) -> ExitCode {
    match a {
        FlumeCmd::Init { file } => {
            let file = file.unwrap_or_else(|| PathBuf::from("FLUME.toml"));
            if file.exists() {
                eprintln!(
                    "sphysics flume init: {} exists; not overwritten",
                    file.display()
                );
                return ExitCode::from(1);
            }
            match std::fs::write(&file, sphysics::flume::init_text()) {
                Ok(()) => {
                    println!("wrote {}", file.display());
                    ExitCode::SUCCESS
                }
                Err(e) => {
                    eprintln!("sphysics flume init: {}: {}", file.display(), e);
                    ExitCode::from(1)
                }
            }
        }
        FlumeCmd::Build { file, dir } => match sphysics::flume::build_file(&file, &dir) {
            Ok(c) => {
                println!("built {}", dir.display());
                println!("  particles      {}", c.np);
                println!("  water          {}", c.water);
                println!("  boundary       {}", c.nb);
                println!("    fixed        {}", c.nbf);
                println!("    paddle       {}", c.paddle);
                println!("  paddle samples {}", c.samples);
                ExitCode::SUCCESS
            }
            Err(e) => {
                eprintln!("sphysics flume build: {}", e);
                ExitCode::from(1)
            }
        },
        FlumeCmd::Profile {
            file,
            dir,
            waves,
            period,
            height,
            ramp,
            o,
        } => {
            let want = Wanted {
                waves,
                period,
                height,
                ramp,
            };
            match profile_run(&file, &dir, want, o.as_deref()) {
                Ok(()) => ExitCode::SUCCESS,
                Err(e) => {
                    eprintln!("sphysics flume profile: {}", e);
                    ExitCode::from(1)
                }
            }
        }
    }
}

/// `sphysics flume profile`'s options over the description's wave.
struct Wanted {
    waves: f64,
    period: Option<f64>,
    height: Option<f64>,
    ramp: Option<f64>,
}

/// A positive finite option value, or an error naming it.
fn positive(name: &str, v: f64) -> Result<f64, String> {
    if v > 0.0 && v.is_finite() {
        Ok(v)
    } else {
        Err(format!("--{} {}: must be a positive number", name, v))
    }
}

fn profile_run(
    file: &std::path::Path,
    dir: &std::path::Path,
    w: Wanted,
    png: Option<&std::path::Path>,
) -> Result<(), String> {
    use sphysics::waves::profile::{profile, stations, At};
    let (f, d) = design_of(file, &w)?;
    let (height, period) = (d.height, d.period);
    let waves = positive("waves", w.waves)?;
    let name = file.display().to_string();
    let gauges: Vec<At> = f
        .gauge
        .iter()
        .map(|g| At {
            name: g.name.clone(),
            position: g.position,
        })
        .collect();
    let (_, small) = stations(&gauges, d.wavelength());
    for c in &small {
        let names: Vec<&str> = c.iter().map(|&i| gauges[i].name.as_str()).collect();
        eprintln!(
            "sphysics flume profile: {} not analysed: fewer than three gauges within a \
             quarter wavelength ({:.2} m) of each other",
            names.join(", "),
            d.wavelength() / 4.0
        );
    }
    let csv = dir.join("gauges.csv");
    let rec = sphysics::waves::reflect::read_csv(&csv).map_err(|e| e.to_string())?;
    let rows = profile(&rec, &gauges, &d, waves);
    if rows.is_empty() {
        return Err(format!(
            "{}: no three gauges within a quarter wavelength of each other: nothing to separate",
            name
        ));
    }
    eprintln!(
        "sphysics flume profile: T = {} s, depth {} m: L = {:.4} m, cg = {:.4} m/s; {}",
        period,
        d.depth,
        d.wavelength(),
        d.cg(),
        height.map_or("no designed height".to_string(), |h| format!(
            "designed H = {} m",
            h
        ))
    );
    let points = print_rows(&rows, height);
    if points.is_empty() {
        return Err("no station could be analysed (the reasons above)".into());
    }
    if let Some(p) = png {
        crate::plot::profile_png(p, &points, height, f.paddle.distance)?;
        eprintln!("sphysics flume profile: wrote {}", p.display());
    }
    Ok(())
}

/// The description `file` and the designed wave the profile is measured
/// against: the description's regular wave, or the options over it.
fn design_of(
    file: &std::path::Path,
    w: &Wanted,
) -> Result<(sphysics::flume::Flume, sphysics::waves::profile::Design), String> {
    let name = file.display().to_string();
    let text = std::fs::read_to_string(file).map_err(|e| format!("{}: {}", name, e))?;
    let f = sphysics::flume::parse(&name, &text).map_err(|e| e.to_string())?;
    let reg = f.regular();
    let period = match (w.period, reg) {
        (Some(t), _) => positive("period", t)?,
        (None, Some(r)) => r.period,
        (None, None) => {
            return Err(format!(
                "{}: the paddle follows a series, not a regular wave: give --period (and \
                 --ramp, --height)",
                name
            ))
        }
    };
    let height = match w.height {
        Some(h) => Some(positive("height", h)?),
        None => reg.map(|r| r.height),
    };
    let ramp = match w.ramp {
        Some(r) if r >= 0.0 && r.is_finite() => r,
        Some(r) => return Err(format!("--ramp {}: must be 0 or more", r)),
        None => reg.map_or(0.0, |r| r.ramp),
    };
    let d = sphysics::waves::profile::Design {
        height,
        period,
        // the paddle waits for the damped start (the builder delays its
        // series by it)
        start: f.numerics.settle_time,
        ramp,
        depth: f.depth,
        paddle_to_wall: f.paddle.distance,
    };
    Ok((f, d))
}

/// The stations as CSV rows on stdout (a row of NaN and the reason on
/// stderr for those not analysed); the (distance, Hi) of those analysed.
fn print_rows(rows: &[sphysics::waves::profile::Station], height: Option<f64>) -> Vec<(f64, f64)> {
    let mut points = Vec::new();
    println!("gauges,from_paddle_m,start_s,end_s,Hi_m,Hr_m,Kr,Hi_over_H");
    for s in rows {
        let (t0, t1) = s.window.map_or((f64::NAN, f64::NAN), |w| w);
        match &s.result {
            Ok(r) => {
                let ratio = height.map_or(f64::NAN, |h| r.hi() / h);
                println!(
                    "{},{:.4},{:.3},{:.3},{:.6},{:.6},{:.4},{:.4}",
                    s.names.join("+"),
                    s.from_paddle,
                    t0,
                    t1,
                    r.hi(),
                    r.hr(),
                    r.kr(),
                    ratio
                );
                points.push((s.from_paddle, r.hi()));
            }
            Err(e) => {
                println!(
                    "{},{:.4},{:.3},{:.3},NaN,NaN,NaN,NaN",
                    s.names.join("+"),
                    s.from_paddle,
                    t0,
                    t1
                );
                eprintln!(
                    "sphysics flume profile: {}: not analysed: {}",
                    s.names.join(", "),
                    e
                );
            }
        }
    }
    points
}
