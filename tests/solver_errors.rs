//! Bad input to the solver: a clear message naming the file (and line),
//! exit status 1, never a panic.

mod common;

use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::atomic::{AtomicUsize, Ordering};

static COUNTER: AtomicUsize = AtomicUsize::new(0);

fn fresh_dir(tag: &str) -> PathBuf {
    let n = COUNTER.fetch_add(1, Ordering::SeqCst);
    let d = std::env::temp_dir().join(format!(
        "sphysics-solver-errors-{}-{}-{}",
        tag,
        std::process::id(),
        n
    ));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// The case1 inputs (golden generator outputs, steps INDAT, PRECISION 4).
fn case1(tag: &str) -> Option<PathBuf> {
    let case = common::require(common::golden_dir().join("case1"))?;
    let d = fresh_dir(tag);
    for f in [
        "IPART",
        "obstacle",
        "wavemaker",
        "gate",
        "Tsunami_Landslide.txt",
        "Floating_Bodies.txt",
    ] {
        std::fs::copy(case.join("gen").join(f), d.join(f)).unwrap();
    }
    std::fs::copy(case.join("steps/INDAT"), d.join("INDAT")).unwrap();
    std::fs::write(d.join("PRECISION"), "4  single\n").unwrap();
    Some(d)
}

/// Run and expect failure: returns stderr.
fn fails(d: &Path, args: &[&str]) -> String {
    let out = Command::new(env!("CARGO_BIN_EXE_sphysics2d"))
        .args(args)
        .current_dir(d)
        .output()
        .expect("run sphysics2d");
    let err = String::from_utf8_lossy(&out.stderr).into_owned();
    assert_eq!(
        out.status.code(),
        Some(1),
        "expected exit 1, stderr:\n{}",
        err
    );
    assert!(!err.contains("panicked"), "panic: {}", err);
    err
}

/// Replace line `n` (1-based) of a file.
fn set_line(p: &Path, n: usize, text: &str) {
    let s = std::fs::read_to_string(p).unwrap();
    let mut v: Vec<String> = s.lines().map(|l| l.to_string()).collect();
    v[n - 1] = text.to_string();
    std::fs::write(p, v.join("\n") + "\n").unwrap();
}

#[test]
fn missing_precision() {
    let Some(d) = case1("noprec") else { return };
    std::fs::remove_file(d.join("PRECISION")).unwrap();
    let e = fails(&d, &[]);
    assert!(
        e.contains("PRECISION") && e.contains("--precision"),
        "{}",
        e
    );
}

#[test]
fn bad_precision_value() {
    let Some(d) = case1("badprec") else { return };
    std::fs::write(d.join("PRECISION"), "5 what\n").unwrap();
    let e = fails(&d, &[]);
    assert!(e.contains("PRECISION") && e.contains('5'), "{}", e);
    let e = fails(&d, &["--precision", "16"]);
    assert!(e.contains("--precision"), "{}", e);
}

#[test]
fn missing_indat() {
    let Some(d) = case1("noindat") else { return };
    std::fs::remove_file(d.join("INDAT")).unwrap();
    let e = fails(&d, &[]);
    assert!(e.contains("INDAT"), "{}", e);
}

#[test]
fn missing_ipart() {
    let Some(d) = case1("noipart") else { return };
    std::fs::remove_file(d.join("IPART")).unwrap();
    let e = fails(&d, &[]);
    assert!(e.contains("IPART"), "{}", e);
}

#[test]
fn short_ipart() {
    let Some(d) = case1("shortipart") else { return };
    let s = std::fs::read_to_string(d.join("IPART")).unwrap();
    let keep: Vec<&str> = s.lines().take(100).collect();
    std::fs::write(d.join("IPART"), keep.join("\n") + "\n").unwrap();
    let e = fails(&d, &[]);
    assert!(e.contains("IPART:101") && e.contains("5123"), "{}", e);
}

#[test]
fn non_number_in_ipart() {
    let Some(d) = case1("nonnum") else { return };
    let p = d.join("IPART");
    let s = std::fs::read_to_string(&p).unwrap();
    let line7: String = s.lines().nth(6).unwrap().to_string();
    let bad = format!("{}  0.1x345678E+01{}", &line7[..16], &line7[32..]);
    set_line(&p, 7, &bad);
    let e = fails(&d, &[]);
    assert!(
        e.contains("IPART:7") && e.contains("0.1x345678E+01"),
        "{}",
        e
    );
}

#[test]
fn non_number_in_indat() {
    let Some(d) = case1("indatnum") else { return };
    set_line(&d.join("INDAT"), 25, "   abc");
    let e = fails(&d, &[]);
    assert!(e.contains("INDAT:25") && e.contains("abc"), "{}", e);
}

#[test]
fn option_without_routine() {
    let Some(d) = case1("badkernel") else { return };
    set_line(&d.join("INDAT"), 1, "           4");
    let e = fails(&d, &[]);
    assert!(e.contains("i_kernel = 4"), "{}", e);
}

#[test]
fn option_not_ported_yet_is_an_error() {
    let Some(d) = case1("notported") else { return };
    set_line(&d.join("INDAT"), 2, "           2"); // Verlet
    let e = fails(&d, &[]);
    assert!(e.contains("INDAT") && e.contains("i_algorithm"), "{}", e);
}

#[test]
fn missing_companion_file() {
    let Some(d) = case1("nogate") else { return };
    std::fs::remove_file(d.join("gate")).unwrap();
    let e = fails(&d, &[]);
    assert!(e.contains("gate"), "{}", e);
}
