//! The O(N^2 log N) radial sweep.
//!
//! For each distinct pivot `p`, every other direction that matters is an *item*: the other
//! distinct points (weighted by multiplicity), the four corners, the ends of `p`'s special-slope
//! chords and a point straight above or below `p` (the vertical line), the last three weighted
//! 0 because they only define lines. An item `q` is reduced to the upper half-plane: its vector
//! `v = q - p` is *flipped* to `-v` when `v_y < 0` or (`v_y = 0` and `v_x < 0`), an exact test.
//! Items are sorted by the angle `alpha` in `[0, pi)` of the reduced vector and grouped by equal
//! angle; a line through `p` turns from `theta = 0-` to `pi`.
//!
//! # Invariant of the turn
//! Before the group at angle `alpha` is reached, `left` is the weight of items strictly left of
//! the direction `u(theta)`: unflipped items of later groups are left, flipped ones are right
//! (and the other way round for earlier groups). At the group, the unflipped members leave the
//! left side, every member is on the line, and after it the flipped members join the left side.
//! The pivot's own multiplicity is always on the line. Starting at `theta = 0-`, `left` is the
//! weight of all unflipped items.
//!
//! # Exact order and corner sides
//! The order, the groups and the exact side of each corner on each line come from the kernel's
//! [`Pencil`] (a float pseudo-angle key, exact re-sorting of the runs it cannot separate; see
//! `geom_predicates::pencil`). The corners are rays of the pencil, so every line reaches
//! [`BestLine`] as a [`CornerSides`] and the area is clipped without an orientation test.
//!
//! # Versus the paper
//! The paper's primal algorithm sorts by slope around each point too; here ties (collinear runs,
//! duplicates, points opposite each other through the pivot) are groups of the exact order
//! rather than perturbed away, and the corners, special slopes and vertical are items of the
//! same turn, so every candidate line through the pivot is counted in O(1) after the sort.

use crate::Multiset;
use edge_core::{BestLine, CandidateKind, EdgeDiscrepancy, EngineError, SideCounts};
use geom_predicates::pencil::{Pencil, Ray};
use geom_predicates::{CornerSides, Point, special_chords};
use std::ops::ControlFlow;

/// What the sweep attaches to each ray of its pencil: a data point's weight (multiplicity) and
/// the caller's tag, or weight 0 and no tag for a point that only defines a line (a corner, a
/// chord end, the vertical's end).
///
/// Invariant: an item is a data point exactly when its kind is [`CandidateKind::PointPair`]
/// (the others are the kinds of the line-only points), so the tag needs no sentinel and the
/// item stays 12 bytes.
#[derive(Clone, Copy, Debug)]
pub struct Item {
    weight: u32,
    /// The caller's tag when `kind` is `PointPair`; 0, and never read, otherwise.
    tag: u32,
    kind: CandidateKind,
}

const _: () = assert!(std::mem::size_of::<Item>() == 12);

impl Item {
    /// Its weight (multiplicity; 0 for points that only define lines).
    pub fn weight(&self) -> u32 {
        self.weight
    }

    /// The caller's tag of a data point; `None` for a point that only defines a line.
    #[inline]
    pub fn tag(&self) -> Option<u32> {
        (self.kind == CandidateKind::PointPair).then_some(self.tag)
    }

    /// What makes its line a candidate.
    pub fn kind(&self) -> CandidateKind {
        self.kind
    }
}

/// One line through the pivot, as the turn reaches it.
#[derive(Clone, Copy, Debug)]
pub struct PivotLine<'a> {
    /// Two points on the line; the counts are for its left side. The same as
    /// `corner_sides.through()`.
    pub through: [Point; 2],
    /// Data weight strictly left of the line, and left or on it (the pivot included).
    pub counts: SideCounts,
    /// The line with the exact side of each corner of the square.
    pub corner_sides: CornerSides,
    /// The strongest kind among the items on the line (data points first).
    pub kind: CandidateKind,
    /// The items on the line (the pivot itself is not among them).
    pub items: &'a [Ray<Item>],
}

