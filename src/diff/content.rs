//! Comparison of two files' contents, line by line and field by field.

use super::number::{self, Num};
use super::{Difference, FieldStats, FirstDiff, Outcome};

/// The names of the `(7e16.8)` columns of IPART, PART_*, EPART, DETPART_*.
const PARTICLE_FIELDS: &[&str] = &["x", "z", "u", "w", "rho", "p", "mass"];
/// ENERGY: time, then kinetic, potential and thermal energy of the fluid and
/// of the boundary.
const ENERGY_FIELDS: &[&str] = &[
    "time", "Ek_fluid", "Ep_fluid", "Et_fluid", "Ek_bound", "Ep_bound", "Et_bound",
];
const DT_FIELDS: &[&str] = &["time", "dt_1", "dt_2", "dt_new"];
const RESTART_FIELDS: &[&str] = &["itime", "time", "ngrab", "dt"];
const VORT_FIELDS: &[&str] = &["vorticity"];

/// What a file's lines hold, as far as the report cares.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Layout {
    /// What one line is called in the report ("particle" or "line").
    pub record: &'static str,
    /// Column names; columns beyond them are called `col N`.
    pub fields: &'static [&'static str],
    /// Lines are `e16.8` records: cut them every 16 characters rather than at
    /// blanks, so that a field of asterisks stays one field.
    pub fixed16: bool,
    /// A log whose CPU-time lines are masked (see [`mask_cpu_time`]).
    pub log: bool,
}

fn is_frame(name: &str, prefix: &str) -> bool {
    name.strip_prefix(prefix)
        .is_some_and(|d| !d.is_empty() && d.bytes().all(|c| c.is_ascii_digit()))
}

/// The layout of a file, chosen by its name with any `.gz` removed.
pub(crate) fn layout_for(name: &str) -> Layout {
    let plain = |fields| Layout {
        record: "line",
        fields,
        fixed16: false,
        log: false,
    };
    if name == "IPART" || name == "EPART" || is_frame(name, "PART_") || is_frame(name, "DETPART_") {
        Layout {
            record: "particle",
            fields: PARTICLE_FIELDS,
            fixed16: true,
            log: false,
        }
    } else if is_frame(name, "VORT_") {
        Layout {
            record: "particle",
            fields: VORT_FIELDS,
            fixed16: true,
            log: false,
        }
    } else if name == "ENERGY" {
        Layout {
            fixed16: true,
            ..plain(ENERGY_FIELDS)
        }
    } else if name == "DT" {
        plain(DT_FIELDS)
    } else if name == "RESTART" {
        plain(RESTART_FIELDS)
    } else if name == "sph.out" || name.ends_with(".stdout") {
        Layout {
            log: true,
            ..plain(&[])
        }
    } else {
        plain(&[])
    }
}

/// The labels of the lines that report CPU time: SPHYSICS_2D ends sph.out and
/// its screen output with `time_begin`, `time_end` and `Time of operation
/// was`, and SPHYSICSgen_2D reports `Generated np = .. particles in .. seconds`.
const CPU_TIME_LABELS: &[&str] = &[
    "time_begin",
    "time_end",
    "Time of operation was",
    "Generated np =",
];

/// The masked form of a CPU-time line, or `None` for any other line.
///
/// A line is a CPU-time line when, leading blanks removed, it starts with one
/// of [`CPU_TIME_LABELS`] and, trailing blanks removed, it ends with
/// `seconds` preceded by blanks and a number. That number and the blanks
/// around it become ` <cpu-time> `; the label, anything between it and the
/// number (such as the particle count) and the line end are kept, so they are
/// still compared. List-directed output pads F and E forms differently, hence
/// the blanks go too.
pub(crate) fn mask_cpu_time(line: &[u8]) -> Option<Vec<u8>> {
    let s = std::str::from_utf8(line).ok()?;
    let body = s.trim_end_matches(['\n', '\r']);
    let ending = &s[body.len()..];
    let t = body.trim_start();
    if !CPU_TIME_LABELS.iter().any(|l| t.starts_with(l)) {
        return None;
    }
    let before = body.trim_end().strip_suffix("seconds")?;
    let before_num = before.trim_end();
    if before_num.len() == before.len() {
        return None;
    }
    let start = before_num.rfind([' ', '\t']).map_or(0, |i| i + 1);
    number::parse(&before_num[start..])?;
    let head = before_num[..start].trim_end();
    Some(format!("{head} <cpu-time> seconds{ending}").into_bytes())
}

