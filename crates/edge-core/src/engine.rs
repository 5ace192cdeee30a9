//! What every edge-discrepancy engine returns, and the candidates no engine's main loop sees.

use crate::{BestLine, Candidate, CandidateKind, Certificate, FilterStats, count_left};
use geom_predicates::Point;
use std::fmt;

/// The result of an engine: the exact edge discrepancy, its certificate and the filter counts.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct EdgeDiscrepancy {
    /// The worst line; `certificate.value` is the edge discrepancy `D(P)`.
    pub certificate: Certificate,
    /// Candidates offered and how many needed exact arithmetic.
    pub stats: FilterStats,
}

/// Why an engine could not run.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum EngineError {
    /// The point set is empty: the discrepancy of no points is not defined.
    EmptyInput,
    /// The structure an engine would build exceeds the memory limit it was given.
    MemoryLimit {
        /// Bytes the engine estimated it needs.
        needed: u64,
        /// The limit in bytes.
        limit: u64,
    },
    /// More points than the engine can count: engines that keep multiplicities and point
    /// indices in `u32` refuse patterns of more than [`MAX_COUNTED_POINTS`] points rather
    /// than let a count wrap.
    TooManyPoints {
        /// The number of points given.
        n: usize,
    },
}

/// The most points an engine with `u32` multiplicities and indices takes (`u32::MAX`).
pub const MAX_COUNTED_POINTS: usize = u32::MAX as usize;

impl EngineError {
    /// [`EngineError::TooManyPoints`] when `n` exceeds [`MAX_COUNTED_POINTS`].
    ///
    /// ```
    /// use edge_core::EngineError;
    /// assert_eq!(EngineError::check_count(5), Ok(()));
    /// assert!(EngineError::check_count(usize::MAX).is_err());
    /// ```
    ///
    /// # Errors
    /// [`EngineError::TooManyPoints`] above the limit.
    pub fn check_count(n: usize) -> Result<(), EngineError> {
        if n > MAX_COUNTED_POINTS {
            Err(EngineError::TooManyPoints { n })
        } else {
            Ok(())
        }
    }
}

impl fmt::Display for EngineError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            EngineError::EmptyInput => {
                f.write_str("no points: the edge discrepancy needs at least one point")
            }
            EngineError::MemoryLimit { needed, limit } => write!(
                f,
                "the engine needs about {} MiB, over the limit of {} MiB",
                needed >> 20,
                limit >> 20
            ),
            EngineError::TooManyPoints { n } => write!(
                f,
                "{n} points: the engine counts in 32 bits and takes at most {MAX_COUNTED_POINTS}"
            ),
        }
    }
}

impl std::error::Error for EngineError {}

impl BestLine {
    /// Offers the six lines through two corners ([`Point::CORNER_PAIRS`]: the four edges and the
    /// two diagonals), counted directly in O(N) each. Pivot-based engines never see them, since
    /// their pivots are data points.
    pub fn offer_corner_pairs(&mut self, points: &[Point]) {
        for [a, b] in Point::CORNER_PAIRS {
            self.offer(Candidate {
                through: [a, b],
                counts: count_left(points, a, b),
                kind: CandidateKind::CornerPair,
            });
        }
    }

    /// Turns the tracker of `points` into an engine result, its certificate written
    /// canonically ([`crate::canonical::canonical_certificate`]).
    pub fn into_result(self, points: &[Point]) -> Result<EdgeDiscrepancy, EngineError> {
        let (certificate, stats) = self.finish().ok_or(EngineError::EmptyInput)?;
        let certificate = crate::canonical::canonical_certificate(points, &certificate);
        Ok(EdgeDiscrepancy { certificate, stats })
    }
}
