//! `sphysics gen`, `sphysics run`, `sphysics diff`, shared with the drop-in
//! binaries `sphysicsgen2d`, `sphysics2d` and `sphysics-diff` (which include
//! this file with `#[path]`): the same arguments, checks and messages.
//!
//! Faithful mode: nothing here changes a byte of the run's files or of its
//! screen lines on stdout. The progress line goes to stderr, only when stderr
//! is a terminal, and never with `--quiet`.
#![allow(dead_code)]

use clap::Args;
use std::io::{IsTerminal, Read, Write};
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::time::Instant;

#[derive(Args, Debug)]
pub struct GenArgs {
    /// The case file (default: standard input)
    pub case: Option<PathBuf>,
    /// Folder to write the case files into (default: the current folder)
    #[arg(long, short = 'C', value_name = "DIR")]
    pub dir: Option<PathBuf>,
}

#[derive(Args, Debug)]
pub struct RunArgs {
    /// The case folder (default: the current folder)
    pub dir: Option<PathBuf>,
    /// Position precision, 4 or 8 (default: the PRECISION file)
    #[arg(long, value_parser = ["4", "8"])]
    pub precision: Option<String>,
    /// Worker threads (default: all cores, or SPHYSICS_THREADS); the output
    /// bytes do not depend on it
    #[arg(long, env = "SPHYSICS_THREADS")]
    pub threads: Option<usize>,
    /// Repulsive-force walls with the angular-momentum correction
    /// (monaghanBC_*AngMomCorrection_2D); needs iBC = 1
    #[arg(long)]
    pub monaghan_ang_mom_correction: bool,
    /// Fast mode: the same physics and output files, the pair sweeps
    /// arranged for speed (the bytes still do not depend on --threads)
    #[arg(long)]
    pub fast: bool,
    /// The faithful mode even in a folder whose NUMERICS file (a flume
    /// case's) asks for fast mode
    #[arg(long, conflicts_with = "fast")]
    pub faithful: bool,
    /// Go on from the exact checkpoint (CHECKPOINT) an interrupted run left:
    /// the outputs are then those of the uninterrupted run
    #[arg(long)]
    pub resume: bool,
    /// No progress line on stderr
    #[arg(long, short = 'q')]
    pub quiet: bool,
    /// Refuse a case whose particle arrays or cell grid would need more
    /// memory than this (bytes, or with K, M, G, T); the memory available,
    /// `ulimit -v` and the cgroup's memory limit always are limits
    #[arg(long, value_name = "SIZE", env = "SPHYSICS_MAX_MEMORY")]
    pub max_memory: Option<String>,
}

#[derive(Args, Debug)]
pub struct DiffArgs {
    /// Reference folder or file (e.g. the original Fortran's run)
    pub a: PathBuf,
    /// Folder or file to check
    pub b: PathBuf,
    /// Compare only these files (comma-separated names or * ? patterns,
    /// '.gz' optional); the skip list then does not apply
    #[arg(long, value_name = "LIST", value_delimiter = ',')]
    pub only: Vec<String>,
    /// Do not compare these files (same form); may be repeated
    #[arg(long, value_name = "LIST", value_delimiter = ',')]
    pub ignore: Vec<String>,
    /// Also compare *.stdout (screen output) files
    #[arg(long)]
    pub stdout: bool,
    /// Compare CPU-time lines with their times too
    #[arg(long)]
    pub exact_times: bool,
}

/// `sphysics gen` / `sphysicsgen2d`.
pub fn gen(a: GenArgs, prog: &str) -> ExitCode {
    let read = match &a.case {
        Some(path) => std::fs::read(path)
            .map(|b| {
                (
                    path.display().to_string(),
                    String::from_utf8_lossy(&b).into_owned(),
                )
            })
            .map_err(|e| format!("{}: {}", path.display(), e)),
        None => {
            let mut b = Vec::new();
            std::io::stdin()
                .read_to_end(&mut b)
                .map(|_| {
                    (
                        "<stdin>".to_string(),
                        String::from_utf8_lossy(&b).into_owned(),
                    )
                })
                .map_err(|e| format!("<stdin>: {}", e))
        }
    };
    let (case_name, text) = match read {
        Ok(v) => v,
        Err(e) => {
            eprintln!("{prog}: error: {e}");
            return ExitCode::FAILURE;
        }
    };
    let dir = a.dir.unwrap_or_else(|| PathBuf::from("."));
    if !dir.is_dir() {
        eprintln!(
            "{prog}: error: output folder {} does not exist",
            dir.display()
        );
        return ExitCode::FAILURE;
    }
    let out = Box::new(std::io::BufWriter::new(std::io::stdout()));
    match sphysics::gen::run(&case_name, &text, out, &dir) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("{prog}: error: {e}");
            ExitCode::FAILURE
        }
    }
}

