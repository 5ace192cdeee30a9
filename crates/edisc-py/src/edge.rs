//! `edisc.edge`: the exact edge discrepancy of a point set, and the result object.
//!
//! The engines are the CLI's (`edisc edge --engine`), run by the same library calls; `auto` is
//! the CLI's default, the bound engine on all cores (the sweep is its cross-check). The result keeps the library's
//! [`EdgeDiscrepancy`]; its `to_dict()`/`to_json()` are the `edisc edge --json` object, built
//! by the same code (`edisc::certjson`).
//!
//! The result is shaped for anytime engines too: `exact` says whether `value` is the exact
//! discrepancy, and `lower`/`upper` bound it (both equal to `value` for an exact run). Only the
//! `bound` engine stops early with proven bounds, so only it takes a `time_limit`: stopped
//! early, `exact` is False, `value == lower` is the exact value of the best line found (its
//! certificate verifies) and `upper` the search's proven bound over the lines not visited.
//! On Ctrl-C the sweep and the bound engine are stopped through the stop flag of
//! [`off_the_gil`] (the sweep between pivot chunks, the search within a few hundred cells);
//! the other engines finish on their thread, their answer dropped. Sets of at most
//! [`INLINE_POINTS`] points are evaluated on the calling thread, GIL released
//! ([`detached`]): milliseconds at most, where a thread's start and
//! wake-up cost more than the job.
//!
//! With `proof=PATH` the bound engine records its search tree (`line_bound::Options::proof`)
//! and the tree is written to `PATH` on the engine's thread, as `edisc edge --proof` does; the
//! result's `proof` (and its JSON's `"proof"`) is the CLI's [`ProofJson`]. A proof needs the
//! whole search, so it is refused with `time_limit` (the CLI's `--time-limit`; the Python
//! function has no `--gap` or `--shard`).

