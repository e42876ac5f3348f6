//! The AAU wave flume: the description file (`sphysics flume init`), the
//! builder (`sphysics flume build`), its particle counts, a short run of the
//! built case, and the sampled piston paddle (position series, central
//! difference velocity, interpolation, hold after the last sample, bad files).

use approx::abs_diff_eq;
mod common;

use sphysics::flume::series::{parse_series, Layout, PaddleSeries, HEADER};
use sphysics::flume::{self, Flume};
use std::path::Path;
use std::process::Command;

fn sphysics(args: &[&str], dir: &Path) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_sphysics"))
        .args(args)
        .current_dir(dir)
        .output()
        .expect("run sphysics")
}

/// A description at spacing `dx` simulating `tmax` seconds, with the other
/// keys at their defaults.
fn coarse(dx: f64, tmax: f64) -> Flume {
    let text = format!(
        "dx = {dx}\ntmax = {tmax}\nout = {tmax}\n\
         [numerics]\nboundary = \"repulsive\"\nviscosity = \"laminar_sps\"\n"
    );
    flume::parse("coarse.toml", &text).unwrap()
}

#[test]
fn init_writes_a_file_that_parses_to_the_defaults() {
    let d = common::fresh_dir("flume-init");
    let out = sphysics(&["flume", "init", "F.toml"], &d);
    assert!(out.status.success(), "{:?}", out);
    let text = std::fs::read_to_string(d.join("F.toml")).unwrap();
    assert!(text.contains("inferred"), "the file explains itself");
    let f = flume::parse("F.toml", &text).unwrap();
    assert_eq!(f, Flume::default());
    assert_eq!(f.gauge.len(), 9);
    assert_eq!(f.gauge[0].name, "G1A");
    assert_eq!(f.gauge[8].name, "G3C");
    assert_eq!(f.gauge[8].position, 3.84);
    assert_eq!(f.transducer.len(), 16);
    assert_eq!(f.transducer[0].name, "P002");
    assert_eq!(f.transducer[15].name, "P479");
    assert_eq!(f.transducer[0].diameter, 0.019);
    assert_eq!(f.transducer[8].diameter, 0.008);
    // an existing file is not overwritten
    let again = sphysics(&["flume", "init", "F.toml"], &d);
    assert!(!again.status.success());
    // without a name: FLUME.toml
    assert!(sphysics(&["flume", "init"], &d).status.success());
    assert!(d.join("FLUME.toml").exists());
    common::cleanup(&d);
}

#[test]
fn a_partial_file_takes_defaults_for_the_rest() {
    let f = flume::parse("p.toml", "dx = 0.02\n[paddle]\nx = 0.6\n").unwrap();
    let want = Flume {
        dx: 0.02,
        paddle: flume::Paddle {
            x: 0.6,
            ..Default::default()
        },
        ..Default::default()
    };
    assert_eq!(f, want);
    assert_eq!(flume::parse("e.toml", "").unwrap(), Flume::default());
}

#[test]
fn a_bad_description_names_file_line_and_value() {
    let e = flume::parse("b.toml", "dx = 0.02\n\ndepht = 0.4\n").unwrap_err();
    assert_eq!(e.file, "b.toml");
    assert_eq!(e.line, Some(3));
    assert!(e.message.contains("depht"), "{}", e.message);
    let e = flume::parse("b.toml", "dx = -0.01\n").unwrap_err();
    assert!(e.message.contains("dx = -0.01"), "{}", e.message);
    let e = flume::parse(
        "b.toml",
        "[paddle]\nseries = \"p.txt\"\nregular = { height = 0.1 }\n",
    )
    .unwrap_err();
    assert!(e.message.contains("both"), "{}", e.message);
}

#[test]
fn particle_counts_at_the_seed_spacing_and_coarse() {
    let d = common::fresh_dir("flume-counts");
    // seed: dx = dz = 0.01 gives 75,669 particles
    let c = flume::build(&coarse(0.01, 0.1), &d, &d.join("c01")).unwrap();
    assert_eq!(c.np, 74788);
    assert!(((c.np as f64) - 75669.0).abs() / 75669.0 < 0.02);
    let c = flume::build(&coarse(0.02, 0.1), &d, &d.join("c02")).unwrap();
    assert_eq!((c.np, c.nb, c.nbf, c.paddle), (18747, 967, 926, 41));
    let c = flume::build(&coarse(0.04, 0.1), &d, &d.join("c04")).unwrap();
    assert_eq!((c.np, c.nb, c.nbf, c.paddle), (4717, 487, 466, 21));
    assert_eq!(c.water, 4230);
    assert_eq!(c.samples, 101);
    // the default numerics: the dynamic boundary, six rows behind each
    // fixed face (at the default h coefficient 1.2), those of the platform
    // above its underside (62 fewer than when they ran under it)
    let f = flume::parse("d.toml", "dx = 0.04\ntmax = 0.1\nout = 0.1\n").unwrap();
    let c = flume::build(&f, &d, &d.join("d04")).unwrap();
    assert_eq!((c.np, c.nb, c.water), (7468, 3238, 4230));
    common::cleanup(&d);
}

#[test]
fn geometry_cutaway_keeps_water_between_paddle_and_wall_only() {
    let geo = flume::geometry(&Flume::default(), 0.5);
    assert_eq!(geo.x_wall, 17.5);
    // behind the paddle, behind the wall, on the toe, under the platform
    assert!(!geo.Cutaway(0.4, 0.2));
    assert!(!geo.Cutaway(17.6, 0.2));
    assert!(!geo.Cutaway(17.45, 0.05));
    assert!(geo.Cutaway(17.45, 0.2));
    assert!(geo.Cutaway(10.0, 0.43));
    assert!(!geo.Cutaway(10.0, 0.44));
    assert_eq!(geo.bed(17.2), 0.0);
    assert!(abs_diff_eq!(geo.bed(17.3), 0.05, epsilon = 1e-12));
    assert_eq!(geo.bed(17.45), 0.1);
}