/// The case folder must exist and hold INDAT: a clear message otherwise.
pub fn check_case_dir(dir: &Path) -> Result<(), String> {
    if !dir.exists() {
        return Err(format!("case folder {} does not exist", dir.display()));
    }
    if !dir.is_dir() {
        return Err(format!("{} is not a folder", dir.display()));
    }
    if !dir.join("INDAT").is_file() {
        return Err(format!(
            "{} has no INDAT: not a case folder (make one with `sphysics gen` \
             or sphysicsgen2d from a case file)",
            dir.display()
        ));
    }
    Ok(())
}

/// `sphysics run` / `sphysics2d`. `progress`: whether this command shows the
/// progress line (still only on a terminal, and not with --quiet).
pub fn run(a: RunArgs, prog: &str, progress: bool) -> ExitCode {
    let dir = a.dir.clone().unwrap_or_else(|| PathBuf::from("."));
    if let Err(e) = check_case_dir(&dir) {
        eprintln!("{prog}: error: {e}");
        return ExitCode::FAILURE;
    }
    // The solver reads the limit from the environment (see
    // sphysics::solver::limits); set before any thread is started.
    if let Some(m) = &a.max_memory {
        std::env::set_var("SPHYSICS_MAX_MEMORY", m);
    }
    sphysics::memory::return_large_frees();
    let precision = a.precision.as_deref().map(|p| if p == "8" { 8 } else { 4 });
    let kind = match sphysics::solver::precision_of(&dir, precision) {
        Ok(k) => k,
        Err(e) => {
            eprintln!("{prog}: error: {e}");
            return ExitCode::FAILURE;
        }
    };
    let switches = sphysics::solver::parameters::Switches {
        monaghan_ang_mom: a.monaghan_ang_mom_correction,
        threads: a.threads.unwrap_or(0),
        fast: a.fast,
        faithful: a.faithful,
        resume: a.resume,
        ..Default::default()
    };
    let show = progress && !a.quiet && std::io::stderr().is_terminal();
    let bar = show.then(Bar::new);
    // Screen lines: the same bytes; flushed by the solver at every frame
    // record. Under a progress line on the same terminal they are written
    // with the line cleared and redrawn around them.
    let scr: Box<dyn Write + Send> = match &bar {
        Some(b) if std::io::stdout().is_terminal() => Box::new(AroundBar {
            bar: b.pb.clone(),
            buf: Vec::new(),
        }),
        _ => Box::new(std::io::BufWriter::new(std::io::stdout())),
    };
    let observer = bar.map(|b| {
        let mut b = b;
        Box::new(move |t: f32, tmax: f32, step: i32| b.update(t, tmax, step))
            as sphysics::solver::Progress
    });
    // SIGINT / SIGTERM stop the run cleanly between two steps (see
    // sphysics::signals); without the handlers it would lose its buffers.
    if let Err(e) = sphysics::signals::install() {
        eprintln!("{prog}: warning: cannot install the interrupt handlers: {e}");
    }
    let observer = interrupt_hook(observer);
    let r = sphysics::solver::run_observed(
        &dir,
        kind,
        scr,
        switches,
        observer,
        &sphysics::probes::InFolder,
    );
    match r {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) if e.signal.is_some() => {
            eprintln!("{prog}: {}", e.message);
            ExitCode::from((128 + e.signal.unwrap_or(0)).clamp(1, 255) as u8)
        }
        Err(e) => {
            eprintln!("{prog}: error: {e}");
            ExitCode::FAILURE
        }
    }
}

/// `SPHYSICS_INTERRUPT_AFTER_STEP=N[:SIG]`: behave as if signal SIG (2,
/// SIGINT, unless given) arrived during step N, so that tests can stop a
/// run at an exact step; unset (always, outside tests) it adds nothing.
fn interrupt_hook(
    observer: Option<sphysics::solver::Progress>,
) -> Option<sphysics::solver::Progress> {
    let spec = match std::env::var("SPHYSICS_INTERRUPT_AFTER_STEP") {
        Ok(s) => s,
        Err(_) => return observer,
    };
    let mut it = spec.splitn(2, ':');
    let step: i32 = it.next().and_then(|s| s.trim().parse().ok()).unwrap_or(-1);
    let sig: i32 = it.next().and_then(|s| s.trim().parse().ok()).unwrap_or(2);
    let mut inner = observer;
    Some(Box::new(move |t: f32, tmax: f32, itime: i32| {
        if let Some(o) = inner.as_mut() {
            o(t, tmax, itime);
        }
        if itime == step {
            sphysics::signals::raise(sig);
        }
    }))
}

/// The progress line: simulated time / tmax, step, steps per second, ETA.
struct Bar {
    pb: indicatif::ProgressBar,
    start: Instant,
    first: Option<(f32, i32)>,
    last_draw: Option<Instant>,
}

impl Bar {
    fn new() -> Bar {
        let pb = indicatif::ProgressBar::with_draw_target(
            Some(1000),
            indicatif::ProgressDrawTarget::stderr_with_hz(4),
        );
        pb.set_style(
            indicatif::ProgressStyle::with_template("[{bar:20}] {msg}")
                .expect("valid template")
                .progress_chars("=> "),
        );
        Bar {
            pb,
            start: Instant::now(),
            first: None,
            last_draw: None,
        }
    }

