//! The pencil's lines against direct evaluation: every line's corner sides equal
//! [`CornerSides::of`] its points, every ray is on its line, the lines come in strictly
//! increasing angle, and each ray is on exactly one of them; on random points and on every
//! degenerate family the sweep meets (lines through corners, along edges, duplicates of the
//! corners, collinear runs, points that are not well scaled).

use super::*;
use proptest::prelude::*;

fn p(x: f64, y: f64) -> Point {
    Point::new(x, y).unwrap()
}

/// Builds the pencil about `pivot` over `others` (points equal to the pivot left out), with the
/// corners pushed after the points, as the sweep does; the payload is the point's index, or
/// `100 + i` for corner `i`.
fn pencil(pivot: Point, others: &[Point]) -> Pencil<usize> {
    let mut pencil = Pencil::new();
    pencil.reset(pivot);
    for (k, &q) in others.iter().enumerate() {
        assert_eq!(pencil.push(q, k), q != pivot);
    }
    pencil.push_corners(|i| 100 + i);
    pencil
}

/// The line's other point `q` and the sign `s` with direction `s (q - pivot)`.
fn other_point(pivot: Point, [a, b]: [Point; 2]) -> (Point, i32) {
    if a == pivot { (b, 1) } else { (a, -1) }
}

/// Checks every line of the pencil about `pivot` over `others` against direct evaluation.
fn check(pivot: Point, others: &[Point]) {
    let mut pencil = pencil(pivot, others);
    let expected_rays = pencil.rays().len();
    let mut seen = 0;
    let mut last: Option<(Point, i32)> = None;
    for line in pencil.lines() {
        let [a, b] = line.through();
        assert!(
            a != b && (a == pivot || b == pivot),
            "a line through the pivot"
        );
        assert_eq!(
            line.corner_sides(),
            CornerSides::of(a, b),
            "corner sides about {pivot:?} on {a:?} -> {b:?}"
        );
        assert!(!line.rays().is_empty());
        for r in line.rays() {
            assert_eq!(orient(a, b, r.point()), Orientation::Collinear);
            if let Some(c) = r.corner() {
                assert_eq!(r.point(), Point::CORNERS[c]);
            }
        }
        // The direction is in the half-open upper half-plane (signs of rounded differences
        // are exact) ...
        let (dx, dy) = (b.x() - a.x(), b.y() - a.y());
        assert!(dy > 0.0 || (dy == 0.0 && dx > 0.0), "direction {dx}, {dy}");
        // ... and turns strictly counter-clockwise from one line to the next: the sign of
        // the cross product of `s1 (q1 - p)` and `s2 (q2 - p)` is `s1 s2 orient(p, q1, q2)`.
        let (q, s) = other_point(pivot, [a, b]);
        if let Some((q0, s0)) = last {
            assert_eq!(
                s0 * s * orient(pivot, q0, q).signum(),
                1,
                "lines in angular order"
            );
        }
        last = Some((q, s));
        seen += line.rays().len();
    }
    assert_eq!(seen, expected_rays, "every ray on exactly one line");
}

/// Values that make degenerate configurations likely: the corners' coordinates, halves,
/// quarters, eighths, thirds (rounded), a value that is not well scaled.
const SPECIAL: [f64; 10] = [
    0.0,
    1.0,
    0.5,
    0.25,
    0.75,
    0.125,
    0.875,
    1.0 / 3.0,
    2.0 / 3.0,
    1e-310,
];

#[test]
fn pivots_at_the_corners_on_the_edges_and_inside() {
    let grid: Vec<Point> = SPECIAL
        .iter()
        .flat_map(|&x| SPECIAL.iter().map(move |&y| p(x, y)))
        .collect();
    for &pivot in &grid {
        // Every grid point at once: lines along the edges, through two corners, through the
        // corners and grid points, collinear runs through the pivot, data points on corners.
        check(pivot, &grid);
        // Only the corners.
        check(pivot, &[]);
        // The corners doubled as data points.
        check(pivot, &Point::CORNERS);
    }
}

#[test]
fn lines_along_the_edges_and_diagonals() {
    let on_edges: Vec<Point> = [0.1, 0.3, 0.7]
        .iter()
        .flat_map(|&t| {
            [
                p(t, 0.0),
                p(1.0, t),
                p(t, 1.0),
                p(0.0, t),
                p(t, t),
                p(t, 1.0 - t),
            ]
        })
        .collect();
    for pivot in [
        p(0.1, 0.0),
        p(0.0, 0.3),
        p(0.3, 0.3),
        p(0.5, 0.5),
        p(0.7, 0.3),
        p(1.0, 0.7),
    ] {
        check(pivot, &on_edges);
    }
}

#[test]
fn a_pencil_without_corners_refuses_to_turn() {
    let mut pencil = Pencil::new();
    pencil.reset(p(0.5, 0.5));
    assert!(pencil.push(p(0.25, 0.5), ()));
    let r = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| pencil.lines().count()));
    assert!(r.is_err());
}

#[test]
fn a_point_at_the_pivot_is_no_ray() {
    let mut pencil = Pencil::new();
    pencil.reset(p(0.5, 0.5));
    assert!(!pencil.push(p(0.5, 0.5), ()));
    assert!(pencil.rays().is_empty());
}

fn coordinate() -> impl Strategy<Value = f64> {
    prop_oneof![
        3 => 0.0..=1.0f64,
        1 => prop::sample::select(SPECIAL.to_vec()),
        1 => (0u32..=16).prop_map(|k| f64::from(k) / 16.0),
    ]
}

fn point() -> impl Strategy<Value = Point> {
    (coordinate(), coordinate()).prop_map(|(x, y)| p(x, y))
}

proptest! {
    #[test]
    fn corner_sides_are_exact_on_random_pencils(
        pivot in point(),
        others in prop::collection::vec(point(), 0..40),
    ) {
        check(pivot, &others);
    }

    #[test]
    fn corner_sides_are_exact_on_collinear_runs(
        pivot in point(),
        t in prop::collection::vec(-4i32..=4, 1..12),
        (dx, dy) in (-8i32..=8, -8i32..=8),
    ) {
        // Points pivot + t (dx, dy) / 64 that stay in the square: one line through the pivot.
        let others: Vec<Point> = t
            .iter()
            .filter_map(|&k| {
                let s = f64::from(k) / 64.0;
                Point::new(pivot.x() + s * f64::from(dx), pivot.y() + s * f64::from(dy)).ok()
            })
            .collect();
        check(pivot, &others);
    }
}

#[test]
fn rays_are_in_exact_angular_order() {
    let centre = p(0.5, 0.5);
    let others = [
        p(0.9, 0.5),
        p(0.1, 0.5),
        p(0.5, 0.9),
        p(0.7, 0.7),
        p(0.3, 0.3),
        p(0.2, 0.6),
    ];
    let mut pencil = pencil(centre, &others);
    let _ = pencil.lines();
    let rays = pencil.rays();
    for w in rays.windows(2) {
        assert_ne!(exact_cmp(centre, &w[0], &w[1]), Ordering::Greater);
    }
    // (0.9,0.5) and (0.1,0.5) are one direction (angle 0), first.
    assert_eq!(exact_cmp(centre, &rays[0], &rays[1]), Ordering::Equal);
    assert_eq!(rays[0].key, -1.0);
}
