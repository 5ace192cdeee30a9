//! The fan of a point on a midline, and the floor it puts under `D`.
//!
//! Every line through a point `q = (x0, 1/2)` that crosses the top and the bottom edge cuts the
//! square into two trapezoids whose left one has area exactly `x0`, whatever its direction
//! (the line is symmetric about `q`). Over that fan of steep lines the area is constant and
//! only the count changes, so
//!
//! `D(P) >= max(C_max / N - x0, x0 - c_min / N)`,
//!
//! where `C_max` is the largest closed count of the fan's left sides and `c_min` the smallest
//! open one. That is the fan's *bound*; `C_max - c_min` is its *spread*. A pattern polished to a
//! local minimum often has its maximum on such a fan ("the midline floor",
//! `docs/records.md`), and no continuous move lowers it: the counts have to change.
//! The same holds on the vertical midline `x = 1/2` with the flat lines and `y0`, by the
//! transposition `(x, y) -> (y, x)`, which maps the square onto itself and keeps `D`.
//!
//! [`fan_at`] computes the bound exactly: the direction of every other point as seen from `q`
//! is ordered by exact orientation tests, so the counts are exact, and the bound is a rational.
//! [`shift_scan`] evaluates the fan of `q` moved along its midline, the move that took the
//! `N = 4096` record below its floor: a shift of `q` reorders the directions around it, and at
//! some shifts the spread drops by one.

use geom_predicates::exact::rational;
use geom_predicates::{Orientation, Point, orient};
use num_rational::BigRational;
use std::cmp::Ordering;

/// Which midline a fan's point lies on.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Midline {
    /// `y = 1/2`: the fan of steep lines (crossing the top and bottom edges); its area is `x0`.
    Horizontal,
    /// `x = 1/2`: the fan of flat lines (crossing the left and right edges); its area is `y0`.
    Vertical,
}

/// The fan of lines through one point on a midline, with exact counts.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Fan {
    /// The midline the point is on.
    pub midline: Midline,
    /// The fan's constant area: `x0` on the horizontal midline, `y0` on the vertical one.
    pub area: BigRational,
    /// The largest closed count over the fan (points on or left of the line, the point itself
    /// included; on the vertical midline, on or below).
    pub closed_max: usize,
    /// The smallest open count over the fan (points strictly left; strictly below).
    pub open_min: usize,
    /// `max(closed_max / N - area, area - open_min / N)`: the largest error over the fan, a
    /// lower bound on the pattern's edge discrepancy.
    pub bound: BigRational,
}

impl Fan {
    /// `closed_max - open_min`: twice `N` times the bound when the area sits halfway.
    pub fn spread(&self) -> usize {
        self.closed_max - self.open_min
    }
}

/// The fan of `q` in the pattern `others` plus `q` (so `N = others.len() + 1`), or `None` when
/// `q` is on neither midline. A point on both (the centre) gets the horizontal midline's fan.
///
/// ```
/// use geom_predicates::Point;
/// use num_rational::BigRational;
/// use record_search::fan::{fan_at, Midline};
/// let p = |x, y| Point::new(x, y).unwrap();
/// // Two points above q and two below. Turning about q, a steep line always has one or two
/// // of them strictly on its left, and at most three points on it or left of it (q included).
/// let others = [p(0.3, 0.9), p(0.45, 0.8), p(0.3, 0.1), p(0.45, 0.2)];
/// let fan = fan_at(&others, p(0.375, 0.5)).unwrap();
/// assert_eq!(fan.midline, Midline::Horizontal);
/// assert_eq!(fan.area, BigRational::new(3.into(), 8.into()));
/// assert_eq!((fan.open_min, fan.closed_max), (1, 3));
/// // max(3/5 - 3/8, 3/8 - 1/5) = 9/40
/// assert_eq!(fan.bound, BigRational::new(9.into(), 40.into()));
/// ```
pub fn fan_at(others: &[Point], q: Point) -> Option<Fan> {
    if q.y() == 0.5 {
        Some(steep_fan(others, q, Midline::Horizontal))
    } else if q.x() == 0.5 {
        let flip =
            |p: Point| Point::new(p.y(), p.x()).expect("a transposed point is in the square");
        let others: Vec<Point> = others.iter().map(|&p| flip(p)).collect();
        Some(steep_fan(&others, flip(q), Midline::Vertical))
    } else {
        None
    }
}

/// The fan of `points[index]` in `points` ([`fan_at`] with the others).
///
/// # Panics
/// If `index` is out of range.
pub fn fan(points: &[Point], index: usize) -> Option<Fan> {
    let mut others = points.to_vec();
    let q = others.remove(index);
    fan_at(&others, q)
}

