//! Shared helpers for the integration tests: where the golden data is, the
//! loud skip when it is missing, and the steps every solver test repeats:
//! a case folder made by OUR generator, a solver run in it, and byte-for-byte
//! comparisons with the diff tool.
//!
//! Each test file that says `mod common;` compiles its own copy, so not every
//! helper is used everywhere.
#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::process::{Command, ExitStatus, Stdio};
use std::sync::atomic::{AtomicUsize, Ordering};

use sphysics::diff::{self, Options, Report};

/// `$SPHYSICS_GOLDEN`, default `../shared/golden` relative to the crate.
pub fn golden_dir() -> PathBuf {
    match std::env::var_os("SPHYSICS_GOLDEN") {
        Some(p) => PathBuf::from(p),
        None => PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../shared/golden"),
    }
}

/// `../shared/fortran-vectors` next to the golden folder.
pub fn vectors_dir() -> PathBuf {
    golden_dir().join("../fortran-vectors")
}

/// The project's own example cases, `golden/` in the repository.
pub fn own_golden_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("golden")
}

/// Returns the folder if it exists; otherwise skips loudly (returns None), or
/// panics when `SPHYSICS_GOLDEN_REQUIRED=1`.
pub fn require(p: PathBuf) -> Option<PathBuf> {
    if p.exists() {
        return Some(p);
    }
    let msg = format!(
        "golden data not found at {} (set SPHYSICS_GOLDEN to the folder of the original's outputs)",
        p.display()
    );
    if std::env::var("SPHYSICS_GOLDEN_REQUIRED").as_deref() == Ok("1") {
        panic!("{}", msg);
    }
    skipped(&msg);
    None
}

/// Reports a skipped test on the terminal even though libtest captures the
/// output of passing tests: `eprintln!` would be captured and never shown,
/// so the line is written to the process's stderr directly (libtest only
/// captures the print macros). libtest still counts the test as passed:
/// the `SKIPPED` lines, and the `golden_data` test's banner, are what
/// show a run without `../shared`.
pub fn skipped(msg: &str) {
    use std::io::Write;
    let name = std::thread::current().name().unwrap_or("?").to_string();
    // One write of the whole line (stderr is unbuffered: a writeln! would
    // be several, interleaved with libtest's lines from other threads), on
    // a line of its own.
    let line =
        format!("\nSKIPPED {name}: {msg} (SPHYSICS_GOLDEN_REQUIRED=1 makes this a failure)\n");
    let _ = std::io::stderr().write_all(line.as_bytes());
}

/// `$SPHYSICS_GOLDEN/caseN`, through [`require`].
pub fn golden_case(n: u32) -> Option<PathBuf> {
    require(golden_dir().join(format!("case{}", n)))
}

/// Read a file, transparently gunzipping `.gz`.
pub fn read_maybe_gz(p: &Path) -> Vec<u8> {
    use std::io::Read;
    let raw = std::fs::read(p).unwrap_or_else(|e| panic!("{}: {}", p.display(), e));
    if p.extension().is_some_and(|e| e == "gz") {
        let mut out = Vec::new();
        flate2::read::MultiGzDecoder::new(&raw[..])
            .read_to_end(&mut out)
            .unwrap_or_else(|e| panic!("{}: {}", p.display(), e));
        out
    } else {
        raw
    }
}

/// `name` or `name.gz` in `dir`, gunzipped; None when neither exists.
pub fn read_either(dir: &Path, name: &str) -> Option<Vec<u8>> {
    let plain = dir.join(name);
    if plain.is_file() {
        return Some(read_maybe_gz(&plain));
    }
    let gz = dir.join(format!("{}.gz", name));
    gz.is_file().then(|| read_maybe_gz(&gz))
}

static COUNTER: AtomicUsize = AtomicUsize::new(0);

