//! The L2-star discrepancy `T_N`, exactly, by Warnock's formula.
//!
//! # What it computes
//! For `N` points `p_i = (x_i, y_i)` and the boxes `[0, x) x [0, y)` anchored at the origin,
//! `T_N^2 = integral over [0,1]^2 of (x y - #{p_i in [0,x) x [0,y)} / N)^2 dx dy`, which
//! Warnock (1972) expands to
//!
//! ```text
//! T_N^2 = 1/9 - (1 / 2N) sum_i (1 - x_i^2)(1 - y_i^2)
//!             + (1 / N^2) sum_i sum_j (1 - max(x_i, x_j)) (1 - max(y_i, y_j)).
//! ```
//!
//! # Invariant: no rounding before the end
//! The formula cancels badly: for good sets `T_N^2` is many orders of magnitude below its
//! terms (about `1e-6` against `0.1` at `N = 10^5` for random points, far less for
//! low-discrepancy ones), so a float evaluation (SciPy's, for one) loses most of its digits.
//! Here every coordinate is a dyadic rational: with `G` the largest number of fractional
//! bits among the coordinates (53 for points on the `2^-53` grid; at most 1074), `X = x 2^G`
//! and `U = 2^G - X` are integers, `1 - x_i^2 = U_i (2^(G+1) - U_i) / 2^(2G)` and
//! `(1 - max)(1 - max) = min(U_i, U_j) min(V_i, V_j) / 2^(2G)`. Both sums are accumulated
//! exactly in fixed-width integers of `64 C` bits per coordinate (`C = 1` for `G <= 62`,
//! 2, 4 or 17 limbs beyond), and combined once into the exact rational
//!
//! ```text
//! T_N^2 = (2 N^2 2^(4G) - 9 N S_1 + 18 2^(2G) S_2) / (18 N^2 2^(4G)).
//! ```
//!
//! [`L2Star::squared`] is that rational in lowest terms, [`L2Star::squared_f64`] its nearest
//! f64 (ties to even, relative error at most `2^-53`), and [`L2Star::value`] is
//! `sqrt(squared_f64)`, within `1.5 * 2^-53` (about `1.7e-16`) relative of the exact `T_N`.
//!
//! # Complexity
//! - [`l2_star`]: `O(N log N)`. Visit the points in `x` order, so that for every earlier
//!   point `j` the factor `min(U_i, U_j)` is `U_i`; the sums `sum_(j earlier) min(V_i, V_j)`
//!   come out of one bottom-up merge sort on `V` (each pair is split once, at one level).
//!   With one limb (`G <= 62`, e.g. points on the `2^-53` grid) the arithmetic is native
//!   `u64`/`u128`: about 0.5 s for `10^6` points (see `docs/box-discrepancy.md`).
//! - [`l2_star_warnock`]: `O(N^2)`, the double sum term by term; the oracle.
//!
//! # Reference
//! T. T. Warnock, *Computational investigations of low-discrepancy point sets*, in
//! S. K. Zaremba (ed.), Applications of Number Theory to Numerical Analysis, 1972;
//! Dobkin & Mitchell 1993, section 3 (Table 1 reports `T_N`).

use crate::exact::{fraction_bits, odd_mantissa};
use crate::wide::Nat;
use crate::{BoxError, Point};
use geom_predicates::exact::to_f64 as to_f64_nearest;
use num_bigint::{BigInt, BigUint};
use num_rational::BigRational;

/// The L2-star discrepancy of a point set, exact and rounded.
#[derive(Clone, Debug, PartialEq)]
pub struct L2Star {
    /// The number of points `N`.
    pub n: usize,
    /// `T_N^2` exactly, in lowest terms.
    pub squared: BigRational,
    /// The f64 nearest to `T_N^2` (ties to even).
    pub squared_f64: f64,
    /// `T_N = sqrt(squared_f64)`, within `1.5 * 2^-53` relative of the exact root.
    pub value: f64,
}

/// The exact sums of Warnock's formula for one scale: `S_1 = sum a_i b_i` with
/// `a_i = U_i (2^(G+1) - U_i)`, and `S_2 = sum_i sum_j min(U_i,U_j) min(V_i,V_j)`.
struct Sums {
    s1: BigUint,
    s2: BigUint,
}

