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

/// A scratch folder, removed on drop unless it is the user's `--keep`.
struct Scratch {
    root: PathBuf,
    remove: bool,
}

impl Drop for Scratch {
    fn drop(&mut self) {
        if self.remove {
            let _ = std::fs::remove_dir_all(&self.root);
        }
    }
}

fn scratch(keep: Option<&Path>) -> Result<Scratch> {
    match keep {
        Some(k) => {
            if k.exists()
                && std::fs::read_dir(k)
                    .map_err(|e| Error::io(k, e))?
                    .next()
                    .is_some()
            {
                return Err(Error::file(
                    k.display().to_string(),
                    "--keep needs a new or empty folder (the runs are written into it)",
                ));
            }
            std::fs::create_dir_all(k).map_err(|e| Error::io(k, e))?;
            Ok(Scratch {
                root: k.to_path_buf(),
                remove: false,
            })
        }
        None => {
            let root = build::private_name(&std::env::temp_dir().join("sphysics-xcheck"));
            std::fs::create_dir_all(&root).map_err(|e| Error::io(&root, e))?;
            Ok(Scratch { root, remove: true })
        }
    }
}

/// How a program run of the original ended.
enum Ran {
    Ok,
    Failed(String),
}

/// Runs `exe` in `cwd` with `stdin` bytes, stdout to `stdout_file`, stderr
/// kept for the message; killed after `timeout`, or as soon as the file
/// `overrun` appears (a frame past the last step asked for: a run that
/// does not reach tmax, e.g. with a time step of 0, would otherwise fill
/// the disk with frames until the timeout).
fn run_original(
    exe: &Path,
    cwd: &Path,
    stdin: Option<&[u8]>,
    stdout_file: &Path,
    stderr_file: &Path,
    timeout: Duration,
    overrun: Option<&Path>,
) -> Result<Ran> {
    let out = std::fs::File::create(stdout_file).map_err(|e| Error::io(stdout_file, e))?;
    let err = std::fs::File::create(stderr_file).map_err(|e| Error::io(stderr_file, e))?;
    let mut child = Command::new(exe)
        .current_dir(cwd)
        .stdin(if stdin.is_some() {
            Stdio::piped()
        } else {
            Stdio::null()
        })
        .stdout(out)
        .stderr(err)
        .spawn()
        .map_err(|e| Error::file(exe.display().to_string(), format!("cannot start: {e}")))?;
    if let Some(bytes) = stdin {
        let mut pipe = child.stdin.take().expect("stdin was piped");
        // The generator may stop reading early (a bad line): a broken pipe
        // is then no error of ours.
        let _ = pipe.write_all(bytes);
    }
    let start = Instant::now();
    let status = loop {
        if let Some(s) = child.try_wait().map_err(|e| Error::io(exe, e))? {
            break s;
        }
        if let Some(p) = overrun.filter(|p| p.exists()) {
            let _ = child.kill();
            let _ = child.wait();
            return Ok(Ran::Failed(format!(
                "{} ran past the steps asked for (it wrote {}: tmax is never reached; killed)",
                exe.file_name().unwrap_or_default().to_string_lossy(),
                p.file_name().unwrap_or_default().to_string_lossy()
            )));
        }
        if start.elapsed() > timeout {
            let _ = child.kill();
            let _ = child.wait();
            return Ok(Ran::Failed(format!(
                "{} did not finish within {} s (killed)",
                exe.file_name().unwrap_or_default().to_string_lossy(),
                timeout.as_secs()
            )));
        }
        std::thread::sleep(Duration::from_millis(20));
    };
    if status.success() {
        return Ok(Ran::Ok);
    }
    let text = std::fs::read_to_string(stderr_file).unwrap_or_default();
    // the runtime's message, not its backtrace
    let tail: Vec<&str> = text
        .lines()
        .map(str::trim)
        .filter(|l| !(l.is_empty() || l.starts_with('#') || l.starts_with("at ")))
        .collect();
    let tail = tail[tail.len().saturating_sub(4)..].join(" | ");
    Ok(Ran::Failed(format!(
        "{} exited with {status}{}",
        exe.file_name().unwrap_or_default().to_string_lossy(),
        if tail.is_empty() {
            String::new()
        } else {
            format!(": {tail}")
        }
    )))
}

