//! Fast mode (`sphysics2d --fast`) against the faithful mode, for golden
//! cases 1-4 and 6-8 over their 30-step `steps/` runs: the physics (total energy
//! of every ENERGY record within 0.5 %, every particle position of every
//! frame within 0.1 dx), the total energy over the first 0.1 s of each
//! case's standard run (against the golden `run/ENERGY`; ignored by default
//! for cases 6, 7 and 8, which fast mode runs on the faithful sweep), and
//! determinism (the whole run folder
//! byte-identical at --threads 1, 2 and 8).
//!
//! The faithful reference is the golden `steps/` (and `run/`) folder itself:
//! the faithful mode reproduces it byte for byte (`tests/solver_golden.rs`,
//! `tests/solver_golden_rf.rs`, `tests/solver_run.rs`), so comparing with it
//! compares with the faithful mode without running it again.
//!
//! Each comparison also prints the largest deviation it measured, so the
//! tolerances can be judged against what fast mode actually does.

use approx::abs_diff_eq;
mod common;

use std::path::{Path, PathBuf};
use std::process::Command;

/// Runs `sphysics2d --fast --threads N` in `d`, which must succeed.
fn run_fast(d: &Path, threads: usize) {
    run_fast_env(d, threads, None)
}

/// [`run_fast`], with the fast-mode switch `switch` set to 1:
/// `SPHYSICS_FAST_SCALAR` (the scalar pair loop of the dynamic-boundary
/// kernel instead of the batched one) or `SPHYSICS_FAST_WIDE` (the
/// neighbour list's four-byte offsets) or `SPHYSICS_FAST_PORTABLE` (the
/// batched walk without its AVX2 steps).
fn run_fast_env(d: &Path, threads: usize, switch: Option<&str>) {
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_sphysics2d"));
    cmd.current_dir(d)
        .args(["--fast", "--threads", &threads.to_string()])
        .env_remove("SPHYSICS_THREADS")
        .env_remove("SPHYSICS_FAST_SCALAR")
        .env_remove("SPHYSICS_FAST_WIDE")
        .env_remove("SPHYSICS_FAST_PORTABLE");
    if let Some(v) = switch {
        cmd.env(v, "1");
    }
    let out = cmd.output().expect("run sphysics2d --fast");
    std::fs::write(d.join("run.stdout"), &out.stdout).unwrap();
    assert!(
        out.status.success(),
        "sphysics2d --fast --threads {} failed in {} ({}):\n{}",
        threads,
        d.display(),
        out.status,
        String::from_utf8_lossy(&out.stderr)
    );
}

/// A case folder for `caseN/steps` made by our generator, run in fast mode.
fn fast_steps_run(case: &Path, n: u32, threads: usize) -> PathBuf {
    let d = common::generate_file(
        case,
        &case.join("steps/case.txt"),
        &format!("fast-case{}-t{}", n, threads),
    );
    run_fast(&d, threads);
    d
}

/// The numbers of a whitespace-separated text file, row by row.
fn table(bytes: &[u8]) -> Vec<Vec<f64>> {
    String::from_utf8_lossy(bytes)
        .lines()
        .filter(|l| !l.trim().is_empty())
        .map(|l| {
            l.split_whitespace()
                .map(|v| v.parse::<f64>().unwrap_or(f64::NAN))
                .collect()
        })
        .collect()
}

fn read_table(dir: &Path, name: &str) -> Vec<Vec<f64>> {
    let b = common::read_either(dir, name)
        .unwrap_or_else(|| panic!("{} missing in {}", name, dir.display()));
    table(&b)
}

/// The case's particle spacing dx (the `Spacing dx,dz` line of its case
/// file).
fn case_dx(case: &Path) -> f64 {
    let text = std::fs::read_to_string(case.join("steps/case.txt")).unwrap();
    let line = text
        .lines()
        .find(|l| l.contains("Spacing dx"))
        .expect("Spacing dx line");
    line.split([',', ' ', '\t'])
        .find(|s| !s.is_empty())
        .unwrap()
        .parse()
        .unwrap()
}

