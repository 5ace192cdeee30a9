//! The JSON form of an engine result and of its certificate; stable field names.
//!
//! An exact engine writes:
//! ```json
//! {"n": 2, "engine": "sweep", "exact": true, "value": "1/4", "value_f64": 0.25,
//!  "certificate": {"through": [[0.0, 0.5], [1.0, 0.5]], "side": "left", "count": 0,
//!                  "counts_on_line": false, "area": "1/2", "kind": "corner-pair"},
//!  "stats": {"candidates": 17, "exact_evaluations": 1}, "seconds": 0.0001}
//! ```
//! The bound engine (the default) adds `"search"` (its work counters) and `"points_hash"`, and
//! when stopped early has `"exact": false` with `"lower"` and `"upper"`.
//! The float engine writes `"exact": false`, no `"value"` (its value is the f64 `value_f64`
//! only) and, instead of a certificate, `"line_found"`: the line it picked, with its f64 area
//! `"area_f64"`. Nothing in it is a claim that [`parse_certificate`] accepts.
//!
//! Exact rationals are strings `"p/q"` in lowest terms (`"0/1"` for zero); coordinates are JSON
//! numbers written so that they parse back to the same binary64 values.

use edge_core::{CandidateKind, Certificate, EdgeDiscrepancy, Side};
use geom_predicates::exact::to_f64;
use geom_predicates::{Point, PointError};
use num_bigint::BigInt;
use num_rational::BigRational;
use serde::{Deserialize, Serialize};
use std::fmt;

/// The certificate as it appears in JSON.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CertificateJson {
    /// Two points on the line, `[[x, y], [x, y]]`.
    pub through: [[f64; 2]; 2],
    /// `"left"` or `"right"` of the direction from the first point to the second.
    pub side: String,
    /// Points counted on that side.
    pub count: usize,
    /// Whether points on the line are counted.
    pub counts_on_line: bool,
    /// The exact area of the square on that side, `"p/q"`.
    pub area: String,
    /// The kind of candidate line.
    pub kind: String,
}

/// The line an inexact engine found, as it appears in JSON: what that engine believes, with
/// nothing exact about it.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct FoundLineJson {
    /// Two points on the line, `[[x, y], [x, y]]`.
    pub through: [[f64; 2]; 2],
    /// The side the engine counted: always `"left"` of the first point to the second.
    pub side: String,
    /// The count the engine believes is on that side.
    pub count: usize,
    /// Whether that count includes the points on the line.
    pub counts_on_line: bool,
    /// The engine's f64 area on that side.
    pub area_f64: f64,
    /// The kind of candidate line.
    pub kind: String,
}

/// Filter statistics in JSON.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct StatsJson {
    /// Candidate lines evaluated.
    pub candidates: u64,
    /// How many needed exact (big rational) arithmetic.
    pub exact_evaluations: u64,
}

fn yes() -> bool {
    true
}