use crate::convert::points_from;
use crate::run::{INLINE_POINTS, detached, off_the_gil};
use clap::ValueEnum;
use edge_core::{EdgeDiscrepancy, EngineError};
use edisc::certjson::{EdgeJson, ProofJson, rational_string};
use edisc::cmd::edge::Engine;
use geom_predicates::Point;
use geom_predicates::exact::to_f64;
use num_rational::BigRational;
use pyo3::exceptions::{PyRuntimeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use std::path::PathBuf;
use std::sync::Arc;
use std::sync::atomic::AtomicBool;
use std::time::{Duration, Instant};

/// The engine names `edisc.edge` takes.
pub const ENGINE_NAMES: [&str; 6] = ["auto", "sweep", "dual", "naive", "float", "bound"];

fn parse_engine(name: &str) -> PyResult<Engine> {
    if name == "auto" {
        return Ok(Engine::Bound);
    }
    let known = ENGINE_NAMES.join(", ");
    if let Some(e) = Engine::value_variants()
        .iter()
        .find(|e| e.name() == name && ENGINE_NAMES.contains(&name))
    {
        return Ok(*e);
    }
    Err(PyValueError::new_err(format!(
        "engine '{name}' is not known; engines: {known}"
    )))
}

/// The result of `edisc.edge`: the value, its certificate (the worst line) and statistics.
///
/// `value` is a `fractions.Fraction`; for the exact engines `exact` is True and
/// `lower == upper == value`. The `float` engine is not exact: `value`, `certificate`,
/// `lower` and `upper` are None, `value_f64` is its own float result and `line_found` the line
/// it chose (its claims unchecked). `to_dict()` and `to_json()`
/// give the object `edisc edge --json` prints; `edisc.verify(points, result)` re-checks it.
/// `proof` describes the proof of maximality written with `edisc.edge(..., proof=PATH)`.
#[pyclass(frozen, module = "edisc", name = "EdgeResult")]
pub struct EdgeResult {
    engine: Engine,
    outcome: Outcome,
    seconds: f64,
    /// The proof of maximality written with `proof=`, as in the CLI's JSON.
    proof: Option<ProofJson>,
}

/// What an engine returned.
enum Outcome {
    /// An exact engine's value and certificate.
    Exact(EdgeDiscrepancy),
    /// The float engine's rounded value and the line it chose.
    Float(primal_sweep::FloatLine),
    /// The bound engine's best line and, when it stopped early, its proven upper bound; with
    /// the name of the point multiset that its JSON carries.
    Bound(line_bound::BoundOutcome, String),
}

impl EdgeResult {
    /// The exact engine's result (None for the float engine).
    pub fn exact_result(&self) -> Option<&EdgeDiscrepancy> {
        match &self.outcome {
            Outcome::Exact(r) | Outcome::Bound(line_bound::BoundOutcome { result: r, .. }, _) => {
                Some(r)
            }
            Outcome::Float(_) => None,
        }
    }

    fn is_exact(&self) -> bool {
        match &self.outcome {
            Outcome::Exact(_) => true,
            Outcome::Float(_) => false,
            Outcome::Bound(o, _) => o.upper.is_none(),
        }
    }

    fn exact_value(&self) -> Option<BigRational> {
        self.exact_result().map(|r| r.certificate.value.clone())
    }

    fn json(&self) -> EdgeJson {
        let (name, seconds) = (self.engine.name(), Some(self.seconds));
        match &self.outcome {
            Outcome::Exact(r) => EdgeJson::new(name, r, seconds),
            Outcome::Float(f) => EdgeJson::inexact(name, f, seconds),
            Outcome::Bound(o, hash) => {
                let mut json = EdgeJson::new(name, &o.result, seconds);
                edisc::cmd::edge::add_bound_fields(&mut json, o);
                json.points_hash = Some(hash.clone());
                json.proof.clone_from(&self.proof);
                json
            }
        }
    }
}

#[pymethods]
impl EdgeResult {
    /// Number of points (with multiplicity).
    #[getter]
    fn n(&self) -> usize {
        match &self.outcome {
            Outcome::Exact(r) | Outcome::Bound(line_bound::BoundOutcome { result: r, .. }, _) => {
                r.certificate.n
            }
            Outcome::Float(f) => f.n,
        }
    }

    /// The engine that computed it (`"bound"` for `"auto"`).
    #[getter]
    fn engine(&self) -> &'static str {
        self.engine.name()
    }

    /// The exact edge discrepancy as a `fractions.Fraction` in lowest terms (None for the
    /// float engine).
    #[getter]
    fn value(&self) -> Option<BigRational> {
        self.exact_value()
    }

    /// The float nearest to `value` (the float engine: its own rounded result).
    #[getter]
    fn value_f64(&self) -> f64 {
        match &self.outcome {
            Outcome::Exact(r) | Outcome::Bound(line_bound::BoundOutcome { result: r, .. }, _) => {
                to_f64(&r.certificate.value)
            }
            Outcome::Float(f) => f.value,
        }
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
        self.exact_value()
    }

    /// A proven upper bound of the edge discrepancy (`value` for an exact run; None when
    /// nothing is proven, as for the float engine).
    #[getter]
    fn upper(&self) -> Option<BigRational> {
        match &self.outcome {
            Outcome::Bound(o, _) => Some(
                o.upper
                    .clone()
                    .unwrap_or_else(|| o.result.certificate.value.clone()),
            ),
            _ => self.exact_value(),
        }
    }

    /// The worst line, with the fields of the `certificate` object of `edisc edge --json`:
    /// `through` (two points `(x, y)` on the line), `side` (`"left"` or `"right"` of the
    /// direction from the first to the second), `count` (points strictly on that side, plus
    /// those on the line when `counts_on_line`), `counts_on_line`, `area` (the exact area of
    /// the square on that side, a Fraction) and `kind` (which candidate line it is).
    /// `value == abs(area - Fraction(count, n))`. None for the float engine.
    #[getter]
    fn certificate<'py>(&self, py: Python<'py>) -> PyResult<Option<Bound<'py, PyDict>>> {
        let Some(r) = self.exact_result() else {
            return Ok(None);
        };
        let c = &r.certificate;
        let d = PyDict::new(py);
        let [a, b] = c.through;
        d.set_item("through", ((a.x(), a.y()), (b.x(), b.y())))?;
        d.set_item("side", c.side.name())?;
        d.set_item("count", c.count)?;
        d.set_item("counts_on_line", c.counts_on_line)?;
        d.set_item("area", c.area.clone())?;
        d.set_item("kind", c.kind.name())?;
        Ok(Some(d))
    }

    /// The float engine's line, as the `line_found` object of `edisc edge --json` (`through`,
    /// `side`, `count`, `counts_on_line`, `area_f64`, `kind`): its own unchecked claims. None
    /// for the exact engines, whose line is the `certificate`.
    #[getter]
    fn line_found<'py>(&self, py: Python<'py>) -> PyResult<Option<Bound<'py, PyAny>>> {
        if self.is_exact() {
            return Ok(None);
        }
        Ok(Some(self.to_dict(py)?.get_item("line_found")?))
    }

    /// Filter statistics, `{"candidates": ..., "exact_evaluations": ...}` (None for the float
    /// engine, which has no filter).
    #[getter]
    fn stats<'py>(&self, py: Python<'py>) -> PyResult<Option<Bound<'py, PyDict>>> {
        let Some(r) = self.exact_result() else {
            return Ok(None);
        };
        let d = PyDict::new(py);
        d.set_item("candidates", r.stats.candidates)?;
        d.set_item("exact_evaluations", r.stats.exact_evaluations)?;
        Ok(Some(d))
    }

    /// Wall-clock seconds the engine took (not counting the conversion of the input, nor the
    /// writing of a proof).
    #[getter]
    fn seconds(&self) -> f64 {
        self.seconds
    }

    /// The proof of maximality written with `proof=`, as the `proof` object of `edisc edge
    /// --json`: `{"file": str, "bytes": int, "cells": int, "write_seconds": float}`; None
    /// without `proof=`.
    #[getter]
    fn proof<'py>(&self, py: Python<'py>) -> PyResult<Option<Bound<'py, PyDict>>> {
        let Some(p) = &self.proof else {
            return Ok(None);
        };
        let d = PyDict::new(py);
        d.set_item("file", &p.file)?;
        d.set_item("bytes", p.bytes)?;
        d.set_item("cells", p.cells)?;
        d.set_item("write_seconds", p.write_seconds)?;
        Ok(Some(d))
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
        let value = match self.exact_value() {
            Some(v) => format!("{} ~ {:.6e}", rational_string(&v), to_f64(&v)),
            None => format!("None, value_f64={:.6e}", self.value_f64()),
        };
        format!(
            "EdgeResult(n={}, engine='{}', value={value}, exact={})",
            self.n(),
            self.engine.name(),
            if self.is_exact() { "True" } else { "False" }
        )
    }
}

