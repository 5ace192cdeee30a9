//! Threshold accepting (a deterministic-threshold form of simulated annealing; Dueck & Scheuer,
//! *J. Comput. Phys.* 90, 1990) over single-point moves, with the exact incremental evaluation
//! of [`OfflineSearch`] in the loop.
//!
//! # The search
//! From a start pattern `P` (any pattern: a structured start such as jittered or Halton points
//! does better than uniform ones), each of `iterations` steps proposes moving one point to `q`
//! and makes the move iff `D(P') < D(P) + s` exactly, for the current slack `s`. So a move may
//! raise `D` by less than `s`; the best pattern seen is kept and returned.
//!
//! **Moves.** With probability `aimed_fraction` the move is aimed at a line at or near the
//! maximum ([`OfflineSearch::near_max_lines`]: the worst line with probability 1/2, else one of
//! the `near_lines` lines with the largest `d`): if the line has too many points on its counted
//! side (`C_closed/N - A` is the larger term), one of the three points on that side (or on the
//! line) nearest to it is moved across it, to distance `u * step` beyond it (`u` uniform in
//! `(0, 1)`); if it has too few (`A - C_open/N`), one of the three nearest points on the other
//! side is moved in. Otherwise the move is local: a uniform index and a displacement
//! `step * (u1 - u2)` in each coordinate (triangular on `(-step, step)`). Every new point is
//! rounded to the grid of multiples of `2^-grid_bits` and clamped to `[0, 1]`, so coordinates stay
//! exact and short; a move that rounds back to the same point is skipped (it counts as an
//! iteration). The f64 geometry only *proposes* moves; acceptance is decided exactly.
//!
//! **Schedule.** The iterations are cut into `stages` equal stages; in stage `k` of `K`
//! (`k = 0 .. K-1`) the slack is `slack_start (K-1-k)/(K-1) / N` (linear down to 0: the last stage
//! is a strict descent) and the step is `step_start (step_end/step_start)^(k/(K-1)) / sqrt(N)`
//! (geometric). With `reset_to_best`, each stage starts from the best pattern so far.
//!
//! **Exactness.** The slack is an exact dyadic rational (the f64 value above, converted
//! exactly), every acceptance is [`OfflineSearch::try_replace`]'s exact test against
//! `D + s`, the tracked `D` is the table's exact maximum, and the returned best pattern is
//! re-evaluated from scratch by [`primal_sweep::sweep`] (asserted equal).
//!
//! **Cost.** As for the off-line search: a rejected move costs a few hot-line tests or one
//! O(N log N) pivot sweep; an accepted one O(N^2) (one pass over the line table). An aimed move
//! adds an O(N) scan for the nearest points. Threshold accepting accepts many more moves than a
//! strict descent, so its iterations cost more on average.
//!
//! ```
//! use record_search::{AnnealParams, anneal};
//! let start = sampling_patterns::jittered(4, 1).unwrap();
//! let params = AnnealParams { iterations: 2_000, seed: 3, ..AnnealParams::default() };
//! let r = anneal(start, &params).unwrap();
//! assert_eq!(r.points.len(), 16);
//! assert!(r.discrepancy.certificate.value <= r.start);
//! assert_eq!(r.budget.iterations, 2_000);
//! ```

use edge_core::EdgeDiscrepancy;
use geom_predicates::Point;
use geom_predicates::exact::rational;
use num_rational::BigRational;
use pattern_search::OfflineSearch;
use pattern_search::rng::SearchRng;
use pattern_search::{SearchError, SearchStats, TraceStep};
use std::time::Instant;

