//! The doubly connected edge list: topology only.
//!
//! # What it holds
//! Half-edges (`next`, `origin`, the line or frame they lie on, their face), vertices (one
//! outgoing half-edge and what the vertex is), faces (one half-edge of the boundary and the
//! level), lines (multiplicity and the two ends at infinity) and the frame: the cyclic order of
//! the ends at infinity. Nothing here knows a coordinate, imports a point or asks a predicate:
//! the construction ([`crate::zone`]) asks the geometry through
//! [`ArrangementTraits`](crate::traits::ArrangementTraits) and tells this module where to split.
//!
//! # Invariants
//! The twin of `h` is `h ^ 1`; `next` is a permutation whose cycles are the faces; turning
//! clockwise around a vertex is `next(twin(g))`; on a line the even half-edge of an edge points
//! towards increasing `m` (so its face is above the line), on the frame it is the inner one.
//! There is no `prev` field: it is found by turning around the origin, O(degree).
//! Unbounded edges end at symbolic vertices at infinity ([`End`]), consecutive ends joined by
//! frame edges, and face [`FaceId::OUTER`] lies beyond the frame.
//!
//! # Layout
//! 80 bytes per vertex in general position: a vertex has four half-edges (16 bytes each, twins
//! stored as a 32-byte aligned pair), an 8-byte record and one face of 8 bytes. To stay there
//! two fields are packed, and only this module sees the packing: the vertex tag keeps the kind
//! in two bits and a line in thirty ([`VertexTag`] is the decoded form), and a half-edge's
//! carrier keeps `u32::MAX` for the frame ([`Carrier`] is the decoded form). A half-edge's face
//! is unlabelled while an arrangement is being built and labelled once by [`Dcel::label_faces`].
//!
//! # Complexity
//! Every operation is O(1) except [`Dcel::prev`] (O(degree)) and [`Dcel::label_faces`] (O(size)).

mod handles;

pub use handles::{EdgeId, FaceId, HalfEdgeId, LineId, VertexId};
use std::collections::VecDeque;

/// Which end of a line a vertex at infinity is.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum End {
    /// `m -> -infinity`.
    Left,
    /// `m -> +infinity`.
    Right,
}

/// What a half-edge lies on.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Carrier {
    /// An edge of a line.
    Line(LineId),
    /// An edge of the frame at infinity, between two consecutive ends.
    Frame,
}

/// What a vertex is, and the one line its record names.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum VertexTag {
    /// A finite vertex on exactly two lines: `out` is the rightward edge of the line of greater
    /// dual slope (smaller primal `x`), so `face(out)` is the face straight above the vertex,
    /// and this is the other line.
    Simple(LineId),
    /// A finite vertex on three or more lines; `out` is rightward; this is one line through it
    /// other than the line of `out`.
    Multi(LineId),
    /// An end at infinity of this line; `out` is the inner frame half-edge leaving it.
    End(LineId, End),
}

/// The carrier of a frame half-edge, packed.
const FRAME: u32 = u32::MAX;
/// The face of a half-edge not labelled yet, packed.
const UNLABELLED: u32 = u32::MAX;
/// The vertex tag: the kind in the top two bits, a line in the others.
const KIND_SHIFT: u32 = 30;
const LINE_MASK: u32 = (1 << KIND_SHIFT) - 1;
const KIND_SIMPLE: u32 = 0;
const KIND_MULTI: u32 = 1;
const KIND_LEFT: u32 = 2;
const KIND_RIGHT: u32 = 3;

/// The largest number of half-edges (handles are `u32`, with a few values reserved).
pub(crate) const MAX_HALF_EDGES: u64 = (u32::MAX - 16) as u64;
/// The largest number of lines (lines share the vertex tag with two kind bits).
pub(crate) const MAX_LINES: u64 = LINE_MASK as u64;

/// A half-edge record.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct HalfEdge {
    next: HalfEdgeId,
    origin: VertexId,
    carrier: u32,
    face: u32,
}

