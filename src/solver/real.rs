//! The position type of the solver: REAL(kind_XZ), binary32 or binary64 as
//! the case's PRECISION file says. Positions (xp, zp, xo, zo, drx, drz, the
//! floating-body centres and their offsets) are this type; everything else
//! is f32 by implicit typing.
//!
//! Mixed expressions follow Fortran's rules: an f32 operand meeting an X
//! operand is widened exactly (`X::w`), the operation is done in X, and an
//! assignment to a REAL(4) variable rounds (`.r4()`). With X = f32 every
//! widening and rounding is the identity, so one generic routine gives the
//! single-precision results bit for bit too.

use crate::fortran::edit;
use crate::fortran::listwrite::Item;
use std::fmt::Debug;
use std::ops::{Add, AddAssign, Div, Mul, Neg, Sub, SubAssign};
use std::str::FromStr;

/// REAL(kind_XZ).
pub trait Real:
    Copy
    + Default
    + bytemuck::Zeroable
    + PartialOrd
    + Debug
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
    + AddAssign
    + SubAssign
    + FromStr
    + Send
    + Sync
    + serde::Serialize
    + serde::de::DeserializeOwned
    + 'static
{
    /// The Fortran kind number (4 or 8).
    const KIND: i32;
    /// Widen a REAL(4) value exactly (a REAL(4) operand or literal in a
    /// mixed expression).
    fn w(x: f32) -> Self;
    /// Round to REAL(4) (assignment to a default REAL variable, `real(x)`).
    fn r4(self) -> f32;
    /// Assign a DOUBLE PRECISION value to a REAL(kind_XZ) variable.
    fn of_f64(x: f64) -> Self;
    /// `dble(x)`.
    fn dble(self) -> f64;
    /// `sqrt`.
    fn sqrt(self) -> Self;
    /// `abs`.
    fn abs(self) -> Self;
    /// The list-directed output item for this value.
    fn item(self) -> Item<'static>;
    /// `Ew.d` edit descriptor.
    fn e(self, w: usize, d: usize) -> String;
}

impl Real for f32 {
    const KIND: i32 = 4;
    #[inline(always)]
    fn w(x: f32) -> Self {
        x
    }
    #[inline(always)]
    fn r4(self) -> f32 {
        self
    }
    #[inline(always)]
    fn of_f64(x: f64) -> Self {
        x as f32
    }
    #[inline(always)]
    fn dble(self) -> f64 {
        self as f64
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        f32::sqrt(self)
    }
    #[inline(always)]
    fn abs(self) -> Self {
        f32::abs(self)
    }
    fn item(self) -> Item<'static> {
        Item::R4(self)
    }
    fn e(self, w: usize, d: usize) -> String {
        edit::e32(self, w, d)
    }
}

impl Real for f64 {
    const KIND: i32 = 8;
    #[inline(always)]
    fn w(x: f32) -> Self {
        x as f64
    }
    #[inline(always)]
    fn r4(self) -> f32 {
        self as f32
    }
    #[inline(always)]
    fn of_f64(x: f64) -> Self {
        x
    }
    #[inline(always)]
    fn dble(self) -> f64 {
        self
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        f64::sqrt(self)
    }
    #[inline(always)]
    fn abs(self) -> Self {
        f64::abs(self)
    }
    fn item(self) -> Item<'static> {
        Item::R8(self)
    }
    fn e(self, w: usize, d: usize) -> String {
        edit::e64(self, w, d)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mixed_rules() {
        // `r = x4*x4 + x8`: the f32 product rounds first, then widens.
        let x4 = 0.1f32;
        let x8 = 0.3f64;
        let r = (f64::w(x4 * x4) + x8).r4();
        assert_eq!(r, ((x4 * x4) as f64 + x8) as f32);
        assert_eq!(f32::w(x4), x4);
        assert_eq!(<f32 as Real>::of_f64(0.1), 0.1f32);
    }
}
