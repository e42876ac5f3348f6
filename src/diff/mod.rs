//! Comparison of two run folders, the engine of `sphysics-diff`.
//!
//! The question is always "are these byte for byte the files the original
//! wrote?", so a file counts as identical only when its bytes are (after
//! gunzipping, and for logs after masking the CPU-time lines, see
//! [`Options::mask_cpu_times`]). Everything else in a report explains *how*
//! two files differ: the first differing line, and for numeric columns the
//! largest absolute, relative and ULP differences.
//!
//! ```no_run
//! use std::path::Path;
//! use sphysics::diff::{compare_dirs, Options};
//! let report = compare_dirs(Path::new("fortran_run"), Path::new("our_run"), &Options::default())?;
//! print!("{report}");
//! assert!(report.is_identical());
//! # Ok::<(), std::io::Error>(())
//! ```

mod content;
mod number;

use std::collections::{BTreeMap, BTreeSet};
use std::fmt;
use std::io::{self, Read};
use std::path::{Path, PathBuf};

mod display;

/// What to compare. `Options::default()` compares every file of folder A
/// except the [default skip list](is_skipped_by_default), masking CPU times.
#[derive(Clone, Debug)]
pub struct Options {
    /// Compare only these files (names, with or without `.gz`, or `*`/`?`
    /// patterns). When not empty the default skip list does not apply.
    pub only: Vec<String>,
    /// Never compare these files (names or patterns, as for `only`).
    pub ignore: Vec<String>,
    /// Also compare `*.stdout` (screen output) files.
    pub include_stdout: bool,
    /// In `sph.out` and `*.stdout`, compare CPU-time lines without their
    /// number (see the rule at [`mask_cpu_time_line`]).
    pub mask_cpu_times: bool,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            only: Vec::new(),
            ignore: Vec::new(),
            include_stdout: false,
            mask_cpu_times: true,
        }
    }
}

/// The masked form of a CPU-time line of `sph.out` / `*.stdout`, or `None`
/// when the line is compared as it is.
///
/// The rule: a line whose text, leading blanks removed, starts with
/// `time_begin`, `time_end`, `Time of operation was` or `Generated np =`, and,
/// trailing blanks removed, ends with a number, blanks and `seconds`, has that
/// number and the blanks around it replaced by ` <cpu-time> `. Nothing else of
/// the file is relaxed.
pub fn mask_cpu_time_line(line: &[u8]) -> Option<Vec<u8>> {
    content::mask_cpu_time(line)
}

/// Files a run folder holds that are not outputs to compare: the inputs and
/// notes of the golden folders (`case.txt`, `SHA256SUMS`, `README*`,
/// `timing.txt`, `routines.txt`, `precision.txt`), screen output (`*.stdout`,
/// unless asked for), and the build choices that differ by design between
/// the original and the port (the original's `*.mak` and
/// `precision_kind.2D`, our `PRECISION`).
pub fn is_skipped_by_default(name: &str, opts: &Options) -> bool {
    matches!(
        name,
        "case.txt"
            | "SHA256SUMS"
            | "timing.txt"
            | "routines.txt"
            | "precision.txt"
            | "precision_kind.2D"
            | "PRECISION"
    ) || name.starts_with("README")
        || name.ends_with(".mak")
        || (name.ends_with(".stdout") && !opts.include_stdout)
}

/// The result of comparing one file.
#[derive(Clone, Debug)]
pub struct FileReport {
    /// The file's name without `.gz`.
    pub name: String,
    /// The file read on side A, when there is one.
    pub path_a: Option<PathBuf>,
    /// The file read on side B, when there is one.
    pub path_b: Option<PathBuf>,
    /// What came out.
    pub outcome: Outcome,
}

/// How one file compared.
#[derive(Clone, Debug)]
pub enum Outcome {
    /// Byte-identical; `masked_lines` CPU-time lines were compared masked.
    Identical { masked_lines: usize },
    /// The contents differ.
    Differs(Box<Difference>),
    /// Only B has the file.
    MissingInA,
    /// Only A has the file.
    MissingInB,
    /// A file could not be read (the message names it), or a name asked for
    /// exists on neither side.
    Error(String),
}

