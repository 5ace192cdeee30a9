//! Inserting a line: the zone walk.
//!
//! # What it computes
//! Inserts a registered line `l` (not coincident with any inserted line) into the [`Dcel`]:
//! its two ends go into the frame, then the faces it crosses are split, by walking its zone
//! from both ends at once, one step of each walk in turn, until the walks meet. Geometry comes
//! only through [`ArrangementTraits`], so the walk is generic over it.
//!
//! The walk from the left end crosses each face from left to right: going counter-clockwise
//! from the entry point it meets the part of the boundary below `l` first, so its exit is the
//! first vertex on or above `l`. The walk from the right end is its mirror image (the part
//! above `l` first; the exit is the first vertex on or below `l`). Each [`Zone::step`] is one
//! of:
//! - [`Zone::advance`]: the next corner of the face is on the walk's passing side;
//! - [`Zone::cross_edge`]: `l` leaves the face inside an edge, which is split at a new vertex;
//! - [`Zone::through_vertex`]: `l` leaves the face through an existing vertex (collinear
//!   points), which is now on three or more lines;
//! - [`Zone::close`]: the walks meet in the one face both reach, which gets the last edge. A
//!   walk recognises it when its exit is the other's current vertex (possibly through an edge
//!   the other has just split: two consecutive half-edges on one line).
//!
//! Along the way the special slopes of `l` are given the edges that hold them, and those of a
//! split edge move to the piece that holds them.
//!
//! # Invariant
//! Before and after each step the [`Dcel`] is a valid subdivision in which `l` has edges from
//! each end up to the walk's current vertex; the two walks work in disjoint faces until they
//! meet.
//!
//! # Complexity
//! By the zone theorem the zone of a line among `n` lines has O(n) complexity, and each step
//! costs O(1) (O(degree) at a vertex on several lines): O(N^2) for the whole construction.
//! The two walks are independent chains of loads through arrays much larger than the caches,
//! so their misses overlap.
//!
//! # Difference from the textbook
//! The textbook zone walk starts from one end and needs the face containing it; here both ends
//! are found by binary searches of the frame's ends, and walking from both halves the length of
//! each dependent chain of loads.

use crate::dcel::{Carrier, Dcel, End, HalfEdgeId, LineId, VertexId, VertexTag};
use crate::specials::{Place, Specials, Unplaced};
use crate::traits::ArrangementTraits;
use std::cmp::Ordering;

/// Inserts the registered line `l` into `dcel`, placing its special slopes in `specials`.
pub(crate) fn insert_line<G: ArrangementTraits>(
    dcel: &mut Dcel,
    specials: &mut Specials,
    geom: &G,
    l: LineId,
) {
    // Both ends go into the frame: the left end after the left ends above it, the right end
    // after the right ends below it.
    let pos = dcel
        .end_order(End::Left)
        .partition_point(|&k| geom.compare_ends(End::Left, k, l) == Ordering::Greater);
    let (x, ein_left) = dcel.insert_end(l, End::Left, pos);
    let rpos = dcel
        .end_order(End::Right)
        .partition_point(|&k| geom.compare_ends(End::Right, k, l) == Ordering::Less);
    let (y, ein_right) = dcel.insert_end(l, End::Right, rpos);
    let unplaced = specials.unplaced(l);
    let mut zone = Zone {
        dcel,
        specials,
        geom,
        line: l,
        unplaced,
    };
    let mut walks = [
        zone.start(End::Left, x, ein_left),
        zone.start(End::Right, y, ein_right),
    ];
    let limit = 2 * zone.dcel.half_edge_count() + 64;
    let mut steps = 0usize;
    loop {
        for i in 0..2 {
            if zone.step(&mut walks, i) {
                return;
            }
        }
        steps += 1;
        assert!(
            steps <= limit,
            "bug: the zone walks of line {l:?} do not meet"
        );
    }
}

