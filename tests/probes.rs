//! Wave gauges and pressure transducers (`src/probes`): the PROBES file's
//! errors, and a still tank run with and without probes: every standard
//! output byte-identical, the gauges reading the still-water level and the
//! transducers the hydrostatic pressure once the tank has settled.

use approx::abs_diff_eq;
mod common;

use sphysics::probes::ProbeList;
use std::path::Path;

/// A 0.6 m square tank with 0.39 m of water at rest on a simple cubic
/// lattice of 0.02 m (dynamic boundary particles, Wendland kernel,
/// predictor-corrector, Shepard filter), run for 0.6 s: our own small case
/// for the probes (shared with tests/fast_still_water.rs).
const TANK: &str = common::STILL_TANK;

const DX: f64 = 0.02;

fn tank(tag: &str) -> std::path::PathBuf {
    let d = common::fresh_dir(tag);
    common::generate_in(&d, TANK.as_bytes(), tag);
    d
}

fn read_csv(p: &Path) -> (Vec<String>, Vec<Vec<f64>>) {
    let text = std::fs::read_to_string(p).unwrap_or_else(|e| panic!("{}: {}", p.display(), e));
    let mut lines = text.lines();
    let header: Vec<String> = lines.next().unwrap().split(',').map(String::from).collect();
    let rows = lines
        .map(|l| l.split(',').map(|f| f.parse().unwrap()).collect())
        .collect();
    (header, rows)
}

fn err_of(text: &str) -> String {
    ProbeList::parse(text, "PROBES").unwrap_err().to_string()
}

#[test]
fn probes_file_errors() {
    let ok = ProbeList::parse(
        "rate = 500\n[[gauge]]\nname = \"G1\"\nx = 1\n[[transducer]]\nname = \"P1\"\nx = 0\nz = 0.1\ndiameter = 0.019\nnormal = [1.0, 0.0]\n",
        "PROBES",
    )
    .unwrap();
    assert_eq!(ok.rate, 500.0);
    assert_eq!(ok.still_water, None);
    assert_eq!(ok.gauges[0].x, 1.0);
    assert_eq!(ok.transducers[0].normal, [1.0, 0.0]);

    let e = err_of("[[gauge]]\nname = \"G1\"\nx = \"five\"\n");
    assert!(e.starts_with("PROBES:3:") && e.contains("five"), "{}", e);
    let e = err_of("[[gauge]]\nname = \"G1\"\nx = 1.0\nxx = 2\n");
    assert!(e.starts_with("PROBES:4:") && e.contains("xx"), "{}", e);
    let e = err_of("[[gauge]]\nname = \"G1\"\nx = 1.0\n[[gauge]]\nname = \"G1\"\nx = 2.0\n");
    assert!(
        e.starts_with("PROBES:5:") && e.contains("already used on line 2"),
        "{}",
        e
    );
    let e = err_of("rate = -3\n");
    assert!(e.starts_with("PROBES:1:") && e.contains("-3"), "{}", e);
    let e = err_of(
        "[[transducer]]\nname = \"P\"\nx = 0\nz = 0.1\ndiameter = 0.01\nnormal = [1.0, 1.0]\n",
    );
    assert!(
        e.starts_with("PROBES:6:") && e.contains("unit vector"),
        "{}",
        e
    );
    let e = err_of("[[transducer]]\nname = \"P\"\nx = 0\nz = 0.1\nnormal = [1.0, 0.0]\n");
    assert!(e.starts_with("PROBES:") && e.contains("diameter"), "{}", e);
    let e = err_of("[[gauge]]\nname = \"A,B\"\nx = 1\n");
    assert!(e.starts_with("PROBES:2:") && e.contains("commas"), "{}", e);
}

#[test]
fn probes_outside_the_domain_or_off_the_wall_are_errors() {
    let d = tank("probes-bad");
    let cases = [
        (
            "[[gauge]]\nname = \"G\"\nx = 0.3\n[[gauge]]\nname = \"G2\"\nx = 7.5\n",
            "PROBES:6:",
            "outside the domain",
        ),
        (
            "[[transducer]]\nname = \"P\"\nx = 0.3\nz = 0.2\ndiameter = 0.0\nnormal = [1.0, 0.0]\n",
            "PROBES:3:",
            "not on a wall",
        ),
    ];
    for (text, place, what) in cases {
        std::fs::write(d.join("PROBES"), text).unwrap();
        let r = common::try_run_solver(&d);
        assert!(!r.status.success(), "{}", text);
        assert!(
            r.stderr.contains(place) && r.stderr.contains(what),
            "{}",
            r.stderr
        );
    }
    common::cleanup(&d);
}

