//! The pencil of lines through a pivot: directions in exact angular order, grouped into lines,
//! with the exact side of every corner of the square on each line.
//!
//! A [`Pencil`] about a pivot `p` holds *rays*: points `q != p`, each with a payload of the
//! caller's, and always the four corners (those that are not `p`). A ray's vector `v = q - p`
//! is reduced to the half-open upper half-plane: *flipped* to `-v` when `v_y < 0` or (`v_y = 0`
//! and `v_x < 0`), an exact test (the signs of rounded differences are exact). The rays are
//! sorted by the angle `alpha` in `[0, pi)` of the reduced vector and grouped by equal angle;
//! each group is one line through `p`, and [`Pencil::lines`] yields them as a line through `p`
//! turns from `theta = 0-` to `pi`.
//!
//! # Exact order with a float key
//! The sort key is the pseudo-angle `-r_x / (|r_x| + r_y)` of the reduced vector, increasing in
//! `alpha` on `[0, pi)` and within `5u` of its exact value for well-scaled inputs (two rounded
//! differences perturb the ratio by at most `2u` relatively, the sum and the quotient by `u`
//! each; it is at most 1 in size). Keys further apart than `GAP = 16u` are therefore in their
//! exact order; each run of keys closer than that is re-sorted with the exact comparator
//! ([`orient()`](crate::orient()), its sign reversed when exactly one ray is flipped), which
//! also splits it into groups of exactly equal direction. Two rays of equal direction have keys
//! within `10u`, so they fall in one run and end up adjacent. Pencils with a point that is not
//! well scaled are sorted with the exact comparator throughout.
//!
//! # The corner sides
//! Let the line have direction `u(theta)`. A ray at reduced angle `alpha > theta` has its
//! reduced vector strictly left of `u`; so an unflipped ray's point is left of the line and a
//! flipped one's right, before the ray's group; at the group the point is on the line; after it
//! the sides swap. The corners are rays, so along the exact order the pencil knows the side of
//! each corner on every line without an orientation test; a corner equal to `p` is on every
//! line through `p`. A group's line is directed along `u`: from `p` to its first ray's point
//! when that ray is unflipped, from the point to `p` when it is flipped. This is the invariant
//! of [`CornerSides`], and why a pencil may build one.
//!
//! Cost: O(K log K) comparisons for K rays, almost all on the float key.

use crate::exact::U;
use crate::{CornerSides, Orientation, Point, orient};
use std::cmp::Ordering;

/// Keys closer than this may be out of exact order and are re-sorted exactly.
const GAP: f64 = 16.0 * U;

/// One direction seen from the pivot: a point and the caller's payload.
#[derive(Clone, Copy, Debug)]
pub struct Ray<T> {
    q: Point,
    key: f64,
    flipped: bool,
    /// Which corner of the square this ray is (index into `Point::CORNERS`), if the pencil
    /// added it as one.
    corner: Option<u8>,
    payload: T,
}

impl<T> Ray<T> {
    #[inline]
    fn new(p: Point, q: Point, payload: T, corner: Option<u8>) -> Ray<T> {
        let (vx, vy) = (q.x() - p.x(), q.y() - p.y());
        // The signs of rounded differences are the exact signs.
        let flipped = vy < 0.0 || (vy == 0.0 && vx < 0.0);
        let (rx, ry) = if flipped { (-vx, -vy) } else { (vx, vy) };
        Ray {
            q,
            key: -rx / (rx.abs() + ry),
            flipped,
            corner,
            payload,
        }
    }

    /// The point.
    #[inline]
    pub fn point(&self) -> Point {
        self.q
    }

    /// Whether the point lies below the pivot, or level with it and to its left: then it is
    /// right of the turning line before its group and left of it after, and the line of its
    /// group runs from the point towards the pivot.
    #[inline]
    pub fn flipped(&self) -> bool {
        self.flipped
    }

    /// The corner (index into [`Point::CORNERS`]) when the pencil added this ray as one.
    #[inline]
    pub fn corner(&self) -> Option<usize> {
        self.corner.map(usize::from)
    }

    /// The caller's payload.
    #[inline]
    pub fn payload(&self) -> &T {
        &self.payload
    }
}

