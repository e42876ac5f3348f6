//! Whether the original's reference data (`../shared/golden`, or
//! `$SPHYSICS_GOLDEN`) is there, said on the terminal by `cargo test`.
//!
//! The tests that compare with it cannot mark themselves ignored at run time
//! (libtest decides that at compile time), so where the data is missing they
//! pass and print a `SKIPPED` line each (see `tests/common/mod.rs`). This
//! test has no libtest harness (`harness = false` in Cargo.toml): its own
//! output is always shown, a banner that says the summary's "passed" counts
//! include those skipped tests. With `SPHYSICS_GOLDEN_REQUIRED=1` (`.ci/run`)
//! missing data is a failure here too.

use std::path::PathBuf;

fn main() {
    let dir = match std::env::var_os("SPHYSICS_GOLDEN") {
        Some(p) => PathBuf::from(p),
        None => PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../shared/golden"),
    };
    let required = std::env::var("SPHYSICS_GOLDEN_REQUIRED").as_deref() == Ok("1");
    if dir.is_dir() {
        println!("golden data: found at {}", dir.display());
        return;
    }
    if required {
        eprintln!(
            "golden data: NOT FOUND at {} and SPHYSICS_GOLDEN_REQUIRED=1: failing",
            dir.display()
        );
        std::process::exit(1);
    }
    println!();
    println!("*** golden data NOT FOUND at {}", dir.display());
    println!("*** every test that compares with the original's outputs passed WITHOUT checking");
    println!("*** (each printed a SKIPPED line; libtest counts them as passed).");
    println!(
        "*** Set SPHYSICS_GOLDEN to the folder, or SPHYSICS_GOLDEN_REQUIRED=1 to fail instead."
    );
    println!();
}
