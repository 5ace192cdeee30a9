//! The O(N^3) reference: every candidate line of the notes, section 2, counted directly.
//!
//! Candidates: the line through each pair of distinct points of `P ∪ corners` (the six
//! corner-corner lines included), the special-slope chord of each point for each corner, and
//! the vertical lines `x = x_i`, `x = 0`, `x = 1`. Each is counted by exact orientation of every
//! point (O(N)) and evaluated through the kernel's filtered maximum. Nothing is shared with the
//! sweep but the kernel.

use edge_core::{BestLine, Candidate, CandidateKind, EdgeDiscrepancy, EngineError, count_left};
use geom_predicates::{Point, special_chords, vertical_chord};
use std::sync::atomic::{AtomicBool, Ordering};

/// The edge discrepancy by brute force over all candidate lines. O(N^3) time, O(N) memory.
pub fn naive(points: &[Point]) -> Result<EdgeDiscrepancy, EngineError> {
    naive_with_progress(points, |_, _| {})
}

/// [`naive`], calling `progress(done, total)` after each distinct point's candidate lines,
/// with `done` and `total` counted in candidate lines (each costs the same O(N) count), so
/// the fraction done is the fraction of the time spent.
///
/// ```
/// use geom_predicates::Point;
/// let pts = [Point::new(0.25, 0.5).unwrap(), Point::new(0.75, 0.5).unwrap()];
/// let mut last = (0, 0);
/// let r = primal_sweep::naive_with_progress(&pts, |done, total| last = (done, total)).unwrap();
/// assert_eq!(last.0, last.1);
/// assert_eq!(r.certificate.value, primal_sweep::naive(&pts).unwrap().certificate.value);
/// ```
pub fn naive_with_progress(
    points: &[Point],
    progress: impl FnMut(u64, u64),
) -> Result<EdgeDiscrepancy, EngineError> {
    let never = AtomicBool::new(false);
    naive_until(points, &never, progress).map(|r| r.expect("never stopped"))
}

/// [`naive_with_progress`] that stops when `stop` is raised (read after each distinct
/// point's candidate lines, O(N^2) work): `Ok(None)` then.
///
/// ```
/// use std::sync::atomic::AtomicBool;
/// use geom_predicates::Point;
/// let pts = [Point::new(0.25, 0.5).unwrap()];
/// assert!(primal_sweep::naive_until(&pts, &AtomicBool::new(true), |_, _| {}).unwrap().is_none());
/// assert!(primal_sweep::naive_until(&pts, &AtomicBool::new(false), |_, _| {}).unwrap().is_some());
/// ```
///
/// # Errors
/// [`EngineError::EmptyInput`] for no points.
pub fn naive_until(
    points: &[Point],
    stop: &AtomicBool,
    mut progress: impl FnMut(u64, u64),
) -> Result<Option<EdgeDiscrepancy>, EngineError> {
    if points.is_empty() {
        return Err(EngineError::EmptyInput);
    }
    let mut distinct = points.to_vec();
    distinct.sort_unstable();
    distinct.dedup();
    let m = distinct.len() as u64;
    // Pairs, point-corner lines, special chords (at most 4 per point) and verticals.
    let total = m * m.saturating_sub(1) / 2 + 8 * m + m + 2;
    let mut done = 0u64;
    let mut best = BestLine::new(points.len());
    let mut offer = |a: Point, b: Point, kind: CandidateKind| {
        best.offer(Candidate {
            through: [a, b],
            counts: count_left(points, a, b),
            kind,
        })
    };
    for (i, &a) in distinct.iter().enumerate() {
        if stop.load(Ordering::Relaxed) {
            return Ok(None);
        }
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
        done += (m - 1 - i as u64) + 8;
        progress(done, total);
    }
    let mut xs: Vec<f64> = distinct.iter().map(|p| p.x()).chain([0.0, 1.0]).collect();
    xs.sort_by(f64::total_cmp);
    xs.dedup();
    for x in xs {
        let (a, b) = vertical_chord(x);
        offer(a, b, CandidateKind::Vertical);
    }
    progress(total, total);
    best.offer_corner_pairs(points);
    best.into_result(points).map(Some)
}
