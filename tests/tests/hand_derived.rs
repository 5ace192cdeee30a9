//! Small cases whose edge discrepancy is derived by hand, held against every exact engine.
//!
//! Notation: for a line L and the open half-plane S on one side, `A` is the area of the square
//! in S; a point set of N points has `d(L) = max(A - C_open/N, C_closed/N - A)`, and no `d` can
//! exceed 1.

use geom_predicates::Point;
use num_rational::BigRational;

fn p(x: f64, y: f64) -> Point {
    Point::new(x, y).unwrap()
}

fn q(n: i64, d: i64) -> BigRational {
    BigRational::new(n.into(), d.into())
}

/// Every exact engine returns `expected`, with a certificate that verifies.
fn check(points: &[Point], expected: BigRational) {
    let results = [
        ("naive", primal_sweep::naive(points).unwrap()),
        ("sweep", primal_sweep::sweep(points).unwrap()),
        ("dual", dual_arrangement::edge_discrepancy(points).unwrap()),
        ("bound", line_bound::bound(points).unwrap()),
    ];
    for (name, r) in results {
        assert_eq!(r.certificate.value, expected, "{name} on {points:?}");
        assert!(
            edge_verify::verify(points, &r.certificate).is_ok(),
            "{name}: {:?}",
            r.certificate
        );
    }
}

#[test]
fn one_point_at_the_centre_gives_one_half() {
    // A line through the centre c halves the square (central symmetry): A = 1/2 on each side,
    // C_open = 0, C_closed = 1, so d = max(1/2, 1 - 1/2) = 1/2. A line missing c has c in one
    // open side S, of area A_S, with C_open = C_closed = 1 there, so (taking d on S)
    // d = max(A_S - 1, 1 - A_S) = 1 - A_S. Translating the line towards c shrinks S until the
    // line passes through c, where S has area 1/2; so A_S >= 1/2 and d <= 1/2. Hence D = 1/2.
    check(&[p(0.5, 0.5)], q(1, 2));
    // Duplicates change nothing: the same fractions of N.
    check(&[p(0.5, 0.5); 5], q(1, 2));
}

#[test]
fn a_point_on_the_boundary_gives_one() {
    // Every d is at most 1. For a point on an edge (or at a corner), the line along that edge
    // has the whole square, area 1, strictly on one side and the point on the line:
    // d = A - C_open/N = 1 - 0 = 1. Hence D = 1.
    check(&[p(0.0, 0.0)], q(1, 1));
    check(&[p(0.5, 0.0)], q(1, 1));
    check(&[p(1.0, 0.3)], q(1, 1));
}

#[test]
fn one_point_off_centre_needs_the_special_slope() {
    // With one point p, the argument of the centre case gives D = 1 - a(p), where a(p) is the
    // least area cut off by a line through p. For p = (1/4, 1/4) the smallest piece is a
    // triangle at the corner (0, 0): a line through p meeting both legs of the corner cuts a
    // triangle whose area is least when p bisects the chord (the special slope), the chord
    // from (0, 1/2) to (1/2, 0), area 1/8. Pieces at the other corners or across the square
    // are larger: the vertical and horizontal lines through p cut 1/4. So D = 1 - 1/8 = 7/8,
    // and without the special-slope candidates an engine would report only 5/6 (the best line
    // through a corner, from (0, 1) through p to (1/3, 0), cuts 1/6).
    check(&[p(0.25, 0.25)], q(7, 8));
    // The same by symmetry at the other corners.
    check(&[p(0.75, 0.25)], q(7, 8));
    check(&[p(0.75, 0.75)], q(7, 8));
    check(&[p(0.25, 0.75)], q(7, 8));
}

#[test]
fn two_points_on_an_edge_give_one() {
    // Two points on the left edge, (0, 1/4) and (0, 3/4): the line x = 0 has area 1 on its right
    // and both points on it, so d = 1 - 0/2 = 1, and D = 1 (no d exceeds 1).
    check(&[p(0.0, 0.25), p(0.0, 0.75)], q(1, 1));
}
