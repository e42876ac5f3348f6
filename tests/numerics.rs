//! A flume case names its numerics (`[numerics]` of the description, the
//! case's `NUMERICS` file) and `sphysics2d` runs them without flags: the
//! run in a built flume folder is byte for byte the `--fast` run of the same
//! folder without the file, `--faithful` is the plain run without it, the
//! line on stderr says which ran, and bad values are refused with the file
//! and line before anything is written.

mod common;

use std::path::Path;
use std::process::{Command, Output};

fn sphysics(args: &[&str], dir: &Path) -> Output {
    Command::new(env!("CARGO_BIN_EXE_sphysics"))
        .args(args)
        .current_dir(dir)
        .output()
        .expect("run sphysics")
}

fn solver(args: &[&str], dir: &Path, env: &[(&str, &str)]) -> Output {
    let mut c = Command::new(env!("CARGO_BIN_EXE_sphysics2d"));
    c.args(args)
        .current_dir(dir)
        .env("SPHYSICS_THREADS", "1")
        .env_remove("SPHYSICS_FAST_DELTA")
        .env_remove("SPHYSICS_FAST_DELTA_HYDROSTATIC")
        .env_remove("SPHYSICS_FAST_SCALAR");
    for (k, v) in env {
        c.env(k, v);
    }
    c.output().expect("run sphysics2d")
}

/// A coarse flume built from `numerics` (the text of its `[numerics]`
/// table, after the seed's walls and viscosity) into `<dir>/case`, 30 ms
/// of simulated time.
fn built(tag: &str, numerics: &str) -> std::path::PathBuf {
    built_as(
        tag,
        &format!("boundary = \"repulsive\"\nviscosity = \"laminar_sps\"\n{numerics}"),
    )
}

/// A coarse flume (dx = 0.04, 30 ms) built from the whole `[numerics]`
/// table given into `<dir>/case`.
fn built_as(tag: &str, numerics: &str) -> std::path::PathBuf {
    let d = common::fresh_dir(tag);
    std::fs::write(
        d.join("F.toml"),
        format!(
            "dx = 0.04\ntmax = 0.03\nout = 0.01\n\
             [paddle]\nregular = {{ height = 0.1, period = 2.0, ramp = 0.0 }}\n\
             [numerics]\n{numerics}"
        ),
    )
    .unwrap();
    let out = sphysics(&["flume", "build", "F.toml", "case"], &d);
    assert!(out.status.success(), "{:?}", out);
    d.join("case")
}

/// A copy of `case` without its NUMERICS file.
fn without_numerics(case: &Path, tag: &str) -> std::path::PathBuf {
    let d = common::fresh_dir(tag);
    for e in std::fs::read_dir(case).unwrap() {
        let e = e.unwrap();
        if e.file_name() != "NUMERICS" {
            std::fs::copy(e.path(), d.join(e.file_name())).unwrap();
        }
    }
    d
}

fn same_outputs(a: &Path, b: &Path) {
    for f in [
        "PART_0001",
        "PART_0002",
        "EPART",
        "DT",
        "ENERGY",
        "gauges.csv",
    ] {
        let (x, y) = (
            std::fs::read(a.join(f)).unwrap_or_else(|e| panic!("{f} in {a:?}: {e}")),
            std::fs::read(b.join(f)).unwrap_or_else(|e| panic!("{f} in {b:?}: {e}")),
        );
        assert!(x == y, "{f} differs between {a:?} and {b:?}");
    }
}

