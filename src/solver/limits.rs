//! Memory estimates made before the solver allocates, so that one bad
//! value (a particle at x = 1e7, np = 2e9) stops with a message naming it
//! instead of asking the system for any amount of memory and being killed.
//!
//! The limit is the smaller of the memory the system reports available
//! (MemAvailable in /proc/meminfo, where there is one) and
//! `SPHYSICS_MAX_MEMORY` (`--max-memory`): bytes, or a number with K, M, G
//! or T. Without either, nothing is checked. A run that fits allocates
//! exactly what it did before.

use crate::error::{Error, Result};

/// Bytes the particle arrays take per particle (about 90 arrays of 4 or 8
/// bytes; a generous round figure, only compared against the limit).
pub const BYTES_PER_PARTICLE: u64 = 1024;

/// Bytes one cell of the grid takes (two particle lists and a count).
pub const BYTES_PER_CELL: u64 = 2 * 24 + 4;

/// A size as people read it: 16.0 GB, 512 MB.
pub fn human(bytes: u64) -> String {
    let b = bytes as f64;
    if b >= 1e12 {
        format!("{:.1} TB", b / 1e12)
    } else if b >= 1e9 {
        format!("{:.1} GB", b / 1e9)
    } else if b >= 1e6 {
        format!("{:.0} MB", b / 1e6)
    } else {
        format!("{:.0} kB", b / 1e3)
    }
}

/// `4G`, `512M`, `1000000`: bytes.
pub fn parse_size(s: &str) -> Option<u64> {
    let s = s.trim();
    let (num, mult) = match s.chars().last()?.to_ascii_uppercase() {
        'K' => (&s[..s.len() - 1], 1e3),
        'M' => (&s[..s.len() - 1], 1e6),
        'G' => (&s[..s.len() - 1], 1e9),
        'T' => (&s[..s.len() - 1], 1e12),
        _ => (s, 1.0),
    };
    let v: f64 = num.trim().parse().ok()?;
    (v.is_finite() && v > 0.0).then_some((v * mult) as u64)
}

/// The limit in force, with where it comes from.
pub fn limit() -> Result<Option<(u64, &'static str)>> {
    let mut best: Option<(u64, &'static str)> = None;
    if let Ok(s) = std::env::var("SPHYSICS_MAX_MEMORY") {
        let v = parse_size(&s).ok_or_else(|| {
            Error::file(
                "--max-memory",
                format!(
                    "'{}' is not a size (bytes, or a number with K, M, G or T)",
                    crate::fortran::listread::excerpt(&s)
                ),
            )
        })?;
        best = Some((v, "the --max-memory limit"));
    }
    if let Ok(m) = std::fs::read_to_string("/proc/meminfo") {
        let avail = m
            .lines()
            .find(|l| l.starts_with("MemAvailable:"))
            .and_then(|l| l.split_whitespace().nth(1))
            .and_then(|k| k.parse::<u64>().ok())
            .map(|k| k * 1024);
        if let Some(a) = avail {
            if best.is_none_or(|(b, _)| a < b) {
                best = Some((a, "the memory available"));
            }
        }
    }
    Ok(best)
}

/// Error if `bytes` is above the limit; `what` says what asks for it.
pub fn check(file: &str, line: Option<usize>, bytes: u64, what: &str) -> Result<()> {
    if let Some((lim, whose)) = limit()? {
        if bytes > lim {
            return Err(Error {
                file: file.to_string(),
                line,
                message: format!(
                    "{} needs about {}, more than {} ({})",
                    what,
                    human(bytes),
                    whose,
                    human(lim)
                ),
                signal: None,
            });
        }
    }
    Ok(())
}
