//! Reliability (issue 12): runs that would go wrong stop with a message
//! naming file, line and value; interrupted runs keep their logs and can be
//! restarted; messages to an unwritable stderr never panic.
//!
//! All cases are golden case1's steps inputs (5123 particles), changed in
//! one place; a run the original completes is checked elsewhere
//! (solver_golden, solver_restart) to keep its bytes.

mod common;

use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};

/// case1's steps inputs in a fresh folder (PRECISION 4).
fn case1(tag: &str) -> Option<PathBuf> {
    let case = common::require(common::golden_dir().join("case1"))?;
    let d = common::fresh_dir(&format!("rel-{}", tag));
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

/// Replace line `n` (1-based) of a file.
fn set_line(p: &Path, n: usize, text: &str) {
    let s = std::fs::read_to_string(p).unwrap();
    let mut v: Vec<String> = s.lines().map(|l| l.to_string()).collect();
    v[n - 1] = text.to_string();
    std::fs::write(p, v.join("\n") + "\n").unwrap();
}

/// sphysics2d in `d` with `args` and `env` (SPHYSICS_THREADS unset, so
/// `--threads` in `args` decides).
fn run_args(d: &Path, args: &[&str], env: &[(&str, &str)]) -> Output {
    let mut c = Command::new(env!("CARGO_BIN_EXE_sphysics2d"));
    c.args(args).current_dir(d).env_remove("SPHYSICS_THREADS");
    for (k, v) in env {
        c.env(k, v);
    }
    c.output().expect("run sphysics2d")
}

/// The quiet one-thread run most tests use.
fn solver(d: &Path, env: &[(&str, &str)]) -> Output {
    run_args(d, &["-q", "--threads", "1"], env)
}

fn stderr_of(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// The run must fail with status 1, no panic, and name `want` (each part).
fn fails_naming(d: &Path, want: &[&str]) -> String {
    failed_naming(&solver(d, &[]), want)
}

/// `o` failed with status 1, no panic, and its stderr names `want` (each
/// part); that stderr.
fn failed_naming(o: &Output, want: &[&str]) -> String {
    let e = stderr_of(o);
    assert_eq!(o.status.code(), Some(1), "stderr: {}", e);
    assert!(!e.contains("panicked"), "{}", e);
    for w in want {
        assert!(e.contains(w), "expected '{}' in: {}", w, e);
    }
    e
}

fn part_files(d: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(d)
        .unwrap()
        .filter_map(|e| e.ok())
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .filter(|n| n.starts_with("PART_"))
        .collect();
    v.sort();
    v
}

/// No temporary file of an atomic write is left behind.
fn no_temporaries(d: &Path) {
    for e in std::fs::read_dir(d).unwrap().flatten() {
        let n = e.file_name().to_string_lossy().into_owned();
        assert!(
            !n.ends_with(".partial") && !n.ends_with(".sphysics-tmp"),
            "temporary file {} left in {}",
            n,
            d.display()
        );
    }
}

// --- numerical health -------------------------------------------------

// INDAT lines of case1's steps INDAT: 12 B, 30 dt, 32 out, 37
// i_restartRun, 38 CFL_number.

#[test]
fn cfl_nan_is_refused_with_its_line() {
    let Some(d) = case1("cflnan") else { return };
    set_line(&d.join("INDAT"), 38, "   NaN");
    fails_naming(&d, &["INDAT:38", "CFL_number = NaN"]);
    assert!(part_files(&d).is_empty());
    common::cleanup(&d);
}

#[test]
fn cfl_zero_is_refused_with_its_line() {
    let Some(d) = case1("cfl0") else { return };
    set_line(&d.join("INDAT"), 38, "   0.0");
    fails_naming(&d, &["INDAT:38", "CFL_number = 0"]);
    assert!(part_files(&d).is_empty());
    common::cleanup(&d);
}

#[test]
fn negative_b_is_refused_with_its_line() {
    let Some(d) = case1("bneg") else { return };
    set_line(&d.join("INDAT"), 12, "  -1.0");
    fails_naming(&d, &["INDAT:12", "B = -1", "sound speed"]);
    assert!(part_files(&d).is_empty());
    common::cleanup(&d);
}

/// One fluid particle with an absurd mass (1e30, a finite number the
/// reader accepts) makes the first step's forces infinite: the run stops
/// after that step, naming particle, field and value, and writes no frame.
#[test]
fn nan_during_the_run_stops_before_a_frame_with_it() {
    let Some(d) = case1("blowup") else { return };
    let p = d.join("IPART");
    let text = std::fs::read_to_string(&p).unwrap();
    let mut l: Vec<String> = text.lines().map(|s| s.to_string()).collect();
    let r = &l[4999];
    l[4999] = format!("{}{:>16}{}", &r[..96], "1.00000000E+30", &r[112..]);
    std::fs::write(&p, l.join("\n") + "\n").unwrap();
    let e = fails_naming(&d, &["numerically wrong", "step 1", "particle"]);
    assert!(e.contains("inf") || e.contains("NaN"), "{}", e);
    assert!(part_files(&d).is_empty());
    common::cleanup(&d);
}

#[test]
fn nan_in_ipart_is_refused_with_its_line() {
    let Some(d) = case1("ipartnan") else { return };
    let p = d.join("IPART");
    let text = std::fs::read_to_string(&p).unwrap();
    let mut l: Vec<String> = text.lines().map(|s| s.to_string()).collect();
    let r = &l[9];
    l[9] = format!("{}{:>16}{}", &r[..64], "NaN", &r[80..]);
    std::fs::write(&p, l.join("\n") + "\n").unwrap();
    fails_naming(&d, &["IPART:10", "rho = NaN"]);
    common::cleanup(&d);
}

// --- inputs ------------------------------------------------------------

#[test]
fn ipart_with_more_records_than_np_is_refused() {
    let Some(d) = case1("ipartlong") else { return };
    let p = d.join("IPART");
    let mut s = std::fs::read_to_string(&p).unwrap();
    let first = s.lines().next().unwrap().to_string();
    s.push_str(&first);
    s.push('\n');
    std::fs::write(&p, s).unwrap();
    fails_naming(&d, &["IPART:5124", "5124 particle records", "np = 5123"]);
    common::cleanup(&d);
}

#[test]
fn blank_ipart_record_is_refused() {
    let Some(d) = case1("ipartblank") else { return };
    set_line(&d.join("IPART"), 5, "");
    fails_naming(&d, &["IPART:5", "blank particle record"]);
    common::cleanup(&d);
}

#[test]
fn garbage_restart_is_refused() {
    let Some(d) = case1("restartbad") else { return };
    set_line(&d.join("INDAT"), 37, "           1");
    std::fs::write(d.join("RESTART"), "this is no restart record\n").unwrap();
    fails_naming(&d, &["RESTART:1", "not a restart record"]);
    common::cleanup(&d);
}

#[test]
fn long_bad_token_is_cut_short() {
    let Some(d) = case1("longtok") else { return };
    let tok = "x".repeat(1_000_000);
    set_line(&d.join("INDAT"), 12, &tok);
    let e = fails_naming(&d, &["INDAT:12", "1000000 characters"]);
    assert!(e.len() < 1000, "message is {} bytes", e.len());
    common::cleanup(&d);
}

#[test]
fn utf8_bom_and_crlf_in_indat_are_accepted() {
    let Some(d) = case1("bom") else { return };
    let p = d.join("INDAT");
    let s = std::fs::read_to_string(&p).unwrap();
    // Only the first step is needed: a tmax below the first dt.
    let mut v: Vec<String> = s.lines().map(|l| l.to_string()).collect();
    v[30] = "   1.0E-05".into();
    let crlf = format!("\u{feff}{}\r\n", v.join("\r\n"));
    std::fs::write(&p, crlf).unwrap();
    let o = solver(&d, &[]);
    assert!(o.status.success(), "{}", stderr_of(&o));
    common::cleanup(&d);
}

// --- stderr ------------------------------------------------------------

/// With stderr on /dev/full a failing run still exits 1 (not 101).
#[test]
fn full_stderr_never_panics() {
    let Some(d) = case1("devfull") else { return };
    std::fs::remove_file(d.join("IPART")).unwrap();
    let Ok(full) = std::fs::OpenOptions::new().write(true).open("/dev/full") else {
        common::skipped("no /dev/full");
        return;
    };
    let st = Command::new(env!("CARGO_BIN_EXE_sphysics2d"))
        .current_dir(&d)
        .stdout(Stdio::null())
        .stderr(Stdio::from(full))
        .status()
        .unwrap();
    assert_eq!(st.code(), Some(1));
    let full = std::fs::OpenOptions::new()
        .write(true)
        .open("/dev/full")
        .unwrap();
    let mut child = Command::new(env!("CARGO_BIN_EXE_sphysicsgen2d"))
        .current_dir(&d)
        .stdin(Stdio::piped())
        .stdout(Stdio::null())
        .stderr(Stdio::from(full))
        .spawn()
        .unwrap();
    {
        use std::io::Write;
        let mut i = child.stdin.take().unwrap();
        let _ = i.write_all(b"garbage\n");
    }
    let st = child.wait().unwrap();
    assert_eq!(st.code(), Some(1));
    common::cleanup(&d);
}

/// With stderr closed (`2>&-`) a failing run still exits 1.
#[test]
fn closed_stderr_never_panics() {
    let Some(d) = case1("closed") else { return };
    std::fs::remove_file(d.join("IPART")).unwrap();
    let st = Command::new("sh")
        .arg("-c")
        .arg(format!(
            "'{}' >/dev/null 2>&-",
            env!("CARGO_BIN_EXE_sphysics2d")
        ))
        .current_dir(&d)
        .status()
        .unwrap();
    assert_eq!(st.code(), Some(1));
    common::cleanup(&d);
}

// --- interrupts ----------------------------------------------------------

/// case1 steps with a frame every 3 steps (at steps 4, 7, 10, ..., 28).
fn case1_frames(tag: &str) -> Option<PathBuf> {
    let d = case1(tag)?;
    set_line(&d.join("INDAT"), 32, "   5.00000024E-04");
    Some(d)
}

/// An interrupted run (after step `step`, as if SIGINT came then) and its
/// restart; returns the folder and the interrupted run's stderr.
fn interrupted_and_restarted(tag: &str, step: i32, full: &Path) -> Option<(PathBuf, String)> {
    let d = case1_frames(tag)?;
    let o = solver(&d, &[("SPHYSICS_INTERRUPT_AFTER_STEP", &step.to_string())]);
    let e = stderr_of(&o);
    assert_eq!(o.status.code(), Some(130), "{}", e);
    assert!(e.contains("interrupted by SIGINT"), "{}", e);
    assert!(
        e.contains("PART_0002") && e.contains("i_restartRun"),
        "{}",
        e
    );
    no_temporaries(&d);
    // The frames written so far are the uninterrupted run's.
    assert_eq!(part_files(&d), ["PART_0001", "PART_0002"]);
    for f in ["PART_0001", "PART_0002"] {
        assert!(
            std::fs::read(d.join(f)).unwrap() == std::fs::read(full.join(f)).unwrap(),
            "{} differs",
            f
        );
    }
    // The logs reached their files: DT is the uninterrupted DT's header and
    // first two frame lines; ENERGY and sph.out are prefixes of the
    // uninterrupted run's.
    let dt = std::fs::read(d.join("DT")).unwrap();
    let dt_full = std::fs::read(full.join("DT")).unwrap();
    assert_eq!(common::first_lines(&dt_full, 3), &dt[..]);
    for f in ["ENERGY", "sph.out"] {
        let a = std::fs::read(d.join(f)).unwrap();
        let b = std::fs::read(full.join(f)).unwrap();
        assert!(!a.is_empty() && b.starts_with(&a), "{} is not a prefix", f);
    }
    let restart = std::fs::read_to_string(d.join("RESTART")).unwrap();
    assert!(restart.starts_with("       7"), "RESTART: {}", restart);

    // The frame restart (all that is left after a SIGKILL) starts ENERGY
    // anew, as the original does; the records so far are kept beside it.
    let energy_before = std::fs::read(d.join("ENERGY")).unwrap();
    set_line(&d.join("INDAT"), 37, "           1");
    let o = solver(&d, &[]);
    assert!(o.status.success(), "restart: {}", stderr_of(&o));
    assert_eq!(
        std::fs::read(d.join("ENERGY.before-restart")).unwrap(),
        energy_before
    );
    assert!(
        stderr_of(&o).contains("kept in ENERGY.before-restart"),
        "{}",
        stderr_of(&o)
    );
    Some((d, e))
}

#[test]
fn interrupt_at_a_frame_and_mid_interval_restart_the_same() {
    let Some(full) = case1_frames("full") else {
        return;
    };
    let o = solver(&full, &[]);
    assert!(o.status.success(), "{}", stderr_of(&o));

    // Step 7 writes PART_0002; step 8 is mid-interval (PART_0003 at 10).
    let Some((at_frame, _)) = interrupted_and_restarted("atframe", 7, &full) else {
        return;
    };
    let Some((mid, _)) = interrupted_and_restarted("mid", 8, &full) else {
        return;
    };
    let frames = part_files(&full);
    assert_eq!(part_files(&at_frame), frames);
    assert_eq!(part_files(&mid), frames);
    // Both restart from PART_0002 and so write the same bytes after it.
    for f in frames
        .iter()
        .map(|s| s.as_str())
        .chain(["EPART", "DT", "ENERGY", "RESTART"])
    {
        let a = std::fs::read(at_frame.join(f)).unwrap();
        let b = std::fs::read(mid.join(f)).unwrap();
        assert!(a == b, "{} differs between the two restarts", f);
    }
    // DT goes on after the interrupted run's lines: header, frames 1-2,
    // then the restarted frames 3-9 and EPART.
    let dt = std::fs::read(mid.join("DT")).unwrap();
    let dt_full = std::fs::read(full.join("DT")).unwrap();
    assert!(dt.starts_with(common::first_lines(&dt_full, 3)));
    assert_eq!(common::line_count(&dt), common::line_count(&dt_full));
    for d in [&full, &at_frame, &mid] {
        no_temporaries(d);
    }
    common::cleanup(&at_frame);
    common::cleanup(&mid);
    common::cleanup(&full);
}

/// The exact resume: a run interrupted after `step` (as if SIGINT came
/// then) leaves CHECKPOINT; `--resume` goes on from it and the folder then
/// holds every file of the uninterrupted run `full`, byte for byte.
fn interrupted_and_resumed(tag: &str, step: i32, full: &Path) -> Option<PathBuf> {
    let d = case1_frames(tag)?;
    let o = solver(&d, &[("SPHYSICS_INTERRUPT_AFTER_STEP", &step.to_string())]);
    let e = stderr_of(&o);
    assert_eq!(o.status.code(), Some(130), "{}", e);
    assert!(e.contains("--resume"), "{}", e);
    assert!(d.join("CHECKPOINT").exists());
    let o = run_args(&d, &["-q", "--threads", "2", "--resume"], &[]);
    let e = stderr_of(&o);
    assert!(o.status.success(), "resume: {}", e);
    assert!(e.contains("resuming from CHECKPOINT"), "{}", e);
    assert!(
        !d.join("CHECKPOINT").exists(),
        "a completed run leaves no checkpoint"
    );
    common::assert_same_dirs(
        full,
        &d,
        &Default::default(),
        &format!("resumed after step {}", step),
    );
    let names = |d: &Path| {
        let mut v: Vec<String> = std::fs::read_dir(d)
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .collect();
        v.sort();
        v
    };
    assert_eq!(names(&d), names(full));
    no_temporaries(&d);
    Some(d)
}

#[test]
fn interrupt_then_resume_gives_the_uninterrupted_run() {
    let Some(full) = case1_frames("resume-full") else {
        return;
    };
    let o = solver(&full, &[]);
    assert!(o.status.success(), "{}", stderr_of(&o));
    // Step 7 writes PART_0002 (a frame boundary); step 8 is mid-interval.
    for (tag, step) in [("resume-frame", 7), ("resume-mid", 8)] {
        let Some(d) = interrupted_and_resumed(tag, step, &full) else {
            return;
        };
        common::cleanup(&d);
    }
    common::cleanup(&full);
}

/// Fast mode resumes exactly too (its neighbour list, whose order the sums
/// follow, is in the checkpoint): interrupted at 1 thread after step 8,
/// resumed at 2, the same files as the uninterrupted fast run.
#[test]
fn fast_mode_resumes_exactly() {
    let Some(full) = case1_frames("resume-fast-full") else {
        return;
    };
    let fast = |d: &Path, threads: &str, resume: bool, env: &[(&str, &str)]| {
        let mut args = vec!["-q", "--fast", "--threads", threads];
        if resume {
            args.push("--resume");
        }
        run_args(d, &args, env)
    };
    let o = fast(&full, "1", false, &[]);
    assert!(o.status.success(), "{}", stderr_of(&o));
    let Some(d) = case1_frames("resume-fast") else {
        return;
    };
    let o = fast(&d, "1", false, &[("SPHYSICS_INTERRUPT_AFTER_STEP", "8")]);
    assert_eq!(o.status.code(), Some(130), "{}", stderr_of(&o));
    // The faithful mode refuses a fast checkpoint.
    let o = run_args(&d, &["-q", "--resume"], &[]);
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr_of(&o).contains("fast mode"), "{}", stderr_of(&o));
    let o = fast(&d, "2", true, &[]);
    assert!(o.status.success(), "{}", stderr_of(&o));
    common::assert_same_dirs(
        &full,
        &d,
        &Default::default(),
        "fast mode resumed after step 8",
    );
    common::cleanup(&d);
    common::cleanup(&full);
}

/// The exact resume on golden cases with other options (3: repulsive-force
/// walls, symplectic, SPS, Shepard, paddle; 4: piston flap and sliding
/// wedge; 6: conservative Riemann solver, floating bodies; 7: Riemann,
/// paddle table): the 30-step run interrupted after step 13 and resumed
/// at another thread count is the original's run, file for file.
fn resume_matches_the_original(n: u32) {
    let Some(case) = common::golden_case(n) else {
        return;
    };
    let txt = case.join("steps/case.txt");
    let d = common::generate_file(&case, &txt, &format!("resume-case{}", n));
    let run = |args: &[&str], env: &[(&str, &str)]| run_args(&d, args, env);
    let o = run(
        &["-q", "--threads", "1"],
        &[("SPHYSICS_INTERRUPT_AFTER_STEP", "13")],
    );
    assert_eq!(o.status.code(), Some(130), "{}", stderr_of(&o));
    let o = run(&["-q", "--threads", "3", "--resume"], &[]);
    assert!(o.status.success(), "case{} resume: {}", n, stderr_of(&o));
    let what = format!("case{} steps, interrupted after step 13 and resumed", n);
    let report = common::assert_same_dirs(&case.join("steps"), &d, &Default::default(), &what);
    common::assert_compared(
        &report,
        &["EPART", "DT", "ENERGY", "RESTART", "sph.out"],
        &what,
    );
    assert!(!d.join("CHECKPOINT").exists());
    common::cleanup(&d);
}

#[test]
fn resume_case3_matches_the_original() {
    resume_matches_the_original(3);
}

#[test]
fn resume_case4_matches_the_original() {
    resume_matches_the_original(4);
}

#[test]
fn resume_case6_matches_the_original() {
    resume_matches_the_original(6);
}

#[test]
fn resume_case7_matches_the_original() {
    resume_matches_the_original(7);
}

/// A damaged or missing checkpoint is refused with a message, and the
/// outputs are left as they were.
#[test]
fn damaged_checkpoint_is_refused() {
    let Some(d) = case1_frames("resume-bad") else {
        return;
    };
    let resume = |d: &Path| run_args(d, &["-q", "--threads", "1", "--resume"], &[]);
    let o = resume(&d);
    assert_eq!(o.status.code(), Some(1));
    assert!(
        stderr_of(&o).contains("CHECKPOINT") && stderr_of(&o).contains("--resume"),
        "{}",
        stderr_of(&o)
    );
    let o = solver(&d, &[("SPHYSICS_INTERRUPT_AFTER_STEP", "8")]);
    assert_eq!(o.status.code(), Some(130), "{}", stderr_of(&o));
    let p = d.join("CHECKPOINT");
    let mut data = std::fs::read(&p).unwrap();
    let k = data.len() / 2;
    data[k] ^= 0x55;
    std::fs::write(&p, &data).unwrap();
    let energy = std::fs::read(d.join("ENERGY")).unwrap();
    failed_naming(&resume(&d), &["checksum", "i_restartRun"]);
    assert_eq!(std::fs::read(d.join("ENERGY")).unwrap(), energy);
    std::fs::write(&p, b"not a checkpoint\n").unwrap();
    let e = stderr_of(&resume(&d));
    assert!(e.contains("not a checkpoint of sphysics2d"), "{}", e);
    // A checkpoint of format 1 (bincode, whose header named no format) is
    // refused naming the file and both formats.
    let mut old = b"sphysics-rs checkpoint, version 0.1.0\n".to_vec();
    old.extend_from_slice(&data[data.iter().position(|&b| b == b'\n').unwrap() + 1..]);
    std::fs::write(&p, &old).unwrap();
    let e = failed_naming(&resume(&d), &["CHECKPOINT", "format 1", "only format 4"]);
    assert!(e.contains("i_restartRun"), "{}", e);
    // Another version of the same format is refused too.
    let mut other = b"sphysics-rs checkpoint, format 4, version 0.0.0\n".to_vec();
    other.extend_from_slice(&old[old.iter().position(|&b| b == b'\n').unwrap() + 1..]);
    std::fs::write(&p, &other).unwrap();
    failed_naming(
        &resume(&d),
        &["CHECKPOINT", "not a checkpoint of this version"],
    );
    assert_eq!(std::fs::read(d.join("ENERGY")).unwrap(), energy);
    common::cleanup(&d);
}

/// A write that fails for lack of room (a file-size limit of 300 KiB,
/// below a frame's 579 KB, standing in for a full disk: the same failed
/// write()): the run stops with a message naming the frame and the cause,
/// no cut frame under its name, no temporary left, the logs flushed.
#[test]
fn failed_frame_write_stops_cleanly() {
    let Some(d) = case1_frames("efbig") else {
        return;
    };
    let o = Command::new("bash")
        .arg("-c")
        .arg(format!(
            "ulimit -f 300; trap '' XFSZ; exec '{}' -q --threads 1",
            env!("CARGO_BIN_EXE_sphysics2d")
        ))
        .current_dir(&d)
        .output()
        .unwrap();
    failed_naming(&o, &["PART_0001", "cannot write"]);
    assert!(part_files(&d).is_empty(), "{:?}", part_files(&d));
    no_temporaries(&d);
    for f in ["DT", "ENERGY", "sph.out"] {
        assert!(
            std::fs::metadata(d.join(f)).unwrap().len() > 0,
            "{} is empty",
            f
        );
    }
    common::cleanup(&d);
}

/// A real SIGTERM from outside: exit 143, logs kept, no cut frame.
#[test]
fn sigterm_stops_cleanly() {
    let Some(d) = case1_frames("sigterm") else {
        return;
    };
    set_line(&d.join("INDAT"), 31, "   5.0");
    let child = Command::new(env!("CARGO_BIN_EXE_sphysics2d"))
        .args(["-q", "--threads", "1"])
        .current_dir(&d)
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let t0 = std::time::Instant::now();
    while !d.join("PART_0002").exists() && t0.elapsed().as_secs() < 120 {
        std::thread::sleep(std::time::Duration::from_millis(50));
    }
    let st = Command::new("kill")
        .args(["-TERM", &child.id().to_string()])
        .status()
        .unwrap();
    assert!(st.success());
    let o = child.wait_with_output().unwrap();
    let e = stderr_of(&o);
    assert_eq!(o.status.code(), Some(143), "{}", e);
    assert!(e.contains("interrupted by SIGTERM"), "{}", e);
    let dt = std::fs::read_to_string(d.join("DT")).unwrap();
    assert!(dt.starts_with(" time dt1 dt2 dt_new"), "DT: {}", dt);
    assert_eq!(common::line_count(dt.as_bytes()), 1 + part_files(&d).len());
    for f in part_files(&d) {
        let n = std::fs::read_to_string(d.join(&f)).unwrap().lines().count();
        assert_eq!(n, 5123, "{} is cut", f);
    }
    no_temporaries(&d);
    common::cleanup(&d);
}

/// gamma = 1e30 makes the sound speed so large that the variable dt is 0:
/// the time stands still, and the run stops after STALL_STEPS steps
/// instead of going on for ever.
#[test]
fn standing_time_stops_the_run() {
    let Some(d) = case1("stall") else { return };
    set_line(&d.join("INDAT"), 13, "   1e30");
    fails_naming(&d, &["stayed at", "100 steps", "never reach tmax"]);
    common::cleanup(&d);
}

/// A run that would need far more steps than anyone waits for (tmax
/// 10^4 s at dt ~ 1e-4) says so on stderr after a few steps, once, and
/// still runs: the original would complete it. Stopped here by SIGTERM.
#[test]
fn crawling_run_is_noted_once() {
    use std::io::BufRead;
    let Some(d) = case1("crawl") else { return };
    set_line(&d.join("INDAT"), 31, "   1.0E+04");
    let mut child = Command::new(env!("CARGO_BIN_EXE_sphysics2d"))
        .args(["-q", "--threads", "1"])
        .current_dir(&d)
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let pid = child.id().to_string();
    // A watchdog in case the note never comes.
    let dog = pid.clone();
    std::thread::spawn(move || {
        std::thread::sleep(std::time::Duration::from_secs(180));
        let _ = Command::new("kill").args(["-KILL", &dog]).status();
    });
    let err = std::io::BufReader::new(child.stderr.take().unwrap());
    let mut lines = Vec::new();
    for l in err.lines() {
        let l = l.unwrap();
        if l.contains("more steps to reach") {
            let _ = Command::new("kill").args(["-TERM", &pid]).status();
        }
        lines.push(l);
    }
    let st = child.wait().unwrap();
    let notes: Vec<&String> = lines
        .iter()
        .filter(|l| l.contains("more steps to reach"))
        .collect();
    assert_eq!(notes.len(), 1, "{:?}", lines);
    assert!(
        notes[0].contains("tmax = 1e4") && notes[0].contains("step 10 "),
        "{}",
        notes[0]
    );
    assert_eq!(st.code(), Some(143), "{:?}", lines);
    common::cleanup(&d);
}

// --- resource limits ------------------------------------------------------

/// One fluid particle moved to x = 1e7 would make the cell grid of
/// hundreds of GB: refused before allocating, naming the particle's line.
#[test]
fn far_particle_is_refused_before_allocating_the_grid() {
    let Some(d) = case1("farx") else { return };
    let p = d.join("IPART");
    let text = std::fs::read_to_string(&p).unwrap();
    let mut l: Vec<String> = text.lines().map(|s| s.to_string()).collect();
    let r = &l[4999];
    l[4999] = format!("{:>16}{}", "1.00000000E+07", &r[16..]);
    std::fs::write(&p, l.join("\n") + "\n").unwrap();
    fails_naming(&d, &["IPART:5000", "x = 1e7", "cell grid", "GB"]);
    common::cleanup(&d);
}

/// x = 1e30 would overflow the cell counts (a panic in a checked build):
/// refused naming the particle.
#[test]
fn very_far_particle_is_refused_before_the_cell_counts_overflow() {
    let Some(d) = case1("farx30") else { return };
    let p = d.join("IPART");
    let text = std::fs::read_to_string(&p).unwrap();
    let mut l: Vec<String> = text.lines().map(|s| s.to_string()).collect();
    let r = &l[2];
    l[2] = format!("{:>16}{}", "1.00000000E+30", &r[16..]);
    std::fs::write(&p, l.join("\n") + "\n").unwrap();
    fails_naming(&d, &["IPART:3", "x = 1e30", "cell grid"]);
    common::cleanup(&d);
}

/// `--max-memory` below what the case needs refuses it with the value.
#[test]
fn max_memory_option_is_a_limit() {
    let Some(d) = case1("maxmem") else { return };
    let o = Command::new(env!("CARGO_BIN_EXE_sphysics2d"))
        .args(["-q", "--max-memory", "1M"])
        .current_dir(&d)
        .output()
        .unwrap();
    let e = stderr_of(&o);
    assert_eq!(o.status.code(), Some(1), "{}", e);
    assert!(
        e.contains("np = 5123") && e.contains("--max-memory"),
        "{}",
        e
    );
    common::cleanup(&d);
}

// --- runs that would end silently wrong (issue 27) ------------------------

// More case1 steps INDAT lines: 29 ivar_dt, 31 tmax.

/// CFL 100 is refused on its line by the table of input values (at most
/// 1). With CFL 1 and tmax = 1e-5 s the first step's variable dt (some
/// 5e-4 s) goes past tmax: the run stops after computing it, before
/// writing anything of it, naming the CFL number's line.
#[test]
fn cfl_first_step_past_tmax_is_refused() {
    let Some(d) = case1("cfl100") else { return };
    set_line(&d.join("INDAT"), 32, "   5.00000024E-04");
    set_line(&d.join("INDAT"), 38, "   100.0");
    fails_naming(&d, &["INDAT:38", "CFL_number = 100", "at most 1"]);
    set_line(&d.join("INDAT"), 31, "   1.0E-05");
    set_line(&d.join("INDAT"), 38, "   1.0");
    fails_naming(&d, &["INDAT:38", "CFL_number = 1", "past tmax", "no frame"]);
    assert!(part_files(&d).is_empty());
    assert!(!d.join("EPART").exists());
    common::cleanup(&d);
}

/// A fixed dt of 1 s with tmax 0.005 s: refused before the first step.
#[test]
fn fixed_dt_past_tmax_is_refused_before_the_first_step() {
    let Some(d) = case1("dt1") else { return };
    set_line(&d.join("INDAT"), 29, "           0");
    set_line(&d.join("INDAT"), 30, "   1.0");
    set_line(&d.join("INDAT"), 32, "   5.00000024E-04");
    let e = fails_naming(&d, &["INDAT:30", "dt = 1 ", "fixed time step", "past tmax"]);
    assert!(!e.contains("In step"), "{}", e);
    assert!(part_files(&d).is_empty());
    // No step was taken: DT holds only its header.
    let dt = std::fs::read(d.join("DT")).unwrap();
    assert_eq!(common::line_count(&dt), 1);
    common::cleanup(&d);
}

/// A fixed step (1e-4 s) longer than the output interval (5e-5 s): the
/// run completes as the original does, with one warning on stderr.
#[test]
fn step_longer_than_the_output_interval_is_a_warning() {
    let Some(d) = case1("longstep") else { return };
    set_line(&d.join("INDAT"), 29, "           0");
    set_line(&d.join("INDAT"), 31, "   5.0E-04");
    set_line(&d.join("INDAT"), 32, "   5.0E-05");
    let o = solver(&d, &[]);
    let e = stderr_of(&o);
    assert!(o.status.success(), "{}", e);
    assert_eq!(e.matches("warning").count(), 1, "{}", e);
    assert!(
        e.contains("longer than the output") && e.contains("out = 5e-5"),
        "{}",
        e
    );
    assert_eq!(part_files(&d).len(), 5);
    common::cleanup(&d);
}

/// An output interval (1 s) longer than the run (5e-4 s): no frame; the
/// run completes, with a warning.
#[test]
fn run_without_a_frame_is_a_warning() {
    let Some(d) = case1("noframe") else { return };
    set_line(&d.join("INDAT"), 31, "   5.0E-04");
    set_line(&d.join("INDAT"), 32, "   1.0");
    let o = solver(&d, &[]);
    let e = stderr_of(&o);
    assert!(o.status.success(), "{}", e);
    assert!(e.contains("without writing a frame"), "{}", e);
    assert!(part_files(&d).is_empty());
    assert!(d.join("EPART").exists());
    common::cleanup(&d);
}

/// A RESTART record whose time (or dt) is NaN is refused with its line and
/// value, instead of running NaN into DT and ENERGY.
#[test]
fn restart_with_nan_time_is_refused() {
    for (rec, want) in [
        (
            "       7             NaN       2  9.99999975E-05\n",
            "time = NaN",
        ),
        (
            "       7  7.00000010E-04       2        Infinity\n",
            "dt = inf",
        ),
        (
            "       0             NaN       0  9.99999975E-05\n",
            "time = NaN",
        ),
    ] {
        let Some(d) = case1("restartnan") else { return };
        set_line(&d.join("INDAT"), 37, "           1");
        std::fs::write(d.join("RESTART"), rec).unwrap();
        fails_naming(&d, &["RESTART:1", want]);
        assert!(
            !d.join("DT").exists()
                || common::line_count(&std::fs::read(d.join("DT")).unwrap()) == 0
        );
        common::cleanup(&d);
    }
}

// --- the memory limit of the process (issue 27) ---------------------------

/// case1 with particle 5000 at x = 1e5: a cell grid of some 3.5 GB.
fn case1_far(tag: &str) -> Option<PathBuf> {
    let d = case1(tag)?;
    let p = d.join("IPART");
    let text = std::fs::read_to_string(&p).unwrap();
    let mut l: Vec<String> = text.lines().map(|s| s.to_string()).collect();
    let r = &l[4999];
    l[4999] = format!("{:>16}{}", "1.00000000E+05", &r[16..]);
    std::fs::write(&p, l.join("\n") + "\n").unwrap();
    Some(d)
}

/// `ulimit -v` (400 MiB) is a limit: the 3.5 GB grid is refused naming
/// it, where the memory the system reports free would have let it pass.
#[test]
fn address_space_limit_is_a_limit() {
    let Some(d) = case1_far("ulimitv") else {
        return;
    };
    let o = Command::new("sh")
        .arg("-c")
        .arg("ulimit -v 409600 && exec \"$0\" -q --threads 1")
        .arg(env!("CARGO_BIN_EXE_sphysics2d"))
        .current_dir(&d)
        .output()
        .unwrap();
    failed_naming(&o, &["IPART:5000", "x = 1e5", "GB", "ulimit -v"]);
    common::cleanup(&d);
}

/// A cgroup's limit (a fake cgroup folder: v2's memory.max and
/// memory.current, then v1's files) is a limit: what it leaves is compared;
/// "max" is no limit.
#[test]
fn cgroup_memory_limit_is_a_limit() {
    for (files, refused) in [
        (
            &[
                ("memory.max", "1000000000\n"),
                ("memory.current", "200000000\n"),
            ][..],
            true,
        ),
        (
            &[
                ("memory.limit_in_bytes", "1000000000\n"),
                ("memory.usage_in_bytes", "0\n"),
            ][..],
            true,
        ),
        (
            &[("memory.max", "max\n"), ("memory.current", "0\n")][..],
            false,
        ),
    ] {
        let cg = common::fresh_dir("rel-cgroup");
        for (f, v) in files {
            std::fs::write(cg.join(f), v).unwrap();
        }
        let cgs = cg.display().to_string();
        if refused {
            let Some(d) = case1_far("cgroup") else { return };
            let o = solver(&d, &[("SPHYSICS_CGROUP_DIR", &cgs)]);
            let e = failed_naming(&o, &["IPART:5000", "x = 1e5", "cgroup's memory limit"]);
            let left = if files[1].1 == "0\n" {
                "(1.0 GB)"
            } else {
                "(800 MB)"
            };
            assert!(e.contains(left), "{}", e);
            common::cleanup(&d);
        } else {
            // One step (a tmax below the first dt, a frame every step).
            let Some(d) = case1("cgroupmax") else { return };
            set_line(&d.join("INDAT"), 31, "   1.0E-05");
            let o = solver(&d, &[("SPHYSICS_CGROUP_DIR", &cgs)]);
            assert!(o.status.success(), "{}", stderr_of(&o));
            common::cleanup(&d);
        }
        common::cleanup(&cg);
    }
}

/// A run that goes unstable and throws a particle far up grows the cell
/// grid: where the grid would pass the memory limit the run stops with an
/// error naming the step, the height and the likely causes, instead of an
/// allocation that aborts (XSPH eps = 1e11 grew the grid to 3.7 GB and
/// aborted with exit 134 before).
#[test]
fn a_cell_grid_growing_past_the_memory_limit_is_an_error() {
    let Some(d) = case1("grid-growth") else {
        return;
    };
    // Particle 901 (a fluid one) thrown up at 1e9 m/s: at step 1 it is
    // some 1e5 m up. (XSPH eps = 1e11 did it before; the table of input
    // values now refuses that eps on INDAT's line.) The first step's
    // predictor already carries it there (step 0 in the message).
    let p = d.join("IPART");
    let text = std::fs::read_to_string(&p).unwrap();
    let mut lines: Vec<String> = text.lines().map(String::from).collect();
    let l = &lines[900];
    lines[900] = format!("{}{:16.8E}{}", &l[..48], 1.0e9, &l[64..]);
    std::fs::write(&p, lines.join("\n") + "\n").unwrap();
    let o = run_args(
        &d,
        &["-q", "--threads", "1"],
        &[("SPHYSICS_MAX_MEMORY", "300M")],
    );
    failed_naming(
        &o,
        &[
            "at step 0",
            "grows the cell grid to",
            "more than the --max-memory limit",
            "XSPH eps",
        ],
    );
    common::cleanup(&d);
}

/// Frames that fit the disk but would take more than half its free space
/// (here three quarters, by the estimate of one frame each `out` to tmax)
/// are said on stderr before the run, which then goes on (at most one
/// frame a step is written, so this short run writes a few frames only).
#[test]
fn frames_taking_over_half_the_free_disk_are_noted() {
    let Some(d) = case1("disk-half") else {
        return;
    };
    let free = sphysics::solver::limits::disk_free(&d).expect("statvfs") as f64;
    let per_frame = 5123.0 * sphysics::solver::limits::BYTES_PER_FRAME_PARTICLE as f64;
    let frames = 0.75 * free / per_frame;
    set_line(&d.join("INDAT"), 31, "   1.0E-03");
    set_line(&d.join("INDAT"), 32, &format!("   {:e}", 1.0e-3 / frames));
    let o = solver(&d, &[]);
    let e = stderr_of(&o);
    assert_eq!(o.status.code(), Some(0), "{e}");
    assert!(
        e.contains("note: ") && e.contains("more than half the") && e.contains("free on the disk"),
        "{e}"
    );
    common::cleanup(&d);
}

/// A frame interval far too fine for the run's length (here a frame each
/// 1e-9 s to tmax = 1000 s) is refused before the run starts, naming the
/// values, instead of filling the disk frame by frame.
#[test]
fn frames_that_cannot_fit_on_the_disk_are_refused() {
    let Some(d) = case1("disk-frames") else {
        return;
    };
    set_line(&d.join("INDAT"), 31, "   1000.0");
    set_line(&d.join("INDAT"), 32, "   1.0E-9");
    let e = fails_naming(
        &d,
        &[
            "INDAT: ",
            "frames of 5123 particles",
            "would write at least",
            "free on the disk",
        ],
    );
    assert!(part_files(&d).is_empty(), "{e}");
    common::cleanup(&d);
}
