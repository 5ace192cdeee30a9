//! The running maximum of `d(L)` over candidate lines, decided in floating point whenever a
//! proven enclosure decides, and exactly otherwise.
//!
//! Every engine streams its candidates into a [`BestLine`]; two trackers over disjoint parts of
//! the candidates (pivot ranges, line ranges, machines) [`merge`](BestLine::merge) into the
//! tracker of the union with the same exact rule, so work can be split freely.
//!
//! Invariant: `best` is a candidate whose exact `d` is the maximum over every candidate offered
//! so far, and among those of that `d` the least line by
//! [`line_order`](crate::canonical::line_order) (so the same line whatever the order of the
//! offers or the split into merged trackers). A new candidate replaces it only when its
//! enclosure lies strictly above the current one, or when the exact values say it is strictly
//! larger or equal and its line is less: the rule of the kernel's [`FilteredMax`], which it is
//! built on.

use crate::discrepancy::{SideCounts, d_enclosure, d_enclosure_from_area, d_exact};
use crate::{CandidateKind, Certificate, Side};
use geom_predicates::filtered_max::{Contender, FilteredMax};
use geom_predicates::{CornerSides, Point, area_left_enclosure_with_sides, area_left_exact};
use num_rational::BigRational;

/// A candidate line and its counts on the left of `through[0] -> through[1]`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Candidate {
    /// Two distinct exact points on the line.
    pub through: [Point; 2],
    /// Points strictly left of the line, and left or on it.
    pub counts: SideCounts,
    /// What made it a candidate.
    pub kind: CandidateKind,
}

/// How the filter did: how many candidates were offered and how many needed exact arithmetic.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct FilterStats {
    /// Candidate lines offered.
    pub candidates: u64,
    /// Exact (big rational) evaluations of `d`, including the final one.
    pub exact_evaluations: u64,
}

/// The exact evaluation of a candidate: its area, `d` and whether the closed count wins.
#[derive(Clone, Debug)]
pub struct ExactLine {
    area: BigRational,
    d: BigRational,
    closed_wins: bool,
}

impl ExactLine {
    /// The exact `d` of the line.
    pub fn value(&self) -> &BigRational {
        &self.d
    }

    /// The exact area strictly left of the line.
    pub fn area(&self) -> &BigRational {
        &self.area
    }

    /// Whether the closed count (points on the line included) gives the larger term.
    pub fn closed_wins(&self) -> bool {
        self.closed_wins
    }
}

impl Contender for Candidate {
    type Context = usize;
    type Exact = ExactLine;

    fn evaluate(&self, &n: &usize) -> ExactLine {
        let area = area_left_exact(self.through[0], self.through[1]);
        let (d, closed_wins) = d_exact(&area, self.counts, n);
        ExactLine {
            area,
            d,
            closed_wins,
        }
    }

    fn value(exact: &ExactLine) -> &BigRational {
        &exact.d
    }

    /// Among lines of equal `d`, the least by [`line_order`](crate::canonical::line_order).
    fn wins_tie(&self, held: &Self) -> bool {
        crate::canonical::line_order(self.through, held.through) == std::cmp::Ordering::Less
    }
}

/// The running maximum of `d(L)` for a pattern of `n` points.
///
/// Offer candidate lines with their exact counts; the tracker keeps the largest `d(L)`,
/// comparing proven float enclosures and falling back to exact rationals only when they
/// overlap, and [`finish`](Self::finish) returns the exact certificate of the best one.
///
/// ```
/// use edge_core::{BestLine, Candidate, CandidateKind, count_left};
/// use geom_predicates::Point;
/// let p = |x, y| Point::new(x, y).unwrap();
/// let pts = [p(0.25, 0.25), p(0.75, 0.75)];
/// let mut best = BestLine::new(pts.len());
/// // Two candidates: the diagonal through both points, and y = 1/2.
/// for through in [[p(0.0, 0.0), p(1.0, 1.0)], [p(0.0, 0.5), p(1.0, 0.5)]] {
///     let counts = count_left(&pts, through[0], through[1]);
///     best.offer(Candidate { through, counts, kind: CandidateKind::PointPair });
/// }
/// let (cert, stats) = best.finish().unwrap();
/// // The diagonal, counting both points on it: |1/2 - 2/2| = 1/2 (y = 1/2 gives 0).
/// assert_eq!(cert.value, num_rational::BigRational::new(1.into(), 2.into()));
/// assert_eq!(stats.candidates, 2);
/// ```
#[derive(Clone, Debug)]
pub struct BestLine {
    max: FilteredMax<Candidate>,
    candidates: u64,
}

impl BestLine {
    /// An empty tracker for a pattern of `n >= 1` points.
    pub fn new(n: usize) -> BestLine {
        BestLine {
            max: FilteredMax::new(n.max(1)),
            candidates: 0,
        }
    }

    fn n(&self) -> usize {
        *self.max.context()
    }

    /// The filter statistics so far.
    pub fn stats(&self) -> FilterStats {
        FilterStats {
            candidates: self.candidates,
            exact_evaluations: self.max.exact_evaluations(),
        }
    }

    /// Offers one candidate line.
    #[inline]
    pub fn offer(&mut self, cand: Candidate) {
        self.candidates += 1;
        let enclosure = d_enclosure(cand.through[0], cand.through[1], cand.counts, self.n());
        self.max.offer(cand, enclosure);
    }

