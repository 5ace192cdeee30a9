//! The L-infinity star discrepancy `D*_N`, exactly, with the worst anchored box.
//!
//! # What it computes
//! `D*_N = sup over anchored boxes B of |area(B) - #(P in B) / N|`, the boxes being the open
//! `[0, x) x [0, y)` and the closed `[0, x] x [0, y]` for `(x, y)` in the unit square. (The
//! sup over half-open boxes alone is the same number: closed boxes are their limits.)
//!
//! It is a maximum over finitely many boxes: an open box can grow until its corner
//! coordinates reach a point coordinate or 1 without changing its count, which raises
//! `area - count/N`; a closed box can shrink until its corner coordinates are point
//! coordinates, which raises `count/N - area`. So
//!
//! ```text
//! D*_N = max( max over x in X+{1}, y in Y+{1} of  x y - C_open(x, y) / N,
//!             max over x in X,     y in Y     of  C_closed(x, y) / N - x y )
//! ```
//!
//! with `X`, `Y` the sets of point coordinates. The result is a rational in lowest terms,
//! with a certificate [`AnchoredBox`] that [`AnchoredBox::check`] re-verifies by counting.
//!
//! # Algorithm and invariant
//! Sweep the distinct `x` values upwards, keeping for each `y` rank the number of points
//! already passed. After inserting the points at `x_k`, one pass over the `y` ranks gives the
//! prefix counts that serve both the closed boxes at `x_k` (counts of `y_j <= y`) and the
//! open boxes at the next `x` value (counts of `y_j < y`): `O(N)` per `x` value, `O(N^2)` in
//! all, with no allocation in the loop.
//!
//! Each candidate value is first evaluated in f64 (`x*y` and `c/N` rounded, then one
//! subtraction: error at most `3 * 2^-54 < 2^-52`). A candidate is kept as a contender when
//! its float value is within `2 * 2^-52` of the best float value so far, which provably keeps
//! every box that can attain the exact maximum; contenders are compared exactly (exact
//! dyadic areas, `BigRational`) when their list grows long and at the end. So the answer is
//! exact however many near-ties a degenerate input produces; only the speed depends on it.
//!
//! Complexity: `O(N^2)` time, `O(N)` memory. Among boxes of equal value the canonical one is
//! reported (smallest `y`, then smallest `x`, then open before closed; see
//! `tracker`), as by [`star_discrepancy`](crate::star_discrepancy), the
//! `O(N log^2 N)` algorithm this sweep is the reference for.
//!
//! # Reference
//! H. Niederreiter, *Random Number Generation and Quasi-Monte Carlo Methods*, SIAM 1992,
//! ch. 2; the candidate grid is the one of E. Thiémard's and of Dobkin, Eppstein & Mitchell's
//! algorithms (*Computing the discrepancy with applications to supersampling patterns*, ACM
//! TOG 1996), which reach `O(N log^2 N)` with dynamic trees; this module keeps the simple
//! quadratic sweep as the reference, `crate::star_fast` has the `O(N log^2 N)` one.

use crate::tracker::{Tracker, preferred};
use crate::{BoxError, Point};
use geom_predicates::exact::rational;
use geom_predicates::exact::to_f64 as to_f64_nearest;
use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{Signed, Zero};

/// Whether an anchored box contains its upper edges.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum BoxKind {
    /// `[0, x) x [0, y)`: points on the upper edges are outside. The worst box of this kind
    /// has too few points: its value is `area - count / N`.
    Open,
    /// `[0, x] x [0, y]`: points on the upper edges are inside. The worst box of this kind
    /// has too many points: its value is `count / N - area`.
    Closed,
}

/// An anchored box with its exact count, area and discrepancy: a certificate anyone can
/// re-check with [`AnchoredBox::check`].
#[derive(Clone, Debug, PartialEq)]
pub struct AnchoredBox {
    /// The upper-right corner's `x`.
    pub x: f64,
    /// The upper-right corner's `y`.
    pub y: f64,
    /// Open or closed upper edges.
    pub kind: BoxKind,
    /// The number of points in the box (with multiplicity).
    pub count: usize,
    /// The exact area `x * y`.
    pub area: BigRational,
    /// `area - count/N` for an open box, `count/N - area` for a closed one, exactly.
    pub value: BigRational,
}

