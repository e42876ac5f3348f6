//! Beeman time stepping (time integration 4), on two small cases of our own
//! (`golden/<name>/`):
//!
//! - `beeman_cubic_dbc`: 905 particles, cubic spline kernel, Shepard filter
//!   every 10 steps, artificial viscosity, dynamic boundaries corrected every
//!   5 steps, single precision, variable time step; 21 steps, a frame after
//!   each.
//! - `beeman_fixed_rf`: 328 particles, Wendland kernel, laminar viscosity,
//!   repulsive-force walls, double precision, fixed time step; 22 steps, a
//!   frame after each.
//!
//! The original's Beeman step takes dt from two step-local time steps before
//! it has set them, so it runs with dt = 0 for ever. This port carries them
//! across steps and keeps the INDAT dt until both are set (see the module
//! doc of `solver::marching_beeman`). The recordings here are this port's
//! outputs; before they were recorded they were found byte-identical to the
//! original patched in its Beeman step only so that it does the same (see
//! golden/README.md), since the unpatched original never advances.
//!
//! Each case runs as a user runs it (our generator, then the solver) in a
//! fresh folder, and every file must equal the recording (screen output and
//! sph.out apart from CPU times). On top of that the test checks what the
//! deviation promises: the first step is taken with the INDAT dt, and time
//! advances, strictly, frame after frame.

mod common;

use std::path::Path;

use sphysics::solver::Sph;

/// One recorded Beeman case: its folder name, ivar_dt, and the number of
/// steps (= frames, with a frame after every step).
struct Case {
    name: &'static str,
    ivar_dt: i32,
    frames: usize,
}

const VARIABLE_DT: Case = Case {
    name: "beeman_cubic_dbc",
    ivar_dt: 1,
    frames: 21,
};

const FIXED_DT: Case = Case {
    name: "beeman_fixed_rf",
    ivar_dt: 0,
    frames: 22,
};

/// The time column of DT: one value per `poute` call (each frame, then
/// EPART), after the header line.
fn dt_times(d: &Path) -> Vec<f32> {
    let text = std::fs::read_to_string(d.join("DT")).unwrap();
    let mut lines = text.lines();
    assert_eq!(
        lines.next().map(str::trim),
        Some("time dt1 dt2 dt_new"),
        "DT header"
    );
    lines
        .map(|l| {
            let t = l.split_whitespace().next().unwrap_or("");
            t.parse::<f32>()
                .unwrap_or_else(|e| panic!("DT line {:?}: {}", l, e))
        })
        .collect()
}

/// RESTART's (itime, time, ngrab, dt).
fn restart_record(d: &Path) -> (i32, f32, i32, f32) {
    let text = std::fs::read_to_string(d.join("RESTART")).unwrap();
    let v: Vec<&str> = text.split_whitespace().collect();
    assert_eq!(v.len(), 4, "RESTART {:?}", text);
    (
        v[0].parse().unwrap(),
        v[1].parse().unwrap(),
        v[2].parse().unwrap(),
        v[3].parse().unwrap(),
    )
}

/// Runs `sphysics2d` in `d` (screen output to `d/run.stdout`), which must
/// succeed within a minute: a Beeman step back at the original's dt = 0
/// would never reach tmax, and this test should then fail, not hang.
fn run_solver_bounded(d: &Path) {
    use std::process::{Command, Stdio};
    use std::time::{Duration, Instant};
    let mut child = Command::new(env!("CARGO_BIN_EXE_sphysics2d"))
        .current_dir(d)
        .stdin(Stdio::null())
        .stdout(Stdio::from(
            std::fs::File::create(d.join("run.stdout")).unwrap(),
        ))
        .stderr(Stdio::piped())
        .spawn()
        .expect("run sphysics2d");
    // Drained on its own thread so a chatty stderr cannot stall the run.
    let mut err_pipe = child.stderr.take().unwrap();
    let err_reader = std::thread::spawn(move || {
        use std::io::Read;
        let mut s = String::new();
        let _ = err_pipe.read_to_string(&mut s);
        s
    });
    let deadline = Instant::now() + Duration::from_secs(60);
    let status = loop {
        if let Some(st) = child.try_wait().unwrap() {
            break st;
        }
        if Instant::now() > deadline {
            let _ = child.kill();
            let _ = child.wait();
            panic!(
                "sphysics2d in {} still running after 60 s: time does not advance? \
                 (see DT and RESTART there)",
                d.display()
            );
        }
        std::thread::sleep(Duration::from_millis(20));
    };
    let stderr = err_reader.join().unwrap_or_default();
    assert!(
        status.success(),
        "sphysics2d failed in {} ({}):\n{}",
        d.display(),
        status,
        stderr
    );
}

