//! The options the original fixed at link time (the routine files that
//! SPHYSICS.mak names), chosen here once at start-up from INDAT's option
//! numbers and the moving-object files, with the same mapping the generator
//! uses when it writes SPHYSICS.mak.

use crate::error::{Error, Result};

/// Smoothing kernel (`kernel_*_2D.f`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum KernelKind {
    Gaussian,
    Quadratic,
    Cubic,
    Wendland5,
}

/// Time stepping (`step_*_2D.f`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum TimeStepping {
    PredictorCorrector,
    Verlet,
    Symplectic,
    Beeman,
}

/// Boundary condition and the pair routines (`self_BC_*`, `celij_BC_*`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum Boundary {
    /// Repulsive-force walls (iBC = 1).
    Monaghan,
    /// Dynamic boundary particles (iBC = 2).
    Dalrymple,
}

/// Density filter (`densityFilter_*_2D.f`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum DensityFilter {
    None,
    Shepard,
    Mls,
}

/// Viscosity (`viscosity_*_2D.f`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum ViscosityKind {
    Artificial,
    Laminar,
    LaminarSps,
}

/// Equation of state (`EoS_*_2D.f`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum EquationOfState {
    Tait,
    IdealGas,
    Morris,
}

/// Kernel correction (`kernel_correction_*_2D.f`, `ac_*_2D.f`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum KernelCorrection {
    None,
    Kc,
    Kgc,
}

/// Approximate Riemann solver.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum Riemann {
    None,
    Conservative,
    NonConservative,
}

/// Choices the original made only by editing its makefile, given on the
/// sphysics2d command line.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Switches {
    /// Link the angular-momentum-correction forms of monaghanBC
    /// (monaghanBC_AngMomCorrection_2D, monaghanBC_FloatingBodies_
    /// AngMomCorrection_2D) instead of the ones the generator names.
    pub monaghan_ang_mom: bool,
    /// Worker threads for the pair sweeps (0: all cores; 1: the serial
    /// path). The output bytes do not depend on it.
    pub threads: usize,
    /// Fast mode (`--fast`, see [`crate::solver::fast`]): the same physics,
    /// the pair sweeps arranged for speed; the output bytes still do not
    /// depend on the thread count.
    pub fast: bool,
    /// The faithful mode even where the folder's NUMERICS asks for fast
    /// mode (`--faithful`, see [`crate::solver::numerics`]).
    pub faithful: bool,
    /// Resume an interrupted run from its exact checkpoint (`--resume`, see
    /// [`crate::solver::checkpoint`]) instead of starting from INDAT.
    pub resume: bool,
    /// Stop after this many steps even before tmax (the cross-check
    /// harness's trial run, which finds the times of the first steps; see
    /// [`crate::xcheck`]). None: run to tmax, as the original does.
    pub stop_after: Option<i32>,
}

/// The routine selection for a run.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub struct Options {
    pub kernel: KernelKind,
    pub stepping: TimeStepping,
    pub bc: Boundary,
    /// `*_FloatingBodies_*` pair/BC routines (floating bodies present).
    pub floating_bodies: bool,
    pub filter: DensityFilter,
    pub viscosity: ViscosityKind,
    pub eos: EquationOfState,
    pub correction: KernelCorrection,
    pub riemann: Riemann,
    /// The `*_Conservative_*` family (ac, poute, gradients, steps...),
    /// chosen by the generator when the Riemann solver is the conservative one.
    pub conservative: bool,
    /// The angular-momentum-correction forms of monaghanBC (never chosen
    /// by the original's generator; `--monaghan-ang-mom-correction`).
    pub monaghan_ang_mom: bool,
}

fn bad(what: &str, v: i32, valid: &str) -> Error {
    Error::file(
        "INDAT",
        format!(
            "{} = {} is not an option SPHYSICS_2D implements (valid: {})",
            what, v, valid
        ),
    )
}

