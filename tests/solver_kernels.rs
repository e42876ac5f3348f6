//! The Gaussian (1) and quadratic (2) kernels, which no golden demonstration
//! case selects, on small cases of our own (`golden/<name>/`):
//!
//! - `gauss_pc_dbc`: 1263 particles, Gaussian kernel, predictor-corrector,
//!   Shepard filter every 10 steps, artificial viscosity (alpha 0.1),
//!   dynamic boundaries corrected every 15 steps, single precision; 25 steps,
//!   a frame after each.
//! - `quadratic_pc_dbc`: 523 particles, quadratic kernel, predictor-corrector,
//!   MLS filter every 10 steps, laminar viscosity, dynamic boundaries with
//!   hydrostatic boundary pressure, simple cubic lattice, double precision;
//!   25 steps, a frame after each.
//! - `wedge_trapezoid_dbc` (gen-matrix's case): Gaussian kernel with a sliding
//!   wedge, a trapezoid obstacle and a floating block on dynamic boundaries;
//!   its own horizon (0.02 s, 1 frame).
//! - `morris_gauss_dbc`: `gauss_pc_dbc` with the Morris equation of state
//!   (3). The original's getdata sets the sound speed cs0 only for the Tait
//!   equation, so with Morris cs0 stays 0: every pressure and sound speed is
//!   0, the time step falls back to the force limit (0.0103 s) and the run
//!   ends after one step. We reproduce that, frame and logs alike.
//!
//! Each case runs as a user runs it (our generator on case.txt, then the
//! solver) in a fresh folder; the generator's files must equal `expected/`
//! and every solver output (frames, EPART, DT, ENERGY, RESTART,
//! Floating_Bodies.RESTART, MovingBodyHistory.out, sph.out, screen output;
//! CPU times masked) must equal `expected_run/`. Those recordings are this
//! port's outputs, recorded after they were found byte-identical to what the
//! original SPHysics 2D v2.2.000 (gfortran 12.2 -O3, unchanged source) wrote
//! for the same case files (see golden/README.md). Needs nothing outside the
//! repository.
//!
//! Plus a unit test of the kernels' normalisation, through the solver's own
//! kernel constants (set by getdata from a generated case).

mod common;

use std::path::Path;

use sphysics::solver::kernels::{Cubic, Gaussian, Kernel, Quadratic, Wendland5};
use sphysics::solver::Sph;

/// (case, kernel it selects, frames it writes).
const RECORDED: [(&str, i32, usize); 4] = [
    ("gauss_pc_dbc", 1, 25),
    ("quadratic_pc_dbc", 2, 25),
    ("wedge_trapezoid_dbc", 1, 1),
    ("morris_gauss_dbc", 1, 1),
];

/// The first value of a generated INDAT, i_kernel.
fn indat_kernel(d: &Path) -> i32 {
    let t = std::fs::read_to_string(d.join("INDAT")).unwrap();
    t.split_whitespace().next().unwrap().parse().unwrap()
}

fn check_recorded(name: &str, kernel: i32, frames: usize) {
    let case = common::own_golden_dir().join(name);
    let case_txt = std::fs::read(case.join("case.txt")).unwrap();
    let d = common::generate(&case, &case_txt, &format!("kernels-{}", name));
    assert_eq!(indat_kernel(&d), kernel, "{}: kernel", name);
    common::assert_same_dirs(
        &case.join("expected"),
        &d,
        &Default::default(),
        &format!("{} generator", name),
    );
    common::run_solver(&d);
    common::assert_recorded_run(&case, &d, frames, &format!("{} solver", name));
    common::cleanup(&d);
}

#[test]
fn gauss_pc_dbc_matches_recorded_run() {
    let (n, k, f) = RECORDED[0];
    check_recorded(n, k, f);
}

#[test]
fn quadratic_pc_dbc_matches_recorded_run() {
    let (n, k, f) = RECORDED[1];
    check_recorded(n, k, f);
}

#[test]
fn wedge_trapezoid_dbc_matches_recorded_run() {
    let (n, k, f) = RECORDED[2];
    check_recorded(n, k, f);
}

/// The kernel constants the solver computes for `kernel`: getdata run on a
/// case folder generated from gauss_pc_dbc with only the kernel changed
/// (dx = dz = 0.02, h = 0.92 sqrt(dx^2 + dz^2)).
fn solver_for_kernel(kernel: i32) -> (Sph<f32>, std::path::PathBuf) {
    let case = common::own_golden_dir().join("gauss_pc_dbc");
    let txt = std::fs::read(case.join("case.txt")).unwrap();
    let txt = common::set_case_value(&txt, "smoothing kernel:", &kernel.to_string());
    let d = common::generate(&case, &txt, &format!("kernel{}", kernel));
    let mut s: Sph<f32> = Sph::new(&d, Box::new(std::io::sink()));
    s.io.open_sph().unwrap();
    s.getdata().unwrap();
    assert_eq!(s.c.phys.i_kernel, kernel);
    (s, d)
}

