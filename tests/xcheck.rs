//! The cross-check harness against the original built from its source:
//! every demonstration case and every own case (`golden/`), 30 steps each,
//! byte for byte; the documented deviations give the verdicts they are
//! documented with; a copy of the original with one constant changed is
//! caught at the first step; random cases come out identical; and without
//! gfortran the harness says how to install it.
//!
//! The original's tree comes from `SPHYSICS_FORTRAN_SRC`, or else the
//! archive `../shared/reference-f95/*.tar.gz` is unpacked into the ignored
//! `target/` folder. Without either, or without gfortran, the tests say so
//! loudly and skip (and fail under `SPHYSICS_GOLDEN_REQUIRED=1`).

mod common;

use sphysics::xcheck::{self, Config, Verdict};
use std::path::{Path, PathBuf};
use std::sync::OnceLock;

fn required() -> bool {
    std::env::var("SPHYSICS_GOLDEN_REQUIRED").as_deref() == Ok("1")
}

fn skip(msg: &str) -> Option<PathBuf> {
    if required() {
        panic!("{msg}");
    }
    common::skipped(msg);
    None
}

/// The original's tree (see the module doc), once per test binary.
fn fortran_tree() -> Option<PathBuf> {
    static TREE: OnceLock<Result<PathBuf, String>> = OnceLock::new();
    let r = TREE.get_or_init(|| {
        if let Some(p) = std::env::var_os("SPHYSICS_FORTRAN_SRC") {
            return Ok(PathBuf::from(p));
        }
        let dir = common::golden_dir().join("../reference-f95");
        let archive = std::fs::read_dir(&dir).ok().and_then(|rd| {
            rd.filter_map(|e| e.ok().map(|e| e.path()))
                .find(|p| p.to_string_lossy().ends_with(".tar.gz"))
        });
        let Some(archive) = archive else {
            return Err(format!(
                "the original's source tree: SPHYSICS_FORTRAN_SRC is not set and there is no \
                 archive in {}",
                dir.display()
            ));
        };
        let out = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("reference-f95");
        let tmp = out.with_extension(format!("tmp-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&tmp);
        std::fs::create_dir_all(&tmp).map_err(|e| e.to_string())?;
        let st = std::process::Command::new("tar")
            .arg("xzf")
            .arg(&archive)
            .arg("-C")
            .arg(&tmp)
            .status()
            .map_err(|e| format!("tar: {e}"))?;
        if !st.success() {
            return Err(format!("tar xzf {} failed", archive.display()));
        }
        let _ = std::fs::remove_dir_all(&out);
        std::fs::rename(&tmp, &out).map_err(|e| e.to_string())?;
        // the archive holds one top folder
        let top = std::fs::read_dir(&out)
            .map_err(|e| e.to_string())?
            .filter_map(|e| e.ok().map(|e| e.path()))
            .find(|p| p.join("source").is_dir())
            .ok_or_else(|| format!("{} holds no source/ folder", archive.display()))?;
        Ok(top)
    });
    let tree = match r {
        Ok(p) => p.clone(),
        Err(m) => return skip(m),
    };
    if let Err(e) = xcheck::build::Toolchain::find() {
        return skip(&format!("gfortran: {e}"));
    }
    Some(tree)
}

fn config(case: &Path, tree: &Path) -> Config {
    let mut c = Config::new(case, tree);
    c.cache = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("xcheck-cache");
    c.threads = 2;
    c.timeout = std::time::Duration::from_secs(120);
    c
}

/// Cross-checks the case of `case_dir` (with the inputs beside it).
fn check(case_dir: &Path, tree: &Path) -> (xcheck::Summary, String) {
    let mut c = config(&case_dir.join("case.txt"), tree);
    c.with = common::case_inputs(case_dir);
    let mut out = Vec::new();
    let s = xcheck::xcheck(&c, &mut out)
        .unwrap_or_else(|e| panic!("{}: xcheck error: {e}", case_dir.display()));
    (s, String::from_utf8_lossy(&out).into_owned())
}

fn assert_identical(case_dir: &Path, tree: &Path) -> f64 {
    let (s, report) = check(case_dir, tree);
    assert_eq!(
        s.verdict,
        Verdict::Identical,
        "{}: not identical to the original:\n{report}",
        case_dir.display()
    );
    assert!(s.steps > 0, "{}: no step compared", case_dir.display());
    println!(
        "{}: identical, {} steps, {:.1} s",
        case_dir.display(),
        s.steps,
        s.seconds
    );
    s.seconds
}

#[test]
fn demonstration_cases_identical_to_the_original() {
    let Some(tree) = fortran_tree() else { return };
    for n in [1, 2, 3, 4, 6, 7, 8] {
        let Some(case) = common::golden_case(n) else {
            return;
        };
        assert_identical(&case, &tree);
    }
}

/// The own cases the original runs as we do. Left out: `flume_coarse` (a
/// flume description, not a case file: only our generator reads it) and
/// the documented deviations of the next test.
const OWN_IDENTICAL: &[&str] = &[
    "dambreak",
    "drop_periodic",
    "floating_antifer",
    "gauss_pc_dbc",
    "gauss_verlet",
    "monaghan_wall_obstacle",
    "morris_gauss_dbc",
    "paddle_file_rf",
    "quadratic_gate",
    "quadratic_pc_dbc",
    "riemann_nc_pc_sps_floating",
    "riemann_nc_periodic_dbc",
    "riemann_nc_symplectic_tvd",
    "riemann_nc_verlet_kc",
    "riemann_vila_pc_gauss",
    "riemann_vila_pc_kc",
    "riemann_vila_pc_tvd_floating",
    "riemann_vila_symplectic_kgc",
    "solitary_beach",
    "wedge_trapezoid_dbc",
];

#[test]
fn own_cases_identical_to_the_original() {
    let Some(tree) = fortran_tree() else { return };
    for name in OWN_IDENTICAL {
        assert_identical(&common::own_golden_dir().join(name), &tree);
    }
}

/// Every own case is in one list or the other.
#[test]
fn every_own_case_is_cross_checked() {
    let mut listed: Vec<&str> = OWN_IDENTICAL.to_vec();
    listed.extend(DEVIATIONS.iter().map(|d| d.0));
    listed.push("flume_coarse");
    for e in std::fs::read_dir(common::own_golden_dir()).unwrap() {
        let e = e.unwrap();
        if e.path().is_dir() {
            let name = e.file_name().to_string_lossy().into_owned();
            assert!(
                listed.contains(&name.as_str()),
                "own case {name} is not cross-checked"
            );
        }
    }
}

/// Own cases where the original and we part on purpose (golden/README.md):
/// (case, the verdict's kind, words its message must hold).
const DEVIATIONS: &[(&str, &str, &str)] = &[
    // Beeman: the original steps with dt = 0 for ever
    ("beeman_cubic_dbc", "original failed", "ran past the steps"),
    ("beeman_fixed_rf", "original failed", "ran past the steps"),
    // the ideal gas: the original writes NaN densities, which our solver refuses
    ("idealgas_set", "different", "rho = NaN"),
    // the Vila solver with dynamic boundaries: the original links routines
    // that do not fit together, our solver refuses the combination
    ("piston_beach", "different", "iBC = 2"),
    // geometry 3 writes no gate file, which both solvers need
    ("external_file", "original failed", "gate"),
];

#[test]
fn own_cases_documented_deviations() {
    let Some(tree) = fortran_tree() else { return };
    for (name, kind, words) in DEVIATIONS {
        let (s, report) = check(&common::own_golden_dir().join(name), &tree);
        let (got, msg) = match &s.verdict {
            Verdict::OriginalFailed(w) => ("original failed", w.clone()),
            Verdict::Different => ("different", s.first.clone().unwrap_or_default()),
            Verdict::Identical => ("identical", String::new()),
        };
        assert_eq!(&got, kind, "{name}:\n{report}");
        assert!(
            msg.contains(words),
            "{name}: {msg:?} lacks {words:?}:\n{report}"
        );
    }
}

/// Copies a folder tree (regular files and folders).
fn copy_tree(from: &Path, to: &Path) {
    std::fs::create_dir_all(to).unwrap();
    for e in std::fs::read_dir(from).unwrap() {
        let e = e.unwrap();
        let dest = to.join(e.file_name());
        if e.file_type().unwrap().is_dir() {
            copy_tree(&e.path(), &dest);
        } else {
            std::fs::copy(e.path(), &dest).unwrap();
        }
    }
}

#[test]
fn an_altered_original_is_caught_at_its_first_step_and_field() {
    let Some(tree) = fortran_tree() else { return };
    // a copy of the solver's sources with gravity 9.82 instead of 9.81
    let copy = common::fresh_dir("xcheck-altered");
    copy_tree(&tree.join("source"), &copy.join("source"));
    let main = copy.join("source/SPHYSICS2D/SPHYSICS_2D.f");
    let text = std::fs::read_to_string(&main).unwrap();
    assert_eq!(
        text.matches("g=9.81").count(),
        1,
        "the gravity constant is set once"
    );
    std::fs::write(&main, text.replace("g=9.81", "g=9.82")).unwrap();

    let case = common::own_golden_dir().join("dambreak");
    let (s, report) = check(&case, &copy);
    assert_eq!(s.verdict, Verdict::Different, "{report}");
    assert_eq!(s.first_step, Some(1), "{report}");
    // gravity reaches the vertical velocity of the first fluid particle first
    // (the boundary particles come first in a frame: nb = 483 here)
    assert_eq!(
        s.first.as_deref(),
        Some("PART_0001: particle 484 w"),
        "{report}"
    );
    assert!(report.contains("step 1: PART_0001 differs"), "{report}");
    assert!(
        report.contains("RESULT: DIFFERENT: first at step 1"),
        "{report}"
    );
    // the unchanged tree gives the same case identical
    let (s, report) = check(&case, &tree);
    assert_eq!(s.verdict, Verdict::Identical, "{report}");
    common::cleanup(&copy);
}

#[test]
fn random_cases_identical_to_the_original() {
    let Some(tree) = fortran_tree() else { return };
    let mut c = config(Path::new(""), &tree);
    c.steps = 10;
    let fails = common::fresh_dir("xcheck-random-fails");
    let mut out = Vec::new();
    let t = xcheck::random::campaign(&c, 20, 1, &fails, &mut out).unwrap();
    let report = String::from_utf8_lossy(&out);
    assert_eq!(t.different, 0, "{report}");
    assert_eq!(t.identical + t.original_failed, 20, "{report}");
    common::cleanup(&fails);
}

#[test]
fn without_gfortran_the_harness_says_how_to_install_it() {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_sphysics"))
        .args(["xcheck", "case.txt", "--fortran", "."])
        .env("SPHYSICS_GFORTRAN", "/nonexistent/gfortran")
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(err.contains("apt-get install gfortran"), "{err}");
}

#[test]
fn a_folder_that_is_not_a_source_tree_is_a_usage_error() {
    if xcheck::build::Toolchain::find().is_err() {
        common::skipped("gfortran is not installed");
        return;
    }
    let d = common::fresh_dir("xcheck-not-a-tree");
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_sphysics"))
        .args(["xcheck", "case.txt", "--fortran"])
        .arg(&d)
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(err.contains("not an SPHysics 2D source tree"), "{err}");
    common::cleanup(&d);
}

/// Random cases a first campaign reported as differences before the harness
/// learnt what they are (seeds of `--random --seed 1000`, kept in
/// `tests/xcheck_cases/`): each is the original failing, with the frames
/// both programs wrote before stopping identical.
const RANDOM_REGRESSIONS: &[(&str, &str)] = &[
    // both go NaN in the first step: the original writes NaN frames on,
    // our health check stops the run
    ("seed-1007", "the run goes NaN"),
    // the Riemann solver finds no wave pattern: the original STOPs (exit 0)
    ("seed-1072", "the original stopped after 0 frames"),
    // 116 particles leave in one step: the original STOPs after 14 frames
    ("seed-1136", "the original stopped after 14 frames"),
];

#[test]
fn random_case_regressions_are_the_original_failing() {
    let Some(tree) = fortran_tree() else { return };
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/xcheck_cases");
    for (name, words) in RANDOM_REGRESSIONS {
        let mut c = config(&dir.join(name).join("case.txt"), &tree);
        c.steps = 20;
        let mut out = Vec::new();
        let s = xcheck::xcheck(&c, &mut out).unwrap();
        let report = String::from_utf8_lossy(&out);
        match &s.verdict {
            Verdict::OriginalFailed(why) => assert!(why.contains(words), "{name}: {why}\n{report}"),
            v => panic!("{name}: {v:?}\n{report}"),
        }
        assert!(
            report.contains("both wrote before stopping are identical"),
            "{name}:\n{report}"
        );
    }
}

#[test]
fn fast_mode_within_its_tolerances_of_the_original() {
    let Some(tree) = fortran_tree() else { return };
    let Some(case) = common::golden_case(3) else {
        return;
    };
    let mut c = config(&case.join("case.txt"), &tree);
    c.fast_tolerance = true;
    let mut out = Vec::new();
    let s = xcheck::xcheck(&c, &mut out).unwrap();
    let report = String::from_utf8_lossy(&out);
    assert_eq!(s.verdict, Verdict::Identical, "{report}");
    assert!(report.contains("RESULT: WITHIN TOLERANCE"), "{report}");
    assert_eq!(report.matches("within tolerance:").count(), 30, "{report}");
}