/// How two files differ.
#[derive(Clone, Debug)]
pub struct Difference {
    /// What a line is called: "particle" for the particle files, else "line".
    pub record: &'static str,
    /// Lines (= particles for particle files) in A and in B.
    pub lines_a: usize,
    pub lines_b: usize,
    /// How many of the lines both files have differ.
    pub lines_differ: usize,
    /// The first differing line.
    pub first: Option<FirstDiff>,
    /// Per column with a differing number, in column order.
    pub fields: Vec<FieldStats>,
    /// Differing fields where at least one side is not a number.
    pub text_fields: usize,
    /// Differing lines with a different number of fields.
    pub shape: usize,
    /// Differing lines whose fields are all equal: spacing or line end only.
    pub layout_only: usize,
    /// CPU-time lines of A compared masked.
    pub masked_lines: usize,
}

/// The first line where two files part.
#[derive(Clone, Debug)]
pub struct FirstDiff {
    /// 1-based line number (= particle index for particle files).
    pub line: usize,
    /// The line in A and in B, `None` past the end of that file.
    pub a: Option<String>,
    pub b: Option<String>,
    /// Name of the first differing field, when the lines have the same fields.
    pub field: Option<String>,
}

/// Differences in one column over the lines where it differs. Numbers are
/// read from their text: differences in binary64, ULPs of the values rounded
/// to binary32 (the precision `e16.8` output and REAL(4) have).
#[derive(Clone, Debug)]
pub struct FieldStats {
    pub name: String,
    /// Lines in which this field's text differs.
    pub differ: usize,
    /// Largest `|a - b|`, and the 1-based line (particle) where it is.
    pub max_abs: f64,
    pub max_abs_at: usize,
    /// Largest `|a - b| / max(|a|, |b|)`, and where.
    pub max_rel: f64,
    pub max_rel_at: usize,
    /// Largest distance in binary32 ULPs (`u64::MAX`: NaN on one side), and where.
    pub max_ulps: u64,
    pub max_ulps_at: usize,
}

impl FileReport {
    /// True when the file is byte-identical on both sides.
    pub fn is_identical(&self) -> bool {
        matches!(self.outcome, Outcome::Identical { .. })
    }
}

/// The result of comparing two folders. Its `Display` is what the
/// `sphysics-diff` command prints.
#[derive(Clone, Debug)]
pub struct Report {
    pub dir_a: PathBuf,
    pub dir_b: PathBuf,
    /// One entry per compared name, in name order.
    pub files: Vec<FileReport>,
    /// Files only B has (default mode only); not compared, not a difference.
    pub only_in_b: Vec<String>,
    /// Files of A not compared (default skip list, `ignore`).
    pub skipped: Vec<String>,
    /// Anything else worth knowing (subfolders, `X` beside `X.gz`, ...).
    pub notes: Vec<String>,
}

impl Report {
    /// True when every compared file is byte-identical and none is missing.
    pub fn is_identical(&self) -> bool {
        self.files.iter().all(FileReport::is_identical)
    }

    /// True when some file could not be read or a name asked for is nowhere.
    pub fn has_errors(&self) -> bool {
        self.files
            .iter()
            .any(|f| matches!(f.outcome, Outcome::Error(_)))
    }

    /// The files that are not identical, in name order.
    pub fn differing(&self) -> impl Iterator<Item = &FileReport> {
        self.files.iter().filter(|f| !f.is_identical())
    }

    /// The `sphysics-diff` exit status: 0 identical, 1 differences, 2 errors.
    pub fn exit_code(&self) -> u8 {
        if self.has_errors() {
            2
        } else if self.is_identical() {
            0
        } else {
            1
        }
    }
}

/// The name a file is paired by: `.gz` removed.
fn logical_name(file_name: &str) -> &str {
    file_name.strip_suffix(".gz").unwrap_or(file_name)
}

