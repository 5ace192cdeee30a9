//! The searches' random stream: `sampling_patterns::rng::PatternRng` (PCG-64 seeded by
//! SplitMix64, pinned by that crate's golden tests), plus uniform points on the `2^-53` grid.
//!
//! Sharing the generator with the patterns means the off-line search's start, `uniform(n,
//! seed)`, and its later draws come from one definition.

use geom_predicates::Point;
use sampling_patterns::rng::PatternRng;

/// A seeded, platform-independent random stream for the searches.
#[derive(Clone, Debug)]
pub struct SearchRng {
    inner: PatternRng,
}

impl SearchRng {
    /// The stream of `seed`; the same as `PatternRng::from_seed(seed)`.
    pub fn from_seed(seed: u64) -> SearchRng {
        SearchRng {
            inner: PatternRng::from_seed(seed),
        }
    }

    /// The next 64 random bits.
    #[inline]
    pub fn next_u64(&mut self) -> u64 {
        self.inner.next_u64()
    }

    /// A uniform multiple of `2^-53` in `[0, 1)`.
    #[inline]
    pub fn unit(&mut self) -> f64 {
        self.inner.unit()
    }

    /// A uniform point: two [`unit`](Self::unit) draws, `x` first.
    #[inline]
    pub fn point(&mut self) -> Point {
        let x = self.unit();
        let y = self.unit();
        Point::new(x, y).expect("unit() is in [0, 1)")
    }

    /// A standard normal draw: Box-Muller on two [`unit`](Self::unit) draws (`1 - unit()` is in
    /// `(0, 1]`, so the logarithm is finite).
    #[inline]
    pub fn normal(&mut self) -> f64 {
        let u = 1.0 - self.unit();
        let v = self.unit();
        (-2.0 * u.ln()).sqrt() * (std::f64::consts::TAU * v).cos()
    }

    /// A uniform integer in `0..bound` (0 when `bound` is 0).
    #[inline]
    pub fn below(&mut self, bound: u64) -> u64 {
        if bound == 0 {
            0
        } else {
            self.inner.below(bound)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn points_are_the_uniform_pattern_stream() {
        let mut rng = SearchRng::from_seed(11);
        let pts: Vec<Point> = (0..5).map(|_| rng.point()).collect();
        assert_eq!(pts, sampling_patterns::uniform(5, 11));
    }
}