#[test]
fn still_tank_gauges_and_transducers() {
    // without probes
    let plain = tank("probes-plain");
    common::run_solver(&plain);
    // with probes: the still-water level is the top particle row plus half
    // a spacing, the level the particles' volumes fill to (the generator's
    // block fill puts its top row at 0.40).
    let ipart = std::fs::read_to_string(plain.join("IPART")).unwrap();
    let top = ipart
        .lines()
        .map(|l| {
            let f: Vec<f64> = l.split_whitespace().map(|v| v.parse().unwrap()).collect();
            (f[0], f[1])
        })
        .filter(|&(x, z)| x > 0.01 && x < 0.59 && z > 0.01 && z < 0.59)
        .map(|(_, z)| z)
        .fold(f64::MIN, f64::max);
    assert!(
        abs_diff_eq!(top, 0.40, epsilon = 1e-6),
        "top fluid row at {}",
        top
    );
    let level = top + DX / 2.0;
    let with = tank("probes-with");
    let probes = format!(
        "# gauges across the tank and transducers on the left wall and the floor\n\
         still_water = {level}\n\
         [[gauge]]\nname = \"G1\"\nx = 0.1\n\
         [[gauge]]\nname = \"G2\"\nx = 0.3\n\
         [[gauge]]\nname = \"G3\"\nx = 0.47\n\
         [[transducer]]\nname = \"W10\"\nx = 0.0\nz = 0.10\ndiameter = 0.019\nnormal = [1.0, 0.0]\n\
         [[transducer]]\nname = \"W20\"\nx = 0.0\nz = 0.20\ndiameter = 0.019\nnormal = [1.0, 0.0]\n\
         [[transducer]]\nname = \"W25\"\nx = 0.0\nz = 0.25\ndiameter = 0.008\nnormal = [1.0, 0.0]\n\
         [[transducer]]\nname = \"F30\"\nx = 0.3\nz = 0.0\ndiameter = 0.019\nnormal = [0.0, 1.0]\n"
    );
    std::fs::write(with.join("PROBES"), probes).unwrap();
    common::run_solver(&with);

    // every standard output byte-identical (the plain run's files, CPU-time
    // lines masked)
    let report = common::assert_same_dirs(&plain, &with, &common::solver_options(), "probes");
    common::assert_compared(
        &report,
        &[
            "EPART",
            "DT",
            "ENERGY",
            "PART_0005",
            "sph.out",
            "run.stdout",
        ],
        "probes",
    );

    let (gh, g) = read_csv(&with.join("gauges.csv"));
    let (ph, p) = read_csv(&with.join("pressure.csv"));
    assert_eq!(gh, ["time", "G1", "G2", "G3"]);
    assert_eq!(ph, ["time", "W10", "W20", "W25", "F30"]);
    // one sample per millisecond, at exactly k/1000, from 0 to the end
    let tend = {
        let dt = std::fs::read_to_string(with.join("DT")).unwrap();
        let last = dt.lines().last().unwrap();
        last.split_whitespace()
            .next()
            .unwrap()
            .parse::<f64>()
            .unwrap()
    };
    assert_eq!(g.len(), p.len());
    assert_eq!(
        g.len(),
        (tend * 1000.0).floor() as usize + 1,
        "end time {}",
        tend
    );
    for (k, row) in g.iter().enumerate() {
        assert_eq!(row[0], k as f64 / 1000.0);
        assert_eq!(p[k][0], row[0]);
    }
    // "Settled" is the mean over the last 0.2 s: the tank still rings in
    // its vertical acoustic mode (period about 0.1 s, pressure swings of
    // about ±30 % at 0.6 s, decaying slowly), so two whole periods are
    // averaged. Measured: gauges 1.6 to 1.8 mm below the level (bound dx/2
    // = 10 mm), transducers -0.3 % to +1.9 % (bound 3 %; the floor's F30
    // +1.9 % now that it reads the floor, not one h above it: issue 24's
    // transducers sample 2h off the face and correct to it).
    let settled = |rows: &[Vec<f64>], col: usize| -> (f64, f64) {
        let tail: Vec<f64> = rows
            .iter()
            .filter(|r| r[0] >= 0.4)
            .map(|r| r[col])
            .collect();
        let mean = tail.iter().sum::<f64>() / tail.len() as f64;
        let dev = tail.iter().map(|v| (v - mean).abs()).fold(0.0, f64::max);
        (mean, dev)
    };
    for (j, name) in gh.iter().enumerate().skip(1) {
        let (m, dev) = settled(&g, j);
        eprintln!(
            "gauge {}: mean elevation {:+.5} m (max deviation {:.5}), bound dx/2 = {}",
            name,
            m,
            dev,
            DX / 2.0
        );
        assert!(m.abs() < DX / 2.0 && (m + dev).abs() < DX / 2.0 && (m - dev).abs() < DX / 2.0);
    }
    let rho_g = 1000.0 * 9.81;
    let want = [
        rho_g * (level - 0.10),
        rho_g * (level - 0.20),
        rho_g * (level - 0.25),
        rho_g * level, // the floor transducer reads the floor
    ];
    for (j, w) in want.iter().enumerate() {
        let (m, dev) = settled(&p, j + 1);
        let err = m / w - 1.0;
        eprintln!(
            "transducer {}: mean {:.1} Pa, want {:.1} Pa, error {:+.4} (max deviation {:.1} Pa)",
            ph[j + 1],
            m,
            w,
            err,
            dev
        );
        assert!(err.abs() < 0.03);
    }
    common::cleanup(&plain);
    common::cleanup(&with);
}