/// The radial sweep about one pivot, with its buffer reused from call to call.
///
/// ```
/// use geom_predicates::Point;
/// use primal_sweep::PivotSweep;
/// use std::ops::ControlFlow;
/// let p = |x, y| Point::new(x, y).unwrap();
/// let mut sweep = PivotSweep::new();
/// // About the centre, with one other point (weight 1, tag 7): find the line through both.
/// let found = sweep.run(p(0.5, 0.5), 1, [(p(0.75, 0.75), 1, 7)], |line| {
///     if line.items.iter().any(|it| it.payload().tag() == Some(7)) {
///         // The pivot and the other point are on it: the closed count holds both.
///         ControlFlow::Break(line.counts.closed)
///     } else {
///         ControlFlow::Continue(())
///     }
/// });
/// assert_eq!(found, ControlFlow::Break(2));
/// ```
#[derive(Clone, Debug, Default)]
pub struct PivotSweep {
    pencil: Pencil<Item>,
}

impl PivotSweep {
    /// A sweep with an empty buffer.
    pub fn new() -> PivotSweep {
        PivotSweep::default()
    }

    /// Visits every candidate line through `p` for the pattern made of `p` (weight
    /// `pivot_weight`) and `others` (`(point, weight, tag)`; entries equal to `p` add to the
    /// pivot's weight): the lines through `p` and another point, a corner, an end of one of
    /// `p`'s special-slope chords, and the vertical through `p`. Stops at the first `Break`.
    /// O(K log K) for K others.
    pub fn run<B>(
        &mut self,
        p: Point,
        pivot_weight: u32,
        others: impl IntoIterator<Item = (Point, u32, u32)>,
        mut visit: impl FnMut(PivotLine<'_>) -> ControlFlow<B>,
    ) -> ControlFlow<B> {
        let pencil = &mut self.pencil;
        pencil.reset(p);
        let mut mult = u64::from(pivot_weight);
        let line_only = |kind| {
            debug_assert!(
                kind != CandidateKind::PointPair,
                "bug: a line-only data item"
            );
            Item {
                weight: 0,
                tag: 0,
                kind,
            }
        };
        for (q, weight, tag) in others {
            let kind = CandidateKind::PointPair;
            if !pencil.push(q, Item { weight, tag, kind }) {
                // A copy of the pivot.
                mult += u64::from(weight);
            }
        }
        pencil.push_corners(|_| line_only(CandidateKind::PointCorner));
        // The chord ends and the vertical's end are never the pivot: a chord has `p` as its
        // midpoint, and the vertical's end differs from `p` in `y`.
        for (e, _) in special_chords(p) {
            let _ = pencil.push(e, line_only(CandidateKind::SpecialSlope));
        }
        let other_y = if p.y() == 0.0 { 1.0 } else { 0.0 };
        let v = Point::new(p.x(), other_y).expect("0 and 1 are in range");
        let _ = pencil.push(v, line_only(CandidateKind::Vertical));
        turn(mult, pencil, &mut visit)
    }
}

/// The edge discrepancy by the radial sweep. O(N^2 log N) time, O(N) memory.
pub fn sweep(points: &[Point]) -> Result<EdgeDiscrepancy, EngineError> {
    if points.is_empty() {
        return Err(EngineError::EmptyInput);
    }
    EngineError::check_count(points.len())?;
    let set = Multiset::new(points);
    let mut best = BestLine::new(set.len());
    sweep_pivots(&set, 0..set.distinct().len(), &mut best);
    best.offer_corner_pairs(points);
    best.into_result(points)
}

/// Offers every candidate line through the distinct points `set.distinct()[k]`, for each `k` of
/// `pivots`, to `best`.
///
/// Disjoint pivot sets may run in separate trackers (threads, machines) and be
/// [merged](BestLine::merge); the lines through two corners are not through any pivot and are
/// offered by [`BestLine::offer_corner_pairs`]. A subset of the pivots gives an exact lower
/// bound of the edge discrepancy (every line offered is a real line).
///
/// ```
/// use edge_core::BestLine;
/// use geom_predicates::Point;
/// use primal_sweep::{Multiset, sweep_pivots};
/// let pts: Vec<Point> = (0..12u32)
///     .map(|i| Point::new(f64::from(i * 5 % 12) / 12.0, f64::from(i * 7 % 13) / 13.0).unwrap())
///     .collect();
/// let set = Multiset::new(&pts);
/// let m = set.distinct().len();
/// // Two halves of the pivots in two trackers, merged: the whole sweep.
/// let (mut first, mut second) = (BestLine::new(set.len()), BestLine::new(set.len()));
/// sweep_pivots(&set, 0..m / 2, &mut first);
/// sweep_pivots(&set, m / 2..m, &mut second);
/// first.merge(second);
/// first.offer_corner_pairs(&pts);
/// let merged = first.into_result(&pts).unwrap();
/// assert_eq!(merged.certificate, primal_sweep::sweep(&pts).unwrap().certificate);
/// ```
///
/// # Panics
/// If a pivot index is not below `set.distinct().len()`.
pub fn sweep_pivots(set: &Multiset, pivots: impl IntoIterator<Item = usize>, best: &mut BestLine) {
    let mut sweep = PivotSweep::new();
    let distinct = set.distinct();
    for k in pivots {
        let (p, mult) = distinct[k];
        let others = distinct
            .iter()
            .enumerate()
            .filter(|&(j, _)| j != k)
            .map(|(j, &(q, m))| (q, m, j as u32));
        let _ = sweep.run::<()>(p, mult, others, |line| {
            best.offer_with_corner_sides(line.corner_sides, line.counts, line.kind);
            ControlFlow::Continue(())
        });
    }
}

/// Walks the pencil's lines as the line turns about the pivot, keeping the counts (module doc).
fn turn<B>(
    mult: u64,
    pencil: &mut Pencil<Item>,
    visit: &mut impl FnMut(PivotLine<'_>) -> ControlFlow<B>,
) -> ControlFlow<B> {
    let mut left: u64 = pencil
        .rays()
        .iter()
        .filter(|r| !r.flipped())
        .map(|r| u64::from(r.payload().weight))
        .sum();
    for line in pencil.lines() {
        let group = line.rays();
        let (mut on, mut leaving, mut joining) = (0u64, 0u64, 0u64);
        let mut kind = CandidateKind::Vertical;
        let mut add = |r: &Ray<Item>| {
            let it = r.payload();
            on += u64::from(it.weight);
            if r.flipped() {
                joining += u64::from(it.weight);
            } else {
                leaving += u64::from(it.weight);
            }
            kind = stronger(kind, it.kind);
        };
        // Most groups hold one ray: no loop for them.
        if let [r] = group {
            add(r);
        } else {
            group.iter().for_each(add);
        }
        let open = left - leaving;
        visit(PivotLine {
            through: line.through(),
            counts: SideCounts {
                open: open as usize,
                closed: (open + on + mult) as usize,
            },
            corner_sides: line.corner_sides(),
            kind,
            items: group,
        })?;
        left = open + joining;
    }
    ControlFlow::Continue(())
}

/// The kind to report for a line that is several kinds at once: data points first.
fn stronger(a: CandidateKind, b: CandidateKind) -> CandidateKind {
    let rank = |k| match k {
        CandidateKind::PointPair => 0,
        CandidateKind::PointCorner => 1,
        CandidateKind::SpecialSlope => 2,
        CandidateKind::Vertical => 3,
        CandidateKind::CornerPair => 4,
    };
    if rank(b) < rank(a) { b } else { a }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::naive;

    fn p(x: f64, y: f64) -> Point {
        Point::new(x, y).unwrap()
    }

    #[test]
    fn items_are_in_exact_angular_order() {
        let pts: Vec<Point> = [
            (0.5, 0.5),
            (0.9, 0.5),
            (0.1, 0.5),
            (0.5, 0.9),
            (0.7, 0.7),
            (0.3, 0.3),
            (0.2, 0.6),
        ]
        .iter()
        .map(|&(x, y)| p(x, y))
        .collect();
        let centre = p(0.5, 0.5);
        let others = pts.iter().filter(|&&q| q != centre).map(|&q| (q, 1, 0));
        let mut lines: Vec<Vec<(f64, f64)>> = Vec::new();
        let _ = PivotSweep::new().run::<()>(centre, 1, others, |line| {
            let mut on: Vec<(f64, f64)> = line.items.iter().map(|r| r.point().to_pair()).collect();
            on.sort_by(|a, b| a.partial_cmp(b).unwrap());
            // A corner can also be a chord end: one point, two items.
            on.dedup();
            lines.push(on);
            ControlFlow::Continue(())
        });
        // (0.9,0.5) and (0.1,0.5) are one direction (angle 0), first; (0.7,0.7) and (0.3,0.3)
        // one direction at 45 degrees, with the corners (0, 0) and (1, 1). (The order itself
        // is the kernel pencil's, tested there.)
        assert_eq!(lines[0], [(0.1, 0.5), (0.9, 0.5)]);
        assert!(lines.contains(&vec![(0.0, 0.0), (0.3, 0.3), (0.7, 0.7), (1.0, 1.0)]));
    }

    #[test]
    fn single_point_and_duplicates_agree_with_naive() {
        for pts in [
            vec![p(0.5, 0.5)],
            vec![p(0.3, 0.7); 3],
            vec![p(0.0, 0.0), p(0.0, 0.0), p(1.0, 1.0)],
        ] {
            assert_eq!(
                sweep(&pts).unwrap().certificate.value,
                naive(&pts).unwrap().certificate.value
            );
        }
    }

    #[test]
    fn empty_input_is_an_error() {
        assert_eq!(sweep(&[]), Err(EngineError::EmptyInput));
        assert_eq!(naive(&[]), Err(EngineError::EmptyInput));
    }
}

#[cfg(test)]
mod pivot_tests {
    use super::*;
    use edge_core::count_left;
    use geom_predicates::{Orientation, orient};

    fn p(x: f64, y: f64) -> Point {
        Point::new(x, y).unwrap()
    }

    #[test]
    fn every_line_has_the_counts_and_corner_sides_of_direct_evaluation() {
        let pts = [
            p(0.5, 0.5),
            p(0.25, 0.25),
            p(0.75, 0.75),
            p(0.5, 0.5),
            p(0.5, 0.9),
            p(0.1, 0.7),
            p(0.9, 0.5),
            p(0.0, 0.0),
            p(1e-310, 0.3),
        ];
        let mut sweep = PivotSweep::new();
        for (k, &pivot) in pts.iter().enumerate() {
            // The pattern is every point; the pivot is passed with weight 1 and left out of
            // `others` once, so its duplicates fold into its weight.
            let others = pts
                .iter()
                .enumerate()
                .filter(|&(j, _)| j != k)
                .map(|(j, &q)| (q, 1, j as u32));
            let mut lines = 0;
            let _ = sweep.run::<()>(pivot, 1, others, |line| {
                lines += 1;
                let [a, b] = line.through;
                assert_eq!(line.counts, count_left(&pts, a, b), "pivot {k}");
                assert_eq!(line.corner_sides, CornerSides::of(a, b));
                assert_eq!(line.corner_sides.through(), line.through);
                assert_eq!(orient(a, b, pivot), Orientation::Collinear);
                for it in line.items {
                    assert_eq!(orient(a, b, it.point()), Orientation::Collinear);
                }
                ControlFlow::Continue(())
            });
            assert!(lines >= 4, "pivot {k}: at least the corner lines");
        }
    }

    #[test]
    fn break_stops_the_turn() {
        let pts = [p(0.1, 0.2), p(0.3, 0.9), p(0.8, 0.4)];
        let mut seen = 0;
        let r = PivotSweep::new().run(p(0.5, 0.5), 1, pts.iter().map(|&q| (q, 1, 0)), |_| {
            seen += 1;
            if seen == 2 {
                ControlFlow::Break("stop")
            } else {
                ControlFlow::Continue(())
            }
        });
        assert_eq!((r, seen), (ControlFlow::Break("stop"), 2));
    }
}
