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
    // A --precision value other than 4 or 8 is a usage error: exit 2.
    let out = Command::new(env!("CARGO_BIN_EXE_sphysics2d"))
        .args(["--precision", "16"])
        .current_dir(&d)
        .output()
        .expect("run sphysics2d");
    let e = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{}", e);
    assert!(e.contains("--precision") && e.contains("16"), "{}", e);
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

/// The conservative Riemann solver with dynamic boundary particles: the
/// original's link of those routines passes mismatched arguments, so the
/// solver refuses it before any step.
#[test]
fn conservative_riemann_with_dynamic_boundary_is_refused() {
    let Some(d) = case1("vila_dbc") else { return };
    set_line(&d.join("INDAT"), 41, "           1"); // iRiemannSolver
    let e = fails(&d, &[]);
    assert!(
        e.contains("INDAT") && e.contains("iBC = 2") && e.contains("iRiemannSolver = 1"),
        "{}",
        e
    );
}

#[test]
fn missing_companion_file() {
    let Some(d) = case1("nogate") else { return };
    std::fs::remove_file(d.join("gate")).unwrap();
    let e = fails(&d, &[]);
    assert!(e.contains("gate"), "{}", e);
}

// --- The moving-object input files: the prescribed paddle motion table
// (i_paddleType = 3, named in wavemaker) and the sliding wedge's
// Benchmark_4_run30.txt. The case folders come from our generator, run on
// our own example cases (golden/ of the repository) or on a golden case file
// read from SPHYSICS_GOLDEN; the damaged file is put in only afterwards,
// because the generator checks the paddle table itself.

/// A fresh folder generated by our generator from the own example `name`.
fn own_case(name: &str, tag: &str) -> PathBuf {
    let case = common::own_golden_dir().join(name);
    let txt = std::fs::read(case.join("case.txt")).unwrap();
    common::generate(&case, &txt, tag)
}

/// After a refused input nothing may look like a finished run: no frame,
/// EPART, DT, RESTART or Floating_Bodies.RESTART, an ENERGY without any
/// record (its first one is written after the input is read), and a sph.out
/// without the end-of-run lines.
fn assert_no_run_outputs(d: &Path) {
    for e in std::fs::read_dir(d).unwrap() {
        let name = e.unwrap().file_name().to_string_lossy().into_owned();
        assert!(
            !name.starts_with("PART_") && !name.starts_with("DETPART_"),
            "{} left behind in {}",
            name,
            d.display()
        );
    }
    for f in ["EPART", "DT", "RESTART", "Floating_Bodies.RESTART"] {
        assert!(!d.join(f).exists(), "{} left behind in {}", f, d.display());
    }
    if let Ok(m) = std::fs::metadata(d.join("ENERGY")) {
        assert_eq!(m.len(), 0, "ENERGY has records in {}", d.display());
    }
    if let Ok(s) = std::fs::read_to_string(d.join("sph.out")) {
        assert!(
            !s.contains("Time of operation") && !s.lines().any(|l| l.trim() == "End"),
            "sph.out looks like a finished run in {}",
            d.display()
        );
    }
}

/// Our own case with a table-driven piston (see golden/README.md).
const PADDLE_CASE: &str = "paddle_file_rf";
const PADDLE_FILE: &str = "paddle_table.dat";
/// Our own case with a sliding wedge (11 measurements).
const WEDGE_CASE: &str = "wedge_trapezoid_dbc";
const WEDGE_FILE: &str = "Benchmark_4_run30.txt";

#[test]
fn paddle_table_non_numeric_row() {
    let d = own_case(PADDLE_CASE, "paddle-nonnum");
    set_line(&d.join(PADDLE_FILE), 7, "0.012\t0.08x29270\t0.360449");
    let e = fails(&d, &[]);
    assert!(
        e.contains(&format!("{}:7:", PADDLE_FILE)) && e.contains("'0.08x29270'"),
        "{}",
        e
    );
    assert_no_run_outputs(&d);
    common::cleanup(&d);
}

#[test]
fn paddle_table_empty() {
    let d = own_case(PADDLE_CASE, "paddle-empty");
    std::fs::write(d.join(PADDLE_FILE), "\n \r\n").unwrap();
    let e = fails(&d, &[]);
    assert!(
        e.contains(PADDLE_FILE) && e.contains("no complete") && e.contains("wavemaker"),
        "{}",
        e
    );
    assert_no_run_outputs(&d);
    common::cleanup(&d);
}

#[test]
fn paddle_table_missing() {
    let d = own_case(PADDLE_CASE, "paddle-missing");
    std::fs::remove_file(d.join(PADDLE_FILE)).unwrap();
    let e = fails(&d, &[]);
    // The name, and where it came from.
    assert!(
        e.contains(PADDLE_FILE) && e.contains("cannot open") && e.contains("wavemaker"),
        "{}",
        e
    );
    assert_no_run_outputs(&d);
    // Unlike the original's OPEN, the solver does not create the file.
    assert!(!d.join(PADDLE_FILE).exists());
    common::cleanup(&d);
}

#[test]
fn wedge_file_empty() {
    let d = own_case(WEDGE_CASE, "wedge-empty");
    std::fs::write(d.join(WEDGE_FILE), "").unwrap();
    let e = fails(&d, &[]);
    assert!(
        e.contains(WEDGE_FILE) && e.contains("empty") && e.contains("i_RBend"),
        "{}",
        e
    );
    assert_no_run_outputs(&d);
    common::cleanup(&d);
}

