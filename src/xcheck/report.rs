//! What a cross-check prints: the generator's files, one line per step
//! (`step 17: PART_0017 differs: particle 100 rho, ...` or `identical`), the
//! other outputs, and the DT and ENERGY rows of the first differing step.
//! The comparisons are [`crate::diff`]'s.

use crate::diff::{self, Difference, FileReport, Outcome};
use crate::{Error, Result};
use std::io::Write;
use std::path::Path;

/// Fast mode against the original: the largest particle position deviation
/// allowed at any step of a short run, in particle spacings (the tolerance
/// of the project's fast-mode tests, measured there at 1e-5 dx over 30 steps).
pub const FAST_POSITION_TOL_DX: f64 = 0.1;
/// Fast mode: the fluid's total energy, relative to its value in the
/// original (the fast-mode tests' tolerance).
pub const FAST_ENERGY_TOL: f64 = 5e-3;

/// How the generator files compared.
pub struct GenReport {
    pub identical: bool,
    /// One line: `identical (9 files: ...)` or `DIFFERENT: ...`.
    pub line: String,
    /// The full report when something differs.
    pub detail: String,
    pub first: Option<String>,
}

fn opts(ignore: &[&str]) -> diff::Options {
    diff::Options {
        ignore: ignore.iter().map(|s| s.to_string()).collect(),
        include_stdout: true,
        ..Default::default()
    }
}

/// Where a file first differs, in words (`particle 100 rho`, `line 3 col 2`).
fn place(d: &Difference) -> String {
    match &d.first {
        Some(f) => match &f.field {
            Some(field) => format!("{} {} {}", d.record, f.line, field),
            None => format!("{} {}", d.record, f.line),
        },
        None => "in length".into(),
    }
}

/// `name: where` for a file that is not identical.
pub fn first_of(f: &FileReport) -> String {
    match &f.outcome {
        Outcome::Differs(d) => format!("{}: {}", f.name, place(d)),
        Outcome::MissingInA => format!("{}: only ours wrote it", f.name),
        Outcome::MissingInB => format!("{}: only the original wrote it", f.name),
        Outcome::Error(m) => format!("{}: {m}", f.name),
        Outcome::Identical { .. } => format!("{}: identical", f.name),
    }
}

/// Compares every file the two generators wrote (screen output included).
pub fn compare_generator(fortran: &Path, ours: &Path) -> Result<GenReport> {
    let r = diff::compare_dirs(fortran, ours, &opts(&[])).map_err(|e| Error::io(fortran, e))?;
    let names: Vec<&str> = r.files.iter().map(|f| f.name.as_str()).collect();
    if r.is_identical() {
        return Ok(GenReport {
            identical: true,
            line: format!("identical ({} files: {})", names.len(), names.join(" ")),
            detail: String::new(),
            first: None,
        });
    }
    let bad: Vec<&str> = r.differing().map(|f| f.name.as_str()).collect();
    let first = r.differing().next().map(first_of);
    let line = format!(
        "DIFFERENT: {} of {} files: {}",
        bad.len(),
        names.len(),
        bad.join(" ")
    );
    Ok(GenReport {
        identical: false,
        line,
        detail: r.to_string(),
        first,
    })
}

/// How the solvers' outputs compared.
pub struct StepReport {
    pub identical: bool,
    pub first: Option<String>,
    pub first_step: Option<i32>,
}

/// The 7 numbers of each particle line.
fn particles(p: &Path) -> Result<Vec<[f64; 7]>> {
    let text = std::fs::read_to_string(p).map_err(|e| Error::io(p, e))?;
    text.lines()
        .enumerate()
        .map(|(i, l)| {
            let v: Vec<f64> = l
                .split_whitespace()
                .filter_map(|t| t.parse().ok())
                .collect();
            v.get(..7)
                .and_then(|s| <[f64; 7]>::try_from(s).ok())
                .ok_or_else(|| {
                    Error::at(
                        p.display().to_string(),
                        i + 1,
                        "not a particle line of 7 numbers",
                    )
                })
        })
        .collect()
}

/// The largest position deviation between two frames, in units of `dx`.
fn position_deviation(a: &Path, b: &Path, dx: f64) -> Result<f64> {
    let (pa, pb) = (particles(a)?, particles(b)?);
    if pa.len() != pb.len() {
        return Ok(f64::INFINITY);
    }
    let mut m = 0f64;
    for (x, y) in pa.iter().zip(&pb) {
        m = m.max((x[0] - y[0]).abs()).max((x[1] - y[1]).abs());
    }
    Ok(if m.is_nan() { f64::INFINITY } else { m / dx })
}

/// The value on a line of a file (1-based line, 0-based column).
fn value_at(p: &Path, line: usize, col: usize) -> Option<f64> {
    let text = std::fs::read_to_string(p).ok()?;
    text.lines()
        .nth(line - 1)?
        .split_whitespace()
        .nth(col)?
        .parse()
        .ok()
}

fn line_of(p: &Path, line: usize) -> String {
    std::fs::read_to_string(p)
        .ok()
        .and_then(|t| t.lines().nth(line - 1).map(str::to_string))
        .unwrap_or_else(|| "<none>".into())
}

