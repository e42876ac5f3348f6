//! `sphysics-diff DIR_A DIR_B`: compare two SPHysics run folders byte for
//! byte and explain every difference. A is the reference (the original's
//! run), B the run to check. Exit status: 0 identical, 1 differences, 2 usage
//! or I/O error. The arguments are those of `sphysics diff` (clap); --help
//! prints the text below.

use clap::Parser;
use std::process::ExitCode;

#[macro_use]
#[path = "sphysics/stdio.rs"]
mod stdio;

#[path = "sphysics/solve.rs"]
mod solve;

const USAGE: &str = "\
usage: sphysics-diff [OPTIONS] DIR_A DIR_B
       sphysics-diff [OPTIONS] FILE_A FILE_B

Compares the output files of two SPHysics run folders: A is the reference
(e.g. the original Fortran's run), B the run to check. A file NAME.gz on
either side is read gunzipped and paired with NAME on the other side.
Every file of A is compared except case.txt, SHA256SUMS, README*, *.stdout,
timing.txt, routines.txt, precision.txt, *.mak, precision_kind.2D and
PRECISION; files missing in B are reported, files only in B are listed.
In sph.out and *.stdout the CPU-time lines (time_begin, time_end, Time of
operation was, Generated np = .. seconds) are compared without their times.

options:
  --only LIST     compare only these files (comma-separated names or * ?
                  patterns, '.gz' optional); the skip list then does not apply
  --ignore LIST   do not compare these files (same form); may be repeated
  --stdout        also compare *.stdout (screen output) files
  --exact-times   compare CPU-time lines with their times too
  -h, --help      print this help
  -V, --version   print the version

exit status: 0 all compared files byte-identical, 1 differences or missing
files, 2 usage error or unreadable folder/file.";

#[derive(Parser)]
#[command(name = "sphysics-diff", version, override_help = USAGE)]
struct Cli {
    #[command(flatten)]
    diff: solve::DiffArgs,
}

fn main() -> ExitCode {
    let cli: Cli = solve::parse_or_exit("sphysics-diff");
    solve::diff(cli.diff, "sphysics-diff")
}