    fn update(&mut self, t: f32, tmax: f32, step: i32) {
        let now = Instant::now();
        if self
            .last_draw
            .is_some_and(|d| now.duration_since(d).as_millis() < 200)
            && t < tmax
        {
            return;
        }
        self.last_draw = Some(now);
        let (t0, s0) = *self.first.get_or_insert((t, step));
        let secs = now.duration_since(self.start).as_secs_f64().max(1e-9);
        let sps = f64::from(step - s0 + 1) / secs;
        let eta = if t > t0 && tmax > t {
            let left = secs * f64::from(tmax - t) / f64::from(t - t0);
            fmt_secs(left)
        } else {
            "-".to_string()
        };
        let frac = if tmax > 0.0 {
            (f64::from(t) / f64::from(tmax)).clamp(0.0, 1.0)
        } else {
            1.0
        };
        self.pb.set_position((frac * 1000.0) as u64);
        self.pb.set_message(format!(
            "t {t:.3}/{tmax} s  step {step}  {sps:.0} steps/s  ETA {eta}"
        ));
    }
}

impl Drop for Bar {
    fn drop(&mut self) {
        self.pb.finish_and_clear();
    }
}

fn fmt_secs(s: f64) -> String {
    let s = s.round() as u64;
    if s >= 3600 {
        format!("{}h{:02}m", s / 3600, s / 60 % 60)
    } else if s >= 60 {
        format!("{}m{:02}s", s / 60, s % 60)
    } else {
        format!("{s}s")
    }
}

/// Stdout on the terminal the progress line is on: the bytes are kept until
/// a flush (the solver flushes at every frame record, and a newline is a
/// flush too), then written with the progress line cleared and redrawn.
struct AroundBar {
    bar: indicatif::ProgressBar,
    buf: Vec<u8>,
}

impl Write for AroundBar {
    fn write(&mut self, b: &[u8]) -> std::io::Result<usize> {
        self.buf.extend_from_slice(b);
        if b.contains(&b'\n') {
            self.flush()?;
        }
        Ok(b.len())
    }

    fn flush(&mut self) -> std::io::Result<()> {
        if self.buf.is_empty() {
            return Ok(());
        }
        let buf = std::mem::take(&mut self.buf);
        self.bar.suspend(|| {
            let mut o = std::io::stdout().lock();
            o.write_all(&buf).and_then(|_| o.flush())
        })
    }
}

impl Drop for AroundBar {
    fn drop(&mut self) {
        let _ = self.flush();
    }
}

/// `sphysics diff` / `sphysics-diff`. Exit status: 0 identical, 1
/// differences, 2 unreadable folder or file.
pub fn diff(a: DiffArgs, prog: &str) -> ExitCode {
    use sphysics::diff::{compare_dirs, compare_files, Options, Outcome};
    let mut opts = Options::default();
    opts.only.extend(
        a.only
            .iter()
            .map(|s| s.trim().to_string())
            .filter(|s| !s.is_empty()),
    );
    opts.ignore.extend(
        a.ignore
            .iter()
            .map(|s| s.trim().to_string())
            .filter(|s| !s.is_empty()),
    );
    opts.include_stdout = a.stdout;
    opts.mask_cpu_times = !a.exact_times;
    if a.a.is_file() && a.b.is_file() {
        let r = compare_files(&a.a, &a.b);
        print!("{r}");
        return ExitCode::from(match r.outcome {
            Outcome::Identical { .. } => 0,
            Outcome::Error(_) => 2,
            _ => 1,
        });
    }
    for (side, p) in [("A", &a.a), ("B", &a.b)] {
        if !p.is_dir() {
            eprintln!(
                "{prog}: {side}: {} is not a folder{}",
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
    match compare_dirs(&a.a, &a.b, &opts) {
        Ok(report) => {
            print!("{report}");
            ExitCode::from(report.exit_code())
        }
        Err(e) => {
            eprintln!("{prog}: {e}");
            ExitCode::from(2)
        }
    }
}

/// Parse with clap; a usage error is printed as `PROG: error: ...` and
/// exits 2, --help and --version print to stdout and exit 0.
pub fn parse_or_exit<P: clap::Parser>(prog: &str) -> P {
    match P::try_parse() {
        Ok(p) => p,
        Err(e) => {
            use clap::error::ErrorKind;
            match e.kind() {
                ErrorKind::DisplayHelp
                | ErrorKind::DisplayVersion
                | ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand => {
                    // clap's own exit would drop a failed write and say 0.
                    if let Err(w) = e.print().and_then(|_| std::io::stdout().flush()) {
                        crate::stdio::stdout_failed(&w);
                    }
                    std::process::exit(e.exit_code());
                }
                _ => {
                    let msg = e.render().to_string();
                    eprint!("{prog}: {msg}");
                    std::process::exit(2);
                }
            }
        }
    }
}
