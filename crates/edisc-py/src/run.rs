//! Running a computation off the GIL, interruptibly.
//!
//! The job runs on a thread of its own; the calling thread releases the GIL and waits for the
//! answer in slices of [`POLL`], taking the GIL back between slices only to run
//! `PyErr_CheckSignals` (which sees Ctrl-C on the main thread; elsewhere it does nothing). So
//! other Python threads run while an engine does, and a KeyboardInterrupt reaches the caller
//! within about [`POLL`].
//!
//! On a signal the caller gets the exception at once. A job that can stop (the sweep, the bound
//! engine) is told so through its stop flag and given up to [`STOP_WAIT`] to end; a job that
//! cannot (the dual arrangement, the O(N^3) naive engine, the float sweep, the pattern searches)
//! is left to finish on its thread, its answer dropped. Jobs own their data, so nothing they
//! touch goes away under them.

use pyo3::exceptions::PyRuntimeError;
use pyo3::prelude::*;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc::{self, RecvTimeoutError};
use std::time::Duration;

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