#[test]
fn a_flume_case_runs_the_mode_its_description_names() {
    // the default [numerics]: fast mode
    let case = built("numerics-fast", "");
    let text = std::fs::read_to_string(case.join("NUMERICS")).unwrap();
    assert!(text.contains("mode = \"fast\""), "{text}");
    let out = solver(&["-q"], &case, &[]);
    assert!(out.status.success(), "{:?}", out);
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("numerics from NUMERICS: fast mode, no density diffusion"),
        "{err}"
    );
    let bare = without_numerics(&case, "numerics-fast-bare");
    let out = solver(&["-q", "--fast"], &bare, &[]);
    assert!(out.status.success(), "{:?}", out);
    assert!(
        !String::from_utf8_lossy(&out.stderr).contains("numerics"),
        "a folder without NUMERICS says nothing new"
    );
    same_outputs(&case, &bare);

    // --faithful over the file: the plain run of the folder without it
    let faithful = without_numerics(&case, "numerics-faithful-flag");
    std::fs::copy(case.join("NUMERICS"), faithful.join("NUMERICS")).unwrap();
    let out = solver(&["-q", "--faithful"], &faithful, &[]);
    assert!(out.status.success(), "{:?}", out);
    assert!(
        String::from_utf8_lossy(&out.stderr)
            .contains("numerics the flag over NUMERICS: faithful mode"),
        "{:?}",
        out
    );
    let plain = without_numerics(&case, "numerics-plain");
    let out = solver(&["-q"], &plain, &[]);
    assert!(out.status.success(), "{:?}", out);
    same_outputs(&faithful, &plain);
    // and fast mode's run is not the faithful one (the test can fail)
    assert_ne!(
        std::fs::read(case.join("PART_0002")).unwrap(),
        std::fs::read(plain.join("PART_0002")).unwrap()
    );
}

#[test]
fn density_diffusion_comes_from_the_description() {
    let case = built(
        "numerics-delta",
        "density_diffusion = 0.1\ndensity_diffusion_hydrostatic = true\n",
    );
    let out = solver(&["-q"], &case, &[]);
    assert!(out.status.success(), "{:?}", out);
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains(
            "fast mode, density diffusion δ = 0.1 (Molteni & Colagrossi 2009, \
             hydrostatic-corrected as Fourtakas et al. 2019)"
        ),
        "{err}"
    );
    // the same run as the environment's switch on the folder without the file
    let bare = without_numerics(&case, "numerics-delta-bare");
    let out = solver(
        &["-q", "--fast"],
        &bare,
        &[
            ("SPHYSICS_FAST_DELTA", "0.1"),
            ("SPHYSICS_FAST_DELTA_HYDROSTATIC", "1"),
        ],
    );
    assert!(out.status.success(), "{:?}", out);
    same_outputs(&case, &bare);
    // the batched repulsive-force walk carries the diffusion term as the
    // scalar walk adds it: the same bytes
    let scalar = without_numerics(&case, "numerics-delta-scalar");
    std::fs::copy(case.join("NUMERICS"), scalar.join("NUMERICS")).unwrap();
    let out = solver(&["-q"], &scalar, &[("SPHYSICS_FAST_SCALAR", "1")]);
    assert!(out.status.success(), "{:?}", out);
    same_outputs(&case, &scalar);

    // two answers to one question are refused, before any frame is written
    let twice = without_numerics(&case, "numerics-delta-twice");
    for f in [
        "PART_0001",
        "PART_0002",
        "EPART",
        "DT",
        "ENERGY",
        "gauges.csv",
    ] {
        let _ = std::fs::remove_file(twice.join(f));
    }
    std::fs::copy(case.join("NUMERICS"), twice.join("NUMERICS")).unwrap();
    let out = solver(&["-q"], &twice, &[("SPHYSICS_FAST_DELTA", "0.2")]);
    assert!(!out.status.success());
    assert!(
        String::from_utf8_lossy(&out.stderr).contains("NUMERICS"),
        "{:?}",
        out
    );
    // the faithful mode cannot take the diffusion
    let out = solver(&["-q", "--faithful"], &twice, &[]);
    assert!(!out.status.success());
    assert!(
        String::from_utf8_lossy(&out.stderr).contains("needs fast mode"),
        "{:?}",
        out
    );
    assert!(!twice.join("PART_0001").exists());
}

