//! A request to stop, shared by the long searches of this crate and those built on it (`plan`,
//! `best`, `regions`' search, `sample`, the array kernel's chunks): each checks it between its
//! steps and ends as it would at a budget, incomplete. Python's bindings set it on Ctrl-C (a
//! signal the interpreter saw while the work ran on another thread), wait for the work to end,
//! and clear it; the command line ends on a signal by the default action instead.
//!
//! The request is process-wide, as a signal is: work running at the same time on another thread
//! also stops at its next check.

use std::sync::atomic::{AtomicBool, Ordering};

static STOP: AtomicBool = AtomicBool::new(false);

/// Asks every search under way to stop at its next check.
pub fn request_stop() {
    STOP.store(true, Ordering::SeqCst);
}

/// Withdraws the request (after the work it was meant for has ended).
pub fn clear_stop() {
    STOP.store(false, Ordering::SeqCst);
}

/// Whether a stop has been requested.
pub fn stop_requested() -> bool {
    STOP.load(Ordering::Relaxed)
}

/// The flag itself, for code that takes one (`polygrasp::arrays::check_arrays_until`).
pub fn stop_flag() -> &'static AtomicBool {
    &STOP
}
