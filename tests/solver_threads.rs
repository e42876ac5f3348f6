//! The faithful mode on threads: the same bytes at any thread count. For
//! golden cases 1 (dynamic boundary, MLS filter), 3 (repulsive-force walls,
//! SPS, Shepard filter), 6 (conservative Riemann solver with floating
//! bodies) and 7 (conservative Riemann solver, paddle table), the 30-step
//! `steps/` case is made by our generator twice and run with
//! `sphysics2d --threads 1` and `--threads 8`; every output file of the two
//! folders must match byte for byte (sph.out and the screen output with
//! their CPU-time lines masked), and the 8-thread run must match the
//! original's outputs too.

mod common;

use std::path::Path;
use std::process::Command;

/// Runs `sphysics2d --threads n` in `d` (screen output to run.stdout).
fn run_threads(d: &Path, n: usize) {
    let out = Command::new(env!("CARGO_BIN_EXE_sphysics2d"))
        .args(["--threads", &n.to_string()])
        .env_remove("SPHYSICS_THREADS")
        .current_dir(d)
        .output()
        .expect("run sphysics2d");
    std::fs::write(d.join("run.stdout"), &out.stdout).unwrap();
    assert!(
        out.status.success(),
        "sphysics2d --threads {} failed in {}:\n{}",
        n,
        d.display(),
        String::from_utf8_lossy(&out.stderr)
    );
}

fn check(n: u32) {
    let Some(case) = common::golden_case(n) else {
        return;
    };
    let txt = case.join("steps/case.txt");
    let one = common::generate_file(&case, &txt, &format!("threads1-case{}", n));
    let eight = common::generate_file(&case, &txt, &format!("threads8-case{}", n));
    run_threads(&one, 1);
    run_threads(&eight, 8);
    let what = format!("case{} steps, 1 thread against 8", n);
    let report = common::assert_same_dirs(&one, &eight, &common::solver_options(), &what);
    let frames = report
        .files
        .iter()
        .filter(|f| f.name.starts_with("PART_"))
        .count();
    assert_eq!(frames, 30, "{}: expected 30 frames compared", what);
    common::assert_compared(
        &report,
        &["EPART", "DT", "ENERGY", "RESTART", "sph.out", "run.stdout"],
        &what,
    );
    let what = format!("case{} steps at 8 threads against the original", n);
    common::assert_same_dirs(
        &case.join("steps"),
        &eight,
        &common::solver_options(),
        &what,
    );
    common::cleanup(&one);
    common::cleanup(&eight);
}

#[test]
fn case1_threads_1_and_8_identical() {
    check(1);
}

#[test]
fn case3_threads_1_and_8_identical() {
    check(3);
}

#[test]
fn case6_threads_1_and_8_identical() {
    check(6);
}

#[test]
fn case7_threads_1_and_8_identical() {
    check(7);
}