impl HalfEdge {
    #[inline]
    fn new(next: HalfEdgeId, origin: VertexId, carrier: u32) -> HalfEdge {
        HalfEdge {
            next,
            origin,
            carrier,
            face: UNLABELLED,
        }
    }

    #[inline]
    fn carrier(&self) -> Carrier {
        if self.carrier == FRAME {
            Carrier::Frame
        } else {
            Carrier::Line(LineId(self.carrier))
        }
    }
}

#[inline]
fn pack_carrier(c: Carrier) -> u32 {
    match c {
        Carrier::Line(l) => l.0,
        Carrier::Frame => FRAME,
    }
}

/// Two twin half-edges, aligned so that a pair never straddles a cache line: turning around a
/// vertex (`next(twin(g))`) and splitting an edge touch both halves.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(C, align(32))]
struct Pair([HalfEdge; 2]);

/// The half-edges, indexed by half-edge handle, stored as aligned [`Pair`]s.
#[derive(Clone, Debug, Default)]
struct HalfEdges {
    pairs: Vec<Pair>,
}

impl HalfEdges {
    #[inline]
    fn len(&self) -> usize {
        2 * self.pairs.len()
    }
}

impl std::ops::Index<HalfEdgeId> for HalfEdges {
    type Output = HalfEdge;
    #[inline]
    fn index(&self, h: HalfEdgeId) -> &HalfEdge {
        &self.pairs[(h.0 >> 1) as usize].0[(h.0 & 1) as usize]
    }
}

impl std::ops::IndexMut<HalfEdgeId> for HalfEdges {
    #[inline]
    fn index_mut(&mut self, h: HalfEdgeId) -> &mut HalfEdge {
        &mut self.pairs[(h.0 >> 1) as usize].0[(h.0 & 1) as usize]
    }
}

/// A vertex record: one outgoing half-edge and the packed [`VertexTag`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct VertexRec {
    out: HalfEdgeId,
    tag: u32,
}

impl VertexRec {
    #[inline]
    fn tag(self) -> VertexTag {
        let line = LineId(self.tag & LINE_MASK);
        match self.tag >> KIND_SHIFT {
            KIND_SIMPLE => VertexTag::Simple(line),
            KIND_MULTI => VertexTag::Multi(line),
            KIND_LEFT => VertexTag::End(line, End::Left),
            _ => VertexTag::End(line, End::Right),
        }
    }
}

#[inline]
fn pack_tag(t: VertexTag) -> u32 {
    let (kind, line) = match t {
        VertexTag::Simple(l) => (KIND_SIMPLE, l),
        VertexTag::Multi(l) => (KIND_MULTI, l),
        VertexTag::End(l, End::Left) => (KIND_LEFT, l),
        VertexTag::End(l, End::Right) => (KIND_RIGHT, l),
    };
    debug_assert!(line.0 <= LINE_MASK);
    (kind << KIND_SHIFT) | line.0
}

/// A line record: the topology of one line.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct LineRec {
    /// Data points at this line's point (0 for a boundary line no data point sits on).
    mult: u32,
    /// The vertices of its left and right ends, once the line is inserted.
    left: Option<VertexId>,
    right: Option<VertexId>,
}

/// A face record.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct FaceRec {
    /// One half-edge of the face's boundary cycle.
    edge: HalfEdgeId,
    /// Data points strictly above the face (not meaningful for the outer face).
    level: u32,
}

/// The doubly connected edge list. See the [module documentation](self).
#[derive(Clone, Debug)]
pub(crate) struct Dcel {
    he: HalfEdges,
    verts: Vec<VertexRec>,
    lines: Vec<LineRec>,
    faces: Vec<FaceRec>,
    /// Inserted lines sorted by their left ends, top to bottom.
    left_order: Vec<LineId>,
    /// Inserted lines sorted by their right ends, bottom to top.
    right_order: Vec<LineId>,
    /// The sum of the multiplicities.
    points: usize,
}

