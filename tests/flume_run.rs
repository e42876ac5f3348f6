//! The recorded coarse flume run (`golden/flume_coarse/`): the description
//! is built with `sphysics flume build`, every file the builder writes is
//! compared with `expected/`, the built case is run by `sphysics2d` and every
//! file the run writes (frames, EPART, DT, ENERGY, the probe series
//! gauges.csv and pressure.csv, the screen output) is compared byte for byte
//! with `expected_run/`. The run is made twice, with one worker thread and
//! with three, so the test also holds the solver to its promise that the
//! outputs do not depend on the thread count. The probe files are also read
//! for their shape: a header `time` + the nine gauges / sixteen transducers,
//! and time stamps k/1000 written exactly.

mod common;

use std::path::{Path, PathBuf};
use std::process::Command;

const CASE: &str = "flume_coarse";
/// Frames the run writes: one at t = 0.5 s (out = 0.5; the end state at tmax
/// = 1 s is in EPART, the solver writes no frame there).
const FRAMES: usize = 1;
/// Probe rate of the description (samples per second).
const RATE: f64 = 1000.0;

fn golden() -> PathBuf {
    common::own_golden_dir().join(CASE)
}

/// A fresh folder holding the built case (`case/` beside a copy of the
/// description); the build is checked against `expected/`.
fn build(tag: &str) -> (PathBuf, PathBuf) {
    let g = golden();
    let d = common::fresh_dir(tag);
    std::fs::copy(g.join("FLUME.toml"), d.join("FLUME.toml")).unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_sphysics"))
        .args(["flume", "build", "FLUME.toml", "case"])
        .current_dir(&d)
        .output()
        .expect("run sphysics flume build");
    assert!(
        out.status.success(),
        "flume build failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let case = d.join("case");
    common::assert_same_dirs(
        &g.join("expected"),
        &case,
        &Default::default(),
        &format!("{} build", CASE),
    );
    (d, case)
}

/// Runs `sphysics2d` in `case` with `threads` workers; the screen output
/// goes to run.stdout as the recorded folders keep it.
fn run(case: &Path, threads: usize) {
    let out = Command::new(env!("CARGO_BIN_EXE_sphysics2d"))
        .current_dir(case)
        .env("SPHYSICS_THREADS", threads.to_string())
        .output()
        .expect("run sphysics2d");
    std::fs::write(case.join("run.stdout"), &out.stdout).unwrap();
    assert!(
        out.status.success(),
        "sphysics2d ({} threads) failed in {}:\n{}",
        threads,
        case.display(),
        String::from_utf8_lossy(&out.stderr)
    );
}

/// The header names and the rows of a probe series, checking that row k is
/// stamped k / RATE (as the writer prints that number, so exactly) and has a
/// value for every column.
fn probe_series(path: &Path, columns: usize) -> (Vec<String>, usize) {
    let text = String::from_utf8(common::read_maybe_gz(path)).unwrap();
    let mut lines = text.lines();
    let header: Vec<String> = lines
        .next()
        .expect("a header line")
        .split(',')
        .map(String::from)
        .collect();
    assert_eq!(header[0], "time", "{}", path.display());
    assert_eq!(
        header.len(),
        columns + 1,
        "{}: {:?}",
        path.display(),
        header
    );
    let mut rows = 0;
    for (k, l) in lines.enumerate() {
        let f: Vec<&str> = l.split(',').collect();
        let want = k as f64 / RATE;
        assert_eq!(f[0], format!("{}", want), "{} row {}", path.display(), k);
        assert_eq!(f[0].parse::<f64>().unwrap(), want);
        assert_eq!(f.len(), columns + 1, "{} row {}", path.display(), k);
        for v in &f[1..] {
            assert!(
                v.parse::<f64>().is_ok_and(f64::is_finite),
                "{} row {}: {:?}",
                path.display(),
                k,
                v
            );
        }
        rows += 1;
    }
    (header[1..].to_vec(), rows)
}

fn check(threads: usize) {
    let (d, case) = build(&format!("flume-run-{}", threads));
    run(&case, threads);
    let what = format!("{} solver, {} threads", CASE, threads);
    let report = common::assert_recorded_run(&golden(), &case, FRAMES, &what);
    common::assert_compared(&report, &["gauges.csv", "pressure.csv"], &what);
    common::cleanup(&d);
}

#[test]
fn recorded_run_with_one_thread() {
    check(1);
}

#[test]
fn recorded_run_with_three_threads() {
    check(3);
}

#[test]
fn recorded_probe_series_have_the_flume_columns_and_exact_times() {
    let run = golden().join("expected_run");
    let (gauges, n) = probe_series(&run.join("gauges.csv.gz"), 9);
    assert_eq!(gauges[0], "G1A");
    assert_eq!(gauges[8], "G3C");
    let (transducers, m) = probe_series(&run.join("pressure.csv.gz"), 16);
    assert_eq!(transducers[0], "P002");
    assert_eq!(transducers[15], "P479");
    // one row per millisecond from 0 to tmax, in both files
    assert_eq!(n, m);
    assert_eq!(n, 1001);
}

/// An interrupted flume run resumed with `--resume` (sampled paddle,
/// probes at 1000 Hz): the probe series and every other file are those of
/// the uninterrupted run. Shortened to 0.03 s with a frame every 0.01 s.
#[test]
fn resume_keeps_the_probe_series() {
    let short = |tag: &str| {
        let (d, case) = build(tag);
        let p = case.join("INDAT");
        let s = std::fs::read_to_string(&p).unwrap();
        let mut v: Vec<String> = s.lines().map(str::to_string).collect();
        v[30] = "   2.99999993E-02".into();
        v[31] = "   9.99999978E-03".into();
        std::fs::write(&p, v.join("\n") + "\n").unwrap();
        (d, case)
    };
    let solver = |case: &Path, args: &[&str], env: &[(&str, &str)]| {
        let mut c = Command::new(env!("CARGO_BIN_EXE_sphysics2d"));
        c.args(args)
            .current_dir(case)
            .env_remove("SPHYSICS_THREADS");
        for (k, v) in env {
            c.env(k, v);
        }
        let o = c.output().unwrap();
        (
            o.status.code(),
            String::from_utf8_lossy(&o.stderr).into_owned(),
        )
    };
    let (d_full, full) = short("flume-resume-full");
    let (st, e) = solver(&full, &["-q", "--threads", "1"], &[]);
    assert_eq!(st, Some(0), "{}", e);
    let (d_cut, cut) = short("flume-resume-cut");
    let (st, e) = solver(
        &cut,
        &["-q", "--threads", "1"],
        &[("SPHYSICS_INTERRUPT_AFTER_STEP", "40")],
    );
    assert_eq!(st, Some(130), "{}", e);
    let (st, e) = solver(&cut, &["-q", "--threads", "2", "--resume"], &[]);
    assert_eq!(st, Some(0), "{}", e);
    let what = "flume run interrupted after step 40 and resumed";
    let report = common::assert_same_dirs(&full, &cut, &Default::default(), what);
    common::assert_compared(
        &report,
        &["gauges.csv", "pressure.csv", "DT", "ENERGY"],
        what,
    );
    let (_, rows) = probe_series(&cut.join("gauges.csv"), 9);
    assert!(rows >= 30, "{} gauge rows", rows);
    common::cleanup(&d_full);
    common::cleanup(&d_cut);
}