/// Over a square lattice of spacing `dx` around a particle at a lattice
/// site, within the solver's interaction radius (r^2 < 4 h^2): the sum of
/// W times the particle area dx^2 (the SPH estimate of the integral of W,
/// 1 for a normalised kernel), and the sum of x dW/dx dx^2 over the
/// neighbours (the estimate of the integral of x dW/dx, -1 for a
/// normalised kernel vanishing at the cut-off).
fn lattice_sums<K: Kernel>(s: &Sph<f32>, dx: f32) -> (f64, f64) {
    let c = &s.c;
    let n = (2.0 * c.kern.h / dx).ceil() as i32 + 1;
    let (mut w_sum, mut g_sum) = (0f64, 0f64);
    for i in -n..=n {
        for j in -n..=n {
            let (drx, drz) = (i as f32 * dx, j as f32 * dx);
            let rr2 = drx * drx + drz * drz;
            if rr2 >= c.kern.fourh2 {
                continue;
            }
            let (w, frx, _frz) = K::kernel::<f32>(c, drx, drz, rr2);
            w_sum += w as f64;
            // At r = 0 the gradient is 0/0 in the kernel routines; the pair
            // loops never ask for it.
            if rr2 > 0.0 {
                g_sum += drx as f64 * frx as f64;
            }
        }
    }
    let area = (dx as f64) * (dx as f64);
    (w_sum * area, g_sum * area)
}

/// The normalisation of the four kernels. The Gaussian is cut at 2h like
/// the others, so it holds 1 - e^-4 of its mass there, and its x dW/dx
/// integral over the disc is -(1 - e^-4) plus the boundary term
/// pi (2h)^2 W(2h) = 4 e^-4.
///
/// Tolerances: on a fine lattice (dx = h/10) the sums are quadratures of
/// the integrals and must be within 0.5 % of them (measured: at most
/// 2.0e-3, the Gaussian's gradient sum, whose cut-off jump makes the
/// quadrature first order; the others 3e-4 or better). At the spacing the
/// cases use (h = 0.92 sqrt(2) dx, h/dx = 1.30) the SPH sums are only
/// estimates; they must be within 6 % (measured: sum W dA Gaussian +0.3 %,
/// quadratic +5.0 %, cubic spline -0.004 %, Wendland +1.0 %; sum x dW/dx dA
/// -1.0 %, -2.0 %, -1.1 %, +2.6 %). The quadratic kernel's W has a corner
/// at r = 0 (W ~ 1 - q), so its self term weighs more on a coarse lattice.
#[test]
fn kernels_are_normalised() {
    let e4 = (-4.0f64).exp();
    let cases: [(i32, &str, f64, f64); 4] = [
        (1, "Gaussian", 1.0 - e4, -1.0 + 5.0 * e4),
        (2, "quadratic", 1.0, -1.0),
        (3, "cubic spline", 1.0, -1.0),
        (5, "Wendland quintic", 1.0, -1.0),
    ];
    let mut failures = Vec::new();
    for (kernel, name, w_want, g_want) in cases {
        let (s, d) = solver_for_kernel(kernel);
        let h = s.c.kern.h;
        for (ratio, tol) in [(10.0f32, 0.005f64), (h / 0.02, 0.06)] {
            let dx = h / ratio;
            let (w, g) = match kernel {
                1 => lattice_sums::<Gaussian>(&s, dx),
                2 => lattice_sums::<Quadratic>(&s, dx),
                3 => lattice_sums::<Cubic>(&s, dx),
                _ => lattice_sums::<Wendland5>(&s, dx),
            };
            let (ew, eg) = ((w - w_want) / w_want, (g - g_want) / g_want.abs());
            eprintln!(
                "{:17} h/dx = {:5.2}: sum W dA = {:.6} (want {:.6}, rel {:+.2e}), \
                 sum x dW/dx dA = {:.6} (want {:.6}, rel {:+.2e})",
                name, ratio, w, w_want, ew, g, g_want, eg
            );
            if ew.abs() > tol || eg.abs() > tol {
                failures.push(format!(
                    "{} at h/dx = {}: W {} (want {}), x dW/dx {} (want {}), tolerance {}",
                    name, ratio, w, w_want, g, g_want, tol
                ));
            }
        }
        common::cleanup(&d);
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn morris_gauss_dbc_matches_recorded_run() {
    let (n, k, f) = RECORDED[3];
    check_recorded(n, k, f);
}
