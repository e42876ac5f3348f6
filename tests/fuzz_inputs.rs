//! Property-based fuzzing of every input reader (issue 12): the case-file
//! reader of the generator, the solver's INDAT, IPART, RESTART, wedge
//! motion and paddle table (through getdata), the flume description, the
//! PROBES file and the paddle series.
//! Each valid input is mutated one way at a time (a value replaced by a
//! nasty one, a line deleted, doubled, swapped or emptied, the text cut
//! short, CRLF line ends and a byte-order mark) and the reader must return,
//! Ok or an error, without panicking. The memory limit is set low
//! (`SPHYSICS_MAX_MEMORY`) so that a mutant asking for many particles is
//! refused instead of being made; the number of cases per reader is kept
//! small enough for CI (PROPTEST_CASES raises it).

use proptest::prelude::*;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};

static COUNTER: AtomicUsize = AtomicUsize::new(0);

/// The dam break of golden/ (a case file in our own words).
const CASE: &str = include_str!("../golden/dambreak/case.txt");

/// Values no valid input holds, and some that are valid elsewhere.
const NASTY: &[&str] = &[
    "0",
    "-1",
    "1e30",
    "-1e30",
    "NaN",
    "Infinity",
    "-Infinity",
    "1e-30",
    "2147483647",
    "-2147483648",
    "99999999999999999999",
    "abc",
    "",
    "1,2,3",
    "0.5",
    "3",
    "\u{feff}1",
    "é",
    "\"",
    "[",
    "=",
];