#[test]
fn build_writes_a_folder_that_sphysics2d_runs() {
    let d = common::fresh_dir("flume-run");
    std::fs::write(
        d.join("F.toml"),
        "dx = 0.04\ntmax = 0.04\nout = 0.02\n[paddle]\nregular = { height = 0.1, period = 2.0, ramp = 0.0 }\n[numerics]\nboundary = \"repulsive\"\n",
    )
    .unwrap();
    let out = sphysics(&["flume", "build", "F.toml", "case"], &d);
    assert!(out.status.success(), "{:?}", out);
    let say = String::from_utf8_lossy(&out.stdout);
    assert!(say.contains("particles      4717"), "{}", say);
    let case = d.join("case");
    for f in [
        "INDAT",
        "IPART",
        "PRECISION",
        "NORMALS.init",
        "wavemaker",
        "obstacle",
        "gate",
        "Tsunami_Landslide.txt",
        "Floating_Bodies.txt",
        "matlabin",
        flume::SERIES_FILE,
        flume::PROBES_FILE,
    ] {
        assert!(case.join(f).exists(), "{} missing", f);
    }
    let wm = std::fs::read_to_string(case.join("wavemaker")).unwrap();
    assert!(wm.contains(flume::SERIES_FILE), "{}", wm);
    assert!(std::fs::read_to_string(case.join(flume::SERIES_FILE))
        .unwrap()
        .starts_with(HEADER));

    // PROBES in the format the probe reader expects
    let probes: toml::Value =
        toml::from_str(&std::fs::read_to_string(case.join("PROBES")).unwrap()).unwrap();
    assert_eq!(probes["rate"].as_float(), Some(1000.0));
    assert_eq!(probes["still_water"].as_float(), Some(0.43));
    let g = probes["gauge"].as_array().unwrap();
    assert_eq!(g.len(), 9);
    assert_eq!(g[8]["name"].as_str(), Some("G3C"));
    assert_eq!(g[8]["x"].as_float(), Some(17.5 - 3.84));
    let t = probes["transducer"].as_array().unwrap();
    assert_eq!(t.len(), 16);
    assert_eq!(t[0]["name"].as_str(), Some("P002"));
    assert_eq!(t[0]["x"].as_float(), Some(17.5));
    assert_eq!(t[0]["z"].as_float(), Some(0.14));
    assert_eq!(t[0]["diameter"].as_float(), Some(0.019));
    let n: Vec<f64> = t[0]["normal"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_float().unwrap())
        .collect();
    assert_eq!(n, vec![-1.0, 0.0]);
    assert_eq!(t[5]["z"].as_float(), Some(0.45));
    assert_eq!(t[5]["x"].as_float(), Some(17.45));

    let r = common::run_solver(&case);
    assert!(case.join("PART_0001").exists());
    assert!(
        !r.stderr.contains("holds its last position"),
        "{}",
        r.stderr
    );
    common::cleanup(&d);
}

#[test]
fn build_from_a_one_column_series_file() {
    let d = common::fresh_dir("flume-series");
    let mut s = String::new();
    for i in 0..=100 {
        s.push_str(&format!("{}\n", 0.001 * i as f64));
    }
    std::fs::write(d.join("paddle.txt"), s).unwrap();
    std::fs::write(
        d.join("F.toml"),
        "dx = 0.04\ntmax = 0.04\nout = 0.04\n[paddle]\nseries = \"paddle.txt\"\nrate = 1000.0\n[numerics]\nboundary = \"repulsive\"\n",
    )
    .unwrap();
    let c = flume::build_file(&d.join("F.toml"), &d.join("case")).unwrap();
    assert_eq!(c.samples, 101);
    let text = std::fs::read_to_string(d.join("case").join(flume::SERIES_FILE)).unwrap();
    let back = parse_series("x", &text, None).unwrap();
    assert_eq!(back.layout, Layout::Rate(1000.0));
    assert!(
        abs_diff_eq!(back.x[0], 0.5, epsilon = 1e-12)
            && abs_diff_eq!(back.x[100], 0.6, epsilon = 1e-12)
    );
    // the series lasts 0.1 s, the run 0.04 s
    let r = common::run_solver(&d.join("case"));
    assert!(!r.stderr.contains("holds"), "{}", r.stderr);
    common::cleanup(&d);
}

#[test]
fn the_paddle_holds_after_the_last_sample_and_says_so_once() {
    let d = common::fresh_dir("flume-hold");
    std::fs::write(
        d.join("F.toml"),
        "dx = 0.04\ntmax = 0.03\nout = 0.03\n[paddle]\nregular = { ramp = 0.0 }\n",
    )
    .unwrap();
    flume::build_file(&d.join("F.toml"), &d.join("case")).unwrap();
    let case = d.join("case");
    // a series that ends after 10 ms, from the same start
    std::fs::write(
        case.join(flume::SERIES_FILE),
        format!("{} time,x\n0 0.5\n0.005 0.5005\n0.01 0.501\n", HEADER),
    )
    .unwrap();
    let r = common::run_solver(&case);
    assert_eq!(
        r.stderr.matches("holds its last position").count(),
        1,
        "{}",
        r.stderr
    );
    assert!(r.stderr.contains("x = 0.501"), "{}", r.stderr);
    common::cleanup(&d);
}

#[test]
fn sampled_velocity_is_the_central_difference() {
    let s = parse_series("p", "0\n0.001\n0.004\n0.009\n", Some(1000.0)).unwrap();
    assert_eq!(s.time, vec![0.0, 0.001, 0.002, 0.003]);
    let want = [
        (0.001 - 0.0) / 0.001,
        (0.004 - 0.0) / 0.002,
        (0.009 - 0.001) / 0.002,
        (0.009 - 0.004) / 0.001,
    ];
    for (u, w) in s.u.iter().zip(want) {
        assert!(abs_diff_eq!(*u, w, epsilon = 1e-9), "{} {}", u, w);
    }
    // two columns with uneven times: the difference over the two neighbours
    let s = parse_series("p", "0, 0\n0.5, 1\n2, 4\n", None).unwrap();
    assert_eq!(s.layout, Layout::Time);
    assert!(abs_diff_eq!(s.u[1], 4.0 / 2.0, epsilon = 1e-12));
    // one sample: at rest
    let s = parse_series("p", "position-series rate=1000\n0.3\n", None).unwrap();
    assert_eq!(s.u, vec![0.0]);
}

#[test]
fn sampled_paddle_is_linear_between_samples() {
    let s = PaddleSeries::new(Layout::Time, vec![0.0, 1.0, 2.0], vec![0.0, 1.0, 4.0]);
    // u = [1, 2, 3]
    let a = s.at(0.25);
    assert!(abs_diff_eq!(a.x, 0.25, epsilon = 1e-12) && abs_diff_eq!(a.u, 1.25, epsilon = 1e-12));
    let b = s.at(1.5);
    assert!(abs_diff_eq!(b.x, 2.5, epsilon = 1e-12) && abs_diff_eq!(b.u, 2.5, epsilon = 1e-12));
    let c = s.at(1.0);
    assert!(
        abs_diff_eq!(c.x, 1.0, epsilon = 1e-12)
            && abs_diff_eq!(c.u, 2.0, epsilon = 1e-12)
            && !c.past_end
    );
    let e = s.at(2.0);
    assert!(!e.past_end && abs_diff_eq!(e.x, 4.0, epsilon = 1e-12));
}

#[test]
fn sampled_paddle_holds_its_last_position_at_rest() {
    let s = PaddleSeries::new(Layout::Rate(10.0), vec![0.0, 0.1], vec![0.2, 0.3]);
    let h = s.at(5.0);
    assert!(h.past_end);
    assert_eq!((h.x, h.u), (0.3, 0.0));
    let before = s.at(-1.0);
    assert_eq!((before.x, before.u, before.past_end), (0.2, 0.0, false));
}

