//! Exact conversions between binary64 values and integers or rationals: the workspace's one
//! copy of each.
//!
//! Every finite f64 is `m * 2^e` with an integer `m` ([`decompose`]). A set of values is brought
//! to one common exponent (the smallest among them) so that sums and products of the set become
//! integer arithmetic, with no rounding anywhere ([`to_common_scale`], [`rational`]). The way
//! back rounds once, to nearest with ties to even: [`to_f64`] for big rationals,
//! [`ratio_to_f64`] for small integer ratios without allocation. [`U`] is the unit roundoff
//! every float filter's proof is written in.

use num_bigint::{BigInt, BigUint, Sign};
use num_integer::Integer;
use num_rational::BigRational;
use num_traits::{ToPrimitive, Zero};

/// The unit roundoff of binary64, `2^-53`: a correctly rounded operation on normal values errs
/// by at most `u` relative. Every float filter in the workspace states its bound in units of `U`.
pub const U: f64 = f64::EPSILON / 2.0;

/// `2^k` as an f64, exact, for `-1074 <= k <= 1023` (subnormal below `-1022`).
///
/// # Panics
/// Outside that range (a bug in the caller: the power is not representable).
pub fn pow2(k: i32) -> f64 {
    assert!((-1074..=1023).contains(&k), "bug: 2^{k} is not an f64");
    if k >= -1022 {
        f64::from_bits(((k + 1023) as u64) << 52)
    } else {
        f64::from_bits(1u64 << (k + 1074))
    }
}

/// `(mantissa, exponent)` with `v = mantissa * 2^exponent` exactly and `mantissa` odd; zero is
/// `(0, 0)`. `v` must be finite.
///
/// ```
/// use geom_predicates::exact::decompose;
/// assert_eq!(decompose(0.75), (3, -2));
/// assert_eq!(decompose(-0.5), (-1, -1));
/// assert_eq!(decompose(f64::from_bits(1)), (1, -1074));
/// ```
pub fn decompose(v: f64) -> (i64, i32) {
    if v == 0.0 {
        return (0, 0);
    }
    let bits = v.to_bits();
    let sign: i64 = if bits >> 63 == 0 { 1 } else { -1 };
    let exp_bits = ((bits >> 52) & 0x7ff) as i32;
    let frac = (bits & ((1u64 << 52) - 1)) as i64;
    let (mut m, mut e) = if exp_bits == 0 {
        (frac, -1074)
    } else {
        (frac | (1i64 << 52), exp_bits - 1075)
    };
    let tz = m.trailing_zeros() as i32;
    m >>= tz;
    e += tz;
    (sign * m, e)
}

/// The values as integers over one common power of two: returns `(ints, e)` with
/// `values[i] = ints[i] * 2^e` exactly. Values must be finite.
pub fn to_common_scale(values: &[f64]) -> (Vec<BigInt>, i32) {
    let parts: Vec<(i64, i32)> = values.iter().map(|&v| decompose(v)).collect();
    let e = parts
        .iter()
        .filter(|(m, _)| *m != 0)
        .map(|&(_, e)| e)
        .min()
        .unwrap_or(0);
    let ints = parts
        .iter()
        .map(|&(m, ei)| {
            if m == 0 {
                BigInt::zero()
            } else {
                BigInt::from(m) << ((ei - e) as usize)
            }
        })
        .collect();
    (ints, e)
}

/// The exact rational value of a finite f64.
///
/// ```
/// use geom_predicates::exact::rational;
/// use num_rational::BigRational;
/// assert_eq!(rational(0.375), BigRational::new(3.into(), 8.into()));
/// ```
pub fn rational(v: f64) -> BigRational {
    let (m, e) = decompose(v);
    if e >= 0 {
        BigRational::from_integer(BigInt::from(m) << (e as usize))
    } else {
        BigRational::new(BigInt::from(m), BigInt::from(1) << ((-e) as usize))
    }
}

