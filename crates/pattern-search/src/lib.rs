//! Dobkin & Mitchell's Monte Carlo searches for point sets of low edge discrepancy
//! (*Random-edge discrepancy of supersampling patterns*, Graphics Interface 1993, section 6),
//! with every decision exact and the discrepancy updated incrementally.
//!
//! - [`online`]: grow the pattern one point at a time; with `k` points, draw `M k` uniform
//!   candidates (`M` for the first point) and add the one with the least exact `D`.
//! - [`offline`]: start from `N` uniform points; each iteration draws an index and a uniform
//!   point and makes the replacement iff it lowers `D` exactly.
//!
//! The two searches are also steppable, [`OnlineSearch`] and [`OfflineSearch`], for a caller
//! that chooses its own candidates; an [`OfflineSearch`] can accept a replacement that raises
//! `D` by less than a rational slack ([`OfflineSearch::set_slack`]) and lists the lines nearest
//! its maximum ([`OfflineSearch::near_max_lines`], [`NearLine`]): the two hooks a threshold
//! accepting search needs (the workspace's `research/record-search` builds one on them).
//!
//! Both keep a table of every candidate line of the current pattern (pairs of points, point and
//! corner, special slopes, verticals, corner pairs) with its exact counts and an area
//! enclosure. A trial is decided by *early rejection*: the lines whose `d` can still reach the
//! threshold after one change (the *hot* lines; the change moves every `d` by at most `1/N`)
//! are tested first, then the lines through the new point by one radial sweep around it
//! (O(N log N)); only a trial that survives both is evaluated over the whole table (O(N^2)), and
//! an accepted change updates the table in O(N^2) instead of the O(N^2 log N) of a sweep from
//! scratch. Every "is it lower" is an exact comparison of rationals, filtered by the kernel's
//! proven enclosures exactly as [`edge_core::BestLine`] does. The final pattern is re-evaluated from scratch by
//! [`primal_sweep::sweep`], which yields the certificate and cross-checks the incremental value.
//!
//! Everything is reproducible from the seed ([`rng::SearchRng`]).
//!
//! ```
//! use pattern_search::{offline, online, OfflineParams, OnlineParams};
//! let on = online(&OnlineParams { n: 8, candidates_per_point: 4, seed: 1 }).unwrap();
//! assert_eq!(on.points.len(), 8);
//! assert_eq!(on.trace.len(), 8);
//! let off = offline(&OfflineParams { n: 8, iterations: 200, seed: 1 }).unwrap();
//! // The off-line trace starts at the random start and strictly decreases.
//! assert!(off.trace.windows(2).all(|w| w[1].d < w[0].d));
//! assert_eq!(off.trace.last().unwrap().d, off.discrepancy.certificate.value);
//! ```
//!
//! # Paths
//!
//! The searches, their parameters and results, [`OnlineSearch`], [`OfflineSearch`] and
//! [`NearLine`] live at the crate root only; [`rng`] holds the seeded stream.

#![forbid(unsafe_code)]

mod exact;
mod hot;
mod offline;
mod online;
mod pivot;
pub mod rng;
mod table;
#[cfg(test)]
mod tests;

pub use offline::{NearLine, OfflineSearch};
pub use online::OnlineSearch;

use edge_core::EdgeDiscrepancy;
use geom_predicates::Point;
use num_rational::BigRational;
use rng::SearchRng;
use std::fmt;

/// Parameters of the on-line search.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct OnlineParams {
    /// Points of the final pattern.
    pub n: usize,
    /// `M`: a pattern of `k >= 1` points is offered `M k` candidates for its next point, the
    /// empty pattern `M`.
    pub candidates_per_point: u32,
    /// Seed of the candidate stream.
    pub seed: u64,
}

/// Parameters of the off-line search.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct OfflineParams {
    /// Points of the pattern.
    pub n: usize,
    /// Replacements tried.
    pub iterations: u64,
    /// Seed of the start pattern and of the replacements.
    pub seed: u64,
}

/// The discrepancy after one accepted step.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct TraceStep {
    /// On-line: the number of points after the step (1, 2, ..., n). Off-line: the iteration
    /// that was accepted (0 for the start pattern, then 1-based iteration numbers).
    pub iteration: u64,
    /// The exact edge discrepancy after the step.
    pub d: BigRational,
}

/// Counters of a search, for measuring where the time goes.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct SearchStats {
    /// Candidate points (on-line) or replacements (off-line) tried.
    pub candidates: u64,
    /// Trials rejected by a hot line of the table.
    pub rejected_by_hot_line: u64,
    /// Trials rejected by a line through the candidate point.
    pub rejected_by_pivot_line: u64,
    /// Hot-line tests made (each one or two orientations and one enclosure).
    pub hot_line_tests: u64,
    /// Radial sweeps around a candidate point.
    pub pivot_sweeps: u64,
    /// Evaluations over the whole table (on-line: a candidate that beat the best so far;
    /// off-line: an accepted replacement, plus the start).
    pub full_evaluations: u64,
    /// Points added (on-line) or replacements made (off-line).
    pub accepted: u64,
    /// Exact rational evaluations of `d` (the enclosures did not decide).
    pub exact_evaluations: u64,
}

