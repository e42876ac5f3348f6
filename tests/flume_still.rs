//! A still flume (issue 24): the paddle held at rest, water 0.40 m deep,
//! built with `sphysics flume build` and run in fast mode. At rest every
//! gauge must read the still-water level and every transducer the
//! hydrostatic pressure rho g (h - z) under water and nothing above it.
//!
//! The CI version is a flume shortened to 2 m (paddle to wall) at
//! dx = 0.02 (2,148 particles, 1.5 s simulated, about 25 s of CPU), with the
//! default structure and transducers and three gauges 1.5, 1.0 and 0.6 m
//! from the wall; the full-length flume (17 m, 17,898 particles, 2 s, about
//! 4 min of CPU) is `still_flume_full_length`, ignored.
//!
//! Measured (short flume, dx = 0.02, statistics from 0.5 s, the commit
//! that added this file; this test's 1.5 s: gauges' mean +0.15 to +1.37 mm,
//! |extreme| 3.86 mm; P002 +0.32 %, std 2.14 %; P003 +1.74 %, 2.49 %; 29 s
//! CPU, 54 s wall on the shared machine). Run to 2 s: gauges' mean +0.36 to
//! +1.14 mm, extremes -2.1 and +3.9 mm (the short flume rings in its seiche after the bed's
//! repulsive force lifts the bottom row 0.6 mm and the column settles 1.1 mm
//! higher); P002 (z = 0.14) +0.4 % with a standard deviation of 2.1 %,
//! P003 (z = 0.285) +1.7 %, 2.5 %; P006 (z = 0.335) -3.1 %, 4.5 %; P007
//! (z = 0.385, 15 mm under the surface) reads 0: the water pulls away
//! from the top of the repulsive-force wall (fluid fraction at the face
//! under half a full lattice's), so its face counts as dry; every dry
//! transducer (P008 on the wall at 0.435, the platform's at 0.45) exactly 0.
//! Before the issue-24 changes the same flume read +11 mm at the gauges,
//! P002 +4.8 %, P003 +15.5 %, P006 -5.3 %, P007 +51 % and 127 to 145 Pa dry.
//! Bounds: the issue's (3 %, standard deviation 3 %, dry |p| < 20 Pa) where
//! they are met; the gauges' and P006's from the measurement.

mod common;

use std::path::{Path, PathBuf};
use std::process::Command;

const RHO_G: f64 = 1000.0 * 9.81;
const DEPTH: f64 = 0.40;

/// The still flume's description with the seed's numerics: `distance`
/// from paddle to wall, gauges at `gauges` m from the wall, the default
/// structure and transducers.
fn description(dx: f64, tmax: f64, distance: f64, gauges: &[f64]) -> String {
    // the figures here are of the seed's numerics (repulsive-force walls,
    // laminar + SPS, sound-speed coefficient 16, h coefficient 0.92), which
    // the flume's defaults
    // no longer are; the table is last, so that callers may add keys to it
    flume_text(
        dx,
        tmax,
        distance,
        gauges,
        "sound_coefficient = 16.0\nh_coefficient = 0.92\n",
        REPULSIVE,
    )
}

/// [`description`] with `top` (top-level keys) and `numerics` (the
/// `[numerics]` table, last) given.
fn flume_text(
    dx: f64,
    tmax: f64,
    distance: f64,
    gauges: &[f64],
    top: &str,
    numerics: &str,
) -> String {
    let mut t = format!(
        "dx = {dx}\ndepth = {DEPTH}\ntmax = {tmax}\nout = {tmax}\n{top}\
         [paddle]\nseries = \"still.txt\"\ndistance = {distance}\n"
    );
    for (k, g) in gauges.iter().enumerate() {
        t.push_str(&format!(
            "[[gauge]]\nname = \"G{}\"\nposition = {g}\n",
            k + 1
        ));
    }
    t.push_str(numerics);
    t
}

/// The `[numerics]` of the seed's flume.
const REPULSIVE: &str = "[numerics]\nboundary = \"repulsive\"\nviscosity = \"laminar_sps\"\n";

/// Builds the flume of `text` (its paddle held at rest) in a fresh folder;
/// returns the folder and the case.
fn build(tag: &str, text: &str) -> (PathBuf, PathBuf) {
    // two samples of the rest position: the paddle then holds it
    build_with(tag, text, "0\n0\n")
}