impl Dcel {
    /// An empty structure with room for the given numbers of lines, half-edges and vertices.
    pub(crate) fn with_capacity(lines: usize, half_edges: usize, vertices: usize) -> Dcel {
        Dcel {
            he: HalfEdges {
                pairs: Vec::with_capacity(half_edges.max(6).div_ceil(2)),
            },
            verts: Vec::with_capacity(vertices.max(2)),
            lines: Vec::with_capacity(lines.max(4)),
            faces: Vec::new(),
            left_order: Vec::with_capacity(lines.max(4)),
            right_order: Vec::with_capacity(lines.max(4)),
            points: 0,
        }
    }

    // ---- sizes ----

    /// The number of half-edges, frame included.
    #[inline]
    pub(crate) fn half_edge_count(&self) -> usize {
        self.he.len()
    }

    /// The number of vertex records (finite vertices and ends).
    #[inline]
    pub(crate) fn vertex_count(&self) -> usize {
        self.verts.len()
    }

    /// The number of line records.
    #[inline]
    pub(crate) fn line_count(&self) -> usize {
        self.lines.len()
    }

    /// The number of face records, the outer face included (0 before labelling).
    #[inline]
    pub(crate) fn face_count(&self) -> usize {
        self.faces.len()
    }

    /// The sum of the multiplicities: the number of data points.
    #[inline]
    pub(crate) fn points(&self) -> usize {
        self.points
    }

    /// All half-edges, in handle order.
    pub(crate) fn half_edges(&self) -> impl Iterator<Item = HalfEdgeId> + use<> {
        (0..self.he.len() as u32).map(HalfEdgeId)
    }

    /// All edges (frame included), in handle order.
    pub(crate) fn all_edges(&self) -> impl Iterator<Item = EdgeId> + use<> {
        (0..self.he.pairs.len() as u32).map(EdgeId)
    }

    /// All vertex records, in handle order.
    pub(crate) fn all_vertices(&self) -> impl Iterator<Item = VertexId> + use<> {
        (0..self.verts.len() as u32).map(VertexId)
    }

    /// All lines, in handle order.
    pub(crate) fn lines(&self) -> impl Iterator<Item = LineId> + use<> {
        (0..self.lines.len() as u32).map(LineId)
    }

    /// All faces, the outer one first.
    pub(crate) fn all_faces(&self) -> impl Iterator<Item = FaceId> + use<> {
        (0..self.faces.len() as u32).map(FaceId)
    }

    /// Bytes reserved by the arrays.
    pub(crate) fn capacity_bytes(&self) -> u64 {
        use std::mem::size_of;
        (self.he.pairs.capacity() * size_of::<Pair>()
            + self.verts.capacity() * size_of::<VertexRec>()
            + self.faces.capacity() * size_of::<FaceRec>()
            + self.lines.capacity() * size_of::<LineRec>()) as u64
    }

    /// Reserves room for `faces` face records in all (the outer one included).
    pub(crate) fn reserve_faces(&mut self, faces: usize) {
        // `reserve_exact` counts from the length.
        let have = self.faces.len();
        self.faces.reserve_exact(faces.saturating_sub(have));
    }

    // ---- navigation ----

    /// The half-edge after `h` on the boundary of its face.
    #[inline]
    pub(crate) fn next(&self, h: HalfEdgeId) -> HalfEdgeId {
        self.he[h].next
    }

    /// The vertex `h` starts at.
    #[inline]
    pub(crate) fn origin(&self, h: HalfEdgeId) -> VertexId {
        self.he[h].origin
    }

    /// The vertex `h` ends at.
    #[inline]
    pub(crate) fn destination(&self, h: HalfEdgeId) -> VertexId {
        self.he[h.twin()].origin
    }

    /// What `h` lies on.
    #[inline]
    pub(crate) fn carrier(&self, h: HalfEdgeId) -> Carrier {
        self.he[h].carrier()
    }

    /// The face on the left of `h`, once labelled (an out-of-range handle before).
    #[inline]
    pub(crate) fn face(&self, h: HalfEdgeId) -> FaceId {
        FaceId(self.he[h].face)
    }

    /// The next outgoing half-edge clockwise around the origin of `g`: `next(twin(g))`.
    #[inline]
    pub(crate) fn turn_cw(&self, g: HalfEdgeId) -> HalfEdgeId {
        self.he[g.twin()].next
    }

