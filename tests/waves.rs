//! The wave tools of `src/waves`: the dispersion relation, Biesel's piston
//! transfer function and the regular paddle series, and the incident /
//! reflected separation on synthetic gauge records whose incident and
//! reflected heights are known, through the library and the `sphysics`
//! command.
//!
//! Tolerances: the spec asks for Hi and Kr within 1 %; the errors measured on
//! these signals are far below that (printed by each test, see the report in
//! the commit), so 1 % is kept as the bound and not tuned.

use approx::abs_diff_eq;
use sphysics::waves::reflect::{analyse, Setup};
use sphysics::waves::{biesel_h_over_s, paddle_regular, wavelength, wavenumber, RegularPaddle, G};
use std::f64::consts::PI;
use std::process::Command;

#[test]
fn dispersion_deep_and_shallow_limits() {
    // deep water: L = g T² / 2π
    for t in [0.5, 1.0, 1.5] {
        let l = wavelength(t, 200.0);
        let want = G * t * t / (2.0 * PI);
        assert!(
            abs_diff_eq!(l / want, 1.0, epsilon = 1e-12),
            "T = {}: {} vs {}",
            t,
            l,
            want
        );
    }
    // shallow water: L = T √(gh) (1 − (kh)²/6 + ...), kh ≈ 0.006 here
    let (t, h) = (100.0, 0.1);
    let l = wavelength(t, h);
    let want = t * (G * h).sqrt();
    assert!(
        abs_diff_eq!(l / want, 1.0, epsilon = 1e-4),
        "{} vs {}",
        l,
        want
    );
    // the root satisfies the relation to rounding everywhere in between
    for (t, h) in [(1.5, 0.5), (0.8, 0.55), (3.0, 0.3), (10.0, 5.0), (0.3, 1.0)] {
        let w = 2.0 * PI / t;
        let k = wavenumber(w, h);
        let res = G * k * (k * h).tanh() / (w * w) - 1.0;
        assert!(res.abs() < 1e-13, "T = {}, h = {}: residual {}", t, h, res);
    }
    assert!(wavenumber(1.0, 0.0).is_nan() && wavenumber(0.0, 1.0).is_nan());
}

#[test]
fn biesel_limits() {
    // shallow: H/S → kh
    for kh in [1e-4, 1e-3, 1e-2] {
        let r = biesel_h_over_s(kh);
        assert!(
            abs_diff_eq!(r / kh, 1.0, epsilon = 1e-6),
            "kh = {}: {}",
            kh,
            r
        );
    }
    // deep: H/S → 2
    for kh in [15.0, 30.0, 1000.0] {
        let r = biesel_h_over_s(kh);
        assert!(abs_diff_eq!(r, 2.0, epsilon = 1e-7), "kh = {}: {}", kh, r);
    }
    // in between (kh up to 5, where it is still below 2 in f64) it rises
    // monotonically
    let mut last = 0.0;
    for i in 1..200 {
        let r = biesel_h_over_s(i as f64 * 0.025);
        assert!(r > last && r < 2.0, "kh = {}", i as f64 * 0.025);
        last = r;
    }
}

#[test]
fn paddle_series_regular() {
    let p = RegularPaddle {
        height: 0.1,
        period: 1.5,
        depth: 0.5,
        rate: 1000.0,
        duration: 12.0,
        ramp: 3.0,
    };
    let s = paddle_regular(&p).unwrap();
    assert_eq!(s.positions.len(), 12001);
    let kh = s.k * p.depth;
    assert!(abs_diff_eq!(
        s.stroke,
        0.1 / biesel_h_over_s(kh),
        epsilon = 1e-15
    ));
    assert_eq!(s.positions[0], 0.0);
    // after the ramp the amplitude is S/2
    let max = s.positions[3000..].iter().cloned().fold(0.0f64, f64::max);
    assert!(
        abs_diff_eq!(max, 0.5 * s.stroke, epsilon = 1e-6 * s.stroke),
        "{} vs {}",
        max,
        s.stroke
    );
    // during the ramp it is smaller
    let early = s.positions[..1500].iter().cloned().fold(0.0f64, f64::max);
    assert!(early < 0.5 * s.stroke);
    assert!(paddle_regular(&RegularPaddle { height: -1.0, ..p }).is_err());
}

