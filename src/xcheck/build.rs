//! Building the original from a source tree the user supplies: the
//! generator once, the solver's objects once per precision, and one link per
//! routine list. Everything lives in a cache folder outside the project
//! tree, keyed by a SHA-256 of the sources, the compiler's version and the
//! flags, so a second cross-check of the same tree builds nothing and a new
//! option mix costs one link.
//!
//! Several cross-checks may fill the same cache at once (the tests run in
//! parallel): every result is made under a private temporary name and then
//! renamed into place, so a reader sees either nothing or a whole file.

use crate::{Error, Result};
use rayon::prelude::*;
use sha2::{Digest, Sha256};
use std::path::{Path, PathBuf};
use std::process::Command;

/// The flags the reference data were made with (the generator's own
/// makefile and the `OPTIONS` the generator writes for gfortran). No
/// `-march`: other builds round differently and are no reference.
pub const FLAGS: &[&str] = &["-O3"];

/// What the user's tree must hold (below its root).
pub const GEN_DIR: &str = "source/SPHYSICSgen2D";
pub const SOLVER_DIR: &str = "source/SPHYSICS2D";

/// The precision include the generator writes into the solver's sources.
pub const PRECISION_FILE: &str = "precision_kind.2D";

/// A Fortran compiler found on this machine.
#[derive(Clone, Debug)]
pub struct Toolchain {
    /// The command (`gfortran`, or `SPHYSICS_GFORTRAN`).
    pub fc: String,
    /// The first line of `fc --version` (part of every cache key).
    pub version: String,
}

impl Toolchain {
    /// gfortran from `SPHYSICS_GFORTRAN` or the PATH; a clear error with the
    /// way to install it when there is none.
    pub fn find() -> Result<Self> {
        let fc = std::env::var("SPHYSICS_GFORTRAN").unwrap_or_else(|_| "gfortran".into());
        match Command::new(&fc).arg("--version").output() {
            Ok(o) if o.status.success() => {
                let text = String::from_utf8_lossy(&o.stdout);
                let version = text.lines().next().unwrap_or("").trim().to_string();
                Ok(Toolchain { fc, version })
            }
            Ok(o) => Err(Error::file(
                &fc,
                format!(
                    "`{fc} --version` failed ({}): the cross-check needs a working GNU Fortran",
                    o.status
                ),
            )),
            Err(e) => Err(Error::file(
                &fc,
                format!(
                    "cannot run the Fortran compiler ({e}). The cross-check builds the original \
                     with GNU Fortran: install it (Debian/Ubuntu: `apt-get install gfortran make`; \
                     Fedora: `dnf install gcc-gfortran`; macOS: `brew install gcc`) or name the \
                     compiler in SPHYSICS_GFORTRAN"
                ),
            )),
        }
    }
}

/// The cache folder: `SPHYSICS_XCHECK_CACHE`, else `$XDG_CACHE_HOME/sphysics/xcheck`,
/// else `~/.cache/sphysics/xcheck`, else one under the system's temporary folder.
pub fn default_cache() -> PathBuf {
    if let Some(d) = std::env::var_os("SPHYSICS_XCHECK_CACHE") {
        return PathBuf::from(d);
    }
    if let Some(d) = std::env::var_os("XDG_CACHE_HOME") {
        return PathBuf::from(d).join("sphysics/xcheck");
    }
    if let Some(d) = std::env::var_os("HOME") {
        return PathBuf::from(d).join(".cache/sphysics/xcheck");
    }
    std::env::temp_dir().join("sphysics-xcheck-cache")
}

/// Checks that `root` looks like an SPHysics 2D tree.
pub fn check_tree(root: &Path) -> Result<()> {
    for sub in [GEN_DIR, SOLVER_DIR] {
        if !root.join(sub).is_dir() {
            return Err(Error::file(
                root.display().to_string(),
                format!(
                    "not an SPHysics 2D source tree: it has no {sub}/ (give the folder that \
                     holds source/SPHYSICS2D and source/SPHYSICSgen2D)"
                ),
            ));
        }
    }
    Ok(())
}

/// A name no other process uses, for a result made before it is renamed.
pub fn private_name(base: &Path) -> PathBuf {
    use std::sync::atomic::{AtomicUsize, Ordering};
    static N: AtomicUsize = AtomicUsize::new(0);
    let n = N.fetch_add(1, Ordering::Relaxed);
    let mut s = base.as_os_str().to_owned();
    s.push(format!(".tmp-{}-{}", std::process::id(), n));
    PathBuf::from(s)
}

fn io(path: &Path) -> impl FnOnce(std::io::Error) -> Error + '_ {
    move |e| Error::io(path, e)
}