/// [`build`] with `series` as the paddle's series file (`still.txt`).
fn build_with(tag: &str, text: &str, series: &str) -> (PathBuf, PathBuf) {
    let d = common::fresh_dir(tag);
    std::fs::write(d.join("FLUME.toml"), text).unwrap();
    std::fs::write(d.join("still.txt"), series).unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_sphysics"))
        .args(["flume", "build", "FLUME.toml", "case"])
        .current_dir(&d)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let case = d.join("case");
    (d, case)
}

/// Runs sphysics2d with `flags` in `case` and asserts that it is refused
/// (exit status 1, `what` on stderr) before any frame is written.
fn refused(case: &Path, flags: &[&str], what: &str) {
    let out = Command::new(env!("CARGO_BIN_EXE_sphysics2d"))
        .args(flags)
        .current_dir(case)
        .env_remove("SPHYSICS_FAST_DELTA")
        .env_remove("SPHYSICS_FAST_DELTA_HYDROSTATIC")
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{flags:?}: {err}");
    assert!(err.contains(what), "{err}");
    // a message broken over source lines without its continuation reads
    // with a run of spaces in the middle of a sentence
    assert!(
        !err.contains("  "),
        "a run of spaces in the message: {err:?}"
    );
    assert!(
        !case.join("PART_0001").exists(),
        "no frame before the refusal"
    );
}

/// Builds the flume `text` twice (folders `{tag}-threads1`, `-threads2`),
/// runs it at one and at two threads, and asserts that EPART, the probes'
/// files and DT are the same bytes.
fn same_at_one_and_two_threads(tag: &str, text: &str) {
    let mut outs = Vec::new();
    for threads in ["1", "2"] {
        let (d, case) = build(&format!("{tag}-threads{threads}"), text);
        solve(&case, &["-q", "--threads", threads]);
        let files: Vec<Vec<u8>> = ["EPART", "gauges.csv", "pressure.csv", "DT"]
            .iter()
            .map(|f| std::fs::read(case.join(f)).unwrap())
            .collect();
        outs.push(files);
        common::cleanup(&d);
    }
    assert!(outs[0] == outs[1], "1 and 2 threads differ");
}

/// Runs `sphysics2d args` in `case` (without the environment's density
/// diffusion, so the case's NUMERICS decides); its stderr.
fn solve(case: &Path, args: &[&str]) -> String {
    solve_with(case, args, None)
}

/// [`solve`] with the environment's `switch` (e.g. `SPHYSICS_FAST_SCALAR`)
/// set to 1; the walks' other switches unset.
fn solve_with(case: &Path, args: &[&str], switch: Option<&str>) -> String {
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_sphysics2d"));
    cmd.args(args).current_dir(case);
    for v in [
        "SPHYSICS_FAST_DELTA",
        "SPHYSICS_FAST_DELTA_HYDROSTATIC",
        "SPHYSICS_FAST_SCALAR",
        "SPHYSICS_FAST_PORTABLE",
    ] {
        cmd.env_remove(v);
    }
    if let Some(v) = switch {
        cmd.env(v, "1");
    }
    let out = cmd.output().unwrap();
    let err = String::from_utf8_lossy(&out.stderr).into_owned();
    assert!(out.status.success(), "{err}");
    err
}

/// Builds and runs the flume of `text` in fast mode in a fresh folder;
/// returns the folder and the case.
fn build_and_run(tag: &str, text: &str) -> (PathBuf, PathBuf) {
    let (d, case) = build(tag, text);
    solve(&case, &["--fast", "-q"]);
    (d, case)
}

/// Header and rows of a probe series, rows from `t0` on.
fn series(p: &Path, t0: f64) -> (Vec<String>, Vec<Vec<f64>>) {
    let text = std::fs::read_to_string(p).unwrap();
    let mut lines = text.lines();
    let head = lines.next().unwrap().split(',').map(String::from).collect();
    let rows = lines
        .map(|l| {
            l.split(',')
                .map(|v| v.parse().unwrap())
                .collect::<Vec<f64>>()
        })
        .filter(|r| r[0] >= t0)
        .collect();
    (head, rows)
}

fn mean_std(v: &[f64]) -> (f64, f64) {
    let m = v.iter().sum::<f64>() / v.len() as f64;
    let s = (v.iter().map(|x| (x - m) * (x - m)).sum::<f64>() / v.len() as f64).sqrt();
    (m, s)
}

