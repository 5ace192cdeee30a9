//! What every edge-discrepancy engine shares, on top of the exact kernel `geom-predicates`.
//!
//! - [`discrepancy`]: the exact discrepancy `d(L)` of one line ([`line_discrepancy`]), the
//!   counts on its sides and the proven float enclosure of `d` the engines filter with.
//! - [`best`]: [`BestLine`], the running maximum of `d(L)` over the candidate lines an engine
//!   streams in, exact by the kernel's filtered-maximum rule, mergeable across threads and
//!   machines.
//! - [`Certificate`]: the certificate of a worst line (and what kind of candidate it was,
//!   [`CandidateKind`]), which `edge-verify` re-checks from scratch.
//! - [`EdgeDiscrepancy`]: what an engine returns, and [`EngineError`].
//!
//! The kernel knows points, predicates and areas; this crate knows lines as candidates of the
//! edge discrepancy. Engines (`primal-sweep`, `dual-arrangement`, ...) depend on both.
//!
//! ```
//! use edge_core::{BestLine, Candidate, CandidateKind, count_left};
//! use geom_predicates::Point;
//! let p = |x, y| Point::new(x, y).unwrap();
//! let pts = [p(0.25, 0.25), p(0.75, 0.5)];
//! let mut best = BestLine::new(pts.len());
//! for (a, b) in [(p(0.0, 0.5), p(1.0, 0.5)), (pts[0], pts[1])] {
//!     let counts = count_left(&pts, a, b);
//!     best.offer(Candidate { through: [a, b], counts, kind: CandidateKind::PointPair });
//! }
//! best.offer_corner_pairs(&pts);
//! let result = best.into_result(&pts).unwrap();
//! assert_eq!(result.stats.candidates, 8);
//! // The certificate's value is the exact d of its own line.
//! let [a, b] = result.certificate.through;
//! assert_eq!(result.certificate.value, edge_core::line_discrepancy(&pts, a, b).unwrap().value);
//! ```
//!
//! # Paths
//!
//! Each item has one path, with one deliberate exception. The certificate and engine types
//! ([`Certificate`], [`CandidateKind`], [`Side`], [`EdgeDiscrepancy`], [`EngineError`],
//! [`MAX_COUNTED_POINTS`]) live at the crate root only. The modules [`best`] and
//! [`discrepancy`] are public for their docs (the filtered-maximum rule, the proven enclosure of
//! `d`) and hold their items; the ones every engine uses are also re-exported at the root, where
//! the workspace names them: [`BestLine`], [`Candidate`], [`FilterStats`] (from [`best`]) and
//! [`line_discrepancy`], [`LineDiscrepancy`], [`SideCounts`], [`count_left`], [`D_ERROR`] (from
//! [`discrepancy`]); use the root paths. [`best::ExactLine`] and the `discrepancy::d_*`
//! enclosures have their module path only.

pub mod best;
pub mod canonical;
mod certificate;
pub mod discrepancy;
mod engine;

pub use best::{BestLine, Candidate, FilterStats};
pub use certificate::{CandidateKind, Certificate, Side};
pub use discrepancy::{D_ERROR, LineDiscrepancy, SideCounts, count_left, line_discrepancy};
pub use engine::{EdgeDiscrepancy, EngineError, MAX_COUNTED_POINTS};
