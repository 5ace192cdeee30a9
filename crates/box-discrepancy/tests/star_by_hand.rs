//! Star discrepancies derived by hand (not by running the code), held against all three
//! algorithms, value and canonical box.

use box_discrepancy::{
    BoxKind, Point, StarDiscrepancy, star_discrepancy, star_discrepancy_naive,
    star_discrepancy_quadratic,
};
use geom_predicates::exact::rational;
use num_bigint::BigInt;
use num_rational::BigRational;

fn p(x: f64, y: f64) -> Point {
    Point::new(x, y).unwrap()
}

fn q(a: i64, b: i64) -> BigRational {
    BigRational::new(BigInt::from(a), BigInt::from(b))
}

fn all_three(points: &[Point]) -> StarDiscrepancy {
    let d = star_discrepancy(points).unwrap();
    assert_eq!(d, star_discrepancy_quadratic(points).unwrap());
    assert_eq!(d, star_discrepancy_naive(points).unwrap());
    assert!(d.worst.check(points));
    d
}

#[test]
fn one_point_on_the_diagonal() {
    // One point (a, a). A box missing it has x <= a or y <= a (open at the point), so area
    // at most a, reached by the open box [0, 1) x [0, a); a box holding it has x, y >= a, so
    // error 1 - xy <= 1 - a^2, reached by the closed box [0, a]^2. D* = max(a, 1 - a^2),
    // least at the golden ratio's a = (sqrt 5 - 1)/2 = 0.618..., the optimum for N = 1.
    let golden = (5f64.sqrt() - 1.0) / 2.0;
    for a in [
        0.0,
        0.25,
        0.5,
        0.6,
        0.75,
        1.0,
        golden,
        golden.next_up(),
        1e-300,
    ] {
        let d = all_three(&[p(a, a)]);
        let ra = rational(a);
        let other = q(1, 1) - &ra * &ra;
        let want = if ra > other {
            ra.clone()
        } else {
            other.clone()
        };
        assert_eq!(d.value, want, "a = {a}");
        let kind = if ra > other {
            BoxKind::Open
        } else {
            BoxKind::Closed
        };
        assert_eq!(d.worst.kind, kind, "a = {a}");
        assert!(d.value_f64 >= 0.618, "a = {a}");
    }
    // Either side of the golden a the value is the larger of the two branches.
    assert!(all_three(&[p(golden, golden)]).value_f64 < 0.6181);
}

#[test]
fn closed_k_by_k_grids() {
    // The (k+1)^2 points {0, 1/k, ..., 1}^2. The open box [0, 1)^2 misses the top row and
    // the right column, 2k + 1 points, with area 1: error (2k + 1)/(k + 1)^2, exact for every
    // k (its count and area do not depend on how i/k rounds). Every other box is smaller: an
    // open box with corner (i/k, j/k) holds ij points, error ij (2k + 1)/(k^2 (k + 1)^2),
    // largest at i = j = k; a closed one holds (i + 1)(j + 1) points, error
    // ((i + j + 1) k^2 - ij (2k + 1)) / (k^2 (k + 1)^2), linear in j for fixed i, so largest at
    // j = 0 or k, where it is at most 1/(k + 1) < (2k + 1)/(k + 1)^2. (For k not a power of
    // two the rounding of i/k moves these by about 1e-16, far less than the gaps.)
    for k in 1..=12i64 {
        let mut pts = Vec::new();
        for i in 0..=k {
            for j in 0..=k {
                pts.push(p(i as f64 / k as f64, j as f64 / k as f64));
            }
        }
        let d = all_three(&pts);
        assert_eq!(d.value, q(2 * k + 1, (k + 1) * (k + 1)), "k = {k}");
        assert_eq!(
            (d.worst.x, d.worst.y, d.worst.kind),
            (1.0, 1.0, BoxKind::Open)
        );
        assert_eq!(d.worst.count as i64, k * k);
    }
}

#[test]
fn eight_point_fibonacci_lattice() {
    // F_6 = 8, F_5 = 5: the points (i/8, (5i mod 8)/8), in eighths (0,0) (1,5) (2,2) (3,7)
    // (4,4) (5,1) (6,6) (7,3). In units of 1/64 a closed box with corner (a, b) (eighths) has
    // error 8 C - ab with C = #{i <= a, y_i <= b}: per a, the largest over b is 8, 11, 14, 11,
    // 12, 15 (a = 5, b = 5: C = 5), 14, 15 (a = b = 7: C = 8). An open box with corner (a, b)
    // has error ab - 8 #{i < a, y_i < b}: per a at most -1, 2, -1, 4, 4, 2, 4 for a = 1..7 and
    // 0 at a = 8 or b = 8. So D* = 15/64; the canonical box (smallest y) is the closed
    // [0, 5/8]^2 with 5 points.
    let pts: Vec<Point> = (0..8)
        .map(|i| p(f64::from(i) / 8.0, f64::from((5 * i) % 8) / 8.0))
        .collect();
    let d = all_three(&pts);
    assert_eq!(d.value, q(15, 64));
    assert_eq!(
        (d.worst.x, d.worst.y, d.worst.kind, d.worst.count),
        (0.625, 0.625, BoxKind::Closed, 5)
    );
}