/// The surge front of frame `name` in `d`: the largest x of the fluid
/// (the particles after the first `nb`) still connected to the column
/// along x (the fluid's x sorted; the front is where the next particle is
/// more than 2h further on, so detached drops do not count).
fn surge_front(d: &Path, name: &str, nb: usize, h: f64) -> f64 {
    let mut xs: Vec<f64> = read_table(d, name)[nb..].iter().map(|r| r[0]).collect();
    xs.sort_by(f64::total_cmp);
    let mut front = xs[0];
    for w in xs.windows(2) {
        if w[1] - w[0] > 2.0 * h {
            break;
        }
        front = w[1];
    }
    front
}

/// The largest relative deviation of the total energy (the sum of the six
/// energy columns: fluid and boundary kinetic, potential, thermal) over
/// the ENERGY records.
fn energy_deviation(want: &Path, got: &Path) -> f64 {
    let (a, b) = (read_table(want, "ENERGY"), read_table(got, "ENERGY"));
    assert_eq!(a.len(), b.len(), "ENERGY records");
    let mut worst: f64 = 0.0;
    for (ra, rb) in a.iter().zip(&b) {
        assert!(
            abs_diff_eq!(ra[0], rb[0], epsilon = 1e-3 * ra[0].abs().max(1e-9)),
            "ENERGY times {} {}",
            ra[0],
            rb[0]
        );
        let ta: f64 = ra[1..].iter().sum();
        let tb: f64 = rb[1..].iter().sum();
        worst = worst.max((ta - tb).abs() / ta.abs());
    }
    worst
}

/// The largest position deviation (in m) of any particle in any of the
/// 30 frames.
fn position_deviation(want: &Path, got: &Path) -> f64 {
    let mut worst: f64 = 0.0;
    for f in 1..=30 {
        let name = format!("PART_{:04}", f);
        let (a, b) = (read_table(want, &name), read_table(got, &name));
        assert_eq!(a.len(), b.len(), "{}: particles", name);
        for (ra, rb) in a.iter().zip(&b) {
            let d = (ra[0] - rb[0]).hypot(ra[1] - rb[1]);
            assert!(d.is_finite(), "{}: non-finite position", name);
            worst = worst.max(d);
        }
    }
    worst
}

fn physics_vs_faithful(n: u32) {
    let Some(case) = common::golden_case(n) else {
        return;
    };
    let d = fast_steps_run(&case, n, 2);
    let faithful = case.join("steps");
    let e = energy_deviation(&faithful, &d);
    let dx = case_dx(&case);
    let p = position_deviation(&faithful, &d);
    // Shown with --nocapture: the measured margins behind the tolerances.
    println!(
        "case{} fast vs faithful, 30 steps: total energy max rel. dev. {:.3e} (tol 5e-3), \
         position max dev. {:.3e} dx (tol 0.1 dx)",
        n,
        e,
        p / dx
    );
    assert!(
        e <= 5e-3,
        "case{}: total energy off by {:.3e} (> 0.5 %)",
        n,
        e
    );
    assert!(
        p <= 0.1 * dx,
        "case{}: a particle is {:.3e} dx from its faithful position (> 0.1 dx)",
        n,
        p / dx
    );
    common::cleanup(&d);
}

#[test]
fn case1_fast_physics_vs_faithful() {
    physics_vs_faithful(1);
}

#[test]
fn case2_fast_physics_vs_faithful() {
    physics_vs_faithful(2);
}

#[test]
fn case3_fast_physics_vs_faithful() {
    physics_vs_faithful(3);
}

#[test]
fn case4_fast_physics_vs_faithful() {
    physics_vs_faithful(4);
}

#[test]
fn case6_fast_physics_vs_faithful() {
    physics_vs_faithful(6);
}

#[test]
fn case7_fast_physics_vs_faithful() {
    physics_vs_faithful(7);
}

#[test]
fn case8_fast_physics_vs_faithful() {
    physics_vs_faithful(8);
}

