//! Property tests: the fast algorithms against their references on degenerate generators.

use box_discrepancy::{
    Point, l2_star, l2_star_warnock, star_discrepancy, star_discrepancy_naive,
    star_discrepancy_quadratic,
};
use proptest::prelude::*;

/// A coordinate that is often on a coarse grid (ties, edges, corners), sometimes tiny or
/// arbitrary.
fn coord() -> impl Strategy<Value = f64> {
    prop_oneof![
        4 => (0u32..=8).prop_map(|k| f64::from(k) / 8.0),
        1 => Just(1.0),
        1 => Just(0.0),
        1 => (1u32..200).prop_map(|k| 2f64.powi(-(k as i32))),
        3 => 0.0f64..=1.0,
    ]
}

fn points(max: usize) -> impl Strategy<Value = Vec<Point>> {
    prop::collection::vec((coord(), coord()), 1..max).prop_map(|v| {
        v.into_iter()
            .map(|(x, y)| Point::new(x, y).unwrap())
            .collect()
    })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    #[test]
    fn star_matches_brute_force(p in points(25)) {
        let fast = star_discrepancy(&p).unwrap();
        let slow = star_discrepancy_naive(&p).unwrap();
        prop_assert_eq!(&fast, &slow);
        prop_assert_eq!(&star_discrepancy_quadratic(&p).unwrap(), &slow);
        prop_assert!(fast.worst.check(&p));
    }

    #[test]
    fn l2_fast_matches_warnock(p in points(60)) {
        prop_assert_eq!(l2_star(&p).unwrap(), l2_star_warnock(&p).unwrap());
    }
}
