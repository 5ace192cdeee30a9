//! Boxes of lines: the two families, the dyadic cells, their split, and exact membership.
//!
//! A *shallow* line is `y = u (1 - x) + v x` (its heights `u` at `x = 0` and `v` at `x = 1`); a
//! *steep* line is `x = u (1 - y) + v y`. The steep family is the shallow family of the points
//! reflected in the diagonal (`(x, y) -> (y, x)`), so the search runs one code on a *frame*: the
//! points as given (shallow) or reflected (steep). A cell is a box `[u0, u1] x [v0, v1]` of
//! lines of one family.
//!
//! # Root and clipping
//! Every line through two distinct points of the closed square with `|slope| <= 1` has
//! `u, v` in `[-1, 2]`: if it meets the square at `(x, y)`, then `u = y - s x` and
//! `v = y + s (1 - x)` with `|s| <= 1`. So the root is `[-1, 2]^2` per family, and every
//! candidate line of the notes lies in a root of at least one family (a line of slope `+-1` in
//! both, which only evaluates it twice). A cell is *clipped* (dropped with no bound) when none of
//! its lines can be a candidate: every line of it has `|v - u| > 1` (`v0 - u1 > 1` or
//! `u0 - v1 > 1`: those lines are steeper than 1 and lie in the other family's root), or every
//! line of it is strictly below the square (`u1 < 0` and `v1 < 0`: on `[0, 1]` the line is at
//! most `max(u, v)`) or strictly above it (`u0 > 1` and `v0 > 1`); a candidate line passes
//! through two points of the closed square.
//!
//! # Exact corners
//! Halving keeps every corner of the form `-1 + 3 j 2^-d`, a multiple of `2^-d` in `[-1, 2]`;
//! with `d <= MAX_DEPTH = 44` it is an exact f64 and so is every difference of two corners
//! (a multiple of `2^-44` below 4 in size needs 46 bits).

use crate::classify::MARGIN;
use geom_predicates::{Orientation, Point, orient_to};

/// The deepest halving along one axis; a cell that cannot be split further is a leaf.
pub const MAX_DEPTH: u8 = 44;

/// Which family of lines a cell holds.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Family {
    /// `y = u (1 - x) + v x`, `|slope| <= 1`.
    Shallow,
    /// `x = u (1 - y) + v y`, `|slope| >= 1`.
    Steep,
}

impl Family {
    /// Both families, shallow first.
    pub const BOTH: [Family; 2] = [Family::Shallow, Family::Steep];

    /// A point of the square in this family's frame (reflected in the diagonal for `Steep`);
    /// the map is its own inverse.
    #[inline]
    pub fn frame(self, p: Point) -> Point {
        match self {
            Family::Shallow => p,
            Family::Steep => Point::new(p.y(), p.x()).expect("a reflected point stays in range"),
        }
    }
}

/// A box of lines of one family: `[u0, u1] x [v0, v1]` with depths `du`, `dv` (the number of
/// halvings of each side of the root `[-1, 2]`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Cell {
    /// The family.
    pub family: Family,
    /// Height range at the start of the frame's x axis.
    pub u: [f64; 2],
    /// Height range at its end.
    pub v: [f64; 2],
    /// Halvings of the u side.
    pub du: u8,
    /// Halvings of the v side.
    pub dv: u8,
}

/// Which half of a split.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Half {
    /// The lower half of the split side.
    Low,
    /// The upper half.
    High,
}

impl Cell {
    /// The root cell of a family, `[-1, 2]^2`.
    pub fn root(family: Family) -> Cell {
        Cell {
            family,
            u: [-1.0, 2.0],
            v: [-1.0, 2.0],
            du: 0,
            dv: 0,
        }
    }

    /// True when no line of the cell can be a candidate line (module doc).
    pub fn is_clipped(&self) -> bool {
        let [u0, u1] = self.u;
        let [v0, v1] = self.v;
        v0 - u1 > 1.0 || u0 - v1 > 1.0 || (u1 < 0.0 && v1 < 0.0) || (u0 > 1.0 && v0 > 1.0)
    }