impl AnchoredBox {
    /// The box with corner `(x, y)` and the given kind, counted and evaluated exactly on
    /// `points` (`O(N)`).
    ///
    /// ```
    /// use box_discrepancy::{AnchoredBox, BoxKind, Point};
    /// let pts = [Point::new(0.5, 0.5).unwrap()];
    /// let b = AnchoredBox::evaluate(&pts, 0.5, 0.5, BoxKind::Closed);
    /// assert_eq!(b.count, 1);
    /// assert_eq!(b.value.to_string(), "3/4");
    /// ```
    pub fn evaluate(points: &[Point], x: f64, y: f64, kind: BoxKind) -> AnchoredBox {
        let count = points
            .iter()
            .filter(|p| match kind {
                BoxKind::Open => p.x() < x && p.y() < y,
                BoxKind::Closed => p.x() <= x && p.y() <= y,
            })
            .count();
        Self::from_count(x, y, kind, count, points.len())
    }

    pub(crate) fn from_count(x: f64, y: f64, kind: BoxKind, count: usize, n: usize) -> AnchoredBox {
        let area = rational(x) * rational(y);
        let frac = BigRational::new(BigInt::from(count), BigInt::from(n.max(1)));
        let value = match kind {
            BoxKind::Open => &area - frac,
            BoxKind::Closed => frac - &area,
        };
        AnchoredBox {
            x,
            y,
            kind,
            count,
            area,
            value,
        }
    }

    /// True when the count, area and value are those of this box on `points`.
    ///
    /// ```
    /// use box_discrepancy::{star_discrepancy, Point};
    /// let pts: Vec<Point> = sampling_patterns::halton(20);
    /// let d = star_discrepancy(&pts).unwrap();
    /// assert!(d.worst.check(&pts));
    /// ```
    pub fn check(&self, points: &[Point]) -> bool {
        *self == Self::evaluate(points, self.x, self.y, self.kind)
    }
}

/// The star discrepancy of a point set.
#[derive(Clone, Debug, PartialEq)]
pub struct StarDiscrepancy {
    /// The number of points `N`.
    pub n: usize,
    /// `D*_N` exactly, in lowest terms; equal to `worst.value`.
    pub value: BigRational,
    /// The f64 nearest to `value` (ties to even).
    pub value_f64: f64,
    /// A box that attains the maximum.
    pub worst: AnchoredBox,
}

