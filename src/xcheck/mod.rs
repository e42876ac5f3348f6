//! The cross-check harness (`sphysics xcheck`): builds the original SPHysics
//! 2D from a source tree the user supplies, runs its generator and ours on a
//! case file, then both solvers for a few steps with a frame after every
//! step, and reports the first step, particle, field and file where the two
//! part.
//!
//! The project holds no Fortran: the tree is the user's (or, in the tests and
//! CI, the unchanged v2.2.000 archive unpacked into an ignored folder), built
//! in a cache outside the project ([`build`]). The comparison is the one
//! `sphysics-diff` makes ([`crate::diff`]).
//!
//! How the short run is set up: both generators run on the unchanged case
//! file and every file they write is compared. Then, in both case folders
//! alike, INDAT's output interval (`out`) is set to 0 (a frame after every
//! step), the first output time to 0, and tmax to a time between the ends
//! of step N-1 and step N, found by a trial run of our solver stopped after
//! N steps. The original has no step limit; this makes it take exactly N.
//! Both solvers then run on the same INDAT.

pub mod build;
pub mod random;
pub mod report;

use crate::{Error, Result};
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

mod runs;

use runs::*;
pub use runs::{set_time_lines, tmax_for_steps};

mod stages;
use stages::*;

/// One cross-check.
#[derive(Clone, Debug)]
pub struct Config {
    /// The case file (as given to `sphysicsgen2d`).
    pub case: PathBuf,
    /// The original's source tree (holds `source/SPHYSICS2D` and
    /// `source/SPHYSICSgen2D`).
    pub fortran: PathBuf,
    /// Steps to run (each writes a frame).
    pub steps: i32,
    /// Extra input files copied into both case folders (paddle, wedge, ...).
    pub with: Vec<PathBuf>,
    /// Keep both run folders here (else they go when the check ends).
    pub keep: Option<PathBuf>,
    /// Our solver's worker threads (0: all cores).
    pub threads: usize,
    /// Run our fast mode and judge it by the fast mode's tolerances (see
    /// [`report::FAST_POSITION_TOL_DX`]) instead of byte for byte.
    pub fast_tolerance: bool,
    /// The build cache (see [`build::default_cache`]).
    pub cache: PathBuf,
    /// Longest the original may take for one program run.
    pub timeout: Duration,
}

impl Config {
    /// A check of `case` against the tree `fortran` with the defaults: 30
    /// steps, the default cache, 300 s per run of the original.
    pub fn new(case: impl Into<PathBuf>, fortran: impl Into<PathBuf>) -> Self {
        Config {
            case: case.into(),
            fortran: fortran.into(),
            steps: 30,
            with: Vec::new(),
            keep: None,
            threads: 0,
            fast_tolerance: false,
            cache: build::default_cache(),
            timeout: Duration::from_secs(300),
        }
    }
}

/// What a cross-check found.
#[derive(Clone, Debug, PartialEq)]
pub enum Verdict {
    /// Every compared file byte-identical (or within the fast tolerances).
    Identical,
    /// Something differs; the report says where first.
    Different,
    /// The original failed, crashed or hung on the case (its words).
    OriginalFailed(String),
}

/// The result of [`xcheck`].
#[derive(Clone, Debug)]
pub struct Summary {
    pub verdict: Verdict,
    /// The first difference, `file: where` (e.g. `PART_0017: particle 100 rho`).
    pub first: Option<String>,
    /// The first differing step (0: before the first step, e.g. the generator).
    pub first_step: Option<i32>,
    /// Steps both solvers ran.
    pub steps: i32,
    /// Wall time of the whole check.
    pub seconds: f64,
    /// Judged by fast mode's tolerances (`--fast-tolerance`), not byte for byte.
    pub by_tolerance: bool,
}

impl Summary {
    /// The `sphysics xcheck` exit status: 0 identical, 1 otherwise.
    pub fn exit_code(&self) -> u8 {
        u8::from(self.verdict != Verdict::Identical)
    }
}

/// INDAT's line numbers (1-based) of tmax, out and the first output time:
/// the solver reads INDAT one value a line in a fixed order.
pub const INDAT_TMAX_LINE: usize = 31;
pub const INDAT_OUT_LINE: usize = 32;
pub const INDAT_TREC_LINE: usize = 33;

/// The folders and tools of one cross-check: the toolchain, the case, the
/// cache and the original's tree, and the scratch folders both runs use.
struct Setup {
    tc: build::Toolchain,
    case_bytes: Vec<u8>,
    case_name: String,
    cache: PathBuf,
    tree: PathBuf,
    sc: Scratch,
    froot: PathBuf,
    fcase: PathBuf,
    fsrc: PathBuf,
    ours: PathBuf,
}

/// A line of the report.
fn w(out: &mut dyn Write, s: String) {
    let _ = writeln!(out, "{s}");
}

/// Whether a cross-check goes on after a stage, or has its verdict.
enum Flow {
    Go,
    Stop,
}