/// The rays about one pivot, with the buffer reused from pivot to pivot.
///
/// ```
/// use geom_predicates::pencil::Pencil;
/// use geom_predicates::{CornerSides, Point};
/// let p = |x, y| Point::new(x, y).unwrap();
/// let mut pencil = Pencil::new();
/// // About the centre; the corners carry the payload "corner", the other points their names.
/// pencil.reset(p(0.5, 0.5));
/// for (q, name) in [(p(0.75, 0.5), "east"), (p(0.25, 0.5), "west"), (p(0.5, 0.75), "north")] {
///     assert!(pencil.push(q, name));
/// }
/// assert!(!pencil.push(p(0.5, 0.5), "the pivot has no direction"));
/// pencil.push_corners(|_| "corner");
/// let mut lines = Vec::new();
/// for line in pencil.lines() {
///     let mut names: Vec<&str> = line.rays().iter().map(|r| *r.payload()).collect();
///     names.sort();
///     lines.push(names);
/// }
/// // The horizontal first (east and west on one line), then the diagonal through (1, 1) and
/// // (0, 0), the vertical, the other diagonal.
/// assert_eq!(lines, [vec!["east", "west"], vec!["corner"; 2], vec!["north"], vec!["corner"; 2]]);
/// // Every line comes with its exact corner sides.
/// for line in pencil.lines() {
///     let [a, b] = line.through();
///     assert_eq!(line.corner_sides(), CornerSides::of(a, b));
/// }
/// ```
#[derive(Clone, Debug)]
pub struct Pencil<T> {
    pivot: Point,
    rays: Vec<Ray<T>>,
    well_scaled: bool,
    /// Whether [`push_corners`](Self::push_corners) ran since the last reset.
    has_corners: bool,
    /// The corner sides on the line at `theta = 0-`, before the first group.
    first_sides: [Orientation; 4],
}

impl<T> Default for Pencil<T> {
    fn default() -> Pencil<T> {
        Pencil {
            pivot: Point::CORNERS[0],
            rays: Vec::new(),
            well_scaled: true,
            has_corners: false,
            first_sides: [Orientation::Collinear; 4],
        }
    }
}

impl<T> Pencil<T> {
    /// An empty pencil about the origin, with no rays (not even the corners).
    pub fn new() -> Pencil<T> {
        Pencil::default()
    }

    /// Empties the pencil and starts one about `pivot`. Rays come in by [`push`](Self::push)
    /// and, once per pivot, [`push_corners`](Self::push_corners).
    pub fn reset(&mut self, pivot: Point) {
        self.pivot = pivot;
        self.rays.clear();
        self.well_scaled = pivot.is_well_scaled();
        self.has_corners = false;
        self.first_sides = [Orientation::Collinear; 4];
    }

    /// Adds a ray for each corner that is not the pivot, carrying `corner_payload(i)` for
    /// `Point::CORNERS[i]`. Every pencil needs them before [`lines`](Self::lines); where they
    /// come among the other rays decides only which ray of a group is listed first.
    pub fn push_corners(&mut self, mut corner_payload: impl FnMut(usize) -> T) {
        self.has_corners = true;
        for (i, c) in Point::CORNERS.into_iter().enumerate() {
            if c != self.pivot {
                let ray = Ray::new(self.pivot, c, corner_payload(i), Some(i as u8));
                // Before the first group, an unflipped corner is left of the line, a flipped
                // one right; a corner at the pivot is on every line.
                self.first_sides[i] = if ray.flipped {
                    Orientation::Clockwise
                } else {
                    Orientation::CounterClockwise
                };
                self.rays.push(ray);
            }
        }
    }

    /// Adds the ray towards `q` and returns true; returns false and adds nothing when `q` is
    /// the pivot (it has no direction: callers fold such points into the pivot).
    #[inline]
    #[must_use = "a point at the pivot is not added"]
    pub fn push(&mut self, q: Point, payload: T) -> bool {
        if q == self.pivot {
            return false;
        }
        // A store only in the rare case (this is the sweep's innermost push).
        if !q.is_well_scaled() {
            self.well_scaled = false;
        }
        self.rays.push(Ray::new(self.pivot, q, payload, None));
        true
    }

    /// The pivot.
    pub fn pivot(&self) -> Point {
        self.pivot
    }

    /// The rays, corners included, in no particular order (the angular order once
    /// [`lines`](Self::lines) has run).
    pub fn rays(&self) -> &[Ray<T>] {
        &self.rays
    }