/// Deterministic Gaussian noise (xorshift + Box-Muller), so test runs repeat.
struct Noise(u64);
impl Noise {
    fn uniform(&mut self) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        ((self.0 >> 11) as f64 + 0.5) / (1u64 << 53) as f64
    }
    fn gauss(&mut self) -> f64 {
        let (a, b) = (self.uniform(), self.uniform());
        (-2.0 * a.ln()).sqrt() * (2.0 * PI * b).cos()
    }
}

/// One linear component: incident height, reflected height, period, phases.
#[derive(Clone, Copy)]
struct Wave {
    hi: f64,
    hr: f64,
    t: f64,
    phi_i: f64,
    phi_r: f64,
}

/// Gauge records at `x` for the sum of `waves` in depth `h`; incident toward
/// decreasing x unless `increasing`; Gaussian noise of std `noise` (m).
fn records(
    waves: &[Wave],
    x: &[f64],
    h: f64,
    rate: f64,
    duration: f64,
    noise: f64,
    increasing: bool,
) -> Vec<Vec<f64>> {
    let n = (duration * rate).round() as usize;
    let s = if increasing { -1.0 } else { 1.0 };
    let mut rng = Noise(0x9e3779b97f4a7c15);
    x.iter()
        .map(|&xn| {
            (0..n)
                .map(|i| {
                    let t = i as f64 / rate;
                    let mut v = 0.03; // a still-water offset the analysis removes
                    for w in waves {
                        let om = 2.0 * PI / w.t;
                        let k = wavenumber(om, h);
                        v += 0.5 * w.hi * (om * t + s * k * xn + w.phi_i).cos()
                            + 0.5 * w.hr * (om * t - s * k * xn + w.phi_r).cos();
                    }
                    v + noise * rng.gauss()
                })
                .collect()
        })
        .collect()
}

const X_GROUP1: [f64; 3] = [15.73, 15.63, 15.43];
const DEPTH: f64 = 0.5;

fn rel(a: f64, b: f64) -> f64 {
    (a / b - 1.0).abs()
}

#[test]
fn regular_wave_separation() {
    let w = Wave {
        hi: 0.1,
        hr: 0.04,
        t: 1.5,
        phi_i: 0.3,
        phi_r: 2.1,
    };
    // 40.3 s: not a whole number of periods, so the FFT peak bin alone would
    // lose height to scalloping.
    let rec = records(&[w], &X_GROUP1, DEPTH, 1000.0, 40.3, 0.0, false);
    for period in [None, Some(1.5)] {
        let s = Setup {
            x: X_GROUP1.to_vec(),
            depth: DEPTH,
            period,
            toward_increasing_x: false,
        };
        let a = analyse(&rec, 1000.0, &s).unwrap();
        let (ehi, ekr) = (rel(a.peak.hi(), 0.1), rel(a.peak.kr(), 0.4));
        eprintln!(
            "regular, period {:?}: f = {:.6} Hz, Hi = {:.6} ({:.2e}), Kr = {:.6} ({:.2e}), cond {:.3}",
            period, a.peak.f, a.peak.hi(), ehi, a.peak.kr(), ekr, a.peak.cond
        );
        assert!(ehi < 0.01 && ekr < 0.01);
        assert!(a.warnings.is_empty(), "{:?}", a.warnings);
    }
}

#[test]
fn regular_wave_with_noise_and_other_direction() {
    let w = Wave {
        hi: 0.08,
        hr: 0.02,
        t: 1.2,
        phi_i: -1.0,
        phi_r: 0.5,
    };
    let x = [4.14, 4.04, 3.84];
    for increasing in [false, true] {
        // noise of 5 % of Hi (std), on every sample of every gauge
        let rec = records(&[w], &x, DEPTH, 1000.0, 60.0, 0.004, increasing);
        let s = Setup {
            x: x.to_vec(),
            depth: DEPTH,
            period: None,
            toward_increasing_x: increasing,
        };
        let a = analyse(&rec, 1000.0, &s).unwrap();
        let (ehi, ekr) = (rel(a.peak.hi(), 0.08), rel(a.peak.kr(), 0.25));
        eprintln!(
            "noisy, increasing {}: Hi = {:.6} ({:.2e}), Kr = {:.6} ({:.2e})",
            increasing,
            a.peak.hi(),
            ehi,
            a.peak.kr(),
            ekr
        );
        assert!(ehi < 0.01 && ekr < 0.01);
        // the wrong direction swaps the roles: Kr comes out near 1/0.25
        let wrong = Setup {
            toward_increasing_x: !increasing,
            ..s
        };
        let b = analyse(&rec, 1000.0, &wrong).unwrap();
        assert!(rel(b.peak.kr(), 4.0) < 0.01, "{}", b.peak.kr());
    }
}

