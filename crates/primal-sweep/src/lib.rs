//! Edge-discrepancy engines in the primal plane.
//!
//! - [`naive`]: every candidate line of the notes (section 2), each counted directly: O(N^3)
//!   time. The reference oracle.
//! - [`sweep`]: for each pivot point, the other points, the corners, the pivot's special-slope
//!   chord ends and its vertical are sorted by direction with exact predicates, and a line
//!   turning about the pivot keeps the open and closed counts: O(N^2 log N) time, O(N) memory.
//!
//! Both return the exact maximum of `d(L)` with a [`Certificate`](edge_core::Certificate).
//! The sweep is split by pivot ([`sweep_pivots`]): disjoint pivot ranges fed into separate
//! [`BestLine`](edge_core::BestLine)s merge exactly into the whole answer.
//!
//! [`profile`] gives the per-orientation profile `D(theta)` (the largest error over the lines
//! of one direction), exact at every direction it evaluates; [`rms`] the Monte Carlo RMS error
//! over random lines crossing the square.
//!
//! ```
//! use geom_predicates::Point;
//! let pts: Vec<Point> = [(0.25, 0.25), (0.75, 0.5), (0.5, 0.75)]
//!     .iter()
//!     .map(|&(x, y)| Point::new(x, y).unwrap())
//!     .collect();
//! let fast = primal_sweep::sweep(&pts).unwrap();
//! let slow = primal_sweep::naive(&pts).unwrap();
//! assert_eq!(fast.certificate.value, slow.certificate.value);
//! ```
//!
//! # Paths
//!
//! Each item has one path: the engines and the pivot sweep at the crate root (their modules are
//! private), the items of [`profile`], [`rms`] and [`threads`] (what a `threads` option means,
//! and the pool every parallel engine runs on) in those modules only.

mod bound;
mod float;
mod multiset;
mod naive;
mod parallel;
pub mod profile;
pub mod rms;
mod sweep;
pub mod threads;

pub use bound::lines_bound;
pub use float::{FloatLine, float_sweep, float_sweep_with_progress};
pub use multiset::Multiset;
pub use naive::{naive, naive_until, naive_with_progress};
pub use parallel::{CHUNK_ITEMS, sweep_part_until, sweep_threads, sweep_threads_until};
pub use sweep::{Item, PivotLine, PivotSweep, sweep, sweep_pivots};
