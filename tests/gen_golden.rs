//! The generator against the original's outputs: for each golden case the
//! built `sphysicsgen2d` runs on `caseN/case.txt` (stdin, as users run it)
//! in a fresh folder holding the case's extra input files, and every file
//! the original wrote (`caseN/gen/`, except its screen output and the notes
//! on SPHYSICS.mak and the precision include) must match byte for byte.
//! The `PRECISION` record must carry the kind of `caseN/gen/precision.txt`,
//! and the generator run on `caseN/steps/case.txt` must give that folder's
//! INDAT and matlabin.

mod common;

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::sync::atomic::{AtomicUsize, Ordering};

/// Files of `gen/` that are notes about the original's build, not outputs
/// of this port.
const NOT_COMPARED: [&str; 3] = ["gen.stdout", "routines.txt", "precision.txt"];

static COUNTER: AtomicUsize = AtomicUsize::new(0);

/// A fresh, empty folder under the system temp dir.
fn fresh_dir(tag: &str) -> PathBuf {
    let n = COUNTER.fetch_add(1, Ordering::SeqCst);
    let d = std::env::temp_dir().join(format!(
        "sphysics-gen-golden-{}-{}-{}",
        tag,
        std::process::id(),
        n
    ));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// Copy `case_txt` and the extra inputs lying beside the case's case.txt
/// (`*.dat`, `*.txt` other than case.txt) into a fresh folder and run the
/// generator there. Returns the folder and the screen output.
fn run_generator(tag: &str, case_dir: &Path, case_txt: &Path) -> (PathBuf, String) {
    let d = fresh_dir(tag);
    for e in std::fs::read_dir(case_dir).unwrap() {
        let p = e.unwrap().path();
        let name = p.file_name().unwrap().to_string_lossy().into_owned();
        if p.is_file() && name != "case.txt" && (name.ends_with(".dat") || name.ends_with(".txt")) {
            std::fs::copy(&p, d.join(&name)).unwrap();
        }
    }
    std::fs::copy(case_txt, d.join("case.txt")).unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_sphysicsgen2d"))
        .current_dir(&d)
        .stdin(Stdio::from(std::fs::File::open(case_txt).unwrap()))
        .output()
        .expect("run sphysicsgen2d");
    let stdout = String::from_utf8_lossy(&out.stdout).into_owned();
    assert!(
        out.status.success(),
        "{}: sphysicsgen2d failed ({}):\n{}\n--- last screen lines ---\n{}",
        tag,
        out.status,
        String::from_utf8_lossy(&out.stderr),
        last_lines(&stdout, 15)
    );
    (d, stdout)
}

fn last_lines(s: &str, n: usize) -> String {
    let v: Vec<&str> = s.lines().collect();
    v[v.len().saturating_sub(n)..].join("\n")
}

/// None when the files are byte-identical, else the diff tool's account
/// of how they differ (first differing line, numeric column statistics).
fn difference(want: &Path, got: &Path) -> Option<String> {
    let r = sphysics::diff::compare_files(want, got);
    match r.outcome {
        sphysics::diff::Outcome::Identical { .. } => None,
        _ => Some(r.to_string()),
    }
}

/// The kind number in a golden precision.txt (`kind_XZ = 4|8`).
fn golden_kind(precision_txt: &Path) -> i32 {
    let t = std::fs::read_to_string(precision_txt).unwrap();
    for l in t.lines() {
        if let Some(rest) = l.trim().strip_prefix("kind_XZ = ") {
            return rest.trim().parse().unwrap();
        }
    }
    panic!("{}: no 'kind_XZ = ' line", precision_txt.display());
}

fn check_case(n: u32) {
    let Some(case_dir) = common::require(common::golden_dir().join(format!("case{}", n))) else {
        return;
    };
    let tag = format!("case{}", n);
    let (dir, stdout) = run_generator(&tag, &case_dir, &case_dir.join("case.txt"));

    let mut failures = Vec::new();
    let gen = case_dir.join("gen");
    let mut names: Vec<String> = std::fs::read_dir(&gen)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| !NOT_COMPARED.contains(&n.as_str()))
        .collect();
    names.sort();
    for name in &names {
        if !dir.join(name).exists() {
            failures.push(format!("{}: not written", name));
        } else if let Some(d) = difference(&gen.join(name), &dir.join(name)) {
            failures.push(d);
        }
    }

    let kind = golden_kind(&gen.join("precision.txt"));
    let rec = std::fs::read_to_string(dir.join("PRECISION")).unwrap_or_default();
    let expected = format!("{}\n", sphysics::gen::input::precision_record(kind));
    if rec != expected {
        failures.push(format!(
            "PRECISION: expected {:?}, found {:?}",
            expected, rec
        ));
    }
    if dir.join("SPHYSICS.mak").exists() {
        failures.push("SPHYSICS.mak was written".to_string());
    }

    // The screen output is not part of the contract (its timing line can
    // never match and a few lines name this port's files), but a
    // difference usually points at a prompt read out of order: report it.
    if let Ok(want) = std::fs::read_to_string(gen.join("gen.stdout")) {
        let w: Vec<&str> = want.lines().collect();
        let g: Vec<&str> = stdout.lines().collect();
        let skip = |l: &str| l.starts_with("Generated np =") || l.contains("precision_kind.2D");
        let w: Vec<&&str> = w.iter().filter(|l| !skip(l)).collect();
        let g: Vec<&&str> = g
            .iter()
            .filter(|l| !skip(l) && !l.contains("Writing PRECISION"))
            .collect();
        if let Some(k) = (0..w.len().max(g.len())).find(|&k| w.get(k) != g.get(k)) {
            eprintln!(
                "NOTE {}: screen output differs from the original's at (filtered) line {}:\n  original: {:?}\n  ours:     {:?}",
                tag,
                k + 1,
                w.get(k),
                g.get(k)
            );
        }
    }

    assert!(
        failures.is_empty(),
        "{} (output in {}):\n{}",
        tag,
        dir.display(),
        failures.join("\n")
    );
    let _ = std::fs::remove_dir_all(&dir);

    // steps/: the same case with another tmax and out
    let steps = case_dir.join("steps");
    if steps.join("case.txt").exists() {
        let tag = format!("case{}-steps", n);
        let (dir, _) = run_generator(&tag, &case_dir, &steps.join("case.txt"));
        let mut failures = Vec::new();
        for name in ["INDAT", "matlabin"] {
            if let Some(d) = difference(&steps.join(name), &dir.join(name)) {
                failures.push(format!("steps/{}", d));
            }
        }
        assert!(
            failures.is_empty(),
            "{} (output in {}):\n{}",
            tag,
            dir.display(),
            failures.join("\n")
        );
        let _ = std::fs::remove_dir_all(&dir);
    }
}

