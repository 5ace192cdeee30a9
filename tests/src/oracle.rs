//! An independent maximality oracle for small N: the exact edge discrepancy by brute force,
//! sharing NO code with the kernel or the engines (not `Point`, not `orient`, not the area,
//! not `special_chords`, not `BestLine`), written from the mathematics notes alone.
//!
//! Every engine is otherwise held to `naive`, which shares the candidate set, the chords, the
//! running maximum and the area with the others; a candidate missing from the kernel would
//! pass that whole suite. This oracle enumerates its own candidates and evaluates each one
//! with its own exact arithmetic:
//!
//! - coordinates: the binary64 values as exact rationals (`BigRational::from_float`);
//! - candidates (notes, section 2): the line through every two distinct points of P and the
//!   four corners; for each point p = (x, y) and each corner, the chord with midpoint p and
//!   its ends on the two sides at that corner, where it exists (both ends in the square:
//!   for corner (0, 0) the ends are (2x, 0) and (0, 2y), for (1, 0) they are (2x - 1, 0) and
//!   (1, 2y), for (1, 1) (2x - 1, 1) and (1, 2y - 1), for (0, 1) (2x, 1) and (0, 2y - 1));
//!   and the vertical line through every x_i and through x = 0 and x = 1 (the 1-D
//!   discrepancy of the x coordinates, section 3);
//! - counts: the sign of the exact cross product `(b - a) x (p - a)`: `C_open` the points
//!   strictly left of `a -> b`, `C_closed` those left or on it;
//! - area: the unit square clipped to the closed left half-plane (Sutherland-Hodgman, exact
//!   intersection points) and the shoelace formula;
//! - `d(L) = max(A - C_open / N, C_closed / N - A)` (section 1) and `D` its maximum.
//!
//! Complexity O(N^3) big-rational operations: for N up to about 12 in property tests.

use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{One, Signed, Zero};
use std::collections::BTreeSet;

type Q = BigRational;
type P = (Q, Q);

fn q(f: f64) -> Q {
    Q::from_float(f).expect("finite coordinates")
}

fn int(n: i64) -> Q {
    Q::from_integer(BigInt::from(n))
}

/// `(b - a) x (p - a)`: positive when `p` is left of `a -> b`.
fn cross(a: &P, b: &P, p: &P) -> Q {
    (&b.0 - &a.0) * (&p.1 - &a.1) - (&b.1 - &a.1) * (&p.0 - &a.0)
}

/// The area of the unit square left of (or on) the directed line `a -> b`.
fn area_left(a: &P, b: &P) -> Q {
    let square: Vec<P> = [(0, 0), (1, 0), (1, 1), (0, 1)]
        .iter()
        .map(|&(x, y)| (int(x), int(y)))
        .collect();
    let mut kept: Vec<P> = Vec::new();
    for i in 0..square.len() {
        let (u, v) = (&square[i], &square[(i + 1) % square.len()]);
        let (su, sv) = (cross(a, b, u), cross(a, b, v));
        if !su.is_negative() {
            kept.push(u.clone());
        }
        if (su.is_negative() && sv.is_positive()) || (su.is_positive() && sv.is_negative()) {
            // The crossing u + t (v - u) with t = su / (su - sv).
            let t = &su / (&su - &sv);
            kept.push((&u.0 + &t * (&v.0 - &u.0), &u.1 + &t * (&v.1 - &u.1)));
        }
    }
    let mut twice = Q::zero();
    for i in 0..kept.len() {
        let (u, v) = (&kept[i], &kept[(i + 1) % kept.len()]);
        twice += &u.0 * &v.1 - &v.0 * &u.1;
    }
    twice / int(2)
}

/// The candidate lines of the notes, as pairs of distinct exact points.
fn candidates(points: &[P]) -> Vec<(P, P)> {
    candidates_with(points, true)
}

/// The candidates, with or without the special-slope chords (without: only for the test that
/// shows the chords matter).
fn candidates_with(points: &[P], chords: bool) -> Vec<(P, P)> {
    let (zero, one) = (Q::zero(), Q::one());
    let corners: Vec<P> = vec![
        (zero.clone(), zero.clone()),
        (one.clone(), zero.clone()),
        (one.clone(), one.clone()),
        (zero.clone(), one.clone()),
    ];
    let all: Vec<P> = points
        .iter()
        .chain(&corners)
        .cloned()
        .collect::<BTreeSet<P>>()
        .into_iter()
        .collect();
    let mut lines = Vec::new();
    for i in 0..all.len() {
        for j in i + 1..all.len() {
            lines.push((all[i].clone(), all[j].clone()));
        }
    }
    let inside = |v: &Q| !v.is_negative() && v <= &one;
    let distinct: BTreeSet<P> = points.iter().cloned().collect();
    for (x, y) in distinct.iter().filter(|_| chords) {
        let (x2, y2) = (x * int(2), y * int(2));
        let chords = [
            ((x2.clone(), zero.clone()), (zero.clone(), y2.clone())),
            ((&x2 - &one, zero.clone()), (one.clone(), y2.clone())),
            ((&x2 - &one, one.clone()), (one.clone(), &y2 - &one)),
            ((x2.clone(), one.clone()), (zero.clone(), &y2 - &one)),
        ];
        for (e, f) in chords {
            if inside(&e.0) && inside(&e.1) && inside(&f.0) && inside(&f.1) && e != f {
                lines.push((e, f));
            }
        }
    }
    let xs: BTreeSet<Q> = distinct
        .iter()
        .map(|p| p.0.clone())
        .chain([zero.clone(), one.clone()])
        .collect();
    for x in xs {
        lines.push(((x.clone(), zero.clone()), (x, one.clone())));
    }
    lines
}

