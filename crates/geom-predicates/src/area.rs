//! The area of the unit square on one side of a line, exactly and as a proven f64 enclosure.
//!
//! A line is given by two distinct points `a`, `b` of the closed unit square (data points,
//! corners, chord ends: every line the engines consider is of this form), and the region is the
//! part of the square strictly left of the directed line `a -> b` (the right side is the left
//! side of `b -> a`). The square is clipped against that half-plane (Sutherland-Hodgman with the
//! corner sides decided by the exact [`orient()`](crate::orient())), and the clipped polygon's area is the
//! shoelace sum. Which corners lie on which side is always decided exactly, so the float and the
//! exact evaluations take the same branch; only the crossing points and the sum are rounded.
//!
//! # The float bound
//! Let `u = 2^-53`. For well-scaled `a, b` no intermediate value underflows. A crossing point
//! on the edge `x = c` is `y = a_y + ((c - a_x) d_y) / d_x`; the three rounded inputs and two
//! operations give the quotient a relative error of at most `gamma_5`, and the quotient is at
//! most 1 in size (both `y` and `a_y` lie in `[0, 1]`), so with the final addition the crossing
//! is within `7u` of the exact value; likewise on the edges `y = c`. Corners are exact. The
//! clipped polygon has at most 5 vertices of size at most `1 + 7u`: each shoelace term
//! `x_i y_j - x_j y_i` is within `32u`, the five terms within `160u`, and the four additions (of
//! partial sums at most 10) add `40u`: the doubled area is within `200u + O(u^2)` and the area
//! within `100u + O(u^2) < AREA_ERROR = 128u`.
//!
//! # The closed form, unproven
//! [`area_left_closed_form_f64`] is the other way to the same number: the slope-intercept closed
//! form of the notes (section 4) in plain f64, with no filter and no bound. It is what a float
//! program would write, kept for the float engine (`primal_sweep::float_sweep`, which exists to
//! be measured) and for estimates; no decision may rest on it.

use crate::exact::U;
use crate::exact::{to_common_scale, to_f64};
use crate::{CornerSides, Orientation, Point};
use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{One, Zero};

/// Proven bound on `|area_left_f64(a, b) - area_left_exact(a, b)|` for well-scaled points:
/// `128 * 2^-53`, about `1.4e-14`.
pub const AREA_ERROR: f64 = 128.0 * U;

/// A closed interval `[lo, hi]` of f64 values that is proven to contain an exact value.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Enclosure {
    /// Lower end.
    pub lo: f64,
    /// Upper end.
    pub hi: f64,
}

impl Enclosure {
    /// True when `v` lies in the interval.
    pub fn contains(self, v: f64) -> bool {
        self.lo <= v && v <= self.hi
    }

    /// True when the two intervals share a point, that is, they do not decide an order.
    pub fn overlaps(self, other: Enclosure) -> bool {
        self.lo <= other.hi && other.lo <= self.hi
    }
}

/// The sides of the four corners, in the order of [`Point::CORNERS`].
fn corner_sides(a: Point, b: Point) -> [Orientation; 4] {
    CornerSides::of(a, b).sides()
}

/// Walks the clipped polygon: calls `vertex` with each corner on or left of the line, and
/// `crossing(edge)` where the line crosses the interior of edge `edge` (edge `i` runs from
/// corner `i` to corner `i + 1`), in counter-clockwise order.
fn clip<V>(
    sides: [Orientation; 4],
    mut corner: impl FnMut(usize) -> V,
    mut crossing: impl FnMut(usize) -> V,
) -> Vec<V> {
    let mut out = Vec::with_capacity(5);
    for i in 0..4 {
        let j = (i + 1) % 4;
        if sides[i] != Orientation::Clockwise {
            out.push(corner(i));
        }
        let (si, sj) = (sides[i].signum(), sides[j].signum());
        if si * sj < 0 {
            out.push(crossing(i));
        }
    }
    out
}

/// Edge `i` as `(is_vertical, the constant coordinate)`.
const EDGES: [(bool, f64); 4] = [(false, 0.0), (true, 1.0), (false, 1.0), (true, 0.0)];

