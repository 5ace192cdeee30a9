//! Every invariant of the arrangement, checked from scratch.
//!
//! # What it checks
//! Topology: twins (`origin(twin h) = origin(next h)`, same line), `next` a permutation, each
//! face one closed `next` cycle with a consistent face label, vertex rotations closing, every
//! half-edge out of its origin. Frame: two ends per line, the cyclic order of the ends. Geometry
//! (through the exact comparisons of [`ArrangementTraits`]): all lines through a finite vertex
//! concurrent and in counter-clockwise order, vertices strictly increasing in `m` along every
//! line, even half-edges rightward, the special slopes inside the edges that hold them. Levels:
//! 0 above everything, differing by the multiplicity across each line and by 0 across no line,
//! within `[0, N]`. Counts: `V - E + F = 1`, the edges of the lines summing to `E`, and
//! `sum over vertices of C(lines through it, 2)` equal to the number of non-parallel pairs.
//!
//! A violation is reported as an [`InvalidArrangement`]: which element (a handle) and what
//! failed (a problem enum), or which global count is off. The topology and level checks ask no
//! geometry and are methods of the [`Dcel`] (`check_topology`, `check_levels`), so that the zone
//! walk's tests on another geometry run them too.
//!
//! # Complexity
//! O(size) turns and predicate calls (the rotation at a vertex on `k` lines costs `O(k)`).

use crate::arrangement::Arrangement;
use crate::dcel::{Carrier, Dcel, End, FaceId, HalfEdgeId, LineId, VertexId, VertexTag};
use crate::invalid::{
    CountCheck, FaceProblem, HalfEdgeProblem, InvalidArrangement, LineProblem, SpecialProblem,
    VertexProblem,
};
use crate::specials::{Place, SpecialId};
use crate::traits::ArrangementTraits;
use geom_predicates::Point;
use std::cmp::Ordering;
use std::collections::HashMap;

type Check = Result<(), InvalidArrangement>;

fn line_err(line: LineId, problem: LineProblem) -> InvalidArrangement {
    InvalidArrangement::Line { line, problem }
}

fn he_err(half_edge: HalfEdgeId, problem: HalfEdgeProblem) -> InvalidArrangement {
    InvalidArrangement::HalfEdge { half_edge, problem }
}

fn vertex_err(vertex: VertexId, problem: VertexProblem) -> InvalidArrangement {
    InvalidArrangement::Vertex { vertex, problem }
}

fn face_err(face: FaceId, problem: FaceProblem) -> InvalidArrangement {
    InvalidArrangement::Face { face, problem }
}

/// `Err(Count)` unless `found == expected` (or `found >= expected` when `at_least`).
fn count(count: CountCheck, found: u64, expected: u64, at_least: bool) -> Check {
    let ok = if at_least {
        found >= expected
    } else {
        found == expected
    };
    if ok {
        Ok(())
    } else {
        Err(InvalidArrangement::Count {
            count,
            found: found as i64,
            expected: expected as i64,
        })
    }
}

fn ensure(ok: bool, err: impl FnOnce() -> InvalidArrangement) -> Check {
    if ok { Ok(()) } else { Err(err()) }
}

/// The m-position of a vertex for ordering along a line: an end, or a finite vertex named by
/// two of its lines, or the dual point of a special slope.
#[derive(Clone, Copy)]
enum MPos {
    MinusInfinity,
    Vertex([LineId; 2]),
    Special(SpecialId),
    PlusInfinity,
}