/// One of the two zone walks of a line being inserted.
#[derive(Clone, Copy, Debug)]
struct Walk {
    /// The end the walk started from: `Left` walks rightward, `Right` leftward.
    from: End,
    /// The vertex on the new line where the current face was entered.
    cur: VertexId,
    /// The half-edge of the current face arriving at `cur`.
    ein: HalfEdgeId,
    /// The last half-edge whose destination the walk passed.
    prev: HalfEdgeId,
    /// The half-edge whose destination is tested next.
    h: HalfEdgeId,
    /// A vertex whose `out` must become the new line's next rightward edge (left walk only).
    pending: Option<VertexId>,
}

impl Walk {
    #[inline]
    fn is_from_left(&self) -> bool {
        self.from == End::Left
    }

    /// The side of the new line on which the walk passes a corner without leaving the face.
    #[inline]
    fn passing_side(&self) -> Ordering {
        match self.from {
            End::Left => Ordering::Less,
            End::Right => Ordering::Greater,
        }
    }
}

/// A direction at a vertex: along a line, rightward or leftward.
#[derive(Clone, Copy, Debug)]
struct Direction {
    rightward: bool,
    line: LineId,
}

/// The insertion of one line: the structure, the geometry and the line's unplaced specials.
struct Zone<'a, G> {
    dcel: &'a mut Dcel,
    specials: &'a mut Specials,
    geom: &'a G,
    line: LineId,
    unplaced: Unplaced,
}