/// The output of `edisc edge --json`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(expecting = "the object `edisc edge --json` prints")]
pub struct EdgeJson {
    /// Number of points.
    pub n: usize,
    /// The engine that computed it.
    pub engine: String,
    /// Whether `value` is the exact edge discrepancy: false for the float engine (no exact
    /// value, no certificate), and for a `bound` search that stopped early (then `value` is
    /// `lower`, the certificate's exact value, and `upper` a proven upper bound). Read as
    /// `true` when absent (files written before the field existed came from exact engines).
    #[serde(default = "yes")]
    pub exact: bool,
    /// The exact edge discrepancy `"p/q"` (absent for an inexact engine).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub value: Option<String>,
    /// The nearest f64 to `value`, or an inexact engine's own f64 value.
    pub value_f64: f64,
    /// The worst line (absent for an inexact engine).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub certificate: Option<CertificateJson>,
    /// The line an inexact engine found (absent for the exact engines).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub line_found: Option<FoundLineJson>,
    /// Filter statistics (absent for engines that have none).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub stats: Option<StatsJson>,
    /// Wall-clock seconds of the computation.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub seconds: Option<f64>,
    /// A proven lower bound of the edge discrepancy, `"p/q"` (the value of the certificate's
    /// line), when the search stopped early.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub lower: Option<String>,
    /// A proven upper bound of the edge discrepancy, `"p/q"`, when the search stopped early.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub upper: Option<String>,
    /// True when a `bound` run was given a `--lower-bound` that its value did not reach:
    /// `"exact"` is then false, `"lower"` the best line found and `"upper"` a proven bound
    /// below the given one (for a shard, of the maximum over its part). Absent otherwise.
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub below_lower_bound: bool,
    /// The work of the branch-and-bound search (the `bound` engine).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub search: Option<SearchStatsJson>,
    /// The name of the point multiset (`line_bound::hash::points_hash`), written by the
    /// `bound` engine so that `edisc merge` can refuse results of different point files.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub points_hash: Option<String>,
    /// For a shard (`edge --shard I/K`): which part of the line space; `value` and the
    /// certificate are then the maximum over that part only.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub shard: Option<ShardJson>,
    /// The tasks of a run by tasks (`--checkpoint`, `--tasks`, Python's `executor=`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tasks: Option<TasksJson>,
    /// The proof of maximality written with `--proof` (bound engine only).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub proof: Option<ProofJson>,
    /// The Monte Carlo RMS error over random lines (`--rms`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rms: Option<RmsJson>,
}

/// The Monte Carlo RMS error over random lines crossing the square, in JSON.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RmsJson {
    /// The estimate of the RMS error.
    pub estimate: f64,
    /// Its 95% confidence interval.
    pub ci95: [f64; 2],
    /// The estimate of the mean square error.
    pub mean_square: f64,
    /// The standard error of the mean square.
    pub standard_error_of_mean_square: f64,
    /// Random lines sampled.
    pub lines: u64,
    /// Their seed.
    pub seed: u64,
    /// The measure the lines are drawn from.
    pub measure: String,
}

impl RmsJson {
    /// The JSON of an estimate drawn with `seed`.
    pub fn new(r: &primal_sweep::rms::RmsEstimate, seed: u64) -> RmsJson {
        RmsJson {
            estimate: r.rms,
            ci95: [r.low, r.high],
            mean_square: r.mean_square,
            standard_error_of_mean_square: r.standard_error,
            lines: r.lines,
            seed,
            measure: "motion-invariant (dp dtheta) lines meeting the unit square".into(),
        }
    }
}

/// Every JSON document the run layer prints, as text: pretty, with a final newline. The one
/// place output JSON is serialized.
pub fn to_text<T: Serialize>(value: &T) -> String {
    let mut s = serde_json::to_string_pretty(value).expect("serialising plain data cannot fail");
    s.push('\n');
    s
}

/// The proof file a bound result wrote, in JSON.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ProofJson {
    /// Where it was written.
    pub file: String,
    /// Its size in bytes.
    pub bytes: u64,
    /// The cells of both trees (two bits each).
    pub cells: u64,
    /// Seconds to write it (the search's time is `seconds`).
    pub write_seconds: f64,
}

/// Which shard a result is, in JSON.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ShardJson {
    /// The shard's index, from 0.
    pub index: usize,
    /// The number of shards.
    pub count: usize,
    /// The `--lower-bound` the shard pruned with, `"p/q"`, if any.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub lower_bound: Option<String>,
}

/// The tasks of a run by tasks, in JSON.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct TasksJson {
    /// The plan's task count.
    pub count: usize,
    /// Tasks already finished in the checkpoint when the run started (not run again).
    pub resumed: usize,
}