/// The last non-blank line of a file (what a program said before it stopped).
fn last_words(p: &Path) -> String {
    std::fs::read_to_string(p)
        .ok()
        .and_then(|t| {
            t.lines()
                .rev()
                .map(str::trim)
                .find(|l| !l.is_empty())
                .map(str::to_string)
        })
        .unwrap_or_default()
}

/// Copies every regular file of `from` into `to`.
fn copy_files(from: &Path, to: &Path) -> Result<()> {
    std::fs::create_dir_all(to).map_err(|e| Error::io(to, e))?;
    for e in std::fs::read_dir(from).map_err(|e| Error::io(from, e))? {
        let e = e.map_err(|e| Error::io(from, e))?;
        if e.file_type()
            .map_err(|er| Error::io(e.path(), er))?
            .is_file()
        {
            std::fs::copy(e.path(), to.join(e.file_name()))
                .map_err(|er| Error::io(e.path(), er))?;
        }
    }
    Ok(())
}

/// INDAT's line numbers (1-based) of tmax, out and the first output time:
/// the solver reads INDAT one value a line in a fixed order.
pub const INDAT_TMAX_LINE: usize = 31;
pub const INDAT_OUT_LINE: usize = 32;
pub const INDAT_TREC_LINE: usize = 33;

/// Sets tmax (unless None), out = 0 and the first output time 0 in an INDAT
/// text; its line ends are kept.
pub fn set_time_lines(indat: &str, tmax: Option<f32>) -> Result<String> {
    let eol = if indat.contains("\r\n") { "\r\n" } else { "\n" };
    let mut lines: Vec<String> = indat.lines().map(str::to_string).collect();
    if lines.len() < INDAT_TREC_LINE {
        return Err(Error::file(
            "INDAT",
            format!(
                "has {} lines, fewer than the {INDAT_TREC_LINE} the time lines need",
                lines.len()
            ),
        ));
    }
    // shortest text that reads back as the same binary32 value
    if let Some(tmax) = tmax {
        lines[INDAT_TMAX_LINE - 1] = format!("{tmax:e}");
    }
    lines[INDAT_OUT_LINE - 1] = "0.0".into();
    lines[INDAT_TREC_LINE - 1] = "0.0".into();
    let mut s = lines.join(eol);
    s.push_str(eol);
    Ok(s)
}

fn rewrite_indat(dir: &Path, tmax: Option<f32>) -> Result<()> {
    let p = dir.join("INDAT");
    let text = std::fs::read_to_string(&p).map_err(|e| Error::io(&p, e))?;
    std::fs::write(&p, set_time_lines(&text, tmax)?).map_err(|e| Error::io(&p, e))
}

/// A tmax that ends a run after exactly `n` of the step end times `t`
/// (time after step 1, 2, ...): halfway between the ends of steps n-1 and n.
pub fn tmax_for_steps(t: &[f32], n: usize) -> f32 {
    match n {
        0 => 0.0,
        1 => t[0],
        _ => (0.5 * (f64::from(t[n - 2]) + f64::from(t[n - 1]))) as f32,
    }
}

/// Our solver in `dir` (screen lines to run.stdout), in-process.
fn run_ours(dir: &Path, threads: usize, fast: bool, stop_after: Option<i32>) -> Result<Vec<f32>> {
    let kind = crate::solver::precision_of(dir, None)?;
    let p = dir.join("run.stdout");
    let scr = std::fs::File::create(&p).map_err(|e| Error::io(&p, e))?;
    let times = std::sync::Arc::new(std::sync::Mutex::new(Vec::new()));
    let t2 = times.clone();
    let observer: crate::solver::Progress = Box::new(move |t, _tmax, _step| {
        t2.lock().expect("not poisoned").push(t);
    });
    let sw = crate::solver::parameters::Switches {
        threads,
        fast,
        stop_after,
        ..Default::default()
    };
    crate::solver::run_observed(
        dir,
        kind,
        Box::new(std::io::BufWriter::new(scr)),
        sw,
        Some(observer),
        &crate::probes::InFolder,
    )?;
    let v = times.lock().expect("not poisoned").clone();
    Ok(v)
}