/// Where the line through `a` with the rounded direction `(dx, dy)` crosses edge `edge` (which
/// it is known to cross): within `7u` of the exact point for well-scaled inputs (module doc).
#[inline]
fn crossing_f64(a: Point, dx: f64, dy: f64, edge: usize) -> (f64, f64) {
    let (vertical, c) = EDGES[edge];
    if vertical {
        (c, a.y() + ((c - a.x()) * dy) / dx)
    } else {
        (a.x() + ((c - a.y()) * dx) / dy, c)
    }
}

/// The exact area of the part of the unit square strictly left of the directed line `a -> b`.
///
/// # Panics
/// If `a == b` (no line); callers guarantee distinct points.
///
/// ```
/// use geom_predicates::{area_left_exact, Point};
/// use num_rational::BigRational;
/// let p = |x, y| Point::new(x, y).unwrap();
/// // The diagonal from (0,0) to (1,1) leaves the upper-left half on its left.
/// assert_eq!(area_left_exact(p(0.0, 0.0), p(1.0, 1.0)), BigRational::new(1.into(), 2.into()));
/// // The horizontal y = 1/4 going left: the lower quarter is on its left.
/// assert_eq!(area_left_exact(p(1.0, 0.25), p(0.0, 0.25)), BigRational::new(1.into(), 4.into()));
/// ```
pub fn area_left_exact(a: Point, b: Point) -> BigRational {
    assert!(a != b, "bug: area of the line through one point");
    let sides = corner_sides(a, b);
    // Integer arithmetic throughout, one reduction at the end. With every coordinate an integer
    // over 2^-e (`to_common_scale`), the unit square's side is `s = 2^-e` and a crossing of a
    // vertical edge has denominator `dx`, of a horizontal one `dy`. Every vertex is therefore an
    // integer pair over `q = dx dy` (over `dy` alone when the line is vertical, `dx` when
    // horizontal), and twice the area is the integer shoelace sum over `(q s)^2`.
    let (v, _) = to_common_scale(&[a.x(), a.y(), b.x(), b.y(), 1.0]);
    let (ax, ay, s) = (&v[0], &v[1], &v[4]);
    let (dx, dy) = (&v[2] - ax, &v[3] - ay);
    // q = dx qx for the vertical-edge crossings and q = dy qy for the horizontal ones, of which
    // a vertical line has none of the first kind and a horizontal line none of the second.
    let (q, qx, qy) = match (dx.is_zero(), dy.is_zero()) {
        (true, _) => (dy.clone(), BigInt::zero(), BigInt::one()),
        (_, true) => (dx.clone(), BigInt::one(), BigInt::zero()),
        _ => (&dx * &dy, dy.clone(), dx.clone()),
    };
    let poly = clip(
        sides,
        |i| {
            let (cx, cy) = Point::CORNERS[i].to_pair();
            let scaled = |c: f64| if c == 0.0 { BigInt::zero() } else { s * &q };
            (scaled(cx), scaled(cy))
        },
        |i| {
            let (vertical, c) = EDGES[i];
            let c = if c == 0.0 { BigInt::zero() } else { s.clone() };
            if vertical {
                // y = ay + (c - ax) dy / dx, times q = dx qx.
                (&c * &q, ay * &q + (&c - ax) * &dy * &qx)
            } else {
                // x = ax + (c - ay) dx / dy, times q = dy qy.
                (ax * &q + (&c - ay) * &dx * &qy, &c * &q)
            }
        },
    );
    let mut twice = BigInt::zero();
    for k in 0..poly.len() {
        let (x0, y0) = &poly[k];
        let (x1, y1) = &poly[(k + 1) % poly.len()];
        twice += x0 * y1 - x1 * y0;
    }
    // In scaled units the area is twice / (2 q^2); in the square's units it is s^2 times less.
    let den = BigInt::from(2) * &q * &q * s * s;
    BigRational::new(twice, den)
}

/// The f64 area of the part of the square strictly left of `a -> b`, within [`AREA_ERROR`] of
/// the exact value when both points are well scaled (see the module doc for the proof).
///
/// # Panics
/// If `a == b`.
pub fn area_left_f64(a: Point, b: Point) -> f64 {
    assert!(a != b, "bug: area of the line through one point");
    let sides = corner_sides(a, b);
    area_left_f64_with_sides(a, b, sides)
}

