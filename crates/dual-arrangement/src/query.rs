//! Read access to an arrangement: counts, iteration with handles, navigation, lines and levels.
//!
//! Everything here reads the structure; nothing decides geometry except
//! [`Arrangement::lines_through`] (which sorts by the primal `x`). Costs: O(1) per navigation
//! step, O(degree) for [`Arrangement::prev`] and each step of [`Arrangement::line_edges`], O(size)
//! for the iterators over all elements.
//!
//! ```
//! use dual_arrangement::{Arrangement, VertexKind};
//! use geom_predicates::Point;
//! let p = |x, y| Point::new(x, y).unwrap();
//! let arr = Arrangement::build(&[p(0.25, 0.5), p(0.75, 0.375), p(0.75, 0.375)], &Default::default()).unwrap();
//! // Every face boundary is a closed cycle: next, then back with prev.
//! for f in arr.faces() {
//!     for h in arr.face_boundary(f) {
//!         assert_eq!(arr.face(h), f);
//!         assert_eq!(arr.prev(arr.next(h)), h);
//!         assert_eq!(arr.destination(h), arr.origin(arr.next(h)));
//!     }
//! }
//! // Around a finite vertex, the levels of the faces range over [C_open, C_closed].
//! for v in arr.vertices() {
//!     let c = arr.vertex_counts(v).unwrap();
//!     let levels: Vec<u32> = arr.outgoing(v).map(|h| arr.face_level(arr.face(h)).unwrap()).collect();
//!     assert_eq!(*levels.iter().min().unwrap() as usize, c.open);
//!     assert_eq!(*levels.iter().max().unwrap() as usize, c.closed);
//! }
//! // Walking the line of the doubled point: the level drops by 2 from below to above.
//! let l = arr.line_of(p(0.75, 0.375)).unwrap();
//! assert_eq!(arr.line_multiplicity(l), 2);
//! for h in arr.line_edges(l) {
//!     let (above, below) = (arr.face(h), arr.face(h.twin()));
//!     assert_eq!(arr.face_level(below).unwrap(), arr.face_level(above).unwrap() + 2);
//! }
//! // The line's first and last vertices are its ends at infinity.
//! let first = arr.line_edges(l).next().unwrap();
//! assert!(matches!(arr.vertex_kind(arr.origin(first)), VertexKind::AtInfinity { .. }));
//! ```

use crate::arrangement::{
    Arrangement, FRAME, KIND_LEFT, KIND_MULTI, KIND_RIGHT, KIND_SIMPLE, NONE, SPECIAL_AT_VERTEX,
};
use crate::handles::{EdgeId, FaceId, HalfEdgeId, LineId, VertexId};
use edge_core::SideCounts;
use geom_predicates::Point;

/// Which end of a line a vertex at infinity is.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum End {
    /// `m -> -infinity`.
    Left,
    /// `m -> +infinity`.
    Right,
}

/// What a vertex is.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum VertexKind {
    /// A point `(m, b)` of the dual plane where two or more lines meet: the primal line
    /// `y = m x + b` through their points.
    Finite,
    /// A symbolic end of a line at infinity, on the frame.
    AtInfinity {
        /// The line.
        line: LineId,
        /// Which end.
        end: End,
    },
}

/// The sizes of an arrangement (the frame at infinity not counted).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Counts {
    /// Finite vertices.
    pub vertices: usize,
    /// Edges on lines, the unbounded ones included.
    pub edges: usize,
    /// Faces, the unbounded ones included.
    pub faces: usize,
    /// Distinct lines, the four boundary lines included.
    pub lines: usize,
    /// Data points, with multiplicity.
    pub points: usize,
}