/// A series delayed for the damped start rests at its first position
/// first: a series at a rate gets whole samples of it in front, a
/// (time, x) series its times moved on; no delay gives the series itself.
#[test]
fn a_delayed_series_rests_at_its_first_position_first() {
    let s = parse_series("p", "0.1\n0.2\n0.4\n", Some(1000.0)).unwrap();
    let d = s.delayed(0.002);
    assert_eq!(d.layout, Layout::Rate(1000.0));
    assert_eq!(d.x, vec![0.1, 0.1, 0.1, 0.2, 0.4]);
    assert_eq!(d.time.len(), 5);
    let rest = d.at(0.001);
    assert_eq!((rest.x, rest.u), (0.1, 0.0));
    assert!(abs_diff_eq!(d.at(0.004).x, 0.4, epsilon = 1e-12));
    let t = parse_series("p", &format!("{HEADER} time,x\n0 0.1\n0.5 0.2\n"), None).unwrap();
    let dt = t.delayed(0.3);
    assert_eq!(
        (dt.time.clone(), dt.x.clone()),
        (vec![0.3, 0.8], vec![0.1, 0.2])
    );
    let early = dt.at(0.1);
    assert_eq!((early.x, early.u), (0.1, 0.0));
    assert!(abs_diff_eq!(dt.at(0.55).x, 0.15, epsilon = 1e-12));
    assert_eq!(s.delayed(0.0), s);
}

/// The damped start (`[numerics] settle_time`, 0.3 s by default with the
/// dynamic boundary in fast mode, `crate::solver::settle`): NUMERICS
/// carries it, the case's paddle series waits for it (300 samples of the
/// rest position at 1000 Hz in front of the designed motion) and the
/// solver names it. `settle_time = 0` gives the series without the wait
/// and a NUMERICS without the key; the seed's numerics have none unless
/// asked.
#[test]
fn the_paddle_waits_for_the_damped_start() {
    let d = common::fresh_dir("flume-settle");
    let base = "dx = 0.04\ntmax = 0.01\nout = 0.01\n[paddle]\nregular = { ramp = 0.5 }\n";
    std::fs::write(d.join("A.toml"), base).unwrap();
    std::fs::write(
        d.join("B.toml"),
        format!("{base}[numerics]\nsettle_time = 0.0\n"),
    )
    .unwrap();
    for (f, c) in [("A.toml", "a"), ("B.toml", "b")] {
        let out = sphysics(&["flume", "build", f, c], &d);
        assert!(out.status.success(), "{:?}", out);
    }
    let read = |c: &str, f: &str| std::fs::read_to_string(d.join(c).join(f)).unwrap();
    assert!(read("a", "NUMERICS").contains("settle_time = 0.3"));
    assert!(!read("b", "NUMERICS").contains("settle_time"));
    let a = parse_series("a", &read("a", flume::SERIES_FILE), None).unwrap();
    let b = parse_series("b", &read("b", flume::SERIES_FILE), None).unwrap();
    assert_eq!(a.len(), b.len() + 300);
    assert!(a.x[..301].iter().all(|&x| x == b.x[0]), "{:?}", &a.x[..4]);
    assert_eq!(a.x[300..], b.x[..]);
    assert!(b.x[1] != b.x[0], "the designed motion starts at once");
    let r = common::run_solver(&d.join("a"));
    assert!(r.stderr.contains("a damped start of 0.3 s"), "{}", r.stderr);
    let r = common::run_solver(&d.join("b"));
    assert!(!r.stderr.contains("damped start"), "{}", r.stderr);
    assert_eq!(coarse(0.04, 0.01).numerics.settle_time, 0.0);
    common::cleanup(&d);
}

#[test]
fn a_long_series_is_read() {
    let mut t = String::from("position-series rate=1000\n");
    for i in 0..60000 {
        t.push_str(&format!("{}\n", (i as f64 * 1e-3).sin() * 0.1));
    }
    let s = parse_series("long", &t, None).unwrap();
    assert_eq!(s.len(), 60000);
    let m = s.at(59.9985);
    assert!(!m.past_end && abs_diff_eq!(m.x, (59.9985f64).sin() * 0.1, epsilon = 1e-6));
    assert!(s.at(59.9995).past_end);
}

#[test]
fn bad_paddle_series_name_file_line_and_value() {
    let e = parse_series("p.txt", "0.1\n0.2\nabc\n", Some(1000.0)).unwrap_err();
    assert_eq!((e.file.as_str(), e.line), ("p.txt", Some(3)));
    assert!(e.message.contains("'abc'"), "{}", e.message);

    let e = parse_series("p.txt", "0 0.1\n0.1\n", None).unwrap_err();
    assert_eq!(e.line, Some(2));
    assert!(e.message.contains("two values"), "{}", e.message);

    let e = parse_series("p.txt", "\n# only a comment\n", Some(1000.0)).unwrap_err();
    assert_eq!((e.file.as_str(), e.line), ("p.txt", None));
    assert!(e.message.contains("no samples"), "{}", e.message);
    let e = parse_series("p.txt", "position-series time,x\n", None).unwrap_err();
    assert!(e.message.contains("no samples"), "{}", e.message);

    let e = parse_series("p.txt", "0 0.1\n0.1 0.2\n0.1 0.3\n", None).unwrap_err();
    assert_eq!(e.line, Some(3));
    assert!(e.message.contains("increase"), "{}", e.message);

    let e = parse_series("p.txt", "0.1\n", None).unwrap_err();
    assert!(e.message.contains("rate"), "{}", e.message);

    let e = parse_series("p.txt", "position-series rate=-5\n0.1\n", None).unwrap_err();
    assert_eq!(e.line, Some(1));
    let e = parse_series("p.txt", "position-series speed\n0.1\n", None).unwrap_err();
    assert_eq!(e.line, Some(1));
    let e = parse_series("p.txt", "1 2 3\n", None).unwrap_err();
    assert!(e.message.contains("3 values"), "{}", e.message);
}

#[test]
fn the_solver_reports_a_bad_series_with_file_and_line() {
    let d = common::fresh_dir("flume-bad");
    std::fs::write(d.join("F.toml"), "dx = 0.04\ntmax = 0.02\nout = 0.02\n").unwrap();
    flume::build_file(&d.join("F.toml"), &d.join("case")).unwrap();
    let case = d.join("case");
    std::fs::write(
        case.join(flume::SERIES_FILE),
        format!("{} time,x\n0 0.5\n0.01 0.5x\n", HEADER),
    )
    .unwrap();
    let r = common::try_run_solver(&case);
    assert_eq!(r.status.code(), Some(1), "{}", r.stderr);
    assert!(
        r.stderr.contains(&format!("{}:3:", flume::SERIES_FILE)) && r.stderr.contains("'0.5x'"),
        "{}",
        r.stderr
    );
    std::fs::write(
        case.join(flume::SERIES_FILE),
        format!("{} time,x\n", HEADER),
    )
    .unwrap();
    let r = common::try_run_solver(&case);
    assert_eq!(r.status.code(), Some(1), "{}", r.stderr);
    assert!(r.stderr.contains("no samples"), "{}", r.stderr);
    common::cleanup(&d);
}

