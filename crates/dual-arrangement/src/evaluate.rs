//! The edge discrepancy evaluated on the arrangement.
//!
//! # What it computes
//! `D(P) = max d(L)` over the candidate lines of the notes (section 2), each offered to a
//! [`BestLine`], which decides in floating point where a proven enclosure decides and exactly
//! otherwise:
//! - every finite vertex whose lines include a data line: the primal line through two data points
//!   (or a data point and a corner), with `C_open` the least and `C_closed` the greatest level of
//!   the faces around the vertex. At a vertex on exactly two lines the least level is the face
//!   straight above it, stored as the face of the vertex's `out` half-edge, and the greatest is
//!   that plus the two multiplicities, so no turn around the vertex is needed;
//! - every special slope of a data point whose dual point lies inside an edge of the point's line
//!   (tracked through the construction): the faces beside that edge give the counts, the
//!   point's own multiplicity being the only difference (a special line through another point
//!   or a corner is a vertex and is counted there);
//! - the vertical lines `x = x_i`, `x = 0`, `x = 1`, which the dual plane cannot hold, by a sort
//!   of the x coordinates;
//! - the six lines through two corners ([`BestLine::offer_corner_pairs`]).
//!
//! # Invariant
//! Counts are for the side above the line, which is the left side of `through[0] -> through[1]`
//! because `through` is ordered by increasing `x`.
//!
//! # Complexity
//! O(V) candidates after an O(N^2) construction; memory O(N) beyond the arrangement.
//!
//! # Difference from the paper
//! The paper evaluates the area function in nine cases of floating point; here the area and
//! `d` come from `geom-predicates`, exact where the float enclosure does not decide.

use crate::arrangement::Arrangement;
use crate::dcel::{LineId, VertexId, VertexTag};
use crate::progress::EVALUATE_REPORT_VERTICES;
use crate::specials::Place;
use edge_core::{BestLine, Candidate, CandidateKind, EdgeDiscrepancy, EngineError, SideCounts};
use geom_predicates::{Point, vertical_chord};
use std::sync::atomic::{AtomicBool, Ordering};

impl Arrangement {
    /// The exact edge discrepancy of the arrangement's points, with its certificate.
    ///
    /// # Errors
    /// [`EngineError::EmptyInput`] when the arrangement holds no data point.
    ///
    /// ```
    /// use dual_arrangement::Arrangement;
    /// use geom_predicates::Point;
    /// use num_rational::BigRational;
    /// let arr = Arrangement::build(&[Point::new(0.5, 0.5).unwrap()], &Default::default()).unwrap();
    /// let d = arr.edge_discrepancy().unwrap();
    /// // A line through the centre just missing it cuts off half the square with no point:
    /// // the sup is 1/2, attained with the closed count (for instance at the diagonal, which
    /// // holds the point: closed count 1, area 1/2).
    /// assert_eq!(d.certificate.value, BigRational::new(1.into(), 2.into()));
    /// ```
    pub fn edge_discrepancy(&self) -> Result<EdgeDiscrepancy, EngineError> {
        self.edge_discrepancy_with_progress(|_, _| {})
    }

    /// [`edge_discrepancy`](Self::edge_discrepancy), calling `progress(done, total)` in the
    /// units of [`Phase::Evaluate`](crate::Phase::Evaluate): vertex records, every
    /// [`EVALUATE_REPORT_VERTICES`](crate::EVALUATE_REPORT_VERTICES) of them, and
    /// `(total, total)` exactly once, last, when the result is known.
    ///
    /// # Errors
    /// As [`edge_discrepancy`](Self::edge_discrepancy) (then `progress` is not called).
    ///
    /// ```
    /// use dual_arrangement::Arrangement;
    /// use geom_predicates::Point;
    /// let pts = [Point::new(0.5, 0.25).unwrap()];
    /// let arr = Arrangement::build(&pts, &Default::default()).unwrap();
    /// let mut reports = Vec::new();
    /// let d = arr.edge_discrepancy_with_progress(|done, total| reports.push((done, total)));
    /// let d = d.unwrap();
    /// // Fewer vertices than one report's worth: the last report only.
    /// assert!(matches!(reports[..], [(done, total)] if done == total && total > 0));
    /// assert_eq!(d, arr.edge_discrepancy().unwrap());
    /// ```
    pub fn edge_discrepancy_with_progress(
        &self,
        progress: impl FnMut(u64, u64),
    ) -> Result<EdgeDiscrepancy, EngineError> {
        let never = AtomicBool::new(false);
        self.edge_discrepancy_until(&never, progress)
            .map(|r| r.expect("never stopped"))
    }