    /// Whether the cell can be split, and along which side: the one halved fewer times (the
    /// longer side), `u` on ties. `None` at [`MAX_DEPTH`] on both.
    pub fn split_axis(&self) -> Option<bool> {
        match (self.du < MAX_DEPTH, self.dv < MAX_DEPTH) {
            (false, false) => None,
            (true, false) => Some(true),
            (false, true) => Some(false),
            (true, true) => Some(self.du <= self.dv),
        }
    }

    /// One half of the cell split along `u` (`along_u`) or `v`.
    pub fn half(&self, along_u: bool, half: Half) -> Cell {
        let mut c = *self;
        let side = if along_u { &mut c.u } else { &mut c.v };
        // Exact: the midpoint of two multiples of 2^-d is a multiple of 2^-(d+1).
        let mid = 0.5 * (side[0] + side[1]);
        match half {
            Half::Low => side[1] = mid,
            Half::High => side[0] = mid,
        }
        if along_u {
            c.du += 1;
        } else {
            c.dv += 1;
        }
        c
    }

    /// The lowest line of the cell, `(u0, v0)`, as `(height at 0, slope)`: exact (module doc).
    #[inline]
    pub fn low_line(&self) -> (f64, f64) {
        (self.u[0], self.v[0] - self.u[0])
    }

    /// The highest line, `(u1, v1)`, as `(height at 0, slope)`.
    #[inline]
    pub fn high_line(&self) -> (f64, f64) {
        (self.u[1], self.v[1] - self.u[1])
    }

    /// Proven: every line of the cell has both points (of the square, given unreflected)
    /// strictly on the same side, both above its highest line or both below its lowest
    /// ([`classify`](crate::classify)'s float test with its proven margin, so `false` may
    /// also mean "not proven"). Then moving a point from `a` to `b` changes no line's count.
    pub fn separates_neither(&self, a: Point, b: Point) -> bool {
        let (a, b) = (self.family.frame(a), self.family.frame(b));
        let above = |p: Point| {
            let (h, s) = self.high_line();
            p.y() - (h + s * p.x()) > MARGIN
        };
        let below = |p: Point| {
            let (h, s) = self.low_line();
            (h + s * p.x()) - p.y() > MARGIN
        };
        (above(a) && above(b)) || (below(a) && below(b))
    }

    /// Exactly: does the line through the frame points `l`, `r` (with `l.x < r.x`) lie in the
    /// closed cell, `u0 <= u <= u1` and `v0 <= v <= v1`?
    ///
    /// A float filter decides most lines: [`line_uv`] gives `u`, `v` within [`UV_ERROR`]; a
    /// line further than that outside (inside) every side is out (in). Otherwise the height at
    /// `x = 0` is at least `u0` iff `(0, u0)` is on or below the line, the kernel's exact
    /// orientation of a point off the square ([`orient_to`]); likewise the other three sides.
    pub fn contains_line(&self, l: Point, r: Point) -> bool {
        debug_assert!(l.x() < r.x(), "bug: a line of the family is not vertical");
        if let Some((u, v)) = line_uv(l, r) {
            let e = UV_ERROR;
            // Exact: the corners and e are multiples of 2^-44 below 4 in size.
            let ([u0, u1], [v0, v1]) = (self.u, self.v);
            if u < u0 - e || u > u1 + e || v < v0 - e || v > v1 + e {
                return false;
            }
            if u > u0 + e && u < u1 - e && v > v0 + e && v < v1 - e {
                return true;
            }
        }
        // The side of a corner height (x, h) of the cell: left of `l -> r` (counter-clockwise)
        // when it is above the line. The corners lie outside the square, in [-1, 2].
        let side = |x: f64, h: f64| orient_to(l, r, x, h);
        side(0.0, self.u[0]) != Orientation::CounterClockwise
            && side(0.0, self.u[1]) != Orientation::Clockwise
            && side(1.0, self.v[0]) != Orientation::CounterClockwise
            && side(1.0, self.v[1]) != Orientation::Clockwise
    }
}