/// The sorted regular files of a folder (not descending).
fn files_of(dir: &Path) -> Result<Vec<PathBuf>> {
    let mut v = Vec::new();
    for e in std::fs::read_dir(dir).map_err(io(dir))? {
        let e = e.map_err(io(dir))?;
        if e.file_type().map_err(io(dir))?.is_file() {
            v.push(e.path());
        }
    }
    v.sort();
    Ok(v)
}

/// SHA-256 (hex, first 16 digits) of a tag, the toolchain, the flags and the
/// named files' names and bytes, with `extra` appended.
fn key(
    tag: &str,
    tc: &Toolchain,
    files: &[PathBuf],
    skip: &[&str],
    extra: &[u8],
) -> Result<String> {
    let mut h = Sha256::new();
    for part in [tag, &tc.fc, &tc.version, &FLAGS.join(" ")] {
        h.update(part.as_bytes());
        h.update([0]);
    }
    for f in files {
        let name = f.file_name().unwrap_or_default().to_string_lossy();
        if skip.contains(&name.as_ref()) {
            continue;
        }
        h.update(name.as_bytes());
        h.update([0]);
        let bytes = std::fs::read(f).map_err(io(f))?;
        h.update((bytes.len() as u64).to_le_bytes());
        h.update(&bytes);
    }
    h.update(extra);
    Ok(h.finalize()
        .iter()
        .take(8)
        .map(|b| format!("{b:02x}"))
        .collect())
}

/// Copies the regular files of `from` into a new folder `to`, made under a
/// private name and renamed into place (an existing `to` is kept).
fn copy_folder(from: &Path, to: &Path, replace: Option<(&str, &[u8])>) -> Result<()> {
    if to.is_dir() {
        return Ok(());
    }
    let tmp = private_name(to);
    std::fs::create_dir_all(&tmp).map_err(io(&tmp))?;
    for f in files_of(from)? {
        let dest = tmp.join(f.file_name().unwrap_or_default());
        std::fs::copy(&f, &dest).map_err(io(&f))?;
    }
    if let Some((name, bytes)) = replace {
        let dest = tmp.join(name);
        std::fs::write(&dest, bytes).map_err(io(&dest))?;
    }
    finish_dir(&tmp, to)
}

fn finish_dir(tmp: &Path, to: &Path) -> Result<()> {
    match std::fs::rename(tmp, to) {
        Ok(()) => Ok(()),
        // another process got there first: theirs is as good as ours
        Err(_) if to.is_dir() => {
            let _ = std::fs::remove_dir_all(tmp);
            Ok(())
        }
        Err(e) => Err(Error::io(to, e)),
    }
}

/// Runs the compiler in `cwd`; its error output in the error on failure.
fn compile(tc: &Toolchain, cwd: &Path, args: &[&std::ffi::OsStr], what: &str) -> Result<()> {
    let out = Command::new(&tc.fc)
        .args(FLAGS)
        .args(args)
        .current_dir(cwd)
        .output()
        .map_err(|e| Error::file(&tc.fc, format!("cannot run the compiler: {e}")))?;
    if out.status.success() {
        return Ok(());
    }
    let err = String::from_utf8_lossy(&out.stderr);
    let tail: Vec<&str> = err.lines().rev().take(12).collect();
    let tail: Vec<&str> = tail.into_iter().rev().collect();
    Err(Error::file(
        cwd.display().to_string(),
        format!(
            "{} failed building {what} ({}):\n{}",
            tc.fc,
            out.status,
            tail.join("\n")
        ),
    ))
}

/// Makes `target` by running `make(tmp)` on a private name, then renaming.
fn make_file(target: &Path, make: impl FnOnce(&Path) -> Result<()>) -> Result<()> {
    if target.is_file() {
        return Ok(());
    }
    let tmp = private_name(target);
    let r = make(&tmp);
    if r.is_err() {
        let _ = std::fs::remove_file(&tmp);
        return r;
    }
    std::fs::rename(&tmp, target).map_err(io(target))
}

/// The original's generator, built (or found in the cache) from `root`.
pub fn generator(tc: &Toolchain, root: &Path, cache: &Path) -> Result<PathBuf> {
    let src = root.join(GEN_DIR);
    let files = files_of(&src)?;
    let dir = cache.join(format!("gen-{}", key("gen", tc, &files, &[], b"")?));
    let exe = dir.join("SPHYSICSgen_2D");
    if exe.is_file() {
        return Ok(exe);
    }
    copy_folder(&src, &dir.join("src"), None)?;
    let srcdir = dir.join("src");
    let mut objects = Vec::new();
    for f in files_of(&srcdir)? {
        if f.extension().is_some_and(|e| e == "f") {
            let stem = f
                .file_stem()
                .unwrap_or_default()
                .to_string_lossy()
                .into_owned();
            let obj = srcdir.join(format!("{stem}.o"));
            make_file(&obj, |tmp| {
                compile(
                    tc,
                    &srcdir,
                    &["-c".as_ref(), "-o".as_ref(), tmp.as_os_str(), f.as_os_str()],
                    &stem,
                )
            })?;
            objects.push(obj);
        }
    }
    if objects.is_empty() {
        return Err(Error::file(
            src.display().to_string(),
            "holds no Fortran source (*.f) of the generator",
        ));
    }
    make_file(&exe, |tmp| {
        let mut args: Vec<&std::ffi::OsStr> = vec!["-o".as_ref(), tmp.as_os_str()];
        args.extend(objects.iter().map(|o| o.as_os_str()));
        compile(tc, &srcdir, &args, "SPHYSICSgen_2D")
    })?;
    Ok(exe)
}