#[test]
fn a_bad_series_file_stops_the_build() {
    let d = common::fresh_dir("flume-badbuild");
    std::fs::write(d.join("p.txt"), "0.0\n0.1\n\n0.2 0.3\n").unwrap();
    std::fs::write(d.join("F.toml"), "[paddle]\nseries = \"p.txt\"\n").unwrap();
    let e = flume::build_file(&d.join("F.toml"), &d.join("case")).unwrap_err();
    assert!(e.file.ends_with("p.txt"), "{}", e);
    assert_eq!(e.line, Some(4));
    assert!(!d.join("case").exists());
    let out = sphysics(&["flume", "build", "F.toml", "case"], &d);
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&out.stderr).contains("p.txt:4:"));
    common::cleanup(&d);
}

#[test]
fn the_solver_moves_the_paddle_along_the_series() {
    let d = common::fresh_dir("flume-move");
    // a steady push: x = 0.5 + 0.1 t, so u = 0.1 everywhere
    std::fs::write(d.join("p.txt"), "0 0\n1 0.1\n").unwrap();
    std::fs::write(
        d.join("F.toml"),
        "dx = 0.04\ntmax = 0.02\nout = 0.01\n[paddle]\nseries = \"p.txt\"\n[numerics]\nboundary = \"repulsive\"\n",
    )
    .unwrap();
    let c = flume::build_file(&d.join("F.toml"), &d.join("case")).unwrap();
    let case = d.join("case");
    common::run_solver(&case);
    let part = std::fs::read_to_string(case.join("PART_0001")).unwrap();
    let rows: Vec<Vec<f64>> = part
        .lines()
        .map(|l| l.split_whitespace().map(|v| v.parse().unwrap()).collect())
        .collect();
    for r in &rows[c.nbf as usize..c.nb as usize] {
        assert!(abs_diff_eq!(r[2], 0.1, epsilon = 1e-6), "u = {}", r[2]);
        // the first frame is written at the first step past t = 0.01
        assert!(r[0] > 0.501 - 1e-7 && r[0] < 0.501 + 1e-4, "x = {}", r[0]);
    }
    // the fixed boundary stays put
    let ipart = std::fs::read_to_string(case.join("IPART")).unwrap();
    let first: Vec<&str> = ipart.lines().next().unwrap().split_whitespace().collect();
    assert_eq!(first[0].parse::<f64>().unwrap(), rows[0][0]);
    common::cleanup(&d);
}

/// The dynamic boundary's paddle is two staggered layers half a spacing
/// apart; moving along the series, the layer in front keeps its offset
/// (it used to jump back onto the other at the first step, and the water
/// by the paddle fell into the gap: the full-length still flume's gauges
/// 1.3-1.6 m from it read down to -2.37 mm, -1.40 mm since).
#[test]
fn the_dynamic_boundary_paddle_keeps_its_two_layers() {
    let d = common::fresh_dir("flume-move-dbc");
    std::fs::write(d.join("p.txt"), "0 0\n1 0.1\n").unwrap();
    std::fs::write(
        d.join("F.toml"),
        "dx = 0.04\ntmax = 0.02\nout = 0.01\n[paddle]\nseries = \"p.txt\"\n\
         [numerics]\nsettle_time = 0.0\n",
    )
    .unwrap();
    let c = flume::build_file(&d.join("F.toml"), &d.join("case")).unwrap();
    let case = d.join("case");
    common::run_solver(&case);
    let xs = |f: &str| -> Vec<f64> {
        std::fs::read_to_string(case.join(f))
            .unwrap()
            .lines()
            .skip(c.nbf as usize)
            .take(c.paddle as usize)
            .map(|l| l.split_whitespace().next().unwrap().parse().unwrap())
            .collect()
    };
    let (start, moved) = (xs("IPART"), xs("PART_0001"));
    let back = start.iter().cloned().fold(f64::MAX, f64::min);
    let layers = start
        .iter()
        .filter(|&&x| (x - back - 0.02).abs() < 1e-6)
        .count();
    assert!(
        layers > 5,
        "{layers} particles in the front layer: {start:?}"
    );
    // the series moves the back layer to 0.48 + 0.1 t (the paddle stands
    // half a spacing behind its rest position x = 0.5)
    let t_back = moved.iter().cloned().fold(f64::MAX, f64::min) - back;
    assert!(
        t_back > 0.001 - 1e-6 && t_back < 0.0011,
        "moved by {t_back}"
    );
    for (x0, x1) in start.iter().zip(&moved) {
        assert!(
            abs_diff_eq!(x1 - x0, t_back, epsilon = 1e-6),
            "{x0} -> {x1}: not a rigid move of {t_back}"
        );
    }
    common::cleanup(&d);
}

