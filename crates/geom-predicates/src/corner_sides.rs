//! A directed line together with the exact sides of the four corners of the square.
//!
//! Clipping the square against a line needs the side of each corner, and the area's float
//! bound ([`area`](crate::area)) holds only when those sides are exact. [`CornerSides`] carries
//! the line and its sides as one value that cannot be built wrong: its fields are private, and
//! its only constructors are [`CornerSides::of`], which decides the four sides with the exact
//! [`orient()`](crate::orient()), and the kernel's radial [`Pencil`](crate::pencil::Pencil),
//! which knows them from its own exact angular order at no cost.

use crate::{Orientation, Point, orient};

/// The directed line `through[0] -> through[1]` (two distinct points of the closed square) and
/// the side of each corner of the square against it.
///
/// Invariant: `sides()[i] == orient(through()[0], through()[1], Point::CORNERS[i])` for every
/// `i`, exactly. Every constructor establishes it: [`CornerSides::of`] by four exact
/// orientation tests, [`Pencil`](crate::pencil::Pencil) by its exact order (see its module doc).
/// Code that receives a `CornerSides` may therefore clip the square with its sides and need not
/// test them again, as [`area_left_enclosure_with_sides`](crate::area_left_enclosure_with_sides)
/// does.
///
/// ```
/// use geom_predicates::{CornerSides, Orientation::*, Point};
/// let p = |x, y| Point::new(x, y).unwrap();
/// // The diagonal from (0, 0) to (1, 1): (1, 0) is right of it, (0, 1) left.
/// let s = CornerSides::of(p(0.0, 0.0), p(1.0, 1.0));
/// assert_eq!(s.through(), [p(0.0, 0.0), p(1.0, 1.0)]);
/// assert_eq!(s.sides(), [Collinear, Clockwise, Collinear, CounterClockwise]);
/// ```
///
/// Nothing outside the kernel can pair a line with sides of its own choosing:
///
/// ```compile_fail
/// use geom_predicates::{CornerSides, Orientation, Point};
/// let p = |x, y| Point::new(x, y).unwrap();
/// let through = [p(0.0, 0.0), p(1.0, 1.0)];
/// let wrong = CornerSides { through, sides: [Orientation::Collinear; 4] };
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct CornerSides {
    through: [Point; 2],
    sides: [Orientation; 4],
}

impl CornerSides {
    /// The line `a -> b` and its corner sides, decided by four exact orientation tests.
    ///
    /// # Panics
    /// If `a == b` (no line); callers guarantee distinct points.
    #[inline]
    pub fn of(a: Point, b: Point) -> CornerSides {
        assert!(a != b, "bug: corner sides of the line through one point");
        CornerSides {
            through: [a, b],
            sides: Point::CORNERS.map(|c| orient(a, b, c)),
        }
    }

    /// For the kernel's constructions that know the sides exactly by other means; each caller
    /// proves the invariant of the type in its module doc.
    #[inline]
    pub(crate) fn trusted(through: [Point; 2], sides: [Orientation; 4]) -> CornerSides {
        debug_assert_eq!(
            CornerSides::of(through[0], through[1]).sides,
            sides,
            "bug: the kernel's corner sides are wrong for {through:?}"
        );
        CornerSides { through, sides }
    }

    /// The two points of the line, in its direction.
    #[inline]
    pub fn through(&self) -> [Point; 2] {
        self.through
    }

    /// The side of each corner, in the order of [`Point::CORNERS`].
    #[inline]
    pub fn sides(&self) -> [Orientation; 4] {
        self.sides
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p(x: f64, y: f64) -> Point {
        Point::new(x, y).unwrap()
    }

    #[test]
    fn edges_have_two_corners_on_the_line() {
        let s = CornerSides::of(p(0.0, 0.0), p(0.5, 0.0));
        use Orientation::*;
        assert_eq!(
            s.sides(),
            [Collinear, Collinear, CounterClockwise, CounterClockwise]
        );
        let s = CornerSides::of(p(0.5, 0.0), p(0.0, 0.0));
        assert_eq!(s.sides(), [Collinear, Collinear, Clockwise, Clockwise]);
    }

    #[test]
    #[should_panic(expected = "one point")]
    fn one_point_is_no_line() {
        let _ = CornerSides::of(p(0.5, 0.5), p(0.5, 0.5));
    }
}