impl Arrangement {
    /// The counts of vertices, edges, faces, lines and points. They satisfy Euler's formula
    /// `vertices - edges + faces = 1`.
    ///
    /// ```
    /// use dual_arrangement::Arrangement;
    /// use geom_predicates::Point;
    /// let arr = Arrangement::build(&[Point::new(0.5, 0.5).unwrap()], &Default::default()).unwrap();
    /// let c = arr.counts();
    /// assert_eq!(c.vertices as i64 - c.edges as i64 + c.faces as i64, 1);
    /// ```
    pub fn counts(&self) -> Counts {
        let lines = self.lines.len();
        Counts {
            vertices: self.verts.len() - 2 * lines,
            edges: self.he.len() / 2 - 2 * lines,
            faces: self.faces.len() - 1,
            lines,
            points: self.n_points,
        }
    }

    /// The smallest and largest level of a face: always `(0, N)` once built (the face above
    /// every line and the one below every line), given here for reports.
    pub fn level_range(&self) -> (u32, u32) {
        self.faces()
            .filter_map(|f| self.face_level(f))
            .fold((u32::MAX, 0), |(lo, hi), l| (lo.min(l), hi.max(l)))
    }

    /// The finite vertices.
    pub fn vertices(&self) -> impl Iterator<Item = VertexId> + '_ {
        (0..self.verts.len() as u32)
            .filter(|&v| matches!(self.verts[v as usize].kind(), KIND_SIMPLE | KIND_MULTI))
            .map(VertexId)
    }

    /// The ends at infinity of all lines.
    pub fn vertices_at_infinity(&self) -> impl Iterator<Item = VertexId> + '_ {
        (0..self.verts.len() as u32)
            .filter(|&v| matches!(self.verts[v as usize].kind(), KIND_LEFT | KIND_RIGHT))
            .map(VertexId)
    }

    /// The edges on lines (frame edges left out).
    pub fn edges(&self) -> impl Iterator<Item = EdgeId> + '_ {
        (0..(self.he.len() / 2) as u32)
            .filter(|&e| self.he[2 * e as usize].line != FRAME)
            .map(EdgeId)
    }

    /// The faces of the arrangement (the outer face beyond the frame left out).
    pub fn faces(&self) -> impl Iterator<Item = FaceId> + '_ {
        (1..self.faces.len() as u32).map(FaceId)
    }

    /// The lines, boundary lines first.
    pub fn lines(&self) -> impl Iterator<Item = LineId> + '_ {
        (0..self.lines.len() as u32).map(LineId)
    }

    /// What the vertex is.
    pub fn vertex_kind(&self, v: VertexId) -> VertexKind {
        let rec = self.verts[v.index()];
        let line = LineId(rec.line());
        match rec.kind() {
            KIND_LEFT => VertexKind::AtInfinity {
                line,
                end: End::Left,
            },
            KIND_RIGHT => VertexKind::AtInfinity {
                line,
                end: End::Right,
            },
            _ => VertexKind::Finite,
        }
    }

    /// The half-edges leaving `v`, in counter-clockwise order.
    pub fn outgoing(&self, v: VertexId) -> impl Iterator<Item = HalfEdgeId> + '_ {
        let start = self.verts[v.index()].out;
        let mut ring = Vec::new();
        let mut g = start;
        loop {
            ring.push(HalfEdgeId(g));
            // Turning clockwise is `next(twin(g))`; the list is reversed to turn the other way.
            g = self.he[(g ^ 1) as usize].next;
            if g == start {
                break;
            }
        }
        ring.reverse();
        ring.rotate_right(1);
        ring.into_iter()
    }

    /// The distinct lines through a finite vertex, by decreasing `x` of their points (that is,
    /// by increasing dual slope); empty for a vertex at infinity.
    pub fn lines_through(&self, v: VertexId) -> Vec<LineId> {
        if !matches!(self.vertex_kind(v), VertexKind::Finite) {
            return Vec::new();
        }
        let mut ls: Vec<LineId> = self
            .outgoing(v)
            .filter(|h| h.0 & 1 == 0)
            .map(|h| LineId(self.he[h.index()].line))
            .collect();
        ls.sort_by(|a, b| self.pt(b.0).x().total_cmp(&self.pt(a.0).x()));
        ls
    }

    /// Two lines through a finite vertex that define it (the ones stored with it); `None` for a
    /// vertex at infinity.
    pub fn defining_lines(&self, v: VertexId) -> Option<[LineId; 2]> {
        let rec = self.verts[v.index()];
        match rec.kind() {
            KIND_SIMPLE | KIND_MULTI => {
                Some([LineId(self.he[rec.out as usize].line), LineId(rec.line())])
            }
            _ => None,
        }
    }

    /// The primal line of a finite vertex, as two points on it ordered by `x` (so that its left
    /// side is above it): the points of its defining lines. `None` at infinity.
    ///
    /// ```
    /// use dual_arrangement::Arrangement;
    /// use geom_predicates::{Orientation, Point, orient};
    /// let p = |x, y| Point::new(x, y).unwrap();
    /// let pts = [p(0.25, 0.25), p(0.75, 0.75), p(0.5, 0.5)];
    /// let arr = Arrangement::build(&pts, &Default::default()).unwrap();
    /// // Every vertex's primal line is through two of the points or corners; the three
    /// // collinear points share one vertex, which is on three lines or more.
    /// let v = arr.vertices().find(|&v| arr.lines_through(v).len() == 5).unwrap();
    /// let [a, b] = arr.primal_line(v).unwrap();
    /// assert_eq!(orient(a, b, p(0.1, 0.1)), Orientation::Collinear);
    /// ```
    pub fn primal_line(&self, v: VertexId) -> Option<[Point; 2]> {
        let [a, b] = self.defining_lines(v)?;
        let (pa, pb) = (self.pt(a.0), self.pt(b.0));
        Some(if pa.x() < pb.x() { [pa, pb] } else { [pb, pa] })
    }

    /// At a finite vertex: the data points strictly above its primal line (`open`, the least
    /// level of the faces around it) and above or on it (`closed`, the greatest level).
    pub fn vertex_counts(&self, v: VertexId) -> Option<SideCounts> {
        if !matches!(self.vertex_kind(v), VertexKind::Finite) {
            return None;
        }
        let (mut lo, mut hi) = (u32::MAX, 0);
        for h in self.outgoing(v) {
            let l = self.faces[self.he[h.index()].face as usize].level;
            lo = lo.min(l);
            hi = hi.max(l);
        }
        Some(SideCounts {
            open: lo as usize,
            closed: hi as usize,
        })
    }

    /// The half-edge after `h` on the boundary of its face (counter-clockwise for the
    /// arrangement's faces).
    #[inline]
    pub fn next(&self, h: HalfEdgeId) -> HalfEdgeId {
        HalfEdgeId(self.he[h.index()].next)
    }

    /// The half-edge before `h` on the boundary of its face. Found by turning around the origin
    /// of `h`: O(degree).
    pub fn prev(&self, h: HalfEdgeId) -> HalfEdgeId {
        HalfEdgeId(self.prev_of(h.0))
    }

    /// The vertex `h` starts at.
    #[inline]
    pub fn origin(&self, h: HalfEdgeId) -> VertexId {
        VertexId(self.he[h.index()].origin)
    }

    /// The vertex `h` ends at.
    #[inline]
    pub fn destination(&self, h: HalfEdgeId) -> VertexId {
        VertexId(self.he[h.twin().index()].origin)
    }

    /// The face on the left of `h`.
    #[inline]
    pub fn face(&self, h: HalfEdgeId) -> FaceId {
        FaceId(self.he[h.index()].face)
    }

    /// The line `h` lies on, or `None` for an edge of the frame at infinity.
    #[inline]
    pub fn line(&self, h: HalfEdgeId) -> Option<LineId> {
        let l = self.he[h.index()].line;
        (l != FRAME).then_some(LineId(l))
    }

    /// The half-edges around a face, starting from a stored one, in `next` order.
    pub fn face_boundary(&self, f: FaceId) -> impl Iterator<Item = HalfEdgeId> + '_ {
        let start = self.faces[f.index()].edge;
        let mut cur = Some(start);
        std::iter::from_fn(move || {
            let h = cur?;
            let n = self.he[h as usize].next;
            cur = (n != start).then_some(n);
            Some(HalfEdgeId(h))
        })
    }

    /// The level of a face: the number of data points strictly above the primal line of any
    /// point of the face (multiplicities counted, corners not). `None` for the outer face.
    #[inline]
    pub fn face_level(&self, f: FaceId) -> Option<u32> {
        let l = self.faces[f.index()].level;
        (l != NONE).then_some(l)
    }

    /// True for the fictitious face outside the frame at infinity.
    #[inline]
    pub fn is_outer_face(&self, f: FaceId) -> bool {
        f.0 == 0
    }

    /// The point whose dual the line is.
    #[inline]
    pub fn line_point(&self, l: LineId) -> Point {
        self.pt(l.0)
    }

    /// How many data points the line stands for (0 for a boundary line no data point is on).
    #[inline]
    pub fn line_multiplicity(&self, l: LineId) -> u32 {
        self.lines[l.index()].mult
    }

    /// For a boundary line, the index of its corner in [`Point::CORNERS`].
    #[inline]
    pub fn line_corner(&self, l: LineId) -> Option<usize> {
        (l.index() < 4).then_some(l.index())
    }

    /// The line of a point (data point or corner), if it is in the arrangement.
    pub fn line_of(&self, p: Point) -> Option<LineId> {
        self.line_index(p).map(LineId)
    }

    /// The rightward half-edges of a line, from its left end to its right end: the line's edges
    /// in order of increasing slope `m`. Each step turns around a vertex: O(degree).
    ///
    /// ```
    /// use dual_arrangement::Arrangement;
    /// use geom_predicates::Point;
    /// let p = Point::new(0.25, 0.5).unwrap();
    /// let arr = Arrangement::build(&[p], &Default::default()).unwrap();
    /// let l = arr.line_of(p).unwrap();
    /// // The line crosses the four boundary lines at four distinct vertices: five edges.
    /// assert_eq!(arr.line_edges(l).count(), 5);
    /// ```
    pub fn line_edges(&self, l: LineId) -> impl Iterator<Item = HalfEdgeId> + '_ {
        let line = l.0;
        let left = self.lines[l.index()].left;
        let first = self
            .outgoing(VertexId(left))
            .find(|h| self.he[h.index()].line == line);
        let mut cur = first.map(|h| h.0);
        std::iter::from_fn(move || {
            let h = cur?;
            cur = self.continuation(h);
            Some(HalfEdgeId(h))
        })
    }

    /// The rightward half-edge after `h` on the same line, or `None` at the right end.
    pub(crate) fn continuation(&self, h: u32) -> Option<u32> {
        let line = self.he[h as usize].line;
        let back = h ^ 1;
        let v = self.he[back as usize].origin;
        if self.verts[v as usize].kind() == KIND_RIGHT {
            return None;
        }
        // Turning clockwise around v from the twin: next(twin(g)) for each outgoing g.
        let mut g = self.he[h as usize].next;
        loop {
            if g & 1 == 0 && self.he[g as usize].line == line {
                return Some(g);
            }
            assert!(g != back, "bug: line {line} does not go on at vertex {v}");
            g = self.he[(g ^ 1) as usize].next;
        }
    }

    /// The number of special-slope candidates whose dual point lies inside an edge (the others
    /// coincide with vertices and are evaluated there).
    pub fn special_slopes_on_edges(&self) -> usize {
        self.specials
            .iter()
            .filter(|s| s.edge != SPECIAL_AT_VERTEX)
            .count()
    }

    /// Bytes held by the arrangement's arrays (their capacities).
    pub fn memory_bytes(&self) -> u64 {
        use std::mem::size_of_val;
        let cap = |bytes_each: usize, cap: usize| (bytes_each * cap) as u64;
        self.he.capacity_bytes()
            + cap(size_of_val(&self.verts[0]), self.verts.capacity())
            + cap(size_of_val(&self.faces[0]), self.faces.capacity())
            + cap(size_of_val(&self.lines[0]), self.lines.capacity())
            + cap(size_of_val(&self.line_pts[0]), self.line_pts.capacity())
            + cap(
                std::mem::size_of::<crate::arrangement::Special>(),
                self.specials.capacity(),
            )
    }
}
