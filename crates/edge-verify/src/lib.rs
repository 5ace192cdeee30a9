//! Independent verification of a [`Certificate`].
//!
//! The verifier recomputes the count and the area of a certificate from scratch and checks the
//! claimed value. It deliberately shares no arithmetic with the engines: orientation is the sign
//! of the cross product, from an f64 filter with its own error bound and exact integers past it
//! ([`proof`]'s `orient`, not the `robust` crate), and the area comes from the
//! closed form of the notes (section 4) in slope-intercept form, `(h(m + b) - h(b)) / m` with
//! `h(u) = 0, u^2/2, u - 1/2` on `u < 0`, `[0, 1]`, `u > 1`, rather than from the kernel's polygon
//! clipping. Only the [`Point`] and [`Certificate`] types come from the kernel.
//!
//! ```
//! use edge_verify::verify;
//! use geom_predicates::Point;
//! use edge_core::{CandidateKind, Certificate, Side};
//! use num_rational::BigRational;
//! let p = |x, y| Point::new(x, y).unwrap();
//! let pts = [p(0.2, 0.3), p(0.6, 0.9)];
//! // y = 1/2 going right: the upper half is on the left, with one point of two: value 0.
//! let cert = Certificate {
//!     n: 2,
//!     through: [p(0.0, 0.5), p(1.0, 0.5)],
//!     side: Side::Left,
//!     count: 1,
//!     counts_on_line: false,
//!     area: BigRational::new(1.into(), 2.into()),
//!     value: BigRational::from_integer(0.into()),
//!     kind: CandidateKind::CornerPair,
//! };
//! assert!(verify(&pts, &cert).is_ok());
//! ```

mod pencil;
pub mod proof;

use edge_core::{Certificate, Side};
use geom_predicates::Point;
use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{One, Signed, Zero};
use std::fmt;

/// One thing a certificate claims that the recomputation does not confirm.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Mismatch {
    /// The certificate is for a different number of points.
    PointCount {
        /// In the certificate.
        claimed: usize,
        /// In the point set.
        actual: usize,
    },
    /// The two points do not define a line.
    DegenerateLine,
    /// The count of points on the side is wrong.
    Count {
        /// In the certificate.
        claimed: usize,
        /// Recomputed.
        actual: usize,
    },
    /// The area is wrong.
    Area {
        /// In the certificate.
        claimed: BigRational,
        /// Recomputed.
        actual: BigRational,
    },
    /// The value is not `|area - count / n|` of the recomputed area and count.
    Value {
        /// In the certificate.
        claimed: BigRational,
        /// Recomputed.
        actual: BigRational,
    },
}

impl fmt::Display for Mismatch {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Mismatch::PointCount { claimed, actual } => {
                write!(
                    f,
                    "n: the certificate says {claimed} points, the file has {actual}"
                )
            }
            Mismatch::DegenerateLine => {
                f.write_str("through: the two points coincide, so there is no line")
            }
            Mismatch::Count { claimed, actual } => {
                write!(f, "count: claimed {claimed}, recomputed {actual}")
            }
            Mismatch::Area { claimed, actual } => {
                write!(f, "area: claimed {claimed}, recomputed {actual}")
            }
            Mismatch::Value { claimed, actual } => {
                write!(f, "value: claimed {claimed}, recomputed {actual}")
            }
        }
    }
}

/// What the recomputation found.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Recomputed {
    /// The count of points on the certificate's side (with those on the line if it says so).
    pub count: usize,
    /// The exact area on that side.
    pub area: BigRational,
    /// `|area - count / n|`.
    pub value: BigRational,
}

fn r(v: f64) -> BigRational {
    BigRational::from_float(v).expect("points have finite coordinates")
}

fn h(u: &BigRational) -> BigRational {
    let half = BigRational::new(BigInt::one(), BigInt::from(2));
    if u.is_negative() {
        BigRational::zero()
    } else if *u <= BigRational::one() {
        u * u * &half
    } else {
        u - half
    }
}

/// The area of the unit square strictly left of the directed line `a -> b`, by the closed form.
pub fn area_left(a: Point, b: Point) -> Option<BigRational> {
    if a == b {
        return None;
    }
    let (ax, ay, bx, by) = (r(a.x()), r(a.y()), r(b.x()), r(b.y()));
    if ax == bx {
        let c = ax.clone();
        // Upward: the left part is x < c; downward: x > c.
        return Some(if by > ay { c } else { BigRational::one() - c });
    }
    let m = (&by - &ay) / (&bx - &ax);
    let intercept = &ay - &m * &ax;
    let below = if m.is_zero() {
        intercept.clamp(BigRational::zero(), BigRational::one())
    } else {
        (h(&(&m + &intercept)) - h(&intercept)) / &m
    };
    // Going right, left is above; going left, left is below.
    Some(if bx > ax {
        BigRational::one() - below
    } else {
        below
    })
}

