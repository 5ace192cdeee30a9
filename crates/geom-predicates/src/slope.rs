//! Exact slopes and lines: the comparison of the slopes of two segments (with a proven f64
//! filter), the exact [`Slope`] of a segment and the exact [`Line`] in normal form.

use crate::Point;
use crate::exact::U;
use crate::exact::{rational, to_common_scale};
use num_bigint::BigInt;
use num_integer::Integer;
use num_rational::BigRational;
use num_traits::{Signed, Zero};
use std::cmp::Ordering;
use std::fmt;

/// A segment whose two ends coincide has no slope.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct DegenerateSegment;

impl fmt::Display for DegenerateSegment {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("the two ends of the segment coincide, so it has no slope")
    }
}

impl std::error::Error for DegenerateSegment {}

/// Relative bound of the slope filter: the computed `dy1*dx2 - dy2*dx1` is within
/// `(4u + 16u^2)(|dy1*dx2| + |dy2*dx1|)` of the exact value when nothing underflows (three
/// roundings in each product, counting the two rounded differences, one in the subtraction);
/// `5u` also covers the rounding of the bound itself.
const SLOPE_FILTER: f64 = 5.0 * U;

/// The segment with its ends swapped if needed so that `dx >= 0`.
fn rightward(p: Point, q: Point) -> Result<(Point, Point), DegenerateSegment> {
    if p == q {
        Err(DegenerateSegment)
    } else if q.x() < p.x() {
        Ok((q, p))
    } else {
        Ok((p, q))
    }
}

/// Compares the slope of the line through `p1, q1` with that of the line through `p2, q2`.
///
/// Slopes are of undirected lines: `p -> q` and `q -> p` have the same slope, and a vertical
/// segment has slope `+infinity` (equal to every other vertical one). The answer is exact for
/// the binary64 inputs; a float filter decides almost every call, and big integers decide the
/// rest. The filter's bound: when nothing underflows (well-scaled points), the computed
/// `dy1*dx2 - dy2*dx1` is within `(4u + 16u^2)(|dy1*dx2| + |dy2*dx1|)` of the exact value
/// (three roundings in each product, counting the two rounded differences, one in the
/// subtraction), and `5u` times the sum also covers the rounding of the bound itself; a sign
/// is trusted only when the value is further from 0 than that.
///
/// ```
/// use geom_predicates::{compare_slopes, Point};
/// use std::cmp::Ordering;
/// let p = |x, y| Point::new(x, y).unwrap();
/// let flat = (p(0.0, 0.5), p(1.0, 0.5));
/// let up = (p(0.2, 0.1), p(0.1, 0.0)); // slope 1, written right to left
/// assert_eq!(compare_slopes(flat.0, flat.1, up.0, up.1), Ok(Ordering::Less));
/// let vertical = (p(0.3, 0.9), p(0.3, 0.1));
/// assert_eq!(compare_slopes(vertical.0, vertical.1, up.0, up.1), Ok(Ordering::Greater));
/// ```
pub fn compare_slopes(
    p1: Point,
    q1: Point,
    p2: Point,
    q2: Point,
) -> Result<Ordering, DegenerateSegment> {
    let (p1, q1) = rightward(p1, q1)?;
    let (p2, q2) = rightward(p2, q2)?;
    let v1 = p1.x() == q1.x();
    let v2 = p2.x() == q2.x();
    match (v1, v2) {
        (true, true) => return Ok(Ordering::Equal),
        (true, false) => return Ok(Ordering::Greater),
        (false, true) => return Ok(Ordering::Less),
        (false, false) => {}
    }
    if p1.is_well_scaled() && q1.is_well_scaled() && p2.is_well_scaled() && q2.is_well_scaled() {
        let a = (q1.y() - p1.y()) * (q2.x() - p2.x());
        let b = (q2.y() - p2.y()) * (q1.x() - p1.x());
        let det = a - b;
        let bound = SLOPE_FILTER * (a.abs() + b.abs());
        if det > bound {
            return Ok(Ordering::Greater);
        }
        if -det > bound {
            return Ok(Ordering::Less);
        }
        if a == 0.0 && b == 0.0 {
            // Both products are exact zeros only when both dy are exactly zero.
            return Ok(Ordering::Equal);
        }
    }
    Ok(compare_slopes_exact(p1, q1, p2, q2))
}

