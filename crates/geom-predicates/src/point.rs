//! The validated input point: finite binary64 coordinates in the closed unit square.

use std::fmt;

/// Smallest non-zero coordinate for which the fast floating-point paths are proven.
///
/// Every coordinate that is `0` or at least `2^-300` is a multiple of `2^-352`, so every
/// difference of two such coordinates is `0` or at least `2^-352`, and every product of two
/// differences is `0` or at least `2^-704`: no intermediate value of the filters underflows,
/// which is what the relative-error model behind their bounds needs. Points with a smaller
/// non-zero coordinate (down to subnormals) are still handled exactly, on the slower
/// big-integer path.
pub const WELL_SCALED_MIN: f64 = 4.909093465297727e-91; // 2^-300

/// A point of the closed unit square `[0, 1] x [0, 1]`.
///
/// Invariant: both coordinates are finite and in `[0, 1]`; `-0.0` is stored as `0.0`.
/// The coordinates are exact binary64 values: every predicate in this crate treats them as the
/// dyadic rationals they are.
///
/// ```
/// use geom_predicates::Point;
/// let p = Point::new(0.25, 1.0).unwrap();
/// assert_eq!((p.x(), p.y()), (0.25, 1.0));
/// assert!(Point::new(f64::NAN, 0.5).is_err());
/// assert!(Point::new(1.5, 0.5).is_err());
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Point {
    x: f64,
    y: f64,
}

// No NaN and no -0.0 can be stored, so `==` on the coordinates is a total equivalence and the
// bit patterns order like the values (all are non-negative).
impl Eq for Point {}

impl std::hash::Hash for Point {
    fn hash<H: std::hash::Hasher>(&self, state: &mut H) {
        self.x.to_bits().hash(state);
        self.y.to_bits().hash(state);
    }
}

impl PartialOrd for Point {
    fn partial_cmp(&self, other: &Self) -> Option<std::cmp::Ordering> {
        Some(self.cmp(other))
    }
}

/// Lexicographic by `(x, y)`.
impl Ord for Point {
    fn cmp(&self, other: &Self) -> std::cmp::Ordering {
        (self.x.to_bits(), self.y.to_bits()).cmp(&(other.x.to_bits(), other.y.to_bits()))
    }
}

/// Why a coordinate pair is not a [`Point`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PointError {
    /// A coordinate is NaN.
    NotANumber,
    /// A coordinate is infinite.
    Infinite,
    /// A coordinate is finite but outside `[0, 1]`.
    OutOfRange,
}

impl fmt::Display for PointError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            PointError::NotANumber => "coordinate is NaN",
            PointError::Infinite => "coordinate is infinite",
            PointError::OutOfRange => "coordinate is outside the unit interval [0, 1]",
        })
    }
}

impl std::error::Error for PointError {}

/// `(x, y)` as a [`Point`], validated as by [`Point::new`].
///
/// ```
/// use geom_predicates::{Point, PointError};
/// let p = Point::try_from((0.25, 0.5)).unwrap();
/// assert_eq!(p.to_pair(), (0.25, 0.5));
/// let bad: Result<Point, PointError> = (0.5, 1.5).try_into();
/// assert!(bad.is_err());
/// ```
impl TryFrom<(f64, f64)> for Point {
    type Error = PointError;

    fn try_from((x, y): (f64, f64)) -> Result<Point, PointError> {
        Point::new(x, y)
    }
}

fn check(c: f64) -> Result<f64, PointError> {
    if c.is_nan() {
        Err(PointError::NotANumber)
    } else if c.is_infinite() {
        Err(PointError::Infinite)
    } else if !(0.0..=1.0).contains(&c) {
        Err(PointError::OutOfRange)
    } else {
        // `+ 0.0` turns -0.0 into +0.0 and leaves every other value unchanged.
        Ok(c + 0.0)
    }
}

impl Point {
    /// The corners of the unit square in counter-clockwise order, starting at the origin.
    pub const CORNERS: [Point; 4] = [
        Point { x: 0.0, y: 0.0 },
        Point { x: 1.0, y: 0.0 },
        Point { x: 1.0, y: 1.0 },
        Point { x: 0.0, y: 1.0 },
    ];