/// The fields of one line (line end removed).
fn tokens(line: &str, fixed16: bool) -> Vec<&str> {
    let body = line.trim_end_matches(['\n', '\r']);
    if fixed16 && !body.is_empty() && body.len().is_multiple_of(16) && body.is_ascii() {
        (0..body.len() / 16)
            .map(|k| body[16 * k..16 * (k + 1)].trim())
            .collect()
    } else {
        body.split_whitespace().collect()
    }
}

fn field_name(layout: &Layout, j: usize) -> String {
    layout
        .fields
        .get(j)
        .map_or_else(|| format!("col {}", j + 1), |s| s.to_string())
}

/// A line for the report: line end removed, control characters escaped.
fn show(line: &[u8]) -> String {
    let s = String::from_utf8_lossy(line);
    let (body, note) = match s.strip_suffix('\n') {
        Some(b) => (b, ""),
        None => (&s[..], " <no newline at end>"),
    };
    let mut out: String = body.escape_debug().collect();
    // escape_debug also escapes quotes, which gfortran's output never needs.
    out = out.replace("\\\"", "\"").replace("\\'", "'");
    out + note
}

impl FieldStats {
    fn new(name: String) -> Self {
        FieldStats {
            name,
            differ: 0,
            max_abs: 0.0,
            max_abs_at: 0,
            max_rel: 0.0,
            max_rel_at: 0,
            max_ulps: 0,
            max_ulps_at: 0,
        }
    }

    fn add(&mut self, rec: usize, a: Num, b: Num) {
        self.differ += 1;
        let abs = number::abs_diff(a.f64, b.f64);
        let rel = number::rel_diff(a.f64, b.f64);
        let ulps = number::ulps(a.f32, b.f32);
        if self.max_abs_at == 0 || abs > self.max_abs {
            (self.max_abs, self.max_abs_at) = (abs, rec);
        }
        if self.max_rel_at == 0 || rel > self.max_rel {
            (self.max_rel, self.max_rel_at) = (rel, rec);
        }
        if self.max_ulps_at == 0 || ulps > self.max_ulps {
            (self.max_ulps, self.max_ulps_at) = (ulps, rec);
        }
    }
}

/// compare_bytes for one differing record: its fields token by token (the
/// numbers into their field's statistics, other tokens counted), or its
/// shape when the counts differ; the first differing field.
fn compare_fields(
    d: &mut Difference,
    stats: &mut Vec<Option<FieldStats>>,
    (tx, ty): (&[&str], &[&str]),
    rec: usize,
    layout: &Layout,
) -> Option<usize> {
    let mut first_field = None;
    if tx.len() != ty.len() {
        d.shape += 1;
        return None;
    }
    let mut any = false;
    for (j, (p, q)) in tx.iter().zip(ty).enumerate() {
        if p == q {
            continue;
        }
        any = true;
        first_field.get_or_insert(j);
        match (number::parse(p), number::parse(q)) {
            (Some(na), Some(nb)) => {
                if stats.len() <= j {
                    stats.resize_with(j + 1, || None);
                }
                stats[j]
                    .get_or_insert_with(|| FieldStats::new(field_name(layout, j)))
                    .add(rec, na, nb);
            }
            _ => d.text_fields += 1,
        }
    }
    if !any {
        d.layout_only += 1;
    }
    first_field
}

