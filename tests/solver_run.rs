//! The solver against the original's standard runs, `$SPHYSICS_GOLDEN/caseN/run/`
//! (the case file's own horizon, a frame every `out` seconds; the folder
//! keeps PART_0001..PART_0010, then every 10th frame, and SHA256SUMS of all).
//!
//! Each case folder is made as a user makes it: OUR generator on (a copy of)
//! `run/case.txt` in a fresh folder beside the case's extra input files,
//! then `sphysics2d` there.
//!
//! - `caseN_run_prefix` (CI): the same case file with only tmax lowered, to
//!   (K + 1/2) out with K = 4 (or the number of leading frames the folder
//!   keeps, if fewer), so the run writes frames 1..K. Those frames must match
//!   the kept ones byte for byte, DT, ENERGY, sph.out and the screen output
//!   must be line prefixes of the golden files, MovingBodyHistory.out must
//!   be identical. See [`prefix_frames`] for why a shorter run is a prefix
//!   of the long one.
//! - `caseN_run_full` (`#[ignore]`; `scripts/golden-full.sh` runs them all,
//!   except case1's, which is fast enough to be a CI test): the whole run;
//!   every kept frame, EPART, DT, ENERGY, RESTART, Floating_Bodies.RESTART,
//!   MovingBodyHistory.out, sph.out, the screen output, INDAT and matlabin
//!   byte for byte, and every frame (also those not kept) and output file
//!   against run/SHA256SUMS.
//!
//! Measured here (release test build, the 2-core machine shared with other
//! jobs, so rough; wall seconds of the solver alone):
//!
//! | case | prefix: tmax, frames, steps | prefix s | full: steps, frames | full s |
//! |------|-----------------------------|----------|---------------------|--------|
//! | 1 | 0.21, 10, 1249   | 30  | 18327, 149 | see below |
//! | 2 | 0.105, 10, -     | -   | 16215, 119 | -  |
//! | 8 | 0.21, 10, -      | -   | 35698, 149 | -  |
//! | 3 | 0.525, 10, -     | -   | 46139, 99  | 374 |
//! | 4 | prefix in CI     | -   | 41561, 199 | 473 |
//! | 6 | prefix in CI     | -   | 59242, 139 | 2284 (1032 CPU) |
//! | 7 | prefix in CI     | -   | 38599, 149 | 1136 (951 CPU) |

mod common;

use std::path::{Path, PathBuf};

/// The golden cases; every `caseN/run/` folder of the golden data must be
/// one of these (checked by `every_golden_run_folder_has_tests`).
const CASES: [u32; 7] = [1, 2, 3, 4, 6, 7, 8];

/// Frames the prefix runs write (at most; fewer if the folder keeps fewer
/// leading frames). Four frames are 500-1800 steps of the seven cases, far
/// past the 30-step runs of `tests/solver_golden.rs`; ten took this file
/// from about 75 s to 180 s of `cargo test` on the 2-core development
/// machine, and the full runs are the ignored tests below.
const PREFIX_FRAMES: usize = 4;

/// `caseN` and its `run/` folder, or None (skipped loudly) when missing.
fn run_folder(n: u32) -> Option<(PathBuf, PathBuf)> {
    let case = common::golden_case(n)?;
    let run = case.join("run");
    if !run.is_dir() {
        common::skipped(&format!(
            "case{}: the golden data has no run/ folder ({})",
            n,
            run.display()
        ));
        return None;
    }
    Some((case, run))
}

/// The screen output / sph.out of a run without what only its end writes:
/// everything before the last `In poute_2D` line (the EPART record, then
/// `End` and the CPU times).
fn before_final_record(text: &[u8]) -> &[u8] {
    let marker = b" In poute_2D";
    let mut starts = vec![0usize];
    starts.extend(
        text.iter()
            .enumerate()
            .filter(|(_, &b)| b == b'\n')
            .map(|(i, _)| i + 1),
    );
    let last = starts
        .iter()
        .rev()
        .find(|&&s| text[s..].starts_with(marker))
        .copied()
        .expect("no `In poute_2D` line");
    &text[..last]
}