impl Arrangement {
    /// Checks every invariant of the structure, from scratch. Topology: twins, `next` a
    /// permutation whose cycles are the faces, vertex rotations closing, every half-edge out of
    /// its origin. Frame: two ends per line in their cyclic order. Geometry (exact): the lines
    /// through a finite vertex concurrent and in counter-clockwise order, vertices strictly
    /// increasing in `m` along every line, rightward half-edges even, special slopes inside
    /// their edges. Levels: 0 above everything, the multiplicity across each line, within
    /// `[0, N]`. Counts: `V - E + F = 1`, the lines' edges summing to `E`, every non-parallel
    /// pair of lines meeting at exactly one vertex. O(size).
    ///
    /// # Errors
    /// The first violation found, naming the element and the problem. A violation is a bug of
    /// this crate.
    ///
    /// ```
    /// use dual_arrangement::Arrangement;
    /// use geom_predicates::Point;
    /// let pts: Vec<Point> = (0..8).map(|i| Point::new(i as f64 / 8.0, 0.5).unwrap()).collect();
    /// // Eight collinear points on y = 1/2: all eight lines meet at one vertex.
    /// let arr = Arrangement::build(&pts, &Default::default()).unwrap();
    /// assert_eq!(arr.validate(), Ok(()));
    /// ```
    pub fn validate(&self) -> Result<(), InvalidArrangement> {
        self.validate_records()?;
        self.dcel.check_topology()?;
        self.validate_vertices()?;
        self.validate_frame()?;
        let line_edges = self.validate_lines()?;
        self.dcel.check_levels()?;
        let c = self.counts();
        count(
            CountCheck::LineEdges,
            line_edges as u64,
            c.edges as u64,
            false,
        )?;
        let euler = c.vertices as i64 - c.edges as i64 + c.faces as i64;
        if euler != 1 {
            return Err(InvalidArrangement::Count {
                count: CountCheck::Euler,
                found: euler,
                expected: 1,
            });
        }
        Ok(())
    }

    fn compare_m(&self, a: MPos, b: MPos) -> Ordering {
        use MPos::*;
        match (a, b) {
            (MinusInfinity, MinusInfinity) | (PlusInfinity, PlusInfinity) => Ordering::Equal,
            (MinusInfinity, _) | (_, PlusInfinity) => Ordering::Less,
            (_, MinusInfinity) | (PlusInfinity, _) => Ordering::Greater,
            (Vertex(v), Vertex(w)) => self.geom.compare_vertices_m(v, w),
            (Special(s), Vertex(v)) => self.geom.compare_special_m(s, v),
            (Vertex(v), Special(s)) => self.geom.compare_special_m(s, v).reverse(),
            (Special(_), Special(_)) => unreachable!("specials are compared with vertices only"),
        }
    }

    fn validate_records(&self) -> Check {
        let d = &self.dcel;
        let lines = d.line_count() as u64;
        count(CountCheck::Lines, lines, 4, true)?;
        count(
            CountCheck::LinePoints,
            self.geom.points().len() as u64,
            lines,
            false,
        )?;
        for (i, c) in Point::CORNERS.iter().enumerate() {
            let l = LineId::BOUNDARY[i];
            ensure(self.geom.point(l) == *c, || {
                line_err(l, LineProblem::NotItsCorner)
            })?;
        }
        let mut seen = HashMap::new();
        let mut total = 0usize;
        for l in d.lines() {
            ensure(seen.insert(self.geom.point(l), l).is_none(), || {
                line_err(l, LineProblem::DuplicatePoint)
            })?;
            ensure(l.index() < 4 || d.mult(l) > 0, || {
                line_err(l, LineProblem::NoPoint)
            })?;
            ensure(
                d.end_of(l, End::Left).is_some() && d.end_of(l, End::Right).is_some(),
                || line_err(l, LineProblem::NotInserted),
            )?;
            total += d.mult(l) as usize;
        }
        count(
            CountCheck::SpecialLines,
            self.specials.line_count() as u64,
            lines,
            false,
        )?;
        count(
            CountCheck::Chords,
            self.geom.chord_count() as u64,
            self.specials.len() as u64,
            false,
        )?;
        count(
            CountCheck::Multiplicities,
            total as u64,
            d.points() as u64,
            false,
        )?;
        count(
            CountCheck::VertexRecords,
            d.vertex_count() as u64,
            2 * lines,
            true,
        )?;
        count(CountCheck::Faces, d.face_count() as u64, 1, true)
    }

    fn validate_vertices(&self) -> Check {
        let mut pair_sum = 0u64;
        for v in self.dcel.all_vertices() {
            let ring: Vec<HalfEdgeId> = self.outgoing(v).collect();
            match self.dcel.tag(v) {
                VertexTag::End(l, end) => self.validate_end(v, l, end, &ring)?,
                tag => pair_sum += self.validate_finite(v, tag, &ring)?,
            }
        }
        // Every pair of non-parallel lines meets at exactly one vertex.
        let l = self.dcel.line_count() as u64;
        let pairs = l * (l - 1) / 2 - self.geom.parallel_pairs();
        count(CountCheck::VertexPairs, pair_sum, pairs, false)
    }

