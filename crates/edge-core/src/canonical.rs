//! The canonical certificate: which of the lines of maximal `d` every engine reports, and how.
//!
//! Several lines may attain the edge discrepancy, and one line has many descriptions (any two
//! of its points, either direction, the counts of either side). So that the certificate is a
//! function of the point multiset alone, whatever the engine, the thread count, the shard
//! split or a fallback, two rules fix it:
//!
//! - **Which line**: among lines of equal exact `d`, the least by [`line_order`], an exact
//!   order of lines as point sets (not as descriptions): non-vertical lines `y = m x + c` by
//!   `m`, then `c`, before vertical ones by `x`. Every engine breaks its ties by it
//!   (`Contender::wins_tie` of [`Candidate`](crate::Candidate)), and the minimum over a set
//!   of lines does not depend on the order they are seen in or on how the set is split.
//! - **How it is written**: [`canonical_certificate`] rewrites the chosen line through its
//!   two least data points (by the bits of `x`, then `y`), or, with one data point `p` on it,
//!   through `p` and the least of the corners, `p`'s special-slope chord ends and `p`'s
//!   vertical ends on it, or, with none, through its two least corners; the counted side is
//!   the left of the first point to the second. Every description of one line gives the
//!   same certificate.
//!
//! Exact throughout: the order compares rationals, membership on the line is an exact
//! orientation.

use crate::{CandidateKind, Certificate, line_discrepancy};
use geom_predicates::exact::rational;
use geom_predicates::{Orientation, Point, orient, special_chords};
use num_rational::BigRational;
use std::cmp::Ordering;

/// The exact order of lines (each given by two distinct points on it) as point sets:
/// non-vertical lines `y = m x + c` by slope `m`, then intercept `c`, all before vertical
/// lines, which go by `x`. Two descriptions of one line are `Equal`.
///
/// ```
/// use edge_core::canonical::line_order;
/// use geom_predicates::Point;
/// use std::cmp::Ordering;
/// let p = |x, y| Point::new(x, y).unwrap();
/// let diagonal = [p(0.0, 0.0), p(1.0, 1.0)];
/// assert_eq!(line_order(diagonal, [p(0.75, 0.75), p(0.25, 0.25)]), Ordering::Equal);
/// assert_eq!(line_order([p(0.0, 0.5), p(1.0, 0.5)], diagonal), Ordering::Less);
/// assert_eq!(line_order(diagonal, [p(0.5, 0.0), p(0.5, 1.0)]), Ordering::Less);
/// ```
pub fn line_order(a: [Point; 2], b: [Point; 2]) -> Ordering {
    line_key(a).cmp(&line_key(b))
}

/// The certificate of the best of several parts' results (shards, pivot subsets, ranges of
/// lines of one point set): the largest exact value, ties to the least line by
/// [`line_order`]. When the parts' candidate lines make up all of a run's, it is that run's
/// certificate (the rule every engine applies to its own lines).
pub fn best_of<'a>(parts: impl IntoIterator<Item = &'a Certificate>) -> Option<&'a Certificate> {
    parts.into_iter().max_by(|a, b| {
        a.value
            .cmp(&b.value)
            .then_with(|| line_order(b.through, a.through))
    })
}

/// `(false, m, c)` for `y = m x + c`, `(true, x, 0)` for a vertical line.
fn line_key([a, b]: [Point; 2]) -> (bool, BigRational, BigRational) {
    if a.x() == b.x() {
        return (true, rational(a.x()), BigRational::default());
    }
    let (ax, ay) = (rational(a.x()), rational(a.y()));
    let m = (rational(b.y()) - &ay) / (rational(b.x()) - &ax);
    let c = ay - &m * ax;
    (false, m, c)
}

/// The total order of points that picks the certificate's points: the bits of `x`, then of
/// `y` (coordinates are non-negative, so this is the numeric order).
fn point_key(p: Point) -> (u64, u64) {
    (p.x().to_bits(), p.y().to_bits())
}