/// The f64 nearest to `r`, ties to even, for `|r| < 2^1024` (beyond: infinity).
///
/// With `k = floor(log2 |r|)` and the ulp exponent `e = max(k - 52, -1074)`, the quotient
/// `q = floor(|r| 2^-e)` (at most 53 bits) is rounded half-to-even by its remainder and scaled
/// back by `2^e`, which is exact. Subnormal results are rounded correctly too.
///
/// ```
/// use geom_predicates::exact::{rational, to_f64};
/// assert_eq!(to_f64(&rational(0.1)), 0.1);
/// ```
pub fn to_f64(r: &BigRational) -> f64 {
    let (sign, n) = r.numer().clone().into_parts();
    if sign == Sign::NoSign || n.is_zero() {
        return 0.0;
    }
    let d: BigUint = r.denom().magnitude().clone();
    let e = n.bits() as i64 - d.bits() as i64; // |r| in (2^(e-1), 2^(e+1))
    let at_least = |k: i64| -> bool {
        // |r| >= 2^k ?
        if k >= 0 {
            n >= (&d << k as usize)
        } else {
            (&n << (-k) as usize) >= d
        }
    };
    let k = if at_least(e) { e } else { e - 1 };
    let ulp = (k - 52).max(-1074);
    if ulp > 1023 {
        return if sign == Sign::Minus {
            f64::NEG_INFINITY
        } else {
            f64::INFINITY
        };
    }
    let (num, den) = if ulp <= 0 {
        (&n << (-ulp) as usize, d.clone())
    } else {
        (n.clone(), &d << ulp as usize)
    };
    let (mut q, rem) = num.div_rem(&den);
    let twice = &rem << 1usize;
    if twice > den || (twice == den && q.is_odd()) {
        q += 1u32;
    }
    let q = q
        .to_u64()
        .expect("bug: rounded quotient has more than 64 bits");
    // q <= 2^53 is exact as an f64 and the product by a power of two is exact (q = 2^53 at
    // ulp = 971 is 2^1024: infinity, as it should be).
    let mag = (q as f64) * pow2(ulp as i32);
    if sign == Sign::Minus { -mag } else { mag }
}

/// The largest f64 at most `r` (`-inf` below `-f64::MAX`): a proven lower bound of `r` for a
/// float filter, equal to `r` when `r` is an f64.
///
/// ```
/// use geom_predicates::exact::{f64_at_most, rational};
/// use num_rational::BigRational;
/// let third = BigRational::new(1.into(), 3.into());
/// assert!(rational(f64_at_most(&third)) < third);
/// assert_eq!(f64_at_most(&rational(0.1)), 0.1);
/// ```
pub fn f64_at_most(r: &BigRational) -> f64 {
    let f = to_f64(r);
    if f.is_finite() && rational(f) > *r {
        f.next_down()
    } else if f == f64::INFINITY {
        f64::MAX
    } else {
        f
    }
}

/// The least f64 at least `r` (`+inf` above `f64::MAX`): a proven upper bound of `r`, equal to
/// `r` when `r` is an f64.
///
/// ```
/// use geom_predicates::exact::{f64_at_least, rational};
/// use num_rational::BigRational;
/// let third = BigRational::new(1.into(), 3.into());
/// assert!(rational(f64_at_least(&third)) > third);
/// ```
pub fn f64_at_least(r: &BigRational) -> f64 {
    -f64_at_most(&-r)
}