fn check_case(case: &Case) {
    let name = case.name;
    let dir = common::own_golden_dir().join(name);
    let case_txt = std::fs::read(dir.join("case.txt")).unwrap();
    let d = common::generate(&dir, &case_txt, &format!("beeman-{}", name));
    common::assert_same_dirs(
        &dir.join("expected"),
        &d,
        &Default::default(),
        &format!("{} generator", name),
    );

    // What the solver reads from INDAT, through its own reader (in a copy of
    // the folder, so the run below starts from the generator's files only).
    let probe = common::fresh_dir(&format!("beeman-indat-{}", name));
    for e in std::fs::read_dir(&d).unwrap() {
        let p = e.unwrap().path();
        std::fs::copy(&p, probe.join(p.file_name().unwrap())).unwrap();
    }
    let mut s: Sph<f32> = Sph::new(&probe, Box::new(std::io::sink()));
    s.io.open_sph().unwrap();
    s.getdata().unwrap();
    let (indat_dt, algorithm, ivar_dt) = (s.c.clock.dt, s.c.phys.i_algorithm, s.c.clock.ivar_dt);
    drop(s);
    common::cleanup(&probe);
    assert_eq!(algorithm, 4, "{}: INDAT i_algorithm", name);
    assert_eq!(ivar_dt, case.ivar_dt, "{}: INDAT ivar_dt", name);
    assert!(indat_dt > 0.0, "{}: INDAT dt {}", name, indat_dt);

    run_solver_bounded(&d);
    let what = format!("{} solver", name);
    common::assert_recorded_run(&dir, &d, case.frames, &what);

    // Time: one DT line per frame (time after that step), then EPART's.
    let times = dt_times(&d);
    assert_eq!(times.len(), case.frames + 1, "{}: DT lines", what);
    // The first step ran with the INDAT dt (time starts at 0, so the time
    // after it is dt itself); the original would print 0 here.
    assert_eq!(
        times[0], indat_dt,
        "{}: time after the first step is not the INDAT dt",
        what
    );
    for k in 1..case.frames {
        assert!(
            times[k] > times[k - 1],
            "{}: time does not advance from frame {} ({}) to {} ({})",
            what,
            k,
            times[k - 1],
            k + 1,
            times[k]
        );
    }
    let last = times[case.frames - 1];
    assert_eq!(times[case.frames], last, "{}: EPART time", what);
    let (itime, time, ngrab, dt) = restart_record(&d);
    assert_eq!(itime as usize, case.frames, "{}: RESTART itime", what);
    assert_eq!(ngrab as usize, case.frames, "{}: RESTART ngrab", what);
    assert!(time > 0.0, "{}: RESTART time {}", what, time);
    assert_eq!(time, last, "{}: RESTART time against DT", what);
    assert!(dt > 0.0, "{}: RESTART dt {}", what, dt);

    if case.ivar_dt == 0 {
        // Fixed step: every step adds the INDAT dt (time = time + dt in
        // REAL(4), as the main loop does).
        for k in 1..case.frames {
            assert_eq!(
                times[k],
                times[k - 1] + indat_dt,
                "{}: step {} not taken with the INDAT dt",
                what,
                k + 1
            );
        }
        assert_eq!(dt, indat_dt, "{}: RESTART dt", what);
    } else {
        // Variable step: from the second step on, dt is min(ddt_p, ddt_c)
        // of the step before, no longer the INDAT dt.
        assert_ne!(
            times[1],
            times[0] + indat_dt,
            "{}: the second step still used the INDAT dt",
            what
        );
        assert_ne!(dt, indat_dt, "{}: RESTART dt", what);
    }
    common::cleanup(&d);
}

#[test]
fn beeman_variable_dt_matches_recorded_run() {
    check_case(&VARIABLE_DT);
}

#[test]
fn beeman_fixed_dt_matches_recorded_run() {
    check_case(&FIXED_DT);
}