/// Parameters of [`anneal`]; see the module doc for their meaning.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AnnealParams {
    /// Moves proposed.
    pub iterations: u64,
    /// Seed of the moves.
    pub seed: u64,
    /// Stages of the schedule (at least 1; with 1 the search is a strict descent).
    pub stages: u32,
    /// The first stage's slack, in units of `1/N` (non-negative).
    pub slack_start: f64,
    /// The first stage's step, in units of `1/sqrt(N)` (positive).
    pub step_start: f64,
    /// The last stage's step, in units of `1/sqrt(N)` (positive).
    pub step_end: f64,
    /// The fraction of moves aimed at near-maximum lines, in `[0, 1]`.
    pub aimed_fraction: f64,
    /// How many near-maximum lines the aimed moves choose from (at least 1).
    pub near_lines: usize,
    /// New coordinates are multiples of `2^-grid_bits` (1 to 52).
    pub grid_bits: u32,
    /// Start every stage from the best pattern so far.
    pub reset_to_best: bool,
}

impl Default for AnnealParams {
    /// 10^5 iterations, seed 1, 20 stages, slack from `0.5/N`, steps from `0.5/sqrt(N)` to
    /// `0.02/sqrt(N)`, half the moves aimed at the 8 lines nearest the maximum, a `2^-20` grid,
    /// stages starting from the best pattern.
    fn default() -> Self {
        AnnealParams {
            iterations: 100_000,
            seed: 1,
            stages: 20,
            slack_start: 0.5,
            step_start: 0.5,
            step_end: 0.02,
            aimed_fraction: 0.5,
            near_lines: 8,
            grid_bits: 20,
            reset_to_best: true,
        }
    }
}

/// What a search spent.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Budget {
    /// Moves proposed.
    pub iterations: u64,
    /// Moves made.
    pub accepted: u64,
    /// Exact evaluations of a whole pattern (table builds and accepted moves' passes).
    pub evaluations: u64,
    /// Wall time in seconds (not reproducible; everything else is).
    pub seconds: f64,
}

/// The outcome of [`anneal`] (and, with its own counters `S`, of
/// [`bound_anneal`](crate::bound_anneal::bound_anneal)).
#[derive(Clone, Debug, PartialEq)]
pub struct AnnealResult<S = SearchStats> {
    /// The best pattern seen.
    pub points: Vec<Point>,
    /// Its edge discrepancy from scratch (by the search's exact engine), with the certificate.
    pub discrepancy: EdgeDiscrepancy,
    /// The start pattern's exact discrepancy.
    pub start: BigRational,
    /// Each improvement of the best: the iteration (0 for the start) and the exact `D`.
    pub trace: Vec<TraceStep>,
    /// The search's counters: for [`anneal`], those of the underlying off-line searches,
    /// summed.
    pub stats: S,
    /// The budget used (for `bound_anneal`, `evaluations` counts full engine runs: the start,
    /// the accepted moves and the final check).
    pub budget: Budget,
}

/// The threshold-accepting schedule that [`anneal`] and
/// [`bound_anneal`](crate::bound_anneal::bound_anneal) share (module doc): its parameters,
/// checked in one place, and the stage, slack and step of each iteration.
pub(crate) struct Schedule {
    pub stages: u32,
    pub slack_start: f64,
    pub step_start: f64,
    pub step_end: f64,
    pub aimed_fraction: f64,
    pub grid_bits: u32,
}

impl Schedule {
    pub(crate) fn check(&self) -> Result<(), SearchError> {
        let bad = |what| Err(SearchError::InvalidParameter(what));
        if self.stages == 0 {
            return bad("stages must be at least 1");
        }
        if !(self.slack_start >= 0.0 && self.slack_start.is_finite()) {
            return bad("slack_start must be a finite number >= 0");
        }
        let positive = |v: f64| v > 0.0 && v.is_finite();
        if !(positive(self.step_start) && positive(self.step_end)) {
            return bad("step_start and step_end must be finite and > 0");
        }
        if !(0.0..=1.0).contains(&self.aimed_fraction) {
            return bad("aimed_fraction must be in [0, 1]");
        }
        if !(1..=52).contains(&self.grid_bits) {
            return bad("grid_bits must be in 1..=52");
        }
        Ok(())
    }

    /// The stage (from 0) of iteration `it` (from 1) of `iterations`: equal stages.
    pub(crate) fn stage(&self, it: u64, iterations: u64) -> u64 {
        ((it - 1) as u128 * u128::from(self.stages) / u128::from(iterations)) as u64
    }

