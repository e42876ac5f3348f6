//! The solver against the original's outputs: for golden cases 1, 2 and 8
//! the `steps/` run (30 steps, a frame after every step) is repeated with the
//! built `sphysics2d` in a fresh folder, and every file the original wrote
//! (PART_0001..PART_0030, EPART, DT, ENERGY, RESTART, Floating_Bodies.RESTART,
//! MovingBodyHistory.out, sph.out and the screen output, CPU-time lines
//! masked) must match byte for byte.
//!
//! The case folder is made from the golden generator outputs (`caseN/gen/`:
//! IPART and the companion files), `caseN/steps/INDAT`, the extra input
//! files beside `caseN/case.txt`, and a `PRECISION` file with the kind of
//! `caseN/gen/precision.txt`.

mod common;

use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::atomic::{AtomicUsize, Ordering};

static COUNTER: AtomicUsize = AtomicUsize::new(0);

/// A fresh, empty folder under the system temp dir.
fn fresh_dir(tag: &str) -> PathBuf {
    let n = COUNTER.fetch_add(1, Ordering::SeqCst);
    let d = std::env::temp_dir().join(format!(
        "sphysics-solver-golden-{}-{}-{}",
        tag,
        std::process::id(),
        n
    ));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// kind_XZ from `gen/precision.txt` ("kind_XZ = 4").
fn kind_of(case: &Path) -> i32 {
    let t = std::fs::read_to_string(case.join("gen/precision.txt")).unwrap();
    let p = t.find("kind_XZ = ").expect("kind_XZ in precision.txt");
    t[p + 10..p + 11].parse().unwrap()
}

/// A case folder for `caseN/<which>` (steps or run).
pub fn make_case(case: &Path, which: &str, tag: &str) -> PathBuf {
    let d = fresh_dir(tag);
    for f in [
        "IPART",
        "obstacle",
        "wavemaker",
        "gate",
        "Tsunami_Landslide.txt",
        "Floating_Bodies.txt",
        "NORMALS.init",
    ] {
        let p = case.join("gen").join(f);
        if p.exists() {
            std::fs::copy(&p, d.join(f)).unwrap();
        }
    }
    for e in std::fs::read_dir(case).unwrap() {
        let p = e.unwrap().path();
        let name = p.file_name().unwrap().to_string_lossy().into_owned();
        if p.is_file() && name != "case.txt" && (name.ends_with(".dat") || name.ends_with(".txt")) {
            std::fs::copy(&p, d.join(&name)).unwrap();
        }
    }
    std::fs::copy(case.join(which).join("INDAT"), d.join("INDAT")).unwrap();
    std::fs::write(
        d.join("PRECISION"),
        format!(
            "{}  kind_XZ (from the golden precision.txt)\n",
            kind_of(case)
        ),
    )
    .unwrap();
    d
}

/// Run sphysics2d in `d`; its screen output goes to `d/run.stdout`.
pub fn run_solver(d: &Path) {
    let out = Command::new(env!("CARGO_BIN_EXE_sphysics2d"))
        .current_dir(d)
        .output()
        .expect("run sphysics2d");
    std::fs::write(d.join("run.stdout"), &out.stdout).unwrap();
    assert!(
        out.status.success(),
        "sphysics2d failed in {} ({}):\n{}",
        d.display(),
        out.status,
        String::from_utf8_lossy(&out.stderr)
    );
}

fn options() -> sphysics::diff::Options {
    sphysics::diff::Options {
        // Generator outputs, not solver outputs.
        ignore: vec!["matlabin".into(), "INDAT".into()],
        include_stdout: true,
        ..Default::default()
    }
}

fn check_steps(n: u32) {
    let Some(case) = common::require(common::golden_dir().join(format!("case{}", n))) else {
        return;
    };
    let d = make_case(&case, "steps", &format!("case{}", n));
    run_solver(&d);
    let want = case.join("steps");
    let report = sphysics::diff::compare_dirs(&want, &d, &options()).unwrap();
    assert!(
        report.is_identical(),
        "case{} steps differ from the original:\n{}",
        n,
        report
    );
    // Every frame and file of the original was compared.
    let frames = report
        .files
        .iter()
        .filter(|f| f.name.starts_with("PART_"))
        .count();
    assert_eq!(frames, 30, "case{}: expected 30 frames", n);
    for f in [
        "EPART",
        "DT",
        "ENERGY",
        "RESTART",
        "Floating_Bodies.RESTART",
        "MovingBodyHistory.out",
        "sph.out",
        "run.stdout",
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
    let Some(case) = common::require(common::golden_dir().join("case1")) else {
        return;
    };
    let a = make_case(&case, "steps", "det-a");
    let b = make_case(&case, "steps", "det-b");
    run_solver(&a);
    run_solver(&b);
    let opts = sphysics::diff::Options {
        include_stdout: true,
        ..Default::default()
    };
    let report = sphysics::diff::compare_dirs(&a, &b, &opts).unwrap();
    assert!(report.is_identical(), "two runs differ:\n{}", report);
    assert!(
        report.files.len() > 35,
        "too few files compared:\n{}",
        report
    );
    let _ = std::fs::remove_dir_all(&a);
    let _ = std::fs::remove_dir_all(&b);
}
