//! The table of every candidate line of the current pattern, with its counts and the enclosure
//! of its area, kept up to date when a point is inserted or replaced.
//!
//! # Invariant
//! For the current pattern `P` (`n` points, `points[i]` the point with index `i`), the table
//! holds, each with its exact counts over `P` left of and on `a -> b` and a proven enclosure of
//! the area left of it:
//! - for each pair of indices `i < j` with `points[i] != points[j]`, the line through them,
//!   owned by `[i, j]`;
//! - for each index `i`, the lines through `points[i]` and each corner, its special-slope
//!   chords and its vertical (one line per distinct direction), owned by `[i, none]`;
//! - the six lines through two corners ([`Point::CORNER_PAIRS`]), owned by `[none, none]`.
//!
//! That is every candidate line of the notes (section 2), some of them several times (a line
//! through three collinear points appears once per pair); repeats only cost time. Since every
//! line of the table is a line of the plane with its exact counts, `max d` over the table is
//! exactly `D(P)`.
//!
//! # Updates (N points, L ~ N^2 / 2 lines)
//! - Insert `q` (on-line search): every line's counts gain `q`'s side (one exact orientation
//!   per line), and the lines through `q` come from one radial sweep around `q`:
//!   O(L + N log N) = O(N^2).
//! - Replace `points[i] = r` by `q` (off-line search): the lines owned by `i` are dropped (they
//!   are the lines through `r`), every other line's counts change by the side of `q` minus the
//!   side of `r` (two orientations), and the lines through `q` come from one sweep: O(N^2)
//!   instead of the O(N^2 log N) of a from-scratch sweep.

use crate::pivot::others;
#[cfg(test)]
use crate::{SearchStats, exact::MaxD};
use edge_core::{SideCounts, count_left};
use geom_predicates::{
    Enclosure, Orientation, Point, area_left_enclosure, area_left_enclosure_with_sides, orient,
};
#[cfg(test)]
use num_rational::BigRational;
use primal_sweep::PivotSweep;
use std::num::NonZeroU32;
use std::ops::ControlFlow;

/// The index of a point that owns a line (the line passes through it), stored as `index + 1`
/// so that `Option<Owner>` (`None`: a corner or a point that only defines a line) takes 4
/// bytes and a [`Line`] stays 64.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct Owner(NonZeroU32);

impl Owner {
    /// The owner of index `i`.
    ///
    /// # Panics
    /// If `i` is `u32::MAX` (a pattern has fewer points than that).
    #[inline]
    fn new(i: u32) -> Owner {
        Owner(
            i.checked_add(1)
                .and_then(NonZeroU32::new)
                .expect("bug: a point index of u32::MAX"),
        )
    }

    /// The point's index.
    #[cfg(test)]
    fn index(self) -> usize {
        (self.0.get() - 1) as usize
    }
}

/// One line of the table (64 bytes).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Line {
    pub a: Point,
    pub b: Point,
    pub area: Enclosure,
    pub open: u32,
    pub closed: u32,
    pub owners: [Option<Owner>; 2],
}

const _: () = assert!(std::mem::size_of::<Line>() == 64);

impl Line {
    #[inline]
    pub fn counts(&self) -> SideCounts {
        SideCounts {
            open: self.open as usize,
            closed: self.closed as usize,
        }
    }

    /// The counts after adding `add` and removing `remove` (which must be counted now).
    #[inline]
    pub fn counts_with(&self, add: Option<Point>, remove: Option<Point>) -> SideCounts {
        let (mut open, mut closed) = (self.open as usize, self.closed as usize);
        if let Some(q) = add {
            let (o, c) = side(self.a, self.b, q);
            open += o;
            closed += c;
        }
        if let Some(r) = remove {
            let (o, c) = side(self.a, self.b, r);
            open -= o;
            closed -= c;
        }
        SideCounts { open, closed }
    }
}

/// What one point adds to `(open, closed)` of the line `a -> b`.
#[inline]
pub(crate) fn side(a: Point, b: Point, q: Point) -> (usize, usize) {
    match orient(a, b, q) {
        Orientation::CounterClockwise => (1, 1),
        Orientation::Collinear => (0, 1),
        Orientation::Clockwise => (0, 0),
    }
}

/// The candidate lines of a pattern; see the module doc.
#[derive(Clone, Debug)]
pub(crate) struct LineTable {
    pub lines: Vec<Line>,
    sweep: PivotSweep,
}

