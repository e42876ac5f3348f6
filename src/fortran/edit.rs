//! Fortran edit descriptors as gfortran writes them: `Ew.d`, `ESw.d`, `Fw.d`,
//! `Iw`, `Iw.m`, and the record helper for `(7e16.8)`-style repeated formats.
//! All conversions are correctly rounded (ties to even), like gfortran's.

use super::listwrite::sci_digits;

fn fit(s: String, w: usize) -> String {
    if s.len() > w {
        "*".repeat(w)
    } else {
        format!("{:>w$}", s, w = w)
    }
}

fn exp_part(fe: i32, letter: char) -> String {
    let sign = if fe < 0 { '-' } else { '+' };
    let a = fe.unsigned_abs();
    if a <= 99 {
        format!("{}{}{:02}", letter, sign, a)
    } else {
        format!("{}{:03}", sign, a)
    }
}

fn e_common(
    neg: bool,
    special: Option<&str>,
    digits: Option<(String, i32)>,
    w: usize,
    d: usize,
) -> String {
    if let Some(s) = special {
        return fit(s.to_string(), w);
    }
    let sign = if neg { "-" } else { "" };
    let (digs, fe) = match digits {
        Some((digs, e10)) => (digs, e10 + 1),
        None => ("0".repeat(d), 0),
    };
    let tail = format!(".{}{}", digs, exp_part(fe, 'E'));
    let full = format!("{}0{}", sign, tail);
    if full.len() <= w {
        return format!("{:>w$}", full, w = w);
    }
    fit(format!("{}{}", sign, tail), w)
}

fn special32(x: f32) -> Option<&'static str> {
    if x.is_nan() {
        Some("NaN")
    } else if x.is_infinite() {
        Some(if x > 0.0 { "Infinity" } else { "-Infinity" })
    } else {
        None
    }
}

fn special64(x: f64) -> Option<&'static str> {
    special32(if x.is_nan() {
        f32::NAN
    } else if x.is_infinite() {
        x as f32
    } else {
        0.0
    })
}

/// `Ew.d` of a REAL(4) value.
pub fn e32(x: f32, w: usize, d: usize) -> String {
    let digits =
        (x != 0.0 && x.is_finite()).then(|| sci_digits(&format!("{:.*e}", d - 1, x.abs())));
    e_common(x.is_sign_negative(), special32(x), digits, w, d)
}

/// `Ew.d` of a REAL(8) value.
pub fn e64(x: f64, w: usize, d: usize) -> String {
    let digits =
        (x != 0.0 && x.is_finite()).then(|| sci_digits(&format!("{:.*e}", d - 1, x.abs())));
    e_common(x.is_sign_negative(), special64(x), digits, w, d)
}

fn es_common(
    neg: bool,
    special: Option<&str>,
    digits: Option<(String, i32)>,
    w: usize,
    d: usize,
) -> String {
    if let Some(s) = special {
        return fit(s.to_string(), w);
    }
    let sign = if neg { "-" } else { "" };
    let (digs, e10) = digits.unwrap_or_else(|| ("0".repeat(d + 1), 0));
    fit(
        format!(
            "{}{}.{}{}",
            sign,
            &digs[..1],
            &digs[1..],
            exp_part(e10, 'E')
        ),
        w,
    )
}

/// `ESw.d` of a REAL(4) value.
pub fn es32(x: f32, w: usize, d: usize) -> String {
    let digits = (x != 0.0 && x.is_finite()).then(|| sci_digits(&format!("{:.*e}", d, x.abs())));
    es_common(x.is_sign_negative(), special32(x), digits, w, d)
}

/// `ESw.d` of a REAL(8) value.
pub fn es64(x: f64, w: usize, d: usize) -> String {
    let digits = (x != 0.0 && x.is_finite()).then(|| sci_digits(&format!("{:.*e}", d, x.abs())));
    es_common(x.is_sign_negative(), special64(x), digits, w, d)
}

/// `Fw.d` of a REAL(8) value (REAL(4) values widen exactly, so use this for both).
pub fn f64_(x: f64, w: usize, d: usize) -> String {
    if let Some(s) = special64(x) {
        return fit(s.to_string(), w);
    }
    let s = format!("{:.*}", d, x);
    if s.len() > w {
        // drop the optional leading zero: "0.5" -> ".5", "-0.5" -> "-.5"
        if let Some(rest) = s.strip_prefix("0.") {
            return fit(format!(".{}", rest), w);
        }
        if let Some(rest) = s.strip_prefix("-0.") {
            return fit(format!("-.{}", rest), w);
        }
    }
    fit(s, w)
}

/// `Fw.d` of a REAL(4) value.
pub fn f32_(x: f32, w: usize, d: usize) -> String {
    f64_(x as f64, w, d)
}

/// `Iw` of an INTEGER.
pub fn i(v: i32, w: usize) -> String {
    fit(v.to_string(), w)
}

/// `Iw.m` of an INTEGER (at least m digits, zero-padded).
pub fn im(v: i32, w: usize, m: usize) -> String {
    let digits = format!("{:0m$}", v.unsigned_abs(), m = m);
    let s = if v < 0 {
        format!("-{}", digits)
    } else {
        digits
    };
    fit(s, w)
}

/// One `(7e16.8)` record of REAL(4) values (IPART, PART_nnnn, EPART).
pub fn e168_record32(vals: &[f32]) -> String {
    vals.iter().map(|v| e32(*v, 16, 8)).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn samples() {
        assert_eq!(e32(0.0, 16, 8), "  0.00000000E+00");
        assert_eq!(e32(-1.5, 16, 8), " -0.15000000E+01");
        assert_eq!(e64(1e-300, 16, 8), "  0.10000000-299");
        assert_eq!(es64(0.03, 13, 7), "3.0000000E-02");
        assert_eq!(im(7, 4, 4), "0007");
        assert_eq!(f32_(0.0, 5, 2), " 0.00");
        assert_eq!(f64_(-0.001, 5, 2), "-0.00");
        assert_eq!(i(123456, 3), "***");
    }
}