/// The work counters of the `bound` engine in JSON.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SearchStatsJson {
    /// Cells of the line space visited.
    pub cells_visited: u64,
    /// Point-against-line classifications.
    pub point_classifications: u64,
    /// Leaf cells evaluated exactly.
    pub leaves: u64,
    /// Candidate lines visited at the leaves.
    pub leaf_lines: u64,
    /// Exact (big rational) evaluations of `d`.
    pub exact_evaluations: u64,
    /// Whether the search gave up for the exact sweep (points on very few lines).
    #[serde(default)]
    pub sweep_fallback: bool,
    /// The classification kernel that ran (`scalar`, `avx2`: the environment variable
    /// `EDISC_SIMD` chooses; the narrowest when several ran); absent in files written before
    /// it was recorded.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub kernel: Option<String>,
}

/// A rational as `"p/q"` with `q > 0`, in lowest terms.
pub fn rational_string(r: &BigRational) -> String {
    format!("{}/{}", r.numer(), r.denom())
}

/// A rational for people: `"p/q"` in lowest terms, or the integer alone when `q = 1`
/// (`1`, not `1/1`).
///
/// ```
/// use edisc::certjson::rational_display;
/// use num_rational::BigRational;
/// assert_eq!(rational_display(&BigRational::from_integer(1.into())), "1");
/// assert_eq!(rational_display(&BigRational::new(2.into(), 8.into())), "1/4");
/// ```
pub fn rational_display(r: &BigRational) -> String {
    if r.is_integer() {
        r.numer().to_string()
    } else {
        rational_string(r)
    }
}

/// Why a JSON certificate cannot be read. Each variant names the field at fault.
#[derive(Clone, Debug, PartialEq)]
pub enum CertError {
    /// The text is not the JSON of `edisc edge --json` (the parser's message).
    Json(String),
    /// The JSON is an inexact engine's output (`"exact": false` and no `certificate`).
    NotExact {
        /// The engine that wrote it.
        engine: String,
    },
    /// A field a certificate needs is absent.
    Missing(&'static str),
    /// A field is not a rational `p/q`.
    NotRational {
        /// The field.
        field: &'static str,
        /// Its text.
        text: String,
    },
    /// A rational's denominator is zero or negative.
    Denominator {
        /// The field.
        field: &'static str,
        /// Its text.
        text: String,
    },
    /// An area or a value outside `[0, 1]`.
    OutsideUnitInterval {
        /// The field.
        field: &'static str,
        /// The value, `p/q`.
        value: String,
    },
    /// One of the two points is not a point of the unit square.
    BadPoint {
        /// Which of `through[0]`, `through[1]`.
        index: usize,
        /// Its x.
        x: f64,
        /// Its y.
        y: f64,
        /// Why it is no point.
        error: PointError,
    },
    /// The side is not `"left"` or `"right"`.
    Side(String),
    /// The candidate kind is not one of the known names.
    Kind(String),
}

impl fmt::Display for CertError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            CertError::Json(m) => write!(f, "not a certificate: {m}"),
            CertError::NotExact { engine } => write!(
                f,
                "exact: false: the {engine} engine's output is not exact and has no \
                 certificate to verify (run an exact engine: sweep, bound, dual or naive)"
            ),
            CertError::Missing(field) => write!(f, "{field}: missing"),
            CertError::NotRational { field, text } => {
                write!(f, "{field}: `{text}` is not a rational `p/q`")
            }
            CertError::Denominator { field, text } => {
                write!(f, "{field}: the denominator of `{text}` must be positive")
            }
            CertError::OutsideUnitInterval { field, value } => {
                write!(f, "{field}: {value} is outside [0, 1]")
            }
            CertError::BadPoint { index, x, y, error } => {
                write!(f, "certificate.through[{index}]: [{x}, {y}]: {error}")
            }
            CertError::Side(s) => {
                write!(f, "certificate.side: `{s}` is not \"left\" or \"right\"")
            }
            CertError::Kind(k) => write!(f, "certificate.kind: `{k}` is not a known kind"),
        }
    }
}

impl std::error::Error for CertError {}