/// Case 1 (the dam break) to 0.7 s, frames every 0.02 s: fast mode's
/// surge front ([`surge_front`]) within 1 dx of the faithful mode's at
/// every frame, the tolerance (measured at b436b11 with
/// `scripts/validate_fast.sh`, which also compares both with Koshizuka &
/// Oka 1996: 0.000 dx). Both at 2 threads; about 35 s.
#[test]
fn case1_fast_surge_front_within_1dx_of_faithful() {
    let Some(case) = common::golden_case(1) else {
        return;
    };
    let case_txt = std::fs::read(case.join("run/case.txt")).unwrap();
    // tmax half a frame past 0.7 s, so the 0.70 s frame is written.
    let short = common::set_case_value(&case_txt, common::TMAX_OUT, "0.71,0.02");
    let faithful = common::generate(&case, &short, "surge-faithful");
    let fast = common::generate(&case, &short, "surge-fast");
    let out = Command::new(env!("CARGO_BIN_EXE_sphysics2d"))
        .current_dir(&faithful)
        .args(["--threads", "2"])
        .env_remove("SPHYSICS_THREADS")
        .output()
        .expect("run sphysics2d");
    assert!(
        out.status.success(),
        "faithful run failed in {}",
        faithful.display()
    );
    run_fast(&fast, 2);
    // INDAT: dx on line 22, h on line 25, nb on line 27.
    let ind = read_table(&faithful, "INDAT");
    let (dx, h, nb) = (ind[21][0], ind[24][0], ind[26][0] as usize);
    let frames = common::frames_in(&faithful);
    assert_eq!(frames, common::frames_in(&fast), "the two runs' frames");
    assert!(frames.len() >= 35, "{} frames to 0.7 s", frames.len());
    let (mut worst, mut first, mut last) = (0f64, f64::NAN, f64::NAN);
    for name in &frames {
        let a = surge_front(&faithful, name, nb, h);
        let b = surge_front(&fast, name, nb, h);
        worst = worst.max((a - b).abs());
        if first.is_nan() {
            first = a;
        }
        last = a;
    }
    println!(
        "case1 surge front to 0.7 s, {} frames: fast vs faithful at most {:.4} dx; \
         faithful front {:.3} -> {:.3} m",
        frames.len(),
        worst / dx,
        first,
        last
    );
    // The surge has run: the front moved by more than a metre.
    assert!(last - first > 1.0, "front {} -> {} m", first, last);
    assert!(
        worst <= dx,
        "surge fronts differ by {:.3} dx (> 1 dx)",
        worst / dx
    );
    common::cleanup(&faithful);
    common::cleanup(&fast);
}

/// Fast mode against the faithful mode over the first 0.1 s of each golden
/// case: the case's standard run (`caseN/run/case.txt`, faithful ENERGY in
/// `run/ENERGY`) with tmax lowered to (K + 1/2) out, where K out is the
/// first record time at or past 0.1 s, so the run writes the records at 0,
/// out, ..., K out (the golden file's first K + 1 lines; see
/// `tests/solver_run.rs` on why a lower tmax gives a prefix). Every record's
/// total energy within 0.5 %; the kinetic energy's deviation is printed
/// beside it (it is the small term of the total, so it shows the physics'
/// divergence much sooner).
fn energies_first_tenth(n: u32) {
    let Some(case) = common::golden_case(n) else {
        return;
    };
    let run = case.join("run");
    let case_txt = std::fs::read(run.join("case.txt")).unwrap();
    let (_, out_s) = common::tmax_out(&case_txt);
    let out: f64 = out_s.parse().unwrap();
    let k = (0.1 / out - 1e-9).ceil() as usize;
    let value = format!("{:.6},{}", (k as f64 + 0.5) * out, out_s);
    let short = common::set_case_value(&case_txt, common::TMAX_OUT, &value);
    let d = common::generate(&case, &short, &format!("fast-tenth-case{}", n));
    run_fast(&d, 1);

    let want = read_table(&run, "ENERGY");
    let got = read_table(&d, "ENERGY");
    assert_eq!(
        got.len(),
        k + 1,
        "case{}: ENERGY records (tmax {})",
        n,
        value
    );
    assert!(
        want.len() > k,
        "case{}: golden ENERGY has {} records",
        n,
        want.len()
    );
    assert!(
        got[k][0] >= 0.1,
        "case{}: last record at {} s",
        n,
        got[k][0]
    );
    let (mut total, mut kinetic): (f64, f64) = (0.0, 0.0);
    for (ra, rb) in want.iter().zip(&got) {
        assert!(
            abs_diff_eq!(ra[0], rb[0], epsilon = 1e-2 * out),
            "case{}: ENERGY times {} {}",
            n,
            ra[0],
            rb[0]
        );
        let ta: f64 = ra[1..].iter().sum();
        let tb: f64 = rb[1..].iter().sum();
        assert!(
            tb.is_finite(),
            "case{}: total energy {} at {} s",
            n,
            tb,
            rb[0]
        );
        total = total.max((ta - tb).abs() / ta.abs());
        // Fluid kinetic energy, against the largest it reaches (it starts at 0).
        let kmax = want[..=k].iter().map(|r| r[1].abs()).fold(0.0, f64::max);
        if kmax > 0.0 {
            kinetic = kinetic.max((ra[1] - rb[1]).abs() / kmax);
        }
    }
    println!(
        "case{} fast vs faithful, first {:.3} s ({} records): total energy max rel. dev. \
         {:.3e} (tol 5e-3); fluid kinetic energy max dev. {:.3e} of its largest value",
        n,
        got[k][0],
        k + 1,
        total,
        kinetic
    );
    assert!(
        total <= 5e-3,
        "case{}: total energy off by {:.3e} (> 0.5 %) in the first 0.1 s",
        n,
        total
    );
    common::cleanup(&d);
}