/// The proven error bound of [`line_uv`]: `2^-44`.
pub const UV_ERROR: f64 = 1.0 / (1u64 << 44) as f64;

/// The heights `(u, v)` at `x = 0` and `x = 1` of the line through `l`, `r` (`l.x < r.x`), each
/// within [`UV_ERROR`] of the exact value, when the computed slope is at most 4 in size
/// (`None` otherwise: no line of a cell is that steep, but the caller decides exactly).
///
/// Proof: `dx = r.x - l.x > 0` and `dy` are rounded once (relative error `u`; a subnormal
/// difference is exact), so `m = fl(dy / dx)` is within `3.01u |m*|` of the exact slope `m*`
/// (plus `2^-1074` on underflow), below `13u` for `|m| <= 4`. `fl(l.x m)` adds `4u`, the
/// subtraction from `l.y` (a result below 5 in size) `5u`, and `v = u + m` another `9u` and
/// the error of `m`: everything stays below `50u`, far inside `UV_ERROR = 512u`.
#[inline]
pub fn line_uv(l: Point, r: Point) -> Option<(f64, f64)> {
    let m = (r.y() - l.y()) / (r.x() - l.x());
    if m.abs() > 4.0 {
        return None;
    }
    let u = l.y() - l.x() * m;
    Some((u, u + m))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p(x: f64, y: f64) -> Point {
        Point::new(x, y).unwrap()
    }

    #[test]
    fn halving_is_exact_and_covers_the_parent() {
        let mut c = Cell::root(Family::Shallow);
        for k in 0..60 {
            let along = c.split_axis().unwrap();
            let lo = c.half(along, Half::Low);
            let hi = c.half(along, Half::High);
            let (a, b) = if along { (lo.u, hi.u) } else { (lo.v, hi.v) };
            assert_eq!(a[1], b[0]);
            assert!(a[0] < a[1] && b[0] < b[1], "step {k}");
            c = if k % 3 == 0 { lo } else { hi };
        }
        assert_eq!((c.du, c.dv), (30, 30));
    }

    #[test]
    fn membership_is_exact_on_the_boundary() {
        let c = Cell {
            family: Family::Shallow,
            u: [0.25, 0.5],
            v: [0.5, 0.75],
            du: 3,
            dv: 3,
        };
        // y = 1/4 + x/4 has u = 1/4, v = 1/2: a corner of the cell.
        assert!(c.contains_line(p(0.0, 0.25), p(1.0, 0.5)));
        assert!(c.contains_line(p(0.0, 0.5), p(1.0, 0.75)));
        // One ulp lower at x = 0.
        assert!(!c.contains_line(p(0.0, 0.25f64.next_down()), p(1.0, 0.5)));
        // Through (1/2, 3/8) and (1, 1/2): u = 1/4 exactly.
        assert!(c.contains_line(p(0.5, 0.375), p(1.0, 0.5)));
        // A subnormal point takes the big-integer path.
        assert!(!c.contains_line(p(f64::from_bits(3), 0.0), p(1.0, 0.5)));
    }

    #[test]
    fn clipping_keeps_every_line_of_slope_at_most_one_meeting_the_square() {
        // A cell whose lines all have slope > 1 is clipped; one containing slope 1 is not.
        let steep = Cell {
            family: Family::Shallow,
            u: [-1.0, -0.25],
            v: [1.25, 2.0],
            du: 2,
            dv: 2,
        };
        assert!(steep.is_clipped());
        let diagonal = Cell {
            family: Family::Shallow,
            u: [-1.0, 0.0],
            v: [1.0, 2.0],
            du: 2,
            dv: 2,
        };
        assert!(!diagonal.is_clipped());
        let below = Cell {
            family: Family::Shallow,
            u: [-1.0, -0.25],
            v: [-1.0, -0.25],
            du: 2,
            dv: 2,
        };
        assert!(below.is_clipped());
    }
}