/// The step count at the end of a run: the last `In poute_2D, itime =`
/// of its screen output (the EPART record).
fn final_itime(d: &Path) -> u64 {
    let text = std::fs::read_to_string(d.join("run.stdout")).unwrap();
    text.lines()
        .rev()
        .find_map(|l| l.trim().strip_prefix("In poute_2D, itime ="))
        .and_then(|v| v.trim().parse().ok())
        .expect("an `In poute_2D, itime =` line")
}

/// Panics unless the first `n` lines of the golden `want` and of `got` are
/// the same bytes (`n` = all of `got` when None).
fn assert_line_prefix(name: &str, want: &[u8], got: &[u8], n: Option<usize>, what: &str) {
    let n = n.unwrap_or_else(|| common::line_count(got));
    assert!(
        common::line_count(want) >= n,
        "{}: {} has {} lines, the golden file only {}",
        what,
        name,
        n,
        common::line_count(want)
    );
    let (w, g) = (common::first_lines(want, n), common::first_lines(got, n));
    if let Err(report) = common::compare_bytes(name, w, g) {
        panic!(
            "{}: the first {} lines of {} differ from the golden file:\n{}",
            what, n, name, report
        );
    }
}

/// The (number of sinusoids, paddle type) a case's `wavemaker` file gives
/// when a wavemaker is on.
fn wavemaker_piston_freqs(d: &Path) -> Option<(i32, i32)> {
    let text = std::fs::read_to_string(d.join("wavemaker")).ok()?;
    let v: Vec<&str> = text.lines().map(str::trim).collect();
    if v.first() != Some(&"1") {
        return None;
    }
    // iopt_wavemaker, i_paddleType, 8 more values, paddle file name, Nfreq.
    let paddle: i32 = v.get(1)?.parse().ok()?;
    let nfreq: i32 = v.get(11)?.parse().ok()?;
    Some((nfreq, paddle))
}