/// What the solver would refuse (or run on wrongly) is refused by the
/// builder itself, naming file, line and value (issue 27).
#[test]
fn nonsense_descriptions_are_refused_with_line_and_value() {
    let gauge = |name: &str, pos: &str| format!("[[gauge]]\nname = \"{name}\"\nposition = {pos}\n");
    let wall = |name: &str, level: &str, d: &str| {
        format!(
            "[[transducer]]\nname = \"{name}\"\non = \"wall\"\nlevel = {level}\ndiameter = {d}\n"
        )
    };
    let cases: Vec<(String, usize, &[&str])> =
        vec![
        (
            gauge("A", "50.0"),
            3,
            &["gauge A", "position = 50", "outside the flume"],
        ),
        (
            gauge("A", "-1.0"),
            3,
            &["gauge A", "position = -1", "outside the flume"],
        ),
        (gauge("A", "nan"), 3, &["position = NaN"]),
        (
            gauge("A", "4.0") + &gauge("A", "5.0"),
            5,
            &["gauge name \"A\" is already used by gauge number 1"],
        ),
        (
            gauge("P1", "4.0") + &wall("P1", "0.2", "0.01"),
            5,
            &["transducer name \"P1\" is already used by gauge number 1"],
        ),
        (gauge("time", "4.0"), 2, &["\"time\" is taken"]),
        (gauge("a,b", "4.0"), 2, &["without commas"]),
        (
            wall("P", "5.0", "0.01"),
            4,
            &["transducer P", "level = 5", "off the wall"],
        ),
        (
            wall("P", "0.2", "-0.01"),
            5,
            &["transducer P", "diameter = -0.01"],
        ),
        (
            "[[transducer]]\nname = \"Q\"\non = \"platform\"\ndistance = 2.0\ndiameter = 0.01\n"
                .to_string(),
            4,
            &["transducer Q", "distance = 2", "off the platform"],
        ),
        ("cfl = 100.0\n".to_string(), 1, &["cfl = 100", "at most 1"]),
        (
            "[numerics]\nviscosity = \"artificial\"\nalpha = 0.0\n".to_string(),
            3,
            &["numerics.alpha = 0", "above 0"],
        ),
        (
            "[numerics]\nnu = -1e-6\n".to_string(),
            2,
            &["numerics.nu = -0.000001", "above 0"],
        ),
        (
            "[numerics]\nwall_viscosity = 2.0\n".to_string(),
            2,
            &["numerics.wall_viscosity = 2", "from 0 to 1"],
        ),
        (
            "[numerics]\nboundary = \"repulsive\"\nwall_pressure = \"extrapolated\"\n".to_string(),
            3,
            &["numerics.wall_pressure = \"extrapolated\"", "boundary = \"dynamic\""],
        ),
        (
            "[numerics]\nmode = \"faithful\"\nwall_pressure = \"extrapolated\"\n".to_string(),
            3,
            &["numerics.wall_pressure = \"extrapolated\"", "needs numerics.mode = \"fast\""],
        ),
        (
            "[numerics]\nmode = \"faithful\"\n\ndensity_filter_hydrostatic = true\n".to_string(),
            4,
            &["numerics.density_filter_hydrostatic = true", "needs numerics.mode = \"fast\""],
        ),
        (
            "[numerics]\nboundary = \"repulsive\"\nboundary_viscosity_factor = 0.0\n".to_string(),
            3,
            &["numerics.boundary_viscosity_factor = 0", "boundary = \"dynamic\""],
        ),
        (
            "[numerics]\nmode = \"faithful\"\nboundary_viscosity_factor = 0.5\n".to_string(),
            3,
            &["numerics.boundary_viscosity_factor = 0.5", "needs numerics.mode = \"fast\""],
        ),
        (
            "[numerics]\nboundary_viscosity_factor = -1.0\n".to_string(),
            2,
            &["numerics.boundary_viscosity_factor = -1", "0 (no friction"],
        ),
        (
            "[numerics]\nwall_pressure = \"mirrored\"\n".to_string(),
            2,
            &["unknown variant"],
        ),
        (
            "\n\ndepth = 0.5\n".to_string(),
            3,
            &["depth = 0.5", "under the platform"],
        ),
        (
            "[structure]\nplatform_level = 0.4\n".to_string(),
            0,
            &["depth = 0.43", "under the platform"],
        ),
    ];
    for (text, line, want) in cases {
        let e = flume::parse("bad.toml", &text).unwrap_err();
        assert_eq!(e.file, "bad.toml");
        if line > 0 {
            assert_eq!(e.line, Some(line), "{text}: {e}");
        }
        for w in want {
            assert!(
                e.message.contains(w),
                "{text}: expected {w:?} in {}",
                e.message
            );
        }
    }
    // The defaults themselves pass.
    flume::parse("ok.toml", &flume::init_text()).unwrap();
}

/// `sphysics flume build` on a refused description writes nothing.
#[test]
fn a_refused_description_builds_nothing() {
    let d = common::fresh_dir("flume-refused");
    std::fs::write(
        d.join("F.toml"),
        "[[gauge]]\nname = \"G\"\nposition = 50.0\n",
    )
    .unwrap();
    let out = sphysics(&["flume", "build", "F.toml", "case"], &d);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{err}");
    assert!(
        err.contains("F.toml:3:") && err.contains("position = 50"),
        "{err}"
    );
    assert!(!d.join("case").exists());
    common::cleanup(&d);
}

#[test]
fn a_designed_wave_past_the_breaking_limit_is_built_with_a_warning() {
    // T = 1 s on the default 0.43 m: L = 1.43 m, kh = 1.89, Miche's highest
    // wave 0.19 m; 0.3 m breaks, 0.1 m does not
    let d = common::fresh_dir("flume-breaking");
    for (h, warns) in [(0.3, true), (0.1, false)] {
        std::fs::write(
            d.join("F.toml"),
            format!(
                "dx = 0.04\ntmax = 0.04\nout = 0.02\n[paddle]\nregular = {{ height = {h}, period = 1.0, ramp = 0.0 }}\n"
            ),
        )
        .unwrap();
        let _ = std::fs::remove_dir_all(d.join("case"));
        let out = sphysics(&["flume", "build", "F.toml", "case"], &d);
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(out.status.success(), "H = {h}: {err}");
        assert_eq!(
            err.contains("warning") && err.contains("breaking limit"),
            warns,
            "H = {h}: {err}"
        );
    }
    common::cleanup(&d);
}

#[test]
fn build_refuses_what_memory_cannot_hold_before_writing_anything() {
    let d = common::fresh_dir("flume-too-large");
    for (text, want) in [
        ("dx = 1e-5\n", "F.toml:1: dx = 0.00001 makes about 7.3e10 particles"),
        (
            "dx = 0.04\n\ntmax = 1e9\n",
            "F.toml:3: tmax = 1000000000 at paddle.rate = 1000 makes a paddle series of about 1.0e12 samples",
        ),
    ] {
        std::fs::write(d.join("F.toml"), text).unwrap();
        let out = Command::new(env!("CARGO_BIN_EXE_sphysics"))
            .args(["flume", "build", "F.toml", "case"])
            .current_dir(&d)
            .env("SPHYSICS_MAX_MEMORY", "1G")
            .output()
            .expect("run sphysics");
        assert_eq!(out.status.code(), Some(1), "{text:?}: {out:?}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains(want), "{text:?}: {err}");
        assert!(!d.join("case").exists(), "{text:?}: a case folder was left");
    }
    // a description that fits is built as before
    std::fs::write(d.join("F.toml"), "dx = 0.04\ntmax = 0.01\n").unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_sphysics"))
        .args(["flume", "build", "F.toml", "case"])
        .current_dir(&d)
        .env("SPHYSICS_MAX_MEMORY", "1G")
        .output()
        .expect("run sphysics");
    assert!(out.status.success(), "{out:?}");
}

/// A probe rate far too fine for the run's length is refused by the solver
/// before it starts, naming PROBES' rate.
#[test]
fn probe_series_that_cannot_fit_on_the_disk_are_refused() {
    let d = common::fresh_dir("flume-probe-disk");
    std::fs::write(
        d.join("F.toml"),
        "dx = 0.04\ntmax = 1000.0\nout = 1000.0\nprobe_rate = 1e15\n\
         [paddle]\nregular = { height = 0.05, period = 1.0, ramp = 0.5 }\nrate = 10.0\n",
    )
    .unwrap();
    let out = sphysics(&["flume", "build", "F.toml", "case"], &d);
    assert!(out.status.success(), "{:?}", out);
    let out = Command::new(env!("CARGO_BIN_EXE_sphysics2d"))
        .arg("-q")
        .current_dir(d.join("case"))
        .output()
        .expect("run sphysics2d");
    assert_eq!(out.status.code(), Some(1), "{out:?}");
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("PROBES: rate = 1000000000000000 samples per second"),
        "{err}"
    );
    assert!(err.contains("free on the disk"), "{err}");
    assert!(!d.join("case/gauges.csv").exists());
}

