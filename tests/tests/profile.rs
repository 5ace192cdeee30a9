//! The per-orientation profile against the brute-force engine: its maximum is the edge
//! discrepancy, and no direction exceeds it, on random and degenerate sets.

use edisc_tests::{any_family, pt};
use primal_sweep::profile::{direction_discrepancy, profile};
use proptest::prelude::*;

proptest! {
    #![proptest_config(ProptestConfig::with_cases(120))]

    #[test]
    fn profile_maximum_is_the_edge_discrepancy(pts in any_family(10), k in 1usize..12) {
        let d = primal_sweep::naive(&pts).unwrap().certificate.value;
        let p = profile(&pts, k).unwrap();
        prop_assert_eq!(&p.max, &d);
        prop_assert_eq!(&p.directions[p.worst].value, &d);
        prop_assert!(p.directions.iter().all(|v| v.value <= d));
        prop_assert!(p.directions.iter().all(|v| (0.0..std::f64::consts::PI).contains(&v.theta)));
    }

    #[test]
    fn no_direction_exceeds_the_edge_discrepancy(
        pts in any_family(10),
        a in (0.0f64..=1.0, 0.0f64..=1.0),
        b in (0.0f64..=1.0, 0.0f64..=1.0),
    ) {
        let (a, b) = (pt(a.0, a.1), pt(b.0, b.1));
        prop_assume!(a != b);
        let d = primal_sweep::naive(&pts).unwrap().certificate.value;
        let (v, at) = direction_discrepancy(&pts, a, b).unwrap();
        prop_assert!(v <= d);
        prop_assert!(pts.contains(&at));
    }
}
