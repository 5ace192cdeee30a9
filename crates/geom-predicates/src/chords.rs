//! The chords that define the candidate lines of the edge discrepancy (notes, section 2) beyond
//! "through two points": the special-slope chords a point bisects, and the vertical chords.

use crate::Point;

/// The chords through `p` that `p` bisects, with both ends on the two sides meeting at a corner:
/// at most four, one per corner. Each is returned as its two ends, which are exact binary64
/// points (doubling is exact, and so is `2x - 1` for `x` in `[1/2, 1]`); `p` is their exact
/// midpoint. Chords that shrink to a point (`p` at that corner) are left out.
///
/// For the corner `(0, 1)` the chord runs from `(0, 2y - 1)` to `(2x, 1)` and exists iff
/// `x <= 1/2` and `y >= 1/2`; the other corners are its mirror images.
///
/// ```
/// use geom_predicates::{special_chords, Point};
/// let p = Point::new(0.25, 0.75).unwrap();
/// let chords: Vec<_> = special_chords(p).collect();
/// assert_eq!(chords.len(), 1);
/// assert_eq!(chords[0].0.to_pair(), (0.0, 0.5));
/// assert_eq!(chords[0].1.to_pair(), (0.5, 1.0));
/// ```
pub fn special_chords(p: Point) -> impl Iterator<Item = (Point, Point)> {
    let (x, y) = p.to_pair();
    let mk = |ax: f64, ay: f64, bx: f64, by: f64| {
        let a = Point::new(ax, ay).expect("chord ends lie in the square");
        let b = Point::new(bx, by).expect("chord ends lie in the square");
        (a != b).then_some((a, b))
    };
    let low_x = x <= 0.5;
    let high_x = x >= 0.5;
    let low_y = y <= 0.5;
    let high_y = y >= 0.5;
    [
        (low_x && low_y).then(|| mk(0.0, 2.0 * y, 2.0 * x, 0.0)),
        (high_x && low_y).then(|| mk(2.0 * x - 1.0, 0.0, 1.0, 2.0 * y)),
        (high_x && high_y).then(|| mk(2.0 * x - 1.0, 1.0, 1.0, 2.0 * y - 1.0)),
        (low_x && high_y).then(|| mk(0.0, 2.0 * y - 1.0, 2.0 * x, 1.0)),
    ]
    .into_iter()
    .flatten()
    .flatten()
}

/// The two ends of the vertical chord `x = c` of the square, bottom first.
pub fn vertical_chord(c: f64) -> (Point, Point) {
    (
        Point::new(c, 0.0).expect("c in [0, 1]"),
        Point::new(c, 1.0).expect("c in [0, 1]"),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p(x: f64, y: f64) -> Point {
        Point::new(x, y).unwrap()
    }

    #[test]
    fn centre_has_four_chords_through_the_corners_neighbours() {
        let chords: Vec<_> = special_chords(p(0.5, 0.5))
            .map(|(a, b)| (a.to_pair(), b.to_pair()))
            .collect();
        assert_eq!(
            chords,
            vec![
                ((0.0, 1.0), (1.0, 0.0)),
                ((0.0, 0.0), (1.0, 1.0)),
                ((0.0, 1.0), (1.0, 0.0)),
                ((0.0, 0.0), (1.0, 1.0)),
            ]
        );
    }

    #[test]
    fn p_is_the_exact_midpoint() {
        for &(x, y) in &[
            (0.1, 0.2),
            (0.7, 0.3),
            (0.9, 0.95),
            (0.3, 0.6),
            (1.0, 0.5),
            (0.5, 1e-300),
        ] {
            let pt = p(x, y);
            for (a, b) in special_chords(pt) {
                assert_eq!((a.x() + b.x()) / 2.0, x);
                assert_eq!((a.y() + b.y()) / 2.0, y);
            }
        }
    }

    #[test]
    fn corner_points_lose_their_own_chord() {
        assert_eq!(special_chords(p(0.0, 0.0)).count(), 0);
        // (1, 0.5): chords for corners (1,0) and (1,1) are the right edge halves... both exist.
        let c: Vec<_> = special_chords(p(1.0, 0.5)).collect();
        assert_eq!(c.len(), 2);
        assert!(c.iter().all(|(a, b)| a.x() == 1.0 && b.x() == 1.0));
    }
}