impl LineTable {
    /// The table of `points`, from scratch: one pivot sweep per point, O(N^2 log N).
    pub fn build(points: &[Point]) -> LineTable {
        let mut t = LineTable {
            lines: Vec::with_capacity(points.len() * (points.len() + 13) / 2 + 6),
            sweep: PivotSweep::default(),
        };
        for [a, b] in Point::CORNER_PAIRS {
            let c = count_left(points, a, b);
            t.lines.push(Line {
                a,
                b,
                area: area_left_enclosure(a, b),
                open: c.open as u32,
                closed: c.closed as u32,
                owners: [None, None],
            });
        }
        for k in 0..points.len() {
            t.add_lines_through(points, k, true);
        }
        t
    }

    /// Pushes the lines through `points[k]` for the pattern `points`; with `only_later`, pair
    /// lines only towards larger indices (the others are there already).
    fn add_lines_through(&mut self, points: &[Point], k: usize, only_later: bool) {
        let owner = k as u32;
        let me = Some(Owner::new(owner));
        let lines = &mut self.lines;
        let _ = self
            .sweep
            .run::<()>(points[k], 1, others(points, Some(k)), |line| {
                let mut area = None;
                let mut area_of = || {
                    *area.get_or_insert_with(|| area_left_enclosure_with_sides(line.corner_sides))
                };
                let mut push = |other_owner: Option<Owner>| {
                    lines.push(Line {
                        a: line.through[0],
                        b: line.through[1],
                        area: area_of(),
                        open: line.counts.open as u32,
                        closed: line.counts.closed as u32,
                        owners: [me, other_owner],
                    });
                };
                let mut other = false;
                for it in line.items {
                    match it.payload().tag() {
                        None => other = true,
                        Some(tag) if !only_later || tag > owner => push(Some(Owner::new(tag))),
                        Some(_) => {}
                    }
                }
                if other {
                    push(None);
                }
                ControlFlow::Continue(())
            });
    }

    /// The pattern gained `points.last()` (already pushed): O(L + N log N). Calls `visit`
    /// with the index and the updated data of every line of the new table.
    pub fn insert_last(&mut self, points: &[Point], mut visit: impl FnMut(u32, &Line)) {
        let k = points.len() - 1;
        let q = points[k];
        for (idx, l) in self.lines.iter_mut().enumerate() {
            let (o, c) = side(l.a, l.b, q);
            l.open += o as u32;
            l.closed += c as u32;
            visit(idx as u32, l);
        }
        let old = self.lines.len();
        self.add_lines_through(points, k, false);
        for (idx, l) in self.lines.iter().enumerate().skip(old) {
            visit(idx as u32, l);
        }
    }

    /// `points[i]` was `r` and is now `points[i]`: O(L + N log N). Calls `visit` with the
    /// index and the updated data of every line of the new table.
    pub fn replace(
        &mut self,
        points: &[Point],
        i: usize,
        r: Point,
        mut visit: impl FnMut(u32, &Line),
    ) {
        let q = points[i];
        let owner = Some(Owner::new(i as u32));
        let mut w = 0;
        for k in 0..self.lines.len() {
            let mut l = self.lines[k];
            if l.owners[0] == owner || l.owners[1] == owner {
                continue;
            }
            let (qo, qc) = side(l.a, l.b, q);
            let (ro, rc) = side(l.a, l.b, r);
            l.open = l.open + qo as u32 - ro as u32;
            l.closed = l.closed + qc as u32 - rc as u32;
            self.lines[w] = l;
            visit(w as u32, &l);
            w += 1;
        }
        self.lines.truncate(w);
        self.add_lines_through(points, i, false);
        for (idx, l) in self.lines.iter().enumerate().skip(w) {
            visit(idx as u32, l);
        }
    }

    /// The exact maximum of `d` over the table for `n` points: `D(P)`. O(L). (The searches
    /// fuse this into their update passes.)
    #[cfg(test)]
    pub fn max_d(&self, n: usize, stats: &mut SearchStats) -> BigRational {
        let mut m = MaxD::new(n);
        for l in &self.lines {
            m.consider(l.a, l.b, l.area, l.counts(), stats);
        }
        m.finish(stats)
            .expect("the table always has the corner pairs")
    }

    /// Recounts every line from scratch and checks the counts and the owners' invariant; for
    /// tests. O(L N).
    #[cfg(test)]
    pub fn check_counts(&self, points: &[Point]) {
        for l in &self.lines {
            let c = count_left(points, l.a, l.b);
            assert_eq!(l.counts(), c, "line {l:?}");
            for o in l.owners.into_iter().flatten() {
                assert_eq!(orient(l.a, l.b, points[o.index()]), Orientation::Collinear);
            }
        }
    }
}
