//! The exact discrepancy `d(L)` of one line, and its float filter.
//!
//! For a line `L` and the region `R` strictly left of it, with `A` the area of `R`,
//! `C_open` the number of points in `R` and `C_closed` the number in `R` or on `L`,
//! `d(L) = max(A - C_open / N, C_closed / N - A)` (notes, section 1). The other side gives the
//! same value.

use crate::{CandidateKind, Certificate, Side};
use geom_predicates::exact::U;
use geom_predicates::{
    AREA_ERROR, DegenerateSegment, Enclosure, Orientation, Point, area_left_enclosure,
    area_left_exact, orient,
};
use num_bigint::BigInt;
use num_rational::BigRational;

/// Proven bound on the error of [`d_f64`] given an area within [`AREA_ERROR`]: the rounded
/// `k / N` adds `u/2`, the subtraction `u (1 + 2^-46)`, so `AREA_ERROR + 2u` suffices; the bound
/// is `136 u`, about `1.5e-14`.
pub const D_ERROR: f64 = AREA_ERROR + 8.0 * U;

/// The points strictly left of a directed line and those on it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct SideCounts {
    /// Points strictly left of the line.
    pub open: usize,
    /// Points left of or on the line.
    pub closed: usize,
}

/// Counts the points strictly left of `a -> b` and on it, with exact orientation. O(N).
pub fn count_left(points: &[Point], a: Point, b: Point) -> SideCounts {
    let (mut left, mut on) = (0, 0);
    for &p in points {
        match orient(a, b, p) {
            Orientation::CounterClockwise => left += 1,
            Orientation::Collinear => on += 1,
            Orientation::Clockwise => {}
        }
    }
    SideCounts {
        open: left,
        closed: left + on,
    }
}

/// The exact discrepancy of one line, with what it was made of.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct LineDiscrepancy {
    /// `d(L)`, exact and reduced.
    pub value: BigRational,
    /// The exact area strictly left of the line.
    pub area: BigRational,
    /// The counts on the left side.
    pub counts: SideCounts,
    /// True when `C_closed / N - A` is the larger term (points on the line counted), false when
    /// `A - C_open / N` is (ties report `false`).
    pub closed_wins: bool,
}

impl LineDiscrepancy {
    /// The certificate of this line through `through` (the two points it was computed for)
    /// for a pattern of `n` points: its left side, with the count of the larger term.
    pub fn certificate(self, n: usize, through: [Point; 2], kind: CandidateKind) -> Certificate {
        Certificate {
            n,
            through,
            side: Side::Left,
            count: if self.closed_wins {
                self.counts.closed
            } else {
                self.counts.open
            },
            counts_on_line: self.closed_wins,
            area: self.area,
            value: self.value,
            kind,
        }
    }
}

/// `d(L)` from the exact area and the counts of `n` points.
pub fn d_exact(area: &BigRational, counts: SideCounts, n: usize) -> (BigRational, bool) {
    let n = BigInt::from(n);
    let open = area - BigRational::new(BigInt::from(counts.open), n.clone());
    let closed = BigRational::new(BigInt::from(counts.closed), n) - area;
    if closed > open {
        (closed, true)
    } else {
        (open, false)
    }
}

/// `d(L)` from an area enclosure: the float value, within [`D_ERROR`] of the exact one when the
/// enclosure came from the well-scaled float path (its midpoint is the float area then), and
/// within the enclosure's half-width plus `8u` otherwise (`d` is 1-Lipschitz in the area).
#[inline]
pub fn d_f64(area: f64, counts: SideCounts, n: usize) -> f64 {
    let nf = n as f64;
    (area - counts.open as f64 / nf).max(counts.closed as f64 / nf - area)
}

/// An enclosure of `d(L)` for a line through `a, b` with the given counts.
pub fn d_enclosure(a: Point, b: Point, counts: SideCounts, n: usize) -> Enclosure {
    d_enclosure_from_area(area_left_enclosure(a, b), counts, n)
}

/// An enclosure of `d(L)` from an enclosure of the area and the counts.
#[inline]
pub fn d_enclosure_from_area(e: Enclosure, counts: SideCounts, n: usize) -> Enclosure {
    let mid = 0.5 * (e.lo + e.hi);
    let half = 0.5 * (e.hi - e.lo) + 8.0 * U;
    let d = d_f64(mid, counts, n);
    Enclosure {
        lo: d - half - 4.0 * U,
        hi: d + half + 4.0 * U,
    }
}

