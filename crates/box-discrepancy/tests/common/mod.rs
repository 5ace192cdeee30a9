//! Helpers of the L2 tests (`l2.rs`, `l2_family.rs`): a point constructor, the degenerate sets
//! that both hold their exact evaluations to, and the check that an `f64` is the nearest one.

use box_discrepancy::Point;
use geom_predicates::exact::rational;
use num_rational::BigRational;
use num_traits::Signed;
use sampling_patterns as sp;

/// The point `(x, y)` of the unit square.
pub fn p(x: f64, y: f64) -> Point {
    Point::new(x, y).unwrap()
}

/// Sets that stress an exact evaluation: corners and the centre, one point repeated, points on
/// the midlines, coordinates far below `2^-53` (`G` between 63 and 126: the native two-limb
/// path; `1e-30` to `1e-300` and subnormals: many limbs), and uniform sets doubled.
pub fn degenerate_sets() -> Vec<Vec<Point>> {
    let mut sets = vec![
        vec![
            p(0.0, 0.0),
            p(1.0, 1.0),
            p(0.0, 1.0),
            p(1.0, 0.0),
            p(0.5, 0.5),
        ],
        vec![p(0.3, 0.3); 6],
        vec![p(0.3, 0.3); 7],
        vec![
            p(0.5, 0.1),
            p(0.5, 0.7),
            p(0.5, 0.5),
            p(0.2, 0.5),
            p(0.9, 0.5),
        ],
        vec![
            p(1e-20, 0.3),
            p(0.7, 2f64.powi(-70)),
            p(0.1, 0.2),
            p(1.0 / 3.0, 2.0 / 3.0),
        ],
        vec![
            p(1e-20, 0.3),
            p(0.7, 2f64.powi(-70)),
            p(1.0 / 3.0, 2.0 / 3.0),
        ],
        vec![p(1e-30, 0.5), p(0.5, 1e-40), p(0.1, 0.7)],
        vec![p(1e-300, 0.5), p(0.5, 1e-200), p(0.25, 0.75)],
        vec![
            p(f64::from_bits(1), 0.25),
            p(0.75, f64::MIN_POSITIVE),
            p(0.2, 0.9),
        ],
        vec![
            p(f64::from_bits(1), 0.25),
            p(0.75, f64::MIN_POSITIVE),
            p(0.5f64.next_up(), 0.5f64.next_down()),
        ],
    ];
    for seed in [2, 3] {
        let mut dup = sp::uniform(10, seed);
        dup.extend_from_within(..);
        sets.push(dup);
    }
    sets
}

/// `approx` is the `f64` nearest `exact`: within half an ulp of it.
pub fn assert_nearest(approx: f64, exact: &BigRational) {
    let err = (rational(approx) - exact).abs();
    assert!(
        err <= rational(approx * f64::EPSILON / 2.0),
        "{approx} is not the f64 nearest {exact}"
    );
}