/// A fresh, empty folder under the system temp dir, unique per process and
/// call (tests of one binary run in parallel threads).
pub fn fresh_dir(tag: &str) -> PathBuf {
    let n = COUNTER.fetch_add(1, Ordering::SeqCst);
    let d = std::env::temp_dir().join(format!(
        "sphysics-test-{}-{}-{}",
        tag,
        std::process::id(),
        n
    ));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// Removes a run folder once its test has passed (failures keep theirs
/// for a look; their messages name the folder). `SPHYSICS_KEEP_RUNS=1`
/// keeps every folder.
pub fn cleanup(d: &Path) {
    if std::env::var("SPHYSICS_KEEP_RUNS").as_deref() != Ok("1") {
        let _ = std::fs::remove_dir_all(d);
    }
}

/// The input files lying beside a case's `case.txt` that a run needs in
/// its folder (case7 FocusWavePaddle.dat, case4 Benchmark_4_run30.txt, an
/// own case's INI_POS_VEL): every plain file of the case folder except the
/// case file itself and the notes.
pub fn case_inputs(case_dir: &Path) -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = std::fs::read_dir(case_dir)
        .unwrap_or_else(|e| panic!("{}: {}", case_dir.display(), e))
        .map(|e| e.unwrap().path())
        .filter(|p| {
            let name = p.file_name().unwrap().to_string_lossy();
            p.is_file()
                && !matches!(name.as_ref(), "case.txt" | "timing.txt" | "SHA256SUMS")
                && !name.starts_with("README")
        })
        .collect();
    v.sort();
    v
}

fn last_lines(s: &str, n: usize) -> String {
    let v: Vec<&str> = s.lines().collect();
    v[v.len().saturating_sub(n)..].join("\n")
}

/// A fresh case folder made by OUR generator: `case_txt` (the case file's
/// bytes) is written there as `case.txt` and fed to `sphysicsgen2d` on
/// stdin, beside copies of the case's extra inputs ([`case_inputs`] of
/// `case_dir`). The screen output goes to `gen.stdout`.
pub fn generate(case_dir: &Path, case_txt: &[u8], tag: &str) -> PathBuf {
    let d = fresh_dir(tag);
    for p in case_inputs(case_dir) {
        std::fs::copy(&p, d.join(p.file_name().unwrap())).unwrap();
    }
    generate_in(&d, case_txt, tag);
    d
}

/// Runs our generator in an existing folder (which keeps its files: a
/// restart regenerates INDAT beside the first run's outputs).
pub fn generate_in(d: &Path, case_txt: &[u8], tag: &str) {
    std::fs::write(d.join("case.txt"), case_txt).unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_sphysicsgen2d"))
        .current_dir(d)
        .stdin(Stdio::from(
            std::fs::File::open(d.join("case.txt")).unwrap(),
        ))
        .output()
        .expect("run sphysicsgen2d");
    std::fs::write(d.join("gen.stdout"), &out.stdout).unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "{}: sphysicsgen2d failed ({}) in {}:\n{}\n--- last screen lines ---\n{}",
        tag,
        out.status,
        d.display(),
        String::from_utf8_lossy(&out.stderr),
        last_lines(&stdout, 15)
    );
}

/// [`generate`] with a case file read from disk.
pub fn generate_file(case_dir: &Path, case_txt: &Path, tag: &str) -> PathBuf {
    let bytes = std::fs::read(case_txt).unwrap_or_else(|e| panic!("{}: {}", case_txt.display(), e));
    generate(case_dir, &bytes, tag)
}

/// What one solver run gave.
pub struct SolverRun {
    pub status: ExitStatus,
    pub stderr: String,
    /// Wall time of the run.
    pub seconds: f64,
}

