//! The print macros of every binary (`sphysics`, and the drop-ins, which
//! include this file with `#[path]` before their other modules): the std
//! ones panic (exit 101) when stdout or stderr cannot be written, e.g.
//! `sphysics-diff A B | head -2`, `> /dev/full`, `2>&-`. These shadow them
//! (`#[macro_use]` on this module, declared first, puts them in the textual
//! scope of every later module):
//!
//! - stdout: a closed pipe ends the program at once, silently, with status
//!   141 (128 + SIGPIPE, what a shell reports for a program SIGPIPE killed);
//!   any other write error (a full disk) is reported on stderr, status 1.
//! - stderr: a failed write is dropped; the program goes on to its own
//!   status (there is nowhere left to report it).
//!
//! The solver's and generator's screen lines do not come through here: they
//! go to a writer the run owns, whose errors the run ignores so that its
//! files are still completed (see docs/reliability.md).
#![allow(dead_code)]

use std::io::Write;

/// The status of a program whose stdout reader went away.
pub const BROKEN_PIPE_STATUS: i32 = 141;

/// Write `args` to stdout and flush (so that a failure is seen here, not
/// lost in the buffer at exit); on failure leave as described above.
pub fn out(args: std::fmt::Arguments) {
    let mut o = std::io::stdout().lock();
    if let Err(e) = o.write_fmt(args).and_then(|_| o.flush()) {
        drop(o);
        stdout_failed(&e);
    }
}

/// Write `bytes` to stdout and flush, as [`out`].
pub fn out_bytes(bytes: &[u8]) {
    let mut o = std::io::stdout().lock();
    if let Err(e) = o.write_all(bytes).and_then(|_| o.flush()) {
        drop(o);
        stdout_failed(&e);
    }
}

/// Leave after a failed write to stdout.
pub fn stdout_failed(e: &std::io::Error) -> ! {
    if e.kind() == std::io::ErrorKind::BrokenPipe {
        std::process::exit(BROKEN_PIPE_STATUS);
    }
    let prog = std::env::args()
        .next()
        .map(|a| {
            std::path::Path::new(&a)
                .file_name()
                .map(|f| f.to_string_lossy().into_owned())
                .unwrap_or(a)
        })
        .unwrap_or_else(|| "sphysics".to_string());
    let _ = writeln!(
        std::io::stderr(),
        "{prog}: error: cannot write to standard output: {e}"
    );
    std::process::exit(1);
}

/// Write `args` to stderr; a failure is dropped.
pub fn err(args: std::fmt::Arguments) {
    let _ = std::io::stderr().write_fmt(args);
}

#[allow(unused_macros)]
macro_rules! println {
    () => {
        $crate::stdio::out(format_args!("\n"))
    };
    ($($t:tt)*) => {
        $crate::stdio::out(format_args!("{}\n", format_args!($($t)*)))
    };
}

#[allow(unused_macros)]
macro_rules! print {
    ($($t:tt)*) => {
        $crate::stdio::out(format_args!($($t)*))
    };
}

#[allow(unused_macros)]
macro_rules! eprintln {
    () => {
        $crate::stdio::err(format_args!("\n"))
    };
    ($($t:tt)*) => {
        $crate::stdio::err(format_args!("{}\n", format_args!($($t)*)))
    };
}

#[allow(unused_macros)]
macro_rules! eprint {
    ($($t:tt)*) => {
        $crate::stdio::err(format_args!($($t)*))
    };
}