    /// Offers the candidate line `line.through()`, whose exact corner sides `line` carries,
    /// with its counts. This spares the four orientation tests of [`offer`](Self::offer):
    /// sweeps that carry the corners as rays of the kernel's pencil get the sides for free
    /// (`geom_predicates::pencil`), and a [`CornerSides`] cannot hold wrong ones.
    ///
    /// ```
    /// use edge_core::{BestLine, Candidate, CandidateKind, count_left};
    /// use geom_predicates::{CornerSides, Point};
    /// let p = |x, y| Point::new(x, y).unwrap();
    /// let pts = [p(0.25, 0.25), p(0.75, 0.75)];
    /// let (a, b) = (p(0.0, 0.0), p(1.0, 1.0));
    /// let (counts, kind) = (count_left(&pts, a, b), CandidateKind::PointPair);
    /// let (mut with, mut without) = (BestLine::new(2), BestLine::new(2));
    /// with.offer_with_corner_sides(CornerSides::of(a, b), counts, kind);
    /// without.offer(Candidate { through: [a, b], counts, kind });
    /// assert_eq!(with.finish(), without.finish());
    /// ```
    #[inline]
    pub fn offer_with_corner_sides(
        &mut self,
        line: CornerSides,
        counts: SideCounts,
        kind: CandidateKind,
    ) {
        self.candidates += 1;
        let area = area_left_enclosure_with_sides(line);
        let enclosure = d_enclosure_from_area(area, counts, self.n());
        let cand = Candidate {
            through: line.through(),
            counts,
            kind,
        };
        self.max.offer(cand, enclosure);
    }

    /// Folds in a tracker over other candidates of the same pattern. The result is what one
    /// tracker offered both streams (self's first) would hold, up to which of equal maxima is kept.
    ///
    /// # Panics
    /// If the trackers are for patterns of different sizes (a bug in the caller).
    pub fn merge(&mut self, other: BestLine) {
        assert_eq!(
            self.n(),
            other.n(),
            "bug: merging trackers of different patterns"
        );
        self.candidates += other.candidates;
        self.max.merge(other.max);
    }

    /// The certificate of the best line, or `None` if no candidate was offered.
    pub fn finish(self) -> Option<(Certificate, FilterStats)> {
        let n = self.n();
        let candidates = self.candidates;
        let (cand, exact, exact_evaluations) = self.max.finish_counted()?;
        let counts = cand.counts;
        let cert = Certificate {
            n,
            through: cand.through,
            side: Side::Left,
            count: if exact.closed_wins {
                counts.closed
            } else {
                counts.open
            },
            counts_on_line: exact.closed_wins,
            area: exact.area,
            value: exact.d,
            kind: cand.kind,
        };
        let stats = FilterStats {
            candidates,
            exact_evaluations,
        };
        Some((cert, stats))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::discrepancy::count_left;
    use crate::line_discrepancy;

    fn p(x: f64, y: f64) -> Point {
        Point::new(x, y).unwrap()
    }

    fn cand(pts: &[Point], a: Point, b: Point) -> Candidate {
        Candidate {
            through: [a, b],
            counts: count_left(pts, a, b),
            kind: CandidateKind::PointPair,
        }
    }

    #[test]
    fn keeps_the_exact_maximum_and_goes_exact_only_on_ties() {
        let pts = [p(0.25, 0.25), p(0.75, 0.75), p(0.25, 0.75)];
        let lines = [
            (p(0.0, 0.0), p(1.0, 1.0)),
            (p(0.0, 0.5), p(1.0, 0.5)),
            (p(0.25, 0.25), p(0.25, 0.75)),
            (p(1.0, 1.0), p(0.0, 0.0)), // the same line reversed: an exact tie
        ];
        let mut best = BestLine::new(pts.len());
        for &(a, b) in &lines {
            best.offer(cand(&pts, a, b));
        }
        let (cert, stats) = best.finish().unwrap();
        let expected = lines
            .iter()
            .map(|&(a, b)| line_discrepancy(&pts, a, b).unwrap().value)
            .max()
            .unwrap();
        assert_eq!(cert.value, expected);
        assert_eq!(stats.candidates, 4);
        assert!(
            stats.exact_evaluations >= 1 && stats.exact_evaluations <= 3,
            "{stats:?}"
        );
    }

    #[test]
    fn merge_equals_one_stream() {
        let pts = [p(0.1, 0.2), p(0.8, 0.3), p(0.4, 0.6), p(0.9, 0.9)];
        let mut lines = vec![];
        for &a in &pts {
            for &b in &pts {
                if a != b {
                    lines.push((a, b));
                }
            }
        }
        let mut all = BestLine::new(pts.len());
        let mut left = BestLine::new(pts.len());
        let mut right = BestLine::new(pts.len());
        for (i, &(a, b)) in lines.iter().enumerate() {
            all.offer(cand(&pts, a, b));
            if i % 2 == 0 {
                left.offer(cand(&pts, a, b));
            } else {
                right.offer(cand(&pts, a, b));
            }
        }
        left.merge(right);
        let (a, sa) = all.finish().unwrap();
        let (b, sb) = left.finish().unwrap();
        assert_eq!(a.value, b.value);
        assert_eq!(sa.candidates, sb.candidates);
    }

    #[test]
    fn empty_tracker_has_no_certificate() {
        assert!(BestLine::new(3).finish().is_none());
    }
}