/// Big-integer slope comparison of two non-vertical segments already oriented with `dx > 0`.
fn compare_slopes_exact(p1: Point, q1: Point, p2: Point, q2: Point) -> Ordering {
    let (v, _) = to_common_scale(&[
        p1.x(),
        p1.y(),
        q1.x(),
        q1.y(),
        p2.x(),
        p2.y(),
        q2.x(),
        q2.y(),
    ]);
    let lhs = (&v[3] - &v[1]) * (&v[6] - &v[4]);
    let rhs = (&v[7] - &v[5]) * (&v[2] - &v[0]);
    lhs.cmp(&rhs)
}

/// The exact slope of a line: a reduced rational, or vertical (`+infinity`, the greatest).
#[derive(Clone, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Slope {
    /// `dy / dx` in lowest terms.
    Finite(BigRational),
    /// A vertical line.
    Vertical,
}

impl Slope {
    /// The slope of the line through `p` and `q`.
    ///
    /// ```
    /// use geom_predicates::{Point, Slope};
    /// use num_rational::BigRational;
    /// let p = |x, y| Point::new(x, y).unwrap();
    /// let s = Slope::through(p(0.0, 0.0), p(0.5, 0.25)).unwrap();
    /// assert_eq!(s, Slope::Finite(BigRational::new(1.into(), 2.into())));
    /// ```
    pub fn through(p: Point, q: Point) -> Result<Slope, DegenerateSegment> {
        if p == q {
            return Err(DegenerateSegment);
        }
        if p.x() == q.x() {
            return Ok(Slope::Vertical);
        }
        Ok(Slope::Finite(
            (rational(q.y()) - rational(p.y())) / (rational(q.x()) - rational(p.x())),
        ))
    }
}

/// A line `a x + b y = c` with integer coefficients in normal form: `gcd(a, b, c) = 1` and the
/// first non-zero of `(a, b)` positive. Two lines are equal exactly when their normal forms are.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct Line {
    a: BigInt,
    b: BigInt,
    c: BigInt,
}

impl Line {
    /// The line through two distinct points.
    ///
    /// ```
    /// use geom_predicates::{Line, Point};
    /// let p = |x, y| Point::new(x, y).unwrap();
    /// let l1 = Line::through(p(0.0, 0.0), p(0.5, 0.5)).unwrap();
    /// let l2 = Line::through(p(1.0, 1.0), p(0.25, 0.25)).unwrap();
    /// assert_eq!(l1, l2);
    /// ```
    pub fn through(p: Point, q: Point) -> Result<Line, DegenerateSegment> {
        if p == q {
            return Err(DegenerateSegment);
        }
        // With x = X 2^e the line through the scaled points is a X + b Y = c, that is
        // a x + b y = c 2^e; keep the equation integral by moving the power of two to the side
        // where it is a whole number.
        let (v, e) = to_common_scale(&[p.x(), p.y(), q.x(), q.y()]);
        let a = &v[3] - &v[1];
        let b = &v[0] - &v[2];
        let c = &a * &v[0] + &b * &v[1];
        let (a, b, c) = if e <= 0 {
            let s = (-e) as usize;
            (a << s, b << s, c)
        } else {
            (a, b, c << (e as usize))
        };
        Ok(Line::normalise(a, b, c))
    }

    fn normalise(a: BigInt, b: BigInt, c: BigInt) -> Line {
        let g = a.gcd(&b).gcd(&c);
        let (mut a, mut b, mut c) = (a / &g, b / &g, c / &g);
        if a.is_negative() || (a.is_zero() && b.is_negative()) {
            a = -a;
            b = -b;
            c = -c;
        }
        Line { a, b, c }
    }

    /// The coefficients `(a, b, c)` of `a x + b y = c`.
    pub fn coefficients(&self) -> (&BigInt, &BigInt, &BigInt) {
        (&self.a, &self.b, &self.c)
    }

