//! Lattice patterns: the regular grid, rank-1 lattices, the Fibonacci lattice and the R2
//! (Kronecker) sequence.
//!
//! - [`grid`]: the `k x k` cell centres.
//! - [`rank1_lattice`]: `x_i = {i g / n}` for a generating vector `g = (g_1, g_2)`
//!   (Korobov's form is `g = (1, a)`); [`fibonacci_lattice`] is the case `n = F_m`,
//!   `g = (1, F_(m-1))`, the 2-D lattice of smallest star discrepancy order.
//! - [`r2`]: Roberts' additive recurrence `t_j = {1/2 + j alpha}` with
//!   `alpha = (1/g, 1/g^2)`, `g` the plastic number (the real root of `g^3 = g + 1`).
//!
//! Invariant: grid and lattice coordinates are rationals with denominator `n` (or `2k`),
//! computed in integers and rounded once to nearest. R2 is computed in 128-bit fixed point
//! (`alpha` rounded down to a multiple of `2^-128`, the fractional part taken exactly by
//! wrapping arithmetic) and then truncated to the `2^-53` grid, so its coordinates are in
//! `[0, 1)` and differ (mod 1) from the real-number definition by less than
//! `2^-53 + j 2^-128`.
//!
//! Complexity: `O(n)`.
//!
//! References: I. H. Sloan, S. Joe, *Lattice Methods for Multiple Integration*, 1994;
//! N. M. Korobov, 1959; E. Hlawka, 1962 (Fibonacci lattices); M. Roberts, *The unreasonable
//! effectiveness of quasirandom sequences*, 2018.

use crate::{PatternError, Point, pt};
use geom_predicates::exact::{pow2, ratio_to_f64};

/// The `k x k` regular grid of cell centres: point `r k + c` is
/// `((2c + 1) / (2k), (2r + 1) / (2k))` for rows `r` and columns `c` in `0..k`, each
/// coordinate rounded once to nearest (exact when `k` is a power of two).
///
/// ```
/// use sampling_patterns::grid;
/// let g: Vec<_> = grid(2).iter().map(|p| p.to_pair()).collect();
/// assert_eq!(g, [(0.25, 0.25), (0.75, 0.25), (0.25, 0.75), (0.75, 0.75)]);
/// ```
pub fn grid(k: usize) -> Vec<Point> {
    let den = 2 * k as u128;
    let coords: Vec<f64> = (0..k)
        .map(|c| ratio_to_f64(2 * c as u128 + 1, den))
        .collect();
    let mut out = Vec::with_capacity(k.saturating_mul(k).min(1 << 24));
    for &y in &coords {
        for &x in &coords {
            out.push(pt(x, y));
        }
    }
    out
}

/// The rank-1 lattice with `n` points and generating vector `g`: point `i` is
/// `((i g_1 mod n) / n, (i g_2 mod n) / n)`, `i = 0..n`, each coordinate rounded once to
/// nearest.
///
/// Any `g` is accepted; when `g_k` and `n` are not coprime the projections repeat values.
///
/// ```
/// use sampling_patterns::rank1_lattice;
/// let l: Vec<_> = rank1_lattice(5, [1, 2]).iter().map(|p| p.to_pair()).collect();
/// assert_eq!(l, [(0.0, 0.0), (0.2, 0.4), (0.4, 0.8), (0.6, 0.2), (0.8, 0.6)]);
/// ```
pub fn rank1_lattice(n: usize, g: [u64; 2]) -> Vec<Point> {
    let nn = n as u128;
    (0..n)
        .map(|i| {
            let i = i as u128;
            let x = (i * u128::from(g[0])) % nn;
            let y = (i * u128::from(g[1])) % nn;
            pt(ratio_to_f64(x, nn), ratio_to_f64(y, nn))
        })
        .collect()
}

/// The Fibonacci number `F_m` (`F_0 = 0`, `F_1 = F_2 = 1`), or `None` if it exceeds `u64`.
///
/// ```
/// assert_eq!(sampling_patterns::fibonacci(10), Some(55));
/// assert_eq!(sampling_patterns::fibonacci(94), None);
/// ```
pub fn fibonacci(m: u32) -> Option<u64> {
    if m == 0 {
        return Some(0);
    }
    // (a, b) = (F_(k-1), F_k), from k = 1 up to k = m.
    let (mut a, mut b) = (0u64, 1u64);
    for _ in 1..m {
        let next = a.checked_add(b)?;
        a = b;
        b = next;
    }
    Some(b)
}

