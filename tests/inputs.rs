//! The table of input values (`src/inputs`): every rule it holds is enforced
//! where the golden cases read the value, the docs print the table as it
//! is, and the classes of nonsense the reliability issue listed are refused
//! (or, where the original's own example files hold them, warned about).

mod common;

use sphysics::inputs::{self, File, Input, Seen};
use std::io::{Read, Write};
use std::path::Path;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// The golden cases whose case files and INDATs the tests walk.
const CASES: [u32; 7] = [1, 2, 3, 4, 6, 7, 8];

/// `docs/inputs.md` is the table printed; `SPHYSICS_UPDATE_DOCS=1` writes it.
#[test]
fn the_docs_print_the_table_as_it_is() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("docs/inputs.md");
    let want = inputs::markdown();
    if std::env::var("SPHYSICS_UPDATE_DOCS").as_deref() == Ok("1") {
        std::fs::write(&path, &want).unwrap();
    }
    let got = std::fs::read_to_string(&path).unwrap_or_default();
    assert!(
        got == want,
        "docs/inputs.md is not the table of src/inputs/table.rs: run \
         SPHYSICS_UPDATE_DOCS=1 cargo test --test inputs"
    );
}

/// `text` with the value `slot` (0-based) of its 1-based line `line`
/// replaced by `new`: values are the leading tokens, separated by blanks or
/// a comma; the comment after them and the line end are kept.
fn replace_value(text: &str, line: usize, slot: usize, new: &str) -> String {
    let mut out = String::new();
    for (k, l) in text.split_inclusive('\n').enumerate() {
        if k + 1 != line {
            out.push_str(l);
            continue;
        }
        let b = l.as_bytes();
        let (mut i, mut n) = (0, 0);
        loop {
            while i < b.len() && (b[i] == b' ' || b[i] == b'\t' || b[i] == b',') {
                i += 1;
            }
            let start = i;
            while i < b.len() && !matches!(b[i], b' ' | b'\t' | b',' | b'\r' | b'\n') {
                i += 1;
            }
            assert!(i > start, "line {} has no value {}: {:?}", line, slot, l);
            if n == slot {
                out.push_str(&l[..start]);
                out.push_str(new);
                out.push_str(&l[i..]);
                break;
            }
            n += 1;
        }
    }
    out
}

/// A number as a case file or INDAT writes it.
fn token(v: f64) -> String {
    if v.is_nan() {
        "NaN".into()
    } else {
        format!("{}", v)
    }
}

/// Run `cmd` with `stdin`; kill it after `limit` (a check that did not fire
/// lets the whole case run). Returns (exit code, stderr).
fn run_limited(mut cmd: Command, stdin: &str, limit: Duration) -> (Option<i32>, String) {
    let mut child = cmd
        .stdin(Stdio::piped())
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .expect("start the program");
    let _ = child.stdin.take().unwrap().write_all(stdin.as_bytes());
    let t0 = Instant::now();
    let code = loop {
        if let Some(s) = child.try_wait().unwrap() {
            break s.code();
        }
        if t0.elapsed() > limit {
            let _ = child.kill();
            let _ = child.wait();
            break None;
        }
        std::thread::sleep(Duration::from_millis(20));
    };
    let mut err = String::new();
    let _ = child.stderr.take().unwrap().read_to_string(&mut err);
    (code, err)
}