impl<G: ArrangementTraits> Zone<'_, G> {
    /// A walk entering the face of `ein` at its destination `cur`.
    #[inline]
    fn start(&self, from: End, cur: VertexId, ein: HalfEdgeId) -> Walk {
        Walk {
            from,
            cur,
            ein,
            prev: ein,
            h: self.dcel.next(ein),
            pending: None,
        }
    }

    /// One step of walk `i` (0 from the left, 1 from the right); true when the insertion is
    /// complete.
    #[inline]
    fn step(&mut self, walks: &mut [Walk; 2], i: usize) -> bool {
        let w = walks[i];
        let nh = self.dcel.next(w.h);
        let side = self.corner_side(w.h, nh);
        if side == w.passing_side() {
            walks[i] = Self::advance(w, nh);
            return false;
        }
        if side == Ordering::Equal {
            let v = self.dcel.origin(nh);
            if v == walks[1 - i].cur {
                self.close(walks);
                return true;
            }
            walks[i] = self.through_vertex(w, v);
        } else {
            walks[i] = self.cross_edge(w);
        }
        false
    }

    /// The walk passes the corner between `w.h` and `nh` without leaving the face.
    #[inline]
    fn advance(w: Walk, nh: HalfEdgeId) -> Walk {
        Walk {
            prev: w.h,
            h: nh,
            ..w
        }
    }

    /// The walks meet: the arrival half-edges at the two current vertices are in the same
    /// face, which gets the last edge of the line and every special slope still unplaced.
    fn close(&mut self, walks: &[Walk; 2]) {
        let (left, right) = (walks[0], walks[1]);
        let n1 = self.dcel.add_edge(left.ein, right.ein, self.line);
        if let Some(p) = left.pending {
            self.dcel.set_out(p, n1);
        }
        for s in self.unplaced.rest() {
            self.specials.set_place(s, Place::OnEdge(n1.edge()));
        }
    }

    /// The line leaves the face through the existing vertex `v`, the destination of `w.h`: it
    /// is on three or more lines now. The walk goes on in the face at `v` that holds the line's
    /// direction.
    fn through_vertex(&mut self, w: Walk, v: VertexId) -> Walk {
        let l = self.line;
        let h = w.h;
        let Carrier::Line(j) = self.dcel.carrier(h) else {
            unreachable!("bug: only an end of the new line sits between two frame edges");
        };
        let n1 = if w.is_from_left() {
            self.dcel.add_edge(w.ein, h, l)
        } else {
            self.dcel.add_edge(h, w.ein, l)
        };
        self.dcel.mark_multi(v);
        self.assign_specials(w.from, n1, j);
        let ein = if w.is_from_left() {
            if let Some(p) = w.pending {
                self.dcel.set_out(p, n1);
            }
            // The twin of n1 leaves v back towards the entry.
            self.sector_at(
                n1.twin(),
                Direction {
                    rightward: true,
                    line: l,
                },
            )
        } else {
            self.sector_at(
                n1,
                Direction {
                    rightward: false,
                    line: l,
                },
            )
        };
        self.start(w.from, v, ein)
    }

    /// The line leaves the face inside the edge of `w.h`, on line `j`: a new simple vertex
    /// splits it, the line's edge is added across the face, and the walk goes on in the face
    /// on the other side of that edge.
    fn cross_edge(&mut self, w: Walk) -> Walk {
        let l = self.line;
        let h = w.h;
        let Carrier::Line(j) = self.dcel.carrier(h) else {
            panic!("bug: a zone walk crossed the frame");
        };
        let v = self.dcel.push_vertex(h, VertexTag::Simple(l));
        let h2 = self.dcel.split_edge(h, w.prev, v);
        // The rightward piece of j at v: h (v -> old destination) if h runs rightward, else
        // the twin of h2.
        self.dcel
            .set_out(v, if h.is_rightward() { h } else { h2.twin() });
        self.split_specials(j, h, h2);
        // l has the smaller x: `out` is l's rightward edge and the tag names j.
        let l_first = self.geom.compare_slopes(l, j) == Ordering::Greater;
        if l_first {
            self.dcel.set_tag(v, VertexTag::Simple(j));
        }
        let mut pending = None;
        if w.is_from_left() {
            let n1 = self.dcel.add_edge(w.ein, h2, l);
            if let Some(p) = w.pending {
                self.dcel.set_out(p, n1);
            }
            self.assign_specials(End::Left, n1, j);
            if l_first {
                // l's rightward edge from v is made in the next face.
                pending = Some(v);
            }
        } else {
            let n1 = self.dcel.add_edge(h2, w.ein, l);
            if l_first {
                self.dcel.set_out(v, n1);
            }
            self.assign_specials(End::Right, n1, j);
        }
        // The next face is on the other side of h, entered at v by the twin of h.
        Walk {
            pending,
            ..self.start(w.from, v, h.twin())
        }
    }

    /// The side, relative to the new line, of the vertex between `h` and `nh = next(h)`. Two
    /// consecutive edges of a face lie on different lines, so their lines name the vertex.
    #[inline]
    fn corner_side(&self, h: HalfEdgeId, nh: HalfEdgeId) -> Ordering {
        let l = self.line;
        match (self.dcel.carrier(h), self.dcel.carrier(nh)) {
            // The two pieces of an edge the other walk has just split at its crossing with l.
            (Carrier::Line(a), Carrier::Line(b)) if a == b => Ordering::Equal,
            (Carrier::Line(a), Carrier::Line(b)) => self.geom.compare_vertex_to_line(a, b, l),
            // h ends at an end of line a: its right end if h runs rightward.
            (Carrier::Line(a), Carrier::Frame) => {
                let end = if h.is_rightward() {
                    End::Right
                } else {
                    End::Left
                };
                self.geom.compare_ends(end, a, l)
            }
            // nh leaves an end of line b: its left end if nh runs rightward.
            (Carrier::Frame, Carrier::Line(b)) => {
                let end = if nh.is_rightward() {
                    End::Left
                } else {
                    End::Right
                };
                self.geom.compare_ends(end, b, l)
            }
            // Only an end of the new line, which has no edge of its line yet, sits between two
            // frame edges of an inner face.
            (Carrier::Frame, Carrier::Frame) => Ordering::Equal,
        }
    }

    /// After line `j`'s edge `h` was split at its crossing with the new line (`h2` the other
    /// piece), moves the special slopes of `j` that were on that edge to the piece that holds
    /// them.
    #[inline]
    fn split_specials(&mut self, j: LineId, h: HalfEdgeId, h2: HalfEdgeId) {
        let old = Place::OnEdge(h.edge());
        // The left piece: u -> w when h runs rightward, w -> v otherwise.
        let (left, right) = if h.is_rightward() {
            (h2.edge(), h.edge())
        } else {
            (h.edge(), h2.edge())
        };
        for s in self.specials.of_line(j) {
            if self.specials.get(s).place == old {
                let place = match self.geom.compare_special_m(s, [j, self.line]) {
                    Ordering::Less => Place::OnEdge(left),
                    Ordering::Greater => Place::OnEdge(right),
                    Ordering::Equal => Place::AtVertex,
                };
                self.specials.set_place(s, place);
            }
        }
    }

    /// Gives the special slopes of the new line that lie strictly beyond the vertex where it
    /// meets line `j` (below it for the left walk, above it for the right walk) the new edge
    /// `n1`, and marks those at that vertex.
    #[inline]
    fn assign_specials(&mut self, from: End, n1: HalfEdgeId, j: LineId) {
        let from_left = from == End::Left;
        let beyond = if from_left {
            Ordering::Less
        } else {
            Ordering::Greater
        };
        while let Some(s) = self.unplaced.peek(from_left) {
            let place = match self.geom.compare_special_m(s, [self.line, j]) {
                ord if ord == beyond => Place::OnEdge(n1.edge()),
                Ordering::Equal => Place::AtVertex,
                _ => return,
            };
            self.specials.set_place(s, place);
            self.unplaced.pop(from_left);
        }
    }

    /// At a vertex, starting from the outgoing half-edge `start`, finds the face that holds the
    /// direction `d` and returns the half-edge of that face arriving at the vertex.
    fn sector_at(&self, start: HalfEdgeId, d: Direction) -> HalfEdgeId {
        let key = |g: HalfEdgeId| match self.dcel.carrier(g) {
            Carrier::Line(line) => Direction {
                rightward: g.is_rightward(),
                line,
            },
            Carrier::Frame => unreachable!("bug: a finite vertex on the frame"),
        };
        let mut g = start;
        loop {
            // The sector counter-clockwise from g2 = rot_cw(g) up to g is the face of g2.
            let g2 = self.dcel.turn_cw(g);
            if self.ccw_between(key(g2), d, key(g)) {
                return g.twin();
            }
            g = g2;
            assert!(g != start, "bug: no sector at a vertex holds the new line");
        }
    }

    /// The counter-clockwise order of directions starting straight down: rightward directions
    /// by increasing slope, then leftward ones.
    #[inline]
    fn before(&self, a: Direction, b: Direction) -> bool {
        match (a.rightward, b.rightward) {
            (true, false) => true,
            (false, true) => false,
            _ => self.geom.compare_slopes(a.line, b.line) == Ordering::Less,
        }
    }

    /// True when going counter-clockwise from `a` one meets `x` strictly before `b`.
    #[inline]
    fn ccw_between(&self, a: Direction, x: Direction, b: Direction) -> bool {
        if self.before(a, b) {
            self.before(a, x) && self.before(x, b)
        } else {
            self.before(a, x) || self.before(x, b)
        }
    }
}