    fn validate_end(&self, v: VertexId, l: LineId, end: End, ring: &[HalfEdgeId]) -> Check {
        use VertexProblem::*;
        let d = &self.dcel;
        ensure(d.carrier(d.out(v)) == Carrier::Frame, || {
            vertex_err(v, EndOutNotFrame)
        })?;
        ensure(ring.len() == 3, || {
            vertex_err(v, Degree { degree: ring.len() })
        })?;
        let on_line: Vec<HalfEdgeId> = ring
            .iter()
            .copied()
            .filter(|&g| d.carrier(g) != Carrier::Frame)
            .collect();
        ensure(on_line.len() == 1, || {
            vertex_err(
                v,
                EndLineEdges {
                    count: on_line.len(),
                },
            )
        })?;
        ensure(d.carrier(on_line[0]) == Carrier::Line(l), || {
            vertex_err(v, EndOffItsLine)
        })?;
        ensure(on_line[0].is_rightward() == (end == End::Left), || {
            vertex_err(v, EndWrongWay)
        })?;
        ensure(d.end_of(l, end) == Some(v), || {
            vertex_err(v, EndNotRecorded)
        })
    }

    /// Checks a finite vertex; returns the number of pairs of lines meeting at it.
    fn validate_finite(
        &self,
        v: VertexId,
        tag: VertexTag,
        ring: &[HalfEdgeId],
    ) -> Result<u64, InvalidArrangement> {
        use VertexProblem::*;
        let d = &self.dcel;
        let k = ring.len();
        ensure(k >= 4 && k.is_multiple_of(2), || {
            vertex_err(v, Degree { degree: k })
        })?;
        let mut lines = Vec::with_capacity(k);
        for &g in ring {
            let Carrier::Line(l) = d.carrier(g) else {
                return Err(vertex_err(v, FiniteOnFrame));
            };
            lines.push(l);
        }
        // Counter-clockwise order: starting straight down, rightward directions by increasing
        // slope, then leftward ones; exactly one wrap.
        let before = |i: usize, j: usize| {
            let (a, b) = (ring[i], ring[j]);
            match (a.is_rightward(), b.is_rightward()) {
                (true, false) => true,
                (false, true) => false,
                _ => self.geom.compare_slopes(lines[i], lines[j]) == Ordering::Less,
            }
        };
        let descents = (0..k).filter(|&i| !before(i, (i + 1) % k)).count();
        ensure(descents == 1, || vertex_err(v, NotCounterClockwise))?;
        let mut distinct = lines.clone();
        distinct.sort_unstable();
        distinct.dedup();
        ensure(distinct.len() * 2 == k, || vertex_err(v, LineOneWay))?;
        let [a, b] = self
            .defining_lines(v)
            .ok_or_else(|| vertex_err(v, BadDefiningLines))?;
        ensure(a != b && distinct.contains(&b), || {
            vertex_err(v, BadDefiningLines)
        })?;
        ensure(self.geom.compare_slopes(a, b) != Ordering::Equal, || {
            vertex_err(v, ParallelDefiningLines)
        })?;
        for &c in &distinct {
            ensure(
                self.geom.compare_vertex_to_line(a, b, c) == Ordering::Equal,
                || vertex_err(v, NotConcurrent { line: c }),
            )?;
        }
        let j = distinct.len() as u64;
        let out = d.out(v);
        match tag {
            VertexTag::Simple(other) => {
                ensure(j == 2, || vertex_err(v, SimpleOnOtherThanTwo { lines: j }))?;
                // `out` is the rightward edge of the line of smaller x (greater slope).
                let out_line = self.line(out);
                ensure(
                    out.is_rightward()
                        && out_line.is_some_and(|o| {
                            self.geom.compare_slopes(o, other) == Ordering::Greater
                        }),
                    || vertex_err(v, SimpleOutWrong),
                )?;
            }
            _ => {
                ensure(j >= 3, || vertex_err(v, MultiOnFewerThanThree { lines: j }))?;
                ensure(out.is_rightward(), || vertex_err(v, MultiOutNotRightward))?;
            }
        }
        Ok(j * (j - 1) / 2)
    }

