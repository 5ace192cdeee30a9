//! `edisc.verify`: the independent verifier (`edge-verify`) on a certificate from Python.
//!
//! The certificate is an `EdgeResult`, the JSON text of `edisc edge --json`, or that object as
//! a dict (`EdgeResult.to_dict()`, `json.load` of the CLI's output; rationals may be `"p/q"`
//! strings, ints or Fractions, points lists or tuples). Text and dicts are read by the CLI's
//! reader (`edisc::certjson`), with its field-by-field checks and messages.

use crate::convert::points_from;
use crate::edge::EdgeResult;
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

/// Re-checks a certificate against the points with the independent exact verifier.
///
/// `certificate`: an `EdgeResult`, the JSON text `edisc edge --json` prints, or that object
/// as a dict (`EdgeResult.to_dict()`). The count, the area and the value are recomputed from
/// scratch with exact arithmetic that shares no code with the engines. Returns
/// `{"count": int, "area": Fraction, "value": Fraction}`, the recomputed values, when all
/// match; raises `VerificationError` (a ValueError) naming each mismatch otherwise, and
/// ValueError for points or a certificate that cannot be read.
#[pyfunction]
pub fn verify<'py>(
    py: Python<'py>,
    points: &Bound<'py, PyAny>,
    certificate: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyDict>> {
    let pts = points_from(points)?;
    let cert = certificate_from(certificate)?;
    let checked = py.detach(|| edge_verify::verify(&pts, &cert));
    match checked {
        Ok(re) => {
            let d = PyDict::new(py);
            d.set_item("count", re.count)?;
            d.set_item("area", re.area)?;
            d.set_item("value", re.value)?;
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
