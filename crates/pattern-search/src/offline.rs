//! The off-line search; the algorithm is documented on [`OfflineSearch`].

use crate::exact::{Exact, MaxD, SCAN_MARGIN, SUM_MARGIN, reaches};
use crate::hot::HotList;
use crate::pivot::others;
use crate::table::{Line, LineTable};
use crate::{SearchError, SearchStats};
use edge_core::SideCounts;
use edge_core::discrepancy::d_enclosure_from_area;
use geom_predicates::{Point, area_left_enclosure, area_left_enclosure_with_sides};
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
///
/// # Acceptance threshold (for threshold accepting)
/// By default a replacement is made iff it lowers `D` exactly. [`set_slack`](Self::set_slack)
/// makes it accept iff `D(P') < T = D(P) + s` for a rational slack `s >= 0` instead (the rule
/// of threshold accepting, Dueck & Scheuer 1990): the same three steps decide it, against `T`
/// instead of `D(P)`. The hot lines for `T` are those with `d_P(L) + 1/N >= T` (a subset of
/// those for `D(P)`, since `T >= D(P)`); in the reference configuration every `d <= D(P) <= T`,
/// so the exact-tie shortcuts of the hot list stay valid. After an accepted step `T` becomes
/// `D(P') + s`.
#[derive(Clone, Debug)]
pub struct OfflineSearch {
    points: Vec<Point>,
    table: LineTable,
    d: Exact,
    /// The acceptance threshold `D + slack`.
    t: Exact,
    slack: BigRational,
    /// The lines that can reach `D` after one change, `(index, d.hi)`, by decreasing `d.hi`.
    cands: Vec<(u32, f64)>,
    /// A line attaining `D`.
    worst: (Point, Point, SideCounts),
    hot: HotList,
    sweep: PivotSweep,
    stats: SearchStats,
}