/// The integers `U = 2^G - x 2^G`, `V = 2^G - y 2^G` of every point.
fn complements<const C: usize>(points: &[Point], g: u32) -> (Vec<Nat<C>>, Vec<Nat<C>>) {
    let conv = |v: f64| -> Nat<C> {
        let (m, f) = odd_mantissa(v);
        // v = m 2^-f with f <= G, so v 2^G = m 2^(G - f).
        let x = if m == 0 {
            Nat::<C>::ZERO
        } else {
            Nat::<C>::from_shifted(m, g - f.max(0) as u32)
        };
        x.pow2_minus(g)
    };
    points.iter().map(|p| (conv(p.x()), conv(p.y()))).unzip()
}

/// `S_1`; `Q >= 4C + 1` limbs.
fn single_sum<const C: usize, const W: usize, const Q: usize>(
    us: &[Nat<C>],
    vs: &[Nat<C>],
    g: u32,
) -> BigUint {
    let mut acc = Nat::<Q>::ZERO;
    for (u, v) in us.iter().zip(vs) {
        let mut a = Nat::<W>::ZERO;
        a.mul_add(u, &u.pow2_minus(g + 1));
        let mut b = Nat::<W>::ZERO;
        b.mul_add(v, &v.pow2_minus(g + 1));
        acc.mul_add(&a, &b);
    }
    acc.into_biguint()
}

/// Point indices in x order (ascending; ties in any order).
fn x_order(points: &[Point]) -> Vec<usize> {
    let mut by_x: Vec<(u64, usize)> = points
        .iter()
        .enumerate()
        .map(|(i, p)| (p.x().to_bits(), i))
        .collect();
    by_x.sort_unstable();
    by_x.into_iter().map(|(_, i)| i).collect()
}

/// The arithmetic the merge needs on a coordinate type `V` and its sum type `W`.
pub(crate) struct SumOps<V, W, A, B, M> {
    pub(crate) zero: W,
    /// `w += v`
    pub(crate) add_v: A,
    /// `w += w'`
    pub(crate) add_w: B,
    /// `w += v * k`
    pub(crate) add_vk: M,
    pub(crate) _v: std::marker::PhantomData<V>,
}

/// The merge's arithmetic on native integers: `u64` coordinates, `u128` sums (callers keep the
/// sums below `2^128`: at most `N` coordinates below `2^62` each, times the merge counts).
#[allow(clippy::type_complexity)] // the closures' types cannot be named
pub(crate) fn native_ops() -> SumOps<
    u64,
    u128,
    impl Fn(&mut u128, &u64),
    impl Fn(&mut u128, &u128),
    impl Fn(&mut u128, &u64, u64),
> {
    SumOps {
        zero: 0u128,
        add_v: |w: &mut u128, v: &u64| *w += u128::from(*v),
        add_w: |w: &mut u128, x: &u128| *w += *x,
        add_vk: |w: &mut u128, v: &u64, k: u64| *w += u128::from(*v) * u128::from(k),
        _v: std::marker::PhantomData,
    }
}

/// The merge's arithmetic on fixed-width naturals: `C`-limb coordinates, `S`-limb sums (callers
/// choose `S` so that no sum overflows).
#[allow(clippy::type_complexity)] // the closures' types cannot be named
pub(crate) fn nat_ops<const C: usize, const S: usize>() -> SumOps<
    Nat<C>,
    Nat<S>,
    impl Fn(&mut Nat<S>, &Nat<C>),
    impl Fn(&mut Nat<S>, &Nat<S>),
    impl Fn(&mut Nat<S>, &Nat<C>, u64),
> {
    SumOps {
        zero: Nat::<S>::ZERO,
        add_v: |w: &mut Nat<S>, v: &Nat<C>| w.add(v),
        add_w: |w: &mut Nat<S>, x: &Nat<S>| w.add(x),
        add_vk: |w: &mut Nat<S>, v: &Nat<C>, k: u64| w.mul_add_u64(v, k),
        _v: std::marker::PhantomData,
    }
}