#[test]
fn case1_fast_energy_first_tenth_second() {
    energies_first_tenth(1);
}

#[test]
fn case2_fast_energy_first_tenth_second() {
    energies_first_tenth(2);
}

#[test]
fn case3_fast_energy_first_tenth_second() {
    energies_first_tenth(3);
}

#[test]
fn case4_fast_energy_first_tenth_second() {
    energies_first_tenth(4);
}

/// Ignored in `cargo test` (about 22 s): fast mode runs this case on the
/// faithful sweep, so the 30-step test already shows deviation 0 and
/// `tests/solver_run.rs` the faithful run's first frames byte for byte;
/// `cargo test --test fast_mode -- --ignored` runs it.
#[test]
#[ignore = "faithful sweep in fast mode (30-step deviation 0); cargo test --test fast_mode -- --ignored"]
fn case6_fast_energy_first_tenth_second() {
    energies_first_tenth(6);
}

/// Ignored in `cargo test` (about 29 s): fast mode runs this case on the
/// faithful sweep, so the 30-step test already shows deviation 0 and
/// `tests/solver_run.rs` the faithful run's first frames byte for byte;
/// `cargo test --test fast_mode -- --ignored` runs it.
#[test]
#[ignore = "faithful sweep in fast mode (30-step deviation 0); cargo test --test fast_mode -- --ignored"]
fn case7_fast_energy_first_tenth_second() {
    energies_first_tenth(7);
}

/// Ignored in `cargo test` (about 19 s): fast mode runs this case on the
/// faithful sweep, so the 30-step test already shows deviation 0 and
/// `tests/solver_run.rs` the faithful run's first frames byte for byte;
/// `cargo test --test fast_mode -- --ignored` runs it.
#[test]
#[ignore = "faithful sweep in fast mode (30-step deviation 0); cargo test --test fast_mode -- --ignored"]
fn case8_fast_energy_first_tenth_second() {
    energies_first_tenth(8);
}

/// Fast mode gives the same bytes at 1, 2 and 8 threads (every output file,
/// screen output included, CPU-time lines masked).
fn threads_identical(n: u32) {
    let Some(case) = common::golden_case(n) else {
        return;
    };
    let one = fast_steps_run(&case, n, 1);
    for t in [2, 8] {
        let d = fast_steps_run(&case, n, t);
        let report = common::assert_same_dirs(
            &one,
            &d,
            &common::solver_options(),
            &format!("case{} --fast: --threads 1 vs {}", n, t),
        );
        common::assert_compared(
            &report,
            &["ENERGY", "DT", "EPART", "PART_0030", "run.stdout"],
            "fast",
        );
        common::cleanup(&d);
    }
    common::cleanup(&one);
}

#[test]
fn case1_fast_same_bytes_at_1_2_8_threads() {
    threads_identical(1);
}

#[test]
fn case3_fast_same_bytes_at_1_2_8_threads() {
    threads_identical(3);
}