fn cases() -> u32 {
    std::env::var("PROPTEST_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(48)
}

fn limit_memory() {
    std::env::set_var("SPHYSICS_MAX_MEMORY", "256M");
}

fn fresh_dir(tag: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!(
        "sphysics-fuzz-{}-{}-{}",
        tag,
        std::process::id(),
        COUNTER.fetch_add(1, Ordering::SeqCst)
    ));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// One mutation of `text`: `kind` picks what, `line` and `pick` where and
/// with what.
fn mutate(text: &str, kind: u8, line: usize, pick: usize) -> String {
    let mut lines: Vec<String> = text.lines().map(str::to_string).collect();
    if lines.is_empty() {
        lines.push(String::new());
    }
    let n = lines.len();
    let l = line % n;
    let nasty = NASTY[pick % NASTY.len()];
    match kind % 8 {
        0 => {
            // Replace one comma- or space-separated field of the line.
            let fields: Vec<&str> = lines[l]
                .split(|c: char| c == ',' || c.is_whitespace())
                .filter(|f| !f.is_empty())
                .collect();
            if !fields.is_empty() {
                let f = fields[(pick / NASTY.len()) % fields.len()].to_string();
                lines[l] = lines[l].replacen(&f, nasty, 1);
            }
        }
        1 => {
            lines.remove(l);
        }
        2 => {
            let dup = lines[l].clone();
            lines.insert(l, dup);
        }
        3 => {
            let joined = lines.join("\n");
            let mut cut = pick % (joined.len() + 1);
            while !joined.is_char_boundary(cut) {
                cut -= 1;
            }
            return joined[..cut].to_string();
        }
        4 => lines[l] = nasty.to_string(),
        5 => return format!("\u{feff}{}\r\n", lines.join("\r\n")),
        6 => {
            if l + 1 < n {
                lines.swap(l, l + 1);
            }
        }
        _ => lines[l].clear(),
    }
    let mut s = lines.join("\n");
    s.push('\n');
    s
}

/// A mutation (kind, line, pick).
fn mutation() -> impl Strategy<Value = (u8, usize, usize)> {
    (any::<u8>(), any::<usize>(), any::<usize>())
}

/// The dam break generated into a fresh folder (INDAT, IPART, ...).
fn generated(tag: &str) -> PathBuf {
    let d = fresh_dir(tag);
    sphysics::gen::run("case.txt", CASE, Box::new(std::io::sink()), &d).expect("the dam break");
    d
}

fn copy_case(from: &Path, to: &Path) {
    for e in std::fs::read_dir(from).unwrap() {
        let p = e.unwrap().path();
        if p.is_file() {
            std::fs::copy(&p, to.join(p.file_name().unwrap())).unwrap();
        }
    }
}

/// getdata on the folder: INDAT, IPART and the companion files read, the
/// arrays sized; nothing run.
fn read_solver_inputs(d: &Path) {
    let mut s = sphysics::solver::Sph::<f32>::new(d, Box::new(std::io::sink()));
    if s.io.open_sph().is_ok() {
        let _ = s.getdata();
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: cases(), failure_persistence: None, ..ProptestConfig::default() })]

    #[test]
    fn case_file_reader_never_panics(m in mutation()) {
        limit_memory();
        let text = mutate(CASE, m.0, m.1, m.2);
        let d = fresh_dir("gen");
        let _ = sphysics::gen::run("case.txt", &text, Box::new(std::io::sink()), &d);
        let _ = std::fs::remove_dir_all(&d);
    }

    #[test]
    fn indat_and_ipart_readers_never_panic(m in mutation(), ipart in any::<bool>()) {
        limit_memory();
        let base = generated("base");
        let d = fresh_dir("solver");
        copy_case(&base, &d);
        let name = if ipart { "IPART" } else { "INDAT" };
        let text = std::fs::read_to_string(d.join(name)).unwrap();
        std::fs::write(d.join(name), mutate(&text, m.0, m.1, m.2)).unwrap();
        read_solver_inputs(&d);
        let _ = std::fs::remove_dir_all(&d);
        let _ = std::fs::remove_dir_all(&base);
    }

    #[test]
    fn flume_and_probes_readers_never_panic(m in mutation()) {
        let flume = sphysics::flume::init_text();
        let _ = sphysics::flume::parse("flume.toml", &mutate(&flume, m.0, m.1, m.2));
        let f = sphysics::flume::parse("flume.toml", &flume).expect("the default flume");
        let probes = sphysics::flume::probes_text(&f, &sphysics::flume::geometry(&f, 0.0));
        let _ = sphysics::probes::ProbeList::parse(&mutate(&probes, m.0, m.1, m.2), "PROBES");
    }

    #[test]
    fn restart_reader_never_panics(m in mutation()) {
        limit_memory();
        let base = generated("base-restart");
        let d = fresh_dir("restart");
        copy_case(&base, &d);
        // A restart (i_restartRun = 1, INDAT line 37) from frame 1, which is
        // the initial state; RESTART mutated.
        let indat = std::fs::read_to_string(d.join("INDAT")).unwrap();
        let mut lines: Vec<&str> = indat.lines().collect();
        lines[36] = "           1";
        std::fs::write(d.join("INDAT"), lines.join("\n") + "\n").unwrap();
        std::fs::copy(d.join("IPART"), d.join("PART_0001")).unwrap();
        let restart = "       7  1.00000005E-03       1  1.00000005E-04\n";
        std::fs::write(d.join("RESTART"), mutate(restart, m.0, m.1, m.2)).unwrap();
        read_solver_inputs(&d);
        let _ = std::fs::remove_dir_all(&d);
        let _ = std::fs::remove_dir_all(&base);
    }

    #[test]
    fn wedge_and_paddle_table_readers_never_panic(m in mutation(), wedge in any::<bool>()) {
        limit_memory();
        // Our own cases with these files: the sliding wedge's measured
        // motion and a prescribed paddle table (time, x, u).
        let (name, file) = if wedge {
            ("wedge_trapezoid_dbc", "Benchmark_4_run30.txt")
        } else {
            ("paddle_file_rf", "paddle_table.dat")
        };
        let case = Path::new(env!("CARGO_MANIFEST_DIR")).join("golden").join(name);
        let d = fresh_dir(name);
        let text = std::fs::read_to_string(case.join(file)).unwrap();
        std::fs::write(d.join(file), &text).unwrap();
        let case_txt = std::fs::read_to_string(case.join("case.txt")).unwrap();
        sphysics::gen::run("case.txt", &case_txt, Box::new(std::io::sink()), &d).expect(name);
        std::fs::write(d.join(file), mutate(&text, m.0, m.1, m.2)).unwrap();
        read_solver_inputs(&d);
        let _ = std::fs::remove_dir_all(&d);
    }

    #[test]
    fn paddle_series_reader_never_panics(m in mutation(), one_column in any::<bool>()) {
        let (text, rate) = if one_column {
            ("0.0\n0.001\n0.002\n0.003\n0.002\n", Some(1000.0))
        } else {
            ("0.0 0.0\n0.001 0.001\n0.002 0.002\n0.003 0.001\n", None)
        };
        let _ = sphysics::flume::series::parse_series("paddle.txt", &mutate(text, m.0, m.1, m.2), rate);
    }
}

/// The fuzzer's find: an h coefficient of 1e-30 (line 36 of the dam break
/// replaced) sent the particle check's cell count out of range and its
/// cell offsets into an integer overflow; now the generator refuses it
/// with a message naming the grid and h.
#[test]
fn a_tiny_h_is_refused_with_a_message() {
    limit_memory();
    let text = mutate(CASE, 4, 3573681804291568784, 17276769917965306504);
    assert!(text.lines().nth(35) == Some("1e-30"), "{text}");
    let d = fresh_dir("gen-tiny-h");
    let e = sphysics::gen::run("case.txt", &text, Box::new(std::io::sink()), &d).unwrap_err();
    let _ = std::fs::remove_dir_all(&d);
    assert!(e.to_string().contains("particle check"), "{e}");
}
