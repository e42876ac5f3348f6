//! `sphysics paddle`, `sphysics reflect`, `sphysics flume`.

use clap::{Args, Subcommand};
use std::path::PathBuf;
use std::process::ExitCode;

#[derive(Subcommand)]
pub enum PaddleCmd {
    /// Regular waves by first-order piston wavemaker theory
    Regular {
        /// Output file
        #[arg(short, long)]
        o: Option<PathBuf>,
    },
}

#[derive(Args)]
pub struct ReflectArgs {
    /// gauges.csv
    pub file: PathBuf,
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
}

pub fn paddle(_a: PaddleCmd) -> ExitCode {
    eprintln!("sphysics paddle: not built yet");
    ExitCode::from(2)
}

pub fn reflect(_a: ReflectArgs) -> ExitCode {
    eprintln!("sphysics reflect: not built yet");
    ExitCode::from(2)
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
    }
}
