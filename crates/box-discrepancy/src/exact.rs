//! Dyadic decomposition of coordinates, on top of the kernel's one decomposition
//! ([`geom_predicates::exact::decompose`]).

use geom_predicates::exact::decompose;

/// `v = m * 2^-f` with `m` odd (or `v = 0`, `(0, 0)`), for a finite `v >= 0`; `f` may be
/// negative only for `v >= 2`, which the unit square excludes.
pub(crate) fn odd_mantissa(v: f64) -> (u64, i32) {
    let (m, e) = decompose(v);
    (m.unsigned_abs(), -e)
}

/// The number of fractional bits of `v`: the least `f >= 0` with `v * 2^f` an integer.
/// At most 1074 for any f64.
pub(crate) fn fraction_bits(v: f64) -> u32 {
    odd_mantissa(v).1.max(0) as u32
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fraction_bits_of_typical_values() {
        assert_eq!(fraction_bits(0.0), 0);
        assert_eq!(fraction_bits(1.0), 0);
        assert_eq!(fraction_bits(0.5), 1);
        assert_eq!(fraction_bits(0.375), 3);
        assert_eq!(fraction_bits(f64::from_bits(1)), 1074);
        assert_eq!(fraction_bits(1.0 - f64::EPSILON / 2.0), 53);
        assert_eq!(fraction_bits(0.1), 55);
        assert_eq!(odd_mantissa(0.75), (3, 2));
    }
}