    /// The six lines through two corners of the square, as directed pairs of
    /// [`CORNERS`](Point::CORNERS): the four edges counter-clockwise (`0 -> 1`, `1 -> 2`,
    /// `2 -> 3`, `3 -> 0`, the square on their left), then the diagonals `0 -> 2` and `1 -> 3`.
    ///
    /// Invariant: every unordered pair of distinct corners appears exactly once. These are the
    /// candidate lines of kind corner pair (notes, section 2), the ones no pivot-based engine
    /// sees; every engine and search offers them from this list, in this order.
    ///
    /// ```
    /// use geom_predicates::Point;
    /// let [a, b] = Point::CORNER_PAIRS[4];
    /// assert_eq!((a.to_pair(), b.to_pair()), ((0.0, 0.0), (1.0, 1.0)));
    /// ```
    pub const CORNER_PAIRS: [[Point; 2]; 6] = {
        let c = Point::CORNERS;
        [
            [c[0], c[1]],
            [c[1], c[2]],
            [c[2], c[3]],
            [c[3], c[0]],
            [c[0], c[2]],
            [c[1], c[3]],
        ]
    };

    /// Validates a coordinate pair.
    pub fn new(x: f64, y: f64) -> Result<Point, PointError> {
        Ok(Point {
            x: check(x)?,
            y: check(y)?,
        })
    }

    /// The x coordinate, in `[0, 1]`.
    #[inline]
    pub fn x(self) -> f64 {
        self.x
    }

    /// The y coordinate, in `[0, 1]`.
    #[inline]
    pub fn y(self) -> f64 {
        self.y
    }

    /// True when both coordinates are `0` or at least [`WELL_SCALED_MIN`], so that the float
    /// filters of this crate are proven for this point.
    #[inline]
    pub fn is_well_scaled(self) -> bool {
        (self.x == 0.0 || self.x >= WELL_SCALED_MIN) && (self.y == 0.0 || self.y >= WELL_SCALED_MIN)
    }

    /// The coordinates as a pair.
    #[inline]
    pub fn to_pair(self) -> (f64, f64) {
        (self.x, self.y)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn corner_pairs_are_every_pair_of_distinct_corners_once() {
        let mut seen = Vec::new();
        for [a, b] in Point::CORNER_PAIRS {
            assert_ne!(a, b);
            let (i, j) = (
                Point::CORNERS.iter().position(|&c| c == a).unwrap(),
                Point::CORNERS.iter().position(|&c| c == b).unwrap(),
            );
            seen.push((i.min(j), i.max(j)));
        }
        seen.sort_unstable();
        seen.dedup();
        assert_eq!(seen, [(0, 1), (0, 2), (0, 3), (1, 2), (1, 3), (2, 3)]);
    }

    #[test]
    fn rejects_bad_coordinates_with_their_reason() {
        assert_eq!(Point::new(f64::NAN, 0.0), Err(PointError::NotANumber));
        assert_eq!(Point::new(0.0, f64::INFINITY), Err(PointError::Infinite));
        assert_eq!(Point::new(-1e-300, 0.0), Err(PointError::OutOfRange));
        assert_eq!(
            Point::new(0.0, 1.0 + f64::EPSILON),
            Err(PointError::OutOfRange)
        );
    }

    #[test]
    fn accepts_the_closed_square_and_normalises_negative_zero() {
        let p = Point::new(-0.0, 1.0).unwrap();
        assert!(p.x().is_sign_positive());
        assert_eq!(p.to_pair(), (0.0, 1.0));
        assert!(Point::new(f64::from_bits(1), 0.5).is_ok());
    }

    #[test]
    fn well_scaled_threshold_is_two_to_minus_300() {
        assert_eq!(WELL_SCALED_MIN, 2f64.powi(-300));
        assert!(Point::new(WELL_SCALED_MIN, 0.0).unwrap().is_well_scaled());
        let tiny = WELL_SCALED_MIN / 2.0;
        assert!(!Point::new(tiny, 0.5).unwrap().is_well_scaled());
        assert!(!Point::new(0.5, f64::from_bits(1)).unwrap().is_well_scaled());
    }
}
