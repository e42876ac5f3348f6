//! Fortran intrinsics and operators whose exact results matter:
//! `x**n` for a constant n (GCC's power tree, not Rust's `powi`), `x**i` for
//! a run-time integer (libgcc's square-and-multiply), `x**r` for a real r
//! (always `powf`/`pow`), `nint`, `int`, `min`, `max`, `sign`.

use std::hint::black_box;

/// GCC's `powi_table`: x^n = x^(n - T[n]) * x^T[n].
const POWI_TABLE: [u32; 32] = [
    0, 1, 1, 2, 2, 3, 3, 4, 4, 6, 5, 6, 6, 10, 7, 9, 8, 16, 9, 16, 10, 12, 11, 13, 12, 17, 13, 18,
    14, 24, 15, 26,
];

macro_rules! powc {
    ($name:ident, $t:ty) => {
        /// `x**n` for a compile-time constant integer n, as the optimised gfortran build
        /// expands it (a chain of multiplications chosen by GCC's power tree).
        ///
        /// The small exponents are spelled out (the same products, bit for
        /// bit, as the table's recursion) so that a call with a constant n
        /// compiles to its multiplications: the recursion is not inlined,
        /// and the pair routines raise to the 3rd power once per pair.
        #[inline(always)]
        pub fn $name(x: $t, n: i32) -> $t {
            match n {
                0 => return 1.0,
                1 => return x,
                2 => return x * x,
                // T[3] = 2: x^1 * x^2.
                3 => return x * (x * x),
                // T[4] = 2: x^2 * x^2.
                4 => return (x * x) * (x * x),
                _ => {}
            }
            fn rec(x: $t, n: u32) -> $t {
                if n == 0 {
                    return 1.0;
                }
                if n == 1 {
                    return x;
                }
                if (n as usize) < POWI_TABLE.len() {
                    let d = POWI_TABLE[n as usize];
                    rec(x, n - d) * rec(x, d)
                } else if n & 1 == 1 {
                    let d = n & 7;
                    rec(x, n - d) * rec(x, d)
                } else {
                    let h = rec(x, n >> 1);
                    h * h
                }
            }
            if n < 0 {
                1.0 / rec(x, n.unsigned_abs())
            } else {
                rec(x, n as u32)
            }
        }
    };
}
powc!(powc32, f32);
powc!(powc64, f64);

/// `x**i` for a run-time INTEGER i (libgcc `__powisf2`).
pub fn powi_rt32(x: f32, m: i32) -> f32 {
    let mut n = m.unsigned_abs();
    let mut y = if n % 2 == 1 { x } else { 1.0 };
    let mut x = x;
    loop {
        n >>= 1;
        if n == 0 {
            break;
        }
        x *= x;
        if n % 2 == 1 {
            y *= x;
        }
    }
    if m < 0 {
        1.0 / y
    } else {
        y
    }
}

/// `x**r` for a REAL(4) exponent: always `powf`, never `sqrt`.
pub fn powr32(x: f32, r: f32) -> f32 {
    black_box(x).powf(black_box(r))
}

/// `x**r` in REAL(8): always `pow`.
pub fn powr64(x: f64, r: f64) -> f64 {
    black_box(x).powf(black_box(r))
}

/// `nint(x)` of a REAL(4) value.
pub fn nint32(x: f32) -> i32 {
    nint64(x as f64)
}

/// `nint(x)` of a REAL(8) value: round half away from zero.
pub fn nint64(x: f64) -> i32 {
    if x.is_nan() || x.abs() >= 9.223_372_036_854_776e18 {
        0
    } else {
        (x.round() as i64) as i32
    }
}

/// `int(x)`: truncation; NaN and out-of-range give i32::MIN as on x86-64.
pub fn int32(x: f32) -> i32 {
    int64(x as f64)
}

/// `int(x)` of a REAL(8) value.
pub fn int64(x: f64) -> i32 {
    if x.is_nan() || x >= 2_147_483_648.0 || x <= -2_147_483_649.0 {
        i32::MIN
    } else {
        x as i32
    }
}

/// Fortran `min(a, b)` as gfortran compiles it.
#[inline(always)]
pub fn fmin<T: PartialOrd>(a: T, b: T) -> T {
    if a < b {
        a
    } else {
        b
    }
}

/// Fortran `max(a, b)` as gfortran compiles it.
#[inline(always)]
pub fn fmax<T: PartialOrd>(a: T, b: T) -> T {
    if a > b {
        a
    } else {
        b
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn power_tree_shapes() {
        let x = 1.1f32;
        assert_eq!(powc32(x, 3), x * (x * x));
        let x2 = x * x;
        assert_eq!(powc32(x, 7), (x * x2) * (x2 * x2));
        assert_eq!(powc32(x, 2), x * x);
        assert_eq!(nint32(2.5), 3);
        assert_eq!(nint32(-2.5), -3);
        assert_eq!(int32(f32::NAN), i32::MIN);
    }
}
