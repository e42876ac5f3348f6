//! Memory estimates made before the solver allocates, so that one bad
//! value (a particle at x = 1e7, np = 2e9) stops with a message naming it
//! instead of asking the system for any amount of memory and being killed.
//!
//! The limit is the smallest of
//! - `SPHYSICS_MAX_MEMORY` (`--max-memory`): bytes, or a number with K, M,
//!   G or T;
//! - the memory the system reports available (MemAvailable in
//!   /proc/meminfo, where there is one);
//! - the process's address-space limit (`ulimit -v`, RLIMIT_AS) less what
//!   it already maps (VmSize): past it every allocation fails, and the
//!   Rust allocator aborts;
//! - its cgroup's memory limit less the cgroup's usage: cgroup v2's
//!   memory.max and memory.current, or v1's memory.limit_in_bytes and
//!   memory.usage_in_bytes, in the cgroup /proc/self/cgroup names (or at
//!   the top of the hierarchy, as a container sees its own). Past it the
//!   kernel kills the process. `SPHYSICS_CGROUP_DIR` names another folder
//!   holding those files (for tests, or a hierarchy mounted elsewhere).
//!
//! Without any of them, nothing is checked. A run that fits allocates
//! exactly what it did before.

use crate::error::{Error, Result};
use std::io::Write;

/// Bytes the particle arrays take per particle (about 90 arrays of 4 or 8
/// bytes; a generous round figure, only compared against the limit).
pub const BYTES_PER_PARTICLE: u64 = 1024;

/// Bytes one cell of the grid takes (two particle lists and a count).
pub const BYTES_PER_CELL: u64 = 2 * 24 + 4;

/// A size as people read it: 16.0 GB, 512 MB.
pub fn human(bytes: u64) -> String {
    let b = bytes as f64;
    if b >= 1e12 {
        format!("{:.1} TB", b / 1e12)
    } else if b >= 1e9 {
        format!("{:.1} GB", b / 1e9)
    } else if b >= 1e6 {
        format!("{:.0} MB", b / 1e6)
    } else {
        format!("{:.0} kB", b / 1e3)
    }
}

/// `4G`, `512M`, `1000000`: bytes.
pub fn parse_size(s: &str) -> Option<u64> {
    let s = s.trim();
    let (num, mult) = match s.chars().last()?.to_ascii_uppercase() {
        'K' => (&s[..s.len() - 1], 1e3),
        'M' => (&s[..s.len() - 1], 1e6),
        'G' => (&s[..s.len() - 1], 1e9),
        'T' => (&s[..s.len() - 1], 1e12),
        _ => (s, 1.0),
    };
    let v: f64 = num.trim().parse().ok()?;
    (v.is_finite() && v > 0.0).then_some((v * mult) as u64)
}