#[test]
fn case1_box_dam_break() {
    check_case(1);
}

#[test]
fn case2_dam_break_with_gate() {
    check_case(2);
}

#[test]
fn case3_beach_piston_flap() {
    check_case(3);
}

#[test]
fn case4_beach_raichlen_wedge() {
    check_case(4);
}

#[test]
fn case6_beach_floating_boxes() {
    check_case(6);
}

#[test]
fn case7_beach_paddle_series_trapezoid() {
    check_case(7);
}

#[test]
fn case8_periodic_box_obstacle_bodies() {
    check_case(8);
}

/// The first 37 answers of case1 up to the geometry, then geometry 3 and
/// the time settings: a case file the golden set has no example of.
const EXTERNAL_CASE: &str = "0\n5\n1\n2\n30\n0\n1\n0.3\n0\n1\n2\n10\n2\n15\n3\n\
3.0,0.02\n0.\n0.0005,1.0,-1.0\n0.0001,1\n0.2\n0.92\n0\n1\n1\n";

/// Geometry 3 reads the particles from INI_POS_VEL. The expected IPART and
/// matlabin are what the reference build of the original wrote for this
/// input (boundary particles at rest density with a full cell's mass, fluid
/// particles with half of it for the BCC lattice).
#[test]
fn external_geometry_ini_pos_vel() {
    let d = fresh_dir("external");
    std::fs::write(
        d.join("INI_POS_VEL"),
        "5 3 3\n0.1 0.1\n2\n0.0 0.0 0. 0.\n0.1 0.0 0. 0.\n0.2 0.05 0. 0.\n\
         0.1 0.1 0.5 0.25\n0.15 0.2 0. -0.5\n",
    )
    .unwrap();
    std::fs::write(d.join("case.txt"), EXTERNAL_CASE).unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_sphysicsgen2d"))
        .current_dir(&d)
        .stdin(Stdio::from(
            std::fs::File::open(d.join("case.txt")).unwrap(),
        ))
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let ipart = std::fs::read_to_string(d.join("IPART")).unwrap();
    let want: String = [
        "  0.00000000E+00  0.00000000E+00  0.00000000E+00  0.00000000E+00  0.10000000E+04  0.00000000E+00  0.10000000E+02",
        "  0.10000000E+00  0.00000000E+00  0.00000000E+00  0.00000000E+00  0.10000000E+04  0.00000000E+00  0.10000000E+02",
        "  0.20000000E+00  0.50000000E-01  0.00000000E+00  0.00000000E+00  0.10000000E+04  0.00000000E+00  0.10000000E+02",
        "  0.10000000E+00  0.10000000E+00  0.50000000E+00  0.25000000E+00  0.10000000E+04  0.00000000E+00  0.50000000E+01",
        "  0.15000000E+00  0.20000000E+00  0.00000000E+00 -0.50000000E+00  0.10000000E+04  0.00000000E+00  0.50000000E+01",
    ]
    .iter()
    .map(|l| format!("{}\n", l))
    .collect();
    assert_eq!(ipart, want);
    let matlabin = std::fs::read_to_string(d.join("matlabin")).unwrap();
    assert_eq!(
        matlabin,
        "           5\n   0.00000000    \n   0.00000000    \n   0.00000000    \n   1.99999996E-02\n           3\n           3\n"
    );
    let indat = std::fs::read_to_string(d.join("INDAT")).unwrap();
    let lines: Vec<&str> = indat.lines().collect();
    assert_eq!(lines.len(), 47);
    assert_eq!(
        lines[21..25],
        [
            "1.0000000E-01",
            "0.0000000E+00",
            "1.0000000E-01",
            "  0.130107656    "
        ]
    );
    assert!(!d.join("obstacle").exists());
    let _ = std::fs::remove_dir_all(&d);
}

/// A new run with checkpointing (starting option 2) also writes RESTART:
/// step 0, time 0, frame 0 and the input dt, as the reference build does.
#[test]
fn restart_file_for_checkpointing_run() {
    let Some(case_dir) = common::require(common::golden_dir().join("case1")) else {
        return;
    };
    let text =
        String::from_utf8_lossy(&std::fs::read(case_dir.join("case.txt")).unwrap()).into_owned();
    let text = text.replacen('0', "2", 1);
    let d = fresh_dir("restart");
    std::fs::write(d.join("case.txt"), &text).unwrap();
    let (dir, _) = run_generator("restart", &d, &d.join("case.txt"));
    assert_eq!(
        std::fs::read_to_string(dir.join("RESTART")).unwrap(),
        "       0  0.00000000E+00       0  0.99999997E-04\n"
    );
    let indat = std::fs::read_to_string(dir.join("INDAT")).unwrap();
    assert_eq!(indat.lines().nth(36), Some("           2"));
    let _ = std::fs::remove_dir_all(&d);
    let _ = std::fs::remove_dir_all(&dir);
}
