//! Exact lower bounds from a subset of the lines: what the approximate methods compute.
//!
//! Each bound is the exact maximum of `d(L)` over the lines it is given, with a certificate that
//! verifies; it is at most the edge discrepancy and reaches it when the lines include a worst one.

use edge_core::{BestLine, Candidate, CandidateKind, EdgeDiscrepancy, EngineError, count_left};
use geom_predicates::Point;

/// The exact maximum of `d(L)` over the given lines (pairs of distinct points of the square),
/// each counted directly, and the six lines through two corners (so that there is always a
/// line): O(K N). Pairs of equal points are skipped.
pub fn lines_bound(
    points: &[Point],
    lines: &[(Point, Point)],
) -> Result<EdgeDiscrepancy, EngineError> {
    if points.is_empty() {
        return Err(EngineError::EmptyInput);
    }
    let mut best = BestLine::new(points.len());
    for &(a, b) in lines {
        if a != b {
            best.offer(Candidate {
                through: [a, b],
                counts: count_left(points, a, b),
                kind: CandidateKind::PointPair,
            });
        }
    }
    best.offer_corner_pairs(points);
    best.into_result(points)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_bound_from_some_lines_is_at_most_the_exact_value() {
        let p = |x, y| Point::new(x, y).unwrap();
        let pts = [p(0.1, 0.2), p(0.8, 0.3), p(0.4, 0.9), p(0.35, 0.5)];
        let exact = crate::sweep(&pts).unwrap().certificate.value;
        let lines = [(p(0.0, 0.5), p(1.0, 0.5)), (p(0.3, 0.0), p(0.3, 1.0))];
        let b = lines_bound(&pts, &lines).unwrap();
        assert!(b.certificate.value <= exact);
        assert!(edge_verify_free_check(&pts, &b));
    }

    /// The bound's certificate is the exact `d` of one of the given lines.
    fn edge_verify_free_check(pts: &[Point], b: &EdgeDiscrepancy) -> bool {
        let [a, c] = b.certificate.through;
        edge_core::line_discrepancy(pts, a, c).unwrap().value == b.certificate.value
    }
}
