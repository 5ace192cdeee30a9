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

use crate::SearchError;
use crate::threshold::{Best, Schedule, move_across, propose_move, schedule_from_params};
use edge_core::EdgeDiscrepancy;
use geom_predicates::Point;
use geom_predicates::exact::rational;
use num_rational::BigRational;
use pattern_search::OfflineSearch;
use pattern_search::rng::SearchRng;
use pattern_search::{SearchStats, TraceStep};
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

schedule_from_params!(AnnealParams);

fn check(params: &AnnealParams) -> Result<(), SearchError> {
    Schedule::from(params).check()?;
    if params.near_lines == 0 {
        return Err(SearchError::invalid("near_lines", "must be at least 1"));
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
    observe(search.points(), search.discrepancy());
    let mut best = Best::start(search.points(), search.discrepancy(), ());
    let mut stats = SearchStats::default();
    let schedule = Schedule::from(params);
    let snap = schedule.snap();
    let mut step = 0.0;
    for (it, stage) in schedule.iterations(params.iterations, n) {
        if let Some(stage) = stage {
            step = stage.step;
            if params.reset_to_best && stage.index > 0 && *search.discrepancy() > best.d {
                add_stats(&mut stats, search.stats());
                search = OfflineSearch::new(best.points.clone())?;
            }
            search.set_slack(rational(stage.slack));
        }
        let Some((i, q)) = propose(&search, params, step, &mut rng, &snap) else {
            continue;
        };
        if search.try_replace(i, q) {
            observe(search.points(), search.discrepancy());
            best.offer(it, search.points(), search.discrepancy(), ());
        }
    }
    add_stats(&mut stats, search.stats());
    let discrepancy = primal_sweep::sweep(&best.points).expect("the pattern is not empty");
    let budget = Budget {
        iterations: params.iterations,
        accepted: stats.accepted,
        evaluations: stats.full_evaluations,
        seconds: clock.elapsed().as_secs_f64(),
    };
    Ok(best.finish(discrepancy, "sweep", stats, budget))
}

/// One proposed move `(index, new point)`, or `None` if it rounds to no change.
fn propose(
    search: &OfflineSearch,
    params: &AnnealParams,
    step: f64,
    rng: &mut SearchRng,
    snap: &impl Fn(f64) -> f64,
) -> Option<(usize, Point)> {
    propose_move(
        search.points(),
        params.aimed_fraction,
        step,
        rng,
        snap,
        |rng| aimed(search, params, step, rng),
    )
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
    let (ex, ey) = (l.b.x() - l.a.x(), l.b.y() - l.a.y());
    let len = (ex * ex + ey * ey).sqrt();
    if len == 0.0 || !len.is_finite() {
        return None;
    }
    // The unit normal pointing to the left of a -> b: the counted side (the crowded side with
    // an excess, left or on; with a deficit, right or on).
    let normal = (-ey / len, ex / len);
    move_across(search.points(), l.a, normal, l.excess, step, rng)
}