/// Parses `"p/q"` or `"p"`; the denominator must be positive.
pub fn parse_rational(field: &'static str, s: &str) -> Result<BigRational, CertError> {
    let bad = || CertError::NotRational {
        field,
        text: s.to_string(),
    };
    let (p, q) = match s.split_once('/') {
        Some((p, q)) => (p.trim(), q.trim()),
        None => (s.trim(), "1"),
    };
    let p: BigInt = p.parse().map_err(|_| bad())?;
    let q: BigInt = q.parse().map_err(|_| bad())?;
    if q <= BigInt::from(0) {
        return Err(CertError::Denominator {
            field,
            text: s.to_string(),
        });
    }
    Ok(BigRational::new(p, q))
}

/// An area or a discrepancy lies in `[0, 1]`; anything else is not a certificate's claim (and
/// would not survive the round trip: its `value_f64` could be infinite).
fn unit_interval(field: &'static str, r: BigRational) -> Result<BigRational, CertError> {
    use num_traits::{One, Zero};
    if r < BigRational::zero() || r > BigRational::one() {
        return Err(CertError::OutsideUnitInterval {
            field,
            value: rational_string(&r),
        });
    }
    Ok(r)
}

impl EdgeJson {
    /// The fields every engine writes; the rest absent.
    fn base(engine: &str, n: usize, exact: bool, value_f64: f64, seconds: Option<f64>) -> EdgeJson {
        EdgeJson {
            n,
            engine: engine.to_string(),
            exact,
            value: None,
            value_f64,
            certificate: None,
            line_found: None,
            stats: None,
            seconds,
            lower: None,
            upper: None,
            below_lower_bound: false,
            search: None,
            points_hash: None,
            shard: None,
            tasks: None,
            proof: None,
            rms: None,
        }
    }

    /// The JSON form of an exact engine's result.
    pub fn new(engine: &str, r: &EdgeDiscrepancy, seconds: Option<f64>) -> EdgeJson {
        let c = &r.certificate;
        EdgeJson {
            value: Some(rational_string(&c.value)),
            certificate: Some(CertificateJson {
                through: c.through.map(|p| [p.x(), p.y()]),
                side: c.side.name().to_string(),
                count: c.count,
                counts_on_line: c.counts_on_line,
                area: rational_string(&c.area),
                kind: c.kind.name().to_string(),
            }),
            stats: Some(StatsJson {
                candidates: r.stats.candidates,
                exact_evaluations: r.stats.exact_evaluations,
            }),
            ..EdgeJson::base(engine, c.n, true, to_f64(&c.value), seconds)
        }
    }

    /// The JSON form of the float engine's result: an f64 value and the line it found.
    pub fn inexact(engine: &str, f: &primal_sweep::FloatLine, seconds: Option<f64>) -> EdgeJson {
        EdgeJson {
            line_found: Some(FoundLineJson {
                through: f.through.map(|p| [p.x(), p.y()]),
                side: Side::Left.name().to_string(),
                count: f.count,
                counts_on_line: f.counts_on_line,
                area_f64: f.area,
                kind: f.kind.name().to_string(),
            }),
            ..EdgeJson::base(engine, f.n, false, f.value, seconds)
        }
    }

    /// The certificate this JSON claims, validated field by field.
    ///
    /// # Errors
    /// [`CertError::NotExact`] for an inexact engine's output (no certificate: the float
    /// engine), else the first field at fault. A `bound` run that stopped early is not exact
    /// either, but its certificate (the best line found, whose value is `lower`) is one.
    pub fn to_certificate(&self) -> Result<Certificate, CertError> {
        if !self.exact && self.certificate.is_none() {
            return Err(CertError::NotExact {
                engine: self.engine.clone(),
            });
        }
        let c = self
            .certificate
            .as_ref()
            .ok_or(CertError::Missing("certificate"))?;
        let value = self.value.as_ref().ok_or(CertError::Missing("value"))?;
        let point = |index: usize| {
            let [x, y] = c.through[index];
            Point::new(x, y).map_err(|error| CertError::BadPoint { index, x, y, error })
        };
        let side = match c.side.as_str() {
            "left" => Side::Left,
            "right" => Side::Right,
            other => return Err(CertError::Side(other.to_string())),
        };
        let kind =
            CandidateKind::from_name(&c.kind).ok_or_else(|| CertError::Kind(c.kind.clone()))?;
        Ok(Certificate {
            n: self.n,
            through: [point(0)?, point(1)?],
            side,
            count: c.count,
            counts_on_line: c.counts_on_line,
            area: unit_interval(
                "certificate.area",
                parse_rational("certificate.area", &c.area)?,
            )?,
            value: unit_interval("value", parse_rational("value", value)?)?,
            kind,
        })
    }
}