/// Runs one engine; `Ok(None)` only when a sweep was asked to stop. `proof`: the bound engine
/// records its search tree.
fn run_engine(
    points: &[Point],
    engine: Engine,
    threads: usize,
    memory_limit: Option<u64>,
    time_limit: Option<Duration>,
    proof: bool,
    stop: &Arc<AtomicBool>,
) -> Result<Option<Outcome>, EngineError> {
    let exact = match engine {
        Engine::Float => {
            return primal_sweep::float_sweep(points).map(|f| Some(Outcome::Float(f)));
        }
        Engine::Bound => {
            let opts = line_bound::Options {
                deadline: time_limit.map(|d| Instant::now() + d),
                threads,
                // Raised on Ctrl-C: the search stops within a few hundred cells (its answer,
                // an interval, is dropped with the call).
                stop: Some(Arc::clone(stop)),
                proof,
                ..line_bound::Options::default()
            };
            return line_bound::bound_with(points, &opts).map(|o| {
                let hash = line_bound::shard::points_hash(points);
                Some(Outcome::Bound(o, hash))
            });
        }
        Engine::Sweep => primal_sweep::sweep_threads_until(points, threads, stop, |_, _| {}),
        Engine::Naive => primal_sweep::naive(points).map(Some),
        Engine::Dual => dual_arrangement::edge_discrepancy_with(
            points,
            &dual_arrangement::Options { memory_limit },
        )
        .map(Some),
    };
    exact.map(|r| r.map(Outcome::Exact))
}