/// For the points in x order, `w_i = sum over earlier j of min(V_i, V_j)`, by a bottom-up
/// merge sort on `V`: when an earlier block `L` is merged with the next block `R`, an
/// element of `R` gains the sum of the `V` of `L` already merged (those `<= V_i`) plus
/// `V_i` times the number not yet merged (those `> V_i`). Every pair is split once, at one
/// level, so `O(N log N)` time with sequential memory access. Returns `(w_i, V_i, i)` in
/// `V` order.
pub(crate) fn earlier_min_sums<V, W, A, B, M>(
    v_in_x_order: Vec<(V, usize)>,
    ops: &SumOps<V, W, A, B, M>,
) -> Vec<(W, V, usize)>
where
    V: Copy + Ord,
    W: Copy,
    A: Fn(&mut W, &V),
    B: Fn(&mut W, &W),
    M: Fn(&mut W, &V, u64),
{
    let n = v_in_x_order.len();
    let mut a: Vec<(W, V, usize)> = v_in_x_order
        .into_iter()
        .map(|(v, i)| (ops.zero, v, i))
        .collect();
    let mut b = a.clone();
    let mut width = 1;
    while width < n {
        for start in (0..n).step_by(2 * width) {
            let mid = (start + width).min(n);
            let end = (start + 2 * width).min(n);
            let (l, r) = a[start..end].split_at(mid - start);
            let out = &mut b[start..end];
            let (mut i, mut j) = (0, 0);
            let mut merged = ops.zero;
            while i < l.len() && j < r.len() {
                if l[i].1 <= r[j].1 {
                    (ops.add_v)(&mut merged, &l[i].1);
                    out[i + j] = l[i];
                    i += 1;
                } else {
                    let mut e = r[j];
                    (ops.add_w)(&mut e.0, &merged);
                    (ops.add_vk)(&mut e.0, &e.1, (l.len() - i) as u64);
                    out[i + j] = e;
                    j += 1;
                }
            }
            out[i + j..i + j + l.len() - i].copy_from_slice(&l[i..]);
            let k = i + j + l.len() - i;
            for (o, e) in out[k..].iter_mut().zip(&r[j..]) {
                *o = *e;
                (ops.add_w)(&mut o.0, &merged);
            }
        }
        std::mem::swap(&mut a, &mut b);
        width *= 2;
    }
    a
}

/// `S_2` in `O(N log N)`; `S = C + 1`, `P = 2C + 2` limbs.
///
/// Points are taken in x order (U descending), so for every earlier `j`,
/// `min(U_i, U_j) = U_i`, and `S_2 = sum_i U_i (2 w_i + V_i)` with
/// `w_i = sum_(j earlier) min(V_i, V_j)` from [`earlier_min_sums`] (the `V_i` is the
/// diagonal term).
fn pair_sum_fast<const C: usize, const S: usize, const P: usize>(
    points: &[Point],
    us: &[Nat<C>],
    vs: &[Nat<C>],
) -> BigUint {
    let ops = nat_ops::<C, S>();
    let items = x_order(points).into_iter().map(|i| (vs[i], i)).collect();
    let mut acc = Nat::<P>::ZERO;
    for (w, v, i) in earlier_min_sums(items, &ops) {
        let mut t = w;
        t.add(&w);
        t.add(&v);
        acc.mul_add(&us[i], &t);
    }
    acc.into_biguint()
}

/// A sum of 64-bit pieces by column, `value = sum_k col[k] 2^(64 k)`, with the carries
/// deferred to the end; exact while each column takes fewer than `2^64` pieces.
struct Columns<const K: usize>([u128; K]);

impl<const K: usize> Columns<K> {
    /// `self += v 2^(64 k)`.
    #[inline(always)]
    fn add(&mut self, k: usize, v: u128) {
        self.0[k] += v & u128::from(u64::MAX);
        self.0[k + 1] += v >> 64;
    }

    fn into_biguint(self) -> BigUint {
        self.0
            .iter()
            .enumerate()
            .map(|(k, &c)| BigUint::from(c) << (64 * k))
            .sum()
    }
}