#[test]
fn wedge_file_blank_lines_only() {
    let d = own_case(WEDGE_CASE, "wedge-blank");
    std::fs::write(d.join(WEDGE_FILE), "\n  \r\n\n").unwrap();
    let e = fails(&d, &[]);
    assert!(e.contains(WEDGE_FILE) && e.contains("empty"), "{}", e);
    assert_no_run_outputs(&d);
    common::cleanup(&d);
}

#[test]
fn wedge_file_missing() {
    let d = own_case(WEDGE_CASE, "wedge-missing");
    std::fs::remove_file(d.join(WEDGE_FILE)).unwrap();
    let e = fails(&d, &[]);
    assert!(
        e.contains(WEDGE_FILE) && e.contains("cannot open") && e.contains("iopt_RaichlenWedge"),
        "{}",
        e
    );
    assert_no_run_outputs(&d);
    common::cleanup(&d);
}

#[test]
fn wedge_file_shorter_than_its_count() {
    let d = own_case(WEDGE_CASE, "wedge-short");
    let p = d.join(WEDGE_FILE);
    let s = std::fs::read_to_string(&p).unwrap();
    // The count line and 5 of the 11 measurements.
    let keep: Vec<&str> = s.lines().take(6).collect();
    std::fs::write(&p, keep.join("\n") + "\n").unwrap();
    let e = fails(&d, &[]);
    assert!(
        e.contains(&format!("{}:7:", WEDGE_FILE))
            && e.contains("i_RBend = 11")
            && e.contains("ends after 5"),
        "{}",
        e
    );
    assert_no_run_outputs(&d);
    common::cleanup(&d);
}

/// A wedge file converted to CRLF twice (CR CR LF, what `unix2dos` or
/// `sed 's/$/\r/'` make of a CRLF file) reads as the plain one: the short
/// file is found short at the same line, not refused on its first value.
#[test]
fn wedge_file_with_doubled_cr_reads() {
    let d = own_case(WEDGE_CASE, "wedge-crcrlf");
    let p = d.join(WEDGE_FILE);
    let s = std::fs::read_to_string(&p).unwrap();
    let keep: Vec<&str> = s.lines().take(6).collect();
    std::fs::write(&p, keep.join("\r\r\n") + "\r\r\n").unwrap();
    let e = fails(&d, &[]);
    assert!(
        e.contains(&format!("{}:7:", WEDGE_FILE))
            && e.contains("i_RBend = 11")
            && e.contains("ends after 5"),
        "{}",
        e
    );
    assert_no_run_outputs(&d);
    common::cleanup(&d);
}

/// A control character in a bad value is shown as an escape, not printed.
#[test]
fn bad_value_shows_control_characters_escaped() {
    let d = own_case(WEDGE_CASE, "wedge-escape");
    set_line(&d.join(WEDGE_FILE), 4, "0.010 1.25\u{1b}[2J");
    let e = fails(&d, &[]);
    assert!(
        e.contains(&format!("{}:4:", WEDGE_FILE)) && e.contains("'1.25\\u{1b}[2J'"),
        "{}",
        e
    );
    assert!(!e.contains('\u{1b}'), "{:?}", e);
    common::cleanup(&d);
}

#[test]
fn wedge_file_huge_count_is_a_short_file() {
    // A wrong count must not make the solver reserve memory for it.
    let d = own_case(WEDGE_CASE, "wedge-huge");
    set_line(&d.join(WEDGE_FILE), 1, "2000000000");
    let e = fails(&d, &[]);
    assert!(
        e.contains("i_RBend = 2000000000") && e.contains("ends after 11"),
        "{}",
        e
    );
    assert_no_run_outputs(&d);
    common::cleanup(&d);
}

#[test]
fn wavemaker_huge_nfreq_is_a_short_file() {
    // Nfreq (line 12 of the wavemaker file) counts the sinusoid records that
    // follow; a wrong, huge count ends at the end of the file with its line,
    // instead of reserving memory for the tables.
    let d = own_case(PADDLE_CASE, "nfreq-huge");
    set_line(&d.join("wavemaker"), 12, "  2000000000");
    let e = fails(&d, &[]);
    assert!(
        e.contains("wavemaker:17") && e.contains("end of file") && e.contains("A_wavemaker"),
        "{}",
        e
    );
    assert_no_run_outputs(&d);
    common::cleanup(&d);
}

#[test]
fn wedge_file_non_numeric_measurement() {
    let d = own_case(WEDGE_CASE, "wedge-nonnum");
    set_line(&d.join(WEDGE_FILE), 4, "0.010 1.25e-4cm");
    let e = fails(&d, &[]);
    assert!(
        e.contains(&format!("{}:4:", WEDGE_FILE)) && e.contains("'1.25e-4cm'"),
        "{}",
        e
    );
    assert_no_run_outputs(&d);
    common::cleanup(&d);
}

/// The same short-file check on the golden case4 (the benchmark's own
/// 601 measurements, cut to 100), generated by our generator from the golden
/// case file.
#[test]
fn golden_case4_wedge_file_cut_short() {
    let Some(case) = common::golden_case(4) else {
        return;
    };
    let txt = std::fs::read(case.join("steps/case.txt")).unwrap();
    let d = common::generate(&case, &txt, "case4-wedge-short");
    let p = d.join(WEDGE_FILE);
    let s = std::fs::read_to_string(&p).unwrap();
    let keep: Vec<&str> = s.lines().take(101).collect();
    std::fs::write(&p, keep.join("\n") + "\n").unwrap();
    let e = fails(&d, &[]);
    assert!(
        e.contains(&format!("{}:102:", WEDGE_FILE))
            && e.contains("i_RBend = 601")
            && e.contains("ends after 100"),
        "{}",
        e
    );
    assert_no_run_outputs(&d);
    common::cleanup(&d);
}