/// The L-infinity star discrepancy `D*_N`, exactly, with a worst box, by the `O(N^2)`
/// sweep: the reference [`star_discrepancy`](crate::star_discrepancy) is held to.
///
/// Errors with [`BoxError::Empty`] for no points.
///
/// ```
/// use box_discrepancy::{star_discrepancy_quadratic as star_discrepancy, BoxKind, Point};
/// // One point at the centre: the closed box [0, 1/2]^2 holds it with area 1/4: 3/4.
/// let d = star_discrepancy(&[Point::new(0.5, 0.5).unwrap()]).unwrap();
/// assert_eq!(d.value.to_string(), "3/4");
/// assert_eq!((d.worst.x, d.worst.y, d.worst.kind), (0.5, 0.5, BoxKind::Closed));
/// ```
pub fn star_discrepancy_quadratic(points: &[Point]) -> Result<StarDiscrepancy, BoxError> {
    let n = points.len();
    if n == 0 {
        return Err(BoxError::Empty);
    }
    // Distinct y values ascending, and each point's y rank.
    let mut ys: Vec<f64> = points.iter().map(|p| p.y()).collect();
    ys.sort_unstable_by_key(|y| y.to_bits());
    ys.dedup();
    let rank = |y: f64| {
        ys.binary_search_by_key(&y.to_bits(), |v| v.to_bits())
            .expect("bug: y value missing from its own list")
    };
    let mut by_x: Vec<(f64, usize)> = points.iter().map(|p| (p.x(), rank(p.y()))).collect();
    by_x.sort_unstable_by_key(|&(x, r)| (x.to_bits(), r));
    let top_y_is_one = *ys.last().expect("n > 0") == 1.0;
    let cn: Vec<f64> = (0..=n).map(|c| c as f64 / n as f64).collect();
    let mut cnt = vec![0usize; ys.len()];
    let mut tr = Tracker::new(n);

    // The open box [0, x_min) x [0, 1) holds no point.
    let x_min = by_x[0].0;
    tr.offer(x_min, x_min, 1.0, BoxKind::Open, 0);

    let mut k = 0;
    let mut inserted = 0usize;
    while k < n {
        let xk = by_x[k].0;
        while k < n && by_x[k].0 == xk {
            cnt[by_x[k].1] += 1;
            k += 1;
            inserted += 1;
        }
        // The next x for open boxes: the next distinct x, or 1 after the last one (none if
        // the last x is 1 itself: that open box was the previous step's).
        let x_next = if k < n {
            Some(by_x[k].0)
        } else if xk < 1.0 {
            Some(1.0)
        } else {
            None
        };
        let xo = x_next.unwrap_or(f64::NAN); // NaN never passes the threshold test
        let mut c = 0usize;
        for (r, &y) in ys.iter().enumerate() {
            let before = c;
            c += cnt[r];
            let vc = cn[c] - xk * y;
            let vo = xo * y - cn[before];
            if vc >= tr.threshold {
                tr.offer(vc, xk, y, BoxKind::Closed, c);
            }
            if vo >= tr.threshold {
                tr.offer(vo, xo, y, BoxKind::Open, before);
            }
        }
        if let (false, Some(xo)) = (top_y_is_one, x_next) {
            tr.offer(xo - cn[inserted], xo, 1.0, BoxKind::Open, inserted);
        }
    }
    let worst = tr.finish();
    Ok(StarDiscrepancy {
        n,
        value_f64: to_f64_nearest(&worst.value),
        value: worst.value.clone(),
        worst,
    })
}

/// The star discrepancy by brute force, for testing: every corner in
/// `(X + {0, 1}) x (Y + {0, 1})`, open and closed, counted directly and compared exactly.
/// `O(N^3)` time; use it for small sets only.
///
/// ```
/// use box_discrepancy::{star_discrepancy, star_discrepancy_naive};
/// let p = sampling_patterns::uniform(12, 3);
/// assert_eq!(star_discrepancy_naive(&p).unwrap().value, star_discrepancy(&p).unwrap().value);
/// ```
pub fn star_discrepancy_naive(points: &[Point]) -> Result<StarDiscrepancy, BoxError> {
    let n = points.len();
    if n == 0 {
        return Err(BoxError::Empty);
    }
    let mut xs: Vec<f64> = points.iter().map(|p| p.x()).chain([0.0, 1.0]).collect();
    let mut ys: Vec<f64> = points.iter().map(|p| p.y()).chain([0.0, 1.0]).collect();
    for v in [&mut xs, &mut ys] {
        v.sort_unstable_by_key(|a| a.to_bits());
        v.dedup();
    }
    let mut best: Option<AnchoredBox> = None;
    for &x in &xs {
        for &y in &ys {
            for kind in [BoxKind::Open, BoxKind::Closed] {
                let b = AnchoredBox::evaluate(points, x, y, kind);
                let better = best
                    .as_ref()
                    .is_none_or(|w| b.value > w.value || (b.value == w.value && preferred(&b, w)));
                if better {
                    best = Some(b);
                }
            }
        }
    }
    let worst = best.expect("at least one corner");
    debug_assert!(!worst.value.is_negative() || worst.value.is_zero());
    Ok(StarDiscrepancy {
        n,
        value_f64: to_f64_nearest(&worst.value),
        value: worst.value.clone(),
        worst,
    })
}