/// Reads the JSON text written by `edisc edge --json`, without checking its claims.
///
/// # Errors
/// [`CertError::Json`] when it is not such JSON.
pub fn parse_edge_json(text: &str) -> Result<EdgeJson, CertError> {
    serde_json::from_str(text).map_err(|e| CertError::Json(e.to_string()))
}

/// Reads the certificate in the JSON written by `edisc edge --json`.
///
/// # Errors
/// A [`CertError`] naming the field at fault.
pub fn parse_certificate(text: &str) -> Result<Certificate, CertError> {
    parse_edge_json(text)?.to_certificate()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rationals_round_trip_in_lowest_terms() {
        let r = BigRational::new(6.into(), (-8).into());
        assert_eq!(rational_string(&r), "-3/4");
        assert_eq!(parse_rational("v", "-3/4").unwrap(), r);
        assert_eq!(rational_string(&BigRational::from_integer(0.into())), "0/1");
        assert_eq!(
            parse_rational("v", "5").unwrap(),
            BigRational::from_integer(5.into())
        );
        assert!(matches!(
            parse_rational("v", "1/0"),
            Err(CertError::Denominator { field: "v", .. })
        ));
        assert!(parse_rational("v", "x/2").is_err());
    }

    #[test]
    fn malformed_certificates_name_the_field() {
        let good = r#"{"n":1,"engine":"sweep","value":"1/2","value_f64":0.5,
            "certificate":{"through":[[0,0],[1,1]],"side":"left","count":0,"counts_on_line":false,
            "area":"1/2","kind":"corner-pair"}}"#;
        assert!(parse_certificate(good).is_ok());
        let bad_side = good.replace("\"left\"", "\"up\"");
        assert!(
            parse_certificate(&bad_side)
                .unwrap_err()
                .to_string()
                .starts_with("certificate.side")
        );
        let bad_point = good.replace("[1,1]", "[1,2]");
        assert!(
            parse_certificate(&bad_point)
                .unwrap_err()
                .to_string()
                .starts_with("certificate.through[1]")
        );
        assert!(
            parse_certificate("{")
                .unwrap_err()
                .to_string()
                .starts_with("not a certificate")
        );
    }
}

#[cfg(test)]
mod inexact_tests {
    use super::*;

    #[test]
    fn float_output_is_marked_inexact_and_has_no_certificate() {
        let p = |x, y| Point::new(x, y).unwrap();
        let pts = [p(0.1, 0.2), p(0.7, 0.3), p(0.4, 0.9)];
        let f = primal_sweep::float_sweep(&pts).unwrap();
        let json = EdgeJson::inexact("float", &f, None);
        let text = serde_json::to_string(&json).unwrap();
        assert!(text.contains("\"exact\":false"), "{text}");
        assert!(!text.contains("\"value\":") && !text.contains("\"certificate\""));
        assert!(text.contains("\"line_found\""));
        assert_eq!(
            parse_certificate(&text),
            Err(CertError::NotExact {
                engine: "float".into()
            })
        );
        let exact = EdgeJson::new("sweep", &primal_sweep::sweep(&pts).unwrap(), None);
        assert!(exact.exact && exact.line_found.is_none());
    }
}