/// The exact discrepancy of the line through `a` and `b` for a point set of `N >= 1` points.
///
/// ```
/// use edge_core::line_discrepancy;
/// use geom_predicates::Point;
/// use num_rational::BigRational;
/// let p = |x, y| Point::new(x, y).unwrap();
/// let pts = [p(0.25, 0.25), p(0.75, 0.75)];
/// // The diagonal has half the area on each side and both points on it:
/// // d = max(1/2 - 0/2, 2/2 - 1/2) = 1/2.
/// let d = line_discrepancy(&pts, p(0.0, 0.0), p(1.0, 1.0)).unwrap();
/// assert_eq!(d.value, BigRational::new(1.into(), 2.into()));
/// ```
pub fn line_discrepancy(
    points: &[Point],
    a: Point,
    b: Point,
) -> Result<LineDiscrepancy, DegenerateSegment> {
    if a == b {
        return Err(DegenerateSegment);
    }
    let counts = count_left(points, a, b);
    let area = area_left_exact(a, b);
    let (value, closed_wins) = d_exact(&area, counts, points.len().max(1));
    Ok(LineDiscrepancy {
        value,
        area,
        counts,
        closed_wins,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use geom_predicates::exact::to_f64;

    fn p(x: f64, y: f64) -> Point {
        Point::new(x, y).unwrap()
    }

    fn q(n: i64, d: i64) -> BigRational {
        BigRational::new(n.into(), d.into())
    }

    #[test]
    fn open_and_closed_counts_on_a_line_through_points() {
        let pts = [
            p(0.0, 0.0),
            p(0.5, 0.5),
            p(0.5, 0.5),
            p(0.2, 0.8),
            p(0.9, 0.1),
        ];
        let c = count_left(&pts, p(0.0, 0.0), p(1.0, 1.0));
        assert_eq!(c, SideCounts { open: 1, closed: 4 });
        let d = line_discrepancy(&pts, p(0.0, 0.0), p(1.0, 1.0)).unwrap();
        // A = 1/2; max(1/2 - 1/5, 4/5 - 1/2): a tie at 3/10, reported as the open side.
        assert_eq!(d.value, q(3, 10));
        assert!(!d.closed_wins);
        let mut more = pts.to_vec();
        more.push(p(0.1, 0.9));
        let d = line_discrepancy(&more, p(0.0, 0.0), p(1.0, 1.0)).unwrap();
        // open 2, closed 5 of 6: max(1/2 - 2/6, 5/6 - 1/2) = 1/3 from the closed side.
        assert_eq!((d.value, d.closed_wins), (q(1, 3), true));
    }

    #[test]
    fn the_other_side_gives_the_same_value() {
        let pts = [p(0.1, 0.3), p(0.6, 0.2), p(0.4, 0.9), p(0.4, 0.5)];
        for (a, b) in [
            (p(0.0, 0.2), p(1.0, 0.6)),
            (p(0.4, 0.0), p(0.4, 1.0)),
            (p(0.1, 0.3), p(0.6, 0.2)),
        ] {
            assert_eq!(
                line_discrepancy(&pts, a, b).unwrap().value,
                line_discrepancy(&pts, b, a).unwrap().value
            );
        }
    }

    #[test]
    fn enclosure_contains_the_exact_value() {
        let pts = [p(0.1, 0.3), p(0.6, 0.2), p(0.4, 0.9)];
        for (a, b) in [(p(0.0, 0.1), p(1.0, 0.3)), (p(1e-310, 0.0), p(0.5, 1.0))] {
            let exact = line_discrepancy(&pts, a, b).unwrap();
            let e = d_enclosure(a, b, exact.counts, pts.len());
            assert!(e.contains(to_f64(&exact.value)), "{e:?} {}", exact.value);
            assert!(e.hi - e.lo <= 3.0 * D_ERROR);
        }
    }

    #[test]
    fn degenerate_line_is_an_error() {
        assert!(line_discrepancy(&[p(0.5, 0.5)], p(0.5, 0.5), p(0.5, 0.5)).is_err());
    }
}
