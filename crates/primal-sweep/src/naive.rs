//! The O(N^3) reference: every candidate line of the notes, section 2, counted directly.
//!
//! Candidates: the line through each pair of distinct points of `P ∪ corners` (the six
//! corner-corner lines included), the special-slope chord of each point for each corner, and
//! the vertical lines `x = x_i`, `x = 0`, `x = 1`. Each is counted by exact orientation of every
//! point (O(N)) and evaluated through the kernel's filtered maximum. Nothing is shared with the
//! sweep but the kernel.

use edge_core::{BestLine, Candidate, CandidateKind, EdgeDiscrepancy, EngineError, count_left};
use geom_predicates::{Point, special_chords, vertical_chord};

/// The edge discrepancy by brute force over all candidate lines. O(N^3) time, O(N) memory.
pub fn naive(points: &[Point]) -> Result<EdgeDiscrepancy, EngineError> {
    if points.is_empty() {
        return Err(EngineError::EmptyInput);
    }
    let mut distinct = points.to_vec();
    distinct.sort_unstable();
    distinct.dedup();
    let mut best = BestLine::new(points.len());
    let mut offer = |a: Point, b: Point, kind: CandidateKind| {
        best.offer(Candidate {
            through: [a, b],
            counts: count_left(points, a, b),
            kind,
        })
    };
    for (i, &a) in distinct.iter().enumerate() {
        for &b in &distinct[i + 1..] {
            offer(a, b, CandidateKind::PointPair);
        }
        for c in Point::CORNERS {
            if c != a {
                offer(a, c, CandidateKind::PointCorner);
            }
        }
        for (e, f) in special_chords(a) {
            offer(e, f, CandidateKind::SpecialSlope);
        }
    }
    let mut xs: Vec<f64> = distinct.iter().map(|p| p.x()).chain([0.0, 1.0]).collect();
    xs.sort_by(f64::total_cmp);
    xs.dedup();
    for x in xs {
        let (a, b) = vertical_chord(x);
        offer(a, b, CandidateKind::Vertical);
    }
    best.offer_corner_pairs(points);
    best.into_result()
}
