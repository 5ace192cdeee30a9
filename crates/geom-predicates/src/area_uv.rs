//! The area of the unit square below the line `y = u (1 - x) + v x`, as a proven f64 enclosure.
//!
//! This is the area function of the branch and bound over lines (`line-bound`): a line with
//! `|slope| <= 1` is given by its heights `u` at `x = 0` and `v` at `x = 1`, and the area of the
//! square below it is `A(u, v) = integral over [0, 1] of clamp(u (1 - x) + v x, 0, 1) dx`
//! (notes, section 6). It is nondecreasing in `u` and in `v`, and symmetric (`A(u, v) = A(v, u)`,
//! reflect `x -> 1 - x`). With `a = min(u, v)` and `b = max(u, v)`:
//!
//! | case | `A` | why |
//! |---|---|---|
//! | `b <= 0` | `0` | the line is on or below the square |
//! | `a >= 1` | `1` | on or above it |
//! | `0 <= a`, `b <= 1` | `(a + b) / 2` | a trapezoid |
//! | `a < 0 <= b <= 1` | `b^2 / (2 (b - a))` | the triangle over `[x0, 1]`, `x0 = -a / (b - a)` |
//! | `0 <= a <= 1 < b` | `1 - (1 - a)^2 / (2 (b - a))` | the complement of the triangle above, by `A(a, b) = 1 - A(1 - b, 1 - a)` (reflect `y -> 1 - y`) |
//! | `a < 0`, `b > 1` | `(b - 1/2) / (b - a)` | `(h(b) - h(a)) / (b - a)` with `h` of notes section 4 |
//!
//! # The float bound
//! Every formula is evaluated with no cancellation: `b - a > 0` is a difference of numbers of
//! opposite signs or a difference `>= b - 1 > 0`, and `1 - a` is a difference of numbers of
//! opposite signs. Each case rounds at most five times (`1 - a`, the square, `b - a`, the
//! quotient, `1 - q`), each operation with relative error at most `u = 2^-53`; the quotients are
//! at most `1` (at most `1/2` where `1 - q` follows) and carry a relative error below `4.01u`
//! (products and quotients of at most four rounded factors), so the computed value is within
//! `4.01u + u < 6u` of `A`. An underflow in `b * b` (only for `b < 2^-511`) leaves
//! an absolute error below `b / 2 < 2^-512`. [`AREA_UV_ERROR`] `= 16u` is therefore a proven
//! bound for every finite `u`, `v` with `|u|, |v| <= 2`, and the enclosure widens by it (the
//! widening itself rounds by at most `u`, inside the slack) and clamps to `[0, 1]`, which
//! contains `A`.

use crate::area::Enclosure;
use crate::exact::U;

/// Proven bound on `|area_below_uv_f64(u, v) - A(u, v)|` for `|u|, |v| <= 2`: `16 * 2^-53`.
pub const AREA_UV_ERROR: f64 = 16.0 * U;

/// The f64 area of the unit square below `y = u (1 - x) + v x`, within [`AREA_UV_ERROR`] of the
/// exact value for finite `|u|, |v| <= 2` (module doc).
#[inline]
pub fn area_below_uv_f64(u: f64, v: f64) -> f64 {
    let (a, b) = if u <= v { (u, v) } else { (v, u) };
    if b <= 0.0 {
        0.0
    } else if a >= 1.0 {
        1.0
    } else if a >= 0.0 {
        if b <= 1.0 {
            0.5 * (a + b)
        } else {
            let t = 1.0 - a;
            1.0 - (t * t) / (2.0 * (b - a))
        }
    } else if b <= 1.0 {
        (b * b) / (2.0 * (b - a))
    } else {
        (b - 0.5) / (b - a)
    }
}