/// The prefix of case `n`'s standard run: frames 1..K against the kept
/// ones.
///
/// Why a run with a lower tmax writes a prefix of the long run's files: in
/// the main loop (`do while (time < tmax)`) the frame decision for a step
/// is made before the step, from time, trec_ini, out and ngrab only; the
/// energy decision after it from grab_E, out, time and trec_ini; the density
/// filter and the boundary correction from step counters. tmax enters only
/// the loop condition, so both runs take the same steps and write the same
/// records until the short one stops at the first step that ends at
/// time >= tmax. The one other use of tmax is the switch time after the
/// last sinusoid of a piston wavemaker (100 tmax), which the motion formula
/// reads only for a piston with more than one sinusoid: such a case is
/// refused here. After the loop the short run writes EPART and its DT
/// line (the state at its own end, not in the golden files), so DT is
/// compared without its last line and EPART not at all; RESTART and
/// Floating_Bodies.RESTART hold the last frame's state, compared only
/// where they do not depend on it (ngrab, no floating bodies).
///
/// With tmax = (K + 1/2) out, frame K is written by the first step that
/// starts at time >= K out (well before tmax, since dt << out/2) and frame
/// K + 1 would need a step starting at >= (K + 1) out > tmax: the run
/// writes exactly frames 1..K, which is checked, together with the K + 1
/// leading DT lines (header and one per frame) being the golden ones.
fn prefix_frames(n: u32) {
    let Some((case, run)) = run_folder(n) else {
        return;
    };
    let what = format!("case{} run prefix", n);
    let kept = common::frames_in(&run);
    let k = (1..=PREFIX_FRAMES)
        .take_while(|&k| kept.contains(&common::frame_name(k)))
        .count();
    assert!(k >= 1, "{}: run/ keeps no PART_0001", what);

    let case_txt = std::fs::read(run.join("case.txt")).unwrap();
    let (tmax_s, out_s) = common::tmax_out(&case_txt);
    let out: f64 = out_s.parse().unwrap();
    let tmax: f64 = tmax_s.parse().unwrap();
    let tmax_prefix = (k as f64 + 0.5) * out;
    assert!(
        tmax_prefix < tmax,
        "{}: a prefix of {} frames would reach the golden tmax {}",
        what,
        k,
        tmax
    );
    let value = format!("{:.6},{}", tmax_prefix, out_s);
    let short = common::set_case_value(&case_txt, common::TMAX_OUT, &value);

    let d = common::generate(&case, &short, &format!("run-prefix-case{}", n));
    if let Some((nfreq, 1)) = wavemaker_piston_freqs(&d) {
        assert!(
            nfreq <= 1,
            "{}: a piston with {} sinusoids reads the switch time 100*tmax, so a \
             shorter run is no prefix of the long one",
            what,
            nfreq
        );
    }
    let r = common::run_solver_named(&d, &format!("case{} (run prefix)", n));

    // Exactly frames 1..k, each the original's.
    let ours = common::frames_in(&d);
    let want: Vec<String> = (1..=k).map(common::frame_name).collect();
    assert_eq!(
        ours,
        want,
        "{}: tmax {} should give frames 1..{} (run in {})",
        what,
        value,
        k,
        d.display()
    );
    for f in &want {
        let rep = sphysics::diff::compare_files(&run.join(format!("{}.gz", f)), &d.join(f));
        assert!(
            rep.is_identical(),
            "{}: {} differs (run in {}):\n{}",
            what,
            f,
            d.display(),
            rep
        );
    }

    let read = |dir: &Path, name: &str| {
        common::read_either(dir, name)
            .unwrap_or_else(|| panic!("{}: no {} in {}", what, name, dir.display()))
    };
    // DT: header, one line per frame, one for EPART.
    let dt = read(&d, "DT");
    assert_eq!(
        common::line_count(&dt),
        k + 2,
        "{}: DT should have {} lines",
        what,
        k + 2
    );
    assert_line_prefix("DT", &read(&run, "DT"), &dt, Some(k + 1), &what);
    // ENERGY: every line the short run wrote.
    let energy = read(&d, "ENERGY");
    assert!(
        common::line_count(&energy) > 1,
        "{}: ENERGY too short",
        what
    );
    assert_line_prefix("ENERGY", &read(&run, "ENERGY"), &energy, None, &what);
    // The logs up to the final EPART record.
    for name in ["sph.out", "run.stdout"] {
        let got = read(&d, name);
        let prefix = before_final_record(&got);
        assert_line_prefix(name, &read(&run, name), prefix, None, &what);
    }
    let rep = sphysics::diff::compare_files(
        &run.join("MovingBodyHistory.out"),
        &d.join("MovingBodyHistory.out"),
    );
    assert!(rep.is_identical(), "{}: {}", what, rep);
    // RESTART: (itime, time, ngrab, dt) of the last frame, which is frame k.
    let restart = String::from_utf8(read(&d, "RESTART")).unwrap();
    let ngrab: usize = restart.split_whitespace().nth(2).unwrap().parse().unwrap();
    assert_eq!(ngrab, k, "{}: RESTART {:?}", what, restart);
    // Without floating bodies Floating_Bodies.RESTART does not depend on
    // the frame.
    let fb = read(&run, "Floating_Bodies.RESTART");
    if String::from_utf8_lossy(&fb).split_whitespace().next() == Some("0") {
        let rep = sphysics::diff::compare_files(
            &run.join("Floating_Bodies.RESTART"),
            &d.join("Floating_Bodies.RESTART"),
        );
        assert!(rep.is_identical(), "{}: {}", what, rep);
    }
    eprintln!(
        "case{} run prefix: {} frames identical (tmax {}, {} steps), solver {:.1} s",
        n,
        k,
        value,
        final_itime(&d),
        r.seconds
    );
    common::cleanup(&d);
}

