//! Waveflume_AAU: reading the paddle motion series that a wavemaker with prescribed motion uses.
//!
//! The file holds one row per time: time, paddle x-position, paddle
//! u-velocity, separated as in any list-directed input (blanks, tabs or a
//! comma). The generator needs only the first position (where the paddle
//! particles start); the solver later replays the whole series. Reading and
//! checking every row here means a damaged file is reported when the case is
//! generated, with the file name and line, instead of part-way through a run.
//! Blank lines are skipped; there is no limit on the number of rows.
#![allow(non_snake_case, clippy::too_many_arguments)]

use super::Gen;
use crate::error::{Error, Result};
use crate::fortran::{ListReader, Slot};

/// A prescribed paddle motion: parallel series, one entry per row.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct PaddleMotion {
    /// Time of each row.
    pub time: Vec<f32>,
    /// Paddle x-position.
    pub x: Vec<f32>,
    /// Paddle u-velocity.
    pub u: Vec<f32>,
}

impl PaddleMotion {
    /// Number of rows.
    pub fn len(&self) -> usize {
        self.time.len()
    }

    /// True when the file had no rows.
    pub fn is_empty(&self) -> bool {
        self.time.is_empty()
    }
}

/// Parse the rows of a paddle motion file read through `reader`.
///
/// Every non-blank record must start with three numbers (time, x, u); text
/// after them is ignored, as a list-directed READ ignores the rest of a
/// record. A record with fewer numbers or a non-numeric value is an error
/// naming the file and the line; so is a file without any row.
pub fn parse_paddle_motion(reader: &mut ListReader) -> Result<PaddleMotion> {
    let name = reader.name().to_string();
    let mut m = PaddleMotion::default();
    while let Some(rec) = reader.next_record().map(str::to_string) {
        if rec.trim().is_empty() {
            continue;
        }
        let line = reader.line();
        let (mut t, mut x, mut u) = (0f32, 0f32, 0f32);
        let mut row = ListReader::new(name.clone(), &rec);
        row.read(
            &mut [Slot::R4(&mut t), Slot::R4(&mut x), Slot::R4(&mut u)],
            "paddle motion row (time, x-position, u-velocity)",
        )
        .map_err(|e| {
            if e.message.starts_with("unexpected end of file") {
                Error::at(
                    &name,
                    line,
                    "a paddle motion row needs three values: time, x-position, u-velocity",
                )
            } else {
                Error::at(&name, line, e.message)
            }
        })?;
        m.time.push(t);
        m.x.push(x);
        m.u.push(u);
    }
    if m.is_empty() {
        return Err(Error::file(
            &name,
            "the paddle motion file has no rows (expected: time, x-position, u-velocity)",
        ));
    }
    Ok(m)
}

impl Gen {
    /// Read the prescribed paddle motion file `name` of the case folder
    /// (unit 61 in the original wavemaker).
    pub fn read_paddle_motion(&self, name: &str) -> Result<PaddleMotion> {
        let mut r = self.open_input(name).map_err(|e| {
            Error::file(
                name,
                format!(
                    "cannot read the prescribed paddle motion file: {}",
                    e.message
                ),
            )
        })?;
        parse_paddle_motion(&mut r)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(text: &str) -> Result<PaddleMotion> {
        parse_paddle_motion(&mut ListReader::new("paddle.dat", text))
    }

    #[test]
    fn rows_tabs_commas_and_blank_lines() {
        let m =
            parse("0.00\t0.1293650\t-0.030650\r\n\n0.05, 0.1279, -0.02673  trailing\n").unwrap();
        assert_eq!(m.len(), 2);
        assert_eq!(m.x[0], "0.1293650".parse::<f32>().unwrap());
        assert_eq!(m.time[1], 0.05f32);
        assert_eq!(m.u[1], "-0.02673".parse::<f32>().unwrap());
    }

    #[test]
    fn many_rows_no_limit() {
        let mut s = String::new();
        for i in 0..30000 {
            s.push_str(&format!("{} {} 0\n", i as f32 * 0.05, i));
        }
        let m = parse(&s).unwrap();
        assert_eq!(m.len(), 30000);
        assert_eq!(m.x[29999], 29999.0);
    }

    #[test]
    fn non_numeric_row_names_file_and_line() {
        let e = parse("0 0.1 0\n0.05 abc 0\n").unwrap_err();
        assert_eq!(e.file, "paddle.dat");
        assert_eq!(e.line, Some(2));
        assert!(e.message.contains("abc"), "{}", e.message);
    }

    #[test]
    fn short_row_names_file_and_line() {
        let e = parse("0 0.1 0\n\n0.05 0.2\n").unwrap_err();
        assert_eq!(e.line, Some(3));
        assert!(e.message.contains("three values"), "{}", e.message);
    }

    #[test]
    fn empty_file_is_an_error() {
        let e = parse("\n  \n").unwrap_err();
        assert_eq!(e.file, "paddle.dat");
        assert!(e.message.contains("no rows"));
    }
}
