//! Exact orientation of three points.
//!
//! Well-scaled inputs (see [`WELL_SCALED_MIN`](crate::WELL_SCALED_MIN)) go to Shewchuk's
//! adaptive predicate from the `robust` crate, which is exact as long as nothing underflows;
//! the well-scaled condition proves that. Anything else (coordinates below `2^-300`,
//! subnormals) is decided on big integers. Either way the sign is the sign of the exact
//! determinant of the binary64 inputs.

use crate::exact::to_common_scale;
use crate::{Point, WELL_SCALED_MIN};
use num_traits::Signed;

/// The turn made at `b` by the path `a -> b -> c`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Orientation {
    /// `c` is strictly right of the directed line `a -> b`.
    Clockwise,
    /// `a`, `b`, `c` lie on one line (including any coincidences).
    Collinear,
    /// `c` is strictly left of the directed line `a -> b`.
    CounterClockwise,
}

impl Orientation {
    /// +1, 0 or -1 for counter-clockwise, collinear, clockwise.
    #[inline]
    pub fn signum(self) -> i32 {
        match self {
            Orientation::Clockwise => -1,
            Orientation::Collinear => 0,
            Orientation::CounterClockwise => 1,
        }
    }

    /// The orientation of the reversed turn.
    #[inline]
    pub fn reverse(self) -> Orientation {
        match self {
            Orientation::Clockwise => Orientation::CounterClockwise,
            Orientation::Collinear => Orientation::Collinear,
            Orientation::CounterClockwise => Orientation::Clockwise,
        }
    }

    #[inline]
    fn from_sign_f64(d: f64) -> Orientation {
        if d > 0.0 {
            Orientation::CounterClockwise
        } else if d < 0.0 {
            Orientation::Clockwise
        } else {
            Orientation::Collinear
        }
    }
}

/// Exact orientation of `c` relative to the directed line `a -> b`.
///
/// Well-scaled inputs (see [`WELL_SCALED_MIN`](crate::WELL_SCALED_MIN)) go to Shewchuk's
/// adaptive predicate from the `robust` crate, which is exact as long as nothing underflows;
/// the well-scaled condition proves that. Anything else (coordinates below `2^-300`,
/// subnormals) is decided on big integers ([`orient_exact`]). Either way the sign is the sign
/// of the exact determinant of the binary64 inputs.
///
/// ```
/// use geom_predicates::{orient, Orientation, Point};
/// let p = |x, y| Point::new(x, y).unwrap();
/// assert_eq!(orient(p(0.0, 0.0), p(1.0, 0.0), p(0.5, 0.1)), Orientation::CounterClockwise);
/// assert_eq!(orient(p(0.1, 0.1), p(0.2, 0.2), p(0.3, 0.3)), Orientation::Collinear);
/// ```
#[inline]
pub fn orient(a: Point, b: Point, c: Point) -> Orientation {
    if a.is_well_scaled() && b.is_well_scaled() && c.is_well_scaled() {
        let d = robust::orient2d(
            robust::Coord { x: a.x(), y: a.y() },
            robust::Coord { x: b.x(), y: b.y() },
            robust::Coord { x: c.x(), y: c.y() },
        );
        Orientation::from_sign_f64(d)
    } else {
        orient_exact(a, b, c)
    }
}

/// Orientation on big integers, for any finite inputs. Slow; used below the well-scaled range
/// and by tests as the reference.
pub fn orient_exact(a: Point, b: Point, c: Point) -> Orientation {
    orient_big(a, b, c.x(), c.y())
}

/// The largest coordinate size of the third point for which [`orient_to`] takes robust's path:
/// `2^256`. Below it no product of differences overflows; above it big integers decide.
const ROBUST_MAX: f64 = 1.157_920_892_373_162e77; // 2^256