/// The generators' screen output as compared. Two lines differ by design:
/// the original says it opens its solver's precision include, ours that it
/// writes the PRECISION record (both left out); and after a wall's height
/// (`Zwall ??`) the original prints the wall's first row index before it
/// sets it, whatever its stack held (ours prints 0): that last number is
/// shown as `<unset>` on both sides.
fn screen_for_comparison(from: &Path, to: &Path) -> Result<()> {
    let bytes = std::fs::read(from).map_err(|e| Error::io(from, e))?;
    let mut kept = Vec::with_capacity(bytes.len());
    let mut after_zwall = false;
    for line in bytes.split_inclusive(|&b| b == b'\n') {
        let l = String::from_utf8_lossy(line);
        if l.contains("precision_kind.2D") || l.contains("Writing PRECISION") {
            continue;
        }
        if after_zwall && l.split_whitespace().count() == 4 {
            let body = l.trim_end_matches(['\r', '\n']);
            // the number and the blanks of its field (its width follows its value)
            let t = body.trim_end();
            let head = t[..t.rfind(' ').map_or(0, |i| i + 1)].trim_end();
            kept.extend_from_slice(head.as_bytes());
            kept.extend_from_slice(b" <unset>");
            kept.extend_from_slice(&line[body.len()..]);
        } else {
            kept.extend_from_slice(line);
        }
        after_zwall = l.trim() == "Zwall ??";
    }
    std::fs::write(to, kept).map_err(|e| Error::io(to, e))
}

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

/// xcheck, the generators: both run on the case file and their files are
/// compared; a failure of either ends the check.
fn generators(
    cfg: &Config,
    st: &Setup,
    summary: &mut Summary,
    out: &mut dyn Write,
) -> Result<Flow> {
    let Setup {
        tc,
        case_bytes,
        case_name,
        cache,
        tree,
        sc,
        froot,
        fcase,
        ours,
        ..
    } = st;
    // -- the generators
    let t0 = Instant::now();
    let gen_exe = build::generator(tc, tree, cache)?;
    let built = t0.elapsed().as_secs_f64();
    let fgen = run_original(
        &gen_exe,
        fcase,
        Some(case_bytes),
        &froot.join("gen.stdout"),
        &froot.join("gen.stderr"),
        cfg.timeout,
        None,
    )?;
    let text = String::from_utf8_lossy(case_bytes).into_owned();
    let gp = sc.root.join("ours-gen.stdout");
    let gout = std::fs::File::create(&gp).map_err(|e| Error::io(&gp, e))?;
    let ogen = crate::gen::run(
        case_name,
        &text,
        Box::new(std::io::BufWriter::new(gout)),
        ours,
    );
    generator_verdict(&fgen, &ogen, summary, out);
    if summary.verdict != Verdict::Identical {
        return Ok(Flow::Stop);
    }
    screen_for_comparison(&froot.join("gen.stdout"), &fcase.join("gen.stdout"))?;
    screen_for_comparison(&gp, &ours.join("gen.stdout"))?;
    let gen_report = report::compare_generator(fcase, ours)?;
    w(
        out,
        format!("generator: {} (build {built:.1} s)", gen_report.line),
    );
    if !gen_report.identical {
        let _ = write!(out, "{}", gen_report.detail);
        summary.verdict = Verdict::Different;
        summary.first = gen_report.first.clone();
        summary.first_step = Some(0);
    }

    Ok(Flow::Go)
}

/// xcheck, the generators' outcomes: where either failed, the verdict.
fn generator_verdict(fgen: &Ran, ogen: &Result<()>, summary: &mut Summary, out: &mut dyn Write) {
    match (fgen, ogen) {
        (Ran::Failed(why), Err(e)) => {
            w(
                out,
                format!("generator: the original failed ({why}); ours refused the case too: {e}"),
            );
            summary.verdict = Verdict::OriginalFailed(format!("generator: {why}"));
        }
        (Ran::Failed(why), Ok(())) => {
            w(
                out,
                format!("generator: the original failed ({why}); ours wrote the case"),
            );
            summary.verdict = Verdict::OriginalFailed(format!("generator: {why}"));
        }
        (Ran::Ok, Err(e)) => {
            w(
                out,
                format!("generator: ours refused a case the original accepted: {e}"),
            );
            summary.verdict = Verdict::Different;
            summary.first = Some(format!("generator: {e}"));
            summary.first_step = Some(0);
        }
        (Ran::Ok, Ok(())) => {}
    }
}