/// Reads a file, gunzipping it when its name ends in `.gz`.
fn read_maybe_gz(p: &Path) -> io::Result<Vec<u8>> {
    let raw = std::fs::read(p)?;
    if p.extension().is_some_and(|e| e == "gz") {
        let mut out = Vec::new();
        flate2::read::MultiGzDecoder::new(&raw[..])
            .read_to_end(&mut out)
            .map_err(|e| io::Error::new(e.kind(), format!("not a valid gzip file: {e}")))?;
        Ok(out)
    } else {
        Ok(raw)
    }
}

fn compare_paths(name: &str, a: &Path, b: &Path, mask: bool) -> FileReport {
    let read = |p: &Path| read_maybe_gz(p).map_err(|e| (e.kind(), format!("{}: {e}", p.display())));
    let outcome = match (read(a), read(b)) {
        (Ok(x), Ok(y)) => content::compare_bytes(&x, &y, &content::layout_for(name), mask),
        (Err((io::ErrorKind::NotFound, _)), Err((io::ErrorKind::NotFound, _))) => {
            Outcome::Error(format!("{name}: no such file on either side"))
        }
        (Err((io::ErrorKind::NotFound, _)), Ok(_)) => Outcome::MissingInA,
        (Ok(_), Err((io::ErrorKind::NotFound, _))) => Outcome::MissingInB,
        (Err((_, m)), _) | (_, Err((_, m))) => Outcome::Error(m),
    };
    FileReport {
        name: name.to_string(),
        path_a: Some(a.to_path_buf()),
        path_b: Some(b.to_path_buf()),
        outcome,
    }
}

/// Compares two files (either may be `.gz`); the file kind (particle file,
/// log, ...) is taken from A's name. CPU-time lines of logs are masked.
pub fn compare_files(a: &Path, b: &Path) -> FileReport {
    let file_name = a
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    compare_paths(logical_name(&file_name), a, b, true)
}

/// `*` (any run) and `?` (any one character) patterns; anything else literal.
fn glob(pat: &[u8], s: &[u8]) -> bool {
    match pat.split_first() {
        None => s.is_empty(),
        Some((b'*', rest)) => (0..=s.len()).any(|k| glob(rest, &s[k..])),
        Some((&c, rest)) => s
            .split_first()
            .is_some_and(|(&d, srest)| (c == b'?' || c == d) && glob(rest, srest)),
    }
}

/// Whether a pattern of `only`/`ignore` names the file (by its logical name
/// or by the name it has on disk).
fn names(pattern: &str, logical: &str, on_disk: &str) -> bool {
    let p = pattern.as_bytes();
    glob(p, logical.as_bytes()) || glob(p, on_disk.as_bytes())
}

/// A folder's regular files by logical name: (file name on disk, path).
struct Listing {
    files: BTreeMap<String, (String, PathBuf)>,
}

fn list(dir: &Path, side: &str, notes: &mut Vec<String>) -> io::Result<Listing> {
    let entries = std::fs::read_dir(dir).map_err(|e| {
        io::Error::new(
            e.kind(),
            format!("cannot read folder {} ({side}): {e}", dir.display()),
        )
    })?;
    let mut files = BTreeMap::new();
    let mut subdirs = BTreeSet::new();
    for entry in entries {
        let entry = entry?;
        let on_disk = entry.file_name().to_string_lossy().into_owned();
        let path = entry.path();
        // Follows symbolic links, so a linked output counts as a file.
        match std::fs::metadata(&path) {
            Ok(m) if m.is_dir() => {
                subdirs.insert(on_disk);
            }
            Ok(m) if m.is_file() => {
                let logical = logical_name(&on_disk).to_string();
                let keep_new = match files.get(&logical) {
                    None => true,
                    Some((old, _)) => {
                        let (plain, gz) = (&logical, format!("{logical}.gz"));
                        notes.push(format!(
                            "{side} has both {plain} and {gz}; compared {plain}"
                        ));
                        old != &logical
                    }
                };
                if keep_new {
                    files.insert(logical, (on_disk, path));
                }
            }
            _ => {}
        }
    }
    if !subdirs.is_empty() {
        let v: Vec<_> = subdirs.into_iter().collect();
        notes.push(format!(
            "subfolders of {side} not compared: {}",
            v.join(" ")
        ));
    }
    Ok(Listing { files })
}