/// The transducers' levels and whether each is on the wall (from PROBES).
fn transducers(case: &Path) -> Vec<(String, f64, bool)> {
    let p: toml::Value = std::fs::read_to_string(case.join("PROBES"))
        .unwrap()
        .parse()
        .unwrap();
    p["transducer"]
        .as_array()
        .unwrap()
        .iter()
        .map(|t| {
            (
                t["name"].as_str().unwrap().to_string(),
                t["z"].as_float().unwrap(),
                t["normal"][0].as_float().unwrap() < -0.5,
            )
        })
        .collect()
}

/// Bounds of one check: gauges' |mean| and |extreme| (m); wall transducers
/// at least `deep` under the surface: |mean error| and standard deviation
/// (parts of rho g (h - z)); dry ones' |p| (Pa).
struct Bounds {
    gauge_mean: f64,
    gauge_extreme: f64,
    deep: f64,
    err: f64,
    std: f64,
    dry: f64,
}

impl Bounds {
    /// The issue's bounds for the transducers (0.1 m and more under the
    /// surface: 3 % error, 3 % standard deviation; dry under 20 Pa) with
    /// the gauges' given.
    fn of_issue(gauge_mean: f64, gauge_extreme: f64) -> Bounds {
        Bounds {
            gauge_mean,
            gauge_extreme,
            deep: 0.1,
            err: 0.03,
            std: 0.03,
            dry: 20.0,
        }
    }
}

fn check(case: &Path, b: &Bounds) {
    let (gh, g) = series(&case.join("gauges.csv"), 0.5);
    assert!(g.len() > 100, "{} gauge rows", g.len());
    for (j, name) in gh.iter().enumerate().skip(1) {
        let v: Vec<f64> = g.iter().map(|r| r[j]).collect();
        let (m, _) = mean_std(&v);
        let ext = v.iter().fold(0.0f64, |a, x| a.max(x.abs()));
        eprintln!(
            "gauge {name}: mean {:+.2} mm, |extreme| {:.2} mm",
            m * 1e3,
            ext * 1e3
        );
        assert!(m.abs() < b.gauge_mean, "gauge {name}: mean {m}");
        assert!(ext < b.gauge_extreme, "gauge {name}: extreme {ext}");
    }
    let (ph, p) = series(&case.join("pressure.csv"), 0.5);
    let list = transducers(case);
    let mut checked = 0;
    for (j, name) in ph.iter().enumerate().skip(1) {
        let (_, z, wall) = list.iter().find(|t| &t.0 == name).unwrap();
        let v: Vec<f64> = p.iter().map(|r| r[j]).collect();
        let (m, s) = mean_std(&v);
        if *z > DEPTH {
            let worst = v.iter().fold(0.0f64, |a, x| a.max(x.abs()));
            eprintln!("{name} (z = {z}, dry): |p| at most {worst:.1} Pa");
            assert!(worst < b.dry, "{name}: dry, reads up to {worst} Pa");
        } else if *wall && DEPTH - z >= b.deep {
            let want = RHO_G * (DEPTH - z);
            let (err, sd) = (m / want - 1.0, s / want);
            eprintln!(
                "{name} (z = {z}): mean {m:.1} Pa, want {want:.1}: {:+.2} %, std {:.2} %",
                100.0 * err,
                100.0 * sd
            );
            assert!(err.abs() < b.err, "{name}: error {err}");
            assert!(sd < b.std, "{name}: standard deviation {sd}");
            checked += 1;
        } else {
            eprintln!("{name} (z = {z}): mean {m:.1} Pa, std {s:.1} (not checked)");
        }
    }
    assert!(checked >= 4, "{checked} wall transducers checked");
}

/// P002/P463 (z = 0.14) and P003/P465 (0.285) against the issue's 3 %:
/// 0.115 m and more under the surface; P006/P470 (0.335, 0.065 m under)
/// read -3.1 % / -3.3 % with a standard deviation of 4.5 % / 4.7 %, so the
/// deep limit leaves them out, and the 1 mm gauge goal is not met by the
/// short flume's seiche (bounds from the measurement above: mean 1.5 mm
/// against +1.37 measured, extreme 5 mm against 3.86).
#[test]
fn still_flume_reads_level_hydrostatic_and_dry() {
    let text = description(0.02, 1.5, 2.0, &[1.5, 1.0, 0.6]);
    let (d, case) = build_and_run("flume-still", &text);
    check(&case, &Bounds::of_issue(1.5e-3, 5e-3));
    common::cleanup(&d);
}

