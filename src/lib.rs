//! sphysics-rs: a faithful Rust port of SPHysics 2D v2.2.000.
//!
//! * [`gen`] ports the generator SPHYSICSgen_2D (`sphysicsgen2d`);
//! * [`fortran`] reproduces the gfortran I/O and arithmetic semantics both
//!   programs depend on, bit for bit;
//! * [`solver`] ports the solver SPHYSICS_2D (`sphysics2d`);
//! * [`diff`] compares two run folders (`sphysics-diff`);
//! * [`flume`] describes and builds the AAU wave flume (`sphysics flume`).
//! * [`waves`] designs paddle series and separates incident and reflected
//!   waves; [`probes`] samples wave gauges and pressure transducers in a
//!   solver run.

pub mod diff;
pub mod error;
pub mod flume;
pub mod fortran;
pub mod gen;
pub mod inputs;
pub mod memory;
pub mod probes;
pub mod signals;
pub mod solver;
pub mod waves;
pub mod xcheck;

pub use error::{Error, Result};