#[test]
fn bad_numerics_are_refused_with_file_and_line() {
    // in the description: the builder refuses, naming the line
    let d = common::fresh_dir("numerics-bad-desc");
    std::fs::write(
        d.join("F.toml"),
        "dx = 0.04\n[numerics]\nmode = \"faithful\"\ndensity_diffusion = 0.1\n",
    )
    .unwrap();
    let out = sphysics(&["flume", "build", "F.toml", "case"], &d);
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("F.toml:4"), "{err}");
    assert!(err.contains("numerics.density_diffusion = 0.1"), "{err}");
    assert!(!d.join("case").exists());

    // in a case folder: the solver refuses, naming NUMERICS and the line
    let case = built("numerics-bad-file", "");
    for (text, want) in [
        ("mode = \"fast\"\ndensity_diffusion = 5\n", "NUMERICS:2"),
        ("mode = \"quick\"\n", "NUMERICS:1"),
        ("mode = \"fast\"\n\nsound = 3\n", "NUMERICS:3"),
    ] {
        std::fs::write(case.join("NUMERICS"), text).unwrap();
        let out = solver(&["-q"], &case, &[]);
        assert!(!out.status.success(), "{text:?}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains(want), "{text:?}: {err}");
        assert!(!case.join("PART_0001").exists(), "{text:?}");
    }
}

/// The dynamic boundary's walks take the density diffusion too: the
/// batched walk (AVX2 and portable) joins it to each fluid-fluid pair's
/// continuity term as the scalar walk does, so the three write the same
/// bytes, and the run differs from the one without it.
#[test]
fn density_diffusion_runs_on_the_dynamic_boundary() {
    let case = built_as(
        "numerics-delta-dbc",
        "boundary = \"dynamic\"\ndensity_diffusion = 0.1\ndensity_diffusion_hydrostatic = true\n",
    );
    let indat = std::fs::read_to_string(case.join("INDAT")).unwrap();
    assert_eq!(
        indat.lines().nth(4).map(str::trim),
        Some("2"),
        "iBC: {indat}"
    );
    let out = solver(&["-q"], &case, &[]);
    assert!(out.status.success(), "{:?}", out);
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("density diffusion δ = 0.1"), "{err}");
    for (tag, var) in [
        ("numerics-delta-dbc-scalar", "SPHYSICS_FAST_SCALAR"),
        ("numerics-delta-dbc-portable", "SPHYSICS_FAST_PORTABLE"),
    ] {
        let other = without_numerics(&case, tag);
        std::fs::copy(case.join("NUMERICS"), other.join("NUMERICS")).unwrap();
        let out = solver(&["-q"], &other, &[(var, "1")]);
        assert!(out.status.success(), "{:?}", out);
        same_outputs(&case, &other);
    }
    let off = without_numerics(&case, "numerics-delta-dbc-off");
    std::fs::write(off.join("NUMERICS"), "mode = \"fast\"\n").unwrap();
    let out = solver(&["-q"], &off, &[]);
    assert!(out.status.success(), "{:?}", out);
    assert_ne!(
        std::fs::read(case.join("PART_0002")).unwrap(),
        std::fs::read(off.join("PART_0002")).unwrap(),
        "the diffusion changes the run"
    );
}

/// The damped start (`settle_time`) is fast mode's: `--faithful` on a
/// folder whose NUMERICS asks for it is refused before any frame is
/// written, the plain run names it, and a negative length is refused with
/// its line. (Asked for, it runs with the seed's repulsive-force walls too.)
#[test]
fn the_damped_start_needs_fast_mode() {
    let case = built("numerics-settle", "settle_time = 0.3\n");
    let text = std::fs::read_to_string(case.join("NUMERICS")).unwrap();
    assert!(text.contains("settle_time = 0.3"), "{text}");
    let out = solver(&["-q", "--faithful"], &case, &[]);
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("settle_time = 0.3 needs fast mode"), "{err}");
    assert!(!case.join("PART_0001").exists());
    let out = solver(&["-q"], &case, &[]);
    assert!(out.status.success(), "{:?}", out);
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("a damped start of 0.3 s"), "{err}");
    std::fs::write(case.join("NUMERICS"), "mode = \"fast\"\nsettle_time = -1\n").unwrap();
    let out = solver(&["-q"], &case, &[]);
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("NUMERICS:2") && err.contains("not valid"),
        "{err}"
    );
}
