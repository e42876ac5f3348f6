//! The repulsive-force cases against the original's outputs: golden case3
//! (symplectic, cubic spline, laminar + SPS, piston-flap paddle, double
//! precision) and case4 (predictor-corrector, quadratic kernel, laminar +
//! SPS, sliding Raichlen wedge from Benchmark_4_run30.txt, double
//! precision), both with Shepard filtering every 30 steps; case6 and case7,
//! the conservative formulation with the Vila Riemann solver (symplectic,
//! MUSCL reconstruction with the beta-MinMod limiter, laminar viscosity,
//! double precision): case6 with three floating boxes and a piston-flap
//! paddle (quadratic kernel), case7 with the prescribed piston motion of
//! FocusWavePaddle.dat and a trapezoid obstacle (cubic spline).
//!
//! Each run starts from the case file alone: the built generator writes the
//! case folder from `caseN/steps/case.txt` (with the extra input files that
//! lie beside `caseN/case.txt`), the built solver runs there, and every file
//! the original wrote in `caseN/steps/` must match byte for byte (PART_0001..
//! PART_0030, EPART, DT, ENERGY, RESTART, Floating_Bodies.RESTART,
//! MovingBodyHistory.out, sph.out and the screen output with the CPU-time
//! lines masked, and the generator's INDAT and matlabin).

mod common;

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::sync::atomic::{AtomicUsize, Ordering};

static COUNTER: AtomicUsize = AtomicUsize::new(0);

/// A fresh, empty folder under the system temp dir.
fn fresh_dir(tag: &str) -> PathBuf {
    let n = COUNTER.fetch_add(1, Ordering::SeqCst);
    let d = std::env::temp_dir().join(format!(
        "sphysics-solver-rf-{}-{}-{}",
        tag,
        std::process::id(),
        n
    ));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// Run the generator on `case_txt` in a fresh folder holding `extras`.
fn generate(case_txt: &Path, extras: &[PathBuf], tag: &str) -> PathBuf {
    let d = fresh_dir(tag);
    std::fs::copy(case_txt, d.join("case.txt")).unwrap();
    for e in extras {
        std::fs::copy(e, d.join(e.file_name().unwrap())).unwrap();
    }
    let input = std::fs::File::open(d.join("case.txt")).unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_sphysicsgen2d"))
        .current_dir(&d)
        .stdin(Stdio::from(input))
        .output()
        .expect("run sphysicsgen2d");
    std::fs::write(d.join("gen.stdout"), &out.stdout).unwrap();
    assert!(
        out.status.success(),
        "sphysicsgen2d failed in {} ({}):\n{}",
        d.display(),
        out.status,
        String::from_utf8_lossy(&out.stderr)
    );
    d
}

/// Run sphysics2d in `d` with `args`; screen output to `d/run.stdout`.
/// Returns (success, stderr).
fn solve(d: &Path, args: &[&str]) -> (bool, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_sphysics2d"))
        .args(args)
        .current_dir(d)
        .output()
        .expect("run sphysics2d");
    std::fs::write(d.join("run.stdout"), &out.stdout).unwrap();
    let err = String::from_utf8_lossy(&out.stderr).into_owned();
    assert!(!err.contains("panicked"), "sphysics2d panicked: {}", err);
    (out.status.success(), err)
}

fn run_solver(d: &Path) {
    let (ok, err) = solve(d, &[]);
    assert!(ok, "sphysics2d failed in {}:\n{}", d.display(), err);
}

/// Generate and run golden case `n`'s steps/ case file, then compare.
fn check_steps(n: u32) {
    let Some(case) = common::require(common::golden_dir().join(format!("case{}", n))) else {
        return;
    };
    let extras: Vec<PathBuf> = std::fs::read_dir(&case)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| {
            let name = p.file_name().unwrap().to_string_lossy();
            p.is_file() && name != "case.txt" && (name.ends_with(".txt") || name.ends_with(".dat"))
        })
        .collect();
    let want = case.join("steps");
    let d = generate(&want.join("case.txt"), &extras, &format!("case{}", n));
    run_solver(&d);
    let opts = sphysics::diff::Options {
        include_stdout: true,
        ..Default::default()
    };
    let report = sphysics::diff::compare_dirs(&want, &d, &opts).unwrap();
    assert!(
        report.is_identical(),
        "case{} steps differ from the original:\n{}",
        n,
        report
    );
    let frames = report
        .files
        .iter()
        .filter(|f| f.name.starts_with("PART_"))
        .count();
    assert_eq!(frames, 30, "case{}: expected 30 frames compared", n);
    for f in [
        "EPART",
        "DT",
        "ENERGY",
        "RESTART",
        "Floating_Bodies.RESTART",
        "MovingBodyHistory.out",
        "sph.out",
        "run.stdout",
        "INDAT",
        "matlabin",
    ] {
        assert!(
            report.files.iter().any(|r| r.name == f),
            "case{}: {} was not compared",
            n,
            f
        );
    }
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn case3_steps_byte_identical() {
    check_steps(3);
}

#[test]
fn case4_steps_byte_identical() {
    check_steps(4);
}

#[test]
fn case6_steps_byte_identical() {
    check_steps(6);
}

#[test]
fn case7_steps_byte_identical() {
    check_steps(7);
}