/// The fans of every point of `points` that lies exactly on a midline, with their indices,
/// largest bound first.
pub fn midline_fans(points: &[Point]) -> Vec<(usize, Fan)> {
    let mut fans: Vec<(usize, Fan)> = (0..points.len())
        .filter(|&i| points[i].x() == 0.5 || points[i].y() == 0.5)
        .filter_map(|i| fan(points, i).map(|f| (i, f)))
        .collect();
    fans.sort_by(|a, b| b.1.bound.cmp(&a.1.bound));
    fans
}

/// One shift of [`shift_scan`]: the moved point and its fan.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Shift {
    /// The multiple of the step.
    pub steps: i64,
    /// The moved point.
    pub point: Point,
    /// Its fan among the other points.
    pub fan: Fan,
}

/// The fan of `points[index]` moved along its midline by `k * step` for every `k` in
/// `-max_steps..=max_steps` that keeps it in the square (`step` is added in `f64`; the moved
/// point is whatever that sum is, and its fan is exact). Empty when the point is on neither
/// midline.
///
/// # Panics
/// If `index` is out of range.
pub fn shift_scan(points: &[Point], index: usize, step: f64, max_steps: i64) -> Vec<Shift> {
    let mut others = points.to_vec();
    let q = others.remove(index);
    let horizontal = q.y() == 0.5;
    if !horizontal && q.x() != 0.5 {
        return Vec::new();
    }
    (-max_steps..=max_steps)
        .filter_map(|k| {
            let moved = if horizontal {
                Point::new(q.x() + k as f64 * step, q.y())
            } else {
                Point::new(q.x(), q.y() + k as f64 * step)
            };
            let point = moved.ok()?;
            Some(Shift {
                steps: k,
                point,
                fan: fan_at(&others, point)?,
            })
        })
        .collect()
}

/// A direction seen from `q`: a point off the row `y = y0` and whether it is above `q`.
#[derive(Clone, Copy)]
struct Direction {
    point: Point,
    above: bool,
}

/// The order of the directions' inverse slopes `s = (x - x0) / (y - y0)`, exactly:
/// `s_a - s_b = cross(a - q, b - q) / (dy_a dy_b)`.
fn by_inverse_slope(q: Point, a: Direction, b: Direction) -> Ordering {
    let cross = match orient(q, a.point, b.point) {
        Orientation::CounterClockwise => Ordering::Greater,
        Orientation::Collinear => Ordering::Equal,
        Orientation::Clockwise => Ordering::Less,
    };
    if a.above == b.above {
        cross
    } else {
        cross.reverse()
    }
}