/// The solver's sources for one precision choice, with their objects.
pub struct SolverSources {
    tc: Toolchain,
    dir: PathBuf,
}

impl SolverSources {
    /// The solver's sources of `root` with the precision include the
    /// generator wrote (`precision`), in the cache.
    pub fn new(tc: &Toolchain, root: &Path, cache: &Path, precision: &[u8]) -> Result<Self> {
        let src = root.join(SOLVER_DIR);
        let files = files_of(&src)?;
        let k = key("solver", tc, &files, &[PRECISION_FILE], precision)?;
        let dir = cache.join(format!("solver-{k}"));
        copy_folder(&src, &dir.join("src"), Some((PRECISION_FILE, precision)))?;
        std::fs::create_dir_all(dir.join("obj")).map_err(io(&dir))?;
        Ok(SolverSources {
            tc: tc.clone(),
            dir,
        })
    }

    /// The executable linked from `routines` (in that order, as the
    /// generated makefile lists them); objects compiled where missing.
    pub fn link(&self, routines: &[String]) -> Result<PathBuf> {
        let src = self.dir.join("src");
        let objects: Vec<PathBuf> = routines
            .par_iter()
            .map(|r| {
                let source = src.join(format!("{r}.f"));
                if !source.is_file() {
                    return Err(Error::file(
                        source.display().to_string(),
                        format!("the generated makefile names routine {r}, which the tree does not have"),
                    ));
                }
                let obj = self.dir.join("obj").join(format!("{r}.o"));
                make_file(&obj, |tmp| {
                    compile(
                        &self.tc,
                        &src,
                        &["-c".as_ref(), "-o".as_ref(), tmp.as_os_str(), source.as_os_str()],
                        r,
                    )
                })?;
                Ok(obj)
            })
            .collect::<Result<_>>()?;
        let mut h = Sha256::new();
        for r in routines {
            h.update(r.as_bytes());
            h.update([0]);
        }
        let k: String = h
            .finalize()
            .iter()
            .take(8)
            .map(|b| format!("{b:02x}"))
            .collect();
        let bin = self.dir.join(format!("bin-{k}"));
        std::fs::create_dir_all(&bin).map_err(io(&bin))?;
        let exe = bin.join("SPHYSICS_2D");
        make_file(&exe, |tmp| {
            let mut args: Vec<&std::ffi::OsStr> = vec!["-o".as_ref(), tmp.as_os_str()];
            args.extend(objects.iter().map(|o| o.as_os_str()));
            compile(&self.tc, &src, &args, "SPHYSICS_2D")
        })?;
        Ok(exe)
    }
}

/// The routine list of a generated makefile: the names of its `objects=`
/// variable (continued over lines ending in a backslash), `.o` removed, in
/// order.
pub fn routines_of_makefile(text: &str) -> Option<Vec<String>> {
    let mut lines = text.lines();
    let first = lines
        .by_ref()
        .find(|l| l.trim_start().starts_with("objects"))?;
    let mut body = first.split_once('=')?.1.to_string();
    let mut cont = first.trim_end().ends_with('\\');
    while cont {
        let Some(l) = lines.next() else { break };
        body.push(' ');
        body.push_str(l);
        cont = l.trim_end().ends_with('\\');
    }
    let names: Vec<String> = body
        .split(|c: char| c.is_whitespace() || c == '\\')
        .filter_map(|t| t.strip_suffix(".o"))
        .map(str::to_string)
        .collect();
    (!names.is_empty()).then_some(names)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn makefile_routines_in_order_over_continued_lines() {
        let mak = "FC=gfortran\nOPTIONS= -O3\nobjects=a_2D.o b_2D.o \\\n\tc_2D.o\\\n\td_2D.o \n#\nx: $(objects)\n";
        assert_eq!(
            routines_of_makefile(mak).unwrap(),
            ["a_2D", "b_2D", "c_2D", "d_2D"]
        );
        assert!(routines_of_makefile("FC=gfortran\n").is_none());
    }
}