/// Recomputes the certificate's count, area and value from the points alone.
pub fn recompute(points: &[Point], cert: &Certificate) -> Option<Recomputed> {
    let [a, b] = cert.through;
    let left_area = area_left(a, b)?;
    let want = match cert.side {
        Side::Left => std::cmp::Ordering::Greater,
        Side::Right => std::cmp::Ordering::Less,
    };
    let mut fallbacks = 0;
    let count = points
        .iter()
        .filter(|&&p| {
            let s = proof::orient(
                (a.x(), a.y()),
                (b.x(), b.y()),
                (p.x(), p.y()),
                &mut fallbacks,
            );
            s == want || (s.is_eq() && cert.counts_on_line)
        })
        .count();
    let area = match cert.side {
        Side::Left => left_area,
        Side::Right => BigRational::one() - left_area,
    };
    let n = BigInt::from(points.len().max(1));
    let value = (&area - BigRational::new(BigInt::from(count), n)).abs();
    Some(Recomputed { count, area, value })
}

/// Checks every claim of the certificate; `Err` lists each one that does not hold.
pub fn verify(points: &[Point], cert: &Certificate) -> Result<Recomputed, Vec<Mismatch>> {
    let mut wrong = Vec::new();
    if cert.n != points.len() {
        wrong.push(Mismatch::PointCount {
            claimed: cert.n,
            actual: points.len(),
        });
    }
    let Some(re) = recompute(points, cert) else {
        wrong.push(Mismatch::DegenerateLine);
        return Err(wrong);
    };
    if re.count != cert.count {
        wrong.push(Mismatch::Count {
            claimed: cert.count,
            actual: re.count,
        });
    }
    if re.area != cert.area {
        wrong.push(Mismatch::Area {
            claimed: cert.area.clone(),
            actual: re.area.clone(),
        });
    }
    if re.value != cert.value {
        wrong.push(Mismatch::Value {
            claimed: cert.value.clone(),
            actual: re.value.clone(),
        });
    }
    if wrong.is_empty() { Ok(re) } else { Err(wrong) }
}

#[cfg(test)]
mod tests {
    use super::*;
    use edge_core::CandidateKind;

    fn p(x: f64, y: f64) -> Point {
        Point::new(x, y).unwrap()
    }

    fn q(n: i64, d: i64) -> BigRational {
        BigRational::new(n.into(), d.into())
    }

    #[test]
    fn closed_form_area_matches_hand_values() {
        assert_eq!(area_left(p(0.0, 0.0), p(1.0, 1.0)), Some(q(1, 2)));
        assert_eq!(area_left(p(0.25, 0.0), p(0.25, 1.0)), Some(q(1, 4)));
        assert_eq!(area_left(p(0.25, 1.0), p(0.25, 0.0)), Some(q(3, 4)));
        assert_eq!(area_left(p(0.0, 0.5), p(0.5, 1.0)), Some(q(1, 8)));
        assert_eq!(area_left(p(1.0, 0.75), p(0.0, 0.25)), Some(q(1, 2)));
        assert_eq!(area_left(p(0.0, 1.0), p(1.0, 1.0)), Some(q(0, 1)));
        assert_eq!(area_left(p(0.5, 0.5), p(0.5, 0.5)), None);
    }

    #[test]
    fn the_closed_form_agrees_with_the_kernel_clipping() {
        let vals = [0.0, 0.1, 0.25, 0.5, 0.7, 1.0, 1e-300];
        for &a in &vals {
            for &b in &vals {
                for &c in &vals {
                    for &d in &vals {
                        let (s, t) = (p(a, b), p(c, d));
                        if s != t {
                            assert_eq!(
                                area_left(s, t),
                                Some(geom_predicates::area_left_exact(s, t))
                            );
                        }
                    }
                }
            }
        }
    }

    #[test]
    fn reports_every_wrong_claim() {
        let pts = [p(0.25, 0.75), p(0.75, 0.25)];
        let mut cert = Certificate {
            n: 2,
            through: [p(0.0, 0.5), p(1.0, 0.5)],
            side: Side::Left,
            count: 1,
            counts_on_line: false,
            area: q(1, 2),
            value: q(0, 1),
            kind: CandidateKind::CornerPair,
        };
        assert!(verify(&pts, &cert).is_ok());
        cert.count = 2;
        cert.area = q(1, 3);
        cert.n = 3;
        cert.value = q(1, 7);
        let errs = verify(&pts, &cert).unwrap_err();
        assert_eq!(errs.len(), 4, "{errs:?}");
        cert.through = [p(0.5, 0.5), p(0.5, 0.5)];
        assert!(
            verify(&pts, &cert)
                .unwrap_err()
                .contains(&Mismatch::DegenerateLine)
        );
    }
}