/// Builds the flume of `text` into `<d>/<name>`; the generator's dialogue
/// (gen.log).
fn built_log(d: &Path, text: &str, name: &str) -> String {
    std::fs::write(d.join(format!("{name}.toml")), text).unwrap();
    let out = sphysics(&["flume", "build", &format!("{name}.toml"), name], d);
    assert!(out.status.success(), "{:?}", out);
    std::fs::read_to_string(d.join(name).join("gen.log")).unwrap()
}

/// `[numerics] viscosity` reaches the generator's answers: the artificial
/// viscosity with its alpha, the laminar ones with their nu (gen.log holds
/// the generator's dialogue; INDAT's viscosity line follows it).
#[test]
fn the_description_viscosity_reaches_the_generator() {
    let d = common::fresh_dir("flume-visc");
    let base = "dx = 0.04\ntmax = 0.04\nout = 0.02\n[paddle]\nregular = { height = 0.1, period = 2.0, ramp = 0.0 }\n";
    for (name, numerics, kind, value) in [
        (
            "art",
            "viscosity = \"artificial\"\nalpha = 0.05\n",
            "1",
            "5.00000007E-02",
        ),
        (
            "lam",
            "viscosity = \"laminar\"\nnu = 2e-6\n",
            "2",
            "1.99999999E-06",
        ),
        (
            "sps",
            "viscosity = \"laminar_sps\"\n",
            "3",
            "9.99999997E-07",
        ),
        ("default", "", "1", "9.99999978E-03"),
    ] {
        let log = built_log(&d, &format!("{base}[numerics]\n{numerics}"), name);
        let at = log.find("Kind of viscosity").expect("the viscosity prompt");
        let lines: Vec<&str> = log[at..].lines().take(5).map(str::trim).collect();
        assert_eq!(lines[2], kind, "{name}: {lines:?}");
        assert_eq!(lines[4], value, "{name}: {lines:?}");
    }
    // the wall viscosity: the default (case 3's) and a chosen one
    for (name, numerics, want) in [
        (
            "wv0",
            "boundary = \"repulsive\"\n",
            "visc_wall =    9.99999975E-06",
        ),
        (
            "wv1",
            "boundary = \"repulsive\"\nwall_viscosity = 0.1\n",
            "visc_wall =   0.100000001",
        ),
    ] {
        let log = built_log(&d, &format!("{base}[numerics]\n{numerics}"), name);
        assert!(log.contains(want), "{name}: {log}");
    }
}

/// The particles of a frame file (x, z) and the boundary count from INDAT.
fn frame_xz(case: &Path, name: &str) -> (usize, Vec<(f64, f64)>) {
    let indat = std::fs::read_to_string(case.join("INDAT")).unwrap();
    let nb: usize = indat.lines().nth(26).unwrap().trim().parse().unwrap();
    let xz = std::fs::read_to_string(case.join(name))
        .unwrap()
        .lines()
        .map(|l| {
            let v: Vec<f64> = l.split_whitespace().map(|s| s.parse().unwrap()).collect();
            (v[0], v[1])
        })
        .collect();
    (nb, xz)
}

/// `boundary = "dynamic"`: the generator's dynamic boundary (INDAT's iBC
/// 2) with rows behind every fixed piece, half a spacing apart and
/// staggered, deep enough for the kernel's reach (six at the default h),
/// each at the hydrostatic density where it is under the water; the paddle
/// stands half a spacing back (its series says so), so that its staggered
/// row, which the generator puts on the water's side, is a spacing from
/// the water. Fast mode runs it (the dynamic boundary's batched walk) and
/// stays with the faithful mode: measured 2.6e-4 dx apart after 0.5 s at
/// dx = 0.04; held here to 0.01 dx after 0.2 s (without the density
/// diffusion and the damped start, and with the original's viscosity at
/// the walls: the faithful mode cannot run any of them).
#[test]
fn the_dynamic_boundary_flume_builds_and_runs() {
    let d = common::fresh_dir("flume-dbc");
    let text = "dx = 0.04\ntmax = 0.2\nout = 0.2\n[paddle]\nregular = { height = 0.1, period = 2.0, ramp = 0.5 }\n\
                [numerics]\nboundary = \"dynamic\"\nviscosity = \"artificial\"\nalpha = 0.01\n\
                density_diffusion = 0.0\nboundary_viscosity_factor = 1.0\nsettle_time = 0.0\n";
    std::fs::write(d.join("F.toml"), text).unwrap();
    let out = sphysics(&["flume", "build", "F.toml", "fast"], &d);
    assert!(out.status.success(), "{:?}", out);
    let fast = d.join("fast");
    let indat = std::fs::read_to_string(fast.join("INDAT")).unwrap();
    assert_eq!(indat.lines().nth(4).unwrap().trim(), "2", "iBC");
    let (nb, xz) = frame_xz(&fast, "IPART");
    // the repulsive-force flume at this spacing has 487 boundary particles
    // (one row); seven rows about septuple them
    assert!((3150..3450).contains(&nb), "nb = {nb}");
    for row in 1..=6 {
        let z = -0.02 * row as f64;
        let n = xz[..nb].iter().filter(|p| (p.1 - z).abs() < 1e-6).count();
        assert!(n > 400, "{n} particles in the bed's row at z = {z}");
    }
    assert_eq!(xz[..nb].iter().filter(|p| p.1 < -0.12 - 1e-6).count(), 0);
    // the deepest row under the water holds the water's bed pressure
    let rho: Vec<(f64, f64, f64)> = std::fs::read_to_string(fast.join("IPART"))
        .unwrap()
        .lines()
        .take(nb)
        .map(|l| {
            let v: Vec<f64> = l.split_whitespace().map(|s| s.parse().unwrap()).collect();
            (v[0], v[1], v[4])
        })
        .collect();
    // (the excess over rho0 grows with the depth under the surface, 0.43 m
    // at the bed, 0.55 m at the deepest row: nearly linearly)
    let at = |z: f64| {
        rho.iter()
            .find(|p| (p.1 - z).abs() < 1e-6 && (p.0 - 8.0).abs() < 0.03)
            .map(|p| p.2 - 1000.0)
            .unwrap_or_else(|| panic!("no boundary particle at x = 8, z = {z}"))
    };
    let (bed, deepest) = (at(0.0), at(-0.12));
    assert!(bed > 1.0, "bed rho - rho0 = {bed}");
    let ratio = deepest / bed / (0.55 / 0.43);
    assert!(
        abs_diff_eq!(ratio, 1.0, epsilon = 0.01),
        "deepest/bed excess {deepest}/{bed}"
    );
    for &(x, z, r) in &rho {
        if z < 0.0 && (1.0..17.0).contains(&x) {
            assert!(r > 1000.0 + bed, "rho {r} at ({x}, {z}): not hydrostatic");
        }
    }
    let series = std::fs::read_to_string(fast.join(flume::SERIES_FILE)).unwrap();
    assert_eq!(series.lines().nth(1).unwrap().trim(), "0.48", "{series}");
    let nbf: usize = indat.lines().nth(27).unwrap().trim().parse().unwrap();
    let paddle_x = xz[nbf..nb].iter().map(|p| p.0).fold(f64::MIN, f64::max);
    let first_water = xz[nb..].iter().map(|p| p.0).fold(f64::MAX, f64::min);
    assert!(
        first_water - paddle_x > 0.99 * 0.04,
        "paddle {paddle_x}, water {first_water}"
    );

    let faithful = d.join("faithful");
    std::fs::create_dir_all(&faithful).unwrap();
    for e in std::fs::read_dir(&fast).unwrap() {
        let e = e.unwrap();
        std::fs::copy(e.path(), faithful.join(e.file_name())).unwrap();
    }
    for (dir, flag) in [(&fast, "--fast"), (&faithful, "--faithful")] {
        let out = Command::new(env!("CARGO_BIN_EXE_sphysics2d"))
            .args(["-q", flag])
            .current_dir(dir)
            .output()
            .unwrap();
        assert!(out.status.success(), "{flag}: {:?}", out);
    }
    let (_, a) = frame_xz(&fast, "EPART");
    let (_, b) = frame_xz(&faithful, "EPART");
    let worst = a
        .iter()
        .zip(&b)
        .map(|(p, q)| (p.0 - q.0).hypot(p.1 - q.1))
        .fold(0.0, f64::max);
    assert!(worst < 0.01 * 0.04, "fast and faithful {worst} m apart");
    common::cleanup(&d);
}

