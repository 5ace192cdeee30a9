//! The geometry of the arrangement: the primal point of every line and the chord of every
//! special slope, and the exact comparisons of [`ArrangementTraits`] on them.
//!
//! # What it computes
//! A point `(x, y)` is the dual line `b = y - x m` (slope `-x`), and a point `(m, b)` of the
//! dual plane is the primal line `y = m x + b`. So:
//! - vertex `(a, b)` is the primal line through `p_a` and `p_b`; it is above the dual line of
//!   `q` exactly when `q` is strictly below that primal line, that is right of it directed by
//!   increasing `x`: `orient(p_lo, p_hi, q)` clockwise, with `p_lo.x < p_hi.x`;
//! - the `m` of a vertex is the slope of its primal line, and of a special slope the slope of its
//!   chord: `compare_slopes` on the primal points;
//! - dual slopes compare as `-x`; at `m -> -infinity` the line of greater `x` is higher, at
//!   `m -> +infinity` the one of smaller `x`, and parallel lines (equal `x`) by `y`.
//!
//! # Exactness
//! `orient` and `compare_slopes` are the kernel's filtered predicates with exact fallbacks;
//! the other comparisons are of coordinates, which are exact binary64 numbers (never NaN, no
//! `-0.0` in a [`Point`]).
//!
//! # Complexity
//! O(1) per comparison; O(1) expected per point registered (one hash).

use crate::dcel::{End, LineId};
use crate::specials::SpecialId;
use crate::traits::ArrangementTraits;
use geom_predicates::{Orientation, Point, compare_slopes, orient, special_chords};
use std::cmp::Ordering;
use std::collections::HashMap;

/// The primal points of the lines (by [`LineId`]) and the chords of the special slopes (by
/// [`SpecialId`]).
#[derive(Clone, Debug, Default)]
pub(crate) struct PrimalPoints {
    pts: Vec<Point>,
    index: HashMap<Point, LineId>,
    chords: Vec<[Point; 2]>,
}

impl PrimalPoints {
    /// Room for `lines` lines.
    pub(crate) fn with_capacity(lines: usize) -> PrimalPoints {
        PrimalPoints {
            pts: Vec::with_capacity(lines.max(4)),
            index: HashMap::with_capacity(lines.max(4)),
            chords: Vec::new(),
        }
    }

    /// Registers the point of line `l` (the next line). For a data point (`specials`) its
    /// special chords are registered too, sorted by slope, each ordered by `x`; vertical chords
    /// are left out (they are the vertical candidates). Returns the number of chords.
    pub(crate) fn add_line(&mut self, l: LineId, p: Point, specials: bool) -> usize {
        debug_assert_eq!(l.index(), self.pts.len());
        self.pts.push(p);
        self.index.insert(p, l);
        if !specials {
            return 0;
        }
        let mut chords: Vec<[Point; 2]> = special_chords(p)
            .filter(|(a, b)| a.x() != b.x())
            .map(|(a, b)| if a.x() < b.x() { [a, b] } else { [b, a] })
            .collect();
        chords.sort_by(|c, d| {
            compare_slopes(c[0], c[1], d[0], d[1]).expect("chord ends are distinct")
        });
        let n = chords.len();
        self.chords.extend(chords);
        n
    }

    /// The line of a point, if it has one.
    #[inline]
    pub(crate) fn line_of(&self, p: Point) -> Option<LineId> {
        self.index.get(&p).copied()
    }

    /// The point whose dual line `l` is.
    #[inline]
    pub(crate) fn point(&self, l: LineId) -> Point {
        self.pts[l.index()]
    }

    /// The points of all lines, by line.
    pub(crate) fn points(&self) -> &[Point] {
        &self.pts
    }

    /// The chord of special slope `s`, ordered by `x`.
    #[inline]
    pub(crate) fn chord(&self, s: SpecialId) -> [Point; 2] {
        self.chords[s.index()]
    }

    /// The number of chords.
    pub(crate) fn chord_count(&self) -> usize {
        self.chords.len()
    }

    /// The primal line of vertex `(a, b)` as two points ordered by `x`.
    #[inline]
    pub(crate) fn primal_line(&self, a: LineId, b: LineId) -> [Point; 2] {
        let (pa, pb) = (self.point(a), self.point(b));
        if pa.x() < pb.x() { [pa, pb] } else { [pb, pa] }
    }

    /// The number of pairs of parallel lines (points of equal `x`).
    pub(crate) fn parallel_pairs(&self) -> u64 {
        let mut by_x: HashMap<u64, u64> = HashMap::new();
        for p in &self.pts {
            *by_x.entry(p.x().to_bits()).or_insert(0) += 1;
        }
        by_x.values().map(|g| g * (g - 1) / 2).sum()
    }

    /// True when the chord of `s` passes through the point of `l`.
    pub(crate) fn chord_through(&self, s: SpecialId, l: LineId) -> bool {
        let [a, b] = self.chord(s);
        orient(a, b, self.point(l)) == Orientation::Collinear
    }

    /// Bytes reserved by the points and chords (the index not counted).
    pub(crate) fn capacity_bytes(&self) -> u64 {
        (self.pts.capacity() * std::mem::size_of::<Point>()
            + self.chords.capacity() * std::mem::size_of::<[Point; 2]>()) as u64
    }
}

impl ArrangementTraits for PrimalPoints {
    #[inline]
    fn compare_vertex_to_line(&self, a: LineId, b: LineId, k: LineId) -> Ordering {
        let [lo, hi] = self.primal_line(a, b);
        match orient(lo, hi, self.point(k)) {
            Orientation::Clockwise => Ordering::Greater,
            Orientation::CounterClockwise => Ordering::Less,
            Orientation::Collinear => Ordering::Equal,
        }
    }

    #[inline]
    fn compare_slopes(&self, a: LineId, b: LineId) -> Ordering {
        // Slope -x: the greater x is the smaller slope.
        self.point(b).x().total_cmp(&self.point(a).x())
    }

    #[inline]
    fn compare_ends(&self, end: End, k: LineId, l: LineId) -> Ordering {
        let (pk, pl) = (self.point(k), self.point(l));
        let by_x = match end {
            // At m -> -infinity, b = y - x m grows with x.
            End::Left => pk.x().total_cmp(&pl.x()),
            // At m -> +infinity the smaller x is higher.
            End::Right => pl.x().total_cmp(&pk.x()),
        };
        by_x.then(pk.y().total_cmp(&pl.y()))
    }

    #[inline]
    fn compare_vertices_m(&self, v: [LineId; 2], w: [LineId; 2]) -> Ordering {
        let (a, b) = (self.point(v[0]), self.point(v[1]));
        let (c, d) = (self.point(w[0]), self.point(w[1]));
        compare_slopes(a, b, c, d).expect("the lines of a vertex have distinct points")
    }

    #[inline]
    fn compare_special_m(&self, s: SpecialId, v: [LineId; 2]) -> Ordering {
        let [a, b] = self.chord(s);
        compare_slopes(a, b, self.point(v[0]), self.point(v[1]))
            .expect("chord ends and the lines of a vertex are distinct points")
    }
}