/// Both sums for `G <= 62` in native integers: `U, V < 2^63` as `u64`, the merge's sums
/// (`< N 2^62`) as `u128`, products by deferred-carry columns. Same algorithm as the
/// generic path, with native arithmetic.
fn sums_one_limb(points: &[Point], g: u32, fast: bool) -> Sums {
    debug_assert!(g <= 62);
    let conv = |v: f64| -> u64 {
        let (m, f) = odd_mantissa(v);
        let x = if m == 0 {
            0
        } else {
            m << (g - f.max(0) as u32)
        };
        (1u64 << g) - x
    };
    let us: Vec<u64> = points.iter().map(|p| conv(p.x())).collect();
    let vs: Vec<u64> = points.iter().map(|p| conv(p.y())).collect();
    let two = 2u128 << g;
    let mut c1 = Columns::<5>([0; 5]);
    for (&u, &v) in us.iter().zip(&vs) {
        // a, b <= 2^(2G) <= 2^124.
        let a = u128::from(u) * (two - u128::from(u));
        let b = u128::from(v) * (two - u128::from(v));
        let (a0, a1) = (a as u64 as u128, a >> 64);
        let (b0, b1) = (b as u64 as u128, b >> 64);
        c1.add(0, a0 * b0);
        c1.add(1, a0 * b1);
        c1.add(1, a1 * b0);
        c1.add(2, a1 * b1);
    }
    let mut c2 = Columns::<4>([0; 4]);
    let mut add_ut = |u: u64, t: u128| {
        let u = u128::from(u);
        c2.add(0, u * (t as u64 as u128));
        c2.add(1, u * (t >> 64));
    };
    if fast {
        let ops = native_ops();
        let items = x_order(points).into_iter().map(|i| (vs[i], i)).collect();
        for (w, v, i) in earlier_min_sums(items, &ops) {
            // w <= N 2^62 and t = 2 w + v < 2^125 for N < 2^60.
            add_ut(us[i], 2 * w + u128::from(v));
        }
    } else {
        for i in 0..us.len() {
            // The diagonal term, then each off-diagonal pair twice.
            add_ut(us[i], u128::from(vs[i]));
            for j in 0..i {
                let u = us[i].min(us[j]);
                let v = u128::from(vs[i].min(vs[j]));
                add_ut(u, 2 * v);
            }
        }
    }
    Sums {
        s1: c1.into_biguint(),
        s2: c2.into_biguint(),
    }
}

/// A 256-bit unsigned integer `hi 2^128 + lo`, for the merge's sums on the two-limb path.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
struct U256 {
    lo: u128,
    hi: u128,
}

impl U256 {
    const ZERO: U256 = U256 { lo: 0, hi: 0 };

    #[inline(always)]
    fn add(&mut self, o: &U256) {
        let (lo, c) = self.lo.overflowing_add(o.lo);
        self.lo = lo;
        self.hi += o.hi + u128::from(c);
    }

    #[inline(always)]
    fn add_u128(&mut self, x: u128) {
        self.add(&U256 { lo: x, hi: 0 });
    }

    /// `self += v * k`.
    #[inline(always)]
    fn add_mul(&mut self, v: u128, k: u64) {
        let p0 = (v as u64 as u128) * u128::from(k);
        let p1 = (v >> 64) * u128::from(k);
        self.add_u128(p0);
        self.add(&U256 {
            lo: p1 << 64,
            hi: p1 >> 64,
        });
    }

    fn limbs(&self) -> [u128; 4] {
        let m = u128::from(u64::MAX);
        [self.lo & m, self.lo >> 64, self.hi & m, self.hi >> 64]
    }
}

