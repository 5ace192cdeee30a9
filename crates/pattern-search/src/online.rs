//! The on-line search; the algorithm is documented on [`OnlineSearch`].

use crate::SearchStats;
use crate::exact::{Exact, MaxD, SUM_MARGIN, reaches};
use crate::hot::HotList;
use crate::pivot::others;
use crate::table::LineTable;
use edge_core::discrepancy::d_enclosure_from_area;
use geom_predicates::{Point, area_left_enclosure_with_sides};
use num_rational::BigRational;
use primal_sweep::PivotSweep;
use std::ops::ControlFlow;

/// An on-line search in progress: the pattern grown so far and its line table. The search grows
/// the pattern one point at a time, each time adding the best of a set of random candidates.
///
/// # Procedure (the paper, section 6, made explicit)
/// "Given a pattern of N points, this method generates MN random points and then selects the
/// one which causes the smallest increase in discrepancy" (after Mitchell's best-candidate
/// algorithm, SIGGRAPH 1991). Read literally: when the pattern has `k` points, `M k` uniform
/// candidates are drawn (`M` for the first point, which has `k = 0`), and the candidate `q` with
/// the least exact `D(P ∪ {q})` is added, the first one drawn among equal values. The smallest
/// increase and the least new value are the same choice, `D(P)` being fixed. `M` is
/// [`OnlineParams::candidates_per_point`](crate::OnlineParams::candidates_per_point); the paper
/// does not give its value.
///
/// # Exact early rejection
/// Going from `k` to `k + 1` points changes every line's `C / N`: with one more point counted
/// or not, `|C'/(k+1) - C/k| <= 1/(k+1)`, so `|d_{P+q}(L) - d_P(L)| <= 1/(k+1)` for every line.
/// Let `T` be the least `D(P ∪ {q})` among the candidates so far. A candidate can only win if
/// every line stays below `T`; the lines of `P` that can reach `T` are the hot ones,
/// `d_P(L) + 1/(k+1) >= T`. Per candidate:
/// 1. the hot lines with `q`'s side added (one orientation each), move-to-front order; reject
///    at the first with `d >= T`;
/// 2. one sweep around `q` against `P` (O(k log k)); reject at the first line through `q` with
///    `d >= T`;
/// 3. otherwise `D(P ∪ {q}) < T`: evaluate it exactly, make `q` the best and `T` its value,
///    and rebuild the hot list for the lower `T` (a lower threshold makes more lines hot).
///
/// The evaluation needs only the *warm* lines, `d_P(L) + 1/(k+1) >= D(P) - 1/(k+1)`: every
/// `D(P ∪ {q})` is at least `D(P) - 1/(k+1)`, so no other line can attain it. They are found,
/// sorted by decreasing `d_P`, in the same O(k^2) pass that inserts the previous winner, and
/// an evaluation scans them only until `d_P + 1/(k+1)` falls below the maximum so far; every
/// hot list is a prefix of them.
///
/// The first candidate of a step is evaluated in full (`T` is infinite). After the last
/// candidate the winner is inserted into the table in O(k^2), the only O(k^2) pass per step.
/// Every comparison with `T` is exact.
#[derive(Clone, Debug)]
pub struct OnlineSearch {
    points: Vec<Point>,
    table: LineTable,
    d: Option<BigRational>,
    hot: HotList,
    /// The lines that can matter in this step, `(index, d_P.hi)` by decreasing `d_P.hi`: those
    /// not proven to have `d_P + 1/(k+1) < D(P) - 1/(k+1)`, a lower bound of every
    /// `D(P ∪ {q})`. For the empty pattern, all lines with `d_P.hi = +inf`.
    warm: Vec<(u32, f64)>,
    sweep: PivotSweep,
    stats: SearchStats,
}

impl Default for OnlineSearch {
    fn default() -> Self {
        OnlineSearch::new()
    }
}

impl OnlineSearch {
    /// An empty pattern.
    pub fn new() -> OnlineSearch {
        let table = LineTable::build(&[]);
        OnlineSearch {
            warm: (0..table.lines.len() as u32)
                .map(|i| (i, f64::INFINITY))
                .collect(),
            points: Vec::new(),
            table,
            d: None,
            hot: HotList::default(),
            sweep: PivotSweep::default(),
            stats: SearchStats::default(),
        }
    }

    /// The pattern so far.
    pub fn points(&self) -> &[Point] {
        &self.points
    }

    /// The exact edge discrepancy of the pattern so far (`None` while it is empty).
    pub fn discrepancy(&self) -> Option<&BigRational> {
        self.d.as_ref()
    }

    /// What the search has done so far.
    pub fn stats(&self) -> SearchStats {
        self.stats
    }

