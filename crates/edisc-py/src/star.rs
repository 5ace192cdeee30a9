//! `edisc.star`: the star and L2-family discrepancies of `box-discrepancy`, by name.
//!
//! Each measure comes back as a dict: `value_f64` is the discrepancy itself (not its square,
//! whatever scipy returns), `value` the exact rational where the discrepancy is rational
//! (L-infinity star), `squared` the exact square where that is rational (the L2 family), and
//! the L-infinity star also gives its worst box.

use crate::convert::points_from;
use crate::errors::to_py;
use crate::run::off_the_gil;
use edisc::star::{Measure, box_kind_name};
use geom_predicates::exact::to_f64;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyString};

/// The measures, as `edisc star --measure` names them.
pub fn available() -> Vec<&'static str> {
    Measure::ALL.map(Measure::name).to_vec()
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
    if names.is_empty() {
        return Err(PyValueError::new_err("measures: no measure asked for"));
    }
    edisc::star::measures(&names).map_err(|e| PyValueError::new_err(e.render(edisc::Front::Python)))
}

/// Star discrepancies of a point set: boxes anchored at the origin (the paper's section 3).
///
/// `measures`: a name, a list of names, or `"all"` (the default: every measure of this
/// build). `"l2-star"`: `{"value_f64": T, "squared": Fraction}`, T the L2-star discrepancy
/// (what `scipy.stats.qmc.discrepancy(x, method="L2-star")` returns, there in floating point)
/// and its exact square. `"linf-star"`: `{"value": Fraction, "value_f64": float,
/// "worst_box": {"x", "y", "kind", "count", "area"}}`, the exact L-infinity star discrepancy
/// over open and closed boxes [0, x] x [0, y] and the box attaining it. `"centered"`,
/// `"wraparound"`, `"mixture"` (scipy's CD, WD, MD): `{"value_f64": D, "squared": Fraction,
/// "squared_f64": float}`, the exact square (what scipy returns, there in floating point) and
/// the discrepancy. Returns a dict from measure name to its dict, in the order asked. The GIL
/// is released meanwhile.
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
    let r = off_the_gil(py, None, move || {
        edisc::star::star(&pts, &want, &edisc::Hooks::default())
    })?
    .map_err(|e| to_py(py, e))?;
    let out = PyDict::new(py);
    for m in measures {
        let d = PyDict::new(py);
        match m {
            Measure::L2Star => {
                let Some(l2) = &r.l2_star else { continue };
                d.set_item("value_f64", l2.value)?;
                d.set_item("squared", l2.squared.clone())?;
            }
            Measure::LinfStar => {
                let Some(s) = &r.linf_star else { continue };
                d.set_item("value_f64", to_f64(&s.value))?;
                d.set_item("value", s.value.clone())?;
                let w = PyDict::new(py);
                w.set_item("x", s.worst.x)?;
                w.set_item("y", s.worst.y)?;
                w.set_item("kind", box_kind_name(s.worst.kind))?;
                w.set_item("count", s.worst.count)?;
                w.set_item("area", s.worst.area.clone())?;
                d.set_item("worst_box", w)?;
            }
            _ => {
                let Some(l2) = r.l2(m) else { continue };
                d.set_item("value_f64", l2.value)?;
                d.set_item("squared", l2.squared.clone())?;
                d.set_item("squared_f64", l2.squared_f64)?;
            }
        }
        out.set_item(m.name(), d)?;
    }
    Ok(out)
}
