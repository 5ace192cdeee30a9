//! `edisc.star`: the star and L2-family discrepancies of `box-discrepancy`, by name.
//!
//! Each measure comes back as a dict: `value_f64` is the discrepancy itself (not its square,
//! whatever scipy returns), `value` the exact rational where the discrepancy is rational
//! (L-infinity star), `squared` the exact square where that is rational (the L2 family), and
//! the L-infinity star also gives its worst box.

use crate::convert::points_from;
use crate::run::off_the_gil;
use box_discrepancy::{BoxKind, l2_star, star_discrepancy};
use geom_predicates::exact::to_f64;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyString};

/// The measures this build computes.
pub const AVAILABLE: [&str; 2] = ["l2-star", "linf-star"];

/// Measures the star-discrepancy work (issue 8) is adding to `box-discrepancy`.
const PENDING: [&str; 3] = ["centered", "wraparound", "mixture"];

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Measure {
    L2Star,
    LinfStar,
}

fn parse_measure(name: &str) -> PyResult<Measure> {
    match name {
        "l2-star" => Ok(Measure::L2Star),
        "linf-star" => Ok(Measure::LinfStar),
        p if PENDING.contains(&p) => Err(PyValueError::new_err(format!(
            "measure '{p}' is not in the Python binding yet (the CLI has it: \
             `edisc star --measure`); measures available: {}",
            AVAILABLE.join(", ")
        ))),
        other => Err(PyValueError::new_err(format!(
            "measure '{other}' is not known; measures: {}, or \"all\" (to come: {})",
            AVAILABLE.join(", "),
            PENDING.join(", ")
        ))),
    }
}

fn parse_measures(measures: Option<&Bound<'_, PyAny>>) -> PyResult<Vec<Measure>> {
    let names: Vec<String> = match measures {
        None => vec!["all".into()],
        Some(m) if m.is_instance_of::<PyString>() => vec![m.extract()?],
        Some(m) => m
            .try_iter()
            .map_err(|_| {
                PyValueError::new_err("measures: give a name, \"all\", or a list of names")
            })?
            .map(|x| x?.extract::<String>())
            .collect::<PyResult<_>>()?,
    };
    let mut out = Vec::new();
    for name in names {
        let add: Vec<Measure> = if name == "all" {
            vec![Measure::L2Star, Measure::LinfStar]
        } else {
            vec![parse_measure(&name)?]
        };
        for m in add {
            if !out.contains(&m) {
                out.push(m);
            }
        }
    }
    if out.is_empty() {
        return Err(PyValueError::new_err("measures: no measure asked for"));
    }
    Ok(out)
}

/// Star discrepancies of a point set: boxes anchored at the origin (the paper's section 3).
///
/// `measures`: a name, a list of names, or `"all"` (the default: every measure of this
/// build). `"l2-star"`: `{"value_f64": T, "squared": Fraction}`, T the L2-star discrepancy
/// (what `scipy.stats.qmc.discrepancy(x, method="L2-star")` returns, there in floating point)
/// and its exact square. `"linf-star"`: `{"value": Fraction, "value_f64": float,
/// "worst_box": {"x", "y", "kind", "count", "area"}}`, the exact L-infinity star discrepancy
/// over open and closed boxes [0, x] x [0, y] and the box attaining it. `"centered"`,
/// `"wraparound"` and `"mixture"` are named but not in this build yet (ValueError). Returns a
/// dict from measure name to its dict, in the order asked. The GIL is released meanwhile.
#[pyfunction]
#[pyo3(signature = (points, measures = None))]
pub fn star<'py>(
    py: Python<'py>,
    points: &Bound<'py, PyAny>,
    measures: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyDict>> {
    let measures = parse_measures(measures)?;
    let pts = points_from(points)?;
    let want = measures.clone();
    let (mut l2, mut linf) = off_the_gil(py, None, move || {
        let l2 = want.contains(&Measure::L2Star).then(|| l2_star(&pts));
        let linf = want
            .contains(&Measure::LinfStar)
            .then(|| star_discrepancy(&pts));
        (l2, linf)
    })?;
    let out = PyDict::new(py);
    let err = |e: box_discrepancy::BoxError| PyValueError::new_err(e.to_string());
    for m in measures {
        let d = PyDict::new(py);
        match m {
            Measure::L2Star => {
                let l2 = l2.take().expect("computed when asked").map_err(err)?;
                d.set_item("value_f64", l2.value)?;
                d.set_item("squared", l2.squared)?;
                out.set_item("l2-star", d)?;
            }
            Measure::LinfStar => {
                let s = linf.take().expect("computed when asked").map_err(err)?;
                d.set_item("value_f64", to_f64(&s.value))?;
                d.set_item("value", s.value.clone())?;
                let w = PyDict::new(py);
                w.set_item("x", s.worst.x)?;
                w.set_item("y", s.worst.y)?;
                w.set_item(
                    "kind",
                    match s.worst.kind {
                        BoxKind::Open => "open",
                        BoxKind::Closed => "closed",
                    },
                )?;
                w.set_item("count", s.worst.count)?;
                w.set_item("area", s.worst.area.clone())?;
                d.set_item("worst_box", w)?;
                out.set_item("linf-star", d)?;
            }
        }
    }
    Ok(out)
}
