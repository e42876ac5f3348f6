//! The pair routines of the dynamic boundary with floating bodies:
//! self_BC_Dalrymple_FloatingBodies_2D, celij_BC_Dalrymple_FloatingBodies_2D.
//! They add boundary-boundary pairs (kind 1 with kind 1) and apply the
//! pressure force only to fluid particles and (mass-weighted) to floating
//! bodies.
#![allow(non_snake_case)]

use super::dalrymple::{celij_loop, self_loop};
use super::Ibox;
use crate::solver::calc_viscosity::Viscosity;
use crate::solver::common::Common;
use crate::solver::kernels::Kernel;
use crate::solver::real::Real;

/// Port of self_BC_Dalrymple_FloatingBodies_2D.
#[inline(always)]
pub fn self_BC_Dalrymple_FloatingBodies<X: Real, K: Kernel, V: Viscosity>(
    c: &mut Common<X>,
    ibox: &Ibox,
    j1: i32,
    kind_p1: i32,
    ini_kind_p2: i32,
) {
    let kind_p2_start = if kind_p1 == 1 { 1 } else { ini_kind_p2 };
    self_loop::<X, K, V, true>(c, ibox, j1, kind_p1, kind_p2_start);
}

/// Port of celij_BC_Dalrymple_FloatingBodies_2D.
#[inline(always)]
pub fn celij_BC_Dalrymple_FloatingBodies<X: Real, K: Kernel, V: Viscosity>(
    c: &mut Common<X>,
    ibox: &Ibox,
    j1: i32,
    j2: i32,
    kind_p1: i32,
    ini_kind_p2: i32,
    lx2: i32,
) {
    let kind_p2_start = if kind_p1 == 1 { 1 } else { ini_kind_p2 };
    celij_loop::<X, K, V, true>(c, ibox, j1, j2, kind_p1, kind_p2_start, lx2);
}
