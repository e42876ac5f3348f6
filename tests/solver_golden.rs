//! The solver against the original's outputs: for golden cases 1, 2 and 8
//! the `steps/` run (30 steps, a frame after every step) is repeated with the
//! built programs in a fresh folder, as a user runs them: OUR generator
//! `sphysicsgen2d` with stdin from `caseN/steps/case.txt` (beside copies of
//! the case's extra input files), then `sphysics2d` there. Every file the
//! original wrote (PART_0001..PART_0030, EPART, DT, ENERGY, RESTART,
//! Floating_Bodies.RESTART, MovingBodyHistory.out, sph.out and the screen
//! output, CPU-time lines masked), and the generator's INDAT and matlabin,
//! must match byte for byte.

mod common;

use std::path::Path;

/// Every output of a steps/ run that must have been compared.
const STEPS_OUTPUTS: [&str; 10] = [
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
];

/// A case folder for `caseN/steps`, made by our generator.
fn make_steps_case(case: &Path, tag: &str) -> std::path::PathBuf {
    common::generate_file(case, &case.join("steps/case.txt"), tag)
}

fn check_steps(n: u32) {
    let Some(case) = common::golden_case(n) else {
        return;
    };
    let what = format!("case{} steps", n);
    let d = make_steps_case(&case, &format!("steps-case{}", n));
    common::run_solver(&d);
    let report =
        common::assert_same_dirs(&case.join("steps"), &d, &common::solver_options(), &what);
    let frames = report
        .files
        .iter()
        .filter(|f| f.name.starts_with("PART_"))
        .count();
    assert_eq!(frames, 30, "{}: expected 30 frames", what);
    common::assert_compared(&report, &STEPS_OUTPUTS, &what);
    common::cleanup(&d);
}

#[test]
fn case1_steps_byte_identical() {
    check_steps(1);
}

#[test]
fn case2_steps_byte_identical() {
    check_steps(2);
}

#[test]
fn case8_steps_byte_identical() {
    check_steps(8);
}

#[test]
fn case1_two_runs_identical() {
    let Some(case) = common::golden_case(1) else {
        return;
    };
    let a = make_steps_case(&case, "det-a");
    let b = make_steps_case(&case, "det-b");
    common::run_solver(&a);
    common::run_solver(&b);
    let report = common::assert_same_dirs(&a, &b, &common::solver_options(), "two runs");
    assert!(
        report.files.len() > 35,
        "too few files compared:\n{}",
        report
    );
    common::cleanup(&a);
    common::cleanup(&b);
}