/// One line for one step's frame.
fn step_line(k: usize, f: &FileReport) -> String {
    match &f.outcome {
        Outcome::Identical { .. } => format!("step {k}: identical"),
        Outcome::Differs(d) => {
            let worst = d.fields.iter().max_by_key(|s| s.max_ulps);
            format!(
                "step {k}: {} differs: {}; {} of {} particles differ{}",
                f.name,
                place(d),
                d.lines_differ,
                d.lines_a,
                worst
                    .map(|s| format!(
                        ", up to {} ULPs in {} (particle {})",
                        if s.max_ulps == u64::MAX {
                            "NaN".into()
                        } else {
                            s.max_ulps.to_string()
                        },
                        s.name,
                        s.max_ulps_at
                    ))
                    .unwrap_or_default()
            )
        }
        _ => format!("step {k}: {}", first_of(f)),
    }
}

/// compare_steps in fast mode: the fluid's total energy (ENERGY column 4)
/// on every row both runs have, within its tolerance.
fn energy_within_tolerance(fortran: &Path, ours: &Path, rep: &mut StepReport, out: &mut dyn Write) {
    let (ea, eb) = (fortran.join("ENERGY"), ours.join("ENERGY"));
    let rows = std::fs::read_to_string(&ea)
        .map(|t| t.lines().count())
        .unwrap_or(0);
    let mut worst = 0f64;
    for l in 1..=rows {
        if let (Some(x), Some(y)) = (value_at(&ea, l, 3), value_at(&eb, l, 3)) {
            worst = worst.max((x - y).abs() / x.abs().max(1e-30));
        } else {
            worst = f64::INFINITY;
        }
    }
    let ok = worst <= FAST_ENERGY_TOL;
    let _ = writeln!(
        out,
        "ENERGY: fluid total energy max. relative deviation {worst:.3e} (tolerance {FAST_ENERGY_TOL})"
    );
    if !ok {
        rep.identical = false;
        rep.first
            .get_or_insert(format!("ENERGY: total energy deviation {worst:.3e}"));
    }
}

/// compare_steps: the first differing step's DT and ENERGY rows of both
/// runs, side by side.
fn first_difference_rows(
    fortran: &Path,
    ours: &Path,
    k: usize,
    rep: &StepReport,
    out: &mut dyn Write,
) {
    let _ = writeln!(
        out,
        "first difference: step {k}: {}",
        rep.first.as_deref().unwrap_or("")
    );
    let _ = writeln!(out, "  DT row of step {k} (time dt_1 dt_2 dt_new):");
    let _ = writeln!(
        out,
        "    original |{}|",
        line_of(&fortran.join("DT"), k + 1)
    );
    let _ = writeln!(out, "    ours     |{}|", line_of(&ours.join("DT"), k + 1));
    // with out = 0, ENERGY has a row at time 0 and then after every second step
    let row = 1 + k / 2;
    let _ = writeln!(
        out,
        "  ENERGY row {row} (time Ek Ep Et of the fluid, then of the boundary):"
    );
    let _ = writeln!(
        out,
        "    original |{}|",
        line_of(&fortran.join("ENERGY"), row)
    );
    let _ = writeln!(out, "    ours     |{}|", line_of(&ours.join("ENERGY"), row));
}

/// Compares the two solver runs of `n` steps: every frame, then the other
/// files; prints a line per step and the first difference's DT/ENERGY rows.
pub fn compare_steps(
    fortran: &Path,
    ours: &Path,
    n: usize,
    fast: bool,
    out: &mut dyn Write,
) -> Result<StepReport> {
    let mut rep = StepReport {
        identical: true,
        first: None,
        first_step: None,
    };
    let dx = value_at(&fortran.join("INDAT"), 22, 0).unwrap_or(1.0);
    for k in 1..=n {
        let name = format!("PART_{k:04}");
        let (a, b) = (fortran.join(&name), ours.join(&name));
        let ok;
        if fast {
            let dev = if a.is_file() && b.is_file() {
                position_deviation(&a, &b, dx)?
            } else {
                f64::INFINITY
            };
            ok = dev <= FAST_POSITION_TOL_DX;
            let _ = writeln!(
                out,
                "step {k}: {} position max. deviation {dev:.3e} dx (tolerance {FAST_POSITION_TOL_DX} dx)",
                if ok { "within tolerance:" } else { "OUT OF TOLERANCE:" }
            );
            if !ok && rep.first.is_none() {
                rep.first = Some(format!("{name}: position deviation {dev:.3e} dx"));
            }
        } else {
            let f = diff::compare_files(&a, &b);
            ok = f.is_identical();
            let _ = writeln!(out, "{}", step_line(k, &f));
            if !ok && rep.first.is_none() {
                rep.first = Some(first_of(&f));
            }
        }
        if !ok {
            rep.identical = false;
            rep.first_step.get_or_insert(k as i32);
        }
    }
    if fast {
        energy_within_tolerance(fortran, ours, &mut rep, out);
    } else {
        let r = diff::compare_dirs(fortran, ours, &opts(&["PART_*"]))
            .map_err(|e| Error::io(fortran, e))?;
        if r.is_identical() {
            let names: Vec<&str> = r.files.iter().map(|f| f.name.as_str()).collect();
            let _ = writeln!(out, "other files: identical ({})", names.join(" "));
        } else {
            let bad: Vec<&str> = r.differing().map(|f| f.name.as_str()).collect();
            let _ = writeln!(out, "other files: DIFFERENT: {}", bad.join(" "));
            let _ = write!(out, "{r}");
            rep.identical = false;
            if rep.first.is_none() {
                rep.first = r.differing().next().map(first_of);
            }
        }
    }
    if let Some(k) = rep.first_step {
        first_difference_rows(fortran, ours, k as usize, &rep, out);
    }
    Ok(rep)
}
