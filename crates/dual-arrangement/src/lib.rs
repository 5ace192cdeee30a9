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

pub mod arrangement;
pub mod evaluate;
pub mod handles;
pub mod memory;
pub mod query;
pub mod validate;

pub use arrangement::Arrangement;
pub use handles::{EdgeId, FaceId, HalfEdgeId, LineId, VertexId};
pub use memory::{FALLBACK_MEMORY_LIMIT, SizeEstimate, default_memory_limit, describe_error};
pub use query::{Counts, End, VertexKind};
pub use validate::InvalidArrangement;

use edge_core::{EdgeDiscrepancy, EngineError};
use geom_predicates::Point;

/// How to build an arrangement.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Options {
    /// Refuse to build an arrangement estimated to need more bytes than this; `None` means
    /// [`default_memory_limit`] (half the machine's memory).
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

impl Arrangement {
    /// The arrangement of the dual lines of `points` (duplicates become one line with a
    /// multiplicity; a point at a corner adds to that boundary line) and of the four boundary
    /// lines, inserted in the order of first appearance, with face levels.
    ///
    /// # Errors
    /// [`EngineError::MemoryLimit`] when [`SizeEstimate::for_points`] exceeds the limit of
    /// `options`; nothing is allocated then. An empty `points` is allowed (the boundary lines).
    ///
    /// ```
    /// use dual_arrangement::{Arrangement, Options};
    /// use geom_predicates::Point;
    /// use edge_core::EngineError;
    /// let pts: Vec<Point> = (0..50).map(|i| Point::new(i as f64 / 50.0, 0.5).unwrap()).collect();
    /// let small = Options::with_memory_limit(1000);
    /// assert!(matches!(Arrangement::build(&pts, &small), Err(EngineError::MemoryLimit { .. })));
    /// ```
    pub fn build(points: &[Point], options: &Options) -> Result<Arrangement, EngineError> {
        let est = SizeEstimate::for_points(points);
        est.check(options.effective_memory_limit())?;
        let mut arr = Arrangement::with_capacity(
            est.lines as usize,
            est.half_edges as usize,
            est.vertex_records() as usize,
        );
        let mut new_lines = Vec::new();
        for &p in points {
            let (l, new) = arr.add_point(p);
            if new {
                new_lines.push(l);
            }
        }
        for l in new_lines {
            arr.insert_line(l);
        }
        // `reserve_exact` counts from the length: room for every face and the outer one.
        let have = arr.faces.len();
        arr.faces
            .reserve_exact((est.faces as usize + 1).saturating_sub(have));
        arr.finalize();
        Ok(arr)
    }
}

/// The exact edge discrepancy of `points` by the dual arrangement, with the default memory
/// limit. Same result type and value as the primal engines.
///
/// # Errors
/// [`EngineError::EmptyInput`] for no points, [`EngineError::MemoryLimit`] when the arrangement
/// would not fit (see [`describe_error`] for a message suggesting the sweep engine).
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
    if points.is_empty() {
        return Err(EngineError::EmptyInput);
    }
    Arrangement::build(points, options)?.edge_discrepancy()
}