/// xcheck, set-up: the toolchain, the folders, the extra files, the
/// report's head.
fn setup(cfg: &Config, out: &mut dyn Write) -> Result<Setup> {
    let tc = build::Toolchain::find()?;
    build::check_tree(&cfg.fortran)?;
    let case_bytes = std::fs::read(&cfg.case).map_err(|e| Error::io(&cfg.case, e))?;
    let case_name = cfg.case.display().to_string();
    std::fs::create_dir_all(&cfg.cache).map_err(|e| Error::io(&cfg.cache, e))?;
    // absolute: the original's programs run in the case folders
    let cache = std::fs::canonicalize(&cfg.cache).map_err(|e| Error::io(&cfg.cache, e))?;
    let tree = std::fs::canonicalize(&cfg.fortran).map_err(|e| Error::io(&cfg.fortran, e))?;
    let sc = scratch(cfg.keep.as_deref())?;
    let froot = sc.root.join("fortran");
    let fcase = froot.join("run_directory/case");
    let fsrc = froot.join(build::SOLVER_DIR);
    let ours = sc.root.join("ours");
    for d in [&fcase, &fsrc, &ours] {
        std::fs::create_dir_all(d).map_err(|e| Error::io(d, e))?;
    }
    for f in &cfg.with {
        let name = f
            .file_name()
            .ok_or_else(|| Error::file(f.display().to_string(), "--with needs a file"))?;
        for d in [&fcase, &ours] {
            std::fs::copy(f, d.join(name)).map_err(|e| Error::io(f, e))?;
        }
    }
    w(out, format!("case:     {case_name}"));
    w(
        out,
        format!(
            "original: {} ({}, {})",
            cfg.fortran.display(),
            tc.version,
            build::FLAGS.join(" ")
        ),
    );
    w(
        out,
        format!(
            "runs in:  {}{}",
            sc.root.display(),
            if sc.remove {
                " (removed at the end)"
            } else {
                ""
            }
        ),
    );

    Ok(Setup {
        tc,
        case_bytes,
        case_name,
        cache,
        tree,
        sc,
        froot,
        fcase,
        fsrc,
        ours,
    })
}

/// Runs one cross-check, writing its report to `out`.
pub fn xcheck(cfg: &Config, out: &mut dyn Write) -> Result<Summary> {
    let start = Instant::now();
    let st = setup(cfg, out)?;
    let mut summary = Summary {
        verdict: Verdict::Identical,
        first: None,
        first_step: None,
        steps: 0,
        seconds: 0.0,
        by_tolerance: cfg.fast_tolerance,
    };
    if let Flow::Stop = generators(cfg, &st, &mut summary, out)? {
        return Ok(finish(summary, start, out));
    }
    let solver_exe = link_solver(&st, out)?;
    let Some(times) = trial(cfg, &st, &solver_exe, &mut summary, out)? else {
        return Ok(finish(summary, start, out));
    };
    both_solvers(cfg, &st, &solver_exe, &times, &mut summary, out)?;
    Ok(finish(summary, start, out))
}

fn finish(mut s: Summary, start: Instant, out: &mut dyn Write) -> Summary {
    s.seconds = start.elapsed().as_secs_f64();
    let line = match &s.verdict {
        Verdict::Identical if s.by_tolerance => format!(
            "RESULT: WITHIN TOLERANCE: generator identical, {} fast-mode steps within fast mode's \
             tolerances ({:.1} s)",
            s.steps, s.seconds
        ),
        Verdict::Identical => format!(
            "RESULT: IDENTICAL: generator and {} solver steps ({:.1} s)",
            s.steps, s.seconds
        ),
        Verdict::Different => format!(
            "RESULT: DIFFERENT: first at {}{} ({:.1} s)",
            match s.first_step {
                Some(0) => "the generator".to_string(),
                Some(k) => format!("step {k}"),
                None => "the end of the run".to_string(),
            },
            s.first
                .as_deref()
                .map(|f| format!(", {f}"))
                .unwrap_or_default(),
            s.seconds
        ),
        Verdict::OriginalFailed(why) => {
            format!("RESULT: ORIGINAL FAILED: {why} ({:.1} s)", s.seconds)
        }
    };
    let _ = writeln!(out, "{line}");
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn time_lines_set_and_line_ends_kept() {
        let mut indat: Vec<String> = (1..=40).map(|i| format!("  {i}")).collect();
        indat[30] = "   3.00000000    ".into();
        let crlf = indat.join("\r\n") + "\r\n";
        let s = set_time_lines(&crlf, Some(5.0486615e-3)).unwrap();
        let lines: Vec<&str> = s.split("\r\n").collect();
        assert_eq!(lines[30], "5.0486615e-3");
        assert_eq!(lines[31], "0.0");
        assert_eq!(lines[32], "0.0");
        assert_eq!(lines[33], "  34");
        assert!(s.ends_with("  40\r\n"));
        assert!(set_time_lines("1\n2\n", None).is_err());
    }

    #[test]
    fn tmax_between_the_last_two_steps() {
        let t = [1.0e-4f32, 2.1e-4, 3.3e-4];
        assert_eq!(tmax_for_steps(&t, 1), 1.0e-4);
        let m = tmax_for_steps(&t, 3);
        assert!(m > t[1] && m < t[2]);
        // reads back as the same binary32 from its text
        assert_eq!(format!("{m:e}").parse::<f32>().unwrap(), m);
    }
}
