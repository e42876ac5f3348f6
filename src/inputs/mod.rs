//! The table of input values: every value the generator's case file and the
//! solver's INDAT and IPART carry, with the range it must lie in, and the one
//! check that applies it.
//!
//! The readers call [`Seen::record`] with each value as they read it (the
//! case file by its prompt, INDAT by its name, IPART by its column); the
//! table says which rule applies and, for values only some cases use, under
//! which earlier answer ([`When`]). So a rule is written once, here, and
//! `docs/inputs.md` is this table printed ([`markdown`]; a test keeps the two
//! the same).
//!
//! The rules refuse only what no case can mean: an option outside the
//! original's list, a count or period below its least sensible value, a
//! length, density or time that is not positive, any number that is not
//! finite (a 5000-digit number reads as Infinity). Values the original
//! accepts and runs sensibly stay accepted. Relations between values that a
//! range cannot say (a fluid block inside its tank, a slope the geometry can
//! hold) are [`Rule::Checked`]: the table names the routine that checks them.

mod table;

pub use table::TABLE;

use crate::fortran::Slot;

/// The files whose values the table covers.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum File {
    /// The generator's case file (stdin of `sphysicsgen2d`), keyed by prompt.
    CaseFile,
    /// The solver's INDAT, keyed by the Fortran name of each record.
    Indat,
    /// The solver's IPART (and the frames a restart reads), keyed by column.
    Ipart,
    /// The gate file, keyed by the Fortran name.
    Gate,
    /// The wavemaker file, keyed by the Fortran name.
    Wavemaker,
    /// The prescribed paddle motion table the wavemaker file names.
    PaddleTable,
    /// Tsunami_Landslide.txt and the wedge's measured motion.
    Wedge,
    /// The floating-body file (Floating_Bodies.txt).
    FloatingBodies,
    /// The frame restart's record (RESTART), keyed by field.
    Restart,
    /// The probes' description (PROBES, TOML), keyed by key.
    Probes,
}

/// Every file, in the order the docs list them.
pub const FILES: [File; 10] = [
    File::CaseFile,
    File::Indat,
    File::Ipart,
    File::Gate,
    File::Wavemaker,
    File::PaddleTable,
    File::Wedge,
    File::FloatingBodies,
    File::Restart,
    File::Probes,
];

impl File {
    /// The name used in the docs.
    pub fn title(self) -> &'static str {
        match self {
            File::CaseFile => "case file (sphysicsgen2d)",
            File::Indat => "INDAT (sphysics2d)",
            File::Ipart => "IPART (sphysics2d)",
            File::Gate => "gate (sphysics2d)",
            File::Wavemaker => "wavemaker (sphysics2d)",
            File::PaddleTable => "the prescribed paddle motion (sphysics2d)",
            File::Wedge => "Tsunami_Landslide.txt and Benchmark_4_run30.txt (sphysics2d)",
            File::FloatingBodies => "Floating_Bodies.txt (sphysics2d)",
            File::Restart => "RESTART (sphysics2d, i_restartRun 1 or 3)",
            File::Probes => "PROBES (sphysics2d, gauges and transducers)",
        }
    }
}

