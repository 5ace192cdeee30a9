//! The run layer's [`edisc::Error`] as the Python exception a caller expects, with the message
//! worded for Python (options named as the function's arguments).

use pyo3::exceptions::{PyRuntimeError, PyValueError};
use pyo3::prelude::*;

pyo3::create_exception!(
    edisc,
    VerificationError,
    PyValueError,
    "A certificate that does not hold for the points; `mismatches` lists what differs."
);

pyo3::create_exception!(
    edisc,
    ProofError,
    VerificationError,
    "A proof of maximality that does not hold for the points and the certificate's value (a \
     VerificationError; `mismatches` holds the one reason)."
);

/// The exception for `e`: `ValueError` for options and input, `OSError` (of its errno) for a
/// file that cannot be written, `VerificationError`/`ProofError` with `mismatches` for a
/// certificate or proof that does not hold, `RuntimeError` for a bug.
pub fn to_py(py: Python<'_>, e: edisc::Error) -> PyErr {
    use edisc::Error as E;
    let message = e.render(edisc::Front::Python);
    match e {
        E::Option(_) | E::Input(_) | E::Engine(_) | E::Rejected(_) => {
            PyValueError::new_err(message)
        }
        E::Write { path, what, source } => {
            crate::proof::os_error(&path, &format!("cannot write {what}"), &source)
        }
        E::NotVerified { mismatches, .. } => {
            let err = VerificationError::new_err(message);
            let _ = err.value(py).setattr("mismatches", mismatches);
            err
        }
        E::Proof { reason, .. } => {
            let err = ProofError::new_err(message);
            let _ = err.value(py).setattr("mismatches", vec![reason]);
            err
        }
        E::Internal(_) | E::Stopped => PyRuntimeError::new_err(message),
    }
}
