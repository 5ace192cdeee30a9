//! The exact kernel of edisc: predicates on binary64 points of the unit square, exact slopes
//! and lines, the exact area of the square cut by a line, and the exact discrepancy of a line.
//!
//! Every combinatorial answer (a sign, a count, an order, a comparison of two discrepancies) is
//! exact for the binary64 inputs. Floats are used only as filters whose error bounds are proven
//! in the module docs ([`area`], [`slope`], [`discrepancy`]); when a bound does not decide, the
//! exact path (robust's adaptive orientation, `num-bigint` integers, `num-rational` rationals)
//! does.
//!
//! ```
//! use geom_predicates::{line_discrepancy, Point};
//! let p = |x, y| Point::new(x, y).unwrap();
//! let pts = [p(0.2, 0.3), p(0.7, 0.8)];
//! let d = line_discrepancy(&pts, p(0.0, 0.5), p(1.0, 0.5)).unwrap();
//! // Half the area above y = 1/2, one point of two above it: d = 0.
//! assert_eq!(d.value, num_rational::BigRational::from_integer(0.into()));
//! ```

pub mod area;
pub mod area_uv;
pub mod best;
pub mod candidate;
pub mod certificate;
pub mod discrepancy;
pub mod engine;
pub mod exact;
pub mod orient;
pub mod point;
pub mod slope;

pub use area::{
    AREA_ERROR, Enclosure, area_left_enclosure, area_left_enclosure_with_sides, area_left_exact,
    area_left_f64,
};
pub use best::{BestLine, Candidate, FilterStats};
pub use candidate::{CandidateKind, special_chords, vertical_chord};
pub use certificate::{Certificate, Side};
pub use discrepancy::{D_ERROR, LineDiscrepancy, SideCounts, count_left, line_discrepancy};
pub use engine::{EdgeDiscrepancy, EngineError};
pub use orient::{Orientation, orient};
pub use point::{Point, PointError, WELL_SCALED_MIN};
pub use slope::{DegenerateSegment, Line, Slope, compare_slopes};
