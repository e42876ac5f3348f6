//! Fast mode on water at rest (issue 10): a tank of still water must stay
//! at rest. Our own small case (no `../shared` needed): a 0.6 m square
//! tank with 0.40 m of water on a simple cubic lattice of 0.02 m, dynamic
//! boundary particles, Wendland kernel, predictor-corrector, Shepard
//! filter, run for 3 s in fast mode.
//!
//! The dynamic boundary starts with the walls at the reference density
//! (no hydrostatic pressure in them), so the water first sinks a little
//! into them and rings; "after settling" is the state at 3 s. Bound: every
//! fluid particle slower than 1 % of the shallow-water wave speed
//! sqrt(g h) = 1.98 m/s, i.e. 0.0198 m/s. Measured at 3 s: fastest 0.0167
//! m/s, mean 0.0050 m/s (at 1 s the fastest was still 0.035 m/s).

use approx::abs_diff_eq;
mod common;

use std::process::Command;

/// The still tank of `common`, run for 3 s with a frame every second.
fn tank() -> String {
    let from = "0.6,0.1            end time";
    assert!(common::STILL_TANK.contains(from));
    common::STILL_TANK.replace(from, "3.0,1.0            end time")
}

/// Rows of a frame file: x, z, u, w, rho, p, mass.
fn rows(text: &str) -> Vec<Vec<f64>> {
    text.lines()
        .map(|l| l.split_whitespace().map(|v| v.parse().unwrap()).collect())
        .collect()
}

#[test]
fn still_water_stays_at_rest_in_fast_mode() {
    let d = common::fresh_dir("fast-still");
    common::generate_in(&d, tank().as_bytes(), "fast-still");
    let out = Command::new(env!("CARGO_BIN_EXE_sphysics2d"))
        .args(["--fast", "-q"])
        .current_dir(&d)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let start = rows(&std::fs::read_to_string(d.join("IPART")).unwrap());
    let end = rows(&std::fs::read_to_string(d.join("EPART")).unwrap());
    assert_eq!(start.len(), end.len());
    // The fluid: the particles that start inside the walls' frame.
    let fluid: Vec<usize> = (0..start.len())
        .filter(|&i| {
            let (x, z) = (start[i][0], start[i][1]);
            x > 0.01 && x < 0.59 && z > 0.01
        })
        .collect();
    assert_eq!(fluid.len(), 29 * 20, "fluid particles");
    let speed = |r: &Vec<f64>| r[2].hypot(r[3]);
    let fastest = fluid.iter().map(|&i| speed(&end[i])).fold(0.0, f64::max);
    let mean = fluid.iter().map(|&i| speed(&end[i])).sum::<f64>() / fluid.len() as f64;
    let bound = 0.01 * (9.81f64 * 0.40).sqrt();
    eprintln!(
        "fast mode, still water at 3 s: fastest {:.4} m/s, mean {:.4} m/s, bound {:.4} m/s",
        fastest, mean, bound
    );
    assert!(fastest < bound, "fastest fluid particle {} m/s", fastest);
    // The water kept its level: the highest fluid particle within a
    // spacing of where the top row started.
    let top = |r: &[Vec<f64>]| fluid.iter().map(|&i| r[i][1]).fold(f64::MIN, f64::max);
    let (t0, t1) = (top(&start), top(&end));
    assert!(
        abs_diff_eq!(t1, t0, epsilon = 0.02),
        "top fluid particle from z = {} to {}",
        t0,
        t1
    );
    common::cleanup(&d);
}