impl Options {
    /// The selection SPHYSICS.mak would make for these option numbers.
    /// Numbers the makefile has no routine for are errors (the original
    /// would not link).
    pub fn select(
        i_kernel: i32,
        i_algorithm: i32,
        iBC: i32,
        iopt_FloatingBodies: i32,
        i_densityFilter: i32,
        i_viscos: i32,
        i_EoS: i32,
        i_kernelcorrection: i32,
        iRiemannSolver: i32,
    ) -> Result<Options> {
        let kernel = kernel_of(i_kernel)?;
        let riemann = riemann_of(iRiemannSolver)?;
        let conservative = riemann == Riemann::Conservative;
        let stepping = match i_algorithm {
            1 => TimeStepping::PredictorCorrector,
            2 => TimeStepping::Verlet,
            3 => TimeStepping::Symplectic,
            _ => TimeStepping::Beeman,
        };
        let bc = boundary_of(iBC)?;
        let filter = match i_densityFilter {
            1 => DensityFilter::Shepard,
            2 => DensityFilter::Mls,
            _ => DensityFilter::None,
        };
        let viscosity = match i_viscos {
            1 => ViscosityKind::Artificial,
            2 => ViscosityKind::Laminar,
            _ => ViscosityKind::LaminarSps,
        };
        if conservative {
            conservative_fits(stepping, bc, viscosity, [i_algorithm, iBC, i_viscos])?;
        }
        let eos = match i_EoS {
            1 => EquationOfState::Tait,
            2 => EquationOfState::IdealGas,
            3 => EquationOfState::Morris,
            v => return Err(bad("i_EoS", v, "1 Tait, 2 ideal gas, 3 Morris")),
        };
        let correction = match i_kernelcorrection {
            0 => KernelCorrection::None,
            1 => KernelCorrection::Kc,
            2 => KernelCorrection::Kgc,
            v => return Err(bad("i_kernelcorrection", v, "0 none, 1 KC, 2 KGC")),
        };
        Ok(Options {
            kernel,
            stepping,
            bc,
            floating_bodies: iopt_FloatingBodies == 1,
            filter,
            viscosity,
            eos,
            correction,
            riemann,
            conservative,
            monaghan_ang_mom: false,
        })
    }
}

/// The kernel an `i_kernel` names.
fn kernel_of(i_kernel: i32) -> Result<KernelKind> {
    Ok(match i_kernel {
        1 => KernelKind::Gaussian,
        2 => KernelKind::Quadratic,
        3 => KernelKind::Cubic,
        5 => KernelKind::Wendland5,
        v => {
            return Err(bad(
                "i_kernel",
                v,
                "1 Gaussian, 2 quadratic, 3 cubic, 5 Wendland",
            ))
        }
    })
}

/// The Riemann solver an `iRiemannSolver` names.
fn riemann_of(iRiemannSolver: i32) -> Result<Riemann> {
    Ok(match iRiemannSolver {
        v if v < 1 => Riemann::None,
        1 => Riemann::Conservative,
        2 => Riemann::NonConservative,
        v => {
            return Err(bad(
                "iRiemannSolver",
                v,
                "0 none, 1 conservative, 2 non-conservative",
            ))
        }
    })
}

/// The walls an `iBC` names.
fn boundary_of(iBC: i32) -> Result<Boundary> {
    Ok(match iBC {
        1 => Boundary::Monaghan,
        2 => Boundary::Dalrymple,
        v => {
            return Err(bad(
                "iBC",
                v,
                "1 (repulsive-force walls) or 2 (dynamic boundary particles)",
            ))
        }
    })
}

/// The conservative Riemann solver's routines link only with
/// predictor-corrector or symplectic stepping, repulsive-force walls and
/// no SPS viscosity; `given` is (i_algorithm, iBC, i_viscos) as read.
fn conservative_fits(
    stepping: TimeStepping,
    bc: Boundary,
    viscosity: ViscosityKind,
    given: [i32; 3],
) -> Result<()> {
    let [i_algorithm, iBC, i_viscos] = given;
    if matches!(stepping, TimeStepping::Verlet | TimeStepping::Beeman) {
        return Err(bad(
            "i_algorithm",
            i_algorithm,
            "1 predictor-corrector or 3 symplectic with the conservative Riemann solver",
        ));
    }
    // The generator links the conservative routines with the dynamic
    // boundary's pair routines here, whose gradient call does not match
    // the conservative gradient routine's arguments: the original run is
    // undefined, so there is nothing to reproduce.
    if bc == Boundary::Dalrymple {
        return Err(bad(
            "iBC",
            iBC,
            "1 (repulsive-force walls) with the conservative Riemann solver \
             (iRiemannSolver = 1)",
        ));
    }
    if viscosity == ViscosityKind::LaminarSps {
        return Err(bad(
            "i_viscos",
            i_viscos,
            "1 or 2 with the conservative Riemann solver",
        ));
    }
    Ok(())
}
