//! The arrangement of the dual lines of a point set in the unit square, and the exact edge
//! (half-plane) discrepancy evaluated on it.
//!
//! A point `(x, y)` of the primal plane is the dual line `b = y - x m` of the `(m, b)` plane,
//! whose points are the primal lines `y = m x + b` (notes, section 3). The [`Arrangement`] is a
//! doubly connected edge list of the dual lines of the data points and of the four corners (the
//! boundary lines), built incrementally by zone walks with exact predicates on the primal points;
//! each face carries its level, the number of data points strictly above the primal line of any
//! of its points. The maximum of `d(L)` over its vertices, the special slopes along each data
//! line, the vertical lines and the corner-to-corner lines is the edge discrepancy
//! ([`edge_discrepancy`]).
//!
//! Memory is O(N^2) (about 80 bytes per vertex, N^2 / 2 vertices): [`Arrangement::build`]
//! estimates it first and refuses with [`EngineError::MemoryLimit`] above the limit of its
//! [`Options`]; the primal sweep engine needs O(N) memory for the same value.
//!
//! ```
//! use dual_arrangement::{Arrangement, Options, edge_discrepancy};
//! use geom_predicates::Point;
//! let p = |x, y| Point::new(x, y).unwrap();
//! let pts = [p(0.25, 0.25), p(0.75, 0.75), p(0.25, 0.75), p(0.25, 0.75)];
//! let arr = Arrangement::build(&pts, &Options::default())?;
//! arr.validate().expect("a built arrangement is valid");
//! let c = arr.counts();
//! assert_eq!(c.vertices as i64 - c.edges as i64 + c.faces as i64, 1); // Euler
//! assert_eq!(arr.level_range(), (0, 4));
//! let d = edge_discrepancy(&pts)?;
//! assert_eq!(arr.edge_discrepancy()?.certificate.value, d.certificate.value);
//! # Ok::<(), edge_core::EngineError>(())
//! ```
//!
//! # Walking the arrangement
//! Points go into an [`ArrangementBuilder`] (or all at once into [`Arrangement::build`]);
//! the frozen [`Arrangement`] is walked through `u32` handles ([`VertexId`], [`HalfEdgeId`],
//! [`EdgeId`], [`FaceId`], [`LineId`]). A frozen arrangement never changes, so its handles
//! never go stale. The face of a half-edge lies on its left, its twin is [`HalfEdgeId::twin`],
//! and the ends of the lines at infinity are vertices of [`VertexKind::AtInfinity`].
//!
//! ```
//! use dual_arrangement::{Arrangement, ArrangementBuilder, VertexKind};
//! use geom_predicates::Point;
//! let p = |x, y| Point::new(x, y).unwrap();
//! let mut builder = ArrangementBuilder::new();
//! for q in [p(0.25, 0.5), p(0.75, 0.375), p(0.75, 0.375)] {
//!     builder.insert(q);
//! }
//! let arr: Arrangement = builder.freeze();
//! // The edges of a face: every face boundary is a closed cycle, next and back with prev.
//! for f in arr.faces() {
//!     for h in arr.face_boundary(f) {
//!         assert_eq!(arr.face(h), f);
//!         assert_eq!(arr.prev(arr.next(h)), h);
//!         assert_eq!(arr.destination(h), arr.origin(arr.next(h)));
//!     }
//! }
//! // The faces around a vertex: their levels range over [C_open, C_closed], the points
//! // strictly above the vertex's primal line and above or on it.
//! for v in arr.vertices() {
//!     let c = arr.vertex_counts(v).unwrap();
//!     let levels: Vec<u32> = arr.outgoing(v).map(|h| arr.face_level(arr.face(h)).unwrap()).collect();
//!     assert_eq!(*levels.iter().min().unwrap() as usize, c.open);
//!     assert_eq!(*levels.iter().max().unwrap() as usize, c.closed);
//! }
//! // Walking the line of the doubled point: the level drops by 2 from below to above.
//! let l = arr.line_of(p(0.75, 0.375)).unwrap();
//! assert_eq!(arr.line_multiplicity(l), 2);
//! for h in arr.line_edges(l) {
//!     let (above, below) = (arr.face(h), arr.face(h.twin()));
//!     assert_eq!(arr.face_level(below).unwrap(), arr.face_level(above).unwrap() + 2);
//! }
//! // The line's first and last vertices are its ends at infinity.
//! let first = arr.line_edges(l).next().unwrap();
//! assert!(matches!(arr.vertex_kind(arr.origin(first)), VertexKind::AtInfinity { .. }));
//! ```
//!
//! # Modules
//! Topology and geometry are apart: the doubly connected edge list (`dcel`) holds no
//! coordinate; the geometry (`geometry`, the primal points) answers a small trait of exact
//! comparisons (`traits`); the zone walk (`zone`) inserts a line asking only that trait;
//! `arrangement` holds the builder and the frozen value, `query` the walk, `evaluate` the
//! discrepancy, `validate` every invariant (`invalid` its error), `memory` the size estimate,
//! `progress` the work units a long run reports ([`Phase`]). Every public item is
//! re-exported here, at one path. See `docs/dual-arrangement.md` for the module map.

mod arrangement;
mod dcel;
mod evaluate;
mod geometry;
mod invalid;
mod memory;
mod progress;
mod query;
mod specials;
mod traits;
mod validate;
mod zone;