#[test]
fn two_frequencies_and_five_gauges() {
    let waves = [
        Wave {
            hi: 0.1,
            hr: 0.04,
            t: 1.5,
            phi_i: 0.0,
            phi_r: 1.0,
        },
        Wave {
            hi: 0.04,
            hr: 0.008,
            t: 0.9,
            phi_i: 2.0,
            phi_r: -2.5,
        },
    ];
    let x = [11.73, 11.63, 11.43, 11.2, 10.9];
    // 45 s holds 30 and 50 periods: both components sit on FFT bins
    let rec = records(&waves, &x, DEPTH, 1000.0, 45.0, 0.0, false);
    let s = Setup {
        x: x.to_vec(),
        depth: DEPTH,
        period: None,
        toward_increasing_x: false,
    };
    let a = analyse(&rec, 1000.0, &s).unwrap();
    eprintln!(
        "two frequencies: dominant f = {:.6}, Hi = {:.6}, Kr = {:.6}",
        a.peak.f,
        a.peak.hi(),
        a.peak.kr()
    );
    assert!(rel(a.peak.f, 1.0 / 1.5) < 1e-3);
    assert!(rel(a.peak.hi(), 0.1) < 0.01 && rel(a.peak.kr(), 0.4) < 0.01);
    assert_eq!(
        a.bins.len(),
        2,
        "bins: {:?}",
        a.bins.iter().map(|b| b.f).collect::<Vec<_>>()
    );
    for (b, w) in a.bins.iter().zip(&waves) {
        eprintln!(
            "  bin f = {:.6}: Hi = {:.6}, Kr = {:.6}",
            b.f,
            b.hi(),
            b.kr()
        );
        assert!(rel(b.f, 1.0 / w.t) < 1e-9);
        assert!(rel(b.hi(), w.hi) < 0.01 && rel(b.kr(), w.hr / w.hi) < 0.01);
    }
}

#[test]
fn near_singular_spacing_warns() {
    let l = wavelength(1.5, DEPTH);
    let x = [10.0, 10.0 + 0.5 * l, 10.0 + l];
    let w = Wave {
        hi: 0.1,
        hr: 0.03,
        t: 1.5,
        phi_i: 0.0,
        phi_r: 0.0,
    };
    let rec = records(&[w], &x, DEPTH, 100.0, 30.0, 0.0, false);
    let s = Setup {
        x: x.to_vec(),
        depth: DEPTH,
        period: Some(1.5),
        toward_increasing_x: false,
    };
    let a = analyse(&rec, 100.0, &s).unwrap();
    assert!(a.peak.cond < 1e-6);
    assert_eq!(a.warnings.len(), 1);
    assert!(a.warnings[0].contains("near-singular"));
}

fn write_csv(path: &std::path::Path, names: &[&str], rec: &[Vec<f64>], rate: f64) {
    let mut s = format!("time,{}\n", names.join(","));
    for i in 0..rec[0].len() {
        s.push_str(&format!("{}", i as f64 / rate));
        for r in rec {
            s.push_str(&format!(",{:.6e}", r[i]));
        }
        s.push('\n');
    }
    std::fs::write(path, s).unwrap();
}