/// The fan of steep lines through `q` on `y = 1/2`, with "left" meaning smaller `x`.
fn steep_fan(others: &[Point], q: Point, midline: Midline) -> Fan {
    let n = others.len() + 1;
    // q and its duplicates are on every line of the fan; points on the row y = 1/2 are on a
    // fixed side; every other point is left of the line of inverse slope s when s > s_p
    // (above q) or s < s_p (below q).
    let mut on_every_line = 1;
    let mut left_always = 0;
    let mut directions = Vec::with_capacity(others.len());
    for &p in others {
        if p == q {
            on_every_line += 1;
        } else if p.y() == q.y() {
            left_always += usize::from(p.x() < q.x());
        } else {
            directions.push(Direction {
                point: p,
                above: p.y() > q.y(),
            });
        }
    }
    // The fan runs from the line through q and (0, 1) or (1, 0) to the one through (0, 0) or
    // (1, 1), whichever pair is nearer: its inverse slopes are -2 min(x0, 1 - x0) and
    // +2 min(x0, 1 - x0).
    let corner = |x: f64, y: f64| Direction {
        point: Point::new(x, y).expect("a corner"),
        above: y > q.y(),
    };
    let (lower, upper) = if q.x() <= 0.5 {
        (corner(0.0, 1.0), corner(0.0, 0.0))
    } else {
        (corner(1.0, 0.0), corner(1.0, 1.0))
    };
    let cmp = |a: Direction, b: Direction| by_inverse_slope(q, a, b);
    // Strictly left just before `lower`: the points above with s_p < s_lower, and the points
    // below with s_p >= s_lower.
    let mut left = left_always
        + directions
            .iter()
            .filter(|&&d| match cmp(d, lower) {
                Ordering::Less => d.above,
                Ordering::Equal | Ordering::Greater => !d.above,
            })
            .count();
    let mut inside: Vec<Direction> = directions
        .into_iter()
        .filter(|&d| cmp(d, lower) != Ordering::Less && cmp(d, upper) != Ordering::Greater)
        .collect();
    inside.sort_by(|&a, &b| cmp(a, b));
    let (mut open_min, mut closed_max) = (usize::MAX, 0);
    let mut visit = |group: &[Direction], left: &mut usize| {
        // On the line: the group, q and its duplicates; strictly left: the count before it
        // without the group's points below (they leave as s reaches theirs).
        let below = group.iter().filter(|d| !d.above).count();
        let open = *left - below;
        open_min = open_min.min(open);
        closed_max = closed_max.max(open + group.len() + on_every_line);
        *left = open + (group.len() - below);
    };
    // The fan's two ends are lines of it even when no point's direction falls on them.
    let starts_at_lower = inside
        .first()
        .is_some_and(|&d| cmp(d, lower) == Ordering::Equal);
    if !starts_at_lower {
        visit(&[], &mut left);
    }
    for group in inside.chunk_by(|&a, &b| cmp(a, b) == Ordering::Equal) {
        visit(group, &mut left);
    }
    let ends_at_upper = inside
        .last()
        .is_some_and(|&d| cmp(d, upper) == Ordering::Equal);
    if !ends_at_upper {
        visit(&[], &mut left);
    }
    let area = rational(q.x());
    let nn = BigRational::from_integer(n.into());
    let high = BigRational::from_integer(closed_max.into()) / &nn - &area;
    let low = &area - BigRational::from_integer(open_min.into()) / &nn;
    Fan {
        midline,
        area,
        closed_max,
        open_min,
        bound: high.max(low),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use geom_predicates::area_left_exact;
    use num_traits::Zero;
    use proptest::prelude::*;

    fn p(x: f64, y: f64) -> Point {
        Point::new(x, y).unwrap()
    }

    /// The largest error over the fan of `q` by brute force: every line through `q` and another
    /// point or a limiting corner whose direction is in the fan, its area from
    /// `area_left_exact` and its counts from one orientation test per point.
    fn brute_force(others: &[Point], q: Point) -> BigRational {
        let n = BigRational::from_integer((others.len() + 1).into());
        let limit = 2.0 * q.x().min(1.0 - q.x());
        let mut through: Vec<Point> = Point::CORNERS
            .into_iter()
            .filter(|c| ((c.x() - q.x()) / (c.y() - q.y())).abs() == limit)
            .collect();
        through.extend(others.iter().copied().filter(|&o| {
            o.y() != q.y()
                && rational((o.x() - q.x()).abs())
                    <= rational(limit) * rational((o.y() - q.y()).abs())
        }));
        // With no direction inside, the vertical through q is a line of the fan.
        through.push(p(q.x(), 1.0));
        let mut best = BigRational::zero();
        for t in through {
            let (lo, hi) = if t.y() > q.y() { (q, t) } else { (t, q) };
            let area = area_left_exact(lo, hi);
            assert_eq!(area, rational(q.x()), "a steep line through q has area q.x");
            let (mut open, mut closed) = (0usize, 1usize);
            for &o in others {
                match orient(lo, hi, o) {
                    Orientation::CounterClockwise => {
                        open += 1;
                        closed += 1;
                    }
                    Orientation::Collinear => closed += 1,
                    Orientation::Clockwise => {}
                }
            }
            let a = BigRational::from_integer(closed.into()) / &n - &area;
            let b = &area - BigRational::from_integer(open.into()) / &n;
            best = best.max(a).max(b);
        }
        best
    }

    #[test]
    fn the_bound_of_a_hand_made_fan() {
        // Everything else on the row: no count changes, only q's own point.
        let fan = fan_at(&[p(0.1, 0.5), p(0.9, 0.5)], p(0.5, 0.5)).unwrap();
        assert_eq!((fan.open_min, fan.closed_max, fan.spread()), (1, 2, 1));
        // max(2/3 - 1/2, 1/2 - 1/3) = 1/6
        assert_eq!(fan.bound, BigRational::new(1.into(), 6.into()));
        // Off both midlines there is no fan.
        assert_eq!(fan_at(&[p(0.1, 0.5)], p(0.4, 0.6)), None);
    }

    #[test]
    fn the_vertical_midline_is_the_transposed_horizontal_one() {
        let pts = [
            p(0.2, 0.3),
            p(0.8, 0.35),
            p(0.1, 0.9),
            p(0.7, 0.6),
            p(0.25, 0.4),
        ];
        let q = p(0.5, 0.37);
        let v = fan_at(&pts, q).unwrap();
        let t: Vec<Point> = pts.iter().map(|a| p(a.y(), a.x())).collect();
        let h = fan_at(&t, p(0.37, 0.5)).unwrap();
        assert_eq!(v.midline, Midline::Vertical);
        assert_eq!(
            (&v.area, &v.bound, v.spread()),
            (&h.area, &h.bound, h.spread())
        );
    }

    #[test]
    fn degenerate_fans_match_the_brute_force() {
        // Duplicates of q, points collinear with q in the fan, on its limiting corner lines,
        // on the row and on the edges, a corner point, and q on an edge.
        let q = p(0.25, 0.5);
        let others = [
            p(0.25, 0.5),
            p(0.5, 0.0),
            p(0.375, 0.75),
            p(0.0, 1.0),
            p(0.125, 0.25),
            p(0.0, 0.5),
            p(0.75, 0.5),
            p(0.25, 1.0),
            p(0.25, 0.0),
            p(0.3, 0.9),
            p(1.0, 1.0),
            p(0.2, 0.1),
        ];
        assert_eq!(fan_at(&others, q).unwrap().bound, brute_force(&others, q));
        for x in [0.0, 1.0, 0.5, 0.75] {
            let q = p(x, 0.5);
            assert_eq!(
                fan_at(&others, q).unwrap().bound,
                brute_force(&others, q),
                "q.x = {x}"
            );
        }
    }

    #[test]
    fn the_bound_is_at_most_d_and_the_records_floor_shows() {
        // A grid has points on the midline when its side is odd: the 5 x 5 cell centres.
        let grid: Vec<Point> = (0..25)
            .map(|i| {
                p(
                    (f64::from(i % 5) + 0.5) / 5.0,
                    (f64::from(i / 5) + 0.5) / 5.0,
                )
            })
            .collect();
        let d = primal_sweep::sweep(&grid).unwrap().certificate.value;
        let fans = midline_fans(&grid);
        assert_eq!(fans.len(), 9, "a row and a column of five, the centre once");
        assert!(fans.windows(2).all(|w| w[0].1.bound >= w[1].1.bound));
        for (i, f) in &fans {
            assert!(f.bound <= d);
            let q = grid[*i];
            let expected = if q.y() == 0.5 {
                brute_force(&fan_others(&grid, *i), q)
            } else {
                let t: Vec<Point> = fan_others(&grid, *i)
                    .iter()
                    .map(|a| p(a.y(), a.x()))
                    .collect();
                brute_force(&t, p(q.y(), q.x()))
            };
            assert_eq!(f.bound, expected);
        }
    }

    fn fan_others(points: &[Point], i: usize) -> Vec<Point> {
        let mut o = points.to_vec();
        o.remove(i);
        o
    }

    #[test]
    fn a_shift_scan_moves_only_along_the_midline() {
        let pts = [
            p(0.2, 0.3),
            p(0.8, 0.35),
            p(0.1, 0.9),
            p(0.5, 0.5),
            p(0.25, 0.4),
        ];
        let scan = shift_scan(&pts, 3, 0.125, 8);
        // k = -4..=4 keep the point in the square (0.5 + 4 * 0.125 = 1).
        assert_eq!(
            scan.iter().map(|s| s.steps).collect::<Vec<_>>(),
            (-4..=4).collect::<Vec<_>>()
        );
        for s in &scan {
            assert_eq!(s.point.y(), 0.5);
            assert_eq!(s.fan, fan_at(&fan_others(&pts, 3), s.point).unwrap());
        }
        assert!(shift_scan(&pts, 0, 0.125, 8).is_empty());
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(64))]
        /// On random sets on a coarse grid (many collinear triples and ties with q), with q on
        /// the midline: the walk's bound equals the brute force and is at most the sweep's D.
        #[test]
        fn the_walk_equals_the_brute_force(
            coords in prop::collection::vec((0u8..=16, 0u8..=16), 1..24),
            qx in 0u8..=16,
        ) {
            let others: Vec<Point> =
                coords.iter().map(|&(x, y)| p(f64::from(x) / 16.0, f64::from(y) / 16.0)).collect();
            let q = p(f64::from(qx) / 16.0, 0.5);
            let fan = fan_at(&others, q).unwrap();
            prop_assert_eq!(&fan.bound, &brute_force(&others, q));
            let mut all = others.clone();
            all.push(q);
            prop_assert!(fan.bound <= primal_sweep::sweep(&all).unwrap().certificate.value);
        }
    }
}
