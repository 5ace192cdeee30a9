//! The exact comparisons the arrangement asks of its geometry (CGAL's traits idea).
//!
//! # What it is
//! The topology ([`crate::dcel`]) and the zone walk ([`crate::zone`]) never see a coordinate;
//! every geometric decision they need is one of the functors below, each answering with an
//! [`Ordering`] (`Greater` = above / to the right / higher), exactly. The geometry of this crate,
//! [`PrimalPoints`](crate::geometry::PrimalPoints), answers them with `geom_predicates::orient`
//! and `geom_predicates::compare_slopes` on the primal points of the lines; a test geometry of
//! lines with integer coefficients ([`crate::zone`]'s tests) answers them with integers.
//!
//! The dual plane has coordinates `(m, b)`; the functors name lines only by their handles, and
//! "vertex `(a, b)`" is the point where the non-parallel lines `a` and `b` meet.
//!
//! | functor | CGAL analogue | used by |
//! |---|---|---|
//! | [`compare_vertex_to_line`](ArrangementTraits::compare_vertex_to_line) | `Compare_y_at_x_2` | the zone walk: which side of the new line a face corner is |
//! | [`compare_slopes`](ArrangementTraits::compare_slopes) | `Compare_y_at_x_right_2` | the order of directions around a vertex |
//! | [`compare_ends`](ArrangementTraits::compare_ends) | `Compare_y_near_boundary_2` | the cyclic order of the ends at infinity (the frame) |
//! | [`compare_vertices_m`](ArrangementTraits::compare_vertices_m) | `Compare_x_2` | validation: vertices strictly increasing along a line |
//! | [`compare_special_m`](ArrangementTraits::compare_special_m) | `Compare_x_2` | which piece of a split edge holds a special slope |
//!
//! # Complexity
//! Each functor is O(1) (a filtered predicate with an exact fallback in the primal geometry).

use crate::dcel::{End, LineId};
use crate::specials::SpecialId;
use std::cmp::Ordering;

/// The exact comparisons of an arrangement of lines in the dual plane.
pub(crate) trait ArrangementTraits {
    /// Where the vertex `(a, b)` is relative to line `k`: `Greater` above it, `Equal` on it,
    /// `Less` below it. `a` and `b` are not parallel.
    fn compare_vertex_to_line(&self, a: LineId, b: LineId, k: LineId) -> Ordering;

    /// The dual slopes of two lines: `Equal` exactly when they are parallel (or the same line).
    /// At a common vertex, the rightward direction of the line of smaller slope comes first
    /// counter-clockwise from straight down.
    fn compare_slopes(&self, a: LineId, b: LineId) -> Ordering;

    /// The heights of the `end` ends of the lines `k` and `l` (at `m -> -infinity` or
    /// `m -> +infinity`): `Greater` when `k`'s end is above `l`'s. `Equal` only for `k == l`:
    /// parallel lines are ordered by their height, crossing ones by their slopes.
    fn compare_ends(&self, end: End, k: LineId, l: LineId) -> Ordering;

    /// The `m` of vertex `v = (a, b)` against that of vertex `w = (c, d)`.
    fn compare_vertices_m(&self, v: [LineId; 2], w: [LineId; 2]) -> Ordering;

    /// The `m` of the dual point of special slope `s` against that of vertex `v = (a, b)`.
    fn compare_special_m(&self, s: SpecialId, v: [LineId; 2]) -> Ordering;
}
