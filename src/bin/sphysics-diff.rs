//! `sphysics-diff DIR_A DIR_B`: compare two SPHysics run folders byte for
//! byte and explain every difference. A is the reference (the original's
//! run), B the run to check. Exit status: 0 identical, 1 differences, 2 usage
//! or I/O error.

use std::path::PathBuf;
use std::process::ExitCode;

use sphysics::diff::{compare_dirs, compare_files, Options};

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

struct Cli {
    opts: Options,
    a: PathBuf,
    b: PathBuf,
}

enum Parsed {
    Run(Box<Cli>),
    Exit(ExitCode),
}

fn split_list(v: &str) -> impl Iterator<Item = String> + '_ {
    v.split(',')
        .map(str::trim)
        .filter(|s| !s.is_empty())
        .map(String::from)
}

fn parse(args: Vec<String>) -> Result<Parsed, String> {
    let mut opts = Options::default();
    let mut paths = Vec::new();
    let mut it = args.into_iter();
    let mut only_dirs = false;
    while let Some(arg) = it.next() {
        if only_dirs || !arg.starts_with('-') || arg == "-" {
            paths.push(PathBuf::from(arg));
            continue;
        }
        let (flag, inline) = match arg.split_once('=') {
            Some((f, v)) if f.starts_with("--") => (f.to_string(), Some(v.to_string())),
            _ => (arg.clone(), None),
        };
        let mut value = |name: &str| -> Result<String, String> {
            inline
                .clone()
                .or_else(|| it.next())
                .ok_or_else(|| format!("{name} needs a value (a comma-separated list of files)"))
        };
        match flag.as_str() {
            "--only" => opts.only.extend(split_list(&value("--only")?)),
            "--ignore" => opts.ignore.extend(split_list(&value("--ignore")?)),
            "--stdout" => opts.include_stdout = true,
            "--exact-times" => opts.mask_cpu_times = false,
            "--" => only_dirs = true,
            "-h" | "--help" => {
                println!("{USAGE}");
                return Ok(Parsed::Exit(ExitCode::SUCCESS));
            }
            "-V" | "--version" => {
                println!("sphysics-diff {}", env!("CARGO_PKG_VERSION"));
                return Ok(Parsed::Exit(ExitCode::SUCCESS));
            }
            _ => return Err(format!("unknown option {arg:?}")),
        }
        if inline.is_some() && matches!(flag.as_str(), "--stdout" | "--exact-times") {
            return Err(format!("{flag} takes no value"));
        }
    }
    let [a, b]: [PathBuf; 2] = paths.try_into().map_err(|p: Vec<PathBuf>| {
        format!(
            "expected two folders (DIR_A DIR_B), got {}",
            if p.is_empty() {
                "none".to_string()
            } else {
                p.len().to_string()
            }
        )
    })?;
    Ok(Parsed::Run(Box::new(Cli { opts, a, b })))
}

fn main() -> ExitCode {
    let cli = match parse(std::env::args().skip(1).collect()) {
        Ok(Parsed::Run(cli)) => cli,
        Ok(Parsed::Exit(code)) => return code,
        Err(msg) => {
            eprintln!("sphysics-diff: {msg}");
            eprintln!(
                "usage: sphysics-diff [OPTIONS] DIR_A DIR_B   (sphysics-diff --help for more)"
            );
            return ExitCode::from(2);
        }
    };
    if cli.a.is_file() && cli.b.is_file() {
        let r = compare_files(&cli.a, &cli.b);
        print!("{r}");
        return ExitCode::from(match r.outcome {
            sphysics::diff::Outcome::Identical { .. } => 0,
            sphysics::diff::Outcome::Error(_) => 2,
            _ => 1,
        });
    }
    for (side, p) in [("A", &cli.a), ("B", &cli.b)] {
        if !p.is_dir() {
            eprintln!(
                "sphysics-diff: {side}: {} is not a folder{}",
                p.display(),
                if p.exists() {
                    " (give two folders or two files)"
                } else {
                    " (it does not exist)"
                }
            );
            return ExitCode::from(2);
        }
    }
    match compare_dirs(&cli.a, &cli.b, &cli.opts) {
        Ok(report) => {
            print!("{report}");
            ExitCode::from(report.exit_code())
        }
        Err(e) => {
            eprintln!("sphysics-diff: {e}");
            ExitCode::from(2)
        }
    }
}
