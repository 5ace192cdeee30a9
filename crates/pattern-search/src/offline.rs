//! The off-line search; the algorithm is documented on [`OfflineSearch`].

use crate::exact::{Exact, MaxD, SCAN_MARGIN, SUM_MARGIN, reaches};
use crate::hot::HotList;
use crate::pivot::others;
use crate::table::{Line, LineTable};
use crate::{SearchError, SearchStats};
use edge_core::discrepancy::d_enclosure_from_area;
use geom_predicates::{Point, area_left_enclosure_with_sides};
use num_rational::BigRational;
use primal_sweep::PivotSweep;
use std::ops::ControlFlow;

/// An off-line search in progress: a pattern, its exact `D` and its line table. The search
/// starts from `N` random points and replaces a random point by a random point whenever that
/// lowers the edge discrepancy.
///
/// # Procedure (the paper, section 6, made explicit)
/// The start is `N` uniform points (draws `1 .. 2N` of the stream; the same points as
/// `sampling_patterns::uniform(N, seed)`). Each of the `iterations` steps draws an index `i`
/// uniformly in `0..N`, then a uniform point `q` (x, then y), and replaces `P[i]` by `q` iff
/// `D(P - P[i] + q) < D(P)` exactly. So the trace of `D` is strictly decreasing.
///
/// # Exact early rejection
/// With `r = P[i]` and `P' = P - r + q`, every line keeps `N` and its counts move by at most one,
/// so `d_P'(L) <= d_P(L) + 1/N`. Only the *hot* lines, those with `d_P(L) + 1/N >= D(P)` (decided
/// conservatively in f64: a line is left out only when the enclosure proves it cold), can reach
/// `D(P)` on `P'`. A trial:
/// 1. tests the hot lines with their counts moved by the sides of `q` and `r` (two orientations
///    each), in a move-to-front order, and rejects at the first with `d_P'(L) >= D(P)`;
/// 2. runs one radial sweep around `q` against `P - r` (O(N log N)) and rejects at the first
///    line through `q` with `d_P'(L) >= D(P)`;
/// 3. otherwise accepts: no candidate line of `P'` reaches `D(P)` (the cold lines cannot, the hot
///    ones and those through `q` were tested), so `D(P') < D(P)`. The table is updated in
///    O(N^2); the same pass finds `D(P')`, its exact maximum, and the hot lines for it (O(L)
///    plus sorting the hot lines).
///
/// Every comparison with `D(P)` is exact (enclosure, then rationals on overlap).
#[derive(Clone, Debug)]
pub struct OfflineSearch {
    points: Vec<Point>,
    table: LineTable,
    d: Exact,
    hot: HotList,
    sweep: PivotSweep,
    stats: SearchStats,
}

impl OfflineSearch {
    /// Starts from a pattern: builds its line table with one sweep per point, O(N^2 log N).
    ///
    /// # Errors
    /// [`SearchError::EmptyPattern`] for no points.
    pub fn new(points: Vec<Point>) -> Result<OfflineSearch, SearchError> {
        if points.is_empty() {
            return Err(SearchError::EmptyPattern);
        }
        if points.len() >= u32::MAX as usize {
            return Err(SearchError::TooManyPoints);
        }
        let table = LineTable::build(&points);
        let n = points.len();
        let mut scan = Scan::new(n);
        for (k, l) in table.lines.iter().enumerate() {
            scan.visit(k as u32, l);
        }
        let mut s = OfflineSearch {
            points,
            table,
            d: Exact::new(BigRational::from_integer(0.into())),
            hot: HotList::default(),
            sweep: PivotSweep::default(),
            stats: SearchStats::default(),
        };
        s.stats.full_evaluations += 1;
        s.d = scan.finish(&s.table.lines, &mut s.hot, &mut s.stats);
        Ok(s)
    }

    /// The current pattern.
    pub fn points(&self) -> &[Point] {
        &self.points
    }

    /// The exact edge discrepancy of the current pattern.
    pub fn discrepancy(&self) -> &BigRational {
        &self.d.value
    }

    /// What the search has done so far.
    pub fn stats(&self) -> SearchStats {
        self.stats
    }

    /// The number of hot lines (those that can still reach `D` after one replacement).
    pub fn hot_lines(&self) -> usize {
        self.hot.len()
    }

