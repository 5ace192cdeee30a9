//! Running a computation off the GIL, interruptibly.
//!
//! The job runs on a thread of its own; the calling thread releases the GIL and waits for the
//! answer in slices of [`POLL`], taking the GIL back between slices only to run
//! `PyErr_CheckSignals` (which sees Ctrl-C on the main thread; elsewhere it does nothing). So
//! other Python threads run while an engine does, and a KeyboardInterrupt reaches the caller
//! within about [`POLL`].
//!
//! On a signal the caller gets the exception at once. A job that can stop (every exact engine)
//! is told so through its stop flag and given up to [`STOP_WAIT`] to end; a job that cannot
//! (the float sweep, the pattern searches) is left to finish on its thread, its answer dropped. Jobs own their data, so nothing they
//! touch goes away under them.
//!
//! A job known to be short ([`detached`]: an engine on at most [`INLINE_POINTS`] points, about
//! a millisecond, some tens for the O(N^3) reference) runs on the calling thread instead, the GIL released: starting a thread
//! and waking the waiting one cost more than such a job, and a search loop calls it millions
//! of times. It cannot be interrupted, but it ends before a signal would be looked at.

use pyo3::exceptions::PyRuntimeError;
use pyo3::prelude::*;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc::{self, RecvTimeoutError};
use std::time::Duration;

/// Up to this many points an engine runs on the calling thread ([`detached`]): at 128 points
/// the sweep and the bound engine take one or two milliseconds, the O(N^3) reference about 20.
pub const INLINE_POINTS: usize = 128;

/// How often the waiting thread looks for signals.
pub const POLL: Duration = Duration::from_millis(50);

/// How long a stoppable job is given to stop after a signal (a sweep chunk takes a fraction of
/// a second).
pub const STOP_WAIT: Duration = Duration::from_secs(2);

/// Runs `job` on its own thread with the GIL released, checking for signals every [`POLL`].
///
/// `stop`, when given, is the flag the job watches: it is raised on a signal. The job's panic
/// (a bug) comes back as a `RuntimeError`.
pub fn off_the_gil<T, F>(py: Python<'_>, stop: Option<Arc<AtomicBool>>, job: F) -> PyResult<T>
where
    T: Send + 'static,
    F: FnOnce() -> T + Send + 'static,
{
    let (tx, rx) = mpsc::channel();
    std::thread::Builder::new()
        .name("edisc-engine".into())
        .spawn(move || {
            // The receiver is gone only when the caller gave up after a signal.
            let _ = tx.send(job());
        })
        .map_err(|e| PyRuntimeError::new_err(format!("cannot start the engine thread: {e}")))?;
    py.detach(move || {
        loop {
            match rx.recv_timeout(POLL) {
                Ok(answer) => return Ok(answer),
                Err(RecvTimeoutError::Disconnected) => {
                    return Err(PyRuntimeError::new_err(
                        "the engine thread panicked: this is a bug in edisc, please report it",
                    ));
                }
                Err(RecvTimeoutError::Timeout) => {
                    if let Err(signal) = Python::attach(|py| py.check_signals()) {
                        if let Some(stop) = &stop {
                            stop.store(true, Ordering::Relaxed);
                            let _ = rx.recv_timeout(STOP_WAIT);
                        }
                        return Err(signal);
                    }
                }
            }
        }
    })
}

/// Runs `job` on the calling thread with the GIL released: for jobs of milliseconds (see the
/// module doc), which need no thread of their own. The job's panic (a bug) comes back
/// as a `RuntimeError`, as from [`off_the_gil`].
pub fn detached<T, F>(py: Python<'_>, job: F) -> PyResult<T>
where
    T: Send,
    F: FnOnce() -> T + Send,
{
    py.detach(|| std::panic::catch_unwind(std::panic::AssertUnwindSafe(job)))
        .map_err(|_| {
            PyRuntimeError::new_err("the engine panicked: this is a bug in edisc, please report it")
        })
}
