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

use crate::arrangement::{Arrangement, KIND_MULTI, KIND_SIMPLE, SPECIAL_AT_VERTEX};
use edge_core::{BestLine, Candidate, CandidateKind, EdgeDiscrepancy, EngineError, SideCounts};
use geom_predicates::{Point, vertical_chord};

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
        if self.n_points == 0 {
            return Err(EngineError::EmptyInput);
        }
        let mut best = BestLine::new(self.n_points);
        self.offer_vertices(&mut best);
        self.offer_special_slopes(&mut best);
        let points = self.points();
        offer_verticals(&mut best, &points);
        best.offer_corner_pairs(&points);
        best.into_result()
    }

    /// The data points, each repeated by its multiplicity, in line order.
    pub fn points(&self) -> Vec<Point> {
        let mut out = Vec::with_capacity(self.n_points);
        for (l, rec) in self.lines.iter().enumerate() {
            out.extend(std::iter::repeat_n(self.line_pts[l], rec.mult as usize));
        }
        out
    }

    #[inline]
    fn mult(&self, l: u32) -> u32 {
        self.lines[l as usize].mult
    }

    /// Offers the primal line through the points of lines `a` and `b` with the counts above it.
    #[inline]
    fn offer_line_pair(&self, best: &mut BestLine, a: u32, b: u32, open: u32, closed: u32) {
        let (ma, mb) = (self.mult(a), self.mult(b));
        let kind = if ma > 0 && mb > 0 {
            CandidateKind::PointPair
        } else if ma > 0 || mb > 0 {
            CandidateKind::PointCorner
        } else {
            // Two corners: among the lines offered by `offer_corner_pairs`.
            return;
        };
        let (pa, pb) = (self.pt(a), self.pt(b));
        let through = if pa.x() < pb.x() { [pa, pb] } else { [pb, pa] };
        best.offer(Candidate {
            through,
            counts: SideCounts {
                open: open as usize,
                closed: closed as usize,
            },
            kind,
        });
    }

    fn offer_vertices(&self, best: &mut BestLine) {
        // The face above a simple vertex and its level are two dependent loads at random
        // places; gathering them for a batch of vertices in tight loops lets the misses overlap
        // instead of waiting behind each candidate's evaluation.
        const BATCH: usize = 256;
        let mut faces = [0u32; BATCH];
        let mut levels = [0u32; BATCH];
        for chunk in self.verts.chunks(BATCH) {
            for (slot, rec) in faces.iter_mut().zip(chunk) {
                if rec.kind() == KIND_SIMPLE {
                    *slot = self.he[rec.out as usize].face;
                }
            }
            for ((slot, rec), &f) in levels.iter_mut().zip(chunk).zip(&faces) {
                if rec.kind() == KIND_SIMPLE {
                    *slot = self.faces[f as usize].level;
                }
            }
            for (i, rec) in chunk.iter().enumerate() {
                match rec.kind() {
                    KIND_SIMPLE => {
                        let (a, b) = (self.he[rec.out as usize].line, rec.line());
                        let open = levels[i];
                        let closed = open + self.mult(a) + self.mult(b);
                        self.offer_line_pair(best, a, b, open, closed);
                    }
                    KIND_MULTI => self.offer_multi_vertex(best, rec.out),
                    _ => {}
                }
            }
        }
    }

    /// A vertex on three or more lines: turn around it for the least and greatest levels and
    /// for two lines to name its primal line (two data lines if there are).
    fn offer_multi_vertex(&self, best: &mut BestLine, start: u32) {
        let (mut lo, mut hi) = (u32::MAX, 0);
        let (mut data, mut boundary) = ([u32::MAX; 2], u32::MAX);
        let mut g = start;
        loop {
            let e = self.he[g as usize];
            let level = self.faces[e.face as usize].level;
            lo = lo.min(level);
            hi = hi.max(level);
            if g & 1 == 0 {
                if self.mult(e.line) > 0 {
                    if data[0] == u32::MAX {
                        data[0] = e.line;
                    } else if data[1] == u32::MAX {
                        data[1] = e.line;
                    }
                } else {
                    boundary = e.line;
                }
            }
            g = self.he[(g ^ 1) as usize].next;
            if g == start {
                break;
            }
        }
        let other = if data[1] != u32::MAX {
            data[1]
        } else {
            boundary
        };
        if data[0] != u32::MAX && other != u32::MAX {
            self.offer_line_pair(best, data[0], other, lo, hi);
        }
    }

    fn offer_special_slopes(&self, best: &mut BestLine) {
        for s in &self.specials {
            if s.edge == SPECIAL_AT_VERTEX {
                continue;
            }
            // The even half-edge of the edge runs rightward: its face is the one above.
            let above = self.he[2 * s.edge as usize].face;
            let open = self.faces[above as usize].level;
            let closed = open + self.mult(s.line);
            best.offer(Candidate {
                through: [s.a, s.b],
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