/// A line of the current pattern whose `d` is at or near the maximum, for moves aimed at it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NearLine {
    /// A point of the line.
    pub a: Point,
    /// Another point of the line; "left" is the left of `a -> b`.
    pub b: Point,
    /// An f64 estimate (not a decision) of `d`'s terms: `true` when `C_closed/N - A` is the
    /// larger (too many points left of or on the line), `false` when `A - C_open/N` is (too few
    /// points strictly left of it).
    pub excess: bool,
    /// An f64 estimate of `d` (the midpoint of its enclosure).
    pub d_estimate: f64,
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
        let zero = BigRational::from_integer(0.into());
        let mut s = OfflineSearch {
            points,
            table,
            d: Exact::new(zero.clone()),
            t: Exact::new(zero.clone()),
            slack: zero,
            cands: Vec::new(),
            worst: (
                Point::CORNERS[0],
                Point::CORNERS[1],
                SideCounts { open: 0, closed: 0 },
            ),
            hot: HotList::default(),
            sweep: PivotSweep::default(),
            stats: SearchStats::default(),
        };
        s.stats.full_evaluations += 1;
        s.take_scan(scan);
        Ok(s)
    }

    /// Takes the result of a scan of the new table: `D`, the worst line, the candidates, the
    /// threshold and the hot list for it.
    fn take_scan(&mut self, scan: Scan) {
        let (d, worst, cands) = scan.finish(&self.table.lines, &mut self.stats);
        self.d = d;
        self.worst = worst;
        self.cands = cands;
        self.refresh_threshold();
    }

    /// `T = D + slack` and the hot list for it: the candidates with `d.hi + 1/N >= T.lo -
    /// SUM_MARGIN` (the float sum is within `1e-15`, so a line left out has `d + 1/N < T` and cannot
    /// reach `T` after one change).
    fn refresh_threshold(&mut self) {
        self.t = Exact::new(&self.d.value + &self.slack);
        let n = self.points.len();
        let inv = 1.0 / n as f64;
        let cut = self.t.lo - SUM_MARGIN;
        let lines = &self.table.lines;
        let hot_lines = self
            .cands
            .iter()
            .filter(|&&(_, hi)| hi + inv >= cut)
            .map(|&(k, _)| (k, lines[k as usize].counts()));
        self.hot
            .rebuild(lines, hot_lines, n, &self.t, &mut self.stats);
    }

    /// Sets the acceptance slack `s >= 0` (negative values are taken as 0): from now on a
    /// replacement is made iff `D(P') < D(P) + s` exactly. O(h log h), `h` the hot lines.
    pub fn set_slack(&mut self, slack: BigRational) {
        self.slack = if slack < BigRational::from_integer(0.into()) {
            BigRational::from_integer(0.into())
        } else {
            slack
        };
        self.refresh_threshold();
    }

    /// The current acceptance slack (0 unless [`set_slack`](Self::set_slack) changed it).
    pub fn slack(&self) -> &BigRational {
        &self.slack
    }

    /// Up to `k` lines at or near the maximum `d`: first a line attaining `D` exactly, then the
    /// lines of the table with the largest `d` enclosures (some may repeat the first). For
    /// aiming moves; no decision is taken on these estimates.
    pub fn near_max_lines(&self, k: usize) -> Vec<NearLine> {
        let n = self.points.len();
        let near = |a: Point, b: Point, area: f64, c: SideCounts| {
            let x = area - c.open as f64 / n as f64;
            let y = c.closed as f64 / n as f64 - area;
            NearLine {
                a,
                b,
                excess: y >= x,
                d_estimate: x.max(y),
            }
        };
        let (a, b, c) = self.worst;
        let area = area_left_enclosure(a, b);
        let mut out = vec![near(a, b, 0.5 * (area.lo + area.hi), c)];
        for &(i, _) in self.cands.iter().take(k.saturating_sub(1)) {
            let l = &self.table.lines[i as usize];
            out.push(near(l.a, l.b, 0.5 * (l.area.lo + l.area.hi), l.counts()));
        }
        out.truncate(k.max(1));
        out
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

    /// Replaces point `i` by `q` iff that makes the edge discrepancy exactly smaller than the
    /// threshold `D + slack` (with the default slack 0: smaller than `D`); returns whether it
    /// did. See the module doc for the cost.
    ///
    /// # Panics
    /// If `i` is out of range.
    pub fn try_replace(&mut self, i: usize, q: Point) -> bool {
        let n = self.points.len();
        let r = self.points[i];
        let stats = &mut self.stats;
        stats.candidates += 1;
        let t = &self.t;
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
            let area = area_left_enclosure_with_sides(line.corner_sides);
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
        stats.accepted += 1;
        let threshold = self.t.value.clone();
        self.take_scan(scan);
        assert!(
            self.d.value < threshold,
            "bug: an accepted replacement is not below the threshold ({} >= {threshold})",
            self.d.value
        );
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

    /// The exact `D` (the maximum is among the candidates with `d.hi >= max_lo`), a line
    /// attaining it, and the candidates that can reach `D` after one change (`d.hi + 1/N >=
    /// D.lo - SUM_MARGIN`), by decreasing `d.hi`.
    #[allow(clippy::type_complexity)]
    fn finish(
        self,
        lines: &[Line],
        stats: &mut SearchStats,
    ) -> (Exact, (Point, Point, SideCounts), Vec<(u32, f64)>) {
        let mut m = MaxD::new(self.n);
        for &(k, hi) in &self.cands {
            if hi >= self.max_lo {
                let l = &lines[k as usize];
                m.consider(l.a, l.b, l.area, l.counts(), stats);
            }
        }
        let (d, worst) = m.finish_with_line(stats).expect("the table is never empty");
        let d = Exact::new(d);
        let cut = d.lo - SUM_MARGIN;
        let inv = self.inv;
        let mut cands = self.cands;
        cands.retain(|&(_, hi)| hi + inv >= cut);
        cands.sort_unstable_by(|a, b| b.1.total_cmp(&a.1));
        (d, worst, cands)
    }
}