    fn validate_frame(&self) -> Check {
        let d = &self.dcel;
        // Inner frame half-edges run counter-clockwise: right ends bottom to top, then left
        // ends top to bottom. Walk them from the highest right end.
        let l = d.line_count();
        let Some(start) = d.end_of(d.right_top(), End::Right) else {
            return Err(line_err(d.right_top(), LineProblem::NotInserted));
        };
        let mut v = start;
        let (mut switches, mut walked) = (0u64, 0u64);
        loop {
            let out = d.out(v);
            ensure(d.face(out) != FaceId::OUTER, || {
                he_err(out, HalfEdgeProblem::FrameWrongWay)
            })?;
            ensure(d.face(out.twin()) == FaceId::OUTER, || {
                he_err(out, HalfEdgeProblem::FrameNotOuter)
            })?;
            let w = d.destination(out);
            match (d.tag(v), d.tag(w)) {
                (VertexTag::End(a, ea), VertexTag::End(b, eb)) if ea == eb => {
                    // Left ends go down (top to bottom), right ends go up.
                    let want = match ea {
                        End::Left => Ordering::Greater,
                        End::Right => Ordering::Less,
                    };
                    ensure(self.geom.compare_ends(ea, a, b) == want, || {
                        vertex_err(v, VertexProblem::EndsOutOfOrder)
                    })?;
                }
                (VertexTag::End(..), VertexTag::End(..)) => switches += 1,
                _ => return Err(vertex_err(v, VertexProblem::FrameThroughFinite)),
            }
            v = w;
            walked += 1;
            if v == start || walked > 2 * l as u64 {
                break;
            }
        }
        count(CountCheck::FrameEnds, walked, 2 * l as u64, false)?;
        count(CountCheck::FrameSides, switches, 2, false)
    }

    /// Walks every line; returns the total number of its edges.
    fn validate_lines(&self) -> Result<usize, InvalidArrangement> {
        let mut total = 0usize;
        for l in self.lines() {
            let mut prev = MPos::MinusInfinity;
            // (edge, position of its left end, of its right end)
            let mut edges: Vec<(HalfEdgeId, MPos, MPos)> = Vec::new();
            let mut last = None;
            for h in self.line_edges(l) {
                ensure(edges.len() < self.dcel.half_edge_count(), || {
                    line_err(l, LineProblem::DoesNotEnd)
                })?;
                ensure(h.is_rightward(), || {
                    he_err(h, HalfEdgeProblem::LeftwardAlongLine)
                })?;
                let dst = self.destination(h);
                let pos = self.m_position(dst, l);
                ensure(self.compare_m(prev, pos) == Ordering::Less, || {
                    he_err(h, HalfEdgeProblem::NotIncreasingInM)
                })?;
                edges.push((h, prev, pos));
                prev = pos;
                last = Some(dst);
            }
            ensure(
                last.is_some() && last == self.dcel.end_of(l, End::Right),
                || line_err(l, LineProblem::WrongRightEnd),
            )?;
            total += edges.len();
            self.validate_specials(l, &edges)?;
        }
        Ok(total)
    }

    /// The special slopes of line `l`, whose rightward edges with their ends' positions are
    /// `edges`.
    fn validate_specials(&self, l: LineId, edges: &[(HalfEdgeId, MPos, MPos)]) -> Check {
        use SpecialProblem::*;
        for (index, s) in self.specials.of_line(l).enumerate() {
            let err = |problem| InvalidArrangement::SpecialSlope {
                line: l,
                index,
                problem,
            };
            let rec = self.specials.get(s);
            ensure(rec.line == l, || err(WrongLine))?;
            let m = MPos::Special(s);
            match rec.place {
                Place::AtVertex => {
                    let hit = edges
                        .iter()
                        .any(|&(_, _, r)| self.compare_m(r, m) == Ordering::Equal);
                    ensure(hit, || err(NotAtAVertex))?;
                }
                Place::OnEdge(e) => {
                    let Some(&(_, lo, hi)) = edges.iter().find(|x| x.0.edge() == e) else {
                        return Err(err(EdgeNotOfItsLine));
                    };
                    ensure(
                        self.compare_m(lo, m) == Ordering::Less
                            && self.compare_m(m, hi) == Ordering::Less,
                        || err(NotInsideItsEdge),
                    )?;
                }
                Place::Unassigned => return Err(err(EdgeNotOfItsLine)),
            }
            ensure(self.geom.chord_through(s, l), || err(MissesItsPoint))?;
        }
        Ok(())
    }