/// `[numerics] kernel`: the generator's kernel answer, so INDAT's first line
/// (i_kernel) is 5 for "wendland" and 3 (the seed's cubic spline) by
/// default; the built Wendland case runs; a name that is not a kernel is
/// refused with its line.
#[test]
fn the_kernel_is_a_numerics_key() {
    let d = common::fresh_dir("flume-kernel");
    for (extra, want) in [("", "3"), ("kernel = \"wendland\"\n", "5")] {
        std::fs::write(
            d.join("F.toml"),
            format!("dx = 0.04\ntmax = 0.004\nout = 0.004\n[numerics]\n{extra}"),
        )
        .unwrap();
        let _ = std::fs::remove_dir_all(d.join("case"));
        let out = sphysics(&["flume", "build", "F.toml", "case"], &d);
        assert!(out.status.success(), "{:?}", out);
        let indat = std::fs::read_to_string(d.join("case/INDAT")).unwrap();
        assert_eq!(indat.lines().next().unwrap().trim(), want, "{extra}");
    }
    let out = Command::new(env!("CARGO_BIN_EXE_sphysics2d"))
        .args(["-q"])
        .current_dir(d.join("case"))
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let e = flume::parse("k.toml", "dx = 0.04\n[numerics]\nkernel = \"spline\"\n").unwrap_err();
    assert_eq!(e.line, Some(3), "{}", e.message);
    assert!(e.message.contains("spline"), "{}", e.message);
    assert_eq!(
        flume::parse("k.toml", "[numerics]\nkernel = \"wendland\"\n")
            .unwrap()
            .numerics
            .kernel,
        flume::KernelKind::Wendland
    );
    common::cleanup(&d);
}

/// `[structure] kind = "wall"`: a plain vertical wall, the preset that
/// sets the toe's three lengths and the platform's length to 0 and keeps
/// the platform level as the wall's top; with no `[[transducer]]` written
/// the default list keeps its wall transducers only. The same description
/// with the four zeros written out and the default kind builds the same
/// particles.
#[test]
fn the_wall_kind_is_a_plain_wall_without_toe_or_platform() {
    let f = flume::parse("w.toml", "[structure]\nkind = \"wall\"\n").unwrap();
    let s = &f.structure;
    assert_eq!(s.kind, flume::STRUCTURE_WALL);
    assert_eq!(
        (s.toe_length, s.toe_height, s.toe_crest, s.platform_length),
        (0.0, 0.0, 0.0, 0.0)
    );
    assert_eq!(s.platform_level, flume::Structure::default().platform_level);
    assert_eq!(s.thickness, flume::Structure::default().thickness);
    assert_eq!(f.transducer.len(), 10, "the ten default wall transducers");
    assert!(f.transducer.iter().all(|t| t.on == "wall"));
    // a written zero is accepted; written transducers are kept as written
    let f = flume::parse(
        "w.toml",
        "[structure]\nkind = \"wall\"\ntoe_height = 0.0\nplatform_level = 0.7\n\
         [[transducer]]\nname = \"W1\"\non = \"wall\"\nlevel = 0.0\ndiameter = 0.01\n\
         [[transducer]]\nname = \"W2\"\non = \"wall\"\nlevel = 0.7\ndiameter = 0.01\n",
    )
    .unwrap();
    assert_eq!(f.structure.platform_level, 0.7);
    assert_eq!(f.transducer.len(), 2);
    // the default is the thesis's structure
    assert_eq!(Flume::default().structure.kind, flume::STRUCTURE_AAU);

    // built: the same particles as the four zeros written out
    let d = common::fresh_dir("flume-wall");
    let base = "dx = 0.04\ntmax = 0.04\nout = 0.04\n[paddle]\ndistance = 3.0\n\
                regular = { height = 0.06, period = 2.0, ramp = 2.0 }\n\
                [[gauge]]\nname = \"G\"\nposition = 1.0\n\
                [[transducer]]\nname = \"W\"\non = \"wall\"\nlevel = 0.0\ndiameter = 0.01\n";
    let preset = format!("{base}[structure]\nkind = \"wall\"\nplatform_level = 0.6\n");
    let zeros = format!(
        "{base}[structure]\ntoe_length = 0.0\ntoe_height = 0.0\ntoe_crest = 0.0\n\
         platform_length = 0.0\nplatform_level = 0.6\n"
    );
    for (name, text) in [("preset", &preset), ("zeros", &zeros)] {
        std::fs::write(d.join(format!("{name}.toml")), text).unwrap();
        let out = sphysics(&["flume", "build", &format!("{name}.toml"), name], &d);
        assert!(out.status.success(), "{name}: {:?}", out);
    }
    let ipart = |n: &str| std::fs::read_to_string(d.join(n).join("IPART")).unwrap();
    assert_eq!(ipart("preset"), ipart("zeros"));
    let case = d.join("preset");
    let f = flume::parse("preset.toml", &preset).unwrap();
    let geo = flume::geometry(&f, f.paddle.x);
    let indat = std::fs::read_to_string(case.join("INDAT")).unwrap();
    let nbf: usize = indat.lines().nth(27).unwrap().trim().parse().unwrap();
    let (_, xz) = frame_xz(&case, "IPART");
    let fixed = &xz[..nbf];
    let eps = 1e-6;
    // the wall's face: one particle a spacing from the bed up to its top
    let face: Vec<f64> = fixed
        .iter()
        .filter(|p| (p.0 - geo.x_wall).abs() < eps && p.1 > -eps && p.1 < 0.6 - eps)
        .map(|p| p.1)
        .collect();
    assert_eq!(face.len(), 15, "{face:?}");
    for (k, z) in face.iter().enumerate() {
        assert!(
            (z - 0.04 * k as f64).abs() < eps,
            "face particle {k} at z = {z}"
        );
    }
    // nothing of the structure stands in the water: every fixed particle
    // above the bed is at or behind the wall's face
    for p in fixed {
        assert!(
            p.1 < eps || p.0 > geo.x_wall - eps || p.0 < geo.x_paddle + eps,
            "a boundary particle in the water at {p:?}"
        );
    }
    // no two boundary particles on top of each other (the cap of a plain
    // wall has no rows of its own that would run down onto the face)
    for (i, p) in fixed.iter().enumerate() {
        for q in &fixed[i + 1..] {
            let r = (p.0 - q.0).hypot(p.1 - q.1);
            assert!(
                r > 0.2 * 0.04,
                "boundary particles {r} m apart at {p:?}, {q:?}"
            );
        }
    }
    // the wall's foot: the square behind the wall and under the bed holds
    // the rows' staggered lattice (6 rows at this h: 21 particles)
    let foot = fixed
        .iter()
        .filter(|p| p.0 > geo.x_wall - eps && p.1 < -eps)
        .count();
    assert_eq!(foot, 21);
    // the water reaches the wall (half a spacing off its face) on a flat bed
    let water = &xz[nb_of(&indat)..];
    let last = water.iter().map(|p| p.0).fold(f64::MIN, f64::max);
    assert!(
        (geo.x_wall - last - 0.04).abs() < 0.5 * 0.04,
        "last water x {last}"
    );
    let lowest = water.iter().map(|p| p.1).fold(f64::MAX, f64::min);
    assert!((lowest - 0.04).abs() < eps, "bottom water row at {lowest}");
    // transducers at the bed and at the wall's top are on the wall
    let probes = std::fs::read_to_string(case.join(flume::PROBES_FILE)).unwrap();
    assert!(probes.contains("normal = [-1.0, 0.0]"), "{probes}");
    common::cleanup(&d);
}