    /// The exact slope of the line.
    pub fn slope(&self) -> Slope {
        if self.b.is_zero() {
            Slope::Vertical
        } else {
            Slope::Finite(BigRational::new(-self.a.clone(), self.b.clone()))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p(x: f64, y: f64) -> Point {
        Point::new(x, y).unwrap()
    }

    #[test]
    fn degenerate_segments_are_errors() {
        let a = p(0.5, 0.5);
        assert_eq!(
            compare_slopes(a, a, p(0.0, 0.0), p(1.0, 1.0)),
            Err(DegenerateSegment)
        );
        assert_eq!(Slope::through(a, a), Err(DegenerateSegment));
        assert!(Line::through(a, a).is_err());
    }

    #[test]
    fn direction_does_not_matter_and_verticals_are_the_greatest() {
        let (a, b) = (p(0.1, 0.2), p(0.4, 0.9));
        assert_eq!(compare_slopes(a, b, b, a), Ok(Ordering::Equal));
        let (v1, v2) = (p(0.3, 0.0), p(0.3, 1.0));
        assert_eq!(compare_slopes(v1, v2, v2, v1), Ok(Ordering::Equal));
        assert_eq!(compare_slopes(v1, v2, a, b), Ok(Ordering::Greater));
        assert_eq!(compare_slopes(a, b, v2, v1), Ok(Ordering::Less));
    }

    #[test]
    fn collinear_segments_share_their_slope() {
        let third = 1.0 / 3.0;
        let (a, b, c) = (p(0.0, 0.0), p(third, third), p(1.0, 1.0));
        assert_eq!(compare_slopes(a, b, b, c), Ok(Ordering::Equal));
        assert_eq!(
            compare_slopes(a, c, p(0.5, 0.0), p(1.0, 0.5)),
            Ok(Ordering::Equal)
        );
    }

    #[test]
    fn tiny_and_huge_slopes_are_ordered_exactly() {
        let e = 2f64.powi(-60);
        let flat = (p(0.0, 0.5), p(1.0, 0.5));
        let tiny = (p(0.0, 0.0), p(1.0, e));
        let tiny_neg = (p(0.0, e), p(1.0, 0.0));
        let huge = (p(0.0, 0.0), p(e, 1.0));
        let huge_neg = (p(e, 0.0), p(0.0, 1.0));
        let vertical = (p(0.5, 0.0), p(0.5, 1.0));
        for (s, t, want) in [
            (tiny, flat, Ordering::Greater),
            (tiny_neg, flat, Ordering::Less),
            (huge, vertical, Ordering::Less),
            (huge_neg, huge, Ordering::Less),
        ] {
            assert_eq!(
                compare_slopes(s.0, s.1, t.0, t.1),
                Ok(want),
                "{s:?} vs {t:?}"
            );
        }
    }

    #[test]
    fn one_ulp_difference_in_slope_is_seen() {
        let y: f64 = 0.7;
        let y_up = f64::from_bits(y.to_bits() + 1);
        let r = compare_slopes(p(0.1, 0.1), p(0.9, y), p(0.1, 0.1), p(0.9, y_up));
        assert_eq!(r, Ok(Ordering::Less));
        // In decimal these two segments are parallel; in binary64 they are not, and the exact
        // slopes decide.
        let (a, b, c, d) = (p(0.2, 0.3), p(0.6, 0.7), p(0.3, 0.4), p(0.7, 0.8));
        let exact = Slope::through(a, b)
            .unwrap()
            .cmp(&Slope::through(c, d).unwrap());
        assert_ne!(exact, Ordering::Equal);
        assert_eq!(compare_slopes(a, b, c, d), Ok(exact));
    }

    #[test]
    fn agrees_with_exact_slopes_on_non_dyadic_inputs() {
        let vals = [0.0, 0.1, 0.2, 0.3, 0.7, 1.0, 1e-300, 1.0 - f64::EPSILON];
        for &a in &vals {
            for &b in &vals {
                for &c in &vals {
                    let (p1, q1, p2, q2) = (p(a, b), p(c, 0.5), p(b, c), p(0.3, a));
                    if p1 == q1 || p2 == q2 {
                        continue;
                    }
                    let expected = Slope::through(p1, q1)
                        .unwrap()
                        .cmp(&Slope::through(p2, q2).unwrap());
                    assert_eq!(
                        compare_slopes(p1, q1, p2, q2),
                        Ok(expected),
                        "{p1:?} {q1:?} {p2:?} {q2:?}"
                    );
                }
            }
        }
    }

    #[test]
    fn line_normal_form_identifies_equal_lines() {
        let l = Line::through(p(0.0, 0.25), p(1.0, 0.75)).unwrap();
        let m = Line::through(p(0.5, 0.5), p(0.25, 0.375)).unwrap();
        assert_eq!(l, m);
        let (a, b, c) = l.coefficients();
        // y = x/2 + 1/4  <=>  2x - 4y = -1  <=>  normal form (2, -4, -1)
        assert_eq!(
            (a.clone(), b.clone(), c.clone()),
            (2.into(), (-4).into(), (-1).into())
        );
        assert_eq!(
            l.slope(),
            Slope::Finite(BigRational::new(1.into(), 2.into()))
        );
        let v = Line::through(p(0.3, 0.0), p(0.3, 1.0)).unwrap();
        assert_eq!(v.slope(), Slope::Vertical);
        assert_ne!(
            v,
            Line::through(p(0.3, 0.0), p(0.30000000000000004, 1.0)).unwrap()
        );
    }
}