    /// The m-position of vertex `v` reached along line `l`.
    fn m_position(&self, v: VertexId, l: LineId) -> MPos {
        match self.dcel.tag(v) {
            VertexTag::End(_, End::Left) => MPos::MinusInfinity,
            VertexTag::End(_, End::Right) => MPos::PlusInfinity,
            _ => {
                let [a, b] = self.defining_lines(v).expect("finite");
                let other = if a != l { a } else { b };
                MPos::Vertex([l, other])
            }
        }
    }
}

impl Dcel {
    /// The topology alone: twins, `next` a permutation whose cycles are the faces, each face one
    /// labelled cycle, vertex rotations closing. Asks no geometry.
    pub(crate) fn check_topology(&self) -> Check {
        use HalfEdgeProblem::*;
        let d = self;
        let n = d.half_edge_count();
        let mut preds = vec![0u8; n];
        for h in d.half_edges() {
            let next = d.next(h);
            ensure(next.index() < n, || he_err(h, NextOutOfRange))?;
            ensure(d.origin(h).index() < d.vertex_count(), || {
                he_err(h, OriginOutOfRange)
            })?;
            ensure(d.face(h).index() < d.face_count(), || {
                he_err(h, FaceOutOfRange)
            })?;
            ensure(d.carrier(h.twin()) == d.carrier(h), || {
                he_err(h, TwinOnOtherLine)
            })?;
            ensure(d.origin(next) == d.destination(h), || {
                he_err(h, NextNotAtDestination)
            })?;
            ensure(d.face(next) == d.face(h), || he_err(h, NextInOtherFace))?;
            ensure(d.origin(h) != d.destination(h), || he_err(h, Loop))?;
            preds[next.index()] = preds[next.index()].saturating_add(1);
        }
        if let Some(i) = preds.iter().position(|&c| c != 1) {
            return Err(he_err(HalfEdgeId::from_index(i), NotOneNextOf));
        }
        // Each face is exactly one cycle.
        let mut walked = 0usize;
        for f in d.all_faces() {
            let start = d.face_edge(f);
            let mut h = start;
            loop {
                ensure(d.face(h) == f, || face_err(f, FaceProblem::CycleLeavesFace))?;
                walked += 1;
                ensure(walked <= n, || face_err(f, FaceProblem::CycleDoesNotClose))?;
                h = d.next(h);
                if h == start {
                    break;
                }
            }
        }
        count(CountCheck::FaceCycles, walked as u64, n as u64, false)?;
        // Rotations: every half-edge is in exactly one, that of its origin.
        let mut degree_sum = 0usize;
        for v in d.all_vertices() {
            let out = d.out(v);
            ensure(d.origin(out) == v, || {
                vertex_err(v, VertexProblem::OutElsewhere)
            })?;
            let mut g = out;
            loop {
                ensure(d.origin(g) == v, || {
                    vertex_err(v, VertexProblem::RotationLeaves)
                })?;
                degree_sum += 1;
                ensure(degree_sum <= n, || {
                    vertex_err(v, VertexProblem::RotationDoesNotClose)
                })?;
                g = d.turn_cw(g);
                if g == out {
                    break;
                }
            }
        }
        count(CountCheck::Rotations, degree_sum as u64, n as u64, false)
    }