/// The flume's default numerics at rest (the dynamic boundary six rows
/// deep, h coefficient 1.2, artificial viscosity α = 0.01, density
/// diffusion δ = 0.1 in the hydrostatic form, sound-speed coefficient 12,
/// no viscosity between the water and the boundary),
/// the short flume of [`still_flume_reads_level_hydrostatic_and_dry`]: the
/// issue's bounds for the transducers 0.1 m and more under the surface and
/// the dry ones; the gauges' means within 2 mm (G1 stands 0.5 m from the
/// paddle and reads +1.7 mm), their extremes bounded by the short flume's
/// seiche as there. Measured over 0.5-2 s: gauges' mean +1.74, -0.18,
/// -0.49 mm, extremes 3.77 mm; P002 -1.01 %, std 1.12 %; P003 -1.67 %,
/// 1.49 %; P006 (0.065 m under) +3.62 %, 2.71 %; P007 -16 %, 17.6 %; dry 0.
/// This test's 1.5 s: gauges' mean +1.63, -0.46, -1.19 mm, extremes
/// 3.77 mm; P002 -0.69 %, std 1.08 %; P003 -1.98 %, 1.56 %; dry 0. (Those
/// figures are of the walls with the viscosity's friction; without it, the
/// default since: gauges' mean +1.90, -0.47, -1.54 mm, extremes 4.12 mm;
/// P002 -0.65 %, std 1.01 %; P003 -2.68 %, 1.69 %; dry 0.) Those are of
/// the platform whose rows ran under its underside, a lid over the water
/// by the wall; with the rows above it and the damped start (0.3 s, the
/// defaults since): gauges' mean -0.62, -1.44, -1.38 mm, extremes 2.24 mm;
/// P002 -1.35 %, std 1.02 %; P003 -1.61 %, 1.80 %; P006 +0.48 %, 0.76 %;
/// dry 0. Without the damped start the column rings in its acoustic mode
/// and P003's std is 3.52 % (docs/flume.md, "a damped start"). With the
/// paddle's front layer kept in front (the default since): gauges' mean
/// -0.75, -0.97, -1.05 mm, extremes 1.88 mm; P002 -1.21 %, std 0.96 %;
/// P003 -1.33 %, 1.63 %; P006 +0.92 %, 0.84 %.
/// With the seed's h coefficient 0.92 the standard deviations were
/// 2.1-2.3 %, with the original's two staggered rows 5.3-6.6 %, and
/// without the density diffusion 3.4-4.5 % (docs/flume.md).
#[test]
fn the_default_flume_at_rest_reads_level_hydrostatic_and_dry() {
    let text = flume_text(0.02, 1.5, 2.0, &[1.5, 1.0, 0.6], "", "");
    let (d, case) = build_and_run("flume-still-default", &text);
    let numerics = std::fs::read_to_string(case.join("NUMERICS")).unwrap();
    assert!(numerics.contains("density_diffusion = 0.1"), "{numerics}");
    assert!(
        numerics.contains("boundary_viscosity_factor = 0.0"),
        "{numerics}"
    );
    assert!(numerics.contains("settle_time = 0.3"), "{numerics}");
    check(&case, &Bounds::of_issue(2e-3, 5e-3));
    common::cleanup(&d);
}

/// The full-length still flume of the issue (17 m, the nine default gauges,
/// dx = 0.02, 2 s) against the issue's own targets: every gauge sample
/// within 1 mm after 0.5 s, wall transducers 0.1 m or more under the
/// surface within 3 % with a standard deviation under 3 %, dry |p| < 20 Pa.
/// About 4 min of CPU, so not in CI: `cargo test --test flume_still --
/// --ignored`. It does not pass yet (the acceptance check of what is left
/// of issue 24). Measured (0.5 to 2 s): gauges' mean -0.35 to +0.14 mm, but
/// extremes -2.57 mm (G1A, 1.27 m from the paddle, near 2 s) to +1.51 mm
/// (G3C; G2A-G2C within 0.92 mm); P002 -2.3 %, std 2.5 %; P003 +1.7 %,
/// std 3.3 % (P465 3.6 %); P006 -7.3 %, std 7.2 % (0.065 m under the
/// surface, not checked); P007 0; dry 0.
#[test]
#[ignore]
fn still_flume_full_length() {
    let gauges = [15.73, 15.63, 15.43, 11.73, 11.63, 11.43, 4.14, 4.04, 3.84];
    let text = description(0.02, 2.0, 17.0, &gauges);
    let (d, case) = build_and_run("flume-still-full", &text);
    check(&case, &Bounds::of_issue(1e-3, 1e-3));
    common::cleanup(&d);
}

