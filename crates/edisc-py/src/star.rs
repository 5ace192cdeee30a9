//! `edisc.star`: the star and L2-family discrepancies of `box-discrepancy`, by name.
//!
//! Each measure comes back as a dict: `value_f64` is the discrepancy itself (not its square,
//! whatever scipy returns), `value` the exact rational where the discrepancy is rational
//! (L-infinity star), `squared` the exact square where that is rational (the L2 family), and
//! the L-infinity star also gives its worst box.

use crate::convert::points_from;
use crate::run::off_the_gil;
use box_discrepancy::{BoxKind, L2Kind, l2_discrepancy, l2_star, star_discrepancy};
use geom_predicates::exact::to_f64;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyString};

/// The measures, as `edisc star --measure` names them.
pub const AVAILABLE: [&str; 5] = ["l2-star", "linf-star", "centered", "wraparound", "mixture"];

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Measure {
    L2Star,
    LinfStar,
    L2(L2Kind),
}

const ALL: [Measure; 5] = [
    Measure::L2Star,
    Measure::LinfStar,
    Measure::L2(L2Kind::Centered),
    Measure::L2(L2Kind::WrapAround),
    Measure::L2(L2Kind::Mixture),
];

fn name_of(m: Measure) -> &'static str {
    AVAILABLE[ALL
        .iter()
        .position(|&a| a == m)
        .expect("every measure is listed")]
}

fn parse_measure(name: &str) -> PyResult<Measure> {
    match AVAILABLE.iter().position(|&a| a == name) {
        Some(i) => Ok(ALL[i]),
        None => Err(PyValueError::new_err(format!(
            "measure '{name}' is not known; measures: {}, or \"all\"",
            AVAILABLE.join(", ")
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
            ALL.to_vec()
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
    let (mut l2, mut linf, family) = off_the_gil(py, None, move || {
        let l2 = want.contains(&Measure::L2Star).then(|| l2_star(&pts));
        let linf = want
            .contains(&Measure::LinfStar)
            .then(|| star_discrepancy(&pts));
        let family: Vec<_> = want
            .iter()
            .filter_map(|m| match m {
                Measure::L2(k) => Some((*k, l2_discrepancy(&pts, *k))),
                _ => None,
            })
            .collect();
        (l2, linf, family)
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
            Measure::L2(kind) => {
                let (_, r) = family
                    .iter()
                    .find(|(k, _)| *k == kind)
                    .expect("computed when asked");
                let r = r.clone().map_err(err)?;
                d.set_item("value_f64", r.value)?;
                d.set_item("squared", r.squared)?;
                d.set_item("squared_f64", r.squared_f64)?;
                out.set_item(name_of(m), d)?;
            }
        }
    }
    Ok(out)
}
