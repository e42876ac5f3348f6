//! List-directed output as gfortran 12 writes it (`write(u,*)`, `print*`).
//!
//! Each item is preceded by one blank, except a CHARACTER item that follows
//! another CHARACTER item. Numbers use fixed field widths, measured from
//! gfortran's own output (the values of `tests/fortran_vectors.rs`); REAL
//! values switch between fixed and exponent form by magnitude.

/// One item of a list-directed output list.
#[derive(Debug, Clone, Copy)]
pub enum Item<'a> {
    /// INTEGER(4)
    I(i32),
    /// REAL(4)
    R4(f32),
    /// REAL(8)
    R8(f64),
    /// CHARACTER (printed with its full length)
    S(&'a str),
}

/// The whole record (without the newline) for a list of items.
pub fn record(items: &[Item]) -> String {
    let mut out = String::new();
    let mut prev_char = false;
    for it in items {
        match it {
            Item::S(s) => {
                if !prev_char {
                    out.push(' ');
                }
                out.push_str(s);
                prev_char = true;
                continue;
            }
            Item::I(i) => {
                out.push(' ');
                out.push_str(&int(*i));
            }
            Item::R4(x) => {
                out.push(' ');
                out.push_str(&real4(*x));
            }
            Item::R8(x) => {
                out.push(' ');
                out.push_str(&real8(*x));
            }
        }
        prev_char = false;
    }
    if items.is_empty() {
        // `print*` with an empty list writes an empty record.
    }
    out
}

/// INTEGER(4): right-justified in 11 columns.
pub fn int(i: i32) -> String {
    format!("{:>11}", i)
}

/// Significant digits and decimal exponent of |x|, correctly rounded:
/// returns (digits without the point, e10) with x ~ d.ddd * 10^e10.
pub(crate) fn sci_digits(s: &str) -> (String, i32) {
    // s is the output of `format!("{:.Ne}", |x|)`: "d.ddddeX".
    let (mant, exp) = s.split_once('e').expect("scientific format");
    let digits: String = mant.chars().filter(|c| *c != '.').collect();
    (digits, exp.parse().expect("exponent"))
}

#[allow(clippy::too_many_arguments)]
fn real_generic(
    neg: bool,
    digits: &str,
    e10: i32,
    fixed: bool,
    nd: usize,
    w_fixed: usize,
    w_exp: usize,
    exp_digits: usize,
    pad_fixed: usize,
) -> String {
    let sign = if neg { "-" } else { "" };
    if fixed {
        // k integer digits, nd - k decimals
        let body = if e10 < 0 {
            // 0.1 <= |x| < 1 : "0." followed by all digits
            format!("0.{}", digits)
        } else {
            let k = (e10 + 1) as usize;
            format!("{}.{}", &digits[..k], &digits[k..nd])
        };
        let s = format!("{}{}", sign, body);
        format!("{:>w$}{}", s, " ".repeat(pad_fixed), w = w_fixed)
    } else {
        let esign = if e10 < 0 { '-' } else { '+' };
        let s = format!(
            "{}{}.{}E{}{:0ed$}",
            sign,
            &digits[..1],
            &digits[1..],
            esign,
            e10.unsigned_abs(),
            ed = exp_digits
        );
        format!("{:>w$}", s, w = w_exp)
    }
}

/// REAL(4) list-directed field (without the separating blank).
pub fn real4(x: f32) -> String {
    if x.is_nan() {
        return format!("{:>16}", "NaN");
    }
    if x.is_infinite() {
        return format!("{:>16}", if x > 0.0 { "Infinity" } else { "-Infinity" });
    }
    let neg = x.is_sign_negative();
    let a = x.abs();
    if a == 0.0 {
        let s = if neg { "-0.00000000" } else { "0.00000000" };
        return format!("{:>12}    ", s);
    }
    let (digits, e10) = sci_digits(&format!("{:.8e}", a));
    let fixed = (0.1f32..1.0e9f32).contains(&a);
    real_generic(neg, &digits, e10, fixed, 9, 12, 16, 2, 4)
}

/// REAL(8) list-directed field (without the separating blank).
pub fn real8(x: f64) -> String {
    if x.is_nan() {
        return format!("{:>25}", "NaN");
    }
    if x.is_infinite() {
        return format!("{:>25}", if x > 0.0 { "Infinity" } else { "-Infinity" });
    }
    let neg = x.is_sign_negative();
    let a = x.abs();
    if a == 0.0 {
        let s = if neg {
            "-0.0000000000000000"
        } else {
            "0.0000000000000000"
        };
        return format!("{:>20}     ", s);
    }
    let (digits, e10) = sci_digits(&format!("{:.16e}", a));
    let fixed = (0.1..1.0e17).contains(&a);
    real_generic(neg, &digits, e10, fixed, 17, 20, 25, 3, 5)
}

/// Write one list-directed record followed by a newline.
#[macro_export]
macro_rules! ldwrite {
    ($w:expr $(, $it:expr)* $(,)?) => {{
        use std::io::Write as _;
        let rec = $crate::fortran::listwrite::record(&[$($crate::fortran::listwrite::IntoItem::item($it)),*]);
        writeln!($w, "{}", rec)
    }};
}

/// Conversion of plain values into [`Item`]s, for the [`ldwrite!`] macro.
pub trait IntoItem<'a> {
    /// The list item for this value.
    fn item(self) -> Item<'a>;
}
impl<'a> IntoItem<'a> for i32 {
    fn item(self) -> Item<'a> {
        Item::I(self)
    }
}
impl<'a> IntoItem<'a> for f32 {
    fn item(self) -> Item<'a> {
        Item::R4(self)
    }
}
impl<'a> IntoItem<'a> for f64 {
    fn item(self) -> Item<'a> {
        Item::R8(self)
    }
}
impl<'a> IntoItem<'a> for &'a str {
    fn item(self) -> Item<'a> {
        Item::S(self)
    }
}
impl<'a> IntoItem<'a> for &'a String {
    fn item(self) -> Item<'a> {
        Item::S(self.as_str())
    }
}
impl<'a> IntoItem<'a> for Item<'a> {
    fn item(self) -> Item<'a> {
        self
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn simple_records() {
        assert_eq!(record(&[Item::I(5)]), "           5");
        assert_eq!(
            record(&[Item::R4("3.00004411".parse().unwrap())]),
            "   3.00004411    "
        );
        assert_eq!(
            record(&[Item::R4("1.71108433E-04".parse().unwrap())]),
            "   1.71108433E-04"
        );
        assert_eq!(
            record(&[Item::S("a"), Item::S("b"), Item::I(1)]),
            " ab           1"
        );
        assert_eq!(record(&[]), "");
    }
}
