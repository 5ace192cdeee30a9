//! Every exact engine, held to the independent oracle (`edisc_tests::oracle`, which shares no
//! code with the kernel or the engines) on small random and degenerate inputs: the same
//! rational, exactly.

use edisc_tests::oracle;
use edisc_tests::{any_family, boundary, coarse_grid, collinear, duplicates, shared_x, uniform};
use geom_predicates::Point;
use num_rational::BigRational;
use proptest::prelude::*;

/// The value of every exact engine on `points`, by name.
fn engines(points: &[Point]) -> Vec<(&'static str, BigRational)> {
    let mut out = vec![
        (
            "naive",
            primal_sweep::naive(points).unwrap().certificate.value,
        ),
        (
            "sweep",
            primal_sweep::sweep(points).unwrap().certificate.value,
        ),
        (
            "sweep on 2 threads",
            primal_sweep::sweep_threads(points, 2, |_, _| {})
                .unwrap()
                .certificate
                .value,
        ),
        (
            "dual",
            dual_arrangement::edge_discrepancy(points)
                .unwrap()
                .certificate
                .value,
        ),
        (
            "off-line search table",
            pattern_search::OfflineSearch::new(points.to_vec())
                .unwrap()
                .discrepancy()
                .clone(),
        ),
    ];
    let mut online = pattern_search::OnlineSearch::new();
    for &p in points {
        online.add_best(&[p]);
    }
    out.push((
        "on-line search, one point at a time",
        online.discrepancy().unwrap().clone(),
    ));
    out
}

fn check(points: &[Point]) -> Result<(), TestCaseError> {
    let pairs: Vec<(f64, f64)> = points.iter().map(|p| (p.x(), p.y())).collect();
    let truth = oracle::edge_discrepancy(&pairs);
    for (name, value) in engines(points) {
        prop_assert_eq!(&value, &truth, "{} on {:?}", name, points);
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    #[test]
    fn random_points(points in uniform(10)) { check(&points)?; }

    #[test]
    fn coarse_dyadic_grid(points in coarse_grid(10)) { check(&points)?; }

    #[test]
    fn many_duplicates(points in duplicates(8)) { check(&points)?; }

    #[test]
    fn edges_and_corners(points in boundary(8)) { check(&points)?; }

    #[test]
    fn all_collinear(points in collinear(8)) { check(&points)?; }

    #[test]
    fn sharing_x(points in shared_x(8)) { check(&points)?; }

    #[test]
    fn mixed_families(a in any_family(5), b in any_family(5)) {
        let mut points = a;
        points.extend(b);
        check(&points)?;
    }
}

/// The named hard cases small enough for the oracle.
#[test]
fn small_hard_cases() {
    let mut held = 0;
    for case in edisc_tests::hard_cases::hard_cases() {
        if case.points.len() <= 40 {
            check(&case.points).unwrap();
            held += 1;
        }
    }
    assert!(held >= 3, "only {held} hard cases are small enough");
}