    /// [`edge_discrepancy_with_progress`](Self::edge_discrepancy_with_progress) that stops when
    /// `stop` is raised (read at each progress report): `Ok(None)` then.
    ///
    /// # Errors
    /// As [`edge_discrepancy`](Self::edge_discrepancy).
    pub fn edge_discrepancy_until(
        &self,
        stop: &AtomicBool,
        mut progress: impl FnMut(u64, u64),
    ) -> Result<Option<EdgeDiscrepancy>, EngineError> {
        let n = self.dcel.points();
        if n == 0 {
            return Err(EngineError::EmptyInput);
        }
        let mut best = BestLine::new(n);
        let total = self.dcel.vertex_count() as u64;
        let finished = self.offer_vertices(&mut best, |done| {
            if done < total {
                progress(done, total);
            }
            !stop.load(Ordering::Relaxed)
        });
        if !finished {
            return Ok(None);
        }
        self.offer_special_slopes(&mut best);
        let points = self.points();
        offer_verticals(&mut best, &points);
        best.offer_corner_pairs(&points);
        progress(total, total);
        best.into_result(&points).map(Some)
    }

    /// The data points, each repeated by its multiplicity, in line order.
    pub fn points(&self) -> Vec<Point> {
        let mut out = Vec::with_capacity(self.dcel.points());
        for l in self.dcel.lines() {
            out.extend(std::iter::repeat_n(
                self.geom.point(l),
                self.dcel.mult(l) as usize,
            ));
        }
        out
    }

    /// Offers the primal line through the points of lines `a` and `b` with the counts above it.
    #[inline]
    fn offer_line_pair(&self, best: &mut BestLine, a: LineId, b: LineId, open: u32, closed: u32) {
        let (ma, mb) = (self.dcel.mult(a), self.dcel.mult(b));
        let kind = if ma > 0 && mb > 0 {
            CandidateKind::PointPair
        } else if ma > 0 || mb > 0 {
            CandidateKind::PointCorner
        } else {
            // Two corners: among the lines offered by `offer_corner_pairs`.
            return;
        };
        best.offer(Candidate {
            through: self.geom.primal_line(a, b),
            counts: SideCounts {
                open: open as usize,
                closed: closed as usize,
            },
            kind,
        });
    }

