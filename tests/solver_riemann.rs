//! The Riemann-solver option combinations that no golden demonstration case
//! selects (case6 and case7 cover only the conservative solver with the
//! symplectic step), on small cases of our own (`golden/<name>/`), each about
//! 23 steps with a frame after every step:
//!
//! | case | iRiemannSolver, iTVD (beta) | stepping | viscosity | kernel | other | precision |
//! |---|---|---|---|---|---|---|
//! | `riemann_nc_symplectic_tvd` | 2, 1 (1.3) | symplectic | laminar | cubic | walls, inner wall, hollow obstacle | double |
//! | `riemann_nc_pc_sps_floating` | 2, 0 | predictor-corrector | laminar + SPS | Wendland | two floating bodies | single |
//! | `riemann_nc_verlet_kc` | 2, 1 (1.5) | Verlet, Euler every 10 | laminar | quadratic | kernel correction, beach, gate, solitary wave, vorticity | double |
//! | `riemann_nc_periodic_dbc` | 2, 1 (1.2) | predictor-corrector | laminar + SPS | cubic | dynamic boundaries, periodic in x, drop on a block | single |
//! | `riemann_vila_pc_gauss` | 1, 0 | predictor-corrector | laminar | Gaussian | walls, inner wall, hollow obstacle | single |
//! | `riemann_vila_pc_tvd_floating` | 1, 1 (1.4) | predictor-corrector | laminar | Wendland | two floating bodies | double |
//! | `riemann_vila_pc_kc` | 1, 1 (1.3) | predictor-corrector | laminar | cubic | kernel correction | double |
//! | `riemann_vila_symplectic_kgc` | 1, 0 | symplectic, fixed dt | laminar | quadratic | kernel gradient correction | single |
//!
//! Walls are repulsive-force walls (iBC 1) except in the periodic case; the
//! original links the conservative solver with dynamic boundaries in a way
//! whose run is undefined, and this port refuses that combination.
//!
//! Each case runs as a user runs it (our generator on case.txt, then the
//! solver) in a fresh folder; the generator's files must equal `expected/`
//! and every solver output must equal `expected_run/` (CPU times masked).
//! Those recordings are this port's outputs, recorded after every file was
//! found byte-identical to what the original SPHysics 2D v2.2.000 (gfortran
//! 12.2 -O3, unchanged source) wrote for the same case file (see
//! golden/README.md). The options each case claims are checked in the
//! generated INDAT, so an edit of a case file cannot silently drop the
//! combination it is there for. Needs nothing outside the repository.
//!
//! Plus a physics check on the conservative runs: the fluid's total mass
//! (see [`check_mass`]).

#![allow(non_snake_case)]

mod common;

use std::path::Path;

/// What the total fluid mass of a case must do (see [`check_mass`]).
#[derive(Clone, Copy, PartialEq)]
enum Mass {
    /// Not checked: column 7 of a non-conservative run is the constant
    /// particle mass.
    NotChecked,
    /// Stays at its initial value within [`MASS_TOLERANCE`].
    Conserved,
    /// Moves by more than [`MASS_TOLERANCE`] (the control case).
    Drifts,
}

/// One recorded case and the option combination it is there to cover.
struct Case {
    name: &'static str,
    i_kernel: i32,
    i_algorithm: i32,
    i_viscos: i32,
    iBC: i32,
    i_kernelcorrection: i32,
    iRiemannSolver: i32,
    iTVD: i32,
    ivar_dt: i32,
    /// iopt_FloatingBodies, the first value of Floating_Bodies.txt.
    floating: i32,
    /// kind_XZ of the PRECISION record: 4 single, 8 double.
    kind_xz: i32,
    frames: usize,
    mass: Mass,
}

