//! The research behind the records table (`data/records`, `docs/records.md`): the searches that
//! produced the workspace's lowest known edge discrepancies, built on the exact evaluation of
//! [`pattern_search`] (its off-line search's line table) and [`line_bound`] (the
//! branch-and-bound engine's "is `D >= t`?" test). Not part of the product: nothing in `edisc`
//! or `edisc-py` depends on this crate, and it is not published.
//!
//! - [`anneal()`]: threshold accepting (a form of simulated annealing) from any start, with
//!   local moves and moves aimed at the lines nearest the maximum, on a `2^-k` grid, each move
//!   decided exactly by [`pattern_search::OfflineSearch::try_replace`] (see
//!   [`anneal`](mod@anneal)).
//! - [`bound_anneal()`]: the same threshold accepting for large `N`, with the branch-and-bound
//!   engine's target test in the loop instead of the line table, and a band of near-maximal
//!   lines kept exact across moves (see [`bound_anneal`](mod@bound_anneal)).
//! - [`minimax()`]: every point moved at once by a linear program over the lines near the
//!   maximum (three solvers by size: an interior point, a restarted PDHG, a sparse simplex),
//!   each step decided exactly by the branch-and-bound engine; a polishing step that stalls
//!   where the combinatorics would have to change (see [`minimax`](mod@minimax)).
//! - [`population`]: population annealing, Metropolis chains cooled together and resampled
//!   by their Boltzmann weights, each set evaluated exactly from scratch (small `N`).
//! - [`fan`]: the exact floor a point on a midline puts under `D` (its fan of lines of
//!   constant area), and the shifts along the midline that lower it.
//! - [`starts`]: rotated and sheared (optionally jittered) lattices as start patterns.
//!
//! In every search the floats only propose: each acceptance is an exact comparison of
//! rationals, and the returned pattern is re-evaluated from scratch (asserted equal). Every run
//! is reproducible from its seed ([`pattern_search::rng::SearchRng`]); the searches report
//! [`SearchError`] for an empty start or a parameter out of its range.
//!
//! The programs that ran them are one binary, `record-search`, with a subcommand per search
//! (`anneal`, `bound_anneal`, `minimax`, `population`, `metropolis`, `symmetric`,
//! `midline_fan`); the crate's `README.md` lists them and `scripts/basin_hop.sh`, the
//! basin-hopping loop behind the largest records.
//!
//! ```
//! use record_search::{AnnealParams, anneal};
//! let start = record_search::starts::lattice(16, 0.3, 0.0, 1.0, 0.5, 7).unwrap();
//! let params = AnnealParams { iterations: 500, seed: 1, ..AnnealParams::default() };
//! let r = anneal(start, &params).unwrap();
//! assert!(r.discrepancy.certificate.value <= r.start);
//! ```
//!
//! # Paths
//!
//! The modules [`anneal`](mod@anneal), [`bound_anneal`](mod@bound_anneal) and
//! [`minimax`](mod@minimax) are public for their essays, and their items are also re-exported
//! at the root (`record_search::anneal::AnnealParams` is `record_search::AnnealParams`; use the
//! root path). [`population`], [`fan`] and [`starts`] are reached through their modules.

#![forbid(unsafe_code)]

pub mod anneal;
mod band;
pub mod bound_anneal;
mod error;
pub mod fan;
mod line_gradient;
mod lp;
pub mod minimax;
pub mod population;
pub mod starts;
#[cfg(test)]
mod tests;
mod threshold;

pub use anneal::{AnnealParams, AnnealResult, Budget, anneal, anneal_observed};
pub use bound_anneal::{BoundAnnealParams, BoundAnnealResult, bound_anneal, bound_anneal_observed};
pub use error::{Parameter, SearchError};
pub use minimax::{MinimaxParams, MinimaxResult, MinimaxStats, minimax, minimax_observed};
