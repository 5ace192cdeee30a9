//! A point multiset: the distinct points with their multiplicities.

use geom_predicates::Point;

/// The distinct points of a pattern, sorted, each with its multiplicity.
///
/// Invariant: `distinct` is strictly increasing (by `Point`'s order) and every multiplicity is at
/// least 1; the multiplicities sum to `len()`. Multiplicities and the sweep's tags are `u32`:
/// patterns are limited to `u32::MAX` points (the `edisc` point reader refuses more).
///
/// ```
/// use geom_predicates::Point;
/// use primal_sweep::Multiset;
/// let p = |x, y| Point::new(x, y).unwrap();
/// let set = Multiset::new(&[p(0.5, 0.5), p(0.25, 1.0), p(0.5, 0.5)]);
/// assert_eq!(set.len(), 3);
/// assert_eq!(set.distinct(), &[(p(0.25, 1.0), 1), (p(0.5, 0.5), 2)]);
/// ```
#[derive(Clone, Debug)]
pub struct Multiset {
    distinct: Vec<(Point, u32)>,
    n: usize,
}

impl Multiset {
    /// Groups equal points. O(N log N).
    pub fn new(points: &[Point]) -> Multiset {
        let mut sorted = points.to_vec();
        sorted.sort_unstable();
        let mut distinct: Vec<(Point, u32)> = Vec::new();
        for p in sorted {
            match distinct.last_mut() {
                Some((q, m)) if *q == p => *m += 1,
                _ => distinct.push((p, 1)),
            }
        }
        Multiset {
            distinct,
            n: points.len(),
        }
    }

    /// The distinct points with multiplicities.
    pub fn distinct(&self) -> &[(Point, u32)] {
        &self.distinct
    }

    /// The number of points counted with multiplicity.
    pub fn len(&self) -> usize {
        self.n
    }

    /// True for the empty multiset.
    pub fn is_empty(&self) -> bool {
        self.n == 0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn groups_duplicates() {
        let p = |x, y| Point::new(x, y).unwrap();
        let m = Multiset::new(&[p(0.5, 0.5), p(0.1, 0.2), p(0.5, 0.5), p(0.0, -0.0)]);
        assert_eq!(m.len(), 4);
        assert_eq!(
            m.distinct(),
            &[(p(0.0, 0.0), 1), (p(0.1, 0.2), 1), (p(0.5, 0.5), 2)]
        );
    }
}