/// [`still_flume_full_length`] with the flume's default numerics (dynamic
/// boundary six rows deep, artificial viscosity, density diffusion, h
/// coefficient 1.2): the issue's targets on the whole flume. Ignored for
/// its time as the other (about 50 s of CPU); it does not pass yet.
/// Measured (0.5 to 2 s): the three gauges 1.3-1.6 m from the paddle
/// -1.07 to -1.17 mm on average (extremes to -1.76 mm), the other six
/// -0.17 to -0.43 mm (extremes -0.92 to +0.49 mm); P002 -0.9 %, std 1.4 %;
/// P003 -1.5 %, std 1.5 %; P006 +3.9 %, std 3.1 % (not checked); every
/// dry transducer 0. With the platform's rows above its underside and the
/// damped start: gauges' means -0.34 to -0.97 mm, but a trough from the
/// paddle reaches -2.37 mm at G1A (1.3 s) and -1.22 mm at G3C; P002
/// -1.49 %, std 1.09 %; P003 -1.76 %, 1.68 %; P006 +1.25 %, 1.13 %; dry 0.
/// With the paddle's front layer kept in front: means -0.43 to -0.84 mm,
/// extremes -1.42 mm (G1C), -1.14 mm (G2A), -1.09 mm (G3); P002 -1.47 %,
/// std 1.08 %; P003 -1.74 %, 1.67 %; P006 +1.29 %, 1.10 %; dry 0.
#[test]
#[ignore]
fn still_flume_full_length_defaults() {
    let gauges = [15.73, 15.63, 15.43, 11.73, 11.63, 11.43, 4.14, 4.04, 3.84];
    let text = flume_text(0.02, 2.0, 17.0, &gauges, "", "");
    let (d, case) = build_and_run("flume-still-full-defaults", &text);
    check(&case, &Bounds::of_issue(1e-3, 1e-3));
    common::cleanup(&d);
}

/// Builds and runs the short still flume with density diffusion δ = 0.1
/// (the description's `[numerics]`, the hydrostatic form when
/// `hydrostatic`); the
/// wall transducers' (mean error, standard deviation) as parts of
/// rho g (h - z), by name.
fn with_diffusion(tag: &str, hydrostatic: bool) -> Vec<(String, f64, f64)> {
    let text = format!(
        "{}\nmode = \"fast\"\ndensity_diffusion = 0.1\n\
         density_diffusion_hydrostatic = {hydrostatic}\n",
        description(0.02, 1.5, 2.0, &[1.0])
    );
    let (d, case) = build(tag, &text);
    let err = solve(&case, &["-q"]);
    assert!(err.contains("density diffusion δ = 0.1"), "{err}");
    let (ph, p) = series(&case.join("pressure.csv"), 0.5);
    let list = transducers(&case);
    let mut v = Vec::new();
    for (j, name) in ph.iter().enumerate().skip(1) {
        let (_, z, wall) = list.iter().find(|t| &t.0 == name).unwrap();
        if *wall && *z < DEPTH {
            let x: Vec<f64> = p.iter().map(|r| r[j]).collect();
            let (m, s) = mean_std(&x);
            let want = RHO_G * (DEPTH - z);
            eprintln!(
                "{tag} {name}: {:+.2} %, std {:.2} %",
                100.0 * (m / want - 1.0),
                100.0 * s / want
            );
            v.push((name.clone(), m / want - 1.0, s / want));
        }
    }
    common::cleanup(&d);
    v
}