/// The limit in force, with where it comes from.
pub fn limit() -> Result<Option<(u64, &'static str)>> {
    let mut best: Option<(u64, &'static str)> = None;
    if let Ok(s) = std::env::var("SPHYSICS_MAX_MEMORY") {
        let v = parse_size(&s).ok_or_else(|| {
            Error::file(
                "--max-memory",
                format!(
                    "'{}' is not a size (bytes, or a number with K, M, G or T)",
                    crate::fortran::listread::excerpt(&s)
                ),
            )
        })?;
        best = Some((v, "the --max-memory limit"));
    }
    let avail = std::fs::read_to_string("/proc/meminfo")
        .ok()
        .and_then(|m| kib_field(&m, "MemAvailable:"));
    for (v, whose) in [
        (avail, "the memory available"),
        (
            address_space_left(),
            "what the address-space limit (ulimit -v) leaves",
        ),
        (cgroup_left(), "what the cgroup's memory limit leaves"),
    ] {
        if let Some(a) = v {
            if best.is_none_or(|(b, _)| a < b) {
                best = Some((a, whose));
            }
        }
    }
    Ok(best)
}

/// A `Name:   N kB` field of /proc/meminfo or /proc/self/status, in bytes.
fn kib_field(text: &str, name: &str) -> Option<u64> {
    text.lines()
        .find(|l| l.starts_with(name))
        .and_then(|l| l.split_whitespace().nth(1))
        .and_then(|k| k.parse::<u64>().ok())
        .map(|k| k.saturating_mul(1024))
}

/// RLIMIT_AS (soft) less the address space already mapped; None when
/// there is no limit (or no way to read it).
fn address_space_left() -> Option<u64> {
    #[cfg(all(target_os = "linux", target_pointer_width = "64"))]
    {
        #[repr(C)]
        struct RLimit {
            cur: u64,
            max: u64,
        }
        extern "C" {
            fn getrlimit(resource: i32, rlim: *mut RLimit) -> i32;
        }
        /// Linux's RLIMIT_AS (the same number on every architecture).
        const RLIMIT_AS: i32 = 9;
        let mut r = RLimit { cur: 0, max: 0 };
        // SAFETY: getrlimit writes one struct rlimit (two 64-bit rlim_t on
        // 64-bit Linux) into `r` and reads nothing else.
        if unsafe { getrlimit(RLIMIT_AS, &mut r) } != 0 || r.cur == u64::MAX {
            return None;
        }
        let mapped = std::fs::read_to_string("/proc/self/status")
            .ok()
            .and_then(|s| kib_field(&s, "VmSize:"))
            .unwrap_or(0);
        Some(r.cur.saturating_sub(mapped))
    }
    #[cfg(not(all(target_os = "linux", target_pointer_width = "64")))]
    {
        None
    }
}

/// The cgroup's memory limit less its usage; None without a limit.
fn cgroup_left() -> Option<u64> {
    let read = |p: &std::path::Path| std::fs::read_to_string(p).ok();
    let num = |s: Option<String>| s.and_then(|t| t.trim().parse::<u64>().ok());
    // (folder, limit file, usage file): v2 first, then v1.
    let mut places: Vec<(std::path::PathBuf, &str, &str)> = Vec::new();
    let v2 = ("memory.max", "memory.current");
    let v1 = ("memory.limit_in_bytes", "memory.usage_in_bytes");
    if let Ok(d) = std::env::var("SPHYSICS_CGROUP_DIR") {
        let d = std::path::PathBuf::from(d);
        places.push((d.clone(), v2.0, v2.1));
        places.push((d, v1.0, v1.1));
    } else {
        let root = std::path::Path::new("/sys/fs/cgroup");
        for l in read(std::path::Path::new("/proc/self/cgroup"))
            .unwrap_or_default()
            .lines()
        {
            // `0::/path` (v2) or `4:memory:/path` (v1)
            let mut f = l.splitn(3, ':');
            let (_, ctl, path) = (f.next(), f.next(), f.next());
            let path = path.unwrap_or("").trim_start_matches('/');
            match ctl {
                Some("") => places.push((root.join(path), v2.0, v2.1)),
                Some(c) if c.split(',').any(|c| c == "memory") => {
                    places.push((root.join("memory").join(path), v1.0, v1.1))
                }
                _ => {}
            }
        }
        places.push((root.to_path_buf(), v2.0, v2.1));
        places.push((root.join("memory"), v1.0, v1.1));
    }
    let mut best: Option<u64> = None;
    for (dir, lim, used) in places {
        // "max" (v2) and v1's huge page-rounded i64::MAX mean no limit.
        let Some(l) = num(read(&dir.join(lim))) else {
            continue;
        };
        if l >= 1 << 60 {
            continue;
        }
        let left = l.saturating_sub(num(read(&dir.join(used))).unwrap_or(0));
        best = Some(best.map_or(left, |b| b.min(left)));
    }
    best
}

/// Error if `bytes` is above the limit; `what` says what asks for it.
pub fn check(file: &str, line: Option<usize>, bytes: u64, what: &str) -> Result<()> {
    if let Some((lim, whose)) = limit()? {
        if bytes > lim {
            return Err(Error {
                file: file.to_string(),
                line,
                message: format!(
                    "{} needs about {}, more than {} ({})",
                    what,
                    human(bytes),
                    whose,
                    human(lim)
                ),
                signal: None,
            });
        }
    }
    Ok(())
}

/// Bytes free to an unprivileged writer on the filesystem holding `dir`
/// (statvfs' f_bavail blocks of f_frsize bytes); None where it cannot be
/// read.
pub fn disk_free(dir: &std::path::Path) -> Option<u64> {
    use std::os::unix::ffi::OsStrExt;
    let path = std::ffi::CString::new(dir.as_os_str().as_bytes()).ok()?;
    // SAFETY: statvfs reads the NUL-terminated path and writes one struct
    // statvfs into `st`, which is zeroed plain data of that type.
    unsafe {
        let mut st: libc::statvfs = std::mem::zeroed();
        if libc::statvfs(path.as_ptr(), &mut st) != 0 {
            return None;
        }
        Some((st.f_bavail as u64).saturating_mul(st.f_frsize as u64))
    }
}

/// Bytes a frame of `np` particles takes in PART_nnnn (seven 16-character
/// fields and a newline a particle).
pub const BYTES_PER_FRAME_PARTICLE: u64 = 7 * 16 + 1;

/// The least a run will write (`bytes`, from the frames and the probe
/// series it is set up for) against the disk's free space: an error in
/// `file` naming `what` (the values responsible) when even that does not fit, so a run
/// that would fill the disk is refused before it starts.
pub fn check_disk(dir: &std::path::Path, bytes: f64, file: &str, what: &str) -> Result<()> {
    let Some(free) = disk_free(dir) else {
        return Ok(());
    };
    if bytes.is_nan() || bytes > free as f64 {
        return Err(Error::file(
            file,
            format!(
                "{} would write at least {}, more than the {} free on the disk of {}",
                what,
                human(bytes.min(u64::MAX as f64) as u64),
                human(free),
                dir.display()
            ),
        ));
    }
    // What fits but would take more than half the free space is said
    // before the run, so that a mistyped `out` or `rate` is caught before
    // the disk fills (the run goes on: it may be meant).
    if bytes > free as f64 / 2.0 {
        let _ = writeln!(
            std::io::stderr(),
            "sphysics2d: note: {} will write at least {}, more than half the {} free on the \
             disk of {} ({})",
            what,
            human(bytes as u64),
            human(free),
            dir.display(),
            file
        );
    }
    Ok(())
}
