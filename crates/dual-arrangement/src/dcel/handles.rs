//! Handles: `u32` newtypes, one per kind of element, so that a vertex cannot be passed where a
//! face is wanted. A handle is an index into the arrangement that issued it. The only place that
//! does arithmetic on the `u32` inside (twin = `h ^ 1`, edge = `h >> 1`) is this module.
//!
//! Handles are issued by a frozen [`Arrangement`](crate::Arrangement), which never changes, so
//! no handle of it goes stale. Vertex, half-edge, edge and line handles keep their meaning in
//! every arrangement later built from more points of the same
//! [`ArrangementBuilder`](crate::ArrangementBuilder) (the arrays only grow); face handles do
//! not (faces are numbered when the arrangement is frozen).

macro_rules! handle {
    ($(#[$doc:meta])* $name:ident) => {
        $(#[$doc])*
        #[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
        pub struct $name(pub(in crate::dcel) u32);

        impl $name {
            /// The index of this element in its array, `0..count`.
            #[inline]
            pub fn index(self) -> usize {
                self.0 as usize
            }

            /// The handle of index `i` (crate-internal: only the structure issues handles).
            #[inline]
            #[allow(dead_code)] // not every kind of handle needs it
            pub(crate) fn from_index(i: usize) -> $name {
                debug_assert!(i < u32::MAX as usize);
                $name(i as u32)
            }
        }
    };
}

handle!(
    /// A vertex: a finite vertex of the arrangement or one of the two ends at infinity of a
    /// line (see [`VertexKind`](crate::VertexKind)).
    VertexId
);
handle!(
    /// A half-edge. Its twin is the handle with the lowest bit flipped; the face of a half-edge
    /// lies on its left.
    HalfEdgeId
);
handle!(
    /// An edge, that is, a pair of twin half-edges `2e` and `2e + 1`.
    EdgeId
);
handle!(
    /// A face. Face `0` is the fictitious face outside the frame at infinity.
    FaceId
);
handle!(
    /// A line of the arrangement: the dual line of one distinct point of the data or of a corner.
    /// Lines `0..4` are the boundary lines, the duals of [`Point::CORNERS`](geom_predicates::Point::CORNERS)
    /// in that order (`b = 0`, `b = -m`, `b = 1 - m`, `b = 1`).
    LineId
);

impl HalfEdgeId {
    /// The twin half-edge: the same edge traversed the other way.
    #[inline]
    pub fn twin(self) -> HalfEdgeId {
        HalfEdgeId(self.0 ^ 1)
    }

    /// The edge this half-edge belongs to.
    #[inline]
    pub fn edge(self) -> EdgeId {
        EdgeId(self.0 >> 1)
    }

    /// True for the first half-edge of its edge: on a line, the one pointing towards increasing
    /// slope `m` (its face lies above the line); on the frame, the inner one.
    #[inline]
    pub fn is_rightward(self) -> bool {
        self.0 & 1 == 0
    }
}

impl EdgeId {
    /// The two half-edges of the edge. For an edge on a line the first one points towards
    /// increasing slope `m` (left to right in the dual plane), so its face lies above the line.
    #[inline]
    pub fn half_edges(self) -> [HalfEdgeId; 2] {
        [HalfEdgeId(2 * self.0), HalfEdgeId(2 * self.0 + 1)]
    }

    /// The first of [`EdgeId::half_edges`]: rightward on a line, inner on the frame.
    #[inline]
    pub fn rightward(self) -> HalfEdgeId {
        HalfEdgeId(2 * self.0)
    }
}

impl FaceId {
    /// The fictitious face outside the frame at infinity.
    pub const OUTER: FaceId = FaceId(0);
}

impl LineId {
    /// The four boundary lines, duals of the corners in [`Point::CORNERS`](geom_predicates::Point::CORNERS) order.
    pub(crate) const BOUNDARY: [LineId; 4] = [LineId(0), LineId(1), LineId(2), LineId(3)];
}
