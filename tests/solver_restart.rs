//! Checkpointing and restart, on golden case1's steps run (`steps/case.txt`:
//! a frame after every step, 30 steps to tmax = 0.005), made with OUR
//! generator.
//!
//! How the original restarts (getdata_2D.f, SPHYSICS_2D.f): with
//! i_restartRun >= 1 getdata reads RESTART (`itime, time, ngrab, dt` of the
//! last frame, format `(i8,e16.8,i8,e16.8)`; the generator writes one with
//! itime = 0 for i_restartRun = 2). If it holds itime > 0 the run goes on
//! from frame `PART_<ngrab>` and Floating_Bodies.RESTART instead of IPART
//! and Floating_Bodies.txt; else it is a new run. i_restartRun = 1 and 3
//! (restarts) append to DT, 0 and 2 start DT anew; every run writes RESTART
//! at each frame. So a checkpointed run is: generate with 2, run; later
//! generate with 3 (or 1) and a larger tmax in the same folder, run again.
//!
//! The original does NOT continue a run bit for bit: run that way with the
//! reference build (gfortran 12.2 -O3, unchanged source), 15 steps and a
//! restart to 30 steps give PART_0001..PART_0015 identical to the
//! uninterrupted run, but PART_0016 already differs in 3686 of 5123
//! particles (u, w up to 1e-6, p up to 0.37 Pa, x, z in the last digit), and
//! every later frame, EPART, DT and ENERGY differ too. The reasons are in the
//! restart itself:
//! - the state is read back from the frame file, `(7e16.8)`: 8 significant
//!   digits, while a binary32 value needs 9 to be recovered, so positions,
//!   velocities, densities and masses are the frame's rounded values (and the
//!   pressure is recomputed from the rounded density by the equation of
//!   state); time and dt come from RESTART with 8 digits too;
//! - the thermal energy TEp is set to 0 for every particle at every start;
//! - the energy counter grab_E restarts at 0 and `call energy` runs before the
//!   loop, and ENERGY is opened anew: the restarted ENERGY starts with a line
//!   at the restart time and then falls on other steps;
//! - DT is appended to after the first run's last line, which is its EPART
//!   record: the restarted DT holds one line more (the state at step 15)
//!   than the uninterrupted one.
//!
//! (The boundary-correction counter nstep_DBC also restarts at 0; with
//! ndt_DBCPerform = 15 and a restart after step 15 that matches the
//! uninterrupted run, whose counter is reset at step 15.)
//!
//! So these tests check what the original does: a checkpointing run
//! (i_restartRun = 2) is the uninterrupted run byte for byte; the restarted
//! run keeps frames 1..15 and its later outputs are byte for byte the
//! original's restarted outputs (their SHA-256 below, taken from the
//! reference build's run and equal to this port's); i_restartRun = 1 and 3
//! give the same files. Both runs go in one folder, as users run them.

mod common;

use std::path::Path;

/// steps/case.txt's own horizon: 30 steps (time after step 30 5.0487e-3).
const FULL_TMAX_OUT: &str = "0.005,0";
/// 15 steps: time after step 14 is 2.3673e-3, after step 15 2.5355e-3.
const FIRST_TMAX_OUT: &str = "0.0025,0";
const FIRST_STEPS: usize = 15;
const ALL_STEPS: usize = 30;