/// Fast mode's density diffusion (`SPHYSICS_FAST_DELTA=0.1`) on the still
/// flume: it damps the pressure noise (P006, 0.065 m under the surface:
/// standard deviation 4.5 % without it), and the plain Molteni-Colagrossi
/// term diffuses the hydrostatic density gradient itself, so the deep
/// transducer P002 drifts low, which the hydrostatic correction (Fourtakas
/// et al. 2019) avoids. Measured to 2 s (from 0.5 s): P002 +0.4 % off,
/// -7.1 % with the plain term, -2.7 % with the corrected one; P006's
/// standard deviation 4.5 %, 2.4 %, 2.0 %. This test's 1.5 s: P002 -6.17 %
/// plain, -1.87 % corrected; P006's standard deviation 1.65 % and 1.40 %
/// (and P003 +2.7 % / +3.9 %: the diffusion does not cure the wall's
/// offsets). About 60 s of CPU for the two runs.
#[test]
fn density_diffusion_damps_noise_and_the_corrected_form_keeps_hydrostatic() {
    let plain = with_diffusion("flume-still-delta", false);
    let hydro = with_diffusion("flume-still-delta-h", true);
    let get = |v: &[(String, f64, f64)], n: &str| v.iter().find(|t| t.0 == n).unwrap().clone();
    let (p2, h2) = (get(&plain, "P002"), get(&hydro, "P002"));
    let (p6, h6) = (get(&plain, "P006"), get(&hydro, "P006"));
    assert!(p2.1 < -0.05, "plain term: P002 {}", p2.1);
    assert!(h2.1.abs() < 0.04, "corrected term: P002 {}", h2.1);
    assert!(h2.1.abs() < p2.1.abs() / 2.0);
    assert!(p6.2 < 0.03 && h6.2 < 0.03, "P006 std {} {}", p6.2, h6.2);
}

/// Density diffusion lives in fast mode's Verlet-list walks only: a case
/// that takes another path (here kernel correction, on the faithful sweep)
/// is refused, not run without it.
#[test]
fn density_diffusion_off_its_walk_is_refused() {
    let own = common::own_golden_dir().join("gauss_verlet");
    let case = common::generate_file(&own, &own.join("case.txt"), "delta-kc");
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_sphysics2d"))
        .arg("--fast")
        .current_dir(&case)
        .env("SPHYSICS_FAST_DELTA", "0.1")
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{err}");
    assert!(
        err.contains("runs only in fast mode's Verlet-list walks"),
        "{err}"
    );
    assert!(
        !case.join("PART_0001").exists(),
        "no frame before the refusal"
    );
    common::cleanup(&case);
}

/// The `[numerics]` of the extrapolated wall pressure (with the walls'
/// friction of the flume's defaults when it was measured, before
/// `boundary_viscosity_factor`: without it G1, 0.5 m from the paddle, reads
/// +2.03 mm against the 2 mm bound).
const EXTRAPOLATED: &str =
    "[numerics]\nwall_pressure = \"extrapolated\"\nboundary_viscosity_factor = 1.0\n";

/// The short still flume of [`the_default_flume_at_rest_reads_level_hydrostatic_and_dry`]
/// with `wall_pressure = "extrapolated"` (the fixed walls' pressure raised
/// to what the fluid within reach extrapolates to, Adami et al. 2012): no
/// particle leaves through a wall and the issue's still-flume bounds hold.
/// The pure replacement (the walls' pressure set to the extrapolation, not
/// raised to it) let the water out through the toe's corners within 0.3 s
/// (gauges -16 to -26 mm by 1.5 s), which this test would catch. Measured
/// (1.5 s, from 0.5 s): gauges' mean +1.84, -0.26, -1.31 mm, extremes
/// 4.31 mm; P002 -0.29 %, std 0.95 %; P003 -1.50 %, 1.46 %; P006 +3.41 %,
/// 3.37 %; dry 0 (the continuity equation's: -0.69 %, -1.98 %, +3.05 %).
/// With the platform's rows above its underside and the damped start:
/// gauges' mean -0.67, -1.44, -1.25 mm, extremes 2.28 mm; P002 -0.82 %,
/// std 0.79 %; P003 -1.09 %, 1.36 %; P006 +1.33 %, 1.42 % (one thread;
/// 3.19 % P003 std without the damped start); with the paddle's front
/// layer kept: gauges' mean -0.82, -0.85, -0.85 mm, extremes 1.55 mm;
/// P002 -0.66 %, std 0.77 %; P003 -0.79 %, 1.16 %; P006 +1.83 %, 1.61 %.
#[test]
fn extrapolated_wall_pressure_holds_the_still_flume() {
    let text = flume_text(0.02, 1.5, 2.0, &[1.5, 1.0, 0.6], "", EXTRAPOLATED);
    let (d, case) = build("flume-still-extrapolated", &text);
    let err = solve(&case, &["-q", "--threads", "2"]);
    assert!(err.contains("extrapolated from the fluid"), "{err}");
    assert!(!err.contains("left the box"), "{err}");
    check(&case, &Bounds::of_issue(2e-3, 5e-3));
    common::cleanup(&d);
}

