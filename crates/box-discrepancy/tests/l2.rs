//! The L2-star discrepancy against an exact rational evaluation, across algorithms, and
//! against the paper's Table 1 and the Poisson expectation.

mod common;

use box_discrepancy::{L2Star, Point, l2_star, l2_star_warnock};
use common::{assert_nearest, degenerate_sets, p};
use geom_predicates::exact::rational;
use num_bigint::BigInt;
use num_rational::BigRational;
use sampling_patterns as sp;

fn int(v: i64) -> BigRational {
    BigRational::from_integer(BigInt::from(v))
}

/// Warnock's formula term by term in BigRational: the independent reference.
fn warnock_rational(points: &[Point]) -> BigRational {
    let n = int(points.len() as i64);
    let one = int(1);
    let q: Vec<(BigRational, BigRational)> = points
        .iter()
        .map(|a| (rational(a.x()), rational(a.y())))
        .collect();
    let mut single = int(0);
    for (x, y) in &q {
        single += (&one - x * x) * (&one - y * y);
    }
    let mut pair = int(0);
    for (xi, yi) in &q {
        for (xj, yj) in &q {
            let mx = if xi > xj { xi } else { xj };
            let my = if yi > yj { yi } else { yj };
            pair += (&one - mx) * (&one - my);
        }
    }
    BigRational::new(1.into(), 9.into()) - single / (int(2) * &n) + pair / (&n * &n)
}

fn check_exact(points: &[Point]) -> L2Star {
    let fast = l2_star(points).unwrap();
    let slow = l2_star_warnock(points).unwrap();
    let want = warnock_rational(points);
    assert_eq!(fast.squared, want);
    assert_eq!(slow, fast);
    // The f64 is the nearest one: within half an ulp.
    assert_nearest(fast.squared_f64, &want);
    fast
}

#[test]
fn one_point_by_hand() {
    // T^2 = 1/9 - (1 - a^2)(1 - b^2)/2 + (1 - a)(1 - b).
    let t = check_exact(&[p(0.5, 0.25)]);
    // 1/9 - (3/4)(15/16)/2 + (1/2)(3/4) = 1/9 - 45/128 + 3/8 = (128 - 405 + 432) / 1152.
    assert_eq!(t.squared, BigRational::new(155.into(), 1152.into()));
    let t = check_exact(&[p(1.0, 1.0)]);
    assert_eq!(t.squared, BigRational::new(1.into(), 9.into()));
    assert_eq!(t.value, 1.0 / 3.0);
}

#[test]
fn matches_the_rational_formula_on_every_scale() {
    // 2^-53 grid (one limb), i/N values (G about 53 + log N: two limbs), tiny and subnormal
    // coordinates (four and seventeen limbs), duplicates, edges and corners.
    let mut sets: Vec<Vec<Point>> = vec![
        sp::uniform(40, 1),
        sp::zaremba(37),
        sp::hammersley(32),
        sp::halton(25),
        sp::grid(5),
        sp::r2(30),
        sp::zaremba(3000)[..40].to_vec(),
    ];
    sets.extend(degenerate_sets());
    for s in &sets {
        check_exact(s);
    }
}

#[test]
fn fast_and_quadratic_agree_on_random_sets() {
    for (n, seed) in [(1, 0), (2, 1), (100, 2), (1000, 3), (3000, 4)] {
        let pts = sp::uniform(n, seed);
        let a = l2_star(&pts).unwrap();
        let b = l2_star_warnock(&pts).unwrap();
        assert_eq!(a, b, "n {n}");
        assert!((a.value - b.value).abs() <= 1e-12 * b.value);
    }
    // Off the 2^-53 grid, with ties in both coordinates.
    let mut pts = sp::zaremba(2000);
    pts.extend(sp::grid(20));
    pts.extend(sp::jittered(10, 5).unwrap());
    assert_eq!(l2_star(&pts).unwrap(), l2_star_warnock(&pts).unwrap());
}

#[test]
fn zaremba_reproduces_table_1() {
    // Dobkin & Mitchell, Table 1, the Zaremba row: T_N printed to three digits.
    for (n, printed) in [(16, "3.58e-2"), (256, "2.55e-3"), (1600, "4.38e-4")] {
        let t = l2_star(&sp::zaremba(n)).unwrap();
        assert_eq!(format!("{:.2e}", t.value), printed, "N = {n}: {}", t.value);
    }
}

#[test]
fn poisson_mean_matches_the_expectation() {
    // E[T_N^2] = (1/4 - 1/9) / N for N independent uniform points.
    let n = 64;
    let trials = 400u64;
    let vals: Vec<f64> = (0..trials)
        .map(|s| l2_star(&sp::uniform(n, 1000 + s)).unwrap().squared_f64)
        .collect();
    let mean = vals.iter().sum::<f64>() / trials as f64;
    let var = vals.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (trials - 1) as f64;
    let se = (var / trials as f64).sqrt();
    let want = (0.25 - 1.0 / 9.0) / n as f64;
    assert!(
        (mean - want).abs() < 4.0 * se,
        "mean {mean}, expected {want}, standard error {se}"
    );
}

#[test]
fn jittered_mean_matches_the_expectation() {
    // For one uniform point per cell of a k x k grid (h = 1/k), E[C/N] = xy exactly, so
    // E[T^2] = (1/N^2) int int sum_cells p(1 - p), p = F_a(x) F_b(y), F_a(x) = clamp((x - a h)/h).
    // The sum is S1(x) S1(y) - S2(x) S2(y) with S_r = sum_a F_a^r, and int S1 = k/2,
    // int S2 = (3k - 1)/6, so E[T^2] = (k^2/4 - (3k - 1)^2/36) / k^4 = (6k - 1) / (36 k^4).
    for k in [4usize, 8] {
        let trials = 400u64;
        let vals: Vec<f64> = (0..trials)
            .map(|s| {
                l2_star(&sp::jittered(k, 5000 + s).unwrap())
                    .unwrap()
                    .squared_f64
            })
            .collect();
        let mean = vals.iter().sum::<f64>() / trials as f64;
        let var = vals.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (trials - 1) as f64;
        let se = (var / trials as f64).sqrt();
        let kf = k as f64;
        let want = (6.0 * kf - 1.0) / (36.0 * kf.powi(4));
        assert!(
            (mean - want).abs() < 4.0 * se,
            "k = {k}: mean {mean}, expected {want}, standard error {se}"
        );
    }
}

#[test]
fn empty_set_is_an_error() {
    assert_eq!(l2_star(&[]), Err(box_discrepancy::BoxError::Empty));
    assert_eq!(l2_star_warnock(&[]), Err(box_discrepancy::BoxError::Empty));
}
