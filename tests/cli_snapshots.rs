//! Snapshots (insta) of the command-line interface: --help of `sphysics`, its
//! subcommands and the drop-in binaries, and the messages and exit codes of
//! usage errors and of a missing or non-case folder. Review changes with
//! `cargo insta review` or by reading the `.snap.new` files insta writes in
//! tests/snapshots/. Needs no ../shared.

mod common;

use std::path::Path;
use std::process::Command;

/// Runs a binary in `dir`; returns "exit N" then stdout and stderr.
fn run(bin: &str, args: &[&str], dir: &Path) -> String {
    let out = Command::new(bin)
        .args(args)
        .current_dir(dir)
        .env_remove("SPHYSICS_THREADS")
        .output()
        .expect("run the binary");
    format!(
        "exit {}\n--- stdout\n{}--- stderr\n{}",
        out.status.code().map_or("signal".into(), |c| c.to_string()),
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    )
}

const SPHYSICS: &str = env!("CARGO_BIN_EXE_sphysics");
const SPHYSICS2D: &str = env!("CARGO_BIN_EXE_sphysics2d");
const GEN2D: &str = env!("CARGO_BIN_EXE_sphysicsgen2d");
const DIFF: &str = env!("CARGO_BIN_EXE_sphysics-diff");

#[test]
fn help_texts() {
    let d = common::fresh_dir("cli-help");
    insta::assert_snapshot!("sphysics_help", run(SPHYSICS, &["--help"], &d));
    for sub in ["gen", "run", "diff", "vtu", "plot"] {
        insta::assert_snapshot!(
            format!("sphysics_{sub}_help"),
            run(SPHYSICS, &[sub, "--help"], &d)
        );
    }
    insta::assert_snapshot!("sphysics2d_help", run(SPHYSICS2D, &["--help"], &d));
    insta::assert_snapshot!("sphysicsgen2d_help", run(GEN2D, &["--help"], &d));
    common::cleanup(&d);
}

#[test]
fn versions() {
    let d = common::fresh_dir("cli-version");
    let v = env!("CARGO_PKG_VERSION");
    for (bin, name) in [
        (SPHYSICS, "sphysics"),
        (SPHYSICS2D, "sphysics2d"),
        (GEN2D, "sphysicsgen2d"),
        (DIFF, "sphysics-diff"),
    ] {
        assert_eq!(
            run(bin, &["--version"], &d),
            format!("exit 0\n--- stdout\n{name} {v}\n--- stderr\n"),
            "{name}"
        );
    }
    common::cleanup(&d);
}

#[test]
fn usage_errors() {
    let d = common::fresh_dir("cli-usage");
    std::fs::create_dir(d.join("A")).unwrap();
    std::fs::create_dir(d.join("B")).unwrap();
    insta::assert_snapshot!("sphysics2d_two_folders", run(SPHYSICS2D, &["A", "B"], &d));
    insta::assert_snapshot!(
        "sphysics2d_bad_precision",
        run(SPHYSICS2D, &["--precision", "16"], &d)
    );
    insta::assert_snapshot!(
        "sphysicsgen2d_unknown_flag",
        run(GEN2D, &["--frobnicate"], &d)
    );
    insta::assert_snapshot!(
        "sphysics_unknown_subcommand",
        run(SPHYSICS, &["simulate"], &d)
    );
    insta::assert_snapshot!("sphysics_vtu_no_folder", run(SPHYSICS, &["vtu"], &d));
    insta::assert_snapshot!(
        "sphysics_plot_bad_color",
        run(SPHYSICS, &["plot", "A", "--color", "purple"], &d)
    );
    insta::assert_snapshot!(
        "sphysics_diff_one_folder",
        run(SPHYSICS, &["diff", "A"], &d)
    );
    common::cleanup(&d);
}

#[test]
fn not_a_case_folder() {
    let d = common::fresh_dir("cli-nocase");
    std::fs::create_dir(d.join("empty")).unwrap();
    insta::assert_snapshot!(
        "run_missing_folder",
        run(SPHYSICS, &["run", "no_such_case"], &d)
    );
    insta::assert_snapshot!(
        "run_folder_without_indat",
        run(SPHYSICS, &["run", "empty"], &d)
    );
    insta::assert_snapshot!(
        "sphysics2d_folder_without_indat",
        run(SPHYSICS2D, &["empty"], &d)
    );
    insta::assert_snapshot!(
        "vtu_folder_without_indat",
        run(SPHYSICS, &["vtu", "empty"], &d)
    );
    insta::assert_snapshot!(
        "plot_missing_folder",
        run(SPHYSICS, &["plot", "no_such_case"], &d)
    );
    common::cleanup(&d);
}