/// The range a value must lie in.
#[derive(Clone, Copy, Debug)]
pub enum Rule {
    /// Any finite number.
    Finite,
    /// 0 (no) or 1 (yes).
    Flag,
    /// One of the listed integers; the text names them.
    OneOf(&'static [i32], &'static str),
    /// An integer at least this.
    AtLeast(i32),
    /// A finite number above 0.
    Positive,
    /// A finite number at or above 0.
    NonNegative,
    /// A finite number in [lo, hi].
    Within(f64, f64),
    /// A finite number in (lo, hi].
    Above(f64, f64),
    /// Larger than the value of the named entry (read before it).
    MoreThan(&'static str),
    /// Larger than the value of the same name read before it (a time
    /// series); the first is any finite number.
    Increasing,
    /// A finite number; its relation to other values is checked by the
    /// routine named.
    Checked(&'static str),
}

impl Rule {
    /// Whether `v` satisfies the rule (`seen` gives earlier values).
    fn holds(self, v: f64, name: &str, seen: &Seen) -> bool {
        let int = v.fract() == 0.0;
        match self {
            Rule::Finite | Rule::Checked(_) => v.is_finite(),
            Rule::Flag => v == 0.0 || v == 1.0,
            Rule::OneOf(list, _) => int && list.iter().any(|&k| k as f64 == v),
            Rule::AtLeast(n) => int && v >= n as f64,
            Rule::Positive => v.is_finite() && v > 0.0,
            Rule::NonNegative => v.is_finite() && v >= 0.0,
            Rule::Within(lo, hi) => (lo..=hi).contains(&v),
            Rule::Above(lo, hi) => v > lo && v <= hi,
            Rule::MoreThan(other) => {
                v.is_finite() && seen.get(other).map(|o| v > o).unwrap_or(true)
            }
            Rule::Increasing => v.is_finite() && seen.get(name).map(|o| v > o).unwrap_or(true),
        }
    }

    /// What the rule asks, as the end of "it must be ...".
    pub fn describe(self) -> String {
        match self {
            Rule::Finite => "a finite number".into(),
            Rule::Flag => "0 (no) or 1 (yes)".into(),
            Rule::OneOf(_, names) => names.into(),
            Rule::AtLeast(n) => format!("an integer of at least {}", n),
            Rule::Positive => "positive".into(),
            Rule::NonNegative => "zero or positive".into(),
            Rule::Within(lo, hi) => format!("between {} and {}", lo, hi),
            Rule::Above(lo, hi) => format!("above {} and at most {}", lo, hi),
            Rule::MoreThan(other) => format!("larger than {}", other),
            Rule::Increasing => "larger than the one before".into(),
            Rule::Checked(by) => format!("a finite number (the rest: {})", by),
        }
    }

    /// A value that breaks the rule, for the tests that try every entry;
    /// `None` where only other values decide.
    pub fn counterexample(self) -> Option<f64> {
        Some(match self {
            Rule::Finite | Rule::Checked(_) => f64::NAN,
            Rule::Flag => 2.0,
            Rule::OneOf(list, _) => (list.iter().max().copied().unwrap_or(0) + 3) as f64,
            Rule::AtLeast(n) => (n - 1) as f64,
            Rule::Positive | Rule::NonNegative => -1.0,
            Rule::Within(_, hi) | Rule::Above(_, hi) => hi + 1.0,
            Rule::MoreThan(_) | Rule::Increasing => return None,
        })
    }
}

/// The earlier answer a rule depends on: it applies only where the named
/// value (of the same file, read before) is or is not the given integer.
#[derive(Clone, Copy, Debug)]
pub enum When {
    Always,
    Is(&'static str, i32),
    IsNot(&'static str, i32),
}

impl When {
    fn applies(self, seen: &Seen) -> bool {
        match self {
            When::Always => true,
            When::Is(n, k) => seen.get(n) == Some(k as f64),
            When::IsNot(n, k) => seen.get(n).is_some_and(|v| v != k as f64),
        }
    }

    fn describe(self) -> String {
        match self {
            When::Always => String::new(),
            When::Is(n, k) => format!("{} = {}", n, k),
            When::IsNot(n, k) => format!("{} not {}", n, k),
        }
    }
}

/// One value of one file.
#[derive(Clone, Copy, Debug)]
pub struct Input {
    pub file: File,
    /// The case-file prompt (`{}` stands for any text), INDAT's record name
    /// or IPART's column name.
    pub key: &'static str,
    /// Which value of the record (0 for the first).
    pub slot: usize,
    /// The Fortran name.
    pub name: &'static str,
    /// The words of the messages ("the wall viscosity").
    pub what: &'static str,
    pub rule: Rule,
    pub when: When,
    /// Why the rule, or what the value means, for the messages and docs.
    pub hint: &'static str,
    /// A value breaking the rule is only warned about: the original runs
    /// it, and golden cases hold such values.
    pub warn_only: bool,
}

impl Input {
    /// Whether the entry is about `key` (a prompt with `{}` matches any
    /// text in its place).
    fn matches(&self, file: File, key: &str) -> bool {
        if self.file != file {
            return false;
        }
        match self.key.split_once("{}") {
            None => self.key == key,
            Some((pre, post)) => {
                key.len() >= pre.len() + post.len() && key.starts_with(pre) && key.ends_with(post)
            }
        }
    }

    /// `Err` with the message where `v` breaks the rule in a case the rule
    /// applies to (`seen` gives the earlier values).
    pub fn check(&self, v: f64, seen: &Seen) -> Result<(), String> {
        if self.when.applies(seen) && !self.rule.holds(v, self.name, seen) {
            Err(self.message(v))
        } else {
            Ok(())
        }
    }

    /// The message for a value that breaks the entry's rule.
    pub fn message(&self, v: f64) -> String {
        let shown = crate::fortran::listread::excerpt(&shown(v));
        let mut s = match self.rule {
            Rule::OneOf(..) => format!(
                "{} = {} is not a valid option (expected {})",
                self.what,
                shown,
                self.rule.describe()
            ),
            _ => format!(
                "{} = {}: it must be {}",
                self.what,
                shown,
                self.rule.describe()
            ),
        };
        if let When::Is(..) | When::IsNot(..) = self.when {
            s.push_str(&format!(" where {}", self.when.describe()));
        }
        if !self.hint.is_empty() {
            s.push_str(&format!(" ({})", self.hint));
        }
        s
    }
}

/// The entries about value `slot` of record `key` of `file`.
pub fn entries(file: File, key: &str, slot: usize) -> impl Iterator<Item = &'static Input> + '_ {
    TABLE
        .iter()
        .filter(move |e| e.slot == slot && e.matches(file, key))
}

/// The rules for one value with no earlier values to depend on (a record
/// of its own, as RESTART's fields and PROBES' keys): `Err` with the
/// message of the first it breaks.
pub fn check_one(file: File, key: &str, v: f64) -> Result<(), String> {
    let seen = Seen::default();
    entries(file, key, 0).try_for_each(|e| e.check(v, &seen))
}

/// A list-directed read of `r` whose values are then checked against the
/// table (`file` and the record's name `what`): the error names `r`'s file
/// and line.
pub fn read(
    r: &mut crate::fortran::ListReader,
    seen: &mut Seen,
    file: File,
    slots: &mut [Slot],
    what: &str,
) -> crate::Result<()> {
    r.read(slots, what)?;
    let line = r.line();
    seen.record_slots(file, what, slots, line)
        .map_err(|m| crate::Error::at(r.name(), line, m))
}

/// A list-directed reader whose every read is checked against the table
/// ([`read`]): the readers of the solver's moving-object files read through
/// it as through the [`crate::fortran::ListReader`] it wraps.
pub struct Reader {
    /// The file's reader.
    pub r: crate::fortran::ListReader,
    /// The values read so far.
    pub seen: Seen,
    file: File,
}

impl Reader {
    /// `r`, whose records are those of `file` in the table.
    pub fn new(r: crate::fortran::ListReader, file: File) -> Self {
        Reader {
            r,
            seen: Seen::default(),
            file,
        }
    }

    /// One list-directed read of the record named `what`, checked.
    pub fn read(&mut self, slots: &mut [Slot], what: &str) -> crate::Result<()> {
        read(&mut self.r, &mut self.seen, self.file, slots, what)
    }

    /// The line of the last record read.
    pub fn line(&self) -> usize {
        self.r.line()
    }
}

/// A number as the messages show it: integers without a fraction.
fn shown(v: f64) -> String {
    if v.is_finite() && v.fract() == 0.0 && v.abs() < 1e15 {
        format!("{}", v as i64)
    } else {
        format!("{}", v as f32)
    }
}

/// The values of one file read so far, by Fortran name (the latest for a
/// name read more than once), and the checks of the table against them.
#[derive(Default, Debug, Clone)]
pub struct Seen {
    values: Vec<(&'static str, f64)>,
    /// Every entry a reader applied, in order, with the line it was read on
    /// (for the tests that try each).
    pub trace: Vec<(&'static Input, usize)>,
    /// Values read that the table has no entry for (a test keeps it empty).
    pub unknown: Vec<(String, usize)>,
    /// The line and message of each value that broke a warn-only rule.
    pub warnings: Vec<(usize, String)>,
}

impl Seen {
    /// The latest value recorded under `name`.
    pub fn get(&self, name: &str) -> Option<f64> {
        self.values
            .iter()
            .rev()
            .find(|(n, _)| *n == name)
            .map(|&(_, v)| v)
    }

    /// Record value `slot` of the record `key` of `file`, read on `line`,
    /// and check it: `Err` with the message of the first rule it breaks.
    pub fn record(
        &mut self,
        file: File,
        key: &str,
        slot: usize,
        v: f64,
        line: usize,
    ) -> Result<(), String> {
        // Checked against the values before it (a time must be later than
        // the one before), then recorded.
        let mut found = None;
        for e in entries(file, key, slot) {
            found.get_or_insert(e);
            if e.when.applies(self) {
                self.trace.push((e, line));
            }
            match e.check(v, self) {
                Err(m) if e.warn_only => self.warnings.push((line, m)),
                r => r?,
            }
        }
        match found {
            Some(e) => self.values.push((e.name, v)),
            None => self.unknown.push((key.to_string(), slot)),
        }
        Ok(())
    }

    /// [`Seen::record`] for every numeric slot of a list-directed read.
    pub fn record_slots(
        &mut self,
        file: File,
        key: &str,
        slots: &[Slot],
        line: usize,
    ) -> Result<(), String> {
        for (k, s) in slots.iter().enumerate() {
            let v = match s {
                Slot::I(v) => **v as f64,
                Slot::R4(v) => **v as f64,
                Slot::R8(v) => **v,
                Slot::S(_) => continue,
            };
            self.record(file, key, k, v, line)?;
        }
        Ok(())
    }

    /// Forget every value (a new run of the reader).
    pub fn clear(&mut self) {
        self.values.clear();
        self.trace.clear();
        self.unknown.clear();
        self.warnings.clear();
    }
}

/// The table as Markdown: one section per file, a row per value.
pub fn markdown() -> String {
    let mut s = String::from(
        "# The input values and their ranges\n\n\
         Every value the generator's case file and the solver's input files carry, with the \
         range it must lie in. A value outside its range is refused with the file, the line and \
         the value, and nothing is written. This page is printed from the table in \
         `src/inputs/table.rs`, the one place the checks come from (`tests/inputs.rs` keeps it \
         current: `SPHYSICS_UPDATE_DOCS=1 cargo test --test inputs` writes it again).\n\n\
         Where a column \"where\" names an earlier answer, the rule applies only to cases that \
         answer so (the value is not used otherwise). \"Checked\" values are finite numbers whose \
         relation to other values is checked by the routine named.\n",
    );
    for file in FILES {
        s.push_str(&format!("\n## {}\n\n", file.title()));
        s.push_str("| read as | value | Fortran name | must be | where | note |\n");
        s.push_str("|---|---|---|---|---|---|\n");
        for e in TABLE.iter().filter(|e| e.file == file) {
            let key = if file == File::CaseFile {
                format!("`{}` ({})", e.key.replace('|', "\\|"), e.slot + 1)
            } else {
                format!("`{}`", e.key)
            };
            let must = if e.warn_only {
                format!("{} (else a warning)", e.rule.describe())
            } else {
                e.rule.describe()
            };
            s.push_str(&format!(
                "| {} | {} | `{}` | {} | {} | {} |\n",
                key,
                e.what,
                e.name,
                must,
                e.when.describe(),
                e.hint
            ));
        }
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_counterexample_breaks_its_rule() {
        let seen = Seen::default();
        for e in TABLE.iter() {
            if let Some(v) = e.rule.counterexample() {
                assert!(!e.rule.holds(v, e.name, &seen), "{:?}", e);
            }
        }
    }

    #[test]
    fn a_rule_applies_only_where_its_condition_holds() {
        let mut seen = Seen::default();
        // INDAT: a fixed step of 0 is refused, with a variable one it is only the first guess
        seen.record(File::Indat, "ivar_dt", 0, 1.0, 29).unwrap();
        assert!(seen.record(File::Indat, "dt", 0, 0.0, 30).is_ok());
        seen.record(File::Indat, "ivar_dt", 0, 0.0, 29).unwrap();
        let e = seen.record(File::Indat, "dt", 0, 0.0, 30).unwrap_err();
        assert!(e.contains("dt = 0") && e.contains("ivar_dt = 0"), "{}", e);
    }

    #[test]
    fn prompts_with_a_placeholder_match_any_text_there() {
        let mut seen = Seen::default();
        let e = seen
            .record(
                File::CaseFile,
                "Add obstacle inside the beach (1=y)",
                0,
                3.0,
                4,
            )
            .unwrap_err();
        assert!(
            e.contains("= 3") && e.contains("0 (no) or 1 (yes)"),
            "{}",
            e
        );
    }

    #[test]
    fn every_entry_has_a_name_and_words() {
        for e in TABLE.iter() {
            assert!(
                !e.name.is_empty() && !e.what.is_empty() && !e.key.is_empty(),
                "{:?}",
                e
            );
        }
    }
}