/// The extrapolated wall pressure gives the same bytes at one and two
/// threads (its sums follow the list's walk, not the workers): a 0.1 s run
/// of the short still flume.
#[test]
fn extrapolated_wall_pressure_is_the_same_at_any_thread_count() {
    let text = flume_text(0.02, 0.1, 2.0, &[1.0], "", EXTRAPOLATED);
    same_at_one_and_two_threads("flume-extrapolated", &text);
}

/// `wall_pressure = "extrapolated"` lives in fast mode's dynamic-boundary
/// walk only: a case on another path (kernel correction, on the faithful
/// sweep) is refused before any frame is written, and so is `--faithful`.
#[test]
fn extrapolated_wall_pressure_off_its_walk_is_refused() {
    let own = common::own_golden_dir().join("gauss_verlet");
    let case = common::generate_file(&own, &own.join("case.txt"), "wall-pressure-kc");
    std::fs::write(case.join("NUMERICS"), "wall_pressure = \"extrapolated\"\n").unwrap();
    for flags in [&["-q"][..], &["-q", "--faithful"][..]] {
        refused(&case, flags, "wall_pressure = \"extrapolated\"");
    }
    common::cleanup(&case);
}

/// The `[numerics]` of the hydrostatic-corrected Shepard filter (with the
/// walls' friction of the flume's defaults when it was measured, before
/// `boundary_viscosity_factor`: without it G1, 0.5 m from the paddle, reads
/// +2.17 mm against the 2 mm bound).
const FILTER_HYDROSTATIC: &str =
    "[numerics]\ndensity_filter_hydrostatic = true\nboundary_viscosity_factor = 1.0\n";

/// The short still flume of [`the_default_flume_at_rest_reads_level_hydrostatic_and_dry`]
/// with `density_filter_hydrostatic = true` (the Shepard filter's sums of
/// the density's departure from the hydrostatic profile): the issue's
/// still-flume bounds hold, and the stderr line names it. Measured (1.5 s,
/// from 0.5 s): gauges' mean +1.84, -0.10, -0.96 mm, extremes 4.50 mm;
/// P002 +2.04 %, std 0.69 %; P003 -1.41 %, 1.29 %; P006 +4.1 %, 3.2 %; dry
/// 0 (the drift it takes away shows over seconds: docs/flume.md, "What
/// makes the pressure at rest drift"). With the platform's rows above its
/// underside and the damped start: gauges' mean -0.65, -1.05, -1.02 mm,
/// extremes 1.77 mm; P002 +1.21 %, std 0.35 %; P003 -1.11 %, 1.53 %; P006
/// +1.13 %, 0.74 % (one thread; 3.46 % P003 std without the damped start);
/// with the paddle's front layer kept: gauges' mean -0.65, -0.55,
/// -0.67 mm, extremes 1.11 mm; P002 +1.37 %, std 0.33 %; P003 -0.80 %,
/// 1.28 %; P006 +1.59 %, 0.92 %.
#[test]
fn hydrostatic_shepard_filter_holds_the_still_flume() {
    let text = flume_text(0.02, 1.5, 2.0, &[1.5, 1.0, 0.6], "", FILTER_HYDROSTATIC);
    let (d, case) = build("flume-still-filter-hydrostatic", &text);
    let numerics = std::fs::read_to_string(case.join("NUMERICS")).unwrap();
    assert!(
        numerics.contains("density_filter_hydrostatic = true"),
        "{numerics}"
    );
    let err = solve(&case, &["-q", "--threads", "2"]);
    assert!(
        err.contains("the Shepard filter hydrostatic-corrected"),
        "{err}"
    );
    check(&case, &Bounds::of_issue(2e-3, 5e-3));
    common::cleanup(&d);
}

/// The hydrostatic-corrected Shepard filter gives the same bytes at one and
/// two threads (its sums follow the list's walk): a 0.1 s run of the short
/// still flume (a dozen filter passes).
#[test]
fn hydrostatic_shepard_filter_is_the_same_at_any_thread_count() {
    let text = flume_text(0.02, 0.1, 2.0, &[1.0], "", FILTER_HYDROSTATIC);
    same_at_one_and_two_threads("flume-filter-hydrostatic", &text);
}

