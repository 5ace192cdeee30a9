//! The centered, wrap-around and mixture L2 discrepancies against a direct exact evaluation
//! of SciPy's pair formulas, term by term in `BigRational` (`O(N^2)`).

mod common;

use box_discrepancy::{L2Discrepancy, L2Kind, Point, l2_discrepancy, l2_family};
use common::{assert_nearest, degenerate_sets, p};
use geom_predicates::exact::rational;
use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::Signed;
use sampling_patterns as sp;

fn q(n: i64, d: i64) -> BigRational {
    BigRational::new(BigInt::from(n), BigInt::from(d))
}

/// SciPy's formulas (d = 2), evaluated directly over all ordered pairs.
fn direct(points: &[Point], kind: L2Kind) -> BigRational {
    let n = BigRational::from_integer(BigInt::from(points.len()));
    let half = q(1, 2);
    let c: Vec<[BigRational; 2]> = points
        .iter()
        .map(|a| [rational(a.x()), rational(a.y())])
        .collect();
    let single_factor = |u: &BigRational| -> BigRational {
        let z = u - &half;
        let az = z.abs();
        match kind {
            L2Kind::Centered => q(1, 1) + &az / q(2, 1) - &z * &z / q(2, 1),
            L2Kind::WrapAround => q(0, 1),
            L2Kind::Mixture => q(5, 3) - &az / q(4, 1) - &z * &z / q(4, 1),
        }
    };
    let pair_factor = |u: &BigRational, v: &BigRational| -> BigRational {
        let (zu, zv) = ((u - &half).abs(), (v - &half).abs());
        let d = (u - v).abs();
        match kind {
            L2Kind::Centered => q(1, 1) + zu / q(2, 1) + zv / q(2, 1) - d / q(2, 1),
            L2Kind::WrapAround => q(3, 2) - &d * (q(1, 1) - &d),
            L2Kind::Mixture => {
                q(15, 8) - zu / q(4, 1) - zv / q(4, 1) - q(3, 4) * &d + &d * &d / q(2, 1)
            }
        }
    };
    let mut single = q(0, 1);
    for a in &c {
        single += single_factor(&a[0]) * single_factor(&a[1]);
    }
    let mut pair = q(0, 1);
    for a in &c {
        for b in &c {
            pair += pair_factor(&a[0], &b[0]) * pair_factor(&a[1], &b[1]);
        }
    }
    let (c0, c1) = match kind {
        L2Kind::Centered => (q(13, 12) * q(13, 12), q(-2, 1)),
        L2Kind::WrapAround => (-(q(4, 3) * q(4, 3)), q(0, 1)),
        L2Kind::Mixture => (q(19, 12) * q(19, 12), q(-2, 1)),
    };
    c0 + c1 * single / &n + pair / (&n * &n)
}

fn check(points: &[Point]) -> [L2Discrepancy; 3] {
    let all = l2_family(points).unwrap();
    for d in &all {
        let want = direct(points, d.kind);
        assert_eq!(d.squared, want, "{:?} on {points:?}", d.kind);
        assert_eq!(d, &l2_discrepancy(points, d.kind).unwrap());
        assert!(!d.squared.is_negative());
        // The f64 is within half an ulp of the exact square.
        assert_nearest(d.squared_f64, &want);
    }
    all
}

#[test]
fn single_points_by_hand() {
    // (1/2, 1/2): z = 0. CD^2 = (13/12)^2 - 2 + 1; WD^2 = -(4/3)^2 + (3/2)^2;
    // MD^2 = (19/12)^2 - 2 (5/3)^2 + (15/8)^2.
    let [cd, wd, md] = check(&[p(0.5, 0.5)]);
    assert_eq!(cd.squared, q(25, 144));
    assert_eq!(wd.squared, q(17, 36));
    assert_eq!(md.squared, q(269, 576));
    // Any single point has WD^2 = 17/36: the pair factor of (i, i) is 3/2 per coordinate.
    let [_, wd, _] = check(&[p(0.1, 0.9)]);
    assert_eq!(wd.squared, q(17, 36));
}

#[test]
fn matches_the_direct_formula_on_small_and_degenerate_sets() {
    let mut sets: Vec<Vec<Point>> = vec![
        sp::uniform(30, 1),
        sp::uniform(7, 2),
        sp::zaremba(21),
        sp::hammersley(16),
        sp::halton(25),
        sp::grid(5),
        sp::grid(4),
    ];
    sets.extend(degenerate_sets());
    for s in &sets {
        check(s);
    }
}

#[test]
fn random_sets_of_a_hundred_points() {
    for seed in 0..2 {
        check(&sp::uniform(80, 10 + seed));
    }
    check(&sp::sobol(64));
}
