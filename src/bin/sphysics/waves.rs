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
    Init { file: Option<PathBuf> },
}

pub fn paddle(_a: PaddleCmd) -> ExitCode {
    eprintln!("sphysics paddle: not built yet");
    ExitCode::from(2)
}

pub fn reflect(_a: ReflectArgs) -> ExitCode {
    eprintln!("sphysics reflect: not built yet");
    ExitCode::from(2)
}

pub fn flume(_a: FlumeCmd) -> ExitCode {
    eprintln!("sphysics flume: not built yet");
    ExitCode::from(2)
}