    /// The slack and the step of stage `s` for `n` points: the slack falls linearly from
    /// `slack_start / n` to 0 (the last stage a strict descent), the step geometrically from
    /// `step_start / sqrt(n)` to `step_end / sqrt(n)`.
    pub(crate) fn slack_and_step(&self, s: u64, n: usize) -> (f64, f64) {
        let frac = if self.stages == 1 {
            1.0
        } else {
            s as f64 / f64::from(self.stages - 1)
        };
        let n = n as f64;
        let slack = self.slack_start * (1.0 - frac) / n;
        let step = self.step_start * (self.step_end / self.step_start).powf(frac) / n.sqrt();
        (slack, step)
    }

    /// The snapping of a coordinate to the grid of multiples of `2^-grid_bits` in `[0, 1]`.
    pub(crate) fn snap(&self) -> impl Fn(f64) -> f64 + use<> {
        grid_snap(self.grid_bits)
    }
}

/// The snapping of a coordinate to the grid of multiples of `2^-grid_bits` in `[0, 1]`
/// (`grid_bits` in 1 to 52), shared by every search that moves points.
pub(crate) fn grid_snap(grid_bits: u32) -> impl Fn(f64) -> f64 {
    let scale = (1u64 << grid_bits) as f64;
    move |v: f64| ((v * scale).round() / scale).clamp(0.0, 1.0)
}

impl From<&AnnealParams> for Schedule {
    fn from(p: &AnnealParams) -> Schedule {
        Schedule {
            stages: p.stages,
            slack_start: p.slack_start,
            step_start: p.step_start,
            step_end: p.step_end,
            aimed_fraction: p.aimed_fraction,
            grid_bits: p.grid_bits,
        }
    }
}

fn check(params: &AnnealParams) -> Result<(), SearchError> {
    Schedule::from(params).check()?;
    if params.near_lines == 0 {
        return Err(SearchError::InvalidParameter(
            "near_lines must be at least 1",
        ));
    }
    Ok(())
}

fn add_stats(a: &mut SearchStats, b: SearchStats) {
    a.candidates += b.candidates;
    a.rejected_by_hot_line += b.rejected_by_hot_line;
    a.rejected_by_pivot_line += b.rejected_by_pivot_line;
    a.hot_line_tests += b.hot_line_tests;
    a.pivot_sweeps += b.pivot_sweeps;
    a.full_evaluations += b.full_evaluations;
    a.accepted += b.accepted;
    a.exact_evaluations += b.exact_evaluations;
}

/// Threshold accepting from `start` (see the module doc).
///
/// # Errors
/// [`SearchError::EmptyPattern`] for an empty start, [`SearchError::InvalidParameter`] for
/// parameters outside their documented ranges.
pub fn anneal(start: Vec<Point>, params: &AnnealParams) -> Result<AnnealResult, SearchError> {
    anneal_observed(start, params, |_, _| {})
}