#[cfg(test)]
mod tests {
    //! The zone walk on a geometry that is not the crate's: lines `b = s m + c` with integer
    //! slope and intercept, whose comparisons are exact in `i128`. That the walk builds the
    //! expected arrangements from these shows that it takes its geometry from the trait alone.

    use super::*;
    use crate::dcel::VertexTag;
    use crate::specials::SpecialId;

    /// Lines `b = s m + c`, by handle.
    struct IntegerLines(Vec<(i128, i128)>);

    impl IntegerLines {
        /// The `m` of vertex `(a, b)` as `num / den` with `den > 0`.
        fn m(&self, a: LineId, b: LineId) -> (i128, i128) {
            let ((s1, c1), (s2, c2)) = (self.0[a.index()], self.0[b.index()]);
            let (num, den) = (c2 - c1, s1 - s2);
            assert_ne!(den, 0, "parallel lines have no vertex");
            if den > 0 { (num, den) } else { (-num, -den) }
        }
    }

    impl ArrangementTraits for IntegerLines {
        fn compare_vertex_to_line(&self, a: LineId, b: LineId, k: LineId) -> Ordering {
            let (num, den) = self.m(a, b);
            let ((s1, c1), (sk, ck)) = (self.0[a.index()], self.0[k.index()]);
            ((s1 - sk) * num + (c1 - ck) * den).cmp(&0)
        }
        fn compare_slopes(&self, a: LineId, b: LineId) -> Ordering {
            self.0[a.index()].0.cmp(&self.0[b.index()].0)
        }
        fn compare_ends(&self, end: End, k: LineId, l: LineId) -> Ordering {
            let ((sk, ck), (sl, cl)) = (self.0[k.index()], self.0[l.index()]);
            match end {
                // At m -> -infinity the smaller slope is higher.
                End::Left => sl.cmp(&sk),
                End::Right => sk.cmp(&sl),
            }
            .then(ck.cmp(&cl))
        }
        fn compare_vertices_m(&self, v: [LineId; 2], w: [LineId; 2]) -> Ordering {
            let ((n1, d1), (n2, d2)) = (self.m(v[0], v[1]), self.m(w[0], w[1]));
            (n1 * d2).cmp(&(n2 * d1))
        }
        fn compare_special_m(&self, _: SpecialId, _: [LineId; 2]) -> Ordering {
            unreachable!("no special slopes here")
        }
    }

