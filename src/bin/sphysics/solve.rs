//! `sphysics gen`, `sphysics run`, `sphysics diff`.

use clap::Args;
use std::path::PathBuf;
use std::process::ExitCode;

#[derive(Args)]
pub struct GenArgs {
    /// The case file (default: standard input)
    pub case: Option<PathBuf>,
}

#[derive(Args)]
pub struct RunArgs {
    /// The case folder (default: the current folder)
    pub dir: Option<PathBuf>,
    /// Position precision, 4 or 8 (default: the PRECISION file)
    #[arg(long)]
    pub precision: Option<i32>,
    /// Worker threads (default: all cores, or SPHYSICS_THREADS); the output
    /// bytes do not depend on it
    #[arg(long, env = "SPHYSICS_THREADS")]
    pub threads: Option<usize>,
}

#[derive(Args)]
pub struct DiffArgs {
    /// Reference folder or file
    pub a: PathBuf,
    /// Folder or file to check
    pub b: PathBuf,
}

pub fn gen(_a: GenArgs) -> ExitCode {
    eprintln!("sphysics gen: not built yet");
    ExitCode::from(2)
}

pub fn run(_a: RunArgs) -> ExitCode {
    eprintln!("sphysics run: not built yet");
    ExitCode::from(2)
}

pub fn diff(_a: DiffArgs) -> ExitCode {
    eprintln!("sphysics diff: not built yet");
    ExitCode::from(2)
}
