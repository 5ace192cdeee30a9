//! `edisc.edge`: the exact edge discrepancy of a point set, and the result object.
//!
//! The engines are the CLI's (`edisc edge --engine`), run by the same library calls; `auto` is
//! the CLI's default, the sweep on all cores. The result keeps the library's
//! [`EdgeDiscrepancy`]; its `to_dict()`/`to_json()` are the `edisc edge --json` object, built
//! by the same code (`edisc::certjson`).
//!
//! The result is shaped for anytime engines too: `exact` says whether `value` is the exact
//! discrepancy, and `lower`/`upper` bound it (both equal to `value` for an exact run). Only an
//! engine that stops early with proven bounds can take a `time_limit`; none of the engines
//! here does (the `bound` engine is not in this build), so `time_limit` is refused by name.
//!
//! Wiring in an anytime engine: add it to the CLI's [`Engine`] (it is then found by name and
//! leaves `PENDING_ENGINES`), give [`EdgeResult`] its proven `lower`/`upper` and `exact` (the
//! getters are already the API; `value` stays the best line found, whose certificate
//! verifies), accept `time_limit` for it alone, and pass it the stop flag of
//! [`off_the_gil`] so that Ctrl-C ends it between steps.

use crate::convert::points_from;
use crate::run::off_the_gil;
use clap::ValueEnum;
use edge_core::{EdgeDiscrepancy, EngineError};
use edisc::certjson::{EdgeJson, rational_string};
use edisc::cmd::edge::{Engine, float_as_result};
use geom_predicates::Point;
use geom_predicates::exact::to_f64;
use num_rational::BigRational;
use pyo3::exceptions::{PyRuntimeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use std::sync::Arc;
use std::sync::atomic::AtomicBool;
use std::time::Instant;

/// The engine names `edisc.edge` takes.
pub const ENGINE_NAMES: [&str; 5] = ["auto", "sweep", "dual", "naive", "float"];

/// Engines that other work is adding; named so that asking for one says so.
const PENDING_ENGINES: [(&str, &str); 1] = [(
    "bound",
    "the branch-and-bound engine with anytime lower/upper bounds and a time limit",
)];

fn parse_engine(name: &str) -> PyResult<Engine> {
    if name == "auto" {
        return Ok(Engine::Sweep);
    }
    if let Some(e) = Engine::value_variants().iter().find(|e| e.name() == name) {
        return Ok(*e);
    }
    let known = ENGINE_NAMES.join(", ");
    Err(PyValueError::new_err(
        match PENDING_ENGINES.iter().find(|(n, _)| *n == name) {
            Some((n, what)) => {
                format!("engine '{n}' ({what}) is not in this build yet; engines: {known}")
            }
            None => format!("engine '{name}' is not known; engines: {known}"),
        },
    ))
}

/// The result of `edisc.edge`: the value, its certificate (the worst line) and statistics.
///
/// `value` is a `fractions.Fraction`; for the exact engines `exact` is True and
/// `lower == upper == value`. The `float` engine is not exact: its `value` is its rounded
/// float result, `exact` is False and `lower`/`upper` are None. `to_dict()` and `to_json()`
/// give the object `edisc edge --json` prints; `edisc.verify(points, result)` re-checks it.
#[pyclass(frozen, module = "edisc", name = "EdgeResult")]
pub struct EdgeResult {
    engine: Engine,
    result: EdgeDiscrepancy,
    seconds: f64,
}

impl EdgeResult {
    /// The library result.
    pub fn inner(&self) -> &EdgeDiscrepancy {
        &self.result
    }

    fn is_exact(&self) -> bool {
        self.engine != Engine::Float
    }

    fn json(&self) -> EdgeJson {
        let mut json = EdgeJson::new(self.engine.name(), &self.result, Some(self.seconds));
        if self.engine == Engine::Float {
            json.stats = None;
        }
        json
    }
}

#[pymethods]
impl EdgeResult {
    /// Number of points (with multiplicity).
    #[getter]
    fn n(&self) -> usize {
        self.result.certificate.n
    }

    /// The engine that computed it (`"sweep"` for `"auto"`).
    #[getter]
    fn engine(&self) -> &'static str {
        self.engine.name()
    }

    /// The edge discrepancy as a `fractions.Fraction` in lowest terms (exact when `exact`).
    #[getter]
    fn value(&self) -> BigRational {
        self.result.certificate.value.clone()
    }

    /// The float nearest to `value`.
    #[getter]
    fn value_f64(&self) -> f64 {
        to_f64(&self.result.certificate.value)
    }

    /// True when `value` is the exact edge discrepancy of the points.
    #[getter]
    fn exact(&self) -> bool {
        self.is_exact()
    }

    /// A proven lower bound of the edge discrepancy (`value` for an exact run; None when
    /// nothing is proven, as for the float engine).
    #[getter]
    fn lower(&self) -> Option<BigRational> {
        self.is_exact()
            .then(|| self.result.certificate.value.clone())
    }

    /// A proven upper bound of the edge discrepancy (`value` for an exact run; None when
    /// nothing is proven, as for the float engine).
    #[getter]
    fn upper(&self) -> Option<BigRational> {
        self.is_exact()
            .then(|| self.result.certificate.value.clone())
    }

    /// The worst line, with the fields of the `certificate` object of `edisc edge --json`:
    /// `through` (two points `(x, y)` on the line), `side` (`"left"` or `"right"` of the
    /// direction from the first to the second), `count` (points strictly on that side, plus
    /// those on the line when `counts_on_line`), `counts_on_line`, `area` (the exact area of
    /// the square on that side, a Fraction) and `kind` (which candidate line it is).
    /// `value == abs(area - Fraction(count, n))`.
    #[getter]
    fn certificate<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let c = &self.result.certificate;
        let d = PyDict::new(py);
        let [a, b] = c.through;
        d.set_item("through", ((a.x(), a.y()), (b.x(), b.y())))?;
        d.set_item("side", c.side.name())?;
        d.set_item("count", c.count)?;
        d.set_item("counts_on_line", c.counts_on_line)?;
        d.set_item("area", c.area.clone())?;
        d.set_item("kind", c.kind.name())?;
        Ok(d)
    }

    /// Filter statistics, `{"candidates": ..., "exact_evaluations": ...}` (None for the float
    /// engine, which has no filter).
    #[getter]
    fn stats<'py>(&self, py: Python<'py>) -> PyResult<Option<Bound<'py, PyDict>>> {
        if self.engine == Engine::Float {
            return Ok(None);
        }
        let d = PyDict::new(py);
        d.set_item("candidates", self.result.stats.candidates)?;
        d.set_item("exact_evaluations", self.result.stats.exact_evaluations)?;
        Ok(Some(d))
    }

    /// Wall-clock seconds the engine took (not counting the conversion of the input).
    #[getter]
    fn seconds(&self) -> f64 {
        self.seconds
    }

    /// The JSON text `edisc edge --json` prints for this result.
    fn to_json(&self) -> String {
        let mut s =
            serde_json::to_string_pretty(&self.json()).expect("serialising plain data cannot fail");
        s.push('\n');
        s
    }

    /// The object `edisc edge --json` prints, as a dict (rationals as `"p/q"` strings).
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        py.import("json")?.call_method1("loads", (self.to_json(),))
    }

    fn __repr__(&self) -> String {
        let c = &self.result.certificate;
        format!(
            "EdgeResult(n={}, engine='{}', value={} ~ {:.6e}, exact={})",
            c.n,
            self.engine.name(),
            rational_string(&c.value),
            to_f64(&c.value),
            if self.is_exact() { "True" } else { "False" }
        )
    }
}