    /// Adds the candidate `q` with the exact least `D(P ∪ {q})`, the first among equals, and
    /// returns its index in `candidates`; `None` (and no change) if there are no candidates.
    ///
    /// # Panics
    /// If the pattern would reach `u32::MAX` points.
    pub fn add_best(&mut self, candidates: &[Point]) -> Option<usize> {
        let k = self.points.len();
        assert!(k + 1 < u32::MAX as usize, "pattern too large");
        let n1 = k + 1;
        let mut best: Option<(usize, Exact)> = None;
        for (ci, &q) in candidates.iter().enumerate() {
            self.stats.candidates += 1;
            if let Some((_, t)) = &best
                && self.rejects(q, t)
            {
                continue;
            }
            let d = self.evaluate(q);
            if let Some((_, t)) = &best {
                assert!(d < t.value, "bug: a surviving candidate is not better");
            }
            let t = Exact::new(d);
            self.rebuild_hot(q, &t);
            best = Some((ci, t));
        }
        let (ci, t) = best?;
        self.points.push(candidates[ci]);
        // The next step's warm lines, in the same pass: with k' = k + 1 points and
        // inv = 1/(k'+1), keep the lines not proven to have d + 2 inv < D(P') = t.
        let inv2 = 2.0 / (n1 + 1) as f64;
        let warm = &mut self.warm;
        warm.clear();
        self.table.insert_last(&self.points, |i, l| {
            let e = d_enclosure_from_area(l.area, l.counts(), n1);
            if e.hi + inv2 + SUM_MARGIN >= t.lo {
                warm.push((i, e.hi));
            }
        });
        warm.sort_unstable_by(|a, b| b.1.total_cmp(&a.1));
        self.stats.accepted += 1;
        self.d = Some(t.value);
        debug_assert_eq!(self.points.len(), n1);
        Some(ci)
    }

    /// Whether `q` provably does not beat `t` (steps 1 and 2 of the module doc).
    fn rejects(&mut self, q: Point, t: &Exact) -> bool {
        let n1 = self.points.len() + 1;
        let stats = &mut self.stats;
        if self.hot.rejects(
            &self.table.lines,
            |l| l.counts_with(Some(q), None),
            n1,
            t,
            stats,
        ) {
            stats.rejected_by_hot_line += 1;
            return true;
        }
        stats.pivot_sweeps += 1;
        let r = self.sweep.run(q, 1, others(&self.points, None), |line| {
            let [a, b] = line.through;
            let area = area_left_enclosure_with_sides(line.corner_sides);
            if reaches(a, b, area, line.counts, n1, t, stats) {
                ControlFlow::Break(())
            } else {
                ControlFlow::Continue(())
            }
        });
        if r.is_break() {
            stats.rejected_by_pivot_line += 1;
        }
        r.is_break()
    }

    /// The exact `D(P ∪ {q})`: every line through `q`, then the warm lines with `q`'s side
    /// added, by decreasing `d_P`, until `d_P + 1/(k+1)` is provably below the maximum so far
    /// (no later line, and no line that is not warm, can reach it). O(k log k + w), `w` the
    /// warm lines scanned; at most O(k^2).
    fn evaluate(&mut self, q: Point) -> BigRational {
        let n1 = self.points.len() + 1;
        let inv = 1.0 / n1 as f64;
        let stats = &mut self.stats;
        stats.full_evaluations += 1;
        let mut m = MaxD::new(n1);
        let _ = self
            .sweep
            .run::<()>(q, 1, others(&self.points, None), |line| {
                let [a, b] = line.through;
                m.consider(
                    a,
                    b,
                    area_left_enclosure_with_sides(line.corner_sides),
                    line.counts,
                    stats,
                );
                ControlFlow::Continue(())
            });
        for &(i, hi) in &self.warm {
            if hi + inv + SUM_MARGIN < m.lo() {
                break;
            }
            let l = &self.table.lines[i as usize];
            m.consider(l.a, l.b, l.area, l.counts_with(Some(q), None), stats);
        }
        m.finish(stats).expect("there is always a line")
    }

    /// The lines of `P` that can reach `t` with one more point, `d_P + 1/(k+1) >= t` (left out
    /// only when the enclosure proves `<`), with `best` (whose `D(P ∪ {best})` is `t`) as the
    /// reference point. A lower `t` makes more lines hot, so the list is rebuilt whenever `t`
    /// falls; the hot lines are a prefix of the warm list: O(h log h).
    fn rebuild_hot(&mut self, best: Point, t: &Exact) {
        let n1 = self.points.len() + 1;
        let inv = 1.0 / n1 as f64;
        // `e.hi + inv` is below 2, so its rounding error is below 1e-15: `SUM_MARGIN` covers it.
        let cut = t.lo - SUM_MARGIN;
        let lines = &self.table.lines;
        let hot = self
            .warm
            .iter()
            .take_while(|&&(_, hi)| hi + inv >= cut)
            .map(|&(i, _)| (i, lines[i as usize].counts_with(Some(best), None)));
        self.hot.rebuild(lines, hot, n1, t, &mut self.stats);
    }

    /// The pattern, its exact `D` (`None` if empty) and the statistics.
    pub fn into_parts(self) -> (Vec<Point>, Option<BigRational>, SearchStats) {
        (self.points, self.d, self.stats)
    }

    #[cfg(test)]
    pub(crate) fn check(&self) {
        self.table.check_counts(&self.points);
    }
}
