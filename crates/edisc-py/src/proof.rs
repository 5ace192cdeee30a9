//! Proofs of maximality from and to Python: written by `edisc.edge(..., proof=PATH)`, given to
//! `edisc.verify(..., proof=PATH or bytes)`.
//!
//! The file is the bound engine's search tree (`line_bound::proof`, the format of `edisc edge
//! --proof`); this module only moves it between a path or a `bytes` object and memory, and
//! turns a failed read or write into the `OSError` subclass of its errno (`FileNotFoundError`,
//! `PermissionError`, ...) with the path as `filename`.

use pyo3::exceptions::{PyOSError, PyTypeError};
use pyo3::prelude::*;
use pyo3::types::{PyByteArray, PyBytes};
use std::path::{Path, PathBuf};

/// The `OSError` of a failed read or write of `path`: `OSError(errno, "{what}: {reason}",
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

/// A proof given to `edisc.verify`, read into memory: its name in messages (the path, or
/// `"(bytes)"`) and its bytes. `bytes` and `bytearray` are the proof itself; `str` and
/// `os.PathLike` a path to read.
pub fn read(proof: &Bound<'_, PyAny>) -> PyResult<(String, Vec<u8>)> {
    if let Ok(b) = proof.cast::<PyBytes>() {
        return Ok(("(bytes)".into(), b.as_bytes().to_vec()));
    }
    if let Ok(b) = proof.cast::<PyByteArray>() {
        return Ok(("(bytearray)".into(), b.to_vec()));
    }
    let path: PathBuf = proof.extract().map_err(|_| {
        let kind = proof
            .get_type()
            .name()
            .map_or_else(|_| "?".to_string(), |n| n.to_string());
        PyTypeError::new_err(format!(
            "proof: a {kind} is neither a path (str or os.PathLike) nor the proof's bytes"
        ))
    })?;
    let bytes = std::fs::read(&path).map_err(|e| os_error(&path, "cannot read the proof", &e))?;
    Ok((path.display().to_string(), bytes))
}