/// xcheck, the original solver: linked from the routines its generator
/// chose, at the precision it chose.
fn link_solver(st: &Setup, out: &mut dyn Write) -> Result<PathBuf> {
    let Setup {
        tc,
        case_name,
        cache,
        tree,
        fcase,
        fsrc,
        ..
    } = st;
    // -- the original solver, linked from what its generator chose
    let prec_path = fsrc.join(build::PRECISION_FILE);
    let precision = std::fs::read(&prec_path).map_err(|_| {
        Error::file(
            case_name.clone(),
            format!(
                "the original generator wrote no {} into its solver folder: does the case \
                 file choose compiler 1 (gfortran)? The reference build is gfortran's",
                build::PRECISION_FILE
            ),
        )
    })?;
    let mak_path = fcase.join("SPHYSICS.mak");
    let mak = std::fs::read_to_string(&mak_path).map_err(|e| Error::io(&mak_path, e))?;
    let routines = build::routines_of_makefile(&mak).ok_or_else(|| {
        Error::file(
            mak_path.display().to_string(),
            "names no objects (no `objects=` list)",
        )
    })?;
    let t1 = Instant::now();
    let solver = build::SolverSources::new(tc, tree, cache, &precision)?;
    let solver_exe = solver.link(&routines)?;
    w(
        out,
        format!(
            "solver:   {} routines linked ({:.1} s): {}",
            routines.len(),
            t1.elapsed().as_secs_f64(),
            solver_exe.display()
        ),
    );

    Ok(solver_exe)
}

/// xcheck, the trial run: how long the first N steps take (their times),
/// or, where ours refuses the run, whether the original runs it (the
/// verdict is then made here: None).
fn trial(
    cfg: &Config,
    st: &Setup,
    solver_exe: &Path,
    summary: &mut Summary,
    out: &mut dyn Write,
) -> Result<Option<Vec<f32>>> {
    let Setup { sc, ours, .. } = st;
    // -- the trial run: how long the first N steps take
    let trial = sc.root.join("trial");
    copy_files(ours, &trial)?;
    // the case's own tmax: the trial stops after N steps or there
    rewrite_indat(&trial, None)?;
    let trial_run = run_ours(&trial, cfg.threads, cfg.fast_tolerance, Some(cfg.steps));
    if trial_run.is_ok() {
        let _ = std::fs::remove_dir_all(&trial);
    }
    match trial_run {
        Ok(t) => Ok(Some(t)),
        Err(e) => {
            ours_refused(cfg, st, solver_exe, &trial, &e, summary, out)?;
            Ok(None)
        }
    }
}

/// xcheck, where ours refused the run: whether the original runs it (its
/// own tmax, stopped after N frames), the frames both wrote compared, and
/// the verdict.
fn ours_refused(
    cfg: &Config,
    st: &Setup,
    solver_exe: &Path,
    trial: &Path,
    e: &Error,
    summary: &mut Summary,
    out: &mut dyn Write,
) -> Result<()> {
    let Setup { froot, fcase, .. } = st;
    // Does the original run it? Its own tmax, stopped after N frames.
    w(out, format!("solver:   ours refused the run: {e}"));
    rewrite_indat(fcase, None)?;
    let overrun = fcase.join(format!("PART_{:04}", cfg.steps + 1));
    let fsol = run_original(
        solver_exe,
        fcase,
        None,
        &fcase.join("run.stdout"),
        &froot.join("run.stderr"),
        cfg.timeout,
        Some(&overrun),
    )?;
    let frames = (1..=cfg.steps)
        .take_while(|k| fcase.join(format!("PART_{k:04}")).exists())
        .count();
    // The trial ran with the same INDAT as the original here: the
    // frames both wrote before stopping are compared.
    let ours_frames = (1..=cfg.steps)
        .take_while(|k| trial.join(format!("PART_{k:04}")).exists())
        .count();
    let both = frames.min(ours_frames);
    let parted = (1..=both).find_map(|k| {
        let name = format!("PART_{k:04}");
        let f = crate::diff::compare_files(&fcase.join(&name), &trial.join(&name));
        (!f.is_identical()).then(|| (k, report::first_of(&f)))
    });
    let _ = std::fs::remove_dir_all(trial);
    if let Some((k, first)) = parted {
        w(
            out,
            format!("solver:   the frames part at step {k}: {first}"),
        );
        summary.verdict = Verdict::Different;
        summary.first = Some(first);
        summary.first_step = Some(k as i32);
        return Ok(());
    }
    w(
        out,
        format!("solver:   the {both} frames both wrote before stopping are identical"),
    );
    summary.verdict = refusal_verdict(cfg, fcase, &fsol, frames, e, summary, out);
    Ok(())
}

