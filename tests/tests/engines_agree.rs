//! The engines return the same exact rational and the same certificate (the canonical line,
//! `edge_core::canonical`) on random and degenerate inputs, and every certificate they return
//! verifies independently.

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
    prop_assert_eq!(
        &fast.certificate,
        &slow.certificate,
        "sweep on {:?}",
        points
    );
    prop_assert_eq!(
        &bound.certificate,
        &slow.certificate,
        "bound on {:?}",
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

edisc_tests::family_proptests!(200, check);