/// Exact orientation of the point `(cx, cy)`, which may lie outside the unit square, relative
/// to the directed line `a -> b` through two points of the square: the sign of the exact
/// determinant of the binary64 inputs, as [`orient`] gives it for three points of the square.
///
/// This is the predicate for a line and a point that is not data, such as a corner of a box of
/// lines (`line-bound`'s cells reach `[-1, 2]`). The third point takes robust's path when each
/// of its coordinates is `0` or of size in `[2^-300, 2^256]` and `a`, `b` are well scaled: every
/// such value is a multiple of `2^-352`, so, as in [`WELL_SCALED_MIN`](crate::WELL_SCALED_MIN),
/// no intermediate value of the adaptive predicate underflows, and none overflows. Any other
/// finite value is decided on big integers.
///
/// # Panics
/// If `cx` or `cy` is not finite (a bug in the caller).
///
/// ```
/// use geom_predicates::{orient_to, Orientation, Point};
/// let p = |x, y| Point::new(x, y).unwrap();
/// // (2, 1/2) is right of the upward vertical x = 1/2, (-1, 1/2) left of it.
/// let (a, b) = (p(0.5, 0.0), p(0.5, 1.0));
/// assert_eq!(orient_to(a, b, 2.0, 0.5), Orientation::Clockwise);
/// assert_eq!(orient_to(a, b, -1.0, 0.5), Orientation::CounterClockwise);
/// assert_eq!(orient_to(a, b, 0.5, -1.0), Orientation::Collinear);
/// ```
#[inline]
pub fn orient_to(a: Point, b: Point, cx: f64, cy: f64) -> Orientation {
    let robust_ok = |v: f64| v == 0.0 || (WELL_SCALED_MIN..=ROBUST_MAX).contains(&v.abs());
    if a.is_well_scaled() && b.is_well_scaled() && robust_ok(cx) && robust_ok(cy) {
        let d = robust::orient2d(
            robust::Coord { x: a.x(), y: a.y() },
            robust::Coord { x: b.x(), y: b.y() },
            robust::Coord { x: cx, y: cy },
        );
        Orientation::from_sign_f64(d)
    } else {
        assert!(
            cx.is_finite() && cy.is_finite(),
            "bug: orientation of a non-finite point"
        );
        orient_big(a, b, cx, cy)
    }
}