/// SHA-256 of the outputs the original (SPHysics 2D v2.2.000, gfortran 12.2
/// -O3) wrote for case1 steps run 15 steps with i_restartRun = 2, then
/// regenerated with i_restartRun = 3 and tmax 0.005 and run again in the
/// same folder: the frames after the restart and the files the restart
/// rewrote or extended.
const RESTARTED_SHA256: [(&str, &str); 19] = [
    (
        "PART_0016",
        "46a3e923215d8598387ddd530196c45cfa12500c25777a42e5472cfd7d8347b6",
    ),
    (
        "PART_0017",
        "460aec74a4b06fd9ecade3d6ed1a80c94ae0a12ee9379b7d086466228229de0f",
    ),
    (
        "PART_0018",
        "c16ddcbe7d6d09402b3d3dee697acd65ac4dcf53ff5036e557f2c94a2c28ba66",
    ),
    (
        "PART_0019",
        "1b3b61e565ac85118740e7075b180e055748a26f0e2a0182cd9b7601da919f47",
    ),
    (
        "PART_0020",
        "c3323891f54824522cf4e32dbc0e595a2cd1530ea26c5fc9eceb1716cf2d8654",
    ),
    (
        "PART_0021",
        "78aa674f7e80b35508384c425a2be80328a0b4b1c7a10080bc6e16bd26fecd7d",
    ),
    (
        "PART_0022",
        "38f905206926bd7695185089c61ce3bc2b613b8c1bc08eb8ab71ff9907e3ac8d",
    ),
    (
        "PART_0023",
        "4a224d1d7a9629bab6dd50389d7c31b8fbabab65f15413e88fef480fc1948eca",
    ),
    (
        "PART_0024",
        "2f4f065ad593f1d940d51f05e328fbec5579b2409ed2db7d7739b3c11236b6d3",
    ),
    (
        "PART_0025",
        "13e0136d7aafca56ce72f34a37c4bc66fe51aa24842a0177744913ea3a690fa8",
    ),
    (
        "PART_0026",
        "99ef61db06f7d39f6ce272c2615f6144b123f9f1a79c0724348f5ed31104905d",
    ),
    (
        "PART_0027",
        "970d2d9bd56e871a3fdb64d0de194f3e47337aa633930cd348291b06533544c2",
    ),
    (
        "PART_0028",
        "5a5553ffc7837cf0506f8ba58fbdc0857f58eb63e5bd767900a1246ef7a7bf3d",
    ),
    (
        "PART_0029",
        "eb0ba4646cf029b5d0f41854b2137fa9b2bc0a83a620bc023d7ccac9f6023676",
    ),
    (
        "PART_0030",
        "8d8798a0afde3b17af722a1951a2291ec58a3383a5576120a6e28f475c8cd425",
    ),
    (
        "EPART",
        "4b5e6888a0a4b17221331b8a69f6562c7a3b0ea5e05484cc47d00a2a26f799b7",
    ),
    (
        "DT",
        "4299521f94dd4ce742d4552121bd8f2fdcd0dff30410eacbbf30e6c8cd624b10",
    ),
    (
        "ENERGY",
        "d9d9c0aa2efe2ac10ef65a8f3fa7c77a6b0a09fe3e554dc0131eb3d09380165a",
    ),
    (
        "RESTART",
        "4d4bab9aa6430935bb8988d06ddb5b84779d3ec72fe12229bf4f24268b4c5cfc",
    ),
];

/// case1's steps/case.txt with i_restartRun and the `tmax and out` line set.
fn case_file(case: &Path, restart: i32, tmax_out: &str) -> Vec<u8> {
    let txt = std::fs::read(case.join("steps/case.txt")).unwrap();
    let txt = common::set_case_value(&txt, common::RESTART_RUN, &restart.to_string());
    common::set_case_value(&txt, common::TMAX_OUT, tmax_out)
}

fn file(d: &Path, name: &str) -> Vec<u8> {
    std::fs::read(d.join(name)).unwrap_or_else(|e| panic!("{}/{}: {}", d.display(), name, e))
}

/// Panics unless `got/name` is byte-identical to the golden `want/name(.gz)`.
fn assert_same_file(want: &Path, got: &Path, name: &str, what: &str) {
    let w = common::read_either(want, name)
        .unwrap_or_else(|| panic!("no {} in {}", name, want.display()));
    if let Err(r) = common::compare_bytes(name, &w, &file(got, name)) {
        panic!(
            "{}: {} differs (run in {}):\n{}",
            what,
            name,
            got.display(),
            r
        );
    }
}

/// The RESTART record's (itime, ngrab).
fn restart_record(d: &Path) -> (usize, usize) {
    let t = String::from_utf8(file(d, "RESTART")).unwrap();
    let v: Vec<&str> = t.split_whitespace().collect();
    (v[0].parse().unwrap(), v[2].parse().unwrap())
}

/// A checkpointing run (i_restartRun = 2: the generator writes a RESTART
/// with itime = 0, the solver finds no earlier run in it) is the plain run:
/// every output byte for byte the golden steps/ run's (i_restartRun = 0),
/// except the records that print i_restartRun itself (INDAT, sph.out and the
/// screen output).
#[test]
fn checkpointing_run_is_the_plain_run() {
    let Some(case) = common::golden_case(1) else {
        return;
    };
    let d = common::generate(
        &case,
        &case_file(&case, 2, FULL_TMAX_OUT),
        "restart-checkpointing",
    );
    assert_eq!(restart_record(&d), (0, 0), "the generator's RESTART");
    common::run_solver(&d);
    let opts = sphysics::diff::Options {
        ignore: vec!["INDAT".into(), "sph.out".into(), "run.stdout".into()],
        ..Default::default()
    };
    let report = common::assert_same_dirs(&case.join("steps"), &d, &opts, "checkpointing run");
    common::assert_compared(
        &report,
        &[
            "PART_0030",
            "EPART",
            "DT",
            "ENERGY",
            "RESTART",
            "Floating_Bodies.RESTART",
            "MovingBodyHistory.out",
        ],
        "checkpointing run",
    );
    common::cleanup(&d);
}