    /// Inserts the lines in order (each with multiplicity 1), labels the faces and checks the
    /// topology and the levels (the geometry-free part of `validate`); returns the finite
    /// vertices, edges on lines, faces and the largest level.
    fn arrange(lines: &[(i128, i128)]) -> (Dcel, [usize; 3], u32) {
        let geom = IntegerLines(lines.to_vec());
        let mut dcel = Dcel::with_capacity(0, 0, 0);
        let mut specials = Specials::default();
        for _ in lines {
            let l = dcel.add_line(1);
            specials.add_line(l, 0);
        }
        dcel.init_first_line(LineId::BOUNDARY[0]);
        for l in dcel.lines().skip(1) {
            insert_line(&mut dcel, &mut specials, &geom, l);
        }
        dcel.label_faces();
        assert_eq!(dcel.check_topology(), Ok(()), "lines {lines:?}");
        assert_eq!(dcel.check_levels(), Ok(()), "lines {lines:?}");
        let n = lines.len();
        let v = dcel.vertex_count() - 2 * n;
        let e = dcel.half_edge_count() / 2 - 2 * n;
        let f = dcel.face_count() - 1;
        let top = dcel
            .all_faces()
            .filter_map(|f| dcel.level(f))
            .max()
            .unwrap();
        (dcel, [v, e, f], top)
    }

    #[test]
    fn lines_in_general_position() {
        // Slopes 0..6 and intercepts i^2 mod 17: no two parallel; no three concurrent (checked).
        let lines: Vec<(i128, i128)> = (0..6).map(|i| (i, (i * i * 5 + 3) % 17)).collect();
        let g = IntegerLines(lines.clone());
        let id = LineId::from_index;
        for a in 0..6 {
            for b in a + 1..6 {
                for c in b + 1..6 {
                    assert_ne!(
                        g.compare_vertex_to_line(id(a), id(b), id(c)),
                        Ordering::Equal
                    );
                }
            }
        }
        let (_, [v, e, f], top) = arrange(&lines);
        // 15 vertices, each line cut into 6 edges, and Euler's formula.
        assert_eq!([v, e, f], [15, 36, 1 + 36 - 15]);
        assert_eq!(top, 6);
    }

