//! `sphysics2d`: the SPHYSICS_2D drop-in. Run in a case folder (INDAT,
//! IPART and the companion files written by sphysicsgen2d); writes PART_nnnn,
//! EPART, DT, ENERGY, RESTART, sph.out, ... there.
//!
//! The position precision (kind_XZ) comes from the case's PRECISION file;
//! `--precision 4|8` overrides it.
//!
//! `--monaghan-ang-mom-correction` links (in the original's terms) the
//! angular-momentum-correction forms of the repulsive-force wall routine,
//! which the original's generator never selects (its makefile lines are
//! commented out); the case must use the repulsive-force boundary (iBC = 1).
//!
//! The arguments are those of `sphysics run` (without its progress line);
//! usage errors exit 2, run errors 1.

use clap::Parser;
use std::process::ExitCode;

#[macro_use]
#[path = "sphysics/stdio.rs"]
mod stdio;

#[path = "sphysics/solve.rs"]
mod solve;

/// Runs SPHYSICS_2D in the case folder (default: the current folder)
#[derive(Parser)]
#[command(name = "sphysics2d", version)]
struct Cli {
    #[command(flatten)]
    run: solve::RunArgs,
}

fn main() -> ExitCode {
    let cli: Cli = solve::parse_or_exit("sphysics2d");
    solve::run(cli.run, "sphysics2d", false)
}