/// A water column (0.30 m wide, 0.40 m of particles) collapsing in the same
/// tank, run to 4 s: 29 gauges 0.02 m apart across it.
///
/// Volume: once the first run-up has fallen back (t >= 1 s), the gauges'
/// elevations integrated across the tank give the water's area, n dx dz
/// (bound 5 %; measured -0.6 % to +2.9 %). During the run-up (0.4 to
/// 0.7 s) a thin sheet on the wall counts as a full column and the integral
/// is up to 22 % too large, so those times are not checked. Dry columns read
/// NaN at the start.
///
/// Sloshing: the water then sloshes in the tank's first mode; the period
/// from the zero crossings of the difference of two gauges near the ends
/// (x = 0.06, 0.54) after 1.3 s is compared with linear theory for a tank
/// 0.58 m wide (the fluid's extent) and the mean depth, 0.959 s (bound 5 %;
/// a trial run gave 0.933 s, 2.7 % short).
#[test]
fn collapsing_column_volume_from_gauges() {
    let case = TANK
        .replace(
            "0.02,0.58          water block",
            "0.02,0.30          water block",
        )
        .replace("0.6,0.1            end time", "4.0,0.5            end time");
    let d = common::fresh_dir("probes-column");
    common::generate_in(&d, case.as_bytes(), "probes-column");
    let mut probes = String::from("rate = 200.0\nstill_water = 0.0\n");
    for i in 0..29 {
        probes.push_str(&format!(
            "[[gauge]]\nname = \"G{:02}\"\nx = {:.2}\n",
            i,
            0.02 + 0.02 * i as f64
        ));
    }
    std::fs::write(d.join("PROBES"), probes).unwrap();
    common::run_solver(&d);
    let nfluid = {
        let ipart = std::fs::read_to_string(d.join("IPART")).unwrap();
        ipart
            .lines()
            .filter(|l| {
                let f: Vec<f64> = l.split_whitespace().map(|v| v.parse().unwrap()).collect();
                f[0] > 0.01 && f[0] < 0.59 && f[1] > 0.01 && f[1] < 0.59
            })
            .count()
    };
    assert_eq!(nfluid, 15 * 20);
    let area = nfluid as f64 * DX * DX;
    let (_, g) = read_csv(&d.join("gauges.csv"));
    assert!(
        g[0][1..].iter().any(|v| v.is_nan()),
        "dry columns at the start read NaN"
    );
    assert!(g[0][1] > 0.40 && g[0][1] < 0.42);
    let (mut lo, mut hi) = (f64::MAX, f64::MIN);
    for row in g.iter().filter(|r| r[0] >= 1.0) {
        let a: f64 = row[1..].iter().sum::<f64>() * DX;
        let e = a / area - 1.0;
        lo = lo.min(e);
        hi = hi.max(e);
    }
    eprintln!(
        "column: gauge-integrated area error from t = 1 s: {:+.4} to {:+.4} (bound 0.05)",
        lo, hi
    );
    assert!(lo.abs() < 0.05 && hi.abs() < 0.05);

    let diff: Vec<(f64, f64)> = g.iter().map(|r| (r[0], r[3] - r[27])).collect();
    let mut zeros = Vec::new();
    for w in diff.windows(2) {
        let ((t0, a), (t1, b)) = (w[0], w[1]);
        if t1 >= 1.3 && (a < 0.0) != (b < 0.0) {
            zeros.push(t0 + (t1 - t0) * a / (a - b));
        }
    }
    assert!(zeros.len() >= 5, "crossings {:?}", zeros);
    let period = (zeros[zeros.len() - 1] - zeros[0]) / ((zeros.len() - 1) as f64 / 2.0);
    let (width, depth) = (0.58, area / 0.58);
    let k = std::f64::consts::PI / width;
    let linear = 2.0 * std::f64::consts::PI / (9.81 * k * (k * depth).tanh()).sqrt();
    eprintln!(
        "column: sloshing period {:.4} s from {} crossings, linear first mode {:.4} s, error {:+.4} (bound 0.05)",
        period,
        zeros.len(),
        linear,
        period / linear - 1.0
    );
    assert!(abs_diff_eq!(period / linear, 1.0, epsilon = 0.05));
    common::cleanup(&d);
}