/// [`area_left_f64`] for callers that already know the exact corner sides.
fn area_left_f64_with_sides(a: Point, b: Point, sides: [Orientation; 4]) -> f64 {
    let (dx, dy) = (b.x() - a.x(), b.y() - a.y());
    let mut xs = [0.0f64; 5];
    let mut ys = [0.0f64; 5];
    let mut n = 0;
    for i in 0..4 {
        let j = (i + 1) % 4;
        if sides[i] != Orientation::Clockwise {
            (xs[n], ys[n]) = Point::CORNERS[i].to_pair();
            n += 1;
        }
        if sides[i].signum() * sides[j].signum() < 0 {
            (xs[n], ys[n]) = crossing_f64(a, dx, dy, i);
            n += 1;
        }
    }
    let mut twice = 0.0;
    for k in 0..n {
        let l = if k + 1 == n { 0 } else { k + 1 };
        twice += xs[k] * ys[l] - xs[l] * ys[k];
    }
    0.5 * twice
}

/// The area strictly left of `a -> b` by the slope-intercept closed form of the notes
/// (section 4), evaluated in plain f64: with `m = dy / dx` and `c = a_y - m a_x` (both rounded),
/// the area below `y = m x + c` is `(h(m + c) - h(c)) / m`, where `h(t) = 0, t^2/2, t - 1/2` on
/// `t < 0`, `[0, 1]`, `t > 1` (`clamp(c, 0, 1)` for `m = 0`), and a vertical line leaves `a_x`
/// or `1 - a_x` on its left.
///
/// **Inexact, with no proven bound**: the difference `h(m + c) - h(c)` cancels for small slopes
/// and is then divided by `m` (the error grows like `u / |m|`), and `m`, `c` are themselves
/// rounded. It is an estimate for code that takes no decision on it (the float engine, which
/// reports what plain floats give); filters use [`area_left_f64`] (within [`AREA_ERROR`]) or
/// [`area_left_enclosure`]. For `a == b` (no line) the number means nothing.
///
/// ```
/// use geom_predicates::{area::area_left_closed_form_f64, Point};
/// let p = |x, y| Point::new(x, y).unwrap();
/// assert_eq!(area_left_closed_form_f64(p(0.0, 0.0), p(1.0, 1.0)), 0.5);
/// assert_eq!(area_left_closed_form_f64(p(0.25, 1.0), p(0.25, 0.0)), 0.75);
/// ```
pub fn area_left_closed_form_f64(a: Point, b: Point) -> f64 {
    let (dx, dy) = (b.x() - a.x(), b.y() - a.y());
    if dx == 0.0 {
        return if dy > 0.0 { a.x() } else { 1.0 - a.x() };
    }
    let m = dy / dx;
    let below = area_below_closed_form_f64(m, a.y() - m * a.x());
    if dx > 0.0 { 1.0 - below } else { below }
}

/// The f64 area of the square below `y = m x + c` by the closed form (see
/// [`area_left_closed_form_f64`]; no bound).
fn area_below_closed_form_f64(m: f64, c: f64) -> f64 {
    let h = |t: f64| {
        if t < 0.0 {
            0.0
        } else if t <= 1.0 {
            t * t / 2.0
        } else {
            t - 0.5
        }
    };
    if m == 0.0 {
        c.clamp(0.0, 1.0)
    } else {
        (h(m + c) - h(c)) / m
    }
}

/// The vertices (counter-clockwise) of the part of the square left of or on `a -> b`, for
/// drawing: which corners are kept is exact, the crossing points are rounded (within `7u` for
/// well-scaled points). Empty or degenerate when nothing of the square is left of the line.
///
/// ```
/// use geom_predicates::{area::left_polygon_f64, Point};
/// let p = |x, y| Point::new(x, y).unwrap();
/// let poly = left_polygon_f64(p(0.0, 0.5), p(0.5, 1.0));
/// // The corner triangle at (0, 1): the crossing on the top edge, the corner, the crossing on
/// // the left edge.
/// assert_eq!(poly, vec![(0.5, 1.0), (0.0, 1.0), (0.0, 0.5)]);
/// ```
pub fn left_polygon_f64(a: Point, b: Point) -> Vec<(f64, f64)> {
    assert!(a != b, "bug: polygon of the line through one point");
    let (dx, dy) = (b.x() - a.x(), b.y() - a.y());
    clip(
        corner_sides(a, b),
        |i| Point::CORNERS[i].to_pair(),
        |i| crossing_f64(a, dx, dy, i),
    )
}

