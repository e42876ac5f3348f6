//! The project's own example cases (`golden/<name>/case.txt`) against the
//! outputs recorded for them (`golden/<name>/expected/*.gz`, checked against
//! the original generator before they were recorded, see golden/README.md).
//!
//! For each case the built `sphysicsgen2d` runs with stdin from case.txt in a
//! fresh folder holding the case's other input files, and every recorded
//! file must come out byte for byte; a file the generator writes that was
//! not recorded is a failure too. Needs nothing outside the repository.

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

use sphysics::diff::{compare_dirs, compare_files, Options};

/// Files of a case folder that are not inputs to copy beside the run.
fn is_input(name: &str) -> bool {
    name != "case.txt" && !name.starts_with("README")
}

fn cases() -> Vec<PathBuf> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("golden");
    let mut v: Vec<PathBuf> = std::fs::read_dir(&root)
        .unwrap_or_else(|e| panic!("{}: {}", root.display(), e))
        .map(|e| e.unwrap().path())
        .filter(|p| p.join("case.txt").is_file())
        .collect();
    v.sort();
    v
}

/// Runs the generator on one case; `Err` says why the case fails.
fn check_case(case_dir: &Path) -> Result<(), String> {
    let name = case_dir.file_name().unwrap().to_string_lossy().into_owned();
    let expected = case_dir.join("expected");
    if !expected.is_dir() {
        return Err(format!(
            "{}: no expected/ folder (record the outputs, see golden/README.md)",
            name
        ));
    }
    let run = std::env::temp_dir().join(format!(
        "sphysics-own-examples-{}-{}",
        name,
        std::process::id()
    ));
    let _ = std::fs::remove_dir_all(&run);
    std::fs::create_dir_all(&run).unwrap();

    let mut inputs = Vec::new();
    for e in std::fs::read_dir(case_dir).unwrap() {
        let p = e.unwrap().path();
        let file = p.file_name().unwrap().to_string_lossy().into_owned();
        if p.is_file() && is_input(&file) {
            std::fs::copy(&p, run.join(&file)).unwrap();
            inputs.push(file);
        }
    }

    let case_txt = case_dir.join("case.txt");
    let out = Command::new(env!("CARGO_BIN_EXE_sphysicsgen2d"))
        .current_dir(&run)
        .stdin(Stdio::from(std::fs::File::open(&case_txt).unwrap()))
        .output()
        .expect("run sphysicsgen2d");
    if !out.status.success() {
        let stdout = String::from_utf8_lossy(&out.stdout);
        let tail: Vec<&str> = stdout.lines().rev().take(15).collect();
        return Err(format!(
            "{}: sphysicsgen2d failed ({}) in {}:\n{}\n--- last screen lines ---\n{}",
            name,
            out.status,
            run.display(),
            String::from_utf8_lossy(&out.stderr),
            tail.into_iter().rev().collect::<Vec<_>>().join("\n")
        ));
    }

    let report = compare_dirs(&expected, &run, &Options::default())
        .map_err(|e| format!("{}: {}", name, e))?;
    let mut problems = Vec::new();
    if report.files.is_empty() {
        problems.push("nothing was compared".to_string());
    }
    if !report.is_identical() {
        problems.push(report.to_string());
    }
    // The precision record is left out of folder comparisons by default.
    if expected.join("PRECISION.gz").is_file() {
        let r = compare_files(&expected.join("PRECISION.gz"), &run.join("PRECISION"));
        if !r.is_identical() {
            problems.push(r.to_string());
        }
    }
    let unrecorded: Vec<&String> = report
        .only_in_b
        .iter()
        .filter(|f| !inputs.contains(f))
        .collect();
    if !unrecorded.is_empty() {
        problems.push(format!(
            "written but not recorded in expected/: {:?}",
            unrecorded
        ));
    }
    if problems.is_empty() {
        let _ = std::fs::remove_dir_all(&run);
        Ok(())
    } else {
        Err(format!(
            "{} (run left in {}):\n{}",
            name,
            run.display(),
            problems.join("\n")
        ))
    }
}

#[test]
fn own_examples_match_recorded_outputs() {
    let cases = cases();
    assert!(!cases.is_empty(), "no golden/<name>/case.txt found");
    let failures: Vec<String> = cases.iter().filter_map(|c| check_case(c).err()).collect();
    assert!(
        failures.is_empty(),
        "{} of {} own example cases differ:\n\n{}",
        failures.len(),
        cases.len(),
        failures.join("\n\n")
    );
    eprintln!("{} own example cases identical", cases.len());
}