/// Runs `sphysics2d` in `d` and returns how it ended; its screen output
/// goes to `d/run.stdout` (as the golden folders keep it).
pub fn try_run_solver(d: &Path) -> SolverRun {
    let t0 = std::time::Instant::now();
    let out = Command::new(env!("CARGO_BIN_EXE_sphysics2d"))
        .current_dir(d)
        .output()
        .expect("run sphysics2d");
    let seconds = t0.elapsed().as_secs_f64();
    std::fs::write(d.join("run.stdout"), &out.stdout).unwrap();
    SolverRun {
        status: out.status,
        stderr: String::from_utf8_lossy(&out.stderr).into_owned(),
        seconds,
    }
}

/// Runs `sphysics2d` in `d`, which must succeed.
pub fn run_solver(d: &Path) -> SolverRun {
    let r = try_run_solver(d);
    assert!(
        r.status.success(),
        "sphysics2d failed in {} ({}):\n{}",
        d.display(),
        r.status,
        r.stderr
    );
    r
}

/// Runs the solver in `d`, which must succeed (`what` names the run in the
/// failure message).
pub fn run_solver_named(d: &Path, what: &str) -> SolverRun {
    let r = try_run_solver(d);
    assert!(
        r.status.success(),
        "{}: sphysics2d failed in {} ({}):\n{}",
        what,
        d.display(),
        r.status,
        r.stderr
    );
    r
}

/// The comparison options for a solver run folder against a golden one:
/// every output, screen output included, CPU-time lines masked.
pub fn solver_options() -> Options {
    Options {
        include_stdout: true,
        ..Default::default()
    }
}

/// Compares folder `got` with the reference `want` (every file of `want`
/// except the diff tool's default skip list and `opts.ignore`; `.gz` and
/// plain names pair) and panics with the diff tool's report, naming
/// `what`, unless every compared file is byte-identical.
pub fn assert_same_dirs(want: &Path, got: &Path, opts: &Options, what: &str) -> Report {
    let report = diff::compare_dirs(want, got, opts)
        .unwrap_or_else(|e| panic!("{}: cannot compare: {}", what, e));
    assert!(
        !report.files.is_empty(),
        "{}: nothing was compared in {}",
        what,
        want.display()
    );
    assert!(
        report.is_identical(),
        "{}: differs from {} (run left in {}):\n{}",
        what,
        want.display(),
        got.display(),
        report
    );
    report
}

/// Asserts that `names` were among the files a report compared.
/// The solver run in `d` of the own recorded case `case` (a folder of
/// `golden/`) against its `expected_run/`: every recorded file byte for byte
/// (CPU times masked), the run's main outputs among them, `frames` frames,
/// and nothing the solver wrote left unrecorded (beyond `expected_run/` the
/// folder may only hold the case's inputs and the generator's files).
pub fn assert_recorded_run(case: &Path, d: &Path, frames: usize, what: &str) -> Report {
    let expected_run = case.join("expected_run");
    assert!(
        expected_run.is_dir(),
        "{}: no expected_run/ (see golden/README.md)",
        what
    );
    let report = assert_same_dirs(&expected_run, d, &solver_options(), what);
    assert_compared(
        &report,
        &[
            "EPART",
            "DT",
            "ENERGY",
            "RESTART",
            "Floating_Bodies.RESTART",
            "MovingBodyHistory.out",
            "sph.out",
            "run.stdout",
        ],
        what,
    );
    assert_eq!(frames_in(d).len(), frames, "{}: frames written", what);
    let generated: Vec<String> = std::fs::read_dir(case.join("expected"))
        .unwrap()
        .map(|e| {
            let n = e.unwrap().file_name().to_string_lossy().into_owned();
            n.trim_end_matches(".gz").to_string()
        })
        .collect();
    let inputs: Vec<String> = case_inputs(case)
        .iter()
        .map(|p| p.file_name().unwrap().to_string_lossy().into_owned())
        .collect();
    let unrecorded: Vec<&String> = report
        .only_in_b
        .iter()
        .filter(|f| {
            !generated.contains(f)
                && !inputs.contains(f)
                && !matches!(f.as_str(), "gen.stdout" | "case.txt")
        })
        .collect();
    assert!(
        unrecorded.is_empty(),
        "{}: written but not recorded in expected_run/: {:?}",
        what,
        unrecorded
    );
    report
}