/// The sign of the determinant on big integers; the third point's coordinates must be finite.
fn orient_big(a: Point, b: Point, cx: f64, cy: f64) -> Orientation {
    let (v, _) = to_common_scale(&[a.x(), a.y(), b.x(), b.y(), cx, cy]);
    let det = (&v[2] - &v[0]) * (&v[5] - &v[1]) - (&v[3] - &v[1]) * (&v[4] - &v[0]);
    if det.is_positive() {
        Orientation::CounterClockwise
    } else if det.is_negative() {
        Orientation::Clockwise
    } else {
        Orientation::Collinear
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p(x: f64, y: f64) -> Point {
        Point::new(x, y).unwrap()
    }

    #[test]
    fn duplicates_and_collinear_are_collinear() {
        let a = p(0.3, 0.7);
        assert_eq!(orient(a, a, p(0.1, 0.2)), Orientation::Collinear);
        assert_eq!(orient(a, a, a), Orientation::Collinear);
        assert_eq!(
            orient(p(0.0, 0.0), p(0.5, 0.5), p(1.0, 1.0)),
            Orientation::Collinear
        );
        // Vertical and horizontal runs.
        assert_eq!(
            orient(p(0.5, 0.0), p(0.5, 0.3), p(0.5, 1.0)),
            Orientation::Collinear
        );
        assert_eq!(
            orient(p(0.0, 0.2), p(0.4, 0.2), p(0.9, 0.2)),
            Orientation::Collinear
        );
    }

    #[test]
    fn one_ulp_off_the_line_is_seen() {
        let a = p(0.1, 0.1);
        let b = p(0.7, 0.7);
        let c = p(0.3, f64::from_bits(0.3f64.to_bits() + 1));
        assert_eq!(orient(a, b, c), Orientation::CounterClockwise);
        assert_eq!(orient(b, a, c), Orientation::Clockwise);
        let naive = (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
        // The naive determinant is not trusted, only the exact one.
        let _ = naive;
        assert_eq!(orient_exact(a, b, c), Orientation::CounterClockwise);
    }

    #[test]
    fn tiny_and_huge_slopes() {
        // slope 2^-60 and 2^60 through the origin; (1/2, 2^-62) is below the first, above... left
        // of the second.
        let e = 2f64.powi(-60);
        let o = p(0.0, 0.0);
        assert_eq!(
            orient(o, p(1.0, e), p(0.5, e / 4.0)),
            Orientation::Clockwise
        );
        assert_eq!(
            orient(o, p(1.0, e), p(0.5, e / 2.0)),
            Orientation::Collinear
        );
        assert_eq!(
            orient(o, p(e, 1.0), p(e / 4.0, 0.5)),
            Orientation::CounterClockwise
        );
    }

    #[test]
    fn subnormal_coordinates_take_the_exact_path() {
        let t = f64::from_bits(1);
        // (0,0), (2t, 2t), (t, t) collinear; (t, 2t) left.
        assert_eq!(
            orient(p(0.0, 0.0), p(2.0 * t, 2.0 * t), p(t, t)),
            Orientation::Collinear
        );
        assert_eq!(
            orient(p(0.0, 0.0), p(2.0 * t, 2.0 * t), p(t, 2.0 * t)),
            Orientation::CounterClockwise
        );
        // robust alone underflows here: 1e-200 * 1e-200.
        let a = p(0.0, 0.0);
        let b = p(1e-200, 1e-200);
        let c = p(1e-200, 2e-200);
        assert_eq!(orient(a, b, c), Orientation::CounterClockwise);
    }

    #[test]
    fn orient_to_agrees_with_orient_in_the_square_and_with_big_integers_outside() {
        let vals = [
            -1.0,
            -0.25,
            0.0,
            1e-200,
            0.1,
            1.0 / 3.0,
            0.5,
            1.0,
            1.5 + f64::EPSILON,
            2.0,
            1e300,
        ];
        let (a, b) = (p(0.1, 0.3), p(0.7, 0.9));
        for &cx in &vals {
            for &cy in &vals {
                let want = orient_big(a, b, cx, cy);
                assert_eq!(orient_to(a, b, cx, cy), want, "({cx}, {cy})");
                if let Ok(c) = Point::new(cx, cy) {
                    assert_eq!(orient(a, b, c), want);
                }
            }
        }
        // On the line y = x + 1/4 far outside the square, and one ulp above it.
        let (a, b) = (p(0.25, 0.5), p(0.75, 1.0));
        assert_eq!(orient_to(a, b, -1.0, -0.75), Orientation::Collinear);
        let above = f64::from_bits((-0.75f64).to_bits() - 1);
        assert_eq!(orient_to(a, b, -1.0, above), Orientation::CounterClockwise);
        // A subnormal point of the line takes the big-integer path.
        let t = f64::from_bits(3);
        assert_eq!(
            orient_to(p(t, 0.0), p(1.0, 0.5), 2.0, 0.5),
            Orientation::Clockwise
        );
        assert_eq!(ROBUST_MAX, crate::exact::pow2(256));
    }

    #[test]
    #[should_panic(expected = "non-finite")]
    fn orient_to_refuses_a_non_finite_point() {
        let _ = orient_to(p(0.0, 0.0), p(1.0, 1.0), f64::INFINITY, 0.0);
    }

    #[test]
    fn fast_path_agrees_with_exact_on_a_grid_of_near_degenerate_triples() {
        let vals = [
            0.0,
            0.1,
            0.3,
            1.0 / 3.0,
            0.5,
            0.5 + f64::EPSILON,
            1.0 - f64::EPSILON / 2.0,
            1.0,
        ];
        for &ax in &vals {
            for &by in &vals {
                for &cx in &vals {
                    let (a, b, c) = (p(ax, 0.3), p(0.7, by), p(cx, cx));
                    assert_eq!(orient(a, b, c), orient_exact(a, b, c));
                }
            }
        }
    }
}