    /// The half-edge whose `next` is `h`, found by turning around the origin of `h`.
    pub(crate) fn prev(&self, h: HalfEdgeId) -> HalfEdgeId {
        let start = self.out(self.origin(h));
        let mut o = start;
        loop {
            let back = o.twin();
            let n = self.he[back].next;
            if n == h {
                return back;
            }
            o = n;
            assert!(
                o != start,
                "bug: half-edge {h:?} is not in the rotation of its origin"
            );
        }
    }

    /// The stored outgoing half-edge of `v`.
    #[inline]
    pub(crate) fn out(&self, v: VertexId) -> HalfEdgeId {
        self.verts[v.index()].out
    }

    /// What `v` is.
    #[inline]
    pub(crate) fn tag(&self, v: VertexId) -> VertexTag {
        self.verts[v.index()].tag()
    }

    /// The multiplicity of a line.
    #[inline]
    pub(crate) fn mult(&self, l: LineId) -> u32 {
        self.lines[l.index()].mult
    }

    /// The vertex of an end of a line, `None` before the line is inserted.
    #[inline]
    pub(crate) fn end_of(&self, l: LineId, end: End) -> Option<VertexId> {
        let rec = &self.lines[l.index()];
        match end {
            End::Left => rec.left,
            End::Right => rec.right,
        }
    }

    #[inline]
    fn end_vertex(&self, l: LineId, end: End) -> VertexId {
        self.end_of(l, end).expect("bug: the line is not inserted")
    }

    /// The inserted line whose right end is the highest.
    #[inline]
    pub(crate) fn right_top(&self) -> LineId {
        *self.right_order.last().expect("line 0 is always inserted")
    }

    /// Inserted lines by their ends: left ends top to bottom, right ends bottom to top.
    #[inline]
    pub(crate) fn end_order(&self, end: End) -> &[LineId] {
        match end {
            End::Left => &self.left_order,
            End::Right => &self.right_order,
        }
    }

    /// One half-edge of the boundary of `f`.
    #[inline]
    pub(crate) fn face_edge(&self, f: FaceId) -> HalfEdgeId {
        self.faces[f.index()].edge
    }

    /// The level of `f`, `None` for the outer face.
    #[inline]
    pub(crate) fn level(&self, f: FaceId) -> Option<u32> {
        (f != FaceId::OUTER).then(|| self.faces[f.index()].level)
    }

    /// The level of an inner face (unchecked: the outer face gives a meaningless number).
    #[inline]
    pub(crate) fn inner_level(&self, f: FaceId) -> u32 {
        self.faces[f.index()].level
    }

    // ---- construction ----

    /// Registers a line (not inserted into the topology yet) with its multiplicity.
    pub(crate) fn add_line(&mut self, mult: u32) -> LineId {
        let id = self.lines.len() as u32;
        assert!(
            (id as u64) < MAX_LINES,
            "bug: too many lines for the vertex tag"
        );
        self.lines.push(LineRec {
            mult,
            left: None,
            right: None,
        });
        self.points += mult as usize;
        LineId(id)
    }

    /// One more data point on line `l`.
    pub(crate) fn add_multiplicity(&mut self, l: LineId) {
        self.lines[l.index()].mult += 1;
        self.points += 1;
    }

    /// Pushes a vertex record.
    #[inline]
    pub(crate) fn push_vertex(&mut self, out: HalfEdgeId, tag: VertexTag) -> VertexId {
        let id = VertexId(self.verts.len() as u32);
        self.verts.push(VertexRec {
            out,
            tag: pack_tag(tag),
        });
        id
    }

    /// Sets the stored outgoing half-edge of `v`.
    #[inline]
    pub(crate) fn set_out(&mut self, v: VertexId, out: HalfEdgeId) {
        self.verts[v.index()].out = out;
    }

    /// Sets what `v` is.
    #[inline]
    pub(crate) fn set_tag(&mut self, v: VertexId, tag: VertexTag) {
        self.verts[v.index()].tag = pack_tag(tag);
    }

