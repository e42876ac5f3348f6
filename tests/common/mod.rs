//! Shared helpers for the integration tests: where the golden data is, and
//! the loud skip when it is missing.
#![allow(dead_code)]

use std::path::PathBuf;

/// `$SPHYSICS_GOLDEN`, default `../shared/golden` relative to the crate.
pub fn golden_dir() -> PathBuf {
    match std::env::var_os("SPHYSICS_GOLDEN") {
        Some(p) => PathBuf::from(p),
        None => PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../shared/golden"),
    }
}

/// `../shared/fortran-vectors` next to the golden folder.
pub fn vectors_dir() -> PathBuf {
    golden_dir().join("../fortran-vectors")
}

/// Returns the folder if it exists; otherwise skips loudly (returns None), or
/// panics when `SPHYSICS_GOLDEN_REQUIRED=1`.
pub fn require(p: PathBuf) -> Option<PathBuf> {
    if p.exists() {
        return Some(p);
    }
    let msg = format!(
        "golden data not found at {} (set SPHYSICS_GOLDEN to the folder of the original's outputs)",
        p.display()
    );
    if std::env::var("SPHYSICS_GOLDEN_REQUIRED").as_deref() == Ok("1") {
        panic!("{}", msg);
    }
    eprintln!("SKIPPED: {}", msg);
    None
}

/// Read a file, transparently gunzipping `.gz`.
pub fn read_maybe_gz(p: &std::path::Path) -> Vec<u8> {
    use std::io::Read;
    let raw = std::fs::read(p).unwrap_or_else(|e| panic!("{}: {}", p.display(), e));
    if p.extension().is_some_and(|e| e == "gz") {
        let mut out = Vec::new();
        flate2::read::GzDecoder::new(&raw[..])
            .read_to_end(&mut out)
            .unwrap();
        out
    } else {
        raw
    }
}
