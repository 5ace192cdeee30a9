//! `edisc.generate`: every pattern of `edisc gen`, by the same catalogue
//! (`edisc::cmd::generate`), as an `(n, 2)` float64 numpy array.
//!
//! The options are those of `edisc gen`, as keyword arguments; an option the pattern does not
//! use is refused (the CLI ignores it), so a misspelt or misplaced option never passes
//! silently.

use crate::convert::points_to_array;
use crate::run::off_the_gil;
use clap::ValueEnum;
use edisc::cmd::generate::{Pattern, PatternOptions};
use numpy::PyArray2;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyDict;

/// The pattern names, as `edisc gen` spells them.
pub fn pattern_names() -> Vec<String> {
    Pattern::value_variants()
        .iter()
        .filter_map(|p| p.to_possible_value())
        .map(|v| v.get_name().to_string())
        .collect()
}

fn parse_pattern(name: &str) -> PyResult<Pattern> {
    Pattern::from_str(name, false).map_err(|_| {
        PyValueError::new_err(format!(
            "pattern '{name}' is not known; patterns: {}",
            pattern_names().join(", ")
        ))
    })
}

/// The options and the one pattern each applies to.
const OPTIONS: [(&str, Pattern); 5] = [
    ("radius", Pattern::Dart),
    ("max_attempts", Pattern::Dart),
    ("generator", Pattern::Rank1),
    ("candidates", Pattern::Online),
    ("iterations", Pattern::Offline),
];

fn name_of(p: Pattern) -> String {
    p.to_possible_value()
        .map(|v| v.get_name().to_string())
        .unwrap_or_default()
}

fn parse_options(
    pattern: Pattern,
    options: Option<&Bound<'_, PyDict>>,
) -> PyResult<PatternOptions> {
    let mut opts = PatternOptions::default();
    let Some(options) = options else {
        return Ok(opts);
    };
    for (key, value) in options.iter() {
        let key: String = key.extract()?;
        let Some(&(_, owner)) = OPTIONS.iter().find(|(k, _)| *k == key) else {
            return Err(PyValueError::new_err(format!(
                "option '{key}' is not known; options: {}",
                OPTIONS
                    .map(|(k, p)| format!("{k} ({})", name_of(p)))
                    .join(", ")
            )));
        };
        if owner != pattern {
            return Err(PyValueError::new_err(format!(
                "option '{key}' applies to pattern '{}' only, not '{}'",
                name_of(owner),
                name_of(pattern)
            )));
        }
        let bad = |e: PyErr| PyValueError::new_err(format!("option '{key}': {e}"));
        match key.as_str() {
            "radius" => opts.radius = value.extract().map_err(bad)?,
            "max_attempts" => opts.max_attempts = value.extract().map_err(bad)?,
            "generator" => {
                let (a, b): (u64, u64) = value.extract().map_err(bad)?;
                opts.generator = Some([a, b]);
            }
            "candidates" => opts.candidates = value.extract().map_err(bad)?,
            "iterations" => opts.iterations = value.extract().map_err(bad)?,
            _ => unreachable!("every name of OPTIONS is handled"),
        }
    }
    Ok(opts)
}

/// A sampling pattern of `n` points as an (n, 2) float64 numpy array.
///
/// `pattern`: any pattern of `edisc gen` (see `edisc.PATTERNS`): `uniform`/`poisson`,
/// `grid` (n a square), `jittered`, `zaremba`, `hammersley`, `halton`, `sobol`, `fibonacci`
/// (n a Fibonacci number), `rank1` (needs `generator=(g1, g2)`), `r2`, `n-rooks`, `dart`
/// (`radius=` relative to the densest packing, `max_attempts=`), and the Monte Carlo searches
/// `online` (`candidates=`) and `offline` (`iterations=`). `seed` drives the random patterns
/// (the same seed gives the same points as `edisc gen --seed`, on every platform); the
/// deterministic ones ignore it. Raises ValueError for parameters that give no pattern.
/// The GIL is released while the points are made.
#[pyfunction]
#[pyo3(signature = (pattern, n, seed = 1, **options))]
pub fn generate<'py>(
    py: Python<'py>,
    pattern: &str,
    n: i64,
    seed: u64,
    options: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let pattern = parse_pattern(pattern)?;
    if n < 1 {
        return Err(PyValueError::new_err(format!(
            "n={n}: a pattern has at least one point"
        )));
    }
    let n = usize::try_from(n).unwrap_or(usize::MAX);
    let opts = parse_options(pattern, options)?;
    let pts = off_the_gil(py, None, move || {
        edisc::cmd::generate::generate(pattern, n, seed, &opts)
    })?
    .map_err(|e| PyValueError::new_err(e.to_string()))?;
    points_to_array(py, &pts)
}
