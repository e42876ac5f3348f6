//! `sphysics`: one command for the whole workflow. Subcommands: `gen` (the
//! generator), `run` (the solver), `diff`, `vtu`, `plot`, and the wave-flume
//! tools `paddle`, `reflect`, `flume`, and `xcheck` (the cross-check
//! against the original built from its source). The drop-in binaries `sphysicsgen2d`,
//! `sphysics2d` and `sphysics-diff` share the gen, run and diff arguments
//! (`solve.rs`). Usage errors exit 2.

use clap::{Parser, Subcommand};
use std::process::ExitCode;

// First, so that its print macros are the ones of every later module.
#[macro_use]
mod stdio;

mod frames;
mod plot;
mod post;
mod solve;
mod vtu;
mod waves;
mod xcheck;

#[derive(Parser)]
#[command(
    name = "sphysics",
    version,
    about = "SPHysics 2D in Rust: generate, run, compare and look at SPH cases"
)]
struct Cli {
    #[command(subcommand)]
    cmd: Cmd,
}

#[derive(Subcommand)]
enum Cmd {
    /// Generate a case folder from a case file (as sphysicsgen2d)
    Gen(solve::GenArgs),
    /// Run the solver in a case folder (as sphysics2d)
    Run(solve::RunArgs),
    /// Compare two run folders byte for byte (as sphysics-diff)
    Diff(solve::DiffArgs),
    /// Write ParaView .vtu/.pvd files from a run folder
    Vtu(post::VtuArgs),
    /// Plot energies, particle snapshots and probe series to PNG
    Plot(post::PlotArgs),
    /// Design a paddle position series
    #[command(subcommand)]
    Paddle(waves::PaddleCmd),
    /// Separate incident and reflected waves from three or more gauges
    Reflect(waves::ReflectArgs),
    /// The AAU wave flume: write a description file, build a case folder
    #[command(subcommand)]
    Flume(waves::FlumeCmd),
    /// Cross-check against the original built from its Fortran source:
    /// both generators, then both solvers step by step
    Xcheck(xcheck::XcheckArgs),
}

fn main() -> ExitCode {
    let cli: Cli = solve::parse_or_exit("sphysics");
    match cli.cmd {
        Cmd::Gen(a) => solve::gen(a, "sphysics gen"),
        Cmd::Run(a) => solve::run(a, "sphysics run", true),
        Cmd::Diff(a) => solve::diff(a, "sphysics diff"),
        Cmd::Vtu(a) => post::vtu(a),
        Cmd::Plot(a) => post::plot(a),
        Cmd::Paddle(a) => waves::paddle(a),
        Cmd::Reflect(a) => waves::reflect(a),
        Cmd::Flume(a) => waves::flume(a),
        Cmd::Xcheck(a) => xcheck::xcheck(a),
    }
}
