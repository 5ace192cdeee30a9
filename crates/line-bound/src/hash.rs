//! The name of a point multiset: one canonical stream of its bits, and its SHA-256.
//!
//! A point set is named independently of the order of its points: the stream is the count
//! (`u64`), then every point's `x` and `y` bits (`u64` each), points in increasing order of
//! `(x bits, y bits)` (the numeric order, and [`Point`]'s `Ord`: coordinates are non-negative
//! and never `-0.0`), all little-endian. Equal multisets give equal streams; a different count,
//! point or multiplicity gives a different stream.
//!
//! Its SHA-256 ([`points_sha256`]) names the set in proof files (`crate::proof`): a proof must
//! not replay against another point set, so the name is a cryptographic hash. The shard JSON
//! that the merge compares records the first 16 bytes of the same hash as 32 hex digits
//! ([`points_hash`]). Both values are written into files, so neither may change (the tests pin
//! them).
//!
//! The verifier (`edge-verify`) computes its SHA-256 with its own code, on purpose.

use geom_predicates::Point;
use sha2::{Digest, Sha256};

/// The canonical stream of `points` (module doc), as `u64` words to be written little-endian.
fn canonical_words(points: &[Point]) -> impl Iterator<Item = u64> {
    let mut sorted = points.to_vec();
    sorted.sort_unstable();
    std::iter::once(points.len() as u64).chain(
        sorted
            .into_iter()
            .flat_map(|p| [p.x().to_bits(), p.y().to_bits()]),
    )
}

/// SHA-256 of the canonical stream of a point multiset (module doc): the name a proof file
/// records.
///
/// ```
/// use geom_predicates::Point;
/// use line_bound::hash::points_sha256;
/// let p = |x, y| Point::new(x, y).unwrap();
/// let a = points_sha256(&[p(0.1, 0.2), p(0.3, 0.4)]);
/// assert_eq!(a, points_sha256(&[p(0.3, 0.4), p(0.1, 0.2)]));
/// assert_ne!(a, points_sha256(&[p(0.1, 0.2), p(0.3, 0.4), p(0.3, 0.4)]));
/// ```
pub fn points_sha256(points: &[Point]) -> [u8; 32] {
    let mut h = Sha256::new();
    for w in canonical_words(points) {
        h.update(w.to_le_bytes());
    }
    h.finalize().into()
}

/// The name shard results record for their point set: the first 16 bytes of
/// [`points_sha256`], as 32 hex digits. Equal multisets have equal names; the merge refuses
/// results whose names differ.
///
/// ```
/// use geom_predicates::Point;
/// use line_bound::hash::points_hash;
/// let p = |x, y| Point::new(x, y).unwrap();
/// assert_eq!(points_hash(&[p(0.1, 0.2), p(0.3, 0.4)]), points_hash(&[p(0.3, 0.4), p(0.1, 0.2)]));
/// assert_ne!(points_hash(&[p(0.1, 0.2)]), points_hash(&[p(0.1, 0.25)]));
/// ```
pub fn points_hash(points: &[Point]) -> String {
    points_sha256(points)[..16]
        .iter()
        .map(|b| format!("{b:02x}"))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p(x: f64, y: f64) -> Point {
        Point::new(x, y).unwrap()
    }

    /// The values written into proof files and shard JSON: they must never change.
    #[test]
    fn both_names_are_pinned() {
        let pts = [p(0.3, 0.4), p(0.0, 1.0), p(0.1, 0.2), p(0.3, 0.4)];
        assert_eq!(points_hash(&pts), "a3943541311e95a328dd8825709d9973");
        let hex: String = points_sha256(&pts)
            .iter()
            .map(|b| format!("{b:02x}"))
            .collect();
        assert_eq!(
            hex,
            "a3943541311e95a328dd8825709d9973fdd649d763f73692b86b3a77172660cf"
        );
    }

    #[test]
    fn the_names_follow_the_multiset() {
        let a = [p(0.1, 0.2), p(0.3, 0.4)];
        let doubled = [p(0.1, 0.2), p(0.3, 0.4), p(0.3, 0.4)];
        assert_ne!(points_hash(&a), points_hash(&doubled));
        assert_ne!(points_sha256(&a), points_sha256(&doubled));
        // x and y are not interchangeable.
        assert_ne!(points_hash(&[p(0.1, 0.2)]), points_hash(&[p(0.2, 0.1)]));
        assert_eq!(points_hash(&[]), points_hash(&[]));
    }
}