/// Runs the second leg of a restart in (a copy of) the first run's folder:
/// our generator with `restart` and the full horizon, then the solver.
fn restart_leg(first: &Path, restart: i32, case: &Path, tag: &str) -> std::path::PathBuf {
    let d = common::fresh_dir(tag);
    for e in std::fs::read_dir(first).unwrap() {
        let p = e.unwrap().path();
        std::fs::copy(&p, d.join(p.file_name().unwrap())).unwrap();
    }
    common::generate_in(&d, &case_file(case, restart, FULL_TMAX_OUT), tag);
    common::run_solver(&d);
    d
}

#[test]
fn restart_continues_as_the_original_does() {
    let Some(case) = common::golden_case(1) else {
        return;
    };
    let steps = case.join("steps");

    // First leg: 15 steps with checkpointing.
    let first = common::generate(&case, &case_file(&case, 2, FIRST_TMAX_OUT), "restart-first");
    common::run_solver(&first);
    assert_eq!(
        restart_record(&first),
        (FIRST_STEPS, FIRST_STEPS),
        "RESTART after the first leg"
    );
    let frames: Vec<String> = (1..=FIRST_STEPS).map(common::frame_name).collect();
    assert_eq!(common::frames_in(&first), frames, "frames of the first leg");

    // Second leg: restart to the full horizon, with i_restartRun = 3 (and,
    // from a copy of the first leg, with 1).
    let d = restart_leg(&first, 3, &case, "restart-3");
    let d1 = restart_leg(&first, 1, &case, "restart-1");
    let what = "restarted run (i_restartRun 3)";
    assert!(
        common::read_either(&d, "sph.out")
            .map(|s| String::from_utf8_lossy(&s).contains("PART_0015"))
            .unwrap_or(false),
        "{}: sph.out does not say it read PART_0015",
        what
    );
    let all: Vec<String> = (1..=ALL_STEPS).map(common::frame_name).collect();
    assert_eq!(common::frames_in(&d), all, "{}: frames", what);
    assert_eq!(
        restart_record(&d),
        (ALL_STEPS, ALL_STEPS),
        "{}: RESTART",
        what
    );

    // Frames before the restart: the uninterrupted run's.
    for f in &frames {
        assert_same_file(&steps, &d, f, what);
    }
    // Untouched by the restart in a case without floating bodies.
    for f in ["Floating_Bodies.RESTART", "MovingBodyHistory.out"] {
        assert_same_file(&steps, &d, f, what);
    }
    // After the restart: the original's restarted outputs.
    let mut bad = Vec::new();
    for (name, want) in RESTARTED_SHA256 {
        let got = common::sha256_hex(&file(&d, name));
        if got != want {
            bad.push(format!(
                "{}: sha256 {} (the original's {})",
                name, got, want
            ));
        }
    }
    assert!(
        bad.is_empty(),
        "{}: differs from the original's restart (run in {}):\n{}",
        what,
        d.display(),
        bad.join("\n")
    );
    // ... which are not the uninterrupted run's (see the module comment).
    let uninterrupted = common::read_either(&steps, "PART_0016").unwrap();
    assert_ne!(
        file(&d, "PART_0016"),
        uninterrupted,
        "PART_0016 after a restart equals the uninterrupted run's, unlike the original's"
    );
    assert_eq!(
        common::line_count(&file(&d, "DT")),
        common::line_count(&common::read_either(&steps, "DT").unwrap()) + 1,
        "DT keeps the first leg's EPART line"
    );

    // i_restartRun = 1 continues the same way.
    let opts = sphysics::diff::Options {
        ignore: vec![
            "INDAT".into(),
            "sph.out".into(),
            "run.stdout".into(),
            "gen.stdout".into(),
            "case.txt".into(),
        ],
        ..Default::default()
    };
    let report = common::assert_same_dirs(&d, &d1, &opts, "restart with i_restartRun 1 vs 3");
    common::assert_compared(&report, &["PART_0030", "EPART", "DT", "ENERGY"], "1 vs 3");

    for p in [&first, &d, &d1] {
        common::cleanup(p);
    }
}
