//! How a diff report reads: each difference, each file and the whole report as text, with runs of
//! file names folded and numbers written short.

use super::*;

/// Names with numbered runs folded: `PART_0001..PART_0030 (30)`.
pub(super) fn fold_names(names: &[&str]) -> String {
    fn split(s: &str) -> (&str, &str) {
        let d = s.len() - s.bytes().rev().take_while(u8::is_ascii_digit).count();
        (&s[..d], &s[d..])
    }
    let mut out: Vec<String> = Vec::new();
    let mut i = 0;
    while i < names.len() {
        let (pre, num) = split(names[i]);
        let mut j = i;
        if !num.is_empty() {
            while j + 1 < names.len() {
                let (p2, n2) = split(names[j + 1]);
                let (_, nj) = split(names[j]);
                let next = nj.parse::<u64>().ok().map(|v| v + 1);
                if p2 == pre && n2.len() == num.len() && n2.parse::<u64>().ok() == next {
                    j += 1;
                } else {
                    break;
                }
            }
        }
        if j - i >= 2 {
            out.push(format!("{}..{} ({})", names[i], names[j], j - i + 1));
        } else {
            out.extend(names[i..=j].iter().map(|s| s.to_string()));
        }
        i = j + 1;
    }
    out.join(" ")
}

pub(super) fn num(x: f64) -> String {
    if x.is_infinite() {
        "inf".into()
    } else {
        format!("{x:.3e}")
    }
}

pub(super) fn ulps(u: u64) -> String {
    if u == u64::MAX {
        "NaN".into()
    } else {
        u.to_string()
    }
}

/// The name a file has on disk on one side, when it is not the logical one.
pub(super) fn disk_name(p: &Option<PathBuf>, logical: &str) -> Option<String> {
    let n = p.as_ref()?.file_name()?.to_string_lossy().into_owned();
    (n != logical).then_some(n)
}

/// A difference's first differing record, both sides shown.
fn write_first(f: &mut fmt::Formatter<'_>, rec: &str, first: &FirstDiff) -> fmt::Result {
    write!(f, "  first difference: ")?;
    if rec == "line" {
        write!(f, "line {}", first.line)?;
    } else {
        write!(f, "{rec} {} (line {})", first.line, first.line)?;
    }
    match &first.field {
        Some(field) => writeln!(f, ", field {field}")?,
        None => writeln!(f)?,
    }
    let side = |s: &Option<String>| match s {
        Some(l) => format!("|{l}|"),
        None => "<end of file>".to_string(),
    };
    writeln!(f, "    A {}", side(&first.a))?;
    writeln!(f, "    B {}", side(&first.b))?;
    Ok(())
}

/// A difference's table of numeric fields: how many differ, and the
/// largest absolute, relative and ULP differences with their records.
fn write_field_table(f: &mut fmt::Formatter<'_>, fields: &[FieldStats]) -> fmt::Result {
    writeln!(
        f,
        "  {:<10} {:>8} {:>11} {:>9} {:>11} {:>9} {:>11} {:>9}",
        "field", "differ", "max abs", "at", "max rel", "at", "max ULPs", "at"
    )?;
    for s in fields {
        writeln!(
            f,
            "  {:<10} {:>8} {:>11} {:>9} {:>11} {:>9} {:>11} {:>9}",
            s.name,
            s.differ,
            num(s.max_abs),
            s.max_abs_at,
            num(s.max_rel),
            s.max_rel_at,
            ulps(s.max_ulps),
            s.max_ulps_at
        )?;
    }
    Ok(())
}

impl fmt::Display for Difference {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let rec = self.record;
        let plural = format!("{rec}s");
        if let Some(first) = &self.first {
            write_first(f, rec, first)?;
        }
        if self.lines_a == self.lines_b {
            writeln!(
                f,
                "  {} of {} {} differ",
                self.lines_differ, self.lines_a, plural
            )?;
        } else {
            writeln!(
                f,
                "  {plural}: {} in A, {} in B; {} of the {} both have differ",
                self.lines_a,
                self.lines_b,
                self.lines_differ,
                self.lines_a.min(self.lines_b)
            )?;
        }
        if !self.fields.is_empty() {
            write_field_table(f, &self.fields)?;
        }
        if self.text_fields > 0 {
            writeln!(f, "  {} non-numeric fields differ", self.text_fields)?;
        }
        if self.shape > 0 {
            writeln!(
                f,
                "  {} {plural} have a different number of fields",
                self.shape
            )?;
        }
        if self.layout_only > 0 {
            writeln!(
                f,
                "  {} {plural} differ only in spacing, number form or line end",
                self.layout_only
            )?;
        }
        if self.masked_lines > 0 {
            writeln!(
                f,
                "  ({} CPU-time lines were compared without their times)",
                self.masked_lines
            )?;
        }
        Ok(())
    }
}