    /// Offers every vertex's line, calling `reached(done)` with the vertices done after every
    /// [`EVALUATE_REPORT_VERTICES`] of them; stops when it returns false. True when every
    /// vertex was offered.
    fn offer_vertices(&self, best: &mut BestLine, mut reached: impl FnMut(u64) -> bool) -> bool {
        // The face above a simple vertex and its level are two dependent loads at random
        // places; gathering them for a batch of vertices in tight loops lets the misses overlap
        // instead of waiting behind each candidate's evaluation.
        const BATCH: usize = 256;
        const _: () = assert!(EVALUATE_REPORT_VERTICES.is_multiple_of(BATCH));
        let d = &self.dcel;
        let mut faces = [crate::dcel::FaceId::OUTER; BATCH];
        let mut levels = [0u32; BATCH];
        let n = d.vertex_count();
        let mut start = 0;
        while start < n {
            let chunk = start..(start + BATCH).min(n);
            let vs = || chunk.clone().map(VertexId::from_index);
            for (slot, v) in faces.iter_mut().zip(vs()) {
                if let VertexTag::Simple(_) = d.tag(v) {
                    *slot = d.face(d.out(v));
                }
            }
            for ((slot, v), &f) in levels.iter_mut().zip(vs()).zip(&faces) {
                if let VertexTag::Simple(_) = d.tag(v) {
                    *slot = d.inner_level(f);
                }
            }
            for (i, v) in vs().enumerate() {
                match d.tag(v) {
                    VertexTag::Simple(b) => {
                        let a = self.line(d.out(v)).expect("a finite vertex is on lines");
                        let open = levels[i];
                        let closed = open + d.mult(a) + d.mult(b);
                        self.offer_line_pair(best, a, b, open, closed);
                    }
                    VertexTag::Multi(_) => self.offer_multi_vertex(best, v),
                    VertexTag::End(..) => {}
                }
            }
            start = chunk.end;
            if start.is_multiple_of(EVALUATE_REPORT_VERTICES) && !reached(start as u64) {
                return false;
            }
        }
        true
    }

    /// A vertex on three or more lines: turn around it for the least and greatest levels and
    /// for two lines to name its primal line (two data lines if there are).
    fn offer_multi_vertex(&self, best: &mut BestLine, v: VertexId) {
        let d = &self.dcel;
        let (mut lo, mut hi) = (u32::MAX, 0);
        let (mut data, mut boundary): ([Option<LineId>; 2], Option<LineId>) = ([None; 2], None);
        let start = d.out(v);
        let mut g = start;
        loop {
            let level = d.inner_level(d.face(g));
            lo = lo.min(level);
            hi = hi.max(level);
            if g.is_rightward() {
                let line = self.line(g).expect("a finite vertex is on lines");
                if d.mult(line) > 0 {
                    if data[0].is_none() {
                        data[0] = Some(line);
                    } else if data[1].is_none() {
                        data[1] = Some(line);
                    }
                } else {
                    boundary = Some(line);
                }
            }
            g = d.turn_cw(g);
            if g == start {
                break;
            }
        }
        if let (Some(a), Some(b)) = (data[0], data[1].or(boundary)) {
            self.offer_line_pair(best, a, b, lo, hi);
        }
    }

    fn offer_special_slopes(&self, best: &mut BestLine) {
        for (s, rec) in self.specials.iter() {
            let Place::OnEdge(e) = rec.place else {
                continue;
            };
            // The rightward half-edge of the edge: its face is the one above.
            let open = self.dcel.inner_level(self.dcel.face(e.rightward()));
            let closed = open + self.dcel.mult(rec.line);
            best.offer(Candidate {
                through: self.geom.chord(s),
                counts: SideCounts {
                    open: open as usize,
                    closed: closed as usize,
                },
                kind: CandidateKind::SpecialSlope,
            });
        }
    }
}

/// Offers the vertical lines `x = c` for `c` in the x coordinates and `{0, 1}`, counted on
/// their left (`x < c` open, `x <= c` closed) from one sort of the x coordinates.
pub(crate) fn offer_verticals(best: &mut BestLine, points: &[Point]) {
    let mut xs: Vec<f64> = points.iter().map(|p| p.x()).collect();
    // Coordinates are never NaN; total_cmp agrees with < on them (no -0.0 in a Point).
    xs.sort_by(f64::total_cmp);
    let mut cs = xs.clone();
    cs.push(0.0);
    cs.push(1.0);
    cs.sort_by(f64::total_cmp);
    cs.dedup();
    for c in cs {
        let open = xs.partition_point(|&x| x < c);
        let closed = xs.partition_point(|&x| x <= c);
        let (bottom, top) = vertical_chord(c);
        best.offer(Candidate {
            through: [bottom, top],
            counts: SideCounts { open, closed },
            kind: CandidateKind::Vertical,
        });
    }
}