/// INDAT's total boundary count (line 27).
fn nb_of(indat: &str) -> usize {
    indat.lines().nth(26).unwrap().trim().parse().unwrap()
}

/// A `kind` that is not a structure, a toe or platform length with the
/// plain wall, and a platform transducer on it are refused with the key,
/// the value and the line.
#[test]
fn a_bad_structure_kind_is_refused_with_key_and_value() {
    let cases: Vec<(&str, usize, &[&str])> = vec![
        (
            "dx = 0.02\n[structure]\nkind = \"tower\"\n",
            3,
            &["structure.kind = \"tower\"", "\"aau\"", "\"wall\""],
        ),
        (
            "[structure]\nkind = \"wall\"\ntoe_length = 0.3\n",
            3,
            &["structure.toe_length = 0.3", "kind = \"wall\"", "no toe"],
        ),
        (
            "[structure]\nplatform_length = 0.2\nkind = \"wall\"\n",
            2,
            &["structure.platform_length = 0.2", "kind = \"wall\""],
        ),
        (
            "[structure]\nkind = \"wall\"\n[[transducer]]\nname = \"Q\"\non = \"platform\"\n\
             distance = 0.0\ndiameter = 0.01\n",
            5,
            &["transducer Q", "on = \"platform\"", "kind = \"wall\""],
        ),
    ];
    for (text, line, want) in cases {
        let e = flume::parse("bad.toml", text).unwrap_err();
        assert_eq!(e.file, "bad.toml");
        assert_eq!(e.line, Some(line), "{text}: {e}");
        for w in want {
            assert!(
                e.message.contains(w),
                "{text}: expected {w:?} in {}",
                e.message
            );
        }
    }
}

/// The dynamic boundary's platform: the rows behind its underside, edge
/// and top stay above the underside (they ran down under it into the gap
/// over the water before: to z = 0.41 m at dx = 0.02, 0.35 m at 0.04), and
/// no two of its particles share a place.
#[test]
fn the_platform_rows_stay_above_its_underside() {
    for dx in [0.04, 0.02] {
        let d = common::fresh_dir(&format!("flume-platform-{dx}"));
        std::fs::write(
            d.join("F.toml"),
            format!("dx = {dx}\ntmax = 0.01\nout = 0.01\n"),
        )
        .unwrap();
        let out = sphysics(&["flume", "build", "F.toml", "case"], &d);
        assert!(out.status.success(), "{:?}", out);
        let case = d.join("case");
        let indat = std::fs::read_to_string(case.join("INDAT")).unwrap();
        assert_eq!(indat.lines().nth(4).unwrap().trim(), "2", "iBC");
        let nbf: usize = indat.lines().nth(27).unwrap().trim().parse().unwrap();
        let (_, xz) = frame_xz(&case, "IPART");
        let f = Flume::default();
        let s = &f.structure;
        let x_wall = f.paddle.x + f.paddle.distance;
        let x_tip = x_wall - s.platform_length;
        let (under, top) = (s.platform_level, s.platform_level + s.thickness);
        let fixed = &xz[..nbf];
        let below: Vec<_> = fixed
            .iter()
            .filter(|p| p.0 > x_tip - 0.25 * dx && p.0 < x_wall - 1e-9)
            .filter(|p| p.1 > under - 0.15 && p.1 < under - 1e-9)
            .collect();
        assert!(
            below.is_empty(),
            "dx {dx}: boundary particles under the platform: {below:?}"
        );
        // the underside and the top are there, a spacing apart along x
        let on = |z: f64| {
            fixed
                .iter()
                .filter(|p| (p.1 - z).abs() < 1e-9 && p.0 > x_tip - 1e-9 && p.0 < x_wall)
                .count()
        };
        let n = (s.platform_length / dx).round() as usize;
        assert!(
            on(under) >= n && on(top) >= n,
            "dx {dx}: {} and {}",
            on(under),
            on(top)
        );
        let slab: Vec<_> = fixed
            .iter()
            .filter(|p| p.0 > x_tip - dx && p.1 > under - 1e-9)
            .collect();
        for (i, a) in slab.iter().enumerate() {
            for b in &slab[i + 1..] {
                let r = (a.0 - b.0).hypot(a.1 - b.1);
                assert!(
                    r > 0.25 * dx,
                    "dx {dx}: particles {a:?} and {b:?} {r} m apart"
                );
            }
        }
    }
}
