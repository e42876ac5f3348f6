//! `sphysics xcheck`: the cross-check against the original built from a
//! source tree the user supplies (see `sphysics::xcheck`), on one case file
//! or on random ones. Exit 0 identical, 1 different (or the original
//! failed), 2 usage, build or input error.

use clap::Args;
use std::io::Write;
use std::path::PathBuf;
use std::process::ExitCode;

#[derive(Args, Debug)]
pub struct XcheckArgs {
    /// The case file (as given to sphysicsgen2d); not with --random
    #[arg(required_unless_present = "random")]
    pub case: Option<PathBuf>,
    /// The original's source tree: the folder holding source/SPHYSICS2D and
    /// source/SPHYSICSgen2D
    #[arg(long, value_name = "DIR", env = "SPHYSICS_FORTRAN_SRC")]
    pub fortran: PathBuf,
    /// Solver steps to compare, each with a frame
    #[arg(long, default_value_t = 30, value_parser = clap::value_parser!(i32).range(1..=100000))]
    pub steps: i32,
    /// Extra input file copied into both case folders (paddle motion, wedge
    /// data, ...); may be repeated
    #[arg(long = "with", value_name = "FILE")]
    pub with: Vec<PathBuf>,
    /// Leave both run folders here (a new or empty folder)
    #[arg(long, value_name = "DIR")]
    pub keep: Option<PathBuf>,
    /// Our solver's worker threads (the bytes do not depend on it)
    #[arg(long, default_value_t = 0)]
    pub threads: usize,
    /// Run our fast mode and judge it by fast mode's tolerances (positions
    /// within 0.1 dx, total energy within 5e-3) instead of byte for byte
    #[arg(long)]
    pub fast_tolerance: bool,
    /// The build cache (default: SPHYSICS_XCHECK_CACHE or ~/.cache/sphysics/xcheck)
    #[arg(long, value_name = "DIR")]
    pub cache: Option<PathBuf>,
    /// Longest one run of the original may take (s) before it counts as hung
    #[arg(long, default_value_t = 300)]
    pub timeout: u64,
    /// Check N random valid case files instead of one
    #[arg(long, value_name = "N")]
    pub random: Option<usize>,
    /// The first random case's seed (case i has seed S + i)
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Where a failing random case's file is written (default: ./xcheck-failures)
    #[arg(long, value_name = "DIR")]
    pub failures: Option<PathBuf>,
}

pub fn xcheck(a: XcheckArgs) -> ExitCode {
    let mut cfg = sphysics::xcheck::Config::new(a.case.clone().unwrap_or_default(), &a.fortran);
    cfg.steps = a.steps;
    cfg.with = a.with.clone();
    cfg.keep = a.keep.clone();
    cfg.threads = a.threads;
    cfg.fast_tolerance = a.fast_tolerance;
    if let Some(c) = &a.cache {
        cfg.cache = c.clone();
    }
    cfg.timeout = std::time::Duration::from_secs(a.timeout.max(1));
    let mut out = std::io::stdout().lock();
    if let Some(n) = a.random {
        if a.case.is_some() {
            let _ = writeln!(
                std::io::stderr(),
                "sphysics xcheck: error: give a case file or --random, not both"
            );
            return ExitCode::from(2);
        }
        let fails = a
            .failures
            .unwrap_or_else(|| PathBuf::from("xcheck-failures"));
        return match sphysics::xcheck::random::campaign(&cfg, n, a.seed, &fails, &mut out) {
            Ok(t) => ExitCode::from(u8::from(!t.all_identical())),
            Err(e) => {
                let _ = writeln!(std::io::stderr(), "sphysics xcheck: error: {e}");
                ExitCode::from(2)
            }
        };
    }
    match sphysics::xcheck::xcheck(&cfg, &mut out) {
        Ok(s) => ExitCode::from(s.exit_code()),
        Err(e) => {
            let _ = out.flush();
            let _ = writeln!(std::io::stderr(), "sphysics xcheck: error: {e}");
            ExitCode::from(2)
        }
    }
}
