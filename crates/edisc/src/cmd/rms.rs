//! `edisc edge --rms`: adds the Monte Carlo RMS error over random lines crossing the square
//! ([`primal_sweep::rms`]) to the output of `edisc edge`, as text lines or as an `rms` object in
//! its JSON.

use super::Failure;
use geom_predicates::Point;
use primal_sweep::rms::{RmsEstimate, rms_error};
use std::fmt::Write as _;

/// The estimate for `points` with `lines` random lines drawn from the patterns' seeded stream
/// (`sampling_patterns::rng::PatternRng`).
pub fn estimate(points: &[Point], lines: u64, seed: u64) -> Result<RmsEstimate, Failure> {
    if lines < 2 {
        return Err(Failure::BadInput("--rms-lines must be at least 2".into()));
    }
    let mut rng = sampling_patterns::rng::PatternRng::from_seed(seed);
    rms_error(points, lines, || rng.unit())
        .map_err(|e| Failure::BadInput(dual_arrangement::describe_error(&e)))
}

/// `edge_output` (text, or JSON when `json`) with the RMS estimate added.
pub fn with_rms(
    edge_output: String,
    r: &RmsEstimate,
    seed: u64,
    json: bool,
) -> Result<String, Failure> {
    if json {
        let mut v: serde_json::Value = serde_json::from_str(&edge_output)
            .map_err(|e| Failure::BadInput(format!("bug: edge JSON does not parse: {e}")))?;
        v["rms"] = serde_json::json!({
            "estimate": r.rms,
            "ci95": [r.low, r.high],
            "mean_square": r.mean_square,
            "standard_error_of_mean_square": r.standard_error,
            "lines": r.lines,
            "seed": seed,
            "measure": "motion-invariant (dp dtheta) lines meeting the unit square",
        });
        let mut s = serde_json::to_string_pretty(&v).expect("plain data");
        s.push('\n');
        return Ok(s);
    }
    let mut s = edge_output;
    let _ = writeln!(
        s,
        "  RMS error over random lines crossing the square: {:.6e} (95% CI {:.6e} .. {:.6e}; \
         Monte Carlo, {} lines, seed {})",
        r.rms, r.low, r.high, r.lines, seed
    );
    Ok(s)
}