/// The whole standard run of case `n`.
fn full_run(n: u32) {
    let Some((case, run)) = run_folder(n) else {
        return;
    };
    let what = format!("case{} full run", n);
    let d = common::generate_file(&case, &run.join("case.txt"), &format!("run-full-case{}", n));
    let r = common::run_solver_named(&d, &format!("case{} (full run)", n));
    let report = common::assert_same_dirs(&run, &d, &common::solver_options(), &what);
    common::assert_compared(
        &report,
        &[
            "EPART",
            "DT",
            "ENERGY",
            "RESTART",
            "Floating_Bodies.RESTART",
            "MovingBodyHistory.out",
            "sph.out",
            "run.stdout",
            "INDAT",
            "matlabin",
        ],
        &what,
    );
    let kept = common::frames_in(&run);
    for f in &kept {
        assert!(
            report.files.iter().any(|r| &r.name == f),
            "{}: {} not compared",
            what,
            f
        );
    }
    // Every frame, kept or not, and the other outputs by their sha256.
    let sums = run.join("SHA256SUMS");
    let (listed, bad) = common::check_sha256sums(&sums, &d);
    assert!(
        bad.is_empty(),
        "{}: {} of {} files differ from run/SHA256SUMS (run in {}):\n{}",
        what,
        bad.len(),
        listed,
        d.display(),
        bad.join("\n")
    );
    let frames_listed = common::read_sha256sums(&sums)
        .iter()
        .filter(|(_, f)| f.starts_with("PART_"))
        .count();
    let ours = common::frames_in(&d);
    assert_eq!(
        ours.len(),
        frames_listed,
        "{}: we wrote {} frames, SHA256SUMS lists {}",
        what,
        ours.len(),
        frames_listed
    );
    eprintln!(
        "case{} full run: {} steps, {} frames ({} kept) and {} files identical, solver {:.1} s",
        n,
        final_itime(&d),
        ours.len(),
        kept.len(),
        listed,
        r.seconds
    );
    common::cleanup(&d);
}

#[test]
fn every_golden_run_folder_has_tests() {
    let root = common::golden_dir();
    let Some(root) = common::require(root) else {
        return;
    };
    let mut found = Vec::new();
    for e in std::fs::read_dir(&root).unwrap() {
        let p = e.unwrap().path();
        let name = p.file_name().unwrap().to_string_lossy().into_owned();
        if let Some(n) = name.strip_prefix("case") {
            if p.join("run").is_dir() {
                let n: u32 = n
                    .parse()
                    .unwrap_or_else(|_| panic!("{}: not caseN", p.display()));
                found.push(n);
            }
        }
    }
    found.sort();
    assert!(!found.is_empty(), "no caseN/run/ in {}", root.display());
    let untested: Vec<u32> = found
        .iter()
        .copied()
        .filter(|n| !CASES.contains(n))
        .collect();
    assert!(
        untested.is_empty(),
        "golden cases with a run/ folder but no tests here: {:?}",
        untested
    );
}

#[test]
fn case1_run_prefix() {
    prefix_frames(1);
}
#[test]
fn case2_run_prefix() {
    prefix_frames(2);
}
#[test]
fn case3_run_prefix() {
    prefix_frames(3);
}
#[test]
fn case4_run_prefix() {
    prefix_frames(4);
}
#[test]
fn case6_run_prefix() {
    prefix_frames(6);
}
#[test]
fn case7_run_prefix() {
    prefix_frames(7);
}
#[test]
fn case8_run_prefix() {
    prefix_frames(8);
}

#[test]
#[ignore = "full run (minutes); scripts/golden-full.sh"]
fn case1_run_full() {
    full_run(1);
}
#[test]
#[ignore = "full run (about 11 minutes); scripts/golden-full.sh"]
fn case2_run_full() {
    full_run(2);
}
#[test]
#[ignore = "full run (about 10 minutes); scripts/golden-full.sh"]
fn case3_run_full() {
    full_run(3);
}
#[test]
#[ignore = "full run (about 16 minutes); scripts/golden-full.sh"]
fn case4_run_full() {
    full_run(4);
}
#[test]
#[ignore = "full run (about 40 minutes); scripts/golden-full.sh"]
fn case6_run_full() {
    full_run(6);
}
#[test]
#[ignore = "full run (about 56 minutes); scripts/golden-full.sh"]
fn case7_run_full() {
    full_run(7);
}
#[test]
#[ignore = "full run (about 12 minutes); scripts/golden-full.sh"]
fn case8_run_full() {
    full_run(8);
}
