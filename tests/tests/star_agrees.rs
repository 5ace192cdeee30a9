//! The `O(N log^2 N)` star discrepancy equals the `O(N^2)` sweep and the `O(N^3)` brute force
//! exactly (value and canonical worst box) on the shared degenerate generators and the hard
//! cases: duplicates, shared x and y, points on the edges and corners, grids, 1-ulp
//! neighbours, tiny and subnormal coordinates.

use box_discrepancy::{
    StarDiscrepancy, star_discrepancy, star_discrepancy_naive, star_discrepancy_quadratic,
};
use edisc_tests::hard_cases::{hard_cases, ulp_down, ulp_up};
use edisc_tests::{any_family, pt};
use geom_predicates::Point;
use proptest::prelude::*;

/// The largest set the `O(N^3)` brute force runs on here.
const NAIVE_MAX: usize = 120;

fn agree(points: &[Point]) -> Result<StarDiscrepancy, String> {
    let fast = star_discrepancy(points).unwrap();
    let quad = star_discrepancy_quadratic(points).unwrap();
    if fast != quad {
        return Err(format!("fast {fast:?} != quadratic {quad:?}"));
    }
    if points.len() <= NAIVE_MAX {
        let naive = star_discrepancy_naive(points).unwrap();
        if fast != naive {
            return Err(format!("fast {fast:?} != naive {naive:?}"));
        }
    }
    if !fast.worst.check(points) {
        return Err(format!("certificate fails: {:?}", fast.worst));
    }
    Ok(fast)
}

#[test]
fn hard_cases_agree() {
    for case in hard_cases() {
        if let Err(e) = agree(&case.points) {
            panic!("{}: {e}", case.name);
        }
    }
}

#[test]
fn one_ulp_neighbours_agree() {
    // Each point of a dyadic grid, and its neighbours one ulp away in x, in y, in both:
    // counts change between boxes whose areas differ by about 2^-53.
    for k in [2u32, 3, 4, 8] {
        let mut v = Vec::new();
        for i in 0..=k {
            for j in 0..=k {
                let (x, y) = (f64::from(i) / f64::from(k), f64::from(j) / f64::from(k));
                v.push(pt(x, y));
                v.push(pt(ulp_up(x), y));
                v.push(pt(x, ulp_down(y)));
                v.push(pt(ulp_down(x), ulp_up(y)));
            }
        }
        agree(&v).unwrap();
    }
}

#[test]
fn larger_random_and_structured_sets_agree() {
    for (n, seed) in [(500, 1u64), (2000, 2), (3000, 3)] {
        agree(&sampling_patterns::uniform(n, seed)).unwrap();
    }
    agree(&sampling_patterns::sobol(1024)).unwrap();
    agree(&sampling_patterns::halton(1500)).unwrap();
    agree(&sampling_patterns::grid(33)).unwrap();
    agree(&edisc_tests::hard_cases::closed_grid(32)).unwrap();
    agree(&edisc_tests::hard_cases::centred_grid(40)).unwrap();
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    #[test]
    fn families_agree(p in any_family(40)) {
        prop_assert!(agree(&p).is_ok(), "{:?}", agree(&p));
    }

    #[test]
    fn larger_families_agree(p in any_family(400)) {
        prop_assert!(agree(&p).is_ok(), "{:?}", agree(&p));
    }
}
