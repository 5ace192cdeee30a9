//! The root-mean-square error over random lines crossing the square, estimated by a seeded
//! Monte Carlo with a 95% confidence interval.
//!
//! # The measure
//! A line is `{z : n . z = p}` with normal `n = (cos theta, sin theta)`. The motion-invariant
//! measure `dp dtheta` (theta in `[0, pi)`, `p` real), restricted to the lines that meet the
//! square, has total mass 4 (Cauchy-Crofton: the perimeter; notes, section 6); a *uniformly
//! random line crossing the square* is that measure normalised. It is drawn by rejection:
//! `theta` uniform, `p = n . (1/2, 1/2) + r` with `r` uniform in `[-sqrt(2)/2, sqrt(2)/2]`,
//! kept iff `|r| < (|cos theta| + |sin theta|) / 2` (the line meets the open square). So the
//! direction is uniform *jointly with* the offset: directions across which the square is wider
//! are drawn proportionally more often, as the measure requires.
//!
//! # The error of one line
//! `e(L) = A(L) - C(L)/N`, `A` the area of `{n . z > p}` in the square and `C` the points in it.
//! Which side is counted does not change `e^2`; points on `L` (a null event for a random line)
//! are counted on neither side, as `C_open`. The estimate is `RMS = sqrt(mean e^2)`.
//!
//! # Exactness of each sample
//! `cos theta`, `sin theta` and `p` are f64 values, so each drawn line is an exact line. Its
//! count is exact: the side of `z` is the sign of `c x + s y - p`, computed in f64 and accepted
//! when its magnitude exceeds the bound below, else recomputed with rationals. Its area is the
//! exact rational of [`crate::profile`]'s closed form. `e^2` is then rounded once to f64 (relative
//! error `<= 2^-53`) and summed in f64; the sums' rounding (relative `<= n u` over `n` samples,
//! about `1e-11` for `10^5` samples) is far below the Monte Carlo error.
//!
//! **Filter bound.** With `|c|, |s| <= 1` and `x, y` in `[0, 1]`: `fl(fl(fl(c x) + fl(s y)) - p)`
//! differs from `c x + s y - p` by at most `gamma_3 (|c x| + |s y| + |p|)` plus `3 * 2^-1074`
//! for underflow, `gamma_3 = 3u / (1 - 3u)` (Higham, *Accuracy and Stability*, 2002, §3.1, for
//! a sum of three terms each with at most one multiplication). The filter uses
//! `4u (|c x| + |s y| + |p|) + 2^-1020`, which exceeds it; a value beyond it has the sign of the
//! exact value.
//!
//! # The interval
//! With `m` the mean of `e^2` over `L` lines and `se = sd(e^2) / sqrt(L)` its standard error,
//! the 95% interval for the mean square is `m +- 1.96 se` (central limit theorem; `e^2` is in
//! `[0, 1]`, so its variance is finite); the interval for the RMS is its square root, clamped at 0.
//!
//! ```
//! use geom_predicates::Point;
//! use primal_sweep::rms::rms_error;
//! let centre = [Point::new(0.5, 0.5).unwrap()];
//! // Any uniform stream on [0, 1) will do; the CLI uses the patterns' seeded PCG stream.
//! let mut rng = sampling_patterns::rng::PatternRng::from_seed(1);
//! let r = rms_error(&centre, 20_000, || rng.unit()).unwrap();
//! // The exact value for one point at the centre is sqrt(sqrt(2)/15 - 1/30) = 0.24687...
//! assert!(r.low <= 0.24688 && 0.24687 <= r.high);
//! ```

use crate::profile::area_above;
use edge_core::EngineError;
use geom_predicates::Point;
use geom_predicates::exact::{U, rational};
use num_rational::BigRational;
use num_traits::Zero;
use std::f64::consts::{FRAC_1_SQRT_2, PI};

/// A Monte Carlo estimate of the RMS error over random lines.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RmsEstimate {
    /// The estimate `sqrt(mean e^2)`.
    pub rms: f64,
    /// The lower end of the 95% confidence interval.
    pub low: f64,
    /// The upper end of the 95% confidence interval.
    pub high: f64,
    /// The mean of `e^2`.
    pub mean_square: f64,
    /// The standard error of that mean.
    pub standard_error: f64,
    /// Lines sampled.
    pub lines: u64,
    /// Side decisions the f64 filter left to exact arithmetic.
    pub exact_sides: u64,
}

/// Whether `z` is strictly on the side `c x + s y > p`, exactly.
fn above(c: f64, s: f64, p: f64, z: Point, exact: &mut u64) -> bool {
    let (cx, sy) = (c * z.x(), s * z.y());
    let v = (cx + sy) - p;
    let bound = 4.0 * U * (cx.abs() + sy.abs() + p.abs()) + f64::from_bits(0x0030_0000_0000_0000);
    if v > bound {
        return true;
    }
    if v < -bound {
        return false;
    }
    *exact += 1;
    rational(c) * rational(z.x()) + rational(s) * rational(z.y()) - rational(p)
        > BigRational::zero()
}