/// The outcome of a search.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SearchResult {
    /// The final pattern.
    pub points: Vec<Point>,
    /// Its edge discrepancy, recomputed from scratch by [`primal_sweep::sweep`], with the
    /// certificate.
    pub discrepancy: EdgeDiscrepancy,
    /// The exact discrepancy after each accepted step.
    pub trace: Vec<TraceStep>,
    /// Counters.
    pub stats: SearchStats,
}

/// Why a search could not run.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum SearchError {
    /// `n = 0` or an empty start pattern.
    EmptyPattern,
    /// `candidates_per_point = 0`: the on-line search would have nothing to choose from.
    NoCandidates,
    /// The pattern would have `u32::MAX` points or more.
    TooManyPoints,
}

impl fmt::Display for SearchError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            SearchError::EmptyPattern => "the pattern must have at least one point",
            SearchError::NoCandidates => "candidates_per_point must be at least 1",
            SearchError::TooManyPoints => "the pattern must have fewer than 2^32 - 1 points",
        })
    }
}

impl std::error::Error for SearchError {}

fn finish(
    points: Vec<Point>,
    d: BigRational,
    trace: Vec<TraceStep>,
    stats: SearchStats,
) -> SearchResult {
    let discrepancy = primal_sweep::sweep(&points).expect("the pattern is not empty");
    assert_eq!(
        discrepancy.certificate.value, d,
        "bug: the incremental discrepancy differs from the sweep from scratch"
    );
    SearchResult {
        points,
        discrepancy,
        trace,
        stats,
    }
}

/// The on-line search (see [`OnlineSearch`] for the algorithm).
///
/// Stream order: for `k = 0 .. n`, the `M max(k, 1)` candidates of step `k` are drawn as
/// [`SearchRng::point`]s, in order.
///
/// Cost: step `k` tries `M k` candidates; a rejected one costs a few hot-line tests, or those
/// and one O(k log k) sweep; a winner-so-far costs O(k^2); the insertion O(k^2).
///
/// # Errors
/// [`SearchError::EmptyPattern`] for `n = 0`, [`SearchError::NoCandidates`] for `M = 0`.
pub fn online(params: &OnlineParams) -> Result<SearchResult, SearchError> {
    if params.n == 0 {
        return Err(SearchError::EmptyPattern);
    }
    if params.candidates_per_point == 0 {
        return Err(SearchError::NoCandidates);
    }
    if params.n >= u32::MAX as usize {
        return Err(SearchError::TooManyPoints);
    }
    let mut rng = SearchRng::from_seed(params.seed);
    let mut search = OnlineSearch::new();
    let mut trace = Vec::with_capacity(params.n);
    let mut cands = Vec::new();
    for k in 0..params.n {
        let m = params.candidates_per_point as usize * k.max(1);
        cands.clear();
        cands.extend((0..m).map(|_| rng.point()));
        search.add_best(&cands).expect("m >= 1 candidates");
        trace.push(TraceStep {
            iteration: (k + 1) as u64,
            d: search.discrepancy().expect("not empty").clone(),
        });
    }
    let (points, d, stats) = search.into_parts();
    Ok(finish(points, d.expect("n >= 1"), trace, stats))
}

/// The off-line search from `n` uniform points (see [`OfflineSearch`] for the algorithm).
///
/// Stream order: the start pattern takes the first `n` [`SearchRng::point`]s (so it is
/// `sampling_patterns::uniform(n, seed)`); each iteration then draws the index by
/// [`SearchRng::below`]`(n)` and the new point by [`SearchRng::point`].
///
/// # Errors
/// [`SearchError::EmptyPattern`] for `n = 0`.
pub fn offline(params: &OfflineParams) -> Result<SearchResult, SearchError> {
    let mut rng = SearchRng::from_seed(params.seed);
    let start: Vec<Point> = (0..params.n).map(|_| rng.point()).collect();
    offline_from(start, params.iterations, &mut rng)
}

/// The off-line search from a given start pattern, drawing its replacements from `rng` (index,
/// then point, per iteration).
///
/// # Errors
/// [`SearchError::EmptyPattern`] for an empty start.
pub fn offline_from(
    start: Vec<Point>,
    iterations: u64,
    rng: &mut SearchRng,
) -> Result<SearchResult, SearchError> {
    let mut search = OfflineSearch::new(start)?;
    let n = search.points().len() as u64;
    let mut trace = vec![TraceStep {
        iteration: 0,
        d: search.discrepancy().clone(),
    }];
    for it in 1..=iterations {
        let i = rng.below(n) as usize;
        let q = rng.point();
        if search.try_replace(i, q) {
            trace.push(TraceStep {
                iteration: it,
                d: search.discrepancy().clone(),
            });
        }
    }
    let (points, d, stats) = search.into_parts();
    Ok(finish(points, d, trace, stats))
}