/// The exact edge (half-plane) discrepancy of a point set in the unit square.
///
/// `points`: anything numpy reads as an array of shape (n, 2) (numpy arrays of any memory
/// order or strides, float64 or float32, lists of (x, y) pairs), every coordinate finite and
/// in [0, 1]; duplicates count with their multiplicity. `engine`: `"auto"` (the bound
/// engine, the CLI's default), `"bound"` (branch and bound over the space of lines: exact,
/// output-sensitive, fast at 10^5 points and more, and never much slower than the sweep),
/// `"sweep"` (O(N^2 log N) time, O(N) memory: the cross-check), `"dual"` (the O(N^2) dual
/// arrangement, O(N^2) memory, refused above `memory_limit_mib`, default half the machine's
/// memory), `"naive"` (O(N^3), the reference) or `"float"` (plain f64, fast and NOT exact: no
/// value or certificate, only `value_f64` and `line_found`).
/// `threads`: the sweep's or the bound engine's threads (default all cores; the answer does
/// not depend on it). `time_limit`: seconds, for the bound engine only (`"auto"`
/// included): stopped early, the result has `exact=False` and a proven interval
/// `lower <= D <= upper`.
/// `proof`: a path (str or os.PathLike); the bound engine (`"auto"` included) records its
/// search tree and writes it there, a proof that no line is worse than the certificate's
/// (`edisc.verify(points, result, proof=path)` or `edisc verify POINTS CERT --proof PATH`
/// replays it); `result.proof` describes the file. It needs the whole search: refused with
/// `time_limit` and with the other engines. The tree takes a few bits per cell of memory until
/// it is written; a search that gives up for the sweep proves its value by one leaf per root.
///
/// The GIL is released while the engine runs; Ctrl-C (KeyboardInterrupt) stops the sweep and
/// the bound engine within a second (the other engines cannot stop early: the call returns at
/// once, and the engine finishes on its own thread). Raises ValueError for bad input, naming
/// the row, and OSError when the proof cannot be written.
#[pyfunction]
#[pyo3(signature = (points, engine = "auto", threads = None, time_limit = None, *, memory_limit_mib = None, proof = None))]
pub fn edge(
    py: Python<'_>,
    points: &Bound<'_, PyAny>,
    engine: &str,
    threads: Option<i64>,
    time_limit: Option<f64>,
    memory_limit_mib: Option<u64>,
    proof: Option<PathBuf>,
) -> PyResult<EdgeResult> {
    let engine = parse_engine(engine)?;
    if let Some(path) = &proof {
        if engine != Engine::Bound {
            return Err(PyValueError::new_err(format!(
                "proof={:?}: only the 'bound' engine (and 'auto', which is it) writes a proof \
                 of maximality, not '{}'",
                path.display().to_string(),
                engine.name()
            )));
        }
        if let Some(limit) = time_limit {
            return Err(PyValueError::new_err(format!(
                "proof={:?}: a proof needs the whole search to finish: it cannot be combined \
                 with time_limit={limit}",
                path.display().to_string()
            )));
        }
    }
    let threads = match threads {
        None => std::thread::available_parallelism().map_or(1, |n| n.get()),
        Some(t) if !matches!(engine, Engine::Sweep | Engine::Bound) => {
            return Err(PyValueError::new_err(format!(
                "threads={t}: only the sweep and bound engines run on several threads, not '{}'",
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
    let time_limit = match time_limit {
        None => None,
        Some(limit) if engine != Engine::Bound => {
            return Err(PyValueError::new_err(format!(
                "time_limit={limit}: engine '{}' cannot stop early with proven bounds, it runs \
                 to the exact value; only the 'bound' engine (and 'auto', which is it) takes a \
                 time limit",
                engine.name()
            )));
        }
        Some(limit) if limit.is_finite() && (0.0..=1e9).contains(&limit) => {
            Some(Duration::from_secs_f64(limit))
        }
        Some(limit) => {
            return Err(PyValueError::new_err(format!(
                "time_limit={limit}: give a number of seconds between 0 and 1e9"
            )));
        }
    };
    let memory_limit =
        match memory_limit_mib {
            Some(m) => Some(m.checked_mul(1 << 20).ok_or_else(|| {
                PyValueError::new_err(format!("memory_limit_mib={m} is too large"))
            })?),
            None => None,
        };
    let pts = points_from(points)?;
    let pts_len = pts.len();
    let stop = Arc::new(AtomicBool::new(false));
    let flag = Arc::clone(&stop);
    let cancellable = matches!(engine, Engine::Sweep | Engine::Bound).then_some(stop);
    let job = move || {
        let t = Instant::now();
        let mut r = run_engine(
            &pts,
            engine,
            threads,
            memory_limit,
            time_limit,
            proof.is_some(),
            &flag,
        );
        let seconds = t.elapsed().as_secs_f64();
        // Written here, off the GIL; the tree is freed once written.
        let written = match (&proof, &mut r) {
            (Some(path), Ok(Some(Outcome::Bound(o, _)))) => Some(crate::proof::write(path, o)),
            _ => None,
        };
        (r, seconds, written)
    };
    let (r, seconds, written) = if pts_len <= INLINE_POINTS {
        detached(py, job)?
    } else {
        off_the_gil(py, cancellable, job)?
    };
    match r {
        Ok(Some(outcome)) => Ok(EdgeResult {
            engine,
            outcome,
            seconds,
            proof: written.transpose()?,
        }),
        Ok(None) => Err(PyRuntimeError::new_err(
            "the sweep stopped without a signal: this is a bug in edisc, please report it",
        )),
        Err(e) => Err(PyValueError::new_err(dual_arrangement::describe_error(&e))),
    }
}