const CASES: [Case; 8] = [
    Case {
        name: "riemann_nc_symplectic_tvd",
        i_kernel: 3,
        i_algorithm: 3,
        i_viscos: 2,
        iBC: 1,
        i_kernelcorrection: 0,
        iRiemannSolver: 2,
        iTVD: 1,
        ivar_dt: 1,
        floating: 0,
        kind_xz: 8,
        frames: 24,
        mass: Mass::NotChecked,
    },
    Case {
        name: "riemann_nc_pc_sps_floating",
        i_kernel: 5,
        i_algorithm: 1,
        i_viscos: 3,
        iBC: 1,
        i_kernelcorrection: 0,
        iRiemannSolver: 2,
        iTVD: 0,
        ivar_dt: 1,
        floating: 1,
        kind_xz: 4,
        frames: 23,
        mass: Mass::NotChecked,
    },
    Case {
        name: "riemann_nc_verlet_kc",
        i_kernel: 2,
        i_algorithm: 2,
        i_viscos: 2,
        iBC: 1,
        i_kernelcorrection: 1,
        iRiemannSolver: 2,
        iTVD: 1,
        ivar_dt: 1,
        floating: 0,
        kind_xz: 8,
        frames: 23,
        mass: Mass::NotChecked,
    },
    Case {
        name: "riemann_nc_periodic_dbc",
        i_kernel: 3,
        i_algorithm: 1,
        i_viscos: 3,
        iBC: 2,
        i_kernelcorrection: 0,
        iRiemannSolver: 2,
        iTVD: 1,
        ivar_dt: 1,
        floating: 0,
        kind_xz: 4,
        frames: 23,
        mass: Mass::NotChecked,
    },
    Case {
        name: "riemann_vila_pc_gauss",
        i_kernel: 1,
        i_algorithm: 1,
        i_viscos: 2,
        iBC: 1,
        i_kernelcorrection: 0,
        iRiemannSolver: 1,
        iTVD: 0,
        ivar_dt: 1,
        floating: 0,
        kind_xz: 4,
        frames: 24,
        mass: Mass::Conserved,
    },
    Case {
        name: "riemann_vila_pc_tvd_floating",
        i_kernel: 5,
        i_algorithm: 1,
        i_viscos: 2,
        iBC: 1,
        i_kernelcorrection: 0,
        iRiemannSolver: 1,
        iTVD: 1,
        ivar_dt: 1,
        floating: 1,
        kind_xz: 8,
        frames: 23,
        mass: Mass::Conserved,
    },
    Case {
        name: "riemann_vila_pc_kc",
        i_kernel: 3,
        i_algorithm: 1,
        i_viscos: 2,
        iBC: 1,
        i_kernelcorrection: 1,
        iRiemannSolver: 1,
        iTVD: 1,
        ivar_dt: 1,
        floating: 0,
        kind_xz: 8,
        frames: 24,
        mass: Mass::Conserved,
    },
    Case {
        name: "riemann_vila_symplectic_kgc",
        i_kernel: 2,
        i_algorithm: 3,
        i_viscos: 2,
        iBC: 1,
        i_kernelcorrection: 2,
        iRiemannSolver: 1,
        iTVD: 0,
        ivar_dt: 0,
        floating: 0,
        kind_xz: 4,
        frames: 23,
        mass: Mass::Drifts,
    },
];

/// The whitespace-separated values of a file of the run folder.
fn values(d: &Path, name: &str) -> Vec<String> {
    std::fs::read_to_string(d.join(name))
        .unwrap_or_else(|e| panic!("{}: {}", d.join(name).display(), e))
        .split_whitespace()
        .map(str::to_string)
        .collect()
}

fn int_at(v: &[String], k: usize, what: &str) -> i32 {
    v[k].parse()
        .unwrap_or_else(|e| panic!("{}: {:?}: {}", what, v[k], e))
}

/// The generated case carries the combination `c` claims: INDAT values
/// (one per line, in the generator's order; 0-based positions here), the
/// floating-body switch and the position precision.
fn check_options(c: &Case, d: &Path) {
    let indat = values(d, "INDAT");
    let want = [
        (0, "i_kernel", c.i_kernel),
        (1, "i_algorithm", c.i_algorithm),
        (3, "i_viscos", c.i_viscos),
        (4, "iBC", c.iBC),
        (28, "ivar_dt", c.ivar_dt),
        (39, "i_kernelcorrection", c.i_kernelcorrection),
        (40, "iRiemannSolver", c.iRiemannSolver),
        (41, "iTVD", c.iTVD),
    ];
    for (k, what, v) in want {
        assert_eq!(int_at(&indat, k, what), v, "{}: INDAT {}", c.name, what);
    }
    // The generator switches a requested density filter off again when a
    // Riemann solver is chosen.
    assert_eq!(
        int_at(&indat, 2, "i_densityFilter"),
        0,
        "{}: filter",
        c.name
    );
    let fb = values(d, "Floating_Bodies.txt");
    assert_eq!(
        int_at(&fb, 0, "iopt_FloatingBodies"),
        c.floating,
        "{}",
        c.name
    );
    let prec = values(d, "PRECISION");
    assert_eq!(int_at(&prec, 0, "kind_XZ"), c.kind_xz, "{}", c.name);
}

/// Relative tolerance on the fluid's total mass in a conservative run.
///
/// Why the sum should not move at all in exact arithmetic: in the
/// conservative formulation column 7 of a frame is Volrho, the particle's
/// mass. Only fluid-fluid pairs change it, by the flux
/// `rho_a (u* - u_0) . grad W` times the two particles' volumes, added to
/// one particle and subtracted from the other; the repulsive-force wall
/// pairs (and the floating bodies' particles, which are wall particles)
/// leave ar alone; and the predictor-corrector update
/// (`Volrho = 2 (Volrhoo + dt/2 ar) - Volrhoo`) is linear in ar. So the
/// fluxes cancel in the sum, provided both particles see the same gradient,
/// which holds without correction and with the kernel correction (KC, whose
/// pair gradient is the plain one) but not with the kernel gradient
/// correction (KGC corrects it with each particle's own matrix).
///
/// What is left is rounding: Volrho is single precision in both precision
/// builds (the kind applies to positions), so each update rounds by up to
/// half an ulp, 2^-24 relative (about 6e-8), in either direction; the
/// frames print eight digits (relative 5e-9 at these masses). Over about 24
/// steps the sum moved by at most 2.6e-8 relative in the recorded cases
/// (riemann_vila_pc_gauss 2.6e-8, riemann_vila_pc_tvd_floating 1.9e-8,
/// riemann_vila_pc_kc 1.4e-8). 1e-6 leaves a margin of about 40 over that,
/// and stays well below what one flux that failed to cancel would give: the
/// mass the particles exchange, the sum of |Volrho - Volrho_0| over the
/// fluid at the end, is 5e-5 to 2e-4 of the total. The KGC control case
/// (riemann_vila_symplectic_kgc) moves by 1.3e-5, and must exceed the
/// tolerance; the same case without KGC moves by 2.4e-8 (so the
/// symplectic update, not linear in ar, is not what moves it).
const MASS_TOLERANCE: f64 = 1e-6;

