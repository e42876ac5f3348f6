//! `sphysics-diff` and the `sphysics::diff` API: exit codes, what the report
//! names, `.gz` pairing, and the golden case1/steps folder against itself and
//! against a copy with one edited frame.

mod common;

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::Command;

use sphysics::diff::{compare_dirs, compare_files, Options, Outcome};

/// A fresh, empty scratch folder for one test.
fn scratch(name: &str) -> PathBuf {
    let d = PathBuf::from(env!("CARGO_TARGET_TMPDIR"))
        .join("diff_tool")
        .join(name);
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn write(dir: &Path, name: &str, text: &str) {
    std::fs::write(dir.join(name), text).unwrap();
}

fn write_gz(dir: &Path, name: &str, text: &str) {
    let f = std::fs::File::create(dir.join(name)).unwrap();
    let mut gz = flate2::write::GzEncoder::new(f, flate2::Compression::best());
    gz.write_all(text.as_bytes()).unwrap();
    gz.finish().unwrap();
}

/// A `(7e16.8)` record as gfortran writes it, from the field texts.
fn rec(fields: [&str; 7]) -> String {
    fields
        .iter()
        .map(|f| format!("{f:>16}"))
        .collect::<String>()
        + "\n"
}

fn part_text(u3: &str) -> String {
    let z = "0.00000000E+00";
    let rho = "0.10000000E+04";
    let m = "0.44999999E+00";
    rec([z, z, z, z, rho, z, m])
        + &rec(["0.30000000E-01", z, z, z, rho, z, m])
        + &rec([
            "0.60000000E-01",
            "0.30000000E-01",
            u3,
            "-0.5E-02",
            rho,
            "0.12E+02",
            m,
        ])
        + &rec(["0.90000000E-01", z, z, z, rho, z, m])
}

const DT: &str =
    " time dt1 dt2 dt_new\n   1.71108433E-04   7.58954091E-03   8.55542137E-04   1.71108433E-04\n";

fn sph_out(t: &str) -> String {
    format!(
        " In poute_2D, itime =            1\n End \n time_begin   1.06699998E-03 seconds\n time_end   {t}     seconds\n Time of operation was   {t}     seconds\n"
    )
}

/// A small run folder: one frame, DT, sph.out, and files the default skip
/// list leaves out.
fn run_dir(name: &str, u3: &str, cpu: &str) -> PathBuf {
    let d = scratch(name);
    write(&d, "PART_0001", &part_text(u3));
    write(&d, "DT", DT);
    write(&d, "sph.out", &sph_out(cpu));
    write(&d, "case.txt", name);
    write(&d, "run.stdout", name);
    d
}

fn diff_cli(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_sphysics-diff"))
        .args(args)
        .output()
        .unwrap();
    (
        out.status.code().expect("sphysics-diff was killed"),
        String::from_utf8(out.stdout).unwrap(),
        String::from_utf8(out.stderr).unwrap(),
    )
}

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

#[test]
fn identical_folders_exit_0() {
    let a = run_dir("ident_a", "0.12345678E+01", "1.62058806");
    // Different CPU times, case.txt and run.stdout: still identical.
    let b = run_dir("ident_b", "0.12345678E+01", "296.647156");
    write(&a, "SPHYSICS.mak", "built by the original's generator");
    let (rc, out, err) = diff_cli(&[s(&a), s(&b)]);
    assert_eq!(rc, 0, "{out}{err}");
    assert!(
        out.contains("RESULT: IDENTICAL (3 files compared)"),
        "{out}"
    );
    assert!(
        out.contains("not compared: SPHYSICS.mak case.txt run.stdout"),
        "{out}"
    );
    assert!(out.contains("3 CPU-time lines"), "{out}");
    // The CPU times are compared when asked to.
    let (rc, out, _) = diff_cli(&["--exact-times", s(&a), s(&b)]);
    assert_eq!(rc, 1, "{out}");
    assert!(
        out.contains("sph.out: DIFFERS") && out.contains("line 4"),
        "{out}"
    );
    // *.stdout files are compared when asked to.
    let (rc, out, _) = diff_cli(&["--stdout", s(&a), s(&b)]);
    assert_eq!(rc, 1, "{out}");
    assert!(out.contains("run.stdout: DIFFERS"), "{out}");
}

#[test]
fn one_changed_digit_names_file_particle_field_and_ulps() {
    let a = run_dir("digit_a", "0.12345678E+01", "1.0");
    let b = run_dir("digit_b", "0.12345679E+01", "1.0");
    let (rc, out, err) = diff_cli(&[s(&a), s(&b)]);
    assert_eq!(rc, 1, "{out}{err}");
    assert!(out.contains("PART_0001: DIFFERS"), "{out}");
    assert!(out.contains("particle 3 (line 3), field u"), "{out}");
    assert!(out.contains("1 of 4 particles differ"), "{out}");
    let ulps = 1.234_567_9_f32.to_bits() - 1.234_567_8_f32.to_bits();
    let row = out
        .lines()
        .find(|l| l.trim_start().starts_with("u "))
        .unwrap_or_else(|| panic!("no row for field u in\n{out}"));
    let cols: Vec<&str> = row.split_whitespace().collect();
    // field, differ, max abs, at, max rel, at, max ULPs, at
    assert_eq!(cols[1], "1", "{row}");
    assert_eq!(cols[2], "1.000e-7", "{row}");
    assert_eq!(cols[3], "3", "{row}");
    assert_eq!(cols[6], ulps.to_string(), "{row}");
    assert_eq!(cols[7], "3", "{row}");
    assert!(
        out.contains("RESULT: DIFFERENT: 1 of 3 files differ"),
        "{out}"
    );

    // The library says the same.
    let r = compare_dirs(&a, &b, &Options::default()).unwrap();
    assert!(!r.is_identical());
    assert_eq!(r.to_string(), out);
    let bad: Vec<_> = r.differing().collect();
    assert_eq!(bad.len(), 1);
    let Outcome::Differs(d) = &bad[0].outcome else {
        panic!("{:?}", bad[0].outcome)
    };
    let first = d.first.as_ref().unwrap();
    assert_eq!((first.line, first.field.as_deref()), (3, Some("u")));
    assert_eq!(d.fields.len(), 1);
    assert_eq!(d.fields[0].max_ulps, ulps as u64);
}

#[test]
fn gz_pairs_with_plain() {
    let a = scratch("gz_a");
    let b = scratch("gz_b");
    write_gz(&a, "PART_0001.gz", &part_text("0.1E+01"));
    write(&b, "PART_0001", &part_text("0.1E+01"));
    write(&a, "DT", DT);
    write_gz(&b, "DT.gz", DT);
    let (rc, out, _) = diff_cli(&[s(&a), s(&b)]);
    assert_eq!(rc, 0, "{out}");
    assert!(
        out.contains("RESULT: IDENTICAL (2 files compared)"),
        "{out}"
    );

    write_gz(&b, "DT.gz", &DT.replace("7.58954091E-03", "7.58954092E-03"));
    let (rc, out, _) = diff_cli(&[s(&a), s(&b)]);
    assert_eq!(rc, 1, "{out}");
    assert!(out.contains("DT (B: DT.gz): DIFFERS"), "{out}");
    assert!(out.contains("line 2, field dt_1"), "{out}");

    // Two files given directly.
    let r = compare_files(&a.join("PART_0001.gz"), &b.join("PART_0001"));
    assert!(r.is_identical(), "{r}");
    let (rc, out, _) = diff_cli(&[s(&a.join("DT")), s(&b.join("DT.gz"))]);
    assert_eq!(rc, 1, "{out}");

    // A broken .gz is an I/O error, exit 2.
    write(&b, "PART_0001.gz", "not gzip");
    std::fs::remove_file(b.join("PART_0001")).unwrap();
    let (rc, out, _) = diff_cli(&[s(&a), s(&b)]);
    assert_eq!(rc, 2, "{out}");
    assert!(
        out.contains("PART_0001 (A: PART_0001.gz, B: PART_0001.gz): ERROR"),
        "{out}"
    );
}

#[test]
fn missing_files_are_reported() {
    let a = run_dir("missing_a", "0.1E+01", "1.0");
    let b = run_dir("missing_b", "0.1E+01", "1.0");
    std::fs::remove_file(b.join("DT")).unwrap();
    write(&b, "EPART", "extra");
    let (rc, out, _) = diff_cli(&[s(&a), s(&b)]);
    assert_eq!(rc, 1, "{out}");
    assert!(out.contains("MISSING in B (1): DT"), "{out}");
    assert!(out.contains("only in B, not compared: EPART"), "{out}");

    // --only names files explicitly; a name on neither side is an error.
    let (rc, out, _) = diff_cli(&["--only", "PART_0001,sph.out", s(&a), s(&b)]);
    assert_eq!(rc, 0, "{out}");
    assert!(out.contains("(2 files compared)"), "{out}");
    let (rc, out, _) = diff_cli(&["--only=EPART", s(&a), s(&b)]);
    assert_eq!(rc, 1, "{out}");
    assert!(out.contains("MISSING in A (1): EPART"), "{out}");
    let (rc, out, _) = diff_cli(&["--only", "PART_9999", s(&a), s(&b)]);
    assert_eq!(rc, 2, "{out}");
    assert!(
        out.contains("PART_9999: no such file on either side"),
        "{out}"
    );
    // --ignore takes patterns.
    let (rc, out, _) = diff_cli(&["--ignore", "D?", s(&a), s(&b)]);
    assert_eq!(rc, 0, "{out}");
    assert!(
        out.contains("not compared: DT case.txt run.stdout"),
        "{out}"
    );
}

#[test]
fn usage_errors_exit_2() {
    let a = run_dir("usage_a", "0.1E+01", "1.0");
    let missing = a.join("no_such_folder");
    for args in [
        vec![],
        vec![s(&a)],
        vec![s(&a), s(&a), s(&a)],
        vec!["--frobnicate", s(&a), s(&a)],
        vec![s(&a), s(&a), "--only"],
        vec![s(&a), s(&missing)],
    ] {
        let (rc, out, err) = diff_cli(&args);
        assert_eq!(rc, 2, "{args:?}: {out}{err}");
        assert!(err.starts_with("sphysics-diff: "), "{args:?}: {err}");
        assert!(!err.contains("panicked"), "{err}");
    }
    let (_, _, err) = diff_cli(&[s(&a), s(&missing)]);
    assert!(err.contains("does not exist"), "{err}");
    let (rc, out, _) = diff_cli(&["--help"]);
    assert_eq!(rc, 0);
    assert!(out.contains("usage: sphysics-diff"));
    assert!(compare_dirs(&a, &missing, &Options::default()).is_err());
}

/// Copies a folder's files (not subfolders) into a fresh scratch folder.
fn copy_dir(from: &Path, name: &str) -> PathBuf {
    let to = scratch(name);
    for e in std::fs::read_dir(from).unwrap() {
        let p = e.unwrap().path();
        if p.is_file() {
            std::fs::copy(&p, to.join(p.file_name().unwrap())).unwrap();
        }
    }
    to
}

#[test]
fn golden_case1_steps() {
    let Some(g) = common::require(common::golden_dir().join("case1/steps")) else {
        return;
    };
    let r = compare_dirs(&g, &g, &Options::default()).unwrap();
    assert!(r.is_identical(), "{r}");
    assert!(r.files.len() >= 39, "{r}");
    let text = r.to_string();
    assert!(text.contains("PART_0001..PART_0030 (30)"), "{text}");
    assert!(text.contains("RESULT: IDENTICAL"), "{text}");

    // One digit of rho of particle 100 in frame 17, unzipped on the B side.
    let b = copy_dir(&g, "golden_case1_steps");
    let frame = common::read_maybe_gz(&g.join("PART_0017.gz"));
    let mut lines: Vec<String> = String::from_utf8(frame)
        .unwrap()
        .split_inclusive('\n')
        .map(String::from)
        .collect();
    let mut l = lines[99].clone().into_bytes();
    let k = 4 * 16 + 11; // last mantissa digit of field 5 (rho)
    l[k] = if l[k] == b'9' { b'8' } else { l[k] + 1 };
    lines[99] = String::from_utf8(l).unwrap();
    std::fs::remove_file(b.join("PART_0017.gz")).unwrap();
    std::fs::write(b.join("PART_0017"), lines.concat()).unwrap();

    let r = compare_dirs(&g, &b, &Options::default()).unwrap();
    let text = r.to_string();
    let bad: Vec<&str> = r.differing().map(|f| f.name.as_str()).collect();
    assert_eq!(bad, ["PART_0017"], "{text}");
    assert!(
        text.contains("PART_0017 (A: PART_0017.gz): DIFFERS"),
        "{text}"
    );
    assert!(
        text.contains("particle 100 (line 100), field rho"),
        "{text}"
    );
    assert!(text.contains("1 of 5123 particles differ"), "{text}");
    let (rc, out, _) = diff_cli(&[s(&g), s(&b)]);
    assert_eq!(rc, 1);
    assert_eq!(out, text);
}