    /// The lines through the pivot and at least one ray, in the order of the turn from
    /// `theta = 0-` to `pi`, each with its rays and its exact corner sides. Sorts the rays
    /// first (O(K log K)).
    ///
    /// # Panics
    /// If the corners were not pushed since the last reset: without them the pencil cannot
    /// know their sides.
    pub fn lines(&mut self) -> Lines<'_, T> {
        assert!(self.has_corners, "bug: a pencil without its corners");
        sort_rays(self.pivot, &mut self.rays, self.well_scaled);
        Lines {
            pivot: self.pivot,
            rays: &self.rays,
            well_scaled: self.well_scaled,
            start: 0,
            between: self.first_sides,
        }
    }
}

/// The lines of a [`Pencil`], in the order of the turn.
#[derive(Clone, Debug)]
pub struct Lines<'a, T> {
    pivot: Point,
    rays: &'a [Ray<T>],
    well_scaled: bool,
    /// The first ray of the next group.
    start: usize,
    /// The corner sides on a line strictly between the last group and the next.
    between: [Orientation; 4],
}

/// One line of a [`Pencil`]: the rays on it and its exact corner sides.
#[derive(Clone, Copy, Debug)]
pub struct PencilLine<'a, T> {
    rays: &'a [Ray<T>],
    sides: CornerSides,
}

impl<'a, T> PencilLine<'a, T> {
    /// The rays on the line (the pivot itself is not among them), in exact angular order (all
    /// of one direction).
    #[inline]
    pub fn rays(&self) -> &'a [Ray<T>] {
        self.rays
    }

    /// Two points of the line, in the direction of the turn: the pivot and the first ray's
    /// point (see the module doc for the order).
    #[inline]
    pub fn through(&self) -> [Point; 2] {
        self.sides.through()
    }

    /// The line with the exact side of each corner.
    #[inline]
    pub fn corner_sides(&self) -> CornerSides {
        self.sides
    }
}

impl<'a, T> Iterator for Lines<'a, T> {
    type Item = PencilLine<'a, T>;

    // Always inlined: one call per line of the sweep's hot loop, whose state then stays in
    // registers (measured: out of line, the sweep ran about 4% more instructions).
    #[inline(always)]
    fn next(&mut self) -> Option<PencilLine<'a, T>> {
        let rays = self.rays;
        let start = self.start;
        if start >= rays.len() {
            return None;
        }
        let mut end = start + 1;
        while end < rays.len()
            && (!self.well_scaled || rays[end].key - rays[end - 1].key <= GAP)
            && exact_cmp(self.pivot, &rays[start], &rays[end]) == Ordering::Equal
        {
            end += 1;
        }
        let group = &rays[start..end];
        let mut sides = self.between;
        let mut pass = |r: &Ray<T>| {
            if let Some(c) = r.corner {
                let c = usize::from(c);
                sides[c] = Orientation::Collinear;
                self.between[c] = if r.flipped {
                    Orientation::CounterClockwise
                } else {
                    Orientation::Clockwise
                };
            }
        };
        // Most groups hold one ray: no loop for them (with the same in the sweep, 2.6% fewer
        // instructions in all).
        if let [r] = group {
            pass(r);
        } else {
            group.iter().for_each(pass);
        }
        self.start = end;
        let q = &group[0];
        let through = if q.flipped {
            [q.q, self.pivot]
        } else {
            [self.pivot, q.q]
        };
        Some(PencilLine {
            rays: group,
            sides: CornerSides::trusted(through, sides),
        })
    }
}

/// The exact order of two rays by the angle of their reduced vectors.
#[inline]
fn exact_cmp<T>(p: Point, a: &Ray<T>, b: &Ray<T>) -> Ordering {
    let o = orient(p, a.q, b.q);
    let o = if a.flipped != b.flipped {
        o.reverse()
    } else {
        o
    };
    match o {
        Orientation::CounterClockwise => Ordering::Less,
        Orientation::Collinear => Ordering::Equal,
        Orientation::Clockwise => Ordering::Greater,
    }
}

fn sort_rays<T>(p: Point, rays: &mut [Ray<T>], well_scaled: bool) {
    if !well_scaled {
        rays.sort_by(|a, b| exact_cmp(p, a, b));
        return;
    }
    rays.sort_unstable_by(|a, b| a.key.total_cmp(&b.key));
    let mut start = 0;
    while start < rays.len() {
        let mut end = start + 1;
        while end < rays.len() && rays[end].key - rays[end - 1].key <= GAP {
            end += 1;
        }
        if end - start > 1 {
            rays[start..end].sort_by(|a, b| exact_cmp(p, a, b));
        }
        start = end;
    }
}

#[cfg(test)]
mod tests;