/// compare_dirs with `--only`: the files each pattern names on either side
/// (unless ignored) added to `chosen`; an error report for each pattern
/// that names none.
fn chosen_by_name(
    la: &Listing,
    lb: &Listing,
    opts: &Options,
    ignored: &dyn Fn(&str, &str) -> bool,
    chosen: &mut BTreeSet<String>,
) -> Vec<FileReport> {
    let mut errors = Vec::new();
    for pat in &opts.only {
        let mut found = false;
        for l in [la, lb] {
            for (logical, (on_disk, _)) in &l.files {
                if names(pat, logical, on_disk) {
                    found = true;
                    if !ignored(logical, on_disk) {
                        chosen.insert(logical.clone());
                    }
                }
            }
        }
        if !found {
            errors.push(FileReport {
                name: pat.clone(),
                path_a: None,
                path_b: None,
                outcome: Outcome::Error(format!("{pat}: no such file on either side")),
            });
        }
    }
    errors
}

/// Compares two run folders: every file of A (the reference) not skipped,
/// paired with B's file of the same name, `.gz` or not. `Err` only when a
/// folder cannot be listed; unreadable files are reported per file.
pub fn compare_dirs(a: &Path, b: &Path, opts: &Options) -> io::Result<Report> {
    let mut notes = Vec::new();
    let la = list(a, "A", &mut notes)?;
    let lb = list(b, "B", &mut notes)?;
    let ignored =
        |logical: &str, on_disk: &str| opts.ignore.iter().any(|p| names(p, logical, on_disk));

    let mut chosen = BTreeSet::new();
    let mut skipped = Vec::new();
    let mut only_in_b = Vec::new();
    let mut errors = Vec::new();
    if opts.only.is_empty() {
        for (logical, (on_disk, _)) in &la.files {
            if ignored(logical, on_disk) || is_skipped_by_default(logical, opts) {
                skipped.push(logical.clone());
            } else {
                chosen.insert(logical.clone());
            }
        }
        for (logical, (on_disk, _)) in &lb.files {
            if !la.files.contains_key(logical)
                && !ignored(logical, on_disk)
                && !is_skipped_by_default(logical, opts)
            {
                only_in_b.push(logical.clone());
            }
        }
    } else {
        errors = chosen_by_name(&la, &lb, opts, &ignored, &mut chosen);
    }

    let mut files: Vec<FileReport> = chosen
        .iter()
        .map(|logical| {
            let pa = la.files.get(logical).map(|(_, p)| p.clone());
            let pb = lb.files.get(logical).map(|(_, p)| p.clone());
            match (pa, pb) {
                (Some(pa), Some(pb)) => compare_paths(logical, &pa, &pb, opts.mask_cpu_times),
                (pa, pb) => FileReport {
                    name: logical.clone(),
                    outcome: if pa.is_some() {
                        Outcome::MissingInB
                    } else {
                        Outcome::MissingInA
                    },
                    path_a: pa,
                    path_b: pb,
                },
            }
        })
        .collect();
    files.extend(errors);
    Ok(Report {
        dir_a: a.to_path_buf(),
        dir_b: b.to_path_buf(),
        files,
        only_in_b,
        skipped,
        notes,
    })
}

// ---------------------------------------------------------------- display --

#[cfg(test)]
mod tests {
    use super::display::fold_names;
    use super::*;

    #[test]
    fn globbing() {
        assert!(glob(b"PART_*", b"PART_0001"));
        assert!(glob(b"*.gz", b"EPART.gz"));
        assert!(glob(b"PART_00?1", b"PART_0011"));
        assert!(!glob(b"PART_00?1", b"PART_0012"));
        assert!(glob(b"DT", b"DT"));
        assert!(!glob(b"DT", b"DTX"));
    }

    #[test]
    fn folding() {
        assert_eq!(
            fold_names(&["DT", "PART_0001", "PART_0002", "PART_0003", "PART_0005"]),
            "DT PART_0001..PART_0003 (3) PART_0005"
        );
        assert_eq!(fold_names(&["A1", "A2"]), "A1 A2");
    }
}