/// Runs one engine; `Ok(None)` only when a sweep was asked to stop.
fn run_engine(
    points: &[Point],
    engine: Engine,
    threads: usize,
    memory_limit: Option<u64>,
    stop: &AtomicBool,
) -> Result<Option<EdgeDiscrepancy>, EngineError> {
    match engine {
        Engine::Sweep => primal_sweep::sweep_threads_until(points, threads, stop, |_, _| {}),
        Engine::Naive => primal_sweep::naive(points).map(Some),
        Engine::Dual => dual_arrangement::edge_discrepancy_with(
            points,
            &dual_arrangement::Options { memory_limit },
        )
        .map(Some),
        Engine::Float => float_as_result(points).map(Some),
    }
}

/// The exact edge (half-plane) discrepancy of a point set in the unit square.
///
/// `points`: anything numpy reads as an array of shape (n, 2) (numpy arrays of any memory
/// order or strides, float64 or float32, lists of (x, y) pairs), every coordinate finite and
/// in [0, 1]; duplicates count with their multiplicity. `engine`: `"auto"` (the sweep, the
/// CLI's default), `"sweep"` (O(N^2 log N) time, O(N) memory), `"dual"` (the O(N^2) dual
/// arrangement, O(N^2) memory, refused above `memory_limit_mib`, default half the machine's
/// memory), `"naive"` (O(N^3), the reference) or `"float"` (plain f64, fast and NOT exact).
/// `threads`: the sweep's threads (default all cores; the answer does not depend on it).
/// `time_limit`: seconds, for engines that stop early with bounds; none here does, so giving
/// one raises ValueError.
///
/// The GIL is released while the engine runs; Ctrl-C (KeyboardInterrupt) stops the sweep
/// within a second (the other engines cannot stop early: the call returns at once, and the
/// engine finishes on its own thread). Raises ValueError for bad input, naming the row.
#[pyfunction]
#[pyo3(signature = (points, engine = "auto", threads = None, time_limit = None, *, memory_limit_mib = None))]
pub fn edge(
    py: Python<'_>,
    points: &Bound<'_, PyAny>,
    engine: &str,
    threads: Option<i64>,
    time_limit: Option<f64>,
    memory_limit_mib: Option<u64>,
) -> PyResult<EdgeResult> {
    let engine = parse_engine(engine)?;
    let threads = match threads {
        None => std::thread::available_parallelism().map_or(1, |n| n.get()),
        Some(t) if engine != Engine::Sweep => {
            return Err(PyValueError::new_err(format!(
                "threads={t}: only the sweep engine runs on several threads, not '{}'",
                engine.name()
            )));
        }
        Some(t) if t < 1 => {
            return Err(PyValueError::new_err(format!(
                "threads={t}: at least one thread"
            )));
        }
        Some(t) => usize::try_from(t).unwrap_or(usize::MAX),
    };
    if let Some(limit) = time_limit {
        return Err(PyValueError::new_err(format!(
            "time_limit={limit}: engine '{}' cannot stop early with proven bounds, it runs to \
             the exact value; only the 'bound' engine takes a time limit, and it is not in this \
             build yet",
            engine.name()
        )));
    }
    let memory_limit =
        match memory_limit_mib {
            Some(m) => Some(m.checked_mul(1 << 20).ok_or_else(|| {
                PyValueError::new_err(format!("memory_limit_mib={m} is too large"))
            })?),
            None => None,
        };
    let pts = points_from(points)?;
    let stop = Arc::new(AtomicBool::new(false));
    let flag = Arc::clone(&stop);
    let cancellable = (engine == Engine::Sweep).then_some(stop);
    let (r, seconds) = off_the_gil(py, cancellable, move || {
        let t = Instant::now();
        let r = run_engine(&pts, engine, threads, memory_limit, &flag);
        (r, t.elapsed().as_secs_f64())
    })?;
    match r {
        Ok(Some(result)) => Ok(EdgeResult {
            engine,
            result,
            seconds,
        }),
        Ok(None) => Err(PyRuntimeError::new_err(
            "the sweep stopped without a signal: this is a bug in edisc, please report it",
        )),
        Err(e) => Err(PyValueError::new_err(dual_arrangement::describe_error(&e))),
    }
}
