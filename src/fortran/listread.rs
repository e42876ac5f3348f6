//! List-directed input (`read(u,*)`) as gfortran reads the case files, INDAT
//! and the companion files.
//!
//! A READ starts at the next record and continues across records until its
//! list is full; the rest of the last record is then skipped (that is where
//! the case files keep their comments). Values are separated by blanks, tabs
//! or a comma; two commas give a null value (the variable keeps its value);
//! `/` ends the READ early; `r*c` repeats `c` r times; CR before LF is ignored.
//! A token that does not parse as the expected type is an error naming the
//! file, the line, the token and what was being read.

use crate::error::{Error, Result};

/// A variable a READ stores into.
pub enum Slot<'a> {
    /// INTEGER(4)
    I(&'a mut i32),
    /// REAL(4)
    R4(&'a mut f32),
    /// REAL(8)
    R8(&'a mut f64),
    /// CHARACTER (quoted or undelimited)
    S(&'a mut String),
}

/// A sequential formatted file (or stdin) read record by record.
pub struct ListReader {
    name: String,
    lines: Vec<String>,
    next: usize,
}

/// The value token starting at `line[i]`: a quoted string for a character
/// slot (doubled quotes stand for one), else the characters up to a blank,
/// comma or slash; whether it was quoted, and where it ends.
fn value_token(line: &[char], i: usize, character: bool) -> (String, bool, usize) {
    let c = line[i];
    if (c == '\'' || c == '"') && character {
        let mut s = String::new();
        let mut j = i + 1;
        loop {
            if j >= line.len() {
                break;
            }
            if line[j] == c {
                if j + 1 < line.len() && line[j + 1] == c {
                    s.push(c);
                    j += 2;
                    continue;
                }
                j += 1;
                break;
            }
            s.push(line[j]);
            j += 1;
        }
        (s, true, j)
    } else {
        let mut j = i;
        while j < line.len() && !matches!(line[j], ' ' | '\t' | '\r' | ',' | '/') {
            j += 1;
        }
        (line[i..j].iter().collect::<String>(), false, j)
    }
}

impl ListReader {
    /// Reader over `text`; `name` is used in error messages.
    pub fn new(name: impl Into<String>, text: &str) -> Self {
        // A UTF-8 byte-order mark (what some Windows editors put first) is
        // no part of the first record.
        let text = text.strip_prefix('\u{feff}').unwrap_or(text);
        let lines = text
            .split('\n')
            .map(|l| l.strip_suffix('\r').unwrap_or(l).to_string())
            .collect::<Vec<_>>();
        // A final newline does not start another record.
        let mut lines = lines;
        if lines.last().is_some_and(|l| l.is_empty()) {
            lines.pop();
        }
        ListReader {
            name: name.into(),
            lines,
            next: 0,
        }
    }

    /// Open a file for reading.
    pub fn open(path: impl AsRef<std::path::Path>) -> Result<Self> {
        let p = path.as_ref();
        let bytes = std::fs::read(p).map_err(|e| Error::io(p, e))?;
        let text = String::from_utf8_lossy(&bytes);
        Ok(Self::new(p.display().to_string(), &text))
    }

    /// File name used in messages.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// 1-based number of the last record read (0 before the first READ).
    pub fn line(&self) -> usize {
        self.next
    }

    /// Number of records not yet read.
    pub fn remaining(&self) -> usize {
        self.lines.len().saturating_sub(self.next)
    }

    /// The next record as raw text (a formatted READ with `(a)`-like or fixed
    /// fields); `None` at end of file.
    pub fn next_record(&mut self) -> Option<&str> {
        let l = self.lines.get(self.next)?;
        self.next += 1;
        Some(l.as_str())
    }

    /// One list-directed READ into `slots`. `what` names the quantity for
    /// error messages (e.g. the prompt the original printed).
    pub fn read(&mut self, slots: &mut [Slot], what: &str) -> Result<()> {
        let mut k = 0usize; // next slot
        let n = slots.len();
        if n == 0 {
            // An empty READ still consumes one record.
            if self.next < self.lines.len() {
                self.next += 1;
                return Ok(());
            }
            return Err(self.eof(what));
        }
        let mut after_sep = true;
        while k < n {
            if self.next >= self.lines.len() {
                return Err(self.eof(what));
            }
            let lineno = self.next + 1;
            let line: Vec<char> = self.lines[self.next].chars().collect();
            self.next += 1;
            let mut i = 0usize;
            while i < line.len() && k < n {
                let c = line[i];
                // A CR is a blank to gfortran's list-directed READ, as
                // it is here: a file converted to CRLF twice (CR CR LF)
                // still reads.
                if c == ' ' || c == '\t' || c == '\r' {
                    i += 1;
                    continue;
                }
                if c == ',' {
                    if after_sep {
                        k += 1; // null value
                    }
                    after_sep = true;
                    i += 1;
                    continue;
                }
                if c == '/' {
                    return Ok(());
                }
                // a value token
                let (tok, quoted, end) = value_token(&line, i, matches!(slots[k], Slot::S(_)));
                i = end;
                after_sep = false;
                // repeat count r*c
                let (count, val) = self.repeat(&tok, quoted, lineno, what)?;
                for _ in 0..count {
                    if k >= n {
                        break;
                    }
                    if !val.is_empty() || quoted {
                        self.store(&mut slots[k], &val, lineno, what)?;
                    }
                    k += 1;
                }
            }
        }
        Ok(())
    }

    /// A value token's repeat count `r*` (none: 1) and the value after it.
    fn repeat(
        &self,
        tok: &str,
        quoted: bool,
        lineno: usize,
        what: &str,
    ) -> Result<(usize, String)> {
        Ok(match (quoted, tok.find('*')) {
            (false, Some(p)) if p > 0 && tok[..p].chars().all(|d| d.is_ascii_digit()) => {
                let r: usize = tok[..p]
                    .parse()
                    .map_err(|_| self.bad(lineno, tok, what, "a repeat count"))?;
                if r == 0 {
                    return Err(self.bad(lineno, tok, what, "a repeat count of at least 1"));
                }
                (r, tok[p + 1..].to_string())
            }
            _ => (1, tok.to_string()),
        })
    }

    fn store(&self, slot: &mut Slot, tok: &str, line: usize, what: &str) -> Result<()> {
        match slot {
            Slot::I(v) => {
                **v = parse_int(tok).ok_or_else(|| self.bad(line, tok, what, "an integer"))?
            }
            Slot::R4(v) => {
                **v = parse_real::<f32>(tok)
                    .ok_or_else(|| self.bad(line, tok, what, "a real number"))?
            }
            Slot::R8(v) => {
                **v = parse_real::<f64>(tok)
                    .ok_or_else(|| self.bad(line, tok, what, "a real number"))?
            }
            Slot::S(v) => **v = tok.to_string(),
        }
        Ok(())
    }

    fn bad(&self, line: usize, tok: &str, what: &str, expected: &str) -> Error {
        Error::at(
            &self.name,
            line,
            format!(
                "expected {} for '{}', found '{}'",
                expected,
                what.trim(),
                excerpt(tok)
            ),
        )
    }

    fn eof(&self, what: &str) -> Error {
        Error::at(
            &self.name,
            self.lines.len() + 1,
            format!("unexpected end of file while reading '{}'", what.trim()),
        )
    }
}

/// At most 40 characters of an offending token for a message, so that a
/// huge garbage token is not echoed whole; control characters are shown as
/// escapes (`\r`, `\u{1b}`), since printed as they are a CR or an escape
/// sequence would hide themselves or garble the terminal.
pub fn excerpt(tok: &str) -> String {
    const MAX: usize = 40;
    let n = tok.chars().count();
    let head = visible(&tok.chars().take(MAX).collect::<String>());
    if n <= MAX {
        head
    } else {
        format!("{}... ({} characters)", head, n)
    }
}

/// `s` with its control characters escaped, everything else as it is.
pub fn visible(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        if c.is_control() {
            out.extend(c.escape_default());
        } else {
            out.push(c);
        }
    }
    out
}

/// A Fortran INTEGER token: `[+-]digits`.
pub fn parse_int(tok: &str) -> Option<i32> {
    let body = tok.strip_prefix(['+', '-']).unwrap_or(tok);
    if body.is_empty() || !body.chars().all(|c| c.is_ascii_digit()) {
        return None;
    }
    tok.strip_prefix('+').unwrap_or(tok).parse().ok()
}

/// A Fortran REAL token (`0.`, `.5`, `3`, `1.e-6`, `1.5D3`, `1.5+3`, `Inf`,
/// `NaN`), converted with correct rounding directly to the target type.
pub fn parse_real<T: std::str::FromStr>(tok: &str) -> Option<T> {
    let lower = tok.to_ascii_lowercase();
    let body = lower.strip_prefix(['+', '-']).unwrap_or(&lower);
    if matches!(body, "inf" | "infinity" | "nan") {
        return lower.parse().ok();
    }
    let mut s = String::with_capacity(tok.len() + 1);
    let mut seen_digit = false;
    let mut seen_dot = false;
    let mut seen_exp = false;
    let chars: Vec<char> = lower.chars().collect();
    for (idx, &c) in chars.iter().enumerate() {
        match c {
            '0'..='9' => {
                seen_digit = true;
                s.push(c)
            }
            '.' if !seen_dot && !seen_exp => {
                seen_dot = true;
                s.push(c)
            }
            'e' | 'd' | 'q' if seen_digit && !seen_exp => {
                seen_exp = true;
                s.push('e');
                // exponent must have digits
                let rest = &chars[idx + 1..];
                let rest = if rest.first().is_some_and(|c| *c == '+' || *c == '-') {
                    &rest[1..]
                } else {
                    rest
                };
                if rest.is_empty() || !rest.iter().all(|c| c.is_ascii_digit()) {
                    return None;
                }
            }
            '+' | '-' if idx == 0 => s.push(c),
            '+' | '-' if seen_exp && s.ends_with('e') => s.push(c),
            '+' | '-' if seen_digit && !seen_exp => {
                // 1.5+3 : exponent without a letter
                seen_exp = true;
                s.push('e');
                s.push(c);
                let rest = &chars[idx + 1..];
                if rest.is_empty() || !rest.iter().all(|c| c.is_ascii_digit()) {
                    return None;
                }
            }
            _ => return None,
        }
    }
    if !seen_digit {
        return None;
    }
    s.parse().ok()
}

/// Read `(7e16.8)`-style fixed fields: each `w`-wide field with blanks removed,
/// an empty field meaning zero.
pub fn fixed_fields<T: std::str::FromStr + Default>(
    line: &str,
    w: usize,
    n: usize,
) -> std::result::Result<Vec<T>, String> {
    let chars: Vec<char> = line.chars().collect();
    let mut out = Vec::with_capacity(n);
    for f in 0..n {
        let a = (f * w).min(chars.len());
        let b = ((f + 1) * w).min(chars.len());
        let field: String = chars[a..b].iter().filter(|c| **c != ' ').collect();
        if field.is_empty() {
            out.push(T::default());
        } else {
            out.push(parse_real::<T>(&field).ok_or_else(|| field.clone())?);
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn values_and_comments() {
        let mut r = ListReader::new("case", "4.0,4.0   box size\r\n\n 0.03 0.03 dx dz\n1\n");
        let (mut a, mut b) = (0f32, 0f32);
        r.read(&mut [Slot::R4(&mut a), Slot::R4(&mut b)], "LX,LZ")
            .unwrap();
        assert_eq!((a, b), (4.0, 4.0));
        let (mut c, mut d) = (0f64, 0f64);
        r.read(&mut [Slot::R8(&mut c), Slot::R8(&mut d)], "dx,dz")
            .unwrap();
        assert_eq!((c, d), (0.03, 0.03));
        let mut i = 0;
        r.read(&mut [Slot::I(&mut i)], "i").unwrap();
        assert_eq!(i, 1);
        assert!(r.read(&mut [Slot::I(&mut i)], "more").is_err());
    }

    #[test]
    fn values_across_records_null_and_slash() {
        let mut r = ListReader::new("f", "1\n2, ,3\n7 / 8\n");
        let (mut a, mut b, mut c, mut d) = (0, 0, 9, 0);
        r.read(
            &mut [
                Slot::I(&mut a),
                Slot::I(&mut b),
                Slot::I(&mut c),
                Slot::I(&mut d),
            ],
            "x",
        )
        .unwrap();
        assert_eq!((a, b, c, d), (1, 2, 9, 3));
        let (mut e, mut f) = (0, 5);
        r.read(&mut [Slot::I(&mut e), Slot::I(&mut f)], "y")
            .unwrap();
        assert_eq!((e, f), (7, 5));
    }

    #[test]
    fn repeat_and_forms() {
        let mut r = ListReader::new("f", "3*2.5 .5 1.5D3 1.5+3 2.\n");
        let mut v = [0f32; 6];
        let [a, b, c, d, e, f] = &mut v;
        r.read(
            &mut [
                Slot::R4(a),
                Slot::R4(b),
                Slot::R4(c),
                Slot::R4(d),
                Slot::R4(e),
                Slot::R4(f),
            ],
            "x",
        )
        .unwrap();
        assert_eq!(v, [2.5, 2.5, 2.5, 0.5, 1500.0, 1500.0]);
        assert_eq!(parse_int("2."), None);
        assert_eq!(parse_int("-12"), Some(-12));
        assert_eq!(parse_real::<f32>("abc"), None);
        assert_eq!(parse_real::<f32>("1.e-6"), Some(1.0e-6));
    }

    /// CR CR LF (a CRLF file converted again) reads as LF: a CR is a
    /// blank to the READ, as to gfortran's.
    #[test]
    fn doubled_cr_is_a_blank() {
        let mut r = ListReader::new("w", "601\r\r\n0\t0\r\r\n0.005\r0.05\r\r\n");
        let mut n = 0;
        r.read(&mut [Slot::I(&mut n)], "i_RBend").unwrap();
        assert_eq!(n, 601);
        let (mut a, mut b, mut c, mut d) = (9f32, 9f32, 0f32, 0f32);
        r.read(&mut [Slot::R4(&mut a), Slot::R4(&mut b)], "t,x")
            .unwrap();
        r.read(&mut [Slot::R4(&mut c), Slot::R4(&mut d)], "t,x")
            .unwrap();
        assert_eq!((a, b, c, d), (0.0, 0.0, 0.005, 0.05));
    }

    #[test]
    fn bad_token_shows_control_characters_escaped() {
        let mut r = ListReader::new("w", "60\u{7}1\n");
        let mut n = 0;
        let e = r.read(&mut [Slot::I(&mut n)], "i_RBend").unwrap_err();
        assert!(e.to_string().contains("'60\\u{7}1'"), "{}", e);
        assert_eq!(excerpt("a\u{1b}[2Jb"), "a\\u{1b}[2Jb");
        assert_eq!(excerpt("é"), "é");
    }

    #[test]
    fn errors_name_line_and_token() {
        let mut r = ListReader::new("Case.txt", "1\nfoo  kernel\n");
        let mut i = 0;
        r.read(&mut [Slot::I(&mut i)], "restart").unwrap();
        let e = r.read(&mut [Slot::I(&mut i)], "Choose KERNEL").unwrap_err();
        assert_eq!(
            e.to_string(),
            "Case.txt:2: expected an integer for 'Choose KERNEL', found 'foo'"
        );
    }
}