    /// The number of lines in the table.
    pub fn table_lines(&self) -> usize {
        self.table.lines.len()
    }

    /// Replaces point `i` by `q` iff that makes the edge discrepancy exactly smaller; returns
    /// whether it did. See the module doc for the cost.
    ///
    /// # Panics
    /// If `i` is out of range.
    pub fn try_replace(&mut self, i: usize, q: Point) -> bool {
        let n = self.points.len();
        let r = self.points[i];
        let stats = &mut self.stats;
        stats.candidates += 1;
        let t = &self.d;
        if self.hot.rejects(
            &self.table.lines,
            |l| l.counts_with(Some(q), Some(r)),
            n,
            t,
            stats,
        ) {
            stats.rejected_by_hot_line += 1;
            return false;
        }
        stats.pivot_sweeps += 1;
        let through_q = self.sweep.run(q, 1, others(&self.points, Some(i)), |line| {
            let [a, b] = line.through;
            let area = area_left_enclosure_with_sides(a, b, line.corner_sides);
            if reaches(a, b, area, line.counts, n, t, stats) {
                ControlFlow::Break(())
            } else {
                ControlFlow::Continue(())
            }
        });
        if through_q.is_break() {
            stats.rejected_by_pivot_line += 1;
            return false;
        }
        self.points[i] = q;
        let mut scan = Scan::new(n);
        self.table
            .replace(&self.points, i, r, |k, l| scan.visit(k, l));
        stats.full_evaluations += 1;
        let d = scan.finish(&self.table.lines, &mut self.hot, stats);
        assert!(
            d.value < self.d.value,
            "bug: an accepted replacement did not lower D ({} >= {})",
            d.value,
            self.d.value
        );
        stats.accepted += 1;
        self.d = d;
        true
    }

    /// The pattern, its exact `D` and the statistics.
    pub fn into_parts(self) -> (Vec<Point>, BigRational, SearchStats) {
        (self.points, self.d.value, self.stats)
    }

    #[cfg(test)]
    pub(crate) fn check(&self) {
        self.table.check_counts(&self.points);
    }
}

/// One pass over the table after a change: the exact maximum `D` and the hot lines for it.
///
/// While scanning, `max_lo` is the largest lower end of a `d` enclosure so far, a lower bound
/// of the new `D`. A line is kept as a candidate when `d.hi + 1/N + SCAN_MARGIN >= max_lo` at its
/// turn; `max_lo` only grows, so every line that can be the maximum or hot for the final `D`
/// is kept (a dropped line has `d + 1/N < D - 1.9e-14`, the float sums being within `1e-15`).
struct Scan {
    n: usize,
    inv: f64,
    max_lo: f64,
    cands: Vec<(u32, f64)>,
}

impl Scan {
    fn new(n: usize) -> Scan {
        Scan {
            n,
            inv: 1.0 / n as f64,
            max_lo: f64::NEG_INFINITY,
            cands: Vec::new(),
        }
    }

    #[inline]
    fn visit(&mut self, k: u32, l: &Line) {
        let e = d_enclosure_from_area(l.area, l.counts(), self.n);
        if e.lo > self.max_lo {
            self.max_lo = e.lo;
        }
        if e.hi + self.inv + SCAN_MARGIN >= self.max_lo {
            self.cands.push((k, e.hi));
        }
    }

    /// The exact `D` (the maximum is among the candidates with `d.hi >= max_lo`) and the hot
    /// list for it: the candidates with `d.hi + 1/N >= D.lo - SUM_MARGIN`.
    fn finish(self, lines: &[Line], hot: &mut HotList, stats: &mut SearchStats) -> Exact {
        let mut m = MaxD::new(self.n);
        for &(k, hi) in &self.cands {
            if hi >= self.max_lo {
                let l = &lines[k as usize];
                m.consider(l.a, l.b, l.area, l.counts(), stats);
            }
        }
        let d = Exact::new(m.finish(stats).expect("the table is never empty"));
        let cut = d.lo - SUM_MARGIN;
        let inv = self.inv;
        let hot_lines = self
            .cands
            .iter()
            .filter(|&&(_, hi)| hi + inv >= cut)
            .map(|&(k, _)| (k, lines[k as usize].counts()));
        hot.rebuild(lines, hot_lines, self.n, &d, stats);
        d
    }
}
