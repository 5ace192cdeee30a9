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
use crate::run::off_the_gil;
use edge_core::Certificate;
use edisc::certjson::{CertError, EdgeJson, parse_certificate, rational_string};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyFloat, PyInt, PyList, PyMapping, PyString, PyTuple};
use serde_json::{Map, Number, Value};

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

fn cert_error(e: CertError) -> PyErr {
    PyValueError::new_err(format!("certificate: {e}"))
}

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

fn certificate_from(certificate: &Bound<'_, PyAny>) -> PyResult<Certificate> {
    if let Ok(r) = certificate.cast::<EdgeResult>() {
        return match r.get().exact_result() {
            Some(r) => Ok(r.certificate.clone()),
            None => Err(PyValueError::new_err(
                "certificate: the float engine's result has no certificate (it is not exact)",
            )),
        };
    }
    if let Ok(s) = certificate.cast::<PyString>() {
        return parse_certificate(&s.to_cow()?).map_err(cert_error);
    }
    if certificate.cast::<PyMapping>().is_ok() {
        let value = to_json_value(certificate, "certificate")?;
        let json: EdgeJson = serde_json::from_value(value)
            .map_err(|e| cert_error(CertError::Json(e.to_string())))?;
        return json.to_certificate().map_err(cert_error);
    }
    Err(PyValueError::new_err(format!(
        "certificate: a {} is not a certificate; give an EdgeResult, the JSON text of \
         `edisc edge --json`, or that object as a dict",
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
    let cert = certificate_from(certificate)?;
    let proof = proof.map(crate::proof::read).transpose()?;
    let checked = py.detach(|| edge_verify::verify(&pts, &cert));
    match checked {
        Ok(re) => {
            let d = PyDict::new(py);
            d.set_item("count", re.count)?;
            d.set_item("area", re.area)?;
            d.set_item("value", re.value)?;
            let replayed = match proof {
                Some((name, bytes)) => Some(replay(py, pts, cert.value, &name, bytes, max_replay)?),
                None => None,
            };
            d.set_item("maximal", replayed.is_some())?;
            d.set_item("proof", replayed)?;
            Ok(d)
        }
        Err(wrong) => {
            let list: Vec<String> = wrong.iter().map(|m| m.to_string()).collect();
            let err = VerificationError::new_err(format!(
                "certificate does not verify (value {}):\n  {}",
                rational_string(&cert.value),
                list.join("\n  ")
            ));
            err.value(py).setattr("mismatches", list)?;
            Err(err)
        }
    }
}

/// Replays the proof `bytes` (called `name` in messages) for the points and the certificate's
/// value on a thread of its own, the GIL released; its work as a dict.
fn replay<'py>(
    py: Python<'py>,
    points: Vec<geom_predicates::Point>,
    value: num_rational::BigRational,
    name: &str,
    bytes: Vec<u8>,
    max_replay: u64,
) -> PyResult<Bound<'py, PyDict>> {
    let (replayed, seconds) = off_the_gil(py, None, move || {
        let t = std::time::Instant::now();
        let r = edge_verify::proof::verify_proof_within(&points, &value, &bytes, max_replay);
        (r, t.elapsed().as_secs_f64())
    })?;
    match replayed {
        Ok(stats) => {
            let d = PyDict::new(py);
            d.set_item("cells", stats.cells)?;
            d.set_item("dropped", stats.dropped)?;
            d.set_item("leaves", stats.leaves)?;
            d.set_item("leaf_lines", stats.leaf_lines)?;
            d.set_item("classifications", stats.classifications)?;
            d.set_item("exact_fallbacks", stats.exact_fallbacks)?;
            d.set_item("leaf_work", stats.leaf_work)?;
            d.set_item("seconds", seconds)?;
            Ok(d)
        }
        Err(e) => {
            let reason = e.to_string();
            let verdict = match e {
                edge_verify::proof::ProofError::OverBudget { .. } => "not replayed",
                _ => "the proof does not hold",
            };
            let err = ProofError::new_err(format!("proof {name}: {verdict}: {reason}"));
            err.value(py).setattr("mismatches", vec![reason])?;
            Err(err)
        }
    }
}