/// xcheck, the verdict where ours refused the run and the frames both
/// wrote agree: the run goes NaN, the original failed or stopped too, or
/// ours refused what the original ran.
fn refusal_verdict(
    cfg: &Config,
    fcase: &Path,
    fsol: &Ran,
    frames: usize,
    e: &Error,
    summary: &mut Summary,
    out: &mut dyn Write,
) -> Verdict {
    let nan_at = (1..=frames).find(|k| {
        std::fs::read(fcase.join(format!("PART_{k:04}")))
            .is_ok_and(|b| b.windows(3).any(|w| w.eq_ignore_ascii_case(b"nan")))
    });
    match fsol {
        // Our health check stops a run whose particles go NaN; the
        // original writes the NaN frames on. Not a difference of the
        // port: the case itself blows up.
        _ if nan_at.is_some() && e.message.contains("numerically wrong") => {
            let k = nan_at.unwrap_or(0);
            w(
                out,
                format!("solver:   the original wrote NaN from frame {k} on"),
            );
            Verdict::OriginalFailed(format!(
                "the run goes NaN: the original writes NaN from frame {k} on, ours stops: {e}"
            ))
        }
        Ran::Failed(why) if frames < cfg.steps as usize => {
            w(
                out,
                format!("solver:   the original failed too ({frames} frames): {why}"),
            );
            Verdict::OriginalFailed(format!("solver: {why} (and ours refused: {e})"))
        }
        // it stopped by itself (a Fortran STOP exits 0) before N steps
        Ran::Ok if frames < cfg.steps as usize => {
            let said = last_words(&fcase.join("run.stdout"));
            w(
                out,
                format!("solver:   the original stopped too, after {frames} frames: {said}"),
            );
            Verdict::OriginalFailed(format!(
                "solver: the original stopped after {frames} frames ({said}); ours refused: {e}"
            ))
        }
        _ => {
            w(out, format!("solver:   the original ran ({frames} frames)"));
            summary.first = Some(format!("solver: ours refused the run: {e}"));
            Verdict::Different
        }
    }
}

/// xcheck, both solvers over the N steps, and their outputs compared step
/// by step.
fn both_solvers(
    cfg: &Config,
    st: &Setup,
    solver_exe: &Path,
    times: &[f32],
    summary: &mut Summary,
    out: &mut dyn Write,
) -> Result<()> {
    let Setup {
        froot, fcase, ours, ..
    } = st;
    let n = times.len().min(cfg.steps.max(0) as usize);
    let tmax = tmax_for_steps(times, n);
    for d in [&fcase, &ours] {
        rewrite_indat(d, Some(tmax))?;
    }
    w(
        out,
        format!(
            "steps:    {n} (INDAT: tmax {tmax:e}, out 0, first output time 0, in both folders)"
        ),
    );

    // -- both solvers
    let t2 = Instant::now();
    let fsol = run_original(
        solver_exe,
        fcase,
        None,
        &fcase.join("run.stdout"),
        &froot.join("run.stderr"),
        cfg.timeout,
        Some(&fcase.join(format!("PART_{:04}", n + 1))),
    )?;
    let t_orig = t2.elapsed().as_secs_f64();
    let t3 = Instant::now();
    let osol = run_ours(ours, cfg.threads, cfg.fast_tolerance, None);
    let t_ours = t3.elapsed().as_secs_f64();
    w(
        out,
        format!("ran:      original {t_orig:.2} s, ours {t_ours:.2} s"),
    );
    if let Ran::Failed(why) = &fsol {
        w(out, format!("solver: the original failed: {why}"));
    }
    if let Err(e) = &osol {
        w(out, format!("solver: ours stopped: {e}"));
    }
    summary.steps = n as i32;
    let rep = report::compare_steps(fcase, ours, n, cfg.fast_tolerance, out)?;
    if !rep.identical {
        if summary.verdict == Verdict::Identical {
            summary.first = rep.first.clone();
            summary.first_step = rep.first_step;
        }
        summary.verdict = Verdict::Different;
    }
    match (&fsol, &osol) {
        (Ran::Failed(why), _) => {
            summary.verdict = Verdict::OriginalFailed(format!("solver: {why}"))
        }
        (Ran::Ok, Err(e)) => {
            summary.verdict = Verdict::Different;
            summary.first.get_or_insert(format!("solver: {e}"));
        }
        _ => {}
    }
    Ok(())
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