pub fn assert_compared(report: &Report, names: &[&str], what: &str) {
    for n in names {
        assert!(
            report.files.iter().any(|r| r.name == *n),
            "{}: {} was not compared",
            what,
            n
        );
    }
}

/// Compares two byte strings the way the diff tool compares files named
/// `name` (by writing both into a scratch folder); Err holds its report.
pub fn compare_bytes(name: &str, want: &[u8], got: &[u8]) -> Result<(), String> {
    if want == got {
        return Ok(());
    }
    let d = fresh_dir("cmp");
    std::fs::create_dir_all(d.join("want")).unwrap();
    std::fs::create_dir_all(d.join("got")).unwrap();
    std::fs::write(d.join("want").join(name), want).unwrap();
    std::fs::write(d.join("got").join(name), got).unwrap();
    let r = diff::compare_files(&d.join("want").join(name), &d.join("got").join(name));
    let _ = std::fs::remove_dir_all(&d);
    Err(r.to_string())
}

/// The first `n` lines of `text` (each with its line end).
pub fn first_lines(text: &[u8], n: usize) -> &[u8] {
    let mut end = 0;
    for _ in 0..n {
        match text[end..].iter().position(|&b| b == b'\n') {
            Some(k) => end += k + 1,
            None => return text,
        }
    }
    &text[..end]
}

/// Number of lines (line ends) of `text`.
pub fn line_count(text: &[u8]) -> usize {
    text.iter().filter(|&&b| b == b'\n').count()
}

/// `case_txt` with the value field (the text before the first blank) of
/// the line whose comment contains `marker` replaced by `value`; the rest of
/// the line and the line ends (CRLF in the golden case files) are kept.
/// Panics unless exactly one line has the marker.
pub fn set_case_value(case_txt: &[u8], marker: &str, value: &str) -> Vec<u8> {
    let text = String::from_utf8_lossy(case_txt).into_owned();
    let mut hits = 0;
    let lines: Vec<String> = text
        .split_inclusive('\n')
        .map(|l| {
            if l.contains(marker) {
                hits += 1;
                let start = l.len() - l.trim_start().len();
                let rest = &l[start..];
                let k = rest.find([' ', '\t']).unwrap_or(rest.len());
                format!("{}{}{}", &l[..start], value, &rest[k..])
            } else {
                l.to_string()
            }
        })
        .collect();
    assert_eq!(hits, 1, "case file: {} lines with {:?}", hits, marker);
    lines.concat().into_bytes()
}

/// The comment of the case-file line holding `tmax,out`.
pub const TMAX_OUT: &str = "Input the tmax and out";
/// The comment of the case-file line holding i_restartRun (the first line).
pub const RESTART_RUN: &str = "Choose Starting options";

/// The (tmax, out) text fields of a case file's `tmax and out` line.
pub fn tmax_out(case_txt: &[u8]) -> (String, String) {
    let text = String::from_utf8_lossy(case_txt);
    let line = text
        .lines()
        .find(|l| l.contains(TMAX_OUT))
        .expect("case file has a `tmax and out` line");
    let field = line.split_whitespace().next().unwrap();
    let mut it = field.split(',');
    let tmax = it.next().unwrap().to_string();
    let out = it
        .next()
        .unwrap_or_else(|| panic!("`tmax and out` line {:?} has no out", line))
        .to_string();
    (tmax, out)
}

/// Frame names PART_0001.. that exist in `d`, sorted.
pub fn frames_in(d: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(d)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n.starts_with("PART_"))
        .map(|n| n.trim_end_matches(".gz").to_string())
        .collect();
    v.sort();
    v.dedup();
    v
}