/// The certificate of the line of `cert` written canonically for `points` (module doc):
/// the same line and value, through its least points, counting the left of the first to the
/// second, with the kind of candidate it is (data points first). A line that is no candidate
/// (an approximate method's, through at most one data point and nothing else the module doc
/// names) keeps its own two points, in the order of their coordinates. O(N) exact
/// orientations.
///
/// # Panics
/// If `cert` is not a certificate of these points (its value not its line's).
pub fn canonical_certificate(points: &[Point], cert: &Certificate) -> Certificate {
    let [a, b] = cert.through;
    let on = |q: Point| orient(a, b, q) == Orientation::Collinear;
    let mut data: Vec<Point> = points.iter().copied().filter(|&q| on(q)).collect();
    data.sort_unstable_by_key(|&q| point_key(q));
    data.dedup();
    // The least point of `pts` on the line other than `p`, with the kind it makes.
    let least_on = |pts: &[Point], not: Option<Point>, kind: CandidateKind| {
        pts.iter()
            .copied()
            .filter(|&q| Some(q) != not && on(q))
            .min_by_key(|&q| point_key(q))
            .map(|q| (q, kind))
    };
    let sorted = |mut pair: [Point; 2]| {
        pair.sort_unstable_by_key(|&q| point_key(q));
        pair
    };
    let (through, kind) = match data.as_slice() {
        [p, q, ..] => ([*p, *q], CandidateKind::PointPair),
        [p] => {
            let p = *p;
            let chord_ends: Vec<Point> = special_chords(p).flat_map(|(e, f)| [e, f]).collect();
            let vertical: Vec<Point> = if a.x() == b.x() {
                [0.0, 1.0]
                    .map(|y| Point::new(p.x(), y).expect("0 and 1 are in range"))
                    .to_vec()
            } else {
                Vec::new()
            };
            least_on(&Point::CORNERS, Some(p), CandidateKind::PointCorner)
                .or_else(|| least_on(&chord_ends, Some(p), CandidateKind::SpecialSlope))
                .or_else(|| least_on(&vertical, Some(p), CandidateKind::Vertical))
                .map_or((sorted(cert.through), cert.kind), |(e, kind)| {
                    (sorted([p, e]), kind)
                })
        }
        [] => match least_on(&Point::CORNERS, None, CandidateKind::CornerPair) {
            Some((c0, _)) => least_on(&Point::CORNERS, Some(c0), CandidateKind::CornerPair)
                .map_or((sorted(cert.through), cert.kind), |(c1, kind)| {
                    ([c0, c1], kind)
                }),
            None => (sorted(cert.through), cert.kind),
        },
    };
    let [a, b] = through;
    let line = line_discrepancy(points, a, b).expect("a certificate's points are distinct");
    assert_eq!(
        line.value, cert.value,
        "bug: the canonical form of a line has another value"
    );
    line.certificate(points.len(), through, kind)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p(x: f64, y: f64) -> Point {
        Point::new(x, y).unwrap()
    }

    /// The certificate of the line through `a` and `b` as an engine would write it.
    fn described(points: &[Point], a: Point, b: Point) -> Certificate {
        let l = line_discrepancy(points, a, b).unwrap();
        l.certificate(points.len(), [a, b], CandidateKind::PointPair)
    }

    #[test]
    fn every_description_of_a_line_gives_one_certificate() {
        // Three points on y = x / 2 + 1/4, and two off it.
        let on = [p(0.0, 0.25), p(0.5, 0.5), p(1.0, 0.75)];
        let points = [on[1], p(0.2, 0.9), on[2], p(0.7, 0.1), on[0], on[1]];
        let want = canonical_certificate(&points, &described(&points, on[0], on[1]));
        assert_eq!(want.through, [on[0], on[1]]);
        assert_eq!(want.kind, CandidateKind::PointPair);
        for a in on {
            for b in on {
                if a != b {
                    let c = canonical_certificate(&points, &described(&points, a, b));
                    assert_eq!(c, want, "through {a:?}, {b:?}");
                }
            }
        }
    }

    #[test]
    fn a_line_through_one_data_point_is_written_with_its_least_other_point() {
        let q = p(0.25, 0.75);
        let points = [q, p(0.9, 0.2)];
        // Through q and the corner (0, 1).
        let c = canonical_certificate(&points, &described(&points, q, p(0.0, 1.0)));
        assert_eq!(
            (c.through, c.kind),
            ([p(0.0, 1.0), q], CandidateKind::PointCorner)
        );
        // Through q and its chord end (0, 1/2), described from the other end (1/2, 1).
        let c = canonical_certificate(&points, &described(&points, p(0.5, 1.0), q));
        assert_eq!(
            (c.through, c.kind),
            ([p(0.0, 0.5), q], CandidateKind::SpecialSlope)
        );
        // Its vertical.
        let c = canonical_certificate(&points, &described(&points, p(0.25, 1.0), q));
        assert_eq!(
            (c.through, c.kind),
            ([p(0.25, 0.0), q], CandidateKind::Vertical)
        );
        // A diagonal with no data point: through its two corners, least first.
        let c = canonical_certificate(&points, &described(&points, p(1.0, 1.0), p(0.0, 0.0)));
        assert_eq!(
            (c.through, c.kind),
            ([p(0.0, 0.0), p(1.0, 1.0)], CandidateKind::CornerPair)
        );
    }

    #[test]
    fn a_line_that_is_no_candidate_keeps_its_points() {
        let points = [p(0.3, 0.3)];
        let c = canonical_certificate(&points, &described(&points, p(0.6, 0.1), p(0.1, 0.2)));
        assert_eq!(c.through, [p(0.1, 0.2), p(0.6, 0.1)]);
    }

    #[test]
    fn the_line_order_is_by_slope_then_intercept_with_verticals_last() {
        use Ordering::*;
        let h = [p(0.0, 0.5), p(1.0, 0.5)];
        let h_low = [p(0.2, 0.25), p(0.9, 0.25)];
        let steep = [p(0.5, 0.0), p(0.6, 1.0)];
        let v = [p(0.5, 0.0), p(0.5, 1.0)];
        let v_left = [p(0.25, 0.0), p(0.25, 1.0)];
        assert_eq!(line_order(h_low, h), Less);
        assert_eq!(line_order(h, steep), Less);
        assert_eq!(line_order(steep, v), Less);
        assert_eq!(line_order(v_left, v), Less);
        assert_eq!(line_order([v[1], v[0]], v), Equal);
    }
}
