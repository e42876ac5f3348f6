//! `sphysicsgen2d < case.txt`: the SPHYSICSgen_2D drop-in. Reads the case
//! file on stdin (or from a path given as the only argument) and writes the
//! case files into the current folder (or `--dir DIR`). Usage errors exit 2,
//! bad case files 1.

use clap::Parser;
use std::process::ExitCode;

#[macro_use]
#[path = "sphysics/stdio.rs"]
mod stdio;

#[path = "sphysics/solve.rs"]
mod solve;

/// Reads a case file (standard input, or the path given) and writes INDAT,
/// IPART, matlabin and the companion files into the current folder
#[derive(Parser)]
#[command(
    name = "sphysicsgen2d",
    version,
    override_usage = "sphysicsgen2d < case.txt   (or: sphysicsgen2d case.txt)"
)]
struct Cli {
    #[command(flatten)]
    gen: solve::GenArgs,
}

fn main() -> ExitCode {
    let cli: Cli = solve::parse_or_exit("sphysicsgen2d");
    solve::gen(cli.gen, "sphysicsgen2d")
}