/// The sum of column 7 over the fluid particles (rows nb+1..np) of a frame.
fn fluid_mass(p: &Path, np: usize, nb: usize) -> f64 {
    let text = std::fs::read_to_string(p).unwrap_or_else(|e| panic!("{}: {}", p.display(), e));
    let rows: Vec<&str> = text.lines().filter(|l| !l.trim().is_empty()).collect();
    assert_eq!(rows.len(), np, "{}: rows", p.display());
    rows[nb..np]
        .iter()
        .map(|l| {
            let f = l.split_whitespace().nth(6).unwrap();
            f.parse::<f64>()
                .unwrap_or_else(|e| panic!("{}: {:?}: {}", p.display(), f, e))
        })
        .sum()
}

/// The largest relative change of the fluid's total mass in any frame
/// (PART_nnnn, EPART) from its initial value (IPART) in run folder `d`.
fn mass_drift(d: &Path) -> f64 {
    let indat = values(d, "INDAT");
    let np = int_at(&indat, 25, "np") as usize;
    let nb = int_at(&indat, 26, "nb") as usize;
    let m0 = fluid_mass(&d.join("IPART"), np, nb);
    let mut files: Vec<String> = common::frames_in(d);
    files.push("EPART".to_string());
    files
        .iter()
        .map(|f| ((fluid_mass(&d.join(f), np, nb) - m0) / m0).abs())
        .fold(0.0, f64::max)
}

/// The mass check of `c` on its fresh run in `d` (see [`MASS_TOLERANCE`]).
fn check_mass(c: &Case, d: &Path) {
    if c.mass == Mass::NotChecked {
        return;
    }
    let drift = mass_drift(d);
    eprintln!(
        "{}: largest relative change of the fluid mass {:.3e}",
        c.name, drift
    );
    match c.mass {
        Mass::Conserved => assert!(
            drift <= MASS_TOLERANCE,
            "{}: fluid mass moved by {:e} relative (tolerance {:e})",
            c.name,
            drift,
            MASS_TOLERANCE
        ),
        _ => assert!(
            drift > MASS_TOLERANCE,
            "{}: the KGC control case's mass moved only by {:e}; the check \
             would not see a flux that fails to cancel",
            c.name,
            drift
        ),
    }
}

fn check_recorded(c: &Case) {
    let case = common::own_golden_dir().join(c.name);
    let case_txt = std::fs::read(case.join("case.txt")).unwrap();
    let d = common::generate(&case, &case_txt, &format!("riemann-{}", c.name));
    check_options(c, &d);
    common::assert_same_dirs(
        &case.join("expected"),
        &d,
        &Default::default(),
        &format!("{} generator", c.name),
    );
    common::run_solver(&d);
    common::assert_recorded_run(&case, &d, c.frames, &format!("{} solver", c.name));
    check_mass(c, &d);
    common::cleanup(&d);
}

#[test]
fn nc_symplectic_tvd_matches_recorded_run() {
    check_recorded(&CASES[0]);
}

#[test]
fn nc_pc_sps_floating_matches_recorded_run() {
    check_recorded(&CASES[1]);
}

#[test]
fn nc_verlet_kc_matches_recorded_run() {
    check_recorded(&CASES[2]);
}

#[test]
fn nc_periodic_dbc_matches_recorded_run() {
    check_recorded(&CASES[3]);
}

#[test]
fn vila_pc_gauss_matches_recorded_run_and_keeps_its_mass() {
    check_recorded(&CASES[4]);
}

#[test]
fn vila_pc_tvd_floating_matches_recorded_run_and_keeps_its_mass() {
    check_recorded(&CASES[5]);
}

#[test]
fn vila_pc_kc_matches_recorded_run_and_keeps_its_mass() {
    check_recorded(&CASES[6]);
}

#[test]
fn vila_symplectic_kgc_matches_recorded_run() {
    check_recorded(&CASES[7]);
}

/// Every case folder named riemann_* is in [`CASES`], so a recorded case
/// cannot sit untested.
#[test]
fn every_riemann_case_is_listed() {
    let mut names: Vec<String> = std::fs::read_dir(common::own_golden_dir())
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n.starts_with("riemann_"))
        .collect();
    names.sort();
    let mut listed: Vec<String> = CASES.iter().map(|c| c.name.to_string()).collect();
    listed.sort();
    assert_eq!(names, listed);
}
