//! `edisc.verify`: the independent verifier (`edge-verify`) on a certificate from Python.
//!
//! The certificate is an `EdgeResult`, the JSON text of `edisc edge --json`, or that object as
//! a dict (`EdgeResult.to_dict()`, `json.load` of the CLI's output; rationals may be `"p/q"`
//! strings, ints or Fractions, points lists or tuples). Text and dicts are read by the CLI's
//! reader (`edisc::certjson`), with its field-by-field checks and messages.
//!
//! A certificate proves `D >= value`. With `proof=` the bound engine's search tree (written by
//! `edisc.edge(..., proof=PATH)` or `edisc edge --proof`) is replayed after the certificate
//! check by `edge_verify::proof::verify_proof`, as `edisc verify --proof` does, proving
//! `D <= value`; a proof that does not hold raises [`ProofError`], a [`VerificationError`].

use crate::convert::points_from;
use crate::edge::EdgeResult;
use crate::errors::to_py;
use crate::run::off_the_gil;
use edisc::certjson::EdgeJson;
use edisc::verify::{Claim, ProofInput};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyFloat, PyInt, PyList, PyMapping, PyString, PyTuple};
use serde_json::{Map, Number, Value};

pub use crate::errors::{ProofError, VerificationError};

/// A Python value as JSON; Fractions (anything else with `numerator`/`denominator`) become
/// `"p/q"` strings, numpy scalars their Python values.
fn to_json_value(v: &Bound<'_, PyAny>, path: &str) -> PyResult<Value> {
    let bad = |what: &str| {
        PyValueError::new_err(format!("certificate: {path}: {what} is not a JSON value"))
    };
    if v.is_none() {
        return Ok(Value::Null);
    }
    if v.is_instance_of::<PyBool>() {
        return Ok(Value::Bool(v.extract()?));
    }
    if v.is_instance_of::<PyInt>() {
        return Ok(match v.extract::<i64>() {
            Ok(i) => Value::from(i),
            Err(_) => Value::String(v.str()?.to_string()),
        });
    }
    if v.is_instance_of::<PyFloat>() {
        let f: f64 = v.extract()?;
        return Number::from_f64(f)
            .map(Value::Number)
            .ok_or_else(|| bad(&f.to_string()));
    }
    if v.is_instance_of::<PyString>() {
        return Ok(Value::String(v.extract()?));
    }
    if let Ok(m) = v.cast::<PyMapping>() {
        let mut out = Map::new();
        for item in m.items()?.iter() {
            let (k, val): (String, Bound<'_, PyAny>) = item.extract()?;
            let sub = to_json_value(&val, &format!("{path}.{k}"))?;
            out.insert(k, sub);
        }
        return Ok(Value::Object(out));
    }
    if v.is_instance_of::<PyList>() || v.is_instance_of::<PyTuple>() {
        let mut out = Vec::new();
        for (i, item) in v.try_iter()?.enumerate() {
            out.push(to_json_value(&item?, &format!("{path}[{i}]"))?);
        }
        return Ok(Value::Array(out));
    }
    if v.hasattr("numerator")? && v.hasattr("denominator")? {
        // fractions.Fraction (and numbers.Rational in general): "p/q".
        let p = v.getattr("numerator")?.str()?.to_string();
        let q = v.getattr("denominator")?.str()?.to_string();
        return Ok(Value::String(format!("{p}/{q}")));
    }
    if v.hasattr("item")? {
        // A numpy scalar or 0-d array.
        return to_json_value(&v.call_method0("item")?, path);
    }
    Err(bad(&v.get_type().name()?.to_string()))
}

/// The claim a Python certificate makes: an `EdgeResult` (no `value_f64` to check), the
/// JSON text of `edisc edge --json`, the path of such a file (`str` not starting with `{`, or
/// `os.PathLike`), or that object as a dict.
fn claim_from(py: Python<'_>, certificate: &Bound<'_, PyAny>) -> PyResult<Claim> {
    let name = "certificate";
    if let Ok(r) = certificate.cast::<EdgeResult>() {
        return match r.get().exact_result() {
            Some(r) => Ok(Claim {
                certificate: r.certificate.clone(),
                value_f64: None,
                points_hash: None,
            }),
            None => Err(PyValueError::new_err(
                "certificate: the float engine's result has no certificate (it is not exact)",
            )),
        };
    }
    let path_like = py.import("os")?.getattr("PathLike")?;
    let path: Option<std::path::PathBuf> = match certificate.cast::<PyString>() {
        Ok(s) if !s.to_cow()?.trim_start().starts_with('{') => Some(certificate.extract()?),
        Ok(s) => return Claim::from_json_text(&s.to_cow()?, name).map_err(|e| to_py(py, e)),
        Err(_) if certificate.is_instance(&path_like)? => Some(certificate.extract()?),
        Err(_) => None,
    };
    if let Some(path) = path {
        let text = std::fs::read_to_string(&path)
            .map_err(|e| crate::proof::os_error(&path, "cannot read the certificate", &e))?;
        return Claim::from_json_text(&text, &path.display().to_string()).map_err(|e| to_py(py, e));
    }
    if certificate.cast::<PyMapping>().is_ok() {
        let value = to_json_value(certificate, name)?;
        let json: EdgeJson = serde_json::from_value(value)
            .map_err(|e| PyValueError::new_err(format!("{name}: {e}")))?;
        return Claim::from_json(json, name).map_err(|e| to_py(py, e));
    }
    Err(PyValueError::new_err(format!(
        "certificate: a {} is not a certificate; give an EdgeResult, the JSON text of \
         `edisc edge --json`, the path of such a file, or that object as a dict",
        certificate.get_type().name()?
    )))
}

// The Python signature's default is a literal, so that `inspect` (and the stubs) read it.
const _: () = assert!(edge_verify::proof::DEFAULT_MAX_LEAF_WORK == 100_000_000_000);

/// Re-checks a certificate against the points with the independent exact verifier, and
/// replays a proof of maximality if one is given.
///
/// `certificate`: an `EdgeResult`, the JSON text `edisc edge --json` prints, or that object
/// as a dict (`EdgeResult.to_dict()`). The count, the area and the value are recomputed from
/// scratch with exact arithmetic that shares no code with the engines; that proves
/// `D >= value`. `proof`: the file `edisc.edge(..., proof=PATH)` or `edisc edge --engine bound
/// --proof PATH` wrote, as a path (str or os.PathLike) or its contents (bytes); after the
/// certificate holds, the search tree is replayed with the verifier's own exact arithmetic
/// (off the GIL; Ctrl-C returns at once), proving that no line is worse, so `D == value`.
/// `max_replay`: the most leaf work the replay may spend (`edisc verify --max-replay`: a leaf
/// of k points costs k (k + 8) log2(k + 8); default 10^11, about a quarter of an hour); a
/// proof that needs more is refused with `ProofError` before that work.
///
/// Returns `{"count": int, "area": Fraction, "value": Fraction, "maximal": bool, "proof":
/// dict or None}`: the recomputed values; `maximal` True when a proof was replayed, and
/// `proof` its work (`cells`, `dropped`, `leaves`, `leaf_lines`, `classifications`,
/// `exact_fallbacks`, `leaf_work`, `seconds`). Raises `VerificationError` (a ValueError) naming each
/// mismatch of the certificate, `ProofError` (a VerificationError) naming what in the proof
/// fails (another point set, another value, a truncated or damaged file), ValueError for
/// points or a certificate that cannot be read, OSError for a proof file that cannot be.
#[pyfunction]
#[pyo3(signature = (points, certificate, *, proof = None, max_replay = 100000000000))]
pub fn verify<'py>(
    py: Python<'py>,
    points: &Bound<'py, PyAny>,
    certificate: &Bound<'py, PyAny>,
    proof: Option<&Bound<'py, PyAny>>,
    max_replay: u64,
) -> PyResult<Bound<'py, PyDict>> {
    let pts = points_from(points)?;
    let claim = claim_from(py, certificate)?;
    let proof = proof.map(crate::proof::read).transpose()?;
    let report = off_the_gil(py, None, move || {
        edisc::verify(
            &pts,
            &claim,
            proof.as_ref().map(|(name, bytes)| ProofInput {
                name,
                bytes,
                max_replay,
            }),
        )
    })?;
    let report = report.map_err(|e| to_py(py, e))?;
    let d = PyDict::new(py);
    d.set_item("count", report.verified.count)?;
    d.set_item("area", report.verified.area)?;
    d.set_item("value", report.verified.value)?;
    d.set_item("maximal", report.replay.is_some())?;
    let replayed = match &report.replay {
        None => None,
        Some(p) => {
            let r = PyDict::new(py);
            let s = &p.stats;
            r.set_item("cells", s.cells)?;
            r.set_item("dropped", s.dropped)?;
            r.set_item("leaves", s.leaves)?;
            r.set_item("leaf_lines", s.leaf_lines)?;
            r.set_item("classifications", s.classifications)?;
            r.set_item("exact_fallbacks", s.exact_fallbacks)?;
            r.set_item("leaf_work", s.leaf_work)?;
            r.set_item("seconds", p.seconds)?;
            Some(r)
        }
    };
    d.set_item("proof", replayed)?;
    Ok(d)
}