/// A checkpointed run (run type 2, to 0.25 s) and its restart (run type 3,
/// to 0.45 s) in one folder: the restart goes on from the last frame, keeps
/// the first run's rows before it and writes its own after them, so
/// gauges.csv has one header and every k/rate once, in order.
#[test]
fn restart_continues_the_probe_files() {
    let first = TANK
        .replace(
            "0                  run type: 0 new run",
            "2                  run type: 2 checkpoints",
        )
        .replace("0.6,0.1            end time", "0.25,0.1           end time");
    let d = common::fresh_dir("probes-restart");
    common::generate_in(&d, first.as_bytes(), "probes-restart");
    std::fs::write(
        d.join("PROBES"),
        "rate = 500\n[[gauge]]\nname = \"G\"\nx = 0.3\n[[transducer]]\nname = \"P\"\nx = 0.0\nz = 0.1\ndiameter = 0.0\nnormal = [1.0, 0.0]\n",
    )
    .unwrap();
    common::run_solver(&d);
    let (_, g1) = read_csv(&d.join("gauges.csv"));
    // no still_water given: the default is the case's h_SWL (0.4 m here),
    // so the gauge starts at the 0.41 m level minus 0.4
    assert!(abs_diff_eq!(g1[0][1], 0.01, epsilon = 1e-3), "{}", g1[0][1]);
    let again = first
        .replace(
            "2                  run type: 2 checkpoints",
            "3                  run type: 3 restart",
        )
        .replace("0.25,0.1           end time", "0.45,0.1           end time");
    common::generate_in(&d, again.as_bytes(), "probes-restart");
    common::run_solver(&d);
    for f in ["gauges.csv", "pressure.csv"] {
        let text = std::fs::read_to_string(d.join(f)).unwrap();
        assert_eq!(text.matches("time,").count(), 1, "{}: one header", f);
        let (_, rows) = read_csv(&d.join(f));
        for (k, r) in rows.iter().enumerate() {
            assert_eq!(r[0], k as f64 / 500.0, "{}: row {}", f, k + 1);
        }
        assert!(
            rows.last().unwrap()[0] >= 0.45 - 0.002,
            "{}: ends at {}",
            f,
            rows.last().unwrap()[0]
        );
    }
    // The restart goes on from the frame at 0.2 s, so the first run's rows
    // from 0.2 to 0.25 s are written again (a kept copy would have broken
    // the k/rate sequence above); recomputed from the frame's 8-digit
    // state, they agree with the first run's to well within 1e-6 m.
    let (_, g2) = read_csv(&d.join("gauges.csv"));
    assert!(g1.len() > 100 && g2.len() > g1.len());
    let worst = g1
        .iter()
        .zip(&g2)
        .map(|(a, b)| (a[1] - b[1]).abs())
        .fold(0.0, f64::max);
    eprintln!(
        "restart: first run {} rows, {} in all, largest change of a first-run row {:.2e} m",
        g1.len(),
        g2.len(),
        worst
    );
    assert!(worst < 1e-6);
    common::cleanup(&d);
}