/// `d(L)` of the line `a -> b` for the multiset `points`.
fn line_value(points: &[P], a: &P, b: &P) -> Q {
    let n = int(points.len() as i64);
    let (mut open, mut closed) = (0i64, 0i64);
    for p in points {
        let s = cross(a, b, p);
        if s.is_positive() {
            open += 1;
            closed += 1;
        } else if s.is_zero() {
            closed += 1;
        }
    }
    let area = area_left(a, b);
    let below = &area - int(open) / &n;
    let above = int(closed) / &n - &area;
    below.max(above)
}

/// The exact edge discrepancy of the points `(x, y)` (finite, in the unit square, at least
/// one), by brute force over the notes' candidate lines.
///
/// ```
/// // One point at the centre: the vertical through it, counting it, has area 1/2 and count
/// // 1 of 1.
/// let d = edisc_tests::oracle::edge_discrepancy(&[(0.5, 0.5)]);
/// assert_eq!(d, num_rational::BigRational::new(1.into(), 2.into()));
/// ```
pub fn edge_discrepancy(points: &[(f64, f64)]) -> BigRational {
    assert!(!points.is_empty(), "the oracle needs at least one point");
    let pts: Vec<P> = points.iter().map(|&(x, y)| (q(x), q(y))).collect();
    candidates(&pts)
        .iter()
        .map(|(a, b)| line_value(&pts, a, b))
        .max()
        .expect("there are always candidate lines")
}

#[cfg(test)]
mod tests {
    use super::*;

    fn half() -> Q {
        Q::new(BigInt::from(1), BigInt::from(2))
    }

    #[test]
    fn areas_of_the_halves_and_a_corner_triangle() {
        let p = |x: f64, y: f64| (q(x), q(y));
        // y = 1/2 going right: the upper half.
        assert_eq!(area_left(&p(0.0, 0.5), &p(1.0, 0.5)), half());
        // The diagonal from (0, 0) to (1, 1): the upper-left triangle.
        assert_eq!(area_left(&p(0.0, 0.0), &p(1.0, 1.0)), half());
        // From (0.5, 1) to (0, 0.5): the triangle at (0, 1) is on the right; left is 7/8.
        assert_eq!(
            area_left(&p(0.5, 1.0), &p(0.0, 0.5)),
            Q::new(7.into(), 8.into())
        );
        // The line x = 2 misses the square: going up, all of it is on the left; going down,
        // none of it.
        assert_eq!(area_left(&p(2.0, 0.0), &p(2.0, 1.0)), Q::one());
        assert_eq!(area_left(&p(2.0, 1.0), &p(2.0, 0.0)), Q::zero());
    }

    #[test]
    fn the_special_chords_are_candidates_that_matter() {
        // One point p = (1/4, 3/4). The chord with midpoint p from (0, 1/2) to (1/2, 1) cuts
        // off the corner triangle at (0, 1) of area 1/8 with p on the line: on the triangle's
        // side, counting p, d = C_closed / N - A = 1 - 1/8 = 7/8. The best line through p and a
        // corner cuts off 1/6 (through (0, 0) or (1, 1)): 5/6; the vertical, 3/4. Without the
        // chords the oracle would miss the maximum.
        let pts = [(q(0.25), q(0.75))];
        let best = |chords: bool| {
            candidates_with(&pts, chords)
                .iter()
                .map(|(a, b)| line_value(&pts, a, b))
                .max()
                .unwrap()
        };
        assert_eq!(best(true), Q::new(7.into(), 8.into()));
        assert_eq!(best(false), Q::new(5.into(), 6.into()));
        assert_eq!(edge_discrepancy(&[(0.25, 0.75)]), best(true));
    }

    #[test]
    fn values_derived_by_hand() {
        // A corner point: the bottom edge has area 1 on its left and the point on it: D = 1.
        assert_eq!(edge_discrepancy(&[(0.0, 0.0)]), Q::one());
        // Two points at the centre: a half-plane holding the centre has area at least 1/2 and
        // count 1, one missing it area at most 1/2 and count 0, so d <= 1/2, reached by any
        // line through the centre: D = 1/2.
        assert_eq!(edge_discrepancy(&[(0.5, 0.5), (0.5, 0.5)]), half());
    }
}