/// The frame file name of frame `k`.
pub fn frame_name(k: usize) -> String {
    format!("PART_{:04}", k)
}

/// Lowercase hex SHA-256 of `data`.
pub fn sha256_hex(data: &[u8]) -> String {
    use sha2::{Digest, Sha256};
    Sha256::digest(data)
        .iter()
        .map(|b| format!("{:02x}", b))
        .collect()
}

/// The (hash, file name) pairs of a `sha256sum`-style SHA256SUMS file.
pub fn read_sha256sums(p: &Path) -> Vec<(String, String)> {
    let text = std::fs::read_to_string(p).unwrap_or_else(|e| panic!("{}: {}", p.display(), e));
    text.lines()
        .filter(|l| !l.trim().is_empty())
        .map(|l| {
            let mut it = l.split_whitespace();
            let h = it.next().unwrap().to_string();
            let name = it
                .next()
                .unwrap_or_else(|| panic!("{}: bad line {:?}", p.display(), l))
                .trim_start_matches('*')
                .to_string();
            (h, name)
        })
        .collect()
}

/// Checks every file listed in a SHA256SUMS file against the file of the
/// same name in `d`; returns the mismatches and missing files.
pub fn check_sha256sums(sums: &Path, d: &Path) -> (usize, Vec<String>) {
    let list = read_sha256sums(sums);
    let mut bad = Vec::new();
    for (h, name) in &list {
        match std::fs::read(d.join(name)) {
            Ok(data) => {
                let got = sha256_hex(&data);
                if &got != h {
                    bad.push(format!("{}: sha256 {} (want {})", name, got, h));
                }
            }
            Err(e) => bad.push(format!("{}: {}", name, e)),
        }
    }
    (list.len(), bad)
}

/// A still tank, our own small case in the case-file format of golden/: a
/// 0.6 m square tank with water to 0.40 m on a simple cubic lattice of
/// 0.02 m (dynamic boundary particles, Wendland kernel, predictor-corrector,
/// Shepard filter), 0.6 s with a frame every 0.1 s (tests/probes.rs,
/// tests/fast_still_water.rs).
pub const STILL_TANK: &str = "\
0                  run type: 0 new run
5                  smoothing kernel: 5 Wendland quintic
1                  time integration: 1 predictor-corrector
1                  density filter: 1 Shepard
30                 apply the density filter every this many steps
0                  kernel correction: 0 off
1                  viscosity model: 1 artificial
0.2                artificial viscosity coefficient alpha
0                  write vorticity frames: 0 no
1                  equation of state: 1 Tait
0.4                still-water depth used to scale the sound speed
10                 sound speed as a multiple of the fastest expected flow speed
2                  wall treatment: 2 dynamic boundary particles
1                  correct the dynamic boundary particles every this many steps (1 = no correction)
1                  domain shape: 1 box
1                  fluid lattice: 1 simple cubic
0.6,0.6            tank length and height (m)
0.02,0.02          particle spacing in x and z (m)
0                  floor slope (degrees)
0,0,0              periodic in x, y, z: 0 no
0                  add an inner wall: 0 no
0                  add an obstacle: 0 no
0                  add a wavemaker: 0 no
0                  add a gate: 0 no
0                  add a floating body: 0 no
2                  fluid fill: 2 a block of particles on the lattice
0                  hydrostatic correction of boundary pressure: 0 no
0.02,0.58          water block: x from, x to (m)
0.02,0.39          water block: z from, z to (m)
0                  fill another region: 0 no
0.6,0.1            end time and output interval (s)
0.                 time of the first output (s)
0.0005,1.0,-1.0    detailed output: interval, start, end (s)
0.0001,1           first time step (s), variable time step: 1 yes
0.2                Courant number
0.92               smoothing length as a multiple of the particle diagonal
0                  Riemann solver: 0 none
1                  compiler line of the original (read and ignored by this port)
1                  position precision: 1 single
";
