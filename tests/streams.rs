//! Closed pipes and full streams (issue 27): every binary leaves a closed
//! stdout pipe silently with status 141 (128 + SIGPIPE), reports a full
//! stdout on stderr with status 1, and keeps its own status when stderr is
//! full; never a panic (101). No golden data needed.

use std::io::{BufRead, BufReader};
use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};

const DIFF: &str = env!("CARGO_BIN_EXE_sphysics-diff");
const SPH: &str = env!("CARGO_BIN_EXE_sphysics");
const GEN: &str = env!("CARGO_BIN_EXE_sphysicsgen2d");
const SOLVER: &str = env!("CARGO_BIN_EXE_sphysics2d");

fn scratch(name: &str) -> PathBuf {
    let d = PathBuf::from(env!("CARGO_TARGET_TMPDIR"))
        .join("streams")
        .join(name);
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// Two folders whose report is long (every file of A differs from B's),
/// well over a pipe's 64 KiB buffer.
fn differing_folders(name: &str) -> (PathBuf, PathBuf) {
    let d = scratch(name);
    let (a, b) = (d.join("A"), d.join("B"));
    std::fs::create_dir_all(&a).unwrap();
    std::fs::create_dir_all(&b).unwrap();
    for i in 0..3000 {
        let n = format!("file_with_a_long_name_{i:05}.txt");
        std::fs::write(a.join(&n), "1 2 3\n").unwrap();
        std::fs::write(b.join(&n), "1 2 4\n").unwrap();
    }
    (a, b)
}

/// The commands that print to stdout, one per binary and output path
/// (`dir`: the test's own folder, tests run in parallel).
fn printers(dir: &Path) -> Vec<(&'static str, Vec<String>)> {
    let (a, b) = differing_folders(&format!(
        "{}-diff",
        dir.file_name().unwrap().to_string_lossy()
    ));
    let s = |p: &Path| p.display().to_string();
    vec![
        ("sphysics-diff", vec![DIFF.into(), s(&a), s(&b)]),
        ("sphysics-diff --help", vec![DIFF.into(), "--help".into()]),
        (
            "sphysics diff",
            vec![SPH.into(), "diff".into(), s(&a), s(&b)],
        ),
        ("sphysics --help", vec![SPH.into(), "--help".into()]),
        (
            "sphysics2d --version",
            vec![SOLVER.into(), "--version".into()],
        ),
        ("sphysicsgen2d --help", vec![GEN.into(), "--help".into()]),
        (
            "sphysics paddle regular",
            [
                SPH, "paddle", "regular", "--height", "0.1", "--period", "2", "--depth", "0.5",
            ]
            .iter()
            .map(|s| s.to_string())
            .collect(),
        ),
        (
            "sphysics flume init",
            vec![
                SPH.into(),
                "flume".into(),
                "init".into(),
                s(&dir.join("FLUME.toml")),
            ],
        ),
    ]
}

fn assert_no_panic(what: &str, o: &Output) {
    let e = String::from_utf8_lossy(&o.stderr);
    assert!(!e.contains("panicked"), "{what}: {e}");
    assert_ne!(o.status.code(), Some(101), "{what}: {e}");
}

fn dev_full() -> Option<std::fs::File> {
    let f = std::fs::OpenOptions::new()
        .write(true)
        .open("/dev/full")
        .ok();
    if f.is_none() {
        eprintln!("skipped: no /dev/full");
    }
    f
}

/// The reading end closed before the program starts: its first write fails
/// with EPIPE, whatever the timing.
#[test]
fn closed_stdout_pipe_exits_141_silently() {
    let d = scratch("closed");
    for (what, argv) in printers(&d) {
        let _ = std::fs::remove_file(d.join("FLUME.toml"));
        let (r, w) = std::io::pipe().unwrap();
        drop(r);
        let o = Command::new(&argv[0])
            .args(&argv[1..])
            .current_dir(&d)
            .stdout(w)
            .stderr(Stdio::piped())
            .output()
            .unwrap();
        assert_no_panic(what, &o);
        assert_eq!(o.status.code(), Some(141), "{what}");
        assert!(o.stderr.is_empty(), "{what}: {:?}", o.stderr);
    }
}

/// `sphysics-diff A B | head -2`: the reader takes two lines and goes.
#[test]
fn diff_into_head_two_exits_141() {
    let (a, b) = differing_folders("head");
    let mut c = Command::new(DIFF)
        .arg(&a)
        .arg(&b)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    {
        let mut r = BufReader::new(c.stdout.take().unwrap());
        let mut line = String::new();
        for _ in 0..2 {
            line.clear();
            assert!(r.read_line(&mut line).unwrap() > 0);
        }
    }
    let o = c.wait_with_output().unwrap();
    assert_no_panic("diff | head -2", &o);
    assert_eq!(o.status.code(), Some(141));
}

#[test]
fn full_stdout_is_reported_with_status_1() {
    let d = scratch("full");
    for (what, argv) in printers(&d) {
        let _ = std::fs::remove_file(d.join("FLUME.toml"));
        let Some(full) = dev_full() else { return };
        let o = Command::new(&argv[0])
            .args(&argv[1..])
            .current_dir(&d)
            .stdout(full)
            .stderr(Stdio::piped())
            .output()
            .unwrap();
        assert_no_panic(what, &o);
        assert_eq!(o.status.code(), Some(1), "{what}");
        let e = String::from_utf8_lossy(&o.stderr);
        assert!(
            e.contains("cannot write to standard output") && e.contains("No space left"),
            "{what}: {e}"
        );
    }
}

/// A usage error, an unreadable folder and a missing case with stderr on
/// /dev/full or closed: each program's own status, no panic.
#[test]
fn errors_with_full_or_closed_stderr_keep_their_status() {
    let d = scratch("stderr");
    let cases: Vec<(&str, Vec<&str>, i32)> = vec![
        ("sphysics-diff usage", vec![DIFF, "--no-such-option"], 2),
        ("sphysics-diff no args", vec![DIFF], 2),
        (
            "sphysics-diff missing",
            vec![DIFF, "nonexistent-a", "nonexistent-b"],
            2,
        ),
        ("sphysics usage", vec![SPH, "--no-such-option"], 2),
        ("sphysics paddle usage", vec![SPH, "paddle", "regular"], 2),
        ("sphysics2d usage", vec![SOLVER, "--no-such-option"], 2),
        ("sphysics2d no case", vec![SOLVER], 1),
        ("sphysicsgen2d usage", vec![GEN, "--no-such-option"], 2),
        (
            "sphysicsgen2d bad case",
            vec![GEN, "nonexistent-case.txt"],
            1,
        ),
    ];
    for (what, argv, code) in cases {
        let Some(full) = dev_full() else { return };
        let o = Command::new(argv[0])
            .args(&argv[1..])
            .current_dir(&d)
            .stdin(Stdio::null())
            .stdout(Stdio::piped())
            .stderr(full)
            .output()
            .unwrap();
        assert_eq!(o.status.code(), Some(code), "{what} (stderr /dev/full)");
        let o = Command::new("sh")
            .arg("-c")
            .arg("\"$@\" 2>&-")
            .arg("sh")
            .args(&argv)
            .current_dir(&d)
            .stdin(Stdio::null())
            .output()
            .unwrap();
        assert_eq!(o.status.code(), Some(code), "{what} (stderr closed)");
    }
}
