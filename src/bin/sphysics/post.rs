//! `sphysics vtu`, `sphysics plot`.

use clap::Args;
use std::path::PathBuf;
use std::process::ExitCode;

#[derive(Args)]
pub struct VtuArgs {
    /// The run folder
    pub dir: PathBuf,
}

#[derive(Args)]
pub struct PlotArgs {
    /// The run folder
    pub dir: PathBuf,
}

pub fn vtu(_a: VtuArgs) -> ExitCode {
    eprintln!("sphysics vtu: not built yet");
    ExitCode::from(2)
}

pub fn plot(_a: PlotArgs) -> ExitCode {
    eprintln!("sphysics plot: not built yet");
    ExitCode::from(2)
}