/// [`anneal`], calling `observe(points, d)` with the start and with every accepted state (its
/// points and the exact `D` the search tracks for them).
///
/// # Errors
/// As [`anneal`].
pub fn anneal_observed(
    start: Vec<Point>,
    params: &AnnealParams,
    mut observe: impl FnMut(&[Point], &BigRational),
) -> Result<AnnealResult, SearchError> {
    check(params)?;
    let clock = Instant::now();
    let mut search = OfflineSearch::new(start)?;
    let n = search.points().len();
    let mut rng = SearchRng::from_seed(params.seed);
    let start_d = search.discrepancy().clone();
    observe(search.points(), &start_d);
    let mut best = search.points().to_vec();
    let mut best_d = start_d.clone();
    let mut trace = vec![TraceStep {
        iteration: 0,
        d: start_d.clone(),
    }];
    let mut stats = SearchStats::default();
    let schedule = Schedule::from(params);
    let snap = schedule.snap();
    let mut stage = u64::MAX;
    let mut step = 0.0;
    for it in 1..=params.iterations {
        let s = schedule.stage(it, params.iterations);
        if s != stage {
            stage = s;
            let slack;
            (slack, step) = schedule.slack_and_step(s, n);
            if params.reset_to_best && s > 0 && *search.discrepancy() > best_d {
                add_stats(&mut stats, search.stats());
                search = OfflineSearch::new(best.clone())?;
            }
            search.set_slack(rational(slack));
        }
        let Some((i, q)) = propose(&search, params, step, &mut rng, &snap) else {
            continue;
        };
        if search.try_replace(i, q) {
            let d = search.discrepancy();
            observe(search.points(), d);
            if *d < best_d {
                best_d = d.clone();
                best.copy_from_slice(search.points());
                trace.push(TraceStep {
                    iteration: it,
                    d: best_d.clone(),
                });
            }
        }
    }
    add_stats(&mut stats, search.stats());
    let discrepancy = primal_sweep::sweep(&best).expect("the pattern is not empty");
    assert_eq!(
        discrepancy.certificate.value, best_d,
        "bug: the tracked discrepancy differs from the sweep from scratch"
    );
    Ok(AnnealResult {
        points: best,
        discrepancy,
        start: start_d,
        trace,
        budget: Budget {
            iterations: params.iterations,
            accepted: stats.accepted,
            evaluations: stats.full_evaluations,
            seconds: clock.elapsed().as_secs_f64(),
        },
        stats,
    })
}

/// One proposed move `(index, new point)`, or `None` if it rounds to no change.
fn propose(
    search: &OfflineSearch,
    params: &AnnealParams,
    step: f64,
    rng: &mut SearchRng,
    snap: &impl Fn(f64) -> f64,
) -> Option<(usize, Point)> {
    let pts = search.points();
    let n = pts.len();
    let (i, x, y) = if rng.unit() < params.aimed_fraction {
        aimed(search, params, step, rng)?
    } else {
        let i = rng.below(n as u64) as usize;
        let p = pts[i];
        let dx = step * (rng.unit() - rng.unit());
        let dy = step * (rng.unit() - rng.unit());
        (i, p.x() + dx, p.y() + dy)
    };
    let q = Point::new(snap(x), snap(y)).expect("snapped into [0, 1]");
    (q != pts[i]).then_some((i, q))
}

/// An aimed move: a point near a near-maximum line moved across it (module doc).
fn aimed(
    search: &OfflineSearch,
    params: &AnnealParams,
    step: f64,
    rng: &mut SearchRng,
) -> Option<(usize, f64, f64)> {
    let lines = search.near_max_lines(params.near_lines);
    let pick = if lines.len() == 1 || rng.unit() < 0.5 {
        0
    } else {
        rng.below(lines.len() as u64) as usize
    };
    let l = lines[pick];
    let (ax, ay) = (l.a.x(), l.a.y());
    let (ex, ey) = (l.b.x() - ax, l.b.y() - ay);
    let len = (ex * ex + ey * ey).sqrt();
    if len == 0.0 || !len.is_finite() {
        return None;
    }
    // The unit normal pointing to the left of a -> b.
    let (nx, ny) = (-ey / len, ex / len);
    // Points on the crowded side (excess: left or on) or the sparse side (deficit: right or
    // on), by distance to the line; the three nearest.
    let mut near: Vec<(f64, usize)> = search
        .points()
        .iter()
        .enumerate()
        .filter_map(|(k, p)| {
            let s = (p.x() - ax) * nx + (p.y() - ay) * ny;
            let s = if l.excess { s } else { -s };
            (s >= 0.0).then_some((s, k))
        })
        .collect();
    if near.is_empty() {
        return None;
    }
    let m = near.len().min(3);
    near.select_nth_unstable_by(m - 1, |a, b| a.0.total_cmp(&b.0));
    let (dist, k) = near[rng.below(m as u64) as usize];
    // Move across: to distance u * step on the other side.
    let by = dist + step * rng.unit().max(1e-3);
    let sign = if l.excess { -1.0 } else { 1.0 };
    let p = search.points()[k];
    Some((k, p.x() + sign * by * nx, p.y() + sign * by * ny))
}