/// A proven enclosure of the exact area left of `a -> b`, clamped to `[0, 1]`.
///
/// Well-scaled points use the float evaluation widened by [`AREA_ERROR`]; other points (with
/// coordinates below `2^-300`) are evaluated exactly and the result widened by one ulp.
///
/// ```
/// use geom_predicates::{area_left_enclosure, Point};
/// let p = |x, y| Point::new(x, y).unwrap();
/// let e = area_left_enclosure(p(0.0, 0.1), p(1.0, 0.3));
/// assert!(e.contains(0.8)); // above y = 0.1 + 0.2 x: 1 - 0.2
/// ```
pub fn area_left_enclosure(a: Point, b: Point) -> Enclosure {
    area_left_enclosure_with_sides(CornerSides::of(a, b))
}

/// [`area_left_enclosure`] of the line `line.through()`, whose exact corner sides `line`
/// carries, so that no orientation test is made here. A [`CornerSides`] cannot hold wrong
/// sides (see its invariant); the kernel's radial [`Pencil`](crate::pencil::Pencil) yields
/// them for free, which is how the sweeps spare four orientation tests per line.
///
/// ```
/// use geom_predicates::{area_left_enclosure, area_left_enclosure_with_sides, CornerSides, Point};
/// let p = |x, y| Point::new(x, y).unwrap();
/// let (a, b) = (p(0.0, 0.1), p(1.0, 0.3));
/// assert_eq!(area_left_enclosure_with_sides(CornerSides::of(a, b)), area_left_enclosure(a, b));
/// ```
#[inline]
pub fn area_left_enclosure_with_sides(line: CornerSides) -> Enclosure {
    let [a, b] = line.through();
    let (lo, hi) = if a.is_well_scaled() && b.is_well_scaled() {
        let v = area_left_f64_with_sides(a, b, line.sides());
        (v - AREA_ERROR, v + AREA_ERROR)
    } else {
        let v = to_f64(&area_left_exact(a, b));
        (v.next_down(), v.next_up())
    };
    Enclosure {
        lo: lo.max(0.0),
        hi: hi.min(1.0),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::exact::rational;

    fn p(x: f64, y: f64) -> Point {
        Point::new(x, y).unwrap()
    }

    #[test]
    fn closed_form_matches_exact_area_on_simple_lines() {
        assert_eq!(area_left_closed_form_f64(p(0.0, 0.0), p(1.0, 1.0)), 0.5);
        assert_eq!(area_left_closed_form_f64(p(0.25, 0.0), p(0.25, 1.0)), 0.25);
        assert_eq!(area_left_closed_form_f64(p(1.0, 0.75), p(0.0, 0.25)), 0.5);
        // Horizontal: the clamp; and a corner triangle.
        assert_eq!(area_left_closed_form_f64(p(1.0, 0.25), p(0.0, 0.25)), 0.25);
        assert_eq!(area_left_closed_form_f64(p(0.0, 0.5), p(0.5, 1.0)), 0.125);
    }

    fn q(n: i64, d: i64) -> BigRational {
        BigRational::new(BigInt::from(n), BigInt::from(d))
    }

    /// Checks the exact value, its complement on the other side, and the float bound.
    fn check(a: Point, b: Point, expected: BigRational) {
        assert_eq!(area_left_exact(a, b), expected, "left of {a:?} -> {b:?}");
        assert_eq!(
            area_left_exact(b, a),
            q(1, 1) - &expected,
            "right of {a:?} -> {b:?}"
        );
        let f = area_left_f64(a, b);
        assert!(
            (f - to_f64(&expected)).abs() <= AREA_ERROR,
            "float {f} vs {expected}"
        );
        assert!(area_left_enclosure(a, b).contains(to_f64(&expected)));
    }

    #[test]
    fn vertical_and_horizontal_lines() {
        check(p(0.25, 0.0), p(0.25, 1.0), q(1, 4)); // upward x = 1/4: left part has width 1/4
        check(p(0.5, 0.75), p(0.0, 0.75), q(3, 4)); // leftward y = 3/4: below
        check(p(0.0, 0.0), p(0.0, 1.0), q(0, 1)); // the left edge itself, upward
        check(p(1.0, 1.0), p(1.0, 0.0), q(0, 1)); // the right edge, downward
        check(p(0.0, 1.0), p(1.0, 1.0), q(0, 1)); // the top edge, rightward: nothing above
    }

    #[test]
    fn lines_through_corners() {
        check(p(0.0, 0.0), p(1.0, 1.0), q(1, 2));
        check(p(1.0, 0.0), p(0.0, 1.0), q(1, 2));
        // Through (0,0) and (1, 1/2): triangle above-left has area 1 - 1/4.
        check(p(0.0, 0.0), p(1.0, 0.5), q(3, 4));
        // Through a corner and an inner point.
        check(p(1.0, 1.0), p(0.5, 0.0), q(1, 4));
    }

    #[test]
    fn lines_meeting_the_square_only_on_its_boundary() {
        // Two distinct points of the closed square always span a chord, so a line of this API
        // touches the square at least along a segment; the boundary cases are the edges, where
        // two corners are on the line and the clipped polygon is empty or the whole square.
        check(p(1.0, 1.0), p(0.5, 1.0), q(1, 1)); // top edge going left: the square is left
        check(p(0.0, 0.0), p(0.5, 0.0), q(1, 1)); // bottom edge going right
        check(p(0.0, 0.3), p(0.0, 0.0), q(1, 1)); // left edge going down
        check(p(1.0, 0.0), p(0.5, 0.5), q(1, 2)); // anti-diagonal: two corners on the line
        // The chord from (0, 1/4) to (1/4, 0): going down-right the corner triangle at the
        // origin is on the right, going up-left it is on the left.
        check(p(0.0, 0.25), p(0.25, 0.0), q(31, 32));
        check(p(0.25, 0.0), p(0.0, 0.25), q(1, 32));
    }

    #[test]
    fn corner_triangles_and_trapezoids() {
        // Chord from (0, 1/2) to (1/2, 1): corner triangle at (0,1) of area 1/8 on the left.
        check(p(0.0, 0.5), p(0.5, 1.0), q(1, 8));
        // Left edge to right edge: trapezoid below y = 0.25 + 0.5 x has area 0.5; going left.
        check(p(1.0, 0.75), p(0.0, 0.25), q(1, 2));
        // Bottom to top: x = 1/4 at y = 0 to x = 3/4 at y = 1, left part area 1/2.
        check(p(0.25, 0.0), p(0.75, 1.0), q(1, 2));
        // Pentagon: the complement of the corner triangle at (1, 0) cut by (1/2,0)-(1,1/4).
        check(p(0.5, 0.0), p(1.0, 0.25), q(1, 1) - q(1, 16));
    }

    #[test]
    fn tiny_and_huge_slopes() {
        let e = 2f64.powi(-60);
        // y = e x: area above is 1 - e/2.
        check(p(0.0, 0.0), p(1.0, e), q(1, 1) - rational(e) / q(2, 1));
        // The near-vertical line from (0, 0) to (e, 1): area left is e/2.
        check(p(0.0, 0.0), p(e, 1.0), rational(e) / q(2, 1));
        // Slope 2^-52 through the middle: y = 1/2 + 2^-52 (x - 1/2).
        let u = f64::EPSILON;
        check(p(0.0, 0.5 - u / 2.0), p(1.0, 0.5 + u / 2.0), q(1, 2));
    }

    #[test]
    fn non_dyadic_inputs() {
        // 0.1 and 0.3 are not the decimals they print as; the exact value uses their binary values.
        let a = p(0.0, 0.1);
        let b = p(1.0, 0.3);
        let expected = q(1, 1) - (rational(0.1) + rational(0.3)) / q(2, 1);
        check(a, b, expected);
    }

    #[test]
    fn subnormal_points_get_an_exact_enclosure() {
        let t = f64::from_bits(5);
        let a = p(0.0, t);
        let b = p(1.0, 1.0);
        let exact = area_left_exact(a, b);
        // Above the line from (0, t) to (1, 1): the triangle with legs 1 and 1 - t.
        assert_eq!(exact, (q(1, 1) - rational(t)) / q(2, 1));
        assert!(area_left_enclosure(a, b).contains(to_f64(&exact)));
    }
}
