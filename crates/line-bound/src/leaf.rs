//! Exact evaluation of the candidate lines of a leaf cell.
//!
//! A leaf holds its undecided distinct points `S` (frame coordinates, with weights) and the
//! weight `below` of the points proven strictly below its lowest line. The candidate lines of
//! the notes (section 2) that can lie in the cell all pass through a point of `S` (module doc of
//! [`crate`]): for each point `p` of `S`, a radial sweep about `p` over the other points of `S`
//! ([`PivotSweep`], which adds the four corners, `p`'s special-slope chord ends and its vertical)
//! visits every line through `p` and another point of `S`, a corner or a chord end, with its
//! exact counts over `S`. A line lies in the closed cell or not by an exact test
//! ([`Cell::contains_line`]); only then are its counts `below` + the counts over `S` (points
//! outside `S` are strictly below or strictly above every line of the cell). The steep family
//! also takes the vertical lines `x = p_x` (`u = v` in its frame). Lines through two corners are
//! offered once for the whole search. A line through two points of `S` is visited from each;
//! only the visit from the first (by index) is offered.
//!
//! Cost: `O(k^2 log k)` for `k` points, with one exact membership test (four orientations) per
//! line.

use crate::cell::{Cell, Family, UV_ERROR, line_uv};
use crate::search::Tracker;
use edge_core::{CandidateKind, SideCounts};
use geom_predicates::Enclosure;
use geom_predicates::Point;
use geom_predicates::area_uv::area_below_uv_enclosure;
use primal_sweep::PivotSweep;
use std::ops::ControlFlow;

/// Reusable buffers of the leaf evaluation.
#[derive(Debug, Default)]
pub struct Leaf {
    pts: Vec<(Point, u32)>,
    heights: Vec<f64>,
    sweep: PivotSweep,
}

impl Leaf {
    /// Evaluates every candidate line in `cell` through the `points` `(x, y, weight)` (frame
    /// coordinates, all undecided in the cell), with `below` the weight proven below it, and
    /// offers those in the cell to `tracker`.
    pub fn evaluate(
        &mut self,
        cell: &Cell,
        points: impl Iterator<Item = (f64, f64, u32)>,
        below: u64,
        tracker: &mut Tracker,
    ) {
        self.pts.clear();
        let mut total = 0u64;
        for (x, y, w) in points {
            let p = Point::new(x, y).expect("frame points lie in the square");
            self.pts.push((p, w));
            total += u64::from(w);
        }
        let pts = &self.pts;
        for (i, &(p, w)) in pts.iter().enumerate() {
            let others = pts
                .iter()
                .enumerate()
                .filter(|&(j, _)| j != i)
                .map(|(j, &(q, m))| (q, m, j as u32));
            let _ = self.sweep.run::<()>(p, w, others, |line| {
                let [a, b] = line.through;
                if a.x() == b.x() {
                    // Vertical in the frame: a line of the other family.
                    return ControlFlow::Continue(());
                }
                let mut tags = line.items.iter().filter_map(|it| it.payload().tag());
                if tags.any(|t| (t as usize) < i) {
                    return ControlFlow::Continue(());
                }
                tracker.stats.leaf_lines += 1;
                let (l, r, left_is_below) = if a.x() < b.x() {
                    (a, b, false)
                } else {
                    (b, a, true)
                };
                if !cell.contains_line(l, r) {
                    return ControlFlow::Continue(());
                }
                let c = line.counts;
                let (open, closed) = if left_is_below {
                    (c.open as u64, c.closed as u64)
                } else {
                    (total - c.closed as u64, total - c.open as u64)
                };
                offer_below(
                    cell.family,
                    l,
                    r,
                    below + open,
                    below + closed,
                    line.kind,
                    tracker,
                );
                ControlFlow::Continue(())
            });
        }
        if cell.family == Family::Steep {
            // x = c in the original, y' = c in the frame: u = v = c.
            self.heights.clear();
            self.heights.extend(pts.iter().map(|(p, _)| p.y()));
            self.heights.sort_by(f64::total_cmp);
            self.heights.dedup();
            for &c in &self.heights {
                if !(cell.u[0] <= c && c <= cell.u[1] && cell.v[0] <= c && c <= cell.v[1]) {
                    continue;
                }
                tracker.stats.leaf_lines += 1;
                let (mut open, mut on) = (0u64, 0u64);
                for &(p, w) in pts {
                    open += u64::from(p.y() < c) * u64::from(w);
                    on += u64::from(p.y() == c) * u64::from(w);
                }
                let l = Point::new(0.0, c).expect("c is a coordinate");
                let r = Point::new(1.0, c).expect("c is a coordinate");
                offer_below(
                    cell.family,
                    l,
                    r,
                    below + open,
                    below + open + on,
                    CandidateKind::Vertical,
                    tracker,
                );
            }
        }
    }
}

/// Offers the line through the frame points `l`, `r` (`l.x < r.x`) with `open` points strictly
/// below it and `closed` on or below it, as a line of the original square: for the shallow
/// family the region below is the left of `r -> l`; for the steep family the reflection turns
/// it into the left of `R(l) -> R(r)` (a reflection reverses orientation).
fn offer_below(
    family: Family,
    l: Point,
    r: Point,
    open: u64,
    closed: u64,
    kind: CandidateKind,
    tracker: &mut Tracker,
) {
    let through = match family {
        Family::Shallow => [r, l],
        Family::Steep => [family.frame(l), family.frame(r)],
    };
    let counts = SideCounts {
        open: open as usize,
        closed: closed as usize,
    };
    // The area below in the frame is the area of the counted side (a reflection keeps areas).
    // u, v are within UV_ERROR, clamped into [-1, 2] where the exact ones lie (the line is in
    // a cell), and A moves by at most max(|du|, |dv|) (its partial derivatives are at most
    // 1/2 each), so widening by UV_ERROR keeps a proven enclosure.
    match line_uv(l, r) {
        Some((u, v)) => {
            let a = area_below_uv_enclosure(u.clamp(-1.0, 2.0), v.clamp(-1.0, 2.0));
            let area = Enclosure {
                lo: a.lo - UV_ERROR,
                hi: a.hi + UV_ERROR,
            };
            tracker.offer_with_area(through, counts, kind, area);
        }
        None => tracker.offer(through, counts, kind),
    }
}
