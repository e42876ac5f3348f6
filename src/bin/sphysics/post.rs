//! `sphysics vtu`, `sphysics plot`.

use crate::{plot, solve, vtu};
use clap::Args;
use std::path::PathBuf;
use std::process::ExitCode;

#[derive(Args)]
pub struct VtuArgs {
    /// The run folder
    pub dir: PathBuf,
    /// Folder for the .vtu files and frames.pvd (default: DIR/vtu)
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Only the fluid particles
    #[arg(long, conflicts_with = "boundary_only")]
    pub fluid_only: bool,
    /// Only the boundary particles
    #[arg(long)]
    pub boundary_only: bool,
}

#[derive(Args)]
pub struct PlotArgs {
    /// The run folder
    pub dir: PathBuf,
    /// The frame of the particle snapshot (0 = IPART; default: the last)
    #[arg(long, value_name = "N")]
    pub frame: Option<usize>,
    /// What colours the particles
    #[arg(long, value_enum, default_value = "pressure")]
    pub color: plot::ColorBy,
    /// Folder for the PNG files (default: DIR/plots)
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Vertical exaggeration of the particle snapshot: z drawn N times the
    /// scale of x (a 23 m flume at 1:1 shows no waves; try 10)
    #[arg(long, value_name = "N", default_value_t = 1.0, value_parser = exaggeration)]
    pub exaggerate: f64,
}

/// `--exaggerate`: a finite number from 1/1000 to 1000.
fn exaggeration(s: &str) -> Result<f64, String> {
    let v: f64 = s
        .trim()
        .parse()
        .map_err(|_| format!("'{s}' is not a number"))?;
    if v.is_finite() && (1e-3..=1e3).contains(&v) {
        Ok(v)
    } else {
        Err(format!("{v} must be from 0.001 to 1000"))
    }
}

pub fn vtu(a: VtuArgs) -> ExitCode {
    if let Err(e) = solve::check_case_dir(&a.dir) {
        eprintln!("sphysics vtu: error: {e}");
        return ExitCode::FAILURE;
    }
    let sel = if a.fluid_only {
        vtu::Select::Fluid
    } else if a.boundary_only {
        vtu::Select::Boundary
    } else {
        vtu::Select::All
    };
    let out = a.out.unwrap_or_else(|| a.dir.join("vtu"));
    match vtu::write_all(&a.dir, &out, sel) {
        Ok((pvd, n)) => {
            println!(
                "{n} frames written to {}; open {} in ParaView",
                out.display(),
                pvd.display()
            );
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("sphysics vtu: error: {e}");
            ExitCode::FAILURE
        }
    }
}

pub fn plot(a: PlotArgs) -> ExitCode {
    if let Err(e) = solve::check_case_dir(&a.dir) {
        eprintln!("sphysics plot: error: {e}");
        return ExitCode::FAILURE;
    }
    let out = a.out.clone().unwrap_or_else(|| a.dir.join("plots"));
    match plot_all(&a, &out) {
        Ok(files) => {
            for f in files {
                println!("{}", f.display());
            }
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("sphysics plot: error: {e}");
            ExitCode::FAILURE
        }
    }
}

fn plot_all(a: &PlotArgs, out: &std::path::Path) -> Result<Vec<PathBuf>, String> {
    let indat = crate::frames::read_indat(&a.dir)?;
    std::fs::create_dir_all(out).map_err(|e| format!("{}: {}", out.display(), e))?;
    let mut files = Vec::new();
    if a.dir.join("ENERGY").is_file() {
        files.push(plot::energy_png(&a.dir, out)?);
    }
    let f = plot::pick_frame(&a.dir, &indat, a.frame)?;
    let ps = crate::frames::read_particles(&f.path, indat.np)?;
    let stem = vtu::vtu_stem(&f);
    files.push(plot::particles_png(
        &ps,
        &indat,
        &stem,
        f.time,
        a.color,
        a.exaggerate,
        out,
    )?);
    for (csv, unit) in [
        ("gauges.csv", "surface elevation (m)"),
        ("pressure.csv", "pressure (Pa)"),
    ] {
        if let Some(p) = plot::csv_png(&a.dir, out, csv, unit)? {
            files.push(p);
        }
    }
    Ok(files)
}