/// The binary64 value nearest to `num / den` (ties to even), with integer arithmetic only.
///
/// Requires `0 < den < 2^72` and `num < 2^72`.
///
/// The quotient is taken with 55 or 56 significant bits plus a sticky bit for a non-zero
/// remainder, then converted by `u128 as f64` (itself round-to-nearest-even). The sticky bit sits
/// at least two places below the rounding position, so it breaks exactly the ties that the
/// remainder says are not ties, and the conversion is correctly rounded.
///
/// # Panics
/// Outside the stated range (a bug in the caller).
pub fn ratio_to_f64(num: u128, den: u128) -> f64 {
    assert!(
        den > 0 && den < (1u128 << 72) && num < (1u128 << 72),
        "bug: ratio_to_f64 out of range"
    );
    if num == 0 {
        return 0.0;
    }
    let nb = 128 - num.leading_zeros() as i32;
    let db = 128 - den.leading_zeros() as i32;
    // num / den is in [2^(nb-db-1), 2^(nb-db+1)); scaling by 2^s with s = 56 - (nb - db)
    // puts the quotient in [2^55, 2^57).
    let s = 56 - (nb - db);
    let (n, d) = if s >= 0 {
        (num << s, den) // nb + s = 56 + db <= 128
    } else {
        (num, den << -s) // db - s = nb - 56 < 128
    };
    let q = n / d;
    let r = n % d;
    debug_assert!(q >> 55 != 0 && q >> 57 == 0);
    let q = q | u128::from(r != 0);
    // q as f64 is exact up to the one rounding; the scale is a power of two in the normal
    // range (|s| <= 128), so the product is exact.
    (q as f64) * pow2(-s)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn decomposes_normals_subnormals_and_zero() {
        assert_eq!(decompose(0.0), (0, 0));
        assert_eq!(decompose(1.0), (1, 0));
        assert_eq!(decompose(0.75), (3, -2));
        assert_eq!(decompose(f64::from_bits(1)), (1, -1074));
        assert_eq!(decompose(-0.5), (-1, -1));
    }

    #[test]
    fn common_scale_is_exact() {
        let vals = [0.5, 0.25, f64::from_bits(3), 0.0];
        let (ints, e) = to_common_scale(&vals);
        assert_eq!(e, -1074);
        for (v, i) in vals.iter().zip(&ints) {
            let back = BigRational::from_integer(i.clone())
                / BigRational::from_integer(BigInt::from(1) << 1074usize);
            assert_eq!(back, rational(*v));
        }
    }

    fn dyadic(m: BigInt, f: u32) -> BigRational {
        BigRational::new(m, BigInt::from(1) << f as usize)
    }

    #[test]
    fn to_f64_rounds_to_nearest_even_between_f64_values() {
        // 1 + 2^-53 is a tie between 1 and 1 + 2^-52: to even, 1.
        let one = BigRational::from_integer(1.into());
        let half_ulp = dyadic(BigInt::from(1), 53);
        assert_eq!(to_f64(&(&one + &half_ulp)), 1.0);
        // Just above the tie rounds up.
        let above = &one + &half_ulp + dyadic(BigInt::from(1), 200);
        assert_eq!(to_f64(&above), 1.0 + f64::EPSILON);
        // 3 * 2^-1075 lies half-way between 2^-1074 and 2^-1073: to even, 2 * 2^-1074.
        assert_eq!(to_f64(&dyadic(BigInt::from(3), 1075)), f64::from_bits(2));
        assert_eq!(to_f64(&BigRational::new(1.into(), 3.into())), 1.0 / 3.0);
        assert_eq!(to_f64(&-rational(0.75)), -0.75);
        let huge = BigRational::from_integer(BigInt::from(1) << 1100usize);
        assert_eq!(to_f64(&huge), f64::INFINITY);
    }

    #[test]
    fn ratio_rounds_like_the_hardware_division_where_that_is_exact() {
        for num in 0..200u128 {
            for den in 1..60u128 {
                assert_eq!(
                    ratio_to_f64(num, den),
                    num as f64 / den as f64,
                    "{num}/{den}"
                );
            }
        }
    }

    #[test]
    fn ratio_breaks_near_ties_by_the_remainder() {
        // (2^54 + 1) / 2 = 2^53 + 1/2: a tie, to even gives 2^53.
        assert_eq!(ratio_to_f64((1 << 54) + 1, 2), 9007199254740992.0);
        // (2^54 + 3) / 2 = 2^53 + 3/2: tie between 2^53 + 1 (odd) and + 2: to even, + 2.
        assert_eq!(ratio_to_f64((1 << 54) + 3, 2), 9007199254740994.0);
        // (3 * 2^54 + 7) / 3 = 2^54 + 7/3, above the half-ulp 2: rounds up to 2^54 + 4.
        assert_eq!(ratio_to_f64(3 * (1 << 54) + 7, 3), 18014398509481988.0);
    }

    #[test]
    fn ratio_and_big_rational_paths_agree() {
        for (num, den) in [
            (1u128, 3u128),
            (7, 10),
            ((1 << 71) + 5, (1 << 70) - 3),
            (5, 1 << 71),
        ] {
            let r = BigRational::new(BigInt::from(num), BigInt::from(den));
            assert_eq!(ratio_to_f64(num, den), to_f64(&r), "{num}/{den}");
        }
    }

    #[test]
    fn the_f64_bounds_of_a_rational_enclose_it_tightly() {
        let cases = [
            BigRational::new(1.into(), 3.into()),
            BigRational::new((-2).into(), 7.into()),
            rational(0.5),
            rational(f64::from_bits(1)),
            dyadic(BigInt::from(1), 1100),
            BigRational::zero(),
        ];
        for r in cases {
            let (lo, hi) = (f64_at_most(&r), f64_at_least(&r));
            assert!(rational(lo) <= r && r <= rational(hi), "{r}");
            // Tight: no f64 strictly between the bound and r.
            assert!(rational(lo.next_up()) > r || rational(lo) == r, "{r}");
            assert!(rational(hi.next_down()) < r || rational(hi) == r, "{r}");
        }
    }

    #[test]
    fn rational_round_trips_through_to_f64() {
        for v in [
            0.1,
            1.0 / 3.0,
            1e-300,
            f64::from_bits(7),
            1.0 - f64::EPSILON / 2.0,
        ] {
            assert_eq!(to_f64(&rational(v)), v);
        }
    }
}