pub use arrangement::{Arrangement, ArrangementBuilder};
pub use dcel::{EdgeId, End, FaceId, HalfEdgeId, LineId, VertexId};
pub use invalid::{
    CountCheck, FaceProblem, HalfEdgeProblem, InvalidArrangement, LineProblem, SpecialProblem,
    VertexProblem,
};
pub use memory::{ADDRESSABLE_BYTES, FALLBACK_MEMORY_LIMIT, SizeEstimate, default_memory_limit};
pub use progress::{EVALUATE_REPORT_VERTICES, Phase, build_work};
pub use query::{Counts, VertexKind};

use edge_core::{EdgeDiscrepancy, EngineError};
use geom_predicates::Point;

/// How to build an arrangement.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Options {
    /// Refuse to build an arrangement estimated to need more bytes than this; `None` means
    /// [`default_memory_limit`] (half of the machine's memory or of the cgroup limit,
    /// whichever is less).
    pub memory_limit: Option<u64>,
}

impl Options {
    /// Options with the given memory limit in bytes.
    pub fn with_memory_limit(limit: u64) -> Options {
        Options {
            memory_limit: Some(limit),
        }
    }

    /// The limit in force.
    pub fn effective_memory_limit(&self) -> u64 {
        self.memory_limit.unwrap_or_else(default_memory_limit)
    }
}

/// The exact edge discrepancy of `points` by the dual arrangement, with the default memory
/// limit. Same result type and value as the primal engines.
///
/// # Errors
/// [`EngineError::EmptyInput`] for no points, [`EngineError::MemoryLimit`] when the arrangement
/// would not fit (the run layer, crate `edisc`, words it with what to do about it).
///
/// ```
/// use dual_arrangement::edge_discrepancy;
/// use geom_predicates::Point;
/// use num_rational::BigRational;
/// // One point at the corner (0, 0): the line y = 0 holds it and has area 1 above it, so
/// // d = max(1 - 0/1, 1/1 - 1) = 1; no line does better than 1.
/// let d = edge_discrepancy(&[Point::new(0.0, 0.0).unwrap()]).unwrap();
/// assert_eq!(d.certificate.value, BigRational::from_integer(1.into()));
/// ```
pub fn edge_discrepancy(points: &[Point]) -> Result<EdgeDiscrepancy, EngineError> {
    edge_discrepancy_with(points, &Options::default())
}

/// [`edge_discrepancy`] with explicit [`Options`].
///
/// # Errors
/// As [`edge_discrepancy`].
pub fn edge_discrepancy_with(
    points: &[Point],
    options: &Options,
) -> Result<EdgeDiscrepancy, EngineError> {
    edge_discrepancy_with_progress(points, options, |_, _, _| {})
}

/// [`edge_discrepancy_with`], calling `progress(phase, done, total)` as it runs: the build's
/// reports ([`Arrangement::build_with_progress`]), then the evaluation's
/// ([`Arrangement::edge_discrepancy_with_progress`]). In each phase `total` is fixed, `done`
/// strictly increases and reaches `total` exactly once, in the phase's last report; the units
/// take about equal time within a phase (see [`Phase`]), so a display can show an ETA.
///
/// # Errors
/// As [`edge_discrepancy`]; then `progress` is not called.
///
/// ```
/// use dual_arrangement::{Options, Phase, edge_discrepancy_with, edge_discrepancy_with_progress};
/// let pts = sampling_patterns::uniform(40, 1);
/// let mut last = Vec::new();
/// let d = edge_discrepancy_with_progress(&pts, &Options::default(), |phase, done, total| {
///     assert!(done <= total);
///     if done == total {
///         last.push(phase);
///     }
/// })?;
/// assert_eq!(last, [Phase::Build, Phase::Evaluate]);
/// assert_eq!(d, edge_discrepancy_with(&pts, &Options::default())?);
/// # Ok::<(), edge_core::EngineError>(())
/// ```
pub fn edge_discrepancy_with_progress(
    points: &[Point],
    options: &Options,
    progress: impl FnMut(Phase, u64, u64),
) -> Result<EdgeDiscrepancy, EngineError> {
    let never = std::sync::atomic::AtomicBool::new(false);
    edge_discrepancy_until(points, options, &never, progress).map(|r| r.expect("never stopped"))
}

/// [`edge_discrepancy_with_progress`] that stops when `stop` is raised (read after each line
/// inserted and at each progress report of the evaluation): `Ok(None)` then.
///
/// ```
/// use dual_arrangement::{Options, edge_discrepancy_until};
/// use geom_predicates::Point;
/// use std::sync::atomic::AtomicBool;
/// let pts = [Point::new(0.25, 0.5).unwrap(), Point::new(0.75, 0.25).unwrap()];
/// let stopped = AtomicBool::new(true);
/// assert!(edge_discrepancy_until(&pts, &Options::default(), &stopped, |_, _, _| {})?.is_none());
/// # Ok::<(), edge_core::EngineError>(())
/// ```
///
/// # Errors
/// As [`edge_discrepancy_with`].
pub fn edge_discrepancy_until(
    points: &[Point],
    options: &Options,
    stop: &std::sync::atomic::AtomicBool,
    mut progress: impl FnMut(Phase, u64, u64),
) -> Result<Option<EdgeDiscrepancy>, EngineError> {
    if points.is_empty() {
        return Err(EngineError::EmptyInput);
    }
    let Some(arr) = Arrangement::build_until(points, options, stop, |done, total| {
        progress(Phase::Build, done, total)
    })?
    else {
        return Ok(None);
    };
    arr.edge_discrepancy_until(stop, |done, total| progress(Phase::Evaluate, done, total))
}