    #[test]
    fn a_pencil_and_parallels() {
        // Four lines through (1, 2): b = s m + 2 - s; and two parallels to the first.
        let mut lines: Vec<(i128, i128)> = (0..4).map(|s| (s, 2 - s)).collect();
        lines.extend([(0, 7), (0, -3)]);
        let (dcel, [v, e, f], top) = arrange(&lines);
        // The pencil is one vertex; each parallel meets the three other slopes: 1 + 6 vertices.
        assert_eq!(v, 7);
        let multi = dcel
            .all_vertices()
            .filter(|&x| matches!(dcel.tag(x), VertexTag::Multi(_)))
            .count();
        assert_eq!(multi, 1);
        // Line edges: the pencil's slope-0 line has 1 vertex (2 edges), each parallel 3 (4
        // edges), each of slopes 1..3 the pencil and two parallels (4 edges).
        assert_eq!(e, 2 + 4 + 4 + 3 * 4);
        assert_eq!(v as i64 - e as i64 + f as i64, 1);
        assert_eq!(top, 6);
    }

    fn gcd(a: i128, b: i128) -> i128 {
        if b == 0 { a.abs() } else { gcd(b, a % b) }
    }

    /// A rational `(n, d)` in lowest terms with `d > 0`.
    type Ratio = (i128, i128);

    /// `n / d` in lowest terms.
    fn ratio(n: i128, d: i128) -> Ratio {
        let g = gcd(n, d).max(1) * d.signum();
        (n / g, d / g)
    }

    #[test]
    fn degenerate_integer_lines_match_a_brute_force_count() {
        use std::collections::{BTreeMap, BTreeSet};
        // Small slopes and intercepts: many parallel lines and many concurrent ones.
        let mut state = 0x2545_f491_4f6c_dd1du64;
        let mut next = |k: i128| {
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((state >> 33) % k as u64) as i128
        };
        for case in 0..60 {
            let n = 3 + case % 7;
            // Distinct lines, in the order drawn.
            let mut lines: Vec<(i128, i128)> = Vec::new();
            while lines.len() < n {
                let l = (next(5) - 2, next(7) - 3);
                if !lines.contains(&l) {
                    lines.push(l);
                }
            }
            // Brute force: the distinct crossing points and the lines through each.
            let mut points: BTreeMap<(Ratio, Ratio), BTreeSet<usize>> = BTreeMap::new();
            for a in 0..n {
                for b in a + 1..n {
                    let ((s1, c1), (s2, c2)) = (lines[a], lines[b]);
                    if s1 == s2 {
                        continue;
                    }
                    let m = ratio(c2 - c1, s1 - s2);
                    let bb = ratio(s1 * m.0 + c1 * m.1, m.1);
                    points.entry((m, bb)).or_default().extend([a, b]);
                }
            }
            let v = points.len();
            let e: usize = (0..n)
                .map(|l| 1 + points.values().filter(|on| on.contains(&l)).count())
                .sum();
            let multi = points.values().filter(|on| on.len() >= 3).count();
            let (dcel, [dv, de, df], top) = arrange(&lines);
            assert_eq!([dv, de], [v, e], "lines {lines:?}");
            assert_eq!(dv as i64 - de as i64 + df as i64, 1, "lines {lines:?}");
            let dmulti = dcel
                .all_vertices()
                .filter(|&x| matches!(dcel.tag(x), VertexTag::Multi(_)))
                .count();
            assert_eq!(dmulti, multi, "lines {lines:?}");
            assert_eq!(top, n as u32, "lines {lines:?}");
        }
    }
}