/// Compares two contents (already decompressed) laid out as `layout` says;
/// `mask` turns on the CPU-time masking for logs.
pub(crate) fn compare_bytes(a: &[u8], b: &[u8], layout: &Layout, mask: bool) -> Outcome {
    if a == b {
        return Outcome::Identical { masked_lines: 0 };
    }
    let split = |x: &[u8]| -> Vec<Vec<u8>> {
        x.split_inclusive(|&c| c == b'\n')
            .map(<[u8]>::to_vec)
            .collect()
    };
    let (mut la, mut lb) = (split(a), split(b));
    let mut masked_lines = 0;
    if mask && layout.log {
        for l in la.iter_mut() {
            if let Some(m) = mask_cpu_time(l) {
                *l = m;
                masked_lines += 1;
            }
        }
        for l in lb.iter_mut() {
            if let Some(m) = mask_cpu_time(l) {
                *l = m;
            }
        }
        if la == lb {
            return Outcome::Identical { masked_lines };
        }
    }

    let mut d = Difference {
        record: layout.record,
        lines_a: la.len(),
        lines_b: lb.len(),
        lines_differ: 0,
        first: None,
        fields: Vec::new(),
        text_fields: 0,
        shape: 0,
        layout_only: 0,
        masked_lines,
    };
    let mut stats: Vec<Option<FieldStats>> = Vec::new();
    for (i, (x, y)) in la.iter().zip(&lb).enumerate() {
        if x == y {
            continue;
        }
        let rec = i + 1;
        d.lines_differ += 1;
        let (sx, sy) = (String::from_utf8_lossy(x), String::from_utf8_lossy(y));
        let (tx, ty) = (tokens(&sx, layout.fixed16), tokens(&sy, layout.fixed16));
        let first_field = compare_fields(&mut d, &mut stats, (&tx, &ty), rec, layout);
        if d.first.is_none() {
            d.first = Some(FirstDiff {
                line: rec,
                a: Some(show(x)),
                b: Some(show(y)),
                field: first_field.map(|j| field_name(layout, j)),
            });
        }
    }
    if d.first.is_none() {
        // The common lines agree: one file goes on where the other ends.
        let n = la.len().min(lb.len());
        d.first = Some(FirstDiff {
            line: n + 1,
            a: la.get(n).map(|l| show(l)),
            b: lb.get(n).map(|l| show(l)),
            field: None,
        });
    }
    d.fields = stats.into_iter().flatten().collect();
    Outcome::Differs(Box::new(d))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn masks_cpu_lines_only() {
        let m = |s: &str| mask_cpu_time(s.as_bytes()).map(|v| String::from_utf8(v).unwrap());
        assert_eq!(
            m(" time_end   1.62058806     seconds\n").as_deref(),
            Some(" time_end <cpu-time> seconds\n")
        );
        assert_eq!(
            m(" time_end  0.858967006     seconds\n"),
            m(" time_end   296.647156     seconds\n")
        );
        assert_eq!(
            m(" Time of operation was   1.61952102     seconds\r\n").as_deref(),
            Some(" Time of operation was <cpu-time> seconds\r\n")
        );
        assert_eq!(
            m("Generated np =       5123 particles in   0.00 seconds\n").as_deref(),
            Some("Generated np =       5123 particles in <cpu-time> seconds\n")
        );
        assert_eq!(
            m(" time, dt     4.37973486E-03   1.67359685E-04   ok\n"),
            None
        );
        assert_eq!(m(" time_end seconds\n"), None);
        assert_eq!(m(" PART_0001\n"), None);
    }

    #[test]
    fn layouts() {
        assert_eq!(layout_for("PART_0012").record, "particle");
        assert_eq!(layout_for("DETPART_0001").fields.len(), 7);
        assert_eq!(layout_for("PART_").record, "line");
        assert_eq!(layout_for("PART_00a1").record, "line");
        assert!(layout_for("run.stdout").log);
        assert!(!layout_for("ENERGY").log);
    }

    fn differs(a: &str, b: &str, name: &str) -> Box<Difference> {
        match compare_bytes(a.as_bytes(), b.as_bytes(), &layout_for(name), true) {
            Outcome::Differs(d) => d,
            o => panic!("{o:?}"),
        }
    }

    #[test]
    fn kinds_of_difference() {
        let d = differs(" 1 2\n 3 4\n", " 1 2\r\n 3 4\n", "x");
        assert_eq!((d.lines_differ, d.layout_only), (1, 1));
        assert!(d.fields.is_empty());

        let d = differs(" 1 2\n", " 1 2\n 3 4\n", "x");
        let first = d.first.unwrap();
        assert_eq!(
            (first.line, first.a, first.b),
            (2, None, Some(" 3 4".into()))
        );
        assert_eq!((d.lines_a, d.lines_b, d.lines_differ), (1, 2, 0));

        let d = differs(" 1 ok 3\n 5\n", " 1 no 2\n 5 6\n", "x");
        assert_eq!((d.text_fields, d.shape, d.lines_differ), (1, 1, 2));
        assert_eq!(d.first.unwrap().field.as_deref(), Some("col 2"));
        assert_eq!(d.fields.len(), 1);
        assert_eq!(
            (d.fields[0].name.as_str(), d.fields[0].max_abs),
            ("col 3", 1.0)
        );

        let d = differs(" 1.0\n", " 1.0", "x");
        assert!(d.first.unwrap().b.unwrap().ends_with("<no newline at end>"));

        // Masking only applies to logs.
        let log = " time_end   1.5     seconds\n";
        let other = " time_end   2.5     seconds\n";
        assert!(matches!(
            compare_bytes(
                log.as_bytes(),
                other.as_bytes(),
                &layout_for("sph.out"),
                true
            ),
            Outcome::Identical { masked_lines: 1 }
        ));
        assert_eq!(differs(log, other, "DT").lines_differ, 1);
    }

    #[test]
    fn fixed_width_keeps_overflow_fields() {
        let l = format!("{:>16}{}{:>16}\n", "0.1E+01", "*".repeat(16), "-0.2E+01");
        assert_eq!(
            tokens(&l, true),
            vec!["0.1E+01", "****************", "-0.2E+01"]
        );
    }
}
