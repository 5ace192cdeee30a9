//! The JSON form of an engine result and of its certificate; stable field names.
//!
//! ```json
//! {"n": 2, "engine": "sweep", "value": "1/4", "value_f64": 0.25,
//!  "certificate": {"through": [[0.0, 0.5], [1.0, 0.5]], "side": "left", "count": 0,
//!                  "counts_on_line": false, "area": "1/2", "kind": "corner-pair"},
//!  "stats": {"candidates": 17, "exact_evaluations": 1}, "seconds": 0.0001}
//! ```
//! Exact rationals are strings `"p/q"` in lowest terms (`"0/1"` for zero); coordinates are JSON
//! numbers written so that they parse back to the same binary64 values.

use edge_core::{CandidateKind, Certificate, EdgeDiscrepancy, Side};
use geom_predicates::Point;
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

/// Filter statistics in JSON.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct StatsJson {
    /// Candidate lines evaluated.
    pub candidates: u64,
    /// How many needed exact (big rational) arithmetic.
    pub exact_evaluations: u64,
}

/// The output of `edisc edge --json`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct EdgeJson {
    /// Number of points.
    pub n: usize,
    /// The engine that computed it.
    pub engine: String,
    /// The exact edge discrepancy `"p/q"`.
    pub value: String,
    /// The nearest f64 to `value`.
    pub value_f64: f64,
    /// The worst line.
    pub certificate: CertificateJson,
    /// Filter statistics (absent for engines that have none).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub stats: Option<StatsJson>,
    /// Wall-clock seconds of the computation.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub seconds: Option<f64>,
}

/// A rational as `"p/q"` with `q > 0`, in lowest terms.
pub fn rational_string(r: &BigRational) -> String {
    format!("{}/{}", r.numer(), r.denom())
}

/// Why a JSON certificate cannot be read.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct CertError(pub String);

impl fmt::Display for CertError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for CertError {}

/// Parses `"p/q"` or `"p"`; the denominator must be positive.
pub fn parse_rational(field: &str, s: &str) -> Result<BigRational, CertError> {
    let bad = || CertError(format!("{field}: `{s}` is not a rational `p/q`"));
    let (p, q) = match s.split_once('/') {
        Some((p, q)) => (p.trim(), q.trim()),
        None => (s.trim(), "1"),
    };
    let p: BigInt = p.parse().map_err(|_| bad())?;
    let q: BigInt = q.parse().map_err(|_| bad())?;
    if q <= BigInt::from(0) {
        return Err(CertError(format!(
            "{field}: the denominator of `{s}` must be positive"
        )));
    }
    Ok(BigRational::new(p, q))
}

/// An area or a discrepancy lies in `[0, 1]`; anything else is not a certificate's claim (and
/// would not survive the round trip: its `value_f64` could be infinite).
fn unit_interval(field: &str, r: BigRational) -> Result<BigRational, CertError> {
    use num_traits::{One, Zero};
    if r < BigRational::zero() || r > BigRational::one() {
        return Err(CertError(format!(
            "{field}: {} is outside [0, 1]",
            rational_string(&r)
        )));
    }
    Ok(r)
}

impl EdgeJson {
    /// The JSON form of an engine result.
    pub fn new(engine: &str, r: &EdgeDiscrepancy, seconds: Option<f64>) -> EdgeJson {
        let c = &r.certificate;
        EdgeJson {
            n: c.n,
            engine: engine.to_string(),
            value: rational_string(&c.value),
            value_f64: geom_predicates::exact::to_f64(&c.value),
            certificate: CertificateJson {
                through: c.through.map(|p| [p.x(), p.y()]),
                side: c.side.name().to_string(),
                count: c.count,
                counts_on_line: c.counts_on_line,
                area: rational_string(&c.area),
                kind: c.kind.name().to_string(),
            },
            stats: Some(StatsJson {
                candidates: r.stats.candidates,
                exact_evaluations: r.stats.exact_evaluations,
            }),
            seconds,
        }
    }

    /// The certificate this JSON claims, validated field by field.
    pub fn to_certificate(&self) -> Result<Certificate, CertError> {
        let c = &self.certificate;
        let point = |k: usize| {
            let [x, y] = c.through[k];
            Point::new(x, y)
                .map_err(|e| CertError(format!("certificate.through[{k}]: [{x}, {y}]: {e}")))
        };
        let side = match c.side.as_str() {
            "left" => Side::Left,
            "right" => Side::Right,
            other => {
                return Err(CertError(format!(
                    "certificate.side: `{other}` is not \"left\" or \"right\""
                )));
            }
        };
        let kind = CandidateKind::from_name(&c.kind).ok_or_else(|| {
            CertError(format!(
                "certificate.kind: `{}` is not a known kind",
                c.kind
            ))
        })?;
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
            value: unit_interval("value", parse_rational("value", &self.value)?)?,
            kind,
        })
    }
}

/// Reads the JSON written by `edisc edge --json`.
pub fn parse_certificate(text: &str) -> Result<Certificate, CertError> {
    let json: EdgeJson =
        serde_json::from_str(text).map_err(|e| CertError(format!("not a certificate: {e}")))?;
    json.to_certificate()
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
        assert!(parse_rational("v", "1/0").is_err());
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
                .0
                .starts_with("certificate.side")
        );
        let bad_point = good.replace("[1,1]", "[1,2]");
        assert!(
            parse_certificate(&bad_point)
                .unwrap_err()
                .0
                .starts_with("certificate.through[1]")
        );
        assert!(
            parse_certificate("{")
                .unwrap_err()
                .0
                .starts_with("not a certificate")
        );
    }
}
