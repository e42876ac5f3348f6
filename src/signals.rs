//! Interrupts (SIGINT, SIGTERM) as a flag the solver polls after each step.
//!
//! A signal handler may do almost nothing safely, so it only records which
//! signal came; the main loop then stops between two steps, where the state
//! is consistent: it flushes every log, leaves RESTART naming the last
//! complete frame and returns [`Interrupted`](crate::solver::Stop) so the
//! binary exits 128 + signal (130 for SIGINT, 143 for SIGTERM).
//!
//! `signal-hook` is used rather than `ctrlc`: it registers both signals
//! with one async-signal-safe store and no extra thread, and leaves the
//! default action in place for signals the program does not ask for.
//! Without [`install`] (library use, tests) nothing is registered and runs
//! behave exactly as before.

use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Arc;

static PENDING: std::sync::OnceLock<Arc<AtomicUsize>> = std::sync::OnceLock::new();

fn cell() -> &'static Arc<AtomicUsize> {
    PENDING.get_or_init(|| Arc::new(AtomicUsize::new(0)))
}

/// Register SIGINT and SIGTERM. A second signal of the same kind while the
/// first is still being handled ends the process at once (the user asked
/// twice), which `signal-hook`'s conditional shutdown gives.
pub fn install() -> std::io::Result<()> {
    #[cfg(unix)]
    {
        use signal_hook::consts::{SIGINT, SIGTERM};
        let c = cell().clone();
        for sig in [SIGINT, SIGTERM] {
            let seen = Arc::new(std::sync::atomic::AtomicBool::new(false));
            // Order matters: the shutdown check runs before the flag is set,
            // so only a repeated signal kills the process.
            signal_hook::flag::register_conditional_shutdown(sig, 128 + sig, seen.clone())?;
            signal_hook::flag::register(sig, seen)?;
            signal_hook::flag::register_usize(sig, c.clone(), sig as usize)?;
        }
    }
    Ok(())
}

/// The signal received since start, if any (its number).
pub fn pending() -> Option<i32> {
    match cell().load(Ordering::SeqCst) {
        0 => None,
        s => Some(s as i32),
    }
}

/// Record a signal as if it had arrived (for tests and for callers that
/// want a clean stop from another thread).
pub fn raise(sig: i32) {
    cell().store(sig as usize, Ordering::SeqCst);
}
