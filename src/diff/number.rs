//! Reading the numbers gfortran writes, and measuring how far apart two are.

/// Rewrites a Fortran real or integer token into the form Rust's parser
/// takes, or `None` when it is no number. Besides `1.5E+01` this takes the
/// `D`/`Q` exponent letters and the letterless exponent gfortran uses when
/// three exponent digits do not fit (`0.12345678+100`), so one odd value
/// does not turn a whole line into text.
fn normalise(tok: &str) -> Option<String> {
    let t = tok.trim();
    let (sign, body) = match t.as_bytes().first()? {
        b'+' | b'-' => (&t[..1], &t[1..]),
        _ => ("", t),
    };
    let lower = body.to_ascii_lowercase();
    if matches!(lower.as_str(), "nan" | "inf" | "infinity") {
        return Some(format!("{sign}{lower}"));
    }
    let b = body.as_bytes();
    let mut i = 0;
    let mut digits = 0;
    while i < b.len() && b[i].is_ascii_digit() {
        i += 1;
        digits += 1;
    }
    if i < b.len() && b[i] == b'.' {
        i += 1;
        while i < b.len() && b[i].is_ascii_digit() {
            i += 1;
            digits += 1;
        }
    }
    if digits == 0 {
        return None;
    }
    let mantissa = &body[..i];
    if i == b.len() {
        return Some(format!("{sign}{mantissa}"));
    }
    let mut j = i;
    if matches!(b[j], b'e' | b'E' | b'd' | b'D' | b'q' | b'Q') {
        j += 1;
    } else if !matches!(b[j], b'+' | b'-') {
        return None;
    }
    let exp = &body[j..];
    let e = exp.strip_prefix(['+', '-']).unwrap_or(exp);
    if e.is_empty() || !e.bytes().all(|c| c.is_ascii_digit()) {
        return None;
    }
    Some(format!("{sign}{mantissa}e{exp}"))
}

/// A token read as a number, both ways the report needs it.
#[derive(Clone, Copy, Debug)]
pub struct Num {
    /// The decimal value, as exactly as binary64 holds it (for differences).
    pub f64: f64,
    /// The same text rounded once to binary32 (for ULP distances).
    pub f32: f32,
}

/// Parses a Fortran number token; `None` for anything else.
pub fn parse(tok: &str) -> Option<Num> {
    let s = normalise(tok)?;
    Some(Num {
        f64: s.parse().ok()?,
        f32: s.parse().ok()?,
    })
}

/// Maps binary32 bit patterns onto integers in the order of the values, so
/// that neighbouring floats differ by one (+0 and -0 both map to 0).
fn ordered(x: f32) -> i64 {
    let b = x.to_bits();
    if b & 0x8000_0000 != 0 {
        -((b & 0x7fff_ffff) as i64)
    } else {
        b as i64
    }
}

/// How many binary32 values lie between `a` and `b`, stepping from one to the
/// other; `u64::MAX` when just one of them is NaN.
pub fn ulps(a: f32, b: f32) -> u64 {
    match (a.is_nan(), b.is_nan()) {
        (false, false) => (ordered(a) - ordered(b)).unsigned_abs(),
        (true, true) => 0,
        _ => u64::MAX,
    }
}

/// `|a - b|`, infinite when just one side is NaN.
pub fn abs_diff(a: f64, b: f64) -> f64 {
    match (a.is_nan(), b.is_nan()) {
        (false, false) if a == b => 0.0,
        (false, false) => (a - b).abs(),
        (true, true) => 0.0,
        _ => f64::INFINITY,
    }
}

/// `|a - b| / max(|a|, |b|)`: 0 for equal values, at most 2 for finite ones
/// (opposite signs), infinite when just one side is NaN.
pub fn rel_diff(a: f64, b: f64) -> f64 {
    let d = abs_diff(a, b);
    if d == 0.0 || d.is_infinite() {
        return d;
    }
    let scale = a.abs().max(b.abs());
    if scale.is_infinite() {
        f64::INFINITY
    } else {
        d / scale
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fortran_forms() {
        assert_eq!(parse("  0.12345678E+01").unwrap().f64, 1.2345678);
        assert_eq!(parse("-0.5D-02").unwrap().f64, -0.005);
        assert_eq!(parse("0.12345678+100").unwrap().f64, 0.12345678e100);
        assert_eq!(parse("0.1-100").unwrap().f64, 0.1e-100);
        assert_eq!(parse("5123").unwrap().f64, 5123.0);
        assert_eq!(
            parse("3.00004411").unwrap().f32,
            "3.00004411".parse::<f32>().unwrap()
        );
        assert!(parse("NaN").unwrap().f64.is_nan());
        assert_eq!(parse("-Infinity").unwrap().f64, f64::NEG_INFINITY);
        for bad in [
            "",
            "time,",
            "****************",
            "E+01",
            "1.0E",
            "1.0x",
            "T",
            ".",
        ] {
            assert!(parse(bad).is_none(), "{bad:?}");
        }
    }

    #[test]
    fn ulp_distance() {
        let one = 1.0f32;
        let next = f32::from_bits(one.to_bits() + 1);
        assert_eq!(ulps(one, next), 1);
        assert_eq!(ulps(next, one), 1);
        assert_eq!(ulps(0.0, -0.0), 0);
        let tiny = f32::from_bits(1);
        assert_eq!(ulps(tiny, -tiny), 2);
        assert_eq!(ulps(f32::NAN, 1.0), u64::MAX);
    }

    #[test]
    fn differences() {
        assert_eq!(rel_diff(1.0, -1.0), 2.0);
        assert_eq!(rel_diff(0.0, -0.0), 0.0);
        assert_eq!(abs_diff(f64::NAN, 1.0), f64::INFINITY);
        assert!((rel_diff(100.0, 99.0) - 0.01).abs() < 1e-15);
    }
}