    /// Marks the finite vertex `v` as on three or more lines, keeping the line its record names.
    #[inline]
    pub(crate) fn mark_multi(&mut self, v: VertexId) {
        let rec = &mut self.verts[v.index()];
        rec.tag = (KIND_MULTI << KIND_SHIFT) | (rec.tag & LINE_MASK);
    }

    /// Pushes a pair of twin half-edges and returns the even one.
    #[inline]
    fn push_pair(&mut self, even: HalfEdge, odd: HalfEdge) -> HalfEdgeId {
        let base = self.he.len() as u32;
        assert!(
            (base as u64) + 2 <= MAX_HALF_EDGES,
            "bug: half-edge handles exhausted"
        );
        self.he.pairs.push(Pair([even, odd]));
        HalfEdgeId(base)
    }

    /// The first line (`l`, registered, no other line inserted): one edge, two ends, two frame
    /// edges.
    pub(crate) fn init_first_line(&mut self, l: LineId) {
        let n = self.he.len() as u32;
        let h = |i: u32| HalfEdgeId(n + i);
        let l0 = self.push_vertex(h(4), VertexTag::End(l, End::Left));
        let r0 = self.push_vertex(h(2), VertexTag::End(l, End::Right));
        let line = pack_carrier(Carrier::Line(l));
        // 0: l0 -> r0 (the line, rightward), 1: r0 -> l0.
        self.push_pair(HalfEdge::new(h(2), l0, line), HalfEdge::new(h(4), r0, line));
        // 2: r0 -> l0 (top frame, inner), 3: l0 -> r0 (outer).
        self.push_pair(
            HalfEdge::new(h(0), r0, FRAME),
            HalfEdge::new(h(5), l0, FRAME),
        );
        // 4: l0 -> r0 (bottom frame, inner), 5: r0 -> l0 (outer).
        self.push_pair(
            HalfEdge::new(h(1), l0, FRAME),
            HalfEdge::new(h(3), r0, FRAME),
        );
        self.lines[l.index()].left = Some(l0);
        self.lines[l.index()].right = Some(r0);
        self.left_order.push(l);
        self.right_order.push(l);
    }

    /// Puts the `end` of line `l` into the frame at position `pos` of [`Dcel::end_order`]:
    /// after the end just above it (left ends, or the highest right end at position 0) or just
    /// below it (right ends, or the lowest left end at position 0, which may be `l`'s own).
    /// Returns the new vertex and the inner frame half-edge arriving at it.
    pub(crate) fn insert_end(&mut self, l: LineId, end: End, pos: usize) -> (VertexId, HalfEdgeId) {
        let before = match (end, pos) {
            (End::Left, 0) => self.end_vertex(self.right_top(), End::Right),
            (End::Left, _) => self.end_vertex(self.left_order[pos - 1], End::Left),
            (End::Right, 0) => {
                let lowest = *self.left_order.last().expect("line 0 is always inserted");
                self.end_vertex(lowest, End::Left)
            }
            (End::Right, _) => self.end_vertex(self.right_order[pos - 1], End::Right),
        };
        let h = self.out(before);
        let p = self.prev(h);
        let x = self.push_vertex(h, VertexTag::End(l, end));
        let ein = self.split_edge(h, p, x);
        match end {
            End::Left => {
                self.lines[l.index()].left = Some(x);
                self.left_order.insert(pos, l);
            }
            End::Right => {
                self.lines[l.index()].right = Some(x);
                self.right_order.insert(pos, l);
            }
        }
        (x, ein)
    }