/// The Fibonacci lattice with `F_m` points: the rank-1 lattice with `n = F_m` and
/// `g = (1, F_(m-1))`, i.e. point `i` is `(i / F_m, {i F_(m-1) / F_m})`.
///
/// Errors with [`PatternError::InvalidFibonacciIndex`] for `m = 0` (no points) or when
/// `F_m` does not fit in a `usize` (`m > 93` on 64-bit targets).
///
/// ```
/// use sampling_patterns::{fibonacci_lattice, rank1_lattice};
/// let f = fibonacci_lattice(7).unwrap(); // F_7 = 13, F_6 = 8
/// assert_eq!(f, rank1_lattice(13, [1, 8]));
/// assert!(fibonacci_lattice(0).is_err());
/// ```
pub fn fibonacci_lattice(m: u32) -> Result<Vec<Point>, PatternError> {
    let bad = PatternError::InvalidFibonacciIndex { m };
    if m == 0 {
        return Err(bad);
    }
    let n = fibonacci(m).ok_or(bad)?;
    let prev = fibonacci(m - 1).ok_or(bad)?;
    let n = usize::try_from(n).map_err(|_| bad)?;
    Ok(rank1_lattice(n, [1, prev]))
}

/// `floor(2^128 / g)`, `g` the plastic number; checked in the tests as the integer root of
/// `A^3 + A^2 2^128 - 2^384`.
const R2_ALPHA_1: u128 = 0xc13f_a9a9_02a6_328f_434f_f71b_2d97_724b;
/// `floor(2^128 / g^2)`; checked in the tests as the integer root of
/// `B^3 - B^2 2^128 + 2 B 2^256 - 2^384` (`1/g^2` is the real root of `b^3 - b^2 + 2b - 1`).
const R2_ALPHA_2: u128 = 0x91e1_0da5_c79e_7b1c_d438_a0a8_e6c9_c0fc;

/// The first `n` points of Roberts' R2 sequence: point `j` (for `j = 1..=n`) is
/// `({1/2 + j / g}, {1/2 + j / g^2})`, `g ~ 1.3247179572` the plastic number.
///
/// Computed in 128-bit fixed point and truncated to the `2^-53` grid (see the module doc),
/// so coordinates are in `[0, 1)` and do not drift with the index as a floating-point
/// recurrence does.
///
/// ```
/// use sampling_patterns::r2;
/// let p = r2(1)[0];
/// assert!((p.x() - (0.5 + 0.7548776662466927_f64).fract()).abs() < 1e-15);
/// assert!((p.y() - (0.5 + 0.5698402909980532_f64).fract()).abs() < 1e-15);
/// ```
pub fn r2(n: usize) -> Vec<Point> {
    const HALF: u128 = 1 << 127;
    let to_f64 = |v: u128| ((v >> 75) as f64) * pow2(-53);
    (1..=n as u128)
        .map(|j| {
            let x = HALF.wrapping_add(j.wrapping_mul(R2_ALPHA_1));
            let y = HALF.wrapping_add(j.wrapping_mul(R2_ALPHA_2));
            pt(to_f64(x), to_f64(y))
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fibonacci_numbers() {
        assert_eq!(fibonacci(0), Some(0));
        assert_eq!(fibonacci(1), Some(1));
        assert_eq!(fibonacci(2), Some(1));
        assert_eq!(fibonacci(93), Some(12_200_160_415_121_876_738));
        assert_eq!(fibonacci(94), None);
        assert_eq!(
            fibonacci_lattice(94),
            Err(PatternError::InvalidFibonacciIndex { m: 94 })
        );
        assert_eq!(fibonacci_lattice(1).unwrap().len(), 1);
    }

    #[test]
    fn r2_constants_are_the_rounded_down_roots() {
        use num_bigint::BigInt;
        let s = BigInt::from(1) << 128usize;
        let f1 = |a: &BigInt| a * a * a + a * a * &s - &s * &s * &s;
        let f2 = |b: &BigInt| b * b * b - b * b * &s + 2 * b * &s * &s - &s * &s * &s;
        let a = BigInt::from(R2_ALPHA_1);
        let b = BigInt::from(R2_ALPHA_2);
        let zero = BigInt::from(0);
        assert!(f1(&a) <= zero && f1(&(&a + 1)) > zero);
        assert!(f2(&b) <= zero && f2(&(&b + 1)) > zero);
    }
}
