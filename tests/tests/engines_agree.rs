//! The engines return the same exact rational on random and degenerate inputs, and every
//! certificate they return verifies independently.

use edisc_tests::{any_family, boundary, coarse_grid, collinear, duplicates, shared_x, uniform};
use geom_predicates::Point;
use proptest::prelude::*;

fn check(points: &[Point]) -> Result<(), TestCaseError> {
    let slow = primal_sweep::naive(points).unwrap();
    let fast = primal_sweep::sweep(points).unwrap();
    prop_assert_eq!(
        &fast.certificate.value,
        &slow.certificate.value,
        "points: {:?}",
        points
    );
    let bound = line_bound::bound(points).unwrap();
    prop_assert_eq!(
        &bound.certificate.value,
        &slow.certificate.value,
        "bound on points: {:?}",
        points
    );
    for r in [&slow, &fast, &bound] {
        let re = edge_verify::verify(points, &r.certificate);
        prop_assert!(
            re.is_ok(),
            "certificate {:?} fails: {:?}",
            r.certificate,
            re
        );
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    #[test]
    fn random_points(points in uniform(24)) { check(&points)?; }

    #[test]
    fn coarse_dyadic_grid(points in coarse_grid(24)) { check(&points)?; }

    #[test]
    fn many_duplicates(points in duplicates(16)) { check(&points)?; }

    #[test]
    fn edges_and_corners(points in boundary(16)) { check(&points)?; }

    #[test]
    fn all_collinear(points in collinear(16)) { check(&points)?; }

    #[test]
    fn sharing_x(points in shared_x(16)) { check(&points)?; }

    #[test]
    fn mixed_families(a in any_family(10), b in any_family(10)) {
        let mut points = a;
        points.extend(b);
        check(&points)?;
    }
}