    /// Splits the edge of `h` (from `u` to `v`) at the new vertex `w`; `p` is `prev(h)`.
    /// Afterwards `h` runs `w -> v` and its twin `v -> w`; the returned half-edge `h2` runs
    /// `u -> w` with twin `w -> u`. Both pieces keep the direction (parity) of `h`.
    #[inline]
    pub(crate) fn split_edge(&mut self, h: HalfEdgeId, p: HalfEdgeId, w: VertexId) -> HalfEdgeId {
        let HalfEdge {
            origin: u, carrier, ..
        } = self.he[h];
        let t = h.twin();
        let t_next = self.he[t].next;
        let base = self.he.len() as u32;
        let (h2, t2) = if h.is_rightward() {
            (HalfEdgeId(base), HalfEdgeId(base + 1))
        } else {
            (HalfEdgeId(base + 1), HalfEdgeId(base))
        };
        let rec_h2 = HalfEdge::new(h, u, carrier);
        let rec_t2 = HalfEdge::new(t_next, w, carrier);
        if h.is_rightward() {
            self.push_pair(rec_h2, rec_t2);
        } else {
            self.push_pair(rec_t2, rec_h2);
        }
        self.he[t].next = t2;
        self.he[h].origin = w;
        self.he[p].next = h2;
        // Only an even half-edge can be a finite vertex's `out` (the rightward edge of a line),
        // and only a frame edge an end's: the odd line edges need no look-up.
        if (h.is_rightward() || carrier == FRAME) && self.verts[u.index()].out == h {
            self.verts[u.index()].out = h2;
        }
        h2
    }

    /// Adds the edge of line `l` from the destination of `ein` to the destination of `eexit`,
    /// both on the boundary of one face, splitting it. Returns the new half-edge leaving the
    /// destination of `ein` (even: rightward when `ein` is the left one).
    #[inline]
    pub(crate) fn add_edge(&mut self, ein: HalfEdgeId, eexit: HalfEdgeId, l: LineId) -> HalfEdgeId {
        let a = self.he[ein].next;
        let b = self.he[eexit].next;
        let cur = self.he[a].origin;
        let exit = self.he[b].origin;
        let line = pack_carrier(Carrier::Line(l));
        let n1 = self.push_pair(HalfEdge::new(b, cur, line), HalfEdge::new(a, exit, line));
        self.he[eexit].next = n1.twin();
        self.he[ein].next = n1;
        n1
    }

    // ---- faces and levels ----

    /// Labels every half-edge with its face and gives every face its level, by a breadth-first
    /// search from the top face (level 0): crossing a line downwards adds its multiplicity.
    ///
    /// The queue holds half-edges of faces not labelled yet, with the level their face has;
    /// each face's cycle is walked once, labelling it and queueing the twins across its edges
    /// (entries whose face got labelled in the meantime are skipped). The queue holds about the
    /// breadth-first frontier, a few levels' worth of faces.
    pub(crate) fn label_faces(&mut self) {
        for p in &mut self.he.pairs {
            p.0[0].face = UNLABELLED;
            p.0[1].face = UNLABELLED;
        }
        self.faces.clear();
        let outer = self.out(self.end_vertex(LineId(0), End::Left)).twin();
        self.label_cycle(outer, FaceId::OUTER);
        self.faces.push(FaceRec {
            edge: outer,
            level: 0,
        });
        let top = self.out(self.end_vertex(self.right_top(), End::Right));
        let mut queue: VecDeque<(HalfEdgeId, u32)> = VecDeque::new();
        queue.push_back((top, 0));
        while let Some((start, level)) = queue.pop_front() {
            if self.he[start].face != UNLABELLED {
                continue;
            }
            let id = self.faces.len() as u32;
            self.faces.push(FaceRec { edge: start, level });
            let mut h = start;
            loop {
                let rec = &mut self.he[h];
                rec.face = id;
                let HalfEdge { next, carrier, .. } = *rec;
                if carrier != FRAME && self.he[h.twin()].face == UNLABELLED {
                    let mult = self.lines[carrier as usize].mult;
                    // A rightward half-edge has its face above the line.
                    let below = if h.is_rightward() {
                        level + mult
                    } else {
                        level.checked_sub(mult).expect("bug: negative level")
                    };
                    queue.push_back((h.twin(), below));
                }
                h = next;
                if h == start {
                    break;
                }
            }
        }
    }

    fn label_cycle(&mut self, start: HalfEdgeId, face: FaceId) {
        let mut h = start;
        loop {
            let rec = &mut self.he[h];
            rec.face = face.0;
            h = rec.next;
            if h == start {
                break;
            }
        }
    }
}