/// Fast mode's 30-step run of case `n` at 2 threads with the switch
/// `switch` set to 1 gives the bytes of the run without it (`what` names
/// the comparison).
fn switch_same_bytes(n: u32, switch: &str, what: &str) {
    let Some(case) = common::golden_case(n) else {
        return;
    };
    let plain = fast_steps_run(&case, n, 2);
    let switched = common::generate_file(
        &case,
        &case.join("steps/case.txt"),
        &format!("fast-{}-case{}", switch, n),
    );
    run_fast_env(&switched, 2, Some(switch));
    let report = common::assert_same_dirs(
        &switched,
        &plain,
        &common::solver_options(),
        &format!("case{} --fast: {}", n, what),
    );
    common::assert_compared(
        &report,
        &["ENERGY", "DT", "EPART", "PART_0030", "run.stdout"],
        "fast",
    );
    common::cleanup(&switched);
    common::cleanup(&plain);
}

/// The batched, vectorised pair loop of fast mode's dynamic-boundary kernel
/// gives the bytes of its scalar loop (`SPHYSICS_FAST_SCALAR=1`): the same
/// terms added in the same order, at 2 threads.
fn batched_same_as_scalar(n: u32) {
    switch_same_bytes(n, "SPHYSICS_FAST_SCALAR", "scalar vs batched pair loop");
}

/// Case 1: Wendland kernel, artificial viscosity.
#[test]
fn case1_fast_batched_same_bytes_as_scalar() {
    batched_same_as_scalar(1);
}

/// Case 2: cubic spline (its branch and the tensile correction), a gate.
#[test]
fn case2_fast_batched_same_bytes_as_scalar() {
    batched_same_as_scalar(2);
}

/// Case 3: the repulsive-force walk batched (src/solver/fast/repulsive.rs):
/// cubic spline, laminar + SPS viscosity (the CSPH velocity gradients and
/// the SPS stresses carried per pair), wall pairs at their places in the
/// order, double-precision positions, symplectic stepping, a paddle.
#[test]
fn case3_fast_batched_same_bytes_as_scalar() {
    batched_same_as_scalar(3);
}

/// Case 4: the repulsive-force walk batched with the quadratic kernel, a
/// sliding wedge.
#[test]
fn case4_fast_batched_same_bytes_as_scalar() {
    batched_same_as_scalar(4);
}

/// The neighbour list's two-byte offsets (what every golden case gets)
/// give the bytes of its four-byte ones (`SPHYSICS_FAST_WIDE=1`, what a
/// row of cells of some 65,000 particles needs): the same pairs in the
/// same order, at 2 threads.
fn wide_same_as_narrow(n: u32) {
    switch_same_bytes(
        n,
        "SPHYSICS_FAST_WIDE",
        "four-byte vs two-byte list offsets",
    );
}

/// Case 1: the dynamic boundary's batched walk.
#[test]
fn case1_fast_wide_offsets_same_bytes() {
    wide_same_as_narrow(1);
}

/// Case 3: the repulsive-force walls' scalar walk.
#[test]
fn case3_fast_wide_offsets_same_bytes() {
    wide_same_as_narrow(3);
}

/// The batched walk's AVX2 steps (j's values in and the terms out eight
/// pairs at a time, the sums added as vector lanes) give the bytes of its
/// portable ones (`SPHYSICS_FAST_PORTABLE=1`, what a processor without
/// AVX2 runs), at 2 threads. Case 2 as well: its pairs are the cubic
/// spline's. On a processor without AVX2 both runs take the portable steps.
fn avx2_same_as_portable(n: u32) {
    switch_same_bytes(n, "SPHYSICS_FAST_PORTABLE", "AVX2 vs portable batched walk");
}

/// Case 1: Wendland kernel, artificial viscosity.
#[test]
fn case1_fast_avx2_same_bytes_as_portable() {
    avx2_same_as_portable(1);
}

/// Case 2: cubic spline, a gate.
#[test]
fn case2_fast_avx2_same_bytes_as_portable() {
    avx2_same_as_portable(2);
}

/// Case 3: the repulsive-force walk's terms on AVX2 lanes against the
/// portable build of the same loop.
#[test]
fn case3_fast_avx2_same_bytes_as_portable() {
    avx2_same_as_portable(3);
}
