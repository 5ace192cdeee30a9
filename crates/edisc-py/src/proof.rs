//! Proofs of maximality from Python: written by `edisc.edge(..., proof=PATH)`.
//!
//! The file is the bound engine's search tree (`line_bound::proof`, the format of `edisc edge
//! --proof`); this module only writes it, and turns a failed write into the `OSError` subclass of its errno (`FileNotFoundError`,
//! `PermissionError`, ...) with the path as `filename`.

use edisc::certjson::ProofJson;
use pyo3::exceptions::{PyOSError, PyRuntimeError};
use pyo3::prelude::*;
use std::path::Path;
use std::time::Instant;

/// The `OSError` of a failed write of `path`: `OSError(errno, "{what}: {reason}",
/// path)`, which Python makes the subclass of the errno.
pub fn os_error(path: &Path, what: &str, e: &std::io::Error) -> PyErr {
    let reason = e.to_string();
    let reason = match reason.rfind(" (os error ") {
        Some(i) => &reason[..i],
        None => &reason,
    };
    let message = format!("{what}: {reason}");
    let file = path.display().to_string();
    match e.raw_os_error() {
        Some(errno) => PyOSError::new_err((errno, message, file)),
        None => PyOSError::new_err(format!("{file}: {message}")),
    }
}

/// Writes the search tree of a finished bound run to `path` (as `edisc edge --proof` does) and
/// frees it; the JSON object that describes the file.
pub fn write(path: &Path, o: &mut line_bound::BoundOutcome) -> PyResult<ProofJson> {
    let t = Instant::now();
    let proof = o.proof.take().ok_or_else(|| {
        PyRuntimeError::new_err(
            "the bound search finished without its proof: this is a bug in edisc, please \
             report it",
        )
    })?;
    let (bytes, cells) = (proof.to_bytes(), proof.cells() as u64);
    drop(proof);
    std::fs::write(path, &bytes).map_err(|e| os_error(path, "cannot write the proof", &e))?;
    Ok(ProofJson {
        file: path.display().to_string(),
        bytes: bytes.len() as u64,
        cells,
        write_seconds: t.elapsed().as_secs_f64(),
    })
}