impl fmt::Display for FileReport {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let mut title = self.name.clone();
        let on_disk: Vec<String> = [("A", &self.path_a), ("B", &self.path_b)]
            .iter()
            .filter_map(|(s, p)| disk_name(p, &self.name).map(|n| format!("{s}: {n}")))
            .collect();
        if !on_disk.is_empty() {
            title = format!("{title} ({})", on_disk.join(", "));
        }
        match &self.outcome {
            Outcome::Identical { masked_lines: 0 } => writeln!(f, "{title}: identical"),
            Outcome::Identical { masked_lines } => writeln!(
                f,
                "{title}: identical ({masked_lines} CPU-time lines compared without their times)"
            ),
            Outcome::Differs(d) => {
                writeln!(f, "{title}: DIFFERS")?;
                write!(f, "{d}")
            }
            Outcome::MissingInA => writeln!(f, "{title}: MISSING in A"),
            Outcome::MissingInB => writeln!(f, "{title}: MISSING in B"),
            Outcome::Error(m) => writeln!(f, "{title}: ERROR: {m}"),
        }
    }
}

impl fmt::Display for Report {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(f, "A (reference): {}", self.dir_a.display())?;
        writeln!(f, "B:             {}", self.dir_b.display())?;
        let mut identical = Vec::new();
        let (mut missing_a, mut missing_b) = (Vec::new(), Vec::new());
        let mut masked = 0;
        let (mut differ, mut errors) = (0, 0);
        for r in &self.files {
            match &r.outcome {
                Outcome::Identical { masked_lines } => {
                    identical.push(r.name.as_str());
                    masked += masked_lines;
                    continue;
                }
                Outcome::MissingInA => {
                    missing_a.push(r.name.as_str());
                    continue;
                }
                Outcome::MissingInB => {
                    missing_b.push(r.name.as_str());
                    continue;
                }
                Outcome::Differs(_) => differ += 1,
                Outcome::Error(_) => errors += 1,
            }
            writeln!(f)?;
            write!(f, "{r}")?;
        }
        let missing = missing_a.len() + missing_b.len();
        writeln!(f)?;
        for (side, v) in [("B", &missing_b), ("A", &missing_a)] {
            if !v.is_empty() {
                writeln!(f, "MISSING in {side} ({}): {}", v.len(), fold_names(v))?;
            }
        }
        if !identical.is_empty() {
            writeln!(
                f,
                "identical ({}): {}",
                identical.len(),
                fold_names(&identical)
            )?;
            if masked > 0 {
                writeln!(
                    f,
                    "  ({masked} CPU-time lines were compared without their times)"
                )?;
            }
        }
        let listed = |v: &[String]| {
            let refs: Vec<&str> = v.iter().map(String::as_str).collect();
            fold_names(&refs)
        };
        if !self.skipped.is_empty() {
            writeln!(f, "not compared: {}", listed(&self.skipped))?;
        }
        if !self.only_in_b.is_empty() {
            writeln!(f, "only in B, not compared: {}", listed(&self.only_in_b))?;
        }
        for n in &self.notes {
            writeln!(f, "note: {n}")?;
        }
        let total = self.files.len();
        if self.is_identical() {
            writeln!(f, "RESULT: IDENTICAL ({total} files compared)")
        } else {
            let bad: Vec<&str> = self.differing().map(|r| r.name.as_str()).collect();
            writeln!(
                f,
                "RESULT: DIFFERENT: {differ} of {total} files differ, {missing} missing, {errors} errors: {}",
                fold_names(&bad)
            )
        }
    }
}
