//! Proofs of maximality from and to Python: written by `edisc.edge(..., proof=PATH)`, given to
//! `edisc.verify(..., proof=PATH or bytes)`.
//!
//! The file is the bound engine's search tree (`line_bound::proof`, the format of `edisc edge
//! --proof`); this module only moves it between a path or a `bytes` object and memory, and
//! turns a failed read or write into the `OSError` subclass of its errno (`FileNotFoundError`,
//! `PermissionError`, ...) with the path as `filename`.

use edisc::certjson::ProofJson;
use pyo3::exceptions::{PyOSError, PyRuntimeError, PyTypeError};
use pyo3::prelude::*;
use pyo3::types::{PyByteArray, PyBytes};
use std::path::{Path, PathBuf};
use std::time::Instant;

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
