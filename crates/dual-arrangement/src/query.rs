//! Read access to a frozen arrangement: counts, iteration with handles, navigation, lines and
//! levels.
//!
//! Everything here reads the structure. The only geometry is in [`Arrangement::lines_through`]
//! (sorted by slope), [`Arrangement::primal_line`] and the line points. Costs: O(1) per
//! navigation step, O(degree) for [`Arrangement::prev`] and each step of
//! [`Arrangement::line_edges`], O(size) for the iterators over all elements.

use crate::arrangement::Arrangement;
use crate::dcel::{Carrier, EdgeId, End, FaceId, HalfEdgeId, LineId, VertexId, VertexTag};
use crate::specials::Place;
use crate::traits::ArrangementTraits;
use edge_core::SideCounts;
use geom_predicates::Point;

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
        let d = &self.dcel;
        let lines = d.line_count();
        Counts {
            vertices: d.vertex_count() - 2 * lines,
            edges: d.half_edge_count() / 2 - 2 * lines,
            faces: d.face_count() - 1,
            lines,
            points: d.points(),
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
        self.dcel
            .all_vertices()
            .filter(|&v| !matches!(self.dcel.tag(v), VertexTag::End(..)))
    }

    /// The ends at infinity of all lines.
    pub fn vertices_at_infinity(&self) -> impl Iterator<Item = VertexId> + '_ {
        self.dcel
            .all_vertices()
            .filter(|&v| matches!(self.dcel.tag(v), VertexTag::End(..)))
    }

    /// The edges on lines (frame edges left out).
    pub fn edges(&self) -> impl Iterator<Item = EdgeId> + '_ {
        self.dcel
            .all_edges()
            .filter(|e| self.dcel.carrier(e.rightward()) != Carrier::Frame)
    }

    /// The faces of the arrangement (the outer face beyond the frame left out).
    pub fn faces(&self) -> impl Iterator<Item = FaceId> + '_ {
        self.dcel.all_faces().skip(1)
    }

    /// The lines, boundary lines first.
    pub fn lines(&self) -> impl Iterator<Item = LineId> + '_ {
        self.dcel.lines()
    }

    /// What the vertex is.
    pub fn vertex_kind(&self, v: VertexId) -> VertexKind {
        match self.dcel.tag(v) {
            VertexTag::End(line, end) => VertexKind::AtInfinity { line, end },
            VertexTag::Simple(_) | VertexTag::Multi(_) => VertexKind::Finite,
        }
    }

    /// The half-edges leaving `v`, in counter-clockwise order.
    pub fn outgoing(&self, v: VertexId) -> impl Iterator<Item = HalfEdgeId> + '_ {
        let start = self.dcel.out(v);
        let mut ring = Vec::new();
        let mut g = start;
        loop {
            ring.push(g);
            // Turning clockwise is `next(twin(g))`; the list is reversed to turn the other way.
            g = self.dcel.turn_cw(g);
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
            .filter(|h| h.is_rightward())
            .filter_map(|h| self.line(h))
            .collect();
        ls.sort_by(|&a, &b| self.geom.compare_slopes(a, b));
        ls
    }

    /// Two lines through a finite vertex that define it (the ones stored with it); `None` for a
    /// vertex at infinity.
    pub fn defining_lines(&self, v: VertexId) -> Option<[LineId; 2]> {
        match self.dcel.tag(v) {
            VertexTag::Simple(b) | VertexTag::Multi(b) => Some([self.line(self.dcel.out(v))?, b]),
            VertexTag::End(..) => None,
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
        Some(self.geom.primal_line(a, b))
    }

    /// At a finite vertex: the data points strictly above its primal line (`open`, the least
    /// level of the faces around it) and above or on it (`closed`, the greatest level).
    pub fn vertex_counts(&self, v: VertexId) -> Option<SideCounts> {
        if !matches!(self.vertex_kind(v), VertexKind::Finite) {
            return None;
        }
        let (mut lo, mut hi) = (u32::MAX, 0);
        for h in self.outgoing(v) {
            let l = self.dcel.inner_level(self.dcel.face(h));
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
        self.dcel.next(h)
    }

    /// The half-edge before `h` on the boundary of its face. Found by turning around the origin
    /// of `h`: O(degree).
    pub fn prev(&self, h: HalfEdgeId) -> HalfEdgeId {
        self.dcel.prev(h)
    }

    /// The vertex `h` starts at.
    #[inline]
    pub fn origin(&self, h: HalfEdgeId) -> VertexId {
        self.dcel.origin(h)
    }

    /// The vertex `h` ends at.
    #[inline]
    pub fn destination(&self, h: HalfEdgeId) -> VertexId {
        self.dcel.destination(h)
    }

    /// The face on the left of `h`.
    #[inline]
    pub fn face(&self, h: HalfEdgeId) -> FaceId {
        self.dcel.face(h)
    }

    /// The line `h` lies on, or `None` for an edge of the frame at infinity.
    #[inline]
    pub fn line(&self, h: HalfEdgeId) -> Option<LineId> {
        match self.dcel.carrier(h) {
            Carrier::Line(l) => Some(l),
            Carrier::Frame => None,
        }
    }

    /// The half-edges around a face, starting from a stored one, in `next` order.
    pub fn face_boundary(&self, f: FaceId) -> impl Iterator<Item = HalfEdgeId> + '_ {
        let start = self.dcel.face_edge(f);
        let mut cur = Some(start);
        std::iter::from_fn(move || {
            let h = cur?;
            let n = self.dcel.next(h);
            cur = (n != start).then_some(n);
            Some(h)
        })
    }

    /// The level of a face: the number of data points strictly above the primal line of any
    /// point of the face (multiplicities counted, corners not). `None` for the outer face.
    #[inline]
    pub fn face_level(&self, f: FaceId) -> Option<u32> {
        self.dcel.level(f)
    }

    /// True for the fictitious face outside the frame at infinity.
    #[inline]
    pub fn is_outer_face(&self, f: FaceId) -> bool {
        f == FaceId::OUTER
    }

    /// The point whose dual the line is.
    #[inline]
    pub fn line_point(&self, l: LineId) -> Point {
        self.geom.point(l)
    }

    /// How many data points the line stands for (0 for a boundary line no data point is on).
    #[inline]
    pub fn line_multiplicity(&self, l: LineId) -> u32 {
        self.dcel.mult(l)
    }

    /// For a boundary line, the index of its corner in [`Point::CORNERS`].
    #[inline]
    pub fn line_corner(&self, l: LineId) -> Option<usize> {
        LineId::BOUNDARY.iter().position(|&b| b == l)
    }

    /// The line of a point (data point or corner), if it is in the arrangement.
    pub fn line_of(&self, p: Point) -> Option<LineId> {
        self.geom.line_of(p)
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
        let first = self
            .dcel
            .end_of(l, End::Left)
            .and_then(|left| self.outgoing(left).find(|&h| self.line(h) == Some(l)));
        let mut cur = first;
        std::iter::from_fn(move || {
            let h = cur?;
            cur = self.continuation(h);
            Some(h)
        })
    }

    /// The rightward half-edge after `h` on the same line, or `None` at the right end.
    pub(crate) fn continuation(&self, h: HalfEdgeId) -> Option<HalfEdgeId> {
        let line = self.line(h);
        let back = h.twin();
        let v = self.dcel.origin(back);
        if matches!(self.dcel.tag(v), VertexTag::End(_, End::Right)) {
            return None;
        }
        // Turning clockwise around v from the twin: next(twin(g)) for each outgoing g.
        let mut g = self.dcel.next(h);
        loop {
            if g.is_rightward() && self.line(g) == line {
                return Some(g);
            }
            assert!(
                g != back,
                "bug: line {line:?} does not go on at vertex {v:?}"
            );
            g = self.dcel.turn_cw(g);
        }
    }

    /// The number of special-slope candidates whose dual point lies inside an edge (the others
    /// coincide with vertices and are evaluated there).
    pub fn special_slopes_on_edges(&self) -> usize {
        self.specials
            .iter()
            .filter(|(_, s)| matches!(s.place, Place::OnEdge(_)))
            .count()
    }

    /// Bytes held by the arrangement's arrays (their capacities).
    pub fn memory_bytes(&self) -> u64 {
        self.dcel.capacity_bytes() + self.geom.capacity_bytes() + self.specials.capacity_bytes()
    }
}