/// `O(N log N)` sums for `63 <= G <= 126` in native integers: `U, V <= 2^126` as `u128`,
/// the merge's sums (`< N 2^126 < 2^186`) as [`U256`], products by deferred-carry columns.
/// Same algorithm as [`sums_one_limb`]; it covers every point set whose non-zero
/// coordinates are at least `2^-73` or so, e.g. `i / N` patterns.
fn sums_two_limb(points: &[Point], g: u32) -> Sums {
    debug_assert!((63..=126).contains(&g));
    let conv = |v: f64| -> u128 {
        let (m, f) = odd_mantissa(v);
        let x = if m == 0 {
            0
        } else {
            u128::from(m) << (g - f.max(0) as u32)
        };
        (1u128 << g) - x
    };
    let us: Vec<u128> = points.iter().map(|p| conv(p.x())).collect();
    let vs: Vec<u128> = points.iter().map(|p| conv(p.y())).collect();
    let split = |x: u128| [x as u64 as u128, x >> 64];
    let two = 2u128 << g; // <= 2^127
    // a = U (2^(G+1) - U) <= 2^(2G) <= 2^252, as four 64-bit limbs.
    let product = |x: u128, y: u128| -> [u128; 4] {
        let mut c = Columns::<4>([0; 4]);
        let (xs, ys) = (split(x), split(y));
        for (i, xi) in xs.iter().enumerate() {
            for (j, yj) in ys.iter().enumerate() {
                c.add(i + j, xi * yj); // touches columns i + j and i + j + 1 <= 3
            }
        }
        // Normalise the columns into 64-bit limbs.
        let mut out = [0u128; 4];
        let mut carry = 0u128;
        for (o, col) in out.iter_mut().zip(c.0) {
            let t = col + carry;
            *o = t & u128::from(u64::MAX);
            carry = t >> 64;
        }
        debug_assert_eq!(carry, 0);
        out
    };
    let mut c1 = Columns::<10>([0; 10]);
    for (&u, &v) in us.iter().zip(&vs) {
        let a = product(u, two - u);
        let b = product(v, two - v);
        for (i, ai) in a.iter().enumerate() {
            for (j, bj) in b.iter().enumerate() {
                c1.add(i + j, ai * bj);
            }
        }
    }
    let ops = SumOps {
        zero: U256::ZERO,
        add_v: |w: &mut U256, v: &u128| w.add_u128(*v),
        add_w: |w: &mut U256, x: &U256| w.add(x),
        add_vk: |w: &mut U256, v: &u128, k: u64| w.add_mul(*v, k),
        _v: std::marker::PhantomData,
    };
    let items = x_order(points).into_iter().map(|i| (vs[i], i)).collect();
    let mut c2 = Columns::<7>([0; 7]);
    for (w, v, i) in earlier_min_sums(items, &ops) {
        // t = 2 w + v < (2N + 1) 2^126 < 2^188.
        let mut t = w;
        t.add(&w);
        t.add_u128(v);
        let us_i = split(us[i]);
        for (a, ua) in us_i.iter().enumerate() {
            for (b, tb) in t.limbs().iter().enumerate() {
                c2.add(a + b, ua * tb);
            }
        }
    }
    Sums {
        s1: c1.into_biguint(),
        s2: c2.into_biguint(),
    }
}

/// `S_2` in `O(N^2)`, term by term; `P = 2C + 2` limbs.
fn pair_sum_quadratic<const C: usize, const P: usize>(us: &[Nat<C>], vs: &[Nat<C>]) -> BigUint {
    let mut off = Nat::<P>::ZERO;
    let mut diag = Nat::<P>::ZERO;
    for i in 0..us.len() {
        diag.mul_add(&us[i], &vs[i]);
        for j in 0..i {
            let u = us[i].min(us[j]);
            let v = vs[i].min(vs[j]);
            off.mul_add(&u, &v);
        }
    }
    let mut total = off;
    total.add(&off);
    total.add(&diag);
    total.into_biguint()
}

fn sums_at<const C: usize, const S: usize, const W: usize, const P: usize, const Q: usize>(
    points: &[Point],
    g: u32,
    fast: bool,
) -> Sums {
    let (us, vs) = complements::<C>(points, g);
    let s1 = single_sum::<C, W, Q>(&us, &vs, g);
    let s2 = if fast {
        pair_sum_fast::<C, S, P>(points, &us, &vs)
    } else {
        pair_sum_quadratic::<C, P>(&us, &vs)
    };
    Sums { s1, s2 }
}