/// The entries with a counterexample, each with the first (case, line) a
/// golden case read it on, in table order.
fn tried(traces: &[(u32, Vec<(&'static Input, usize)>)]) -> Vec<(&'static Input, u32, usize)> {
    let mut out: Vec<(&'static Input, u32, usize)> = Vec::new();
    for (case, trace) in traces {
        for &(e, line) in trace {
            if e.rule.counterexample().is_some()
                && !e.warn_only
                && !out.iter().any(|(o, _, _)| std::ptr::eq(*o, e))
            {
                out.push((e, *case, line));
            }
        }
    }
    out
}

/// Every case-file rule the golden cases meet: the value replaced by one
/// that breaks it (its counterexample) is refused naming the line and the
/// value, and every prompt the generator reads has an entry in the table.
#[test]
fn every_case_file_rule_is_enforced_where_the_golden_cases_read_it() {
    let mut traces = Vec::new();
    let mut texts = Vec::new();
    for n in CASES {
        let Some(dir) = common::golden_case(n) else {
            return;
        };
        let text =
            String::from_utf8_lossy(&std::fs::read(dir.join("case.txt")).unwrap()).into_owned();
        let mut g = sphysics::gen::Gen::new("<stdin>", &text, Box::new(std::io::sink()), &dir);
        g.main_program()
            .unwrap_or_else(|e| panic!("case {}: {}", n, e));
        assert!(
            g.seen.unknown.is_empty(),
            "case {}: prompts missing from the table of input values: {:?}",
            n,
            g.seen.unknown
        );
        traces.push((n, g.seen.trace.clone()));
        texts.push((n, dir, text));
    }
    let tried = tried(&traces);
    assert!(
        tried.len() >= 40,
        "only {} case-file rules met",
        tried.len()
    );
    eprintln!("{} case-file rules tried", tried.len());
    for (e, case, line) in tried {
        let (_, dir, text) = texts.iter().find(|(n, _, _)| *n == case).unwrap();
        let bad = token(e.rule.counterexample().unwrap());
        let mutant = replace_value(text, line, e.slot, &bad);
        let d = common::fresh_dir("inputs-case");
        for p in common::case_inputs(dir) {
            std::fs::copy(&p, d.join(p.file_name().unwrap())).unwrap();
        }
        let mut cmd = Command::new(env!("CARGO_BIN_EXE_sphysicsgen2d"));
        cmd.current_dir(&d);
        let (code, err) = run_limited(cmd, &mutant, Duration::from_secs(60));
        let what = format!(
            "case {} line {} {} = {} ({:?})",
            case, line, e.name, bad, e.rule
        );
        assert_eq!(code, Some(1), "{}: not refused; stderr:\n{}", what, err);
        assert!(
            err.contains(&format!("<stdin>:{}:", line)) && err.contains(e.what),
            "{}: the message must name the line and {:?}:\n{}",
            what,
            e.what,
            err
        );
        assert!(!d.join("IPART").exists(), "{}: IPART written", what);
        common::cleanup(&d);
    }
}

/// Every INDAT rule the golden cases meet, the same way: the solver refuses
/// the broken value naming INDAT's line and the value, before it runs.
#[test]
fn every_indat_rule_is_enforced_where_the_golden_cases_read_it() {
    let mut traces = Vec::new();
    let mut dirs = Vec::new();
    for n in CASES {
        let Some(dir) = common::golden_case(n) else {
            return;
        };
        let gen = dir.join("gen");
        let mut s = sphysics::solver::Sph::<f32>::new(gen.clone(), Box::new(std::io::sink()));
        // Only INDAT's part matters here; the rest may fail at f32.
        let _ = s.getdata();
        assert!(
            s.indat_seen.unknown.is_empty(),
            "{:?}",
            s.indat_seen.unknown
        );
        assert!(s.indat_seen.trace.len() >= 47, "case {}: INDAT not read", n);
        traces.push((n, s.indat_seen.trace.clone()));
        dirs.push((n, dir));
    }
    let tried = tried(&traces);
    assert!(tried.len() >= 40, "only {} INDAT rules met", tried.len());
    eprintln!("{} INDAT rules tried", tried.len());
    for (e, case, line) in tried {
        let (_, dir) = dirs.iter().find(|(n, _)| *n == case).unwrap();
        let d = gen_folder(dir, "inputs-indat");
        let text = std::fs::read_to_string(d.join("INDAT")).unwrap();
        let bad = token(e.rule.counterexample().unwrap());
        std::fs::write(d.join("INDAT"), replace_value(&text, line, 0, &bad)).unwrap();
        let mut cmd = Command::new(env!("CARGO_BIN_EXE_sphysics2d"));
        cmd.current_dir(&d).arg("-q");
        let (code, err) = run_limited(cmd, "", Duration::from_secs(30));
        let what = format!("case {} INDAT:{} {} = {}", case, line, e.name, bad);
        assert_eq!(code, Some(1), "{}: not refused; stderr:\n{}", what, err);
        assert!(
            err.contains(&format!("INDAT:{}:", line)) && err.contains(e.what),
            "{}: the message must name the line and {:?}:\n{}",
            what,
            e.what,
            err
        );
        common::cleanup(&d);
    }
}

/// A golden case's generated folder (the original's files) in a fresh one,
/// with the case's extra inputs and the PRECISION record the solver reads
/// (from the case file's last answer: 1 single, 2 double).
fn gen_folder(dir: &Path, tag: &str) -> std::path::PathBuf {
    let d = common::fresh_dir(tag);
    for f in std::fs::read_dir(dir.join("gen")).unwrap() {
        let p = f.unwrap().path();
        if p.is_file() {
            std::fs::copy(&p, d.join(p.file_name().unwrap())).unwrap();
        }
    }
    for p in common::case_inputs(dir) {
        std::fs::copy(&p, d.join(p.file_name().unwrap())).unwrap();
    }
    let case = std::fs::read_to_string(dir.join("case.txt")).unwrap();
    let last = case.lines().rev().find(|l| !l.trim().is_empty()).unwrap();
    let kind = if last.trim_start().starts_with('2') {
        8
    } else {
        4
    };
    std::fs::write(
        d.join(sphysics::gen::input::PRECISION_FILE),
        sphysics::gen::input::precision_record(kind) + "\n",
    )
    .unwrap();
    d
}

/// golden case 1's generated folder in a fresh one, for the solver's files.
fn case1_folder(tag: &str) -> Option<std::path::PathBuf> {
    Some(gen_folder(&common::golden_case(1)?, tag))
}

/// The solver on `d`, killed after 30 s: (exit code, stderr).
fn solve(d: &Path) -> (Option<i32>, String) {
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_sphysics2d"));
    cmd.current_dir(d).arg("-q");
    run_limited(cmd, "", Duration::from_secs(30))
}

/// IPART: a mass of 0, or a record of six columns (its mass reads as 0),
/// is refused naming the record.
#[test]
fn ipart_mass_of_zero_or_a_six_column_record_is_refused() {
    for (tag, cut) in [("mass0", false), ("six", true)] {
        let Some(d) = case1_folder(tag) else { return };
        let text = std::fs::read_to_string(d.join("IPART")).unwrap();
        let mut lines: Vec<String> = text.lines().map(String::from).collect();
        let l = &mut lines[900];
        *l = if cut {
            l[..96].to_string()
        } else {
            format!("{}{:16.8E}", &l[..96], 0.0)
        };
        std::fs::write(d.join("IPART"), lines.join("\n") + "\n").unwrap();
        let (code, err) = solve(&d);
        assert_eq!(code, Some(1), "{}: {}", tag, err);
        assert!(
            err.contains("IPART:901:") && err.contains("mass = 0"),
            "{}: {}",
            tag,
            err
        );
        common::cleanup(&d);
    }
}

/// A yes/no answer other than 0 or 1, a box of length 0 and a number too
/// large for any real (5000 digits, read as Infinity) are refused on their
/// line.
#[test]
fn flags_zero_lengths_and_huge_numbers_in_the_case_file_are_refused() {
    let Some(dir) = common::golden_case(1) else {
        return;
    };
    let text = String::from_utf8_lossy(&std::fs::read(dir.join("case.txt")).unwrap()).into_owned();
    let huge = "9".repeat(5000);
    for (line, slot, v, needles) in [
        (
            21,
            0,
            "2",
            &["<stdin>:21:", "add a wall = 2", "0 (no) or 1 (yes)"][..],
        ),
        (
            17,
            0,
            "0",
            &["<stdin>:17:", "box length LX = 0", "positive"][..],
        ),
        (
            17,
            1,
            huge.as_str(),
            &["<stdin>:17:", "box height LZ = inf"][..],
        ),
        (
            29,
            1,
            "9",
            &["<stdin>:29:", "ZMax = 9", "inside the tank"][..],
        ),
    ] {
        let d = common::fresh_dir("inputs-flags");
        let mut cmd = Command::new(env!("CARGO_BIN_EXE_sphysicsgen2d"));
        cmd.current_dir(&d);
        let (code, err) = run_limited(
            cmd,
            &replace_value(&text, line, slot, v),
            Duration::from_secs(60),
        );
        assert_eq!(code, Some(1), "line {} = {}: {}", line, v.len(), err);
        for n in needles {
            assert!(err.contains(n), "line {}: {:?} not in\n{}", line, n, err);
        }
        common::cleanup(&d);
    }
}

/// The moving-object files: a wedge with -1 measurements and a floating
/// body of negative mass are refused with their file and line; a prescribed
/// paddle table whose times go back (golden case 7's own file does, after
/// 20 s) runs as the original runs it, with a warning.
#[test]
fn moving_object_files_are_checked_against_the_table() {
    let mut seen = Seen::default();
    let e = seen.record(File::Wedge, "i_RBend", 0, -1.0, 1).unwrap_err();
    assert!(e.contains("i_RBend = -1"), "{}", e);
    let mut seen = Seen::default();
    let e = seen
        .record(File::FloatingBodies, "bigMass", 0, -5.0, 4)
        .unwrap_err();
    assert!(
        e.contains("bigMass = -5") && e.contains("positive"),
        "{}",
        e
    );
    let mut seen = Seen::default();
    let row = "time_paddle,x_paddle,u_paddle (prescribed paddle motion)";
    seen.record(File::PaddleTable, row, 0, 20.0, 401).unwrap();
    seen.record(File::PaddleTable, row, 0, 0.4, 402).unwrap();
    assert_eq!(seen.warnings.len(), 1, "{:?}", seen.warnings);
    assert_eq!(seen.warnings[0].0, 402);
    // and through the solver: the wedge file of golden case 4
    let Some(dir) = common::golden_case(4) else {
        return;
    };
    let d = gen_folder(&dir, "inputs-wedge");
    let w = std::fs::read_to_string(dir.join("Benchmark_4_run30.txt")).unwrap();
    std::fs::write(
        d.join("Benchmark_4_run30.txt"),
        replace_value(&w, 1, 0, "-1"),
    )
    .unwrap();
    let (code, err) = solve(&d);
    assert_eq!(code, Some(1), "{}", err);
    assert!(
        err.contains("Benchmark_4_run30.txt:1:") && err.contains("i_RBend = -1"),
        "{}",
        err
    );
    common::cleanup(&d);
}

/// RESTART's fields and PROBES' values come from the table too: a negative
/// frame number is refused, a PROBES rate of 0 or a negative face diameter
/// is refused on its line with the table's words.
#[test]
fn restart_fields_and_probes_values_are_checked_against_the_table() {
    let e = inputs::check_one(File::Restart, "ngrab", -1.0).unwrap_err();
    assert!(
        e.contains("ngrab = -1") && e.contains("at least 0"),
        "{}",
        e
    );
    assert!(inputs::check_one(File::Restart, "time", -0.5).is_ok());
    let e = sphysics::probes::ProbeList::parse("rate = 0\n", "PROBES").unwrap_err();
    assert_eq!(e.line, Some(1), "{}", e);
    assert!(e.message.contains("rate = 0: it must be positive"), "{}", e);
    let text =
        "[[transducer]]\nname = \"P\"\nx = 0\nz = 0.1\ndiameter = -0.01\nnormal = [1.0, 0.0]\n";
    let e = sphysics::probes::ProbeList::parse(text, "PROBES").unwrap_err();
    assert_eq!(e.line, Some(5), "{}", e);
    assert!(
        e.message
            .contains("diameter = -0.01: it must be zero or positive"),
        "{}",
        e
    );
}
