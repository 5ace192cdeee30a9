//! `edisc.profile`: the per-orientation profile `D(theta)` of `edisc profile`, by the same
//! run-layer call ([`edisc::profile`]), with exact values as `Fraction`s.

use crate::convert::points_from;
use crate::errors::to_py;
use crate::run::off_the_gil;
use edisc::profile::{ProfileOptions, kind_name};
use geom_predicates::exact::to_f64;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};

/// The per-orientation error profile D(theta) of a point set: the largest error over the lines
/// of each direction, exact at `directions` evenly spaced directions in [0, pi), at the best
/// candidate line of each of as many bins and at the worst line's; its maximum is the edge
/// discrepancy.
///
/// Returns `{"max": Fraction, "max_f64": float, "worst_theta": float, "directions": [{"theta",
/// "theta_degrees", "value" (Fraction), "value_f64", "kind" ("even", "bin-maximum", "worst"),
/// "along" (two points on the direction's worst line)}]}`, the object of `edisc profile
/// --json` with exact values. `threads`: as for `edge` (absent or 0: all cores). The GIL is
/// released meanwhile.
#[pyfunction]
#[pyo3(signature = (points, directions = 180, threads = None))]
pub fn profile<'py>(
    py: Python<'py>,
    points: &Bound<'py, PyAny>,
    directions: usize,
    threads: Option<usize>,
) -> PyResult<Bound<'py, PyDict>> {
    let pts = points_from(points)?;
    let opts = ProfileOptions {
        directions,
        threads,
    };
    let p = off_the_gil(py, None, move || {
        edisc::profile::profile(&pts, &opts, &edisc::Hooks::default())
    })?
    .map_err(|e| to_py(py, e))?;
    let out = PyDict::new(py);
    out.set_item("max", p.max.clone())?;
    out.set_item("max_f64", to_f64(&p.max))?;
    out.set_item("worst_theta", p.directions[p.worst].theta)?;
    let list = PyList::empty(py);
    for d in &p.directions {
        let e = PyDict::new(py);
        e.set_item("theta", d.theta)?;
        e.set_item("theta_degrees", d.theta.to_degrees())?;
        e.set_item("value", d.value.clone())?;
        e.set_item("value_f64", to_f64(&d.value))?;
        e.set_item("kind", kind_name(d.kind))?;
        e.set_item("along", d.along.map(|q| (q.x(), q.y())))?;
        list.append(e)?;
    }
    out.set_item("directions", list)?;
    Ok(out)
}