/// A proven enclosure of the area of the unit square below `y = u (1 - x) + v x`, for finite
/// `|u|, |v| <= 2` (module doc). Exact (a point interval) when the line is horizontal or misses
/// the square's interior.
///
/// ```
/// use geom_predicates::area_uv::area_below_uv_enclosure;
/// // The diagonal y = x halves the square.
/// let e = area_below_uv_enclosure(0.0, 1.0);
/// assert!(e.contains(0.5) && e.hi - e.lo < 1e-14);
/// // y = 1/4 + x/2: a trapezoid of area 1/2.
/// assert!(area_below_uv_enclosure(0.25, 0.75).contains(0.5));
/// ```
#[inline]
pub fn area_below_uv_enclosure(u: f64, v: f64) -> Enclosure {
    if u == v {
        let c = u.clamp(0.0, 1.0);
        return Enclosure { lo: c, hi: c };
    }
    let (a, b) = if u <= v { (u, v) } else { (v, u) };
    if b <= 0.0 || a >= 1.0 {
        let c = if b <= 0.0 { 0.0 } else { 1.0 };
        return Enclosure { lo: c, hi: c };
    }
    let f = area_below_uv_f64(u, v);
    Enclosure {
        lo: (f - AREA_UV_ERROR).max(0.0),
        hi: (f + AREA_UV_ERROR).min(1.0),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::exact::{rational, to_f64};
    use crate::{Point, area_left_exact};
    use num_bigint::BigInt;
    use num_rational::BigRational;
    use num_traits::{One, Zero};

    /// The exact area below the line, from the integral of the clamped line written out
    /// piece by piece (no shared code with the float formula): the line crosses `y = 0` at
    /// `x0` and `y = 1` at `x1`; integrate 0, the line, and 1 over the pieces of `[0, 1]`.
    fn exact(u: f64, v: f64) -> BigRational {
        let (u, v) = (rational(u), rational(v));
        let zero = BigRational::zero();
        let one = BigRational::one();
        let clamp01 = |t: BigRational| t.max(zero.clone()).min(one.clone());
        if u == v {
            return clamp01(u);
        }
        let s = &v - &u;
        // Breakpoints where the line meets 0 and 1, clamped into [0, 1], sorted.
        let mut xs = vec![zero.clone(), one.clone()];
        for level in [zero.clone(), one.clone()] {
            let x = (&level - &u) / &s;
            if x > zero && x < one {
                xs.push(x);
            }
        }
        xs.sort();
        let two = BigRational::from_integer(BigInt::from(2));
        let mut total = BigRational::zero();
        for w in xs.windows(2) {
            let (x0, x1) = (&w[0], &w[1]);
            let mid = (x0 + x1) / &two;
            let at = |x: &BigRational| &u + &s * x;
            let height = at(&mid);
            let piece = if height <= zero {
                zero.clone()
            } else if height >= one {
                x1 - x0
            } else {
                // The line is inside [0, 1] on the whole piece: a trapezoid.
                (at(x0) + at(x1)) / &two * (x1 - x0)
            };
            total += piece;
        }
        total
    }

    fn check(u: f64, v: f64) {
        let want = exact(u, v);
        let e = area_below_uv_enclosure(u, v);
        let w = to_f64(&want);
        assert!(
            e.lo <= w && w <= e.hi,
            "A({u}, {v}) = {want} ~ {w} not in {e:?}"
        );
        // Also against the rationals themselves, not only their rounding.
        assert!(
            rational(e.lo) <= want && want <= rational(e.hi),
            "({u}, {v})"
        );
        assert!((area_below_uv_f64(u, v) - w).abs() <= AREA_UV_ERROR);
    }

    #[test]
    fn every_case_against_the_exact_integral() {
        let vals = [
            -1.0,
            -0.75,
            -0.5,
            -0.125,
            -1e-13,
            0.0,
            1e-13,
            0.1,
            0.25,
            0.5,
            0.75,
            0.9,
            1.0,
            1.0 + 2f64.powi(-44),
            1.25,
            1.5,
            2.0,
        ];
        for &u in &vals {
            for &v in &vals {
                check(u, v);
            }
        }
    }

    #[test]
    fn dyadic_cells_of_the_search() {
        // Corners of cells of the branch and bound: -1 + 3 j 2^-d.
        let mut seed = 12345u64;
        for _ in 0..2000 {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            let d = (seed >> 58) as i32 + 1;
            let ju = (seed >> 8) % (1 << d.min(40));
            let jv = (seed >> 20) % (1 << d.min(40));
            let s = 3.0 * 2f64.powi(-d.min(40));
            check(-1.0 + s * ju as f64, -1.0 + s * jv as f64);
        }
    }

    #[test]
    fn agrees_with_the_kernels_area_where_the_chord_ends_are_exact() {
        // Lines through two exact points of the square: the area below is the area left of the
        // line directed from right to left.
        let p = |x, y| Point::new(x, y).unwrap();
        for (u, v, a, b) in [
            (0.25, 0.75, p(1.0, 0.75), p(0.0, 0.25)),
            (-1.0, 1.0, p(1.0, 1.0), p(0.5, 0.0)),
            (0.0, 2.0, p(0.5, 1.0), p(0.0, 0.0)),
            (-0.5, 1.5, p(0.75, 1.0), p(0.25, 0.0)),
            (1.5, 0.5, p(1.0, 0.5), p(0.5, 1.0)),
        ] {
            assert_eq!(exact(u, v), area_left_exact(a, b), "({u}, {v})");
            check(u, v);
        }
    }

    #[test]
    fn monotone_in_both_parameters() {
        let vals = [-1.0, -0.3, 0.0, 0.2, 0.6, 1.0, 1.4, 2.0];
        for w in vals.windows(2) {
            for &c in &vals {
                assert!(exact(w[0], c) <= exact(w[1], c));
                assert!(exact(c, w[0]) <= exact(c, w[1]));
            }
        }
    }
}