fn evaluate(points: &[Point], fast: bool) -> Result<L2Star, BoxError> {
    let n = points.len();
    if n == 0 {
        return Err(BoxError::Empty);
    }
    let g = points
        .iter()
        .map(|p| fraction_bits(p.x()).max(fraction_bits(p.y())))
        .max()
        .unwrap_or(0);
    // Limbs per coordinate: C with G + 2 <= 64 C, so that U, 2^(G+1) - U fit; then
    // S = C + 1 (prefix sums of up to 2^60 values), W = 2C + 1 (a_i), P = 2C + 2 (S_2),
    // Q = 4C + 3 (S_1). See the module doc for the bounds.
    let sums = match g {
        0..=62 => sums_one_limb(points, g, fast),
        63..=126 if fast => sums_two_limb(points, g),
        63..=126 => sums_at::<2, 3, 5, 6, 11>(points, g, fast),
        127..=254 => sums_at::<4, 5, 9, 10, 19>(points, g, fast),
        _ => sums_at::<17, 18, 35, 36, 71>(points, g, fast),
    };
    let nb = BigInt::from(n);
    let n2 = &nb * &nb;
    let p2g = BigInt::from(1) << (2 * g as usize);
    let p4g = &p2g * &p2g;
    let num = BigInt::from(2) * &n2 * &p4g - BigInt::from(9) * &nb * BigInt::from(sums.s1)
        + BigInt::from(18) * &p2g * BigInt::from(sums.s2);
    let den = BigInt::from(18) * &n2 * &p4g;
    let squared = BigRational::new(num, den);
    let squared_f64 = to_f64_nearest(&squared);
    Ok(L2Star {
        n,
        value: squared_f64.sqrt(),
        squared_f64,
        squared,
    })
}

/// The L2-star discrepancy `T_N` in `O(N log N)`, exactly (see the module doc).
///
/// Errors with [`BoxError::Empty`] for no points.
///
/// ```
/// use box_discrepancy::{l2_star, Point};
/// use num_rational::BigRational;
/// // One point at the origin: T^2 = 1/9 - 1/2 + 1 = 11/18.
/// let t = l2_star(&[Point::new(0.0, 0.0).unwrap()]).unwrap();
/// assert_eq!(t.squared, BigRational::new(11.into(), 18.into()));
/// assert_eq!(t.value, (11.0f64 / 18.0).sqrt());
/// ```
pub fn l2_star(points: &[Point]) -> Result<L2Star, BoxError> {
    evaluate(points, true)
}

/// The L2-star discrepancy by Warnock's double sum, term by term: `O(N^2)`, exact, the
/// reference for [`l2_star`] (which it always equals).
///
/// ```
/// use box_discrepancy::{l2_star, l2_star_warnock, Point};
/// let p: Vec<Point> = (0..50)
///     .map(|i| Point::new(i as f64 / 50.0, ((i * 17) % 50) as f64 / 50.0).unwrap())
///     .collect();
/// assert_eq!(l2_star_warnock(&p).unwrap(), l2_star(&p).unwrap());
/// ```
pub fn l2_star_warnock(points: &[Point]) -> Result<L2Star, BoxError> {
    evaluate(points, false)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The native one-limb path and the generic two-limb path use different arithmetic on
    /// the same points: their exact sums must be equal, at a size where the float formula
    /// has lost most of its digits.
    #[test]
    fn one_limb_and_generic_paths_agree() {
        let pts: Vec<Point> = (0..200_000u64)
            .map(|i| {
                // A cheap deterministic scramble onto the 2^-53 grid.
                let h = |k: u64| {
                    (k.wrapping_mul(0x9e37_79b9_7f4a_7c15) >> 11) as f64 / 9_007_199_254_740_992.0
                };
                Point::new(h(2 * i + 1), h(2 * i + 2)).unwrap()
            })
            .collect();
        let a = sums_one_limb(&pts, 53, true);
        let b = sums_at::<2, 3, 5, 6, 11>(&pts, 53, true);
        assert_eq!(a.s1, b.s1);
        assert_eq!(a.s2, b.s2);
        let c = sums_two_limb(&pts, 100);
        let d = sums_at::<2, 3, 5, 6, 11>(&pts, 100, true);
        assert_eq!(c.s1, d.s1);
        assert_eq!(c.s2, d.s2);
        let small = &pts[..3000];
        assert_eq!(
            sums_one_limb(small, 53, false).s2,
            sums_one_limb(small, 53, true).s2
        );
    }
}