/// The RMS of `A - C/N` over `lines` random lines crossing the square (module doc), drawn from
/// `unit`, a stream of uniform numbers in `[0, 1)` (per draw, `theta` then `r`; draws whose line
/// misses the square are rejected). The engine takes the stream rather than a seed so that it
/// depends on no pattern or RNG crate; the same stream gives the same estimate.
///
/// # Errors
/// [`EngineError::EmptyInput`] for no points.
///
/// # Panics
/// If `lines < 2` (no standard error).
pub fn rms_error(
    points: &[Point],
    lines: u64,
    mut unit: impl FnMut() -> f64,
) -> Result<RmsEstimate, EngineError> {
    if points.is_empty() {
        return Err(EngineError::EmptyInput);
    }
    assert!(lines >= 2, "at least two lines");
    let (mut sum, mut sum2) = (0.0f64, 0.0f64);
    let mut exact = 0;
    let mut done = 0;
    while done < lines {
        let theta = PI * unit();
        let r = FRAC_1_SQRT_2 * (2.0 * unit() - 1.0);
        let (c, s) = (theta.cos(), theta.sin());
        if r.abs() >= 0.5 * (c.abs() + s.abs()) {
            continue;
        }
        let p = 0.5 * (c + s) + r;
        let count = points
            .iter()
            .filter(|&&z| above(c, s, p, z, &mut exact))
            .count();
        let area = area_above(c, s, p);
        let e = area - BigRational::new((count as i64).into(), (points.len() as i64).into());
        let e2 = geom_predicates::exact::to_f64(&(&e * &e));
        sum += e2;
        sum2 += e2 * e2;
        done += 1;
    }
    let l = lines as f64;
    let mean = sum / l;
    let var = ((sum2 - l * mean * mean) / (l - 1.0)).max(0.0);
    let se = (var / l).sqrt();
    Ok(RmsEstimate {
        rms: mean.sqrt(),
        low: (mean - 1.96 * se).max(0.0).sqrt(),
        high: (mean + 1.96 * se).sqrt(),
        mean_square: mean,
        standard_error: se,
        lines,
        exact_sides: exact,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p(x: f64, y: f64) -> Point {
        Point::new(x, y).unwrap()
    }

    /// The RMS estimate over the patterns' seeded stream, as the CLI draws it.
    fn rms_seeded(points: &[Point], lines: u64, seed: u64) -> Result<RmsEstimate, EngineError> {
        let mut rng = sampling_patterns::rng::PatternRng::from_seed(seed);
        rms_error(points, lines, || rng.unit())
    }

    /// One point at the centre: `|e|` is the area of the side without the centre (the smaller
    /// one), and `E[e^2] = int_0^{pi/4} (cos t / 12 + sin^3 t / (60 cos^2 t)) dt
    /// = sqrt(2)/15 - 1/30` (derivation in `docs/records.md`).
    #[test]
    fn centre_point_falls_within_its_interval() {
        let exact = (2f64.sqrt() / 15.0 - 1.0 / 30.0).sqrt();
        for seed in [1, 2, 3] {
            let r = rms_seeded(&[p(0.5, 0.5)], 40_000, seed).unwrap();
            assert!(r.low <= exact && exact <= r.high, "{r:?} vs {exact}");
            assert!(r.high - r.low < 0.01, "{r:?}");
            // Duplicates at the centre give the same errors, line by line.
            let r4 = rms_seeded(&[p(0.5, 0.5); 4], 40_000, seed).unwrap();
            assert_eq!(r.mean_square, r4.mean_square);
        }
    }

    #[test]
    fn the_filter_defers_points_on_a_line_to_exact_arithmetic() {
        // The line x + 0 y = 1/2 through a point exactly on it.
        let mut exact = 0;
        assert!(!above(1.0, 0.0, 0.5, p(0.5, 0.3), &mut exact));
        assert_eq!(exact, 1);
        assert!(above(1.0, 0.0, 0.5, p(0.5f64.next_up(), 0.3), &mut exact));
        assert!(!above(
            1.0,
            0.0,
            0.5,
            p(0.5f64.next_down(), 0.3),
            &mut exact
        ));
        assert!(rms_seeded(&[], 10, 1).is_err());
    }

    #[test]
    fn reproducible_and_a_better_pattern_has_a_lower_rms() {
        let uni = sampling_patterns::uniform(64, 5);
        let jit = sampling_patterns::jittered(8, 5).unwrap();
        let a = rms_seeded(&uni, 5_000, 7).unwrap();
        assert_eq!(a, rms_seeded(&uni, 5_000, 7).unwrap());
        let b = rms_seeded(&jit, 5_000, 7).unwrap();
        assert!(b.high < a.low, "jittered {b:?} vs uniform {a:?}");
    }
}