    /// The levels alone: 0 for the face above the highest right end, at most `N`, the
    /// multiplicity across each line edge, the outer face beyond the frame only.
    pub(crate) fn check_levels(&self) -> Check {
        let d = self;
        let top = d.out(
            d.end_of(d.right_top(), End::Right)
                .expect("line 0 is always inserted"),
        );
        let top_face = d.face(top);
        let top_level = d.inner_level(top_face);
        ensure(top_face != FaceId::OUTER && top_level == 0, || {
            face_err(top_face, FaceProblem::TopLevelNotZero { level: top_level })
        })?;
        for f in d.all_faces().skip(1) {
            let level = d.inner_level(f);
            ensure(level as usize <= d.points(), || {
                face_err(f, FaceProblem::LevelAboveN { level })
            })?;
        }
        for e in d.all_edges() {
            let [h, t] = e.half_edges();
            let (up, down) = (d.face(h), d.face(t));
            let Carrier::Line(line) = d.carrier(h) else {
                ensure((up == FaceId::OUTER) != (down == FaceId::OUTER), || {
                    he_err(h, HalfEdgeProblem::FrameNotOuter)
                })?;
                continue;
            };
            ensure(up != FaceId::OUTER && down != FaceId::OUTER, || {
                he_err(h, HalfEdgeProblem::LineOnOuterFace)
            })?;
            let mult = d.mult(line);
            let (above, below) = (d.inner_level(up), d.inner_level(down));
            ensure(above as u64 + mult as u64 == below as u64, || {
                he_err(h, HalfEdgeProblem::LevelJump { above, below, mult })
            })?;
        }
        Ok(())
    }
}
#[cfg(test)]
mod tests {
    //! Corrupted arrangements are reported with the element and the problem.

    use super::*;
    use crate::Options;

    fn built() -> Arrangement {
        let p = |x, y| Point::new(x, y).unwrap();
        let pts = [p(0.25, 0.5), p(0.75, 0.375), p(0.5, 0.5), p(0.5, 0.5)];
        let arr = Arrangement::build(&pts, &Options::default()).unwrap();
        assert_eq!(arr.validate(), Ok(()));
        arr
    }

    #[test]
    fn a_wrong_out_at_a_simple_vertex_names_the_vertex() {
        let mut arr = built();
        let v = arr
            .vertices()
            .find(|&v| matches!(arr.dcel.tag(v), VertexTag::Simple(_)))
            .unwrap();
        // The leftward edge of the same line: still out of v, but not rightward.
        let out = arr.dcel.out(v);
        let other = arr
            .outgoing(v)
            .find(|&g| !g.is_rightward() && arr.line(g) == arr.line(out))
            .unwrap();
        arr.dcel.set_out(v, other);
        assert_eq!(
            arr.validate(),
            Err(InvalidArrangement::Vertex {
                vertex: v,
                problem: VertexProblem::SimpleOutWrong
            })
        );
    }

    #[test]
    fn a_simple_mark_on_a_multiple_vertex_says_how_many_lines() {
        let mut arr = built();
        // The centre (1/2, 1/2) is on both diagonals: their vertices are on three lines.
        let v = arr
            .vertices()
            .find(|&v| matches!(arr.dcel.tag(v), VertexTag::Multi(_)))
            .unwrap();
        let VertexTag::Multi(l) = arr.dcel.tag(v) else {
            unreachable!()
        };
        arr.dcel.set_tag(v, VertexTag::Simple(l));
        assert_eq!(
            arr.validate(),
            Err(InvalidArrangement::Vertex {
                vertex: v,
                problem: VertexProblem::SimpleOnOtherThanTwo { lines: 3 }
            })
        );
    }

    #[test]
    fn an_end_moved_to_another_line_is_found() {
        let mut arr = built();
        let v = arr.vertices_at_infinity().next().unwrap();
        let VertexTag::End(l, end) = arr.dcel.tag(v) else {
            unreachable!()
        };
        let other = arr.lines().find(|&k| k != l).unwrap();
        arr.dcel.set_tag(v, VertexTag::End(other, end));
        assert_eq!(
            arr.validate(),
            Err(InvalidArrangement::Vertex {
                vertex: v,
                problem: VertexProblem::EndOffItsLine
            })
        );
        assert!(
            arr.validate()
                .unwrap_err()
                .to_string()
                .contains("an end not on its line")
        );
    }
}
