//! The exact star discrepancy against brute force, on random and degenerate sets.

use box_discrepancy::{
    BoxKind, Point, star_discrepancy, star_discrepancy_naive, star_discrepancy_quadratic,
};
use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::Signed;
use sampling_patterns as sp;

fn p(x: f64, y: f64) -> Point {
    Point::new(x, y).unwrap()
}

fn q(a: i64, b: i64) -> BigRational {
    BigRational::new(BigInt::from(a), BigInt::from(b))
}

/// All three algorithms agree exactly, value and canonical box; the box re-checks.
fn check(points: &[Point]) -> BigRational {
    let fast = star_discrepancy(points).unwrap();
    let quad = star_discrepancy_quadratic(points).unwrap();
    let slow = star_discrepancy_naive(points).unwrap();
    assert_eq!(fast, slow, "{points:?}");
    assert_eq!(quad, slow, "{points:?}");
    assert_eq!(fast.value, fast.worst.value);
    assert!(fast.worst.check(points), "certificate fails for {points:?}");
    assert_eq!(fast.n, points.len());
    fast.value
}

/// Coordinates rounded to multiples of 1/k, so that ties and edge points abound.
fn snapped(n: usize, k: u32, seed: u64) -> Vec<Point> {
    sp::uniform(n, seed)
        .iter()
        .map(|a| {
            let s = |v: f64| (v * f64::from(k + 1)).floor().min(f64::from(k)) / f64::from(k);
            p(s(a.x()), s(a.y()))
        })
        .collect()
}

#[test]
fn single_points_by_hand() {
    // At the origin the closed box [0,0]^2 holds it: 1 - 0.
    assert_eq!(check(&[p(0.0, 0.0)]), q(1, 1));
    // At (1,1) the open box [0,1)^2 misses it: 1 - 0.
    assert_eq!(check(&[p(1.0, 1.0)]), q(1, 1));
    let d = star_discrepancy(&[p(1.0, 1.0)]).unwrap();
    assert_eq!(d.worst.kind, BoxKind::Open);
    // At (1/2, 1/2): closed box, 1 - 1/4.
    assert_eq!(check(&[p(0.5, 0.5)]), q(3, 4));
    // At (1/4, 1/2): the open box [0,1) x [0,1/2) misses it (area 1/2), the closed box
    // [0,1/4] x [0,1/2] holds it (1 - 1/8): 7/8.
    assert_eq!(check(&[p(0.25, 0.5)]), q(7, 8));
}

#[test]
fn agrees_with_brute_force_on_random_sets() {
    for seed in 0..60 {
        let n = 1 + (seed as usize * 7) % 40;
        check(&sp::uniform(n, seed));
    }
}

#[test]
fn agrees_with_brute_force_on_degenerate_sets() {
    let mut sets: Vec<Vec<Point>> = vec![
        vec![p(0.3, 0.7); 5],
        vec![p(0.0, 0.0); 3],
        vec![p(1.0, 1.0), p(1.0, 1.0), p(0.0, 0.0)],
        vec![p(0.0, 0.5), p(1.0, 0.5), p(0.5, 0.0), p(0.5, 1.0)],
        vec![p(0.0, 0.0), p(1.0, 0.0), p(0.0, 1.0), p(1.0, 1.0)],
        vec![p(0.2, 0.2), p(0.2, 0.6), p(0.2, 0.9), p(0.7, 0.2)],
        sp::grid(1),
        sp::grid(4),
        sp::grid(7),
        sp::hammersley(16),
        sp::sobol(32),
        sp::zaremba(16),
        sp::rank1_lattice(13, [1, 5]),
        sp::jittered(4, 3).unwrap(),
    ];
    for k in [1, 2, 3, 4, 8] {
        for seed in 0..8 {
            sets.push(snapped(3 + seed as usize * 4, k, seed));
        }
    }
    // Tiny and subnormal coordinates.
    sets.push(vec![
        p(f64::from_bits(1), 1.0),
        p(1e-300, 1e-300),
        p(0.5, 0.5),
    ]);
    for s in &sets {
        check(s);
    }
}

#[test]
fn the_grid_has_the_closed_form_value() {
    // For the k x k grid of cell centres the worst box is the closed [0, 1 - 1/(2k)]^2,
    // holding every point: D* = 1 - (1 - 1/(2k))^2 = 1/k - 1/(4k^2) (7/16 for k = 2).
    // Exact for k a power of two, where the centres are exact binary64 values.
    for k in [1, 2, 4, 8, 16i64] {
        let v = check(&sp::grid(k as usize));
        assert_eq!(v, q(4 * k - 1, 4 * k * k), "k = {k}");
    }
    // Otherwise the rounded centres shift the value by about 1e-17; brute force decides.
    for k in [3, 5, 6, 7] {
        let v = check(&sp::grid(k as usize));
        let diff = v - q(4 * k - 1, 4 * k * k);
        assert!(diff.abs() < q(1, 1_000_000_000_000_000), "k = {k}");
    }
}

#[test]
fn medium_sets_agree_with_brute_force() {
    check(&sp::uniform(150, 99));
    check(&snapped(150, 10, 98));
    check(&sp::halton(120));
}

#[test]
fn empty_set_is_an_error() {
    assert_eq!(
        star_discrepancy(&[]).map(|d| d.value),
        Err(box_discrepancy::BoxError::Empty)
    );
}

#[test]
fn hammersley_matches_de_clercks_closed_form() {
    // L. De Clerck, Monatsh. Math. 101 (1986): the 2^m-point Hammersley set has
    // N D*_N = m/3 + 13/9 - (-1)^m 4 / (9 2^m), here checked exactly for m = 2..=11
    // (for m = 1, the two points (0,0) and (1/2,1/2), D* = 3/4 by brute force).
    assert_eq!(check(&sp::hammersley(2)), q(3, 4));
    for m in 2..=11u32 {
        let n = 1i64 << m;
        let sign = if m % 2 == 0 { 1 } else { -1 };
        let nd = q(i64::from(m), 3) + q(13, 9) - q(sign * 4, 9 * n);
        let d = star_discrepancy(&sp::hammersley(n as usize)).unwrap();
        assert_eq!(d.value, nd / BigInt::from(n), "m = {m}");
        assert!(d.worst.check(&sp::hammersley(n as usize)));
    }
}