/// `density_filter_hydrostatic = true` lives in fast mode's filter walk
/// only: a case on another path (kernel correction, on the faithful sweep)
/// is refused before any frame is written, and so is `--faithful`; so is a
/// flume case whose INDAT asks for the MLS filter instead of Shepard's.
#[test]
fn hydrostatic_shepard_filter_off_its_walk_is_refused() {
    let own = common::own_golden_dir().join("gauss_verlet");
    let case = common::generate_file(&own, &own.join("case.txt"), "filter-hydrostatic-kc");
    std::fs::write(case.join("NUMERICS"), "density_filter_hydrostatic = true\n").unwrap();
    refused(
        &case,
        &["-q"],
        "density_filter_hydrostatic = true runs only",
    );
    refused(&case, &["-q", "--faithful"], "needs fast mode");
    common::cleanup(&case);
    // the flume's INDAT with the MLS filter (its third line)
    let text = flume_text(0.02, 0.05, 2.0, &[1.0], "", FILTER_HYDROSTATIC);
    let (d, case) = build("flume-filter-hydrostatic-mls", &text);
    let indat = std::fs::read_to_string(case.join("INDAT")).unwrap();
    let mut lines: Vec<&str> = indat.lines().collect();
    assert_eq!(lines[2].trim(), "1", "INDAT's filter line: {indat}");
    lines[2] = "           2";
    std::fs::write(case.join("INDAT"), lines.join("\n") + "\n").unwrap();
    refused(&case, &["-q"], "with the Shepard filter");
    common::cleanup(&d);
}

/// The `[numerics]` of walls and bed without friction (the viscosity
/// between the water and the dynamic boundary's particles times 0).
const FREE_SLIP: &str = "[numerics]\nboundary_viscosity_factor = 0.0\n";

/// Walls without friction give the same bytes at one and two threads, on
/// the scalar walk (`SPHYSICS_FAST_SCALAR=1`) as on the batched one, and
/// with the portable steps as with the AVX2 ones, and not those of the
/// walls with friction: a 0.2 s run of the short flume with
/// its paddle moving (so that the water slides along the bed).
#[test]
fn free_slip_walls_are_the_same_on_every_walk() {
    let run = |tag: &str, numerics: &str, threads: &str, switch: Option<&str>| -> Vec<Vec<u8>> {
        // a moving paddle: from rest to 2 cm and back
        let t = flume_text(0.02, 0.2, 2.0, &[1.0], "", numerics).replace(
            "series = \"still.txt\"",
            "series = \"still.txt\"\nrate = 20.0",
        );
        let (d, case) = build_with(tag, &t, "0\n0.005\n0.01\n0.02\n0.01\n0\n");
        solve_with(&case, &["-q", "--threads", threads], switch);
        let files = ["EPART", "gauges.csv", "DT"]
            .iter()
            .map(|f| std::fs::read(case.join(f)).unwrap())
            .collect();
        common::cleanup(&d);
        files
    };
    let one = run("free-slip-1", FREE_SLIP, "1", None);
    let same = |tag, threads, switch| one == run(tag, FREE_SLIP, threads, switch);
    assert!(same("free-slip-2", "2", None), "1 and 2 threads differ");
    assert!(
        same("free-slip-scalar", "1", Some("SPHYSICS_FAST_SCALAR")),
        "scalar and batched walks differ"
    );
    assert!(
        same("free-slip-portable", "1", Some("SPHYSICS_FAST_PORTABLE")),
        "AVX2 and portable steps differ"
    );
    // the flume's default for the dynamic boundary in fast mode is 0: the
    // factor 1 written out is the original's viscosity at the walls
    let with_friction = "[numerics]\nboundary_viscosity_factor = 1.0\n";
    assert!(
        one != run("free-slip-off", with_friction, "1", None),
        "the factor changed nothing"
    );
}

/// `boundary_viscosity_factor` lives in fast mode's dynamic-boundary walk
/// only: a case on another path (kernel correction, on the faithful sweep)
/// is refused before any frame is written, and so is `--faithful`.
#[test]
fn free_slip_walls_off_their_walk_are_refused() {
    let own = common::own_golden_dir().join("gauss_verlet");
    let case = common::generate_file(&own, &own.join("case.txt"), "free-slip-kc");
    std::fs::write(case.join("NUMERICS"), "boundary_viscosity_factor = 0.0\n").unwrap();
    refused(&case, &["-q"], "boundary_viscosity_factor = 0 runs only");
    refused(&case, &["-q", "--faithful"], "needs fast mode");
    common::cleanup(&case);
}
