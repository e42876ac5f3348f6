//! Parameters of the generator (the PARAMETER statements of `common.gen2D`).
//!
//! The original stops at fixed array sizes (npar, nb_max, nct_max,
//! nplink_max); this port grows its arrays instead, so only the values that
//! change results are kept here.

pub use super::common::NUM_FB_MAX;

/// Largest number of trapezoid obstacles the original's tables hold.
pub const N_TRAPEZOID_MAX: usize = 2;