fn scratch(tag: &str) -> std::path::PathBuf {
    let d = std::env::temp_dir().join(format!("sphysics-waves-{}-{}", tag, std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

#[test]
fn reflect_command() {
    let d = scratch("reflect");
    let w = Wave {
        hi: 0.1,
        hr: 0.04,
        t: 1.5,
        phi_i: 0.3,
        phi_r: 2.1,
    };
    let rec = records(&[w], &X_GROUP1, DEPTH, 1000.0, 30.0, 0.0, false);
    let csv = d.join("gauges.csv");
    write_csv(&csv, &["G1A", "G1B", "G1C"], &rec, 1000.0);
    let out = Command::new(env!("CARGO_BIN_EXE_sphysics"))
        .args(["reflect", csv.to_str().unwrap(), "--gauges", "G1A,G1B,G1C"])
        .args(["--x", "15.73,15.63,15.43", "--depth", "0.5", "--table"])
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let lines: Vec<&str> = stdout.lines().collect();
    let num = |l: &str, pre: &str, post: &str| -> f64 {
        assert!(l.starts_with(pre) && l.ends_with(post), "{:?}", l);
        l[pre.len()..l.len() - post.len()].parse().unwrap()
    };
    assert!(rel(num(lines[0], "Hi = ", " m"), 0.1) < 0.01);
    assert!(rel(num(lines[1], "Hr = ", " m"), 0.04) < 0.01);
    assert!(rel(num(lines[2], "Kr = ", ""), 0.4) < 0.01);
    assert_eq!(lines[3], "f_Hz,L_m,Hi_m,Hr_m,Kr,conditioning");
    assert!(lines.len() >= 5);

    // a missing column names the file and the columns there are
    let out = Command::new(env!("CARGO_BIN_EXE_sphysics"))
        .args(["reflect", csv.to_str().unwrap(), "--gauges", "G1A,G1B,G9"])
        .args(["--x", "15.73,15.63,15.43", "--depth", "0.5"])
        .output()
        .unwrap();
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("G9") && err.contains("G1A,G1B,G1C"), "{}", err);

    // a non-numeric value names file and line
    std::fs::write(&csv, "time,A,B,C\n0,0,0,0\n0.001,0,x,0\n").unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_sphysics"))
        .args(["reflect", csv.to_str().unwrap(), "--gauges", "A,B,C"])
        .args(["--x", "1,2,3", "--depth", "0.5"])
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        !out.status.success() && err.contains("gauges.csv:3:") && err.contains("\"x\""),
        "{}",
        err
    );
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn reflect_command_time_window() {
    // a record whose first 5 s are a dry spell (NaN, as probes write for a
    // dry gauge) and whose last 5 s are garbage: --start and --end leave the
    // clean part in between
    let d = scratch("window");
    let w = Wave {
        hi: 0.06,
        hr: 0.03,
        t: 1.1,
        phi_i: 1.0,
        phi_r: 0.0,
    };
    let mut rec = records(&[w], &X_GROUP1, DEPTH, 500.0, 40.0, 0.0, false);
    for r in rec.iter_mut() {
        for v in &mut r[..2500] {
            *v = f64::NAN;
        }
        for (i, v) in r[17500..].iter_mut().enumerate() {
            *v = if i % 2 == 0 { 1.0 } else { -1.0 };
        }
    }
    let csv = d.join("gauges.csv");
    write_csv(&csv, &["A", "B", "C"], &rec, 500.0);
    let run = |extra: &[&str]| {
        Command::new(env!("CARGO_BIN_EXE_sphysics"))
            .args(["reflect", csv.to_str().unwrap(), "--gauges", "A,B,C"])
            .args(["--x", "15.73,15.63,15.43", "--depth", "0.5"])
            .args(extra)
            .output()
            .unwrap()
    };
    let out = run(&[]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        !out.status.success() && err.contains("gauges.csv:2:") && err.contains("NaN"),
        "{}",
        err
    );
    let out = run(&["--start", "5", "--end", "34.998"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let stdout = String::from_utf8_lossy(&out.stdout);
    let hi: f64 = stdout.lines().next().unwrap()[5..]
        .trim_end_matches(" m")
        .parse()
        .unwrap();
    let kr: f64 = stdout.lines().nth(2).unwrap()[5..].parse().unwrap();
    eprintln!("window: Hi = {}, Kr = {}", hi, kr);
    assert!(rel(hi, 0.06) < 0.01 && rel(kr, 0.5) < 0.01, "{}", stdout);
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn paddle_command() {
    let d = scratch("paddle");
    let f = d.join("paddle.txt");
    let out = Command::new(env!("CARGO_BIN_EXE_sphysics"))
        .args([
            "paddle", "regular", "--height", "0.1", "--period", "1.5", "--depth", "0.5",
        ])
        .args([
            "--duration",
            "5",
            "--ramp",
            "1.5",
            "-o",
            f.to_str().unwrap(),
        ])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        stdout.contains("stroke S = ") && stdout.contains("wavelength L = "),
        "{}",
        stdout
    );
    let text = std::fs::read_to_string(&f).unwrap();
    let v: Vec<f64> = text.lines().map(|l| l.parse().unwrap()).collect();
    assert_eq!(v.len(), 5001);
    let p = RegularPaddle {
        height: 0.1,
        period: 1.5,
        depth: 0.5,
        rate: 1000.0,
        duration: 5.0,
        ramp: 1.5,
    };
    let s = paddle_regular(&p).unwrap();
    for (a, b) in v.iter().zip(&s.positions) {
        assert!(abs_diff_eq!(a, b, epsilon = 5e-10));
    }
    let _ = std::fs::remove_dir_all(&d);
}

fn run_sphysics(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_sphysics"))
        .args(args)
        .output()
        .unwrap()
}

#[test]
fn paddle_past_the_breaking_limit_warns() {
    // T = 1 s on 0.5 m: L = 1.51 m, kh = 2.08, limit H/L = 0.137: 0.25 m
    // is past it (H/L = 0.165), 0.1 m is not.
    let args = |h: &'static str| {
        vec![
            "paddle",
            "regular",
            "--height",
            h,
            "--period",
            "1",
            "--depth",
            "0.5",
            "--duration",
            "1",
        ]
    };
    let out = run_sphysics(&args("0.25"));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{err}");
    assert!(
        err.contains("warning") && err.contains("breaking limit") && err.contains("Miche"),
        "{err}"
    );
    let out = run_sphysics(&args("0.1"));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success() && !err.contains("warning"), "{err}");
    // the limit itself: 0.142 tanh(kh) in H/L
    let k = wavenumber(2.0 * PI, 0.5);
    let hmax = 0.142 * (k * 0.5).tanh() * 2.0 * PI / k;
    assert!(sphysics::waves::breaking_warning(hmax * 1.001, k, 0.5).is_some());
    assert!(sphysics::waves::breaking_warning(hmax * 0.999, k, 0.5).is_none());
}

#[test]
fn paddle_negative_height_is_a_value_and_refused() {
    let out = run_sphysics(&[
        "paddle", "regular", "--height", "-0.1", "--period", "1", "--depth", "0.5",
    ]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{err}");
    assert!(
        err.contains("height = -0.1 must be a positive number"),
        "{err}"
    );
    assert!(out.stdout.is_empty());
}

#[test]
fn reflect_nan_position_or_coincident_gauges_are_errors() {
    let d = scratch("reflect-bad");
    let w = Wave {
        hi: 0.1,
        hr: 0.04,
        t: 1.5,
        phi_i: 0.3,
        phi_r: 2.1,
    };
    let rec = records(&[w], &X_GROUP1, DEPTH, 1000.0, 10.0, 0.0, false);
    let csv = d.join("gauges.csv");
    write_csv(&csv, &["G1A", "G1B", "G1C"], &rec, 1000.0);
    let c = csv.to_str().unwrap();
    for (g, x, want) in [
        ("G1A,G1B,G1C", "15.73,NaN,15.43", "position 2 = NaN"),
        ("G1A,G1B,G1C", "15.73,15.63,15.73", "positions 1 and 3"),
        ("G1A,G1A,G1C", "15.73,15.63,15.43", "\"G1A\" is given twice"),
    ] {
        let out = run_sphysics(&["reflect", c, "--gauges", g, "--x", x, "--depth", "0.5"]);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(1), "{x}: {err}");
        assert!(err.contains(want), "{x}: expected {want:?} in {err}");
        assert!(out.stdout.is_empty());
    }
    // the library refuses them too
    let s = Setup {
        x: vec![1.0, 1.0, 2.0],
        depth: 0.5,
        period: None,
        toward_increasing_x: false,
    };
    assert!(analyse(&rec, 1000.0, &s).unwrap_err().contains("coincide"));
    let _ = std::fs::remove_dir_all(&d);
}

/// `sphysics flume profile`: synthetic records at the default description's
/// nine gauges (an incident wave that loses 2 % of its height per metre,
/// and a reflected one); each station's row is the `sphysics reflect`
/// answer over the same window, its Hi the height at the station; the PNG is
/// written; a station the records do not reach says so; a description whose
/// paddle follows a series needs --period.
#[test]
fn flume_profile_command() {
    let d = scratch("profile");
    let desc = d.join("FLUME.toml");
    let out = run_sphysics(&["flume", "init", desc.to_str().unwrap()]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let case = d.join("case");
    std::fs::create_dir_all(&case).unwrap();
    let gauges = sphysics::flume::default_gauges();
    let (t, depth, rate) = (2.0, 0.43, 100.0);
    let w = 2.0 * PI / t;
    let k = wavenumber(w, depth);
    let hi_at = |pos: f64| 0.1 * (1.0 - 0.02 * (17.0 - pos));
    let rec: Vec<Vec<f64>> = gauges
        .iter()
        .map(|g| {
            let h = hi_at(g.position);
            (0..2000)
                .map(|i| {
                    let s = i as f64 / rate;
                    0.5 * h * (w * s + k * g.position).cos()
                        + 0.15 * h * (w * s - k * g.position + 1.0).cos()
                })
                .collect()
        })
        .collect();
    let names: Vec<&str> = gauges.iter().map(|g| g.name.as_str()).collect();
    write_csv(&case.join("gauges.csv"), &names, &rec, rate);
    let png = d.join("profile.png");
    let profile = |more: &[&str]| {
        let mut args = vec![
            "flume",
            "profile",
            desc.to_str().unwrap(),
            case.to_str().unwrap(),
        ];
        args.extend_from_slice(more);
        run_sphysics(&args)
    };
    let out = profile(&["-o", png.to_str().unwrap()]);
    let stdout = String::from_utf8_lossy(&out.stdout).to_string();
    let stderr = String::from_utf8_lossy(&out.stderr).to_string();
    assert!(out.status.success(), "{}", stderr);
    let lines: Vec<&str> = stdout.lines().collect();
    assert_eq!(
        lines[0],
        "gauges,from_paddle_m,start_s,end_s,Hi_m,Hr_m,Kr,Hi_over_H"
    );
    assert_eq!(lines.len(), 4, "{}", stdout);
    assert!(std::fs::read(&png).unwrap().starts_with(b"\x89PNG"));
    for (g, l) in ["G1", "G2", "G3"].iter().zip(&lines[1..]) {
        let v: Vec<&str> = l.split(',').collect();
        let group: Vec<&sphysics::flume::Gauge> =
            gauges.iter().filter(|x| x.name.starts_with(g)).collect();
        assert_eq!(
            v[0],
            group
                .iter()
                .map(|x| x.name.as_str())
                .collect::<Vec<_>>()
                .join("+")
        );
        let from: f64 = v[1].parse().unwrap();
        let hi: f64 = v[4].parse().unwrap();
        // Measured: within 0.07 % of the height at the station's mean
        // position (its gauges' heights differ by up to 0.6 %).
        assert!(
            rel(hi, hi_at(17.0 - from)) < 0.002,
            "{}: Hi {} at {}",
            g,
            hi,
            from
        );
        let x: Vec<String> = group.iter().map(|x| x.position.to_string()).collect();
        let r = run_sphysics(&[
            "reflect",
            case.join("gauges.csv").to_str().unwrap(),
            "--gauges",
            &v[0].replace('+', ","),
            "--x",
            &x.join(","),
            "--depth",
            "0.43",
            "--period",
            "2",
            "--start",
            v[2],
            "--end",
            v[3],
        ]);
        let r = String::from_utf8_lossy(&r.stdout).to_string();
        assert_eq!(
            r.lines().next().unwrap(),
            format!("Hi = {} m", v[4]),
            "{}",
            g
        );
    }
    // Records cut at 12 s: G3's window is past their end.
    let short: Vec<Vec<f64>> = rec.iter().map(|r| r[..1200].to_vec()).collect();
    write_csv(&case.join("gauges.csv"), &names, &short, rate);
    let out = profile(&[]);
    let stdout = String::from_utf8_lossy(&out.stdout).to_string();
    let stderr = String::from_utf8_lossy(&out.stderr).to_string();
    assert!(out.status.success(), "{}", stderr);
    assert!(
        stdout.lines().nth(3).unwrap().ends_with("NaN,NaN,NaN,NaN"),
        "{}",
        stdout
    );
    assert!(
        stderr.contains("G3A, G3B, G3C: not analysed: the records end at 11.99 s"),
        "{}",
        stderr
    );
    // Records of one second: no station analysed, an error.
    let one: Vec<Vec<f64>> = rec.iter().map(|r| r[..100].to_vec()).collect();
    write_csv(&case.join("gauges.csv"), &names, &one, rate);
    let out = profile(&[]);
    let stderr = String::from_utf8_lossy(&out.stderr).to_string();
    assert_eq!(out.status.code(), Some(1), "{}", stderr);
    assert!(
        stderr.contains("no station could be analysed"),
        "{}",
        stderr
    );
    // A paddle series: no period to analyse at unless given.
    std::fs::write(d.join("p.txt"), "0\n0\n").unwrap();
    std::fs::write(&desc, "[paddle]\nseries = \"p.txt\"\n").unwrap();
    let out = profile(&[]);
    let stderr = String::from_utf8_lossy(&out.stderr).to_string();
    assert_eq!(out.status.code(), Some(1));
    assert!(stderr.contains("give --period"), "{}", stderr);
    let out = profile(&["--period", "-2"]);
    let stderr = String::from_utf8_lossy(&out.stderr).to_string();
    assert!(
        !out.status.success() && stderr.contains("--period -2"),
        "{}",
        stderr
    );
    let _ = std::fs::remove_dir_all(&d);
}
