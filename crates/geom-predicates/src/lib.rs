//! The exact kernel of edisc: predicates on binary64 points of the unit square, exact slopes
//! and lines, the exact area of the square cut by a line (with [`CornerSides`], a line bound to
//! the exact sides of the corners it is clipped by), the exact angular order of the lines
//! through a pivot ([`pencil`]), exact conversions between binary64 and rationals, and the
//! filtered running maximum every engine's decisions go through.
//!
//! It is the leaf of the workspace: it knows points, predicates and numbers, not engines. What
//! engines share (the discrepancy of a line, candidates, certificates, results) is `edge-core`.
//!
//! Every combinatorial answer (a sign, a count, an order, a comparison of two discrepancies) is
//! exact for the binary64 inputs. Floats are used only as filters whose error bounds are proven
//! in the docs of [`area`], [`area_uv`], [`compare_slopes`], [`pencil`] and [`filtered_max`];
//! when a bound does not decide, the exact path (robust's adaptive orientation, `num-bigint`
//! integers, `num-rational` rationals) does.
//!
//! ```
//! use geom_predicates::{area_left_exact, orient, Orientation, Point};
//! use num_rational::BigRational;
//! let p = |x, y| Point::new(x, y).unwrap();
//! // The line y = 1/2, directed left to right: (0.2, 0.7) is on its left (above it) ...
//! assert_eq!(orient(p(0.0, 0.5), p(1.0, 0.5), p(0.2, 0.7)), Orientation::CounterClockwise);
//! // ... and half the square's area lies there.
//! assert_eq!(area_left_exact(p(0.0, 0.5), p(1.0, 0.5)), BigRational::new(1.into(), 2.into()));
//! ```
//!
//! # Paths
//!
//! Each item has one path, with one deliberate exception. The points, predicates, slopes, lines,
//! chords and [`CornerSides`] live at the crate root only (their modules are private). The
//! modules whose docs carry a proof or an algorithm are public and hold their items:
//! [`area_uv`], [`exact`], [`filtered_max`], [`pencil`], and [`area`], whose six most used
//! items are also re-exported at the root, where the rest of the workspace names them:
//! [`area_left_exact`], [`area_left_f64`], [`area_left_enclosure`],
//! [`area_left_enclosure_with_sides`], [`Enclosure`] and [`AREA_ERROR`] (so
//! `geom_predicates::area_left_exact` and `geom_predicates::area::area_left_exact` are the same
//! function; use the first). [`area::left_polygon_f64`], for drawing, and
//! [`area::area_left_closed_form_f64`], the unproven closed form for estimates, stay in their
//! module.

pub mod area;
pub mod area_uv;
mod chords;
mod corner_sides;
pub mod exact;
pub mod filtered_max;
mod orient;
pub mod pencil;
mod point;
mod slope;

pub use area::{
    AREA_ERROR, Enclosure, area_left_enclosure, area_left_enclosure_with_sides, area_left_exact,
    area_left_f64,
};
pub use chords::{special_chords, vertical_chord};
pub use corner_sides::CornerSides;
pub use orient::{Orientation, orient, orient_exact, orient_to};
pub use point::{Point, PointError, WELL_SCALED_MIN};
pub use slope::{DegenerateSegment, Line, Slope, compare_slopes};
