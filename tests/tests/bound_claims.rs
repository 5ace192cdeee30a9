//! Every claim of the bound engine besides its exact value is true: a stopped run's interval
//! holds `D` (also after the search gave up for the sweep), and a lower bound above `D` is
//! never answered with a value marked exact (`edisc_tests::claims`), on the named hard cases,
//! on the property generators and on the sampling patterns, against an exact engine.

use edisc_tests::claims::check_claims;
use edisc_tests::hard_cases::{NAIVE_MAX, hard_cases};
use geom_predicates::Point;
use proptest::prelude::*;

fn exact(points: &[Point]) -> num_rational::BigRational {
    let r = if points.len() <= NAIVE_MAX {
        primal_sweep::naive(points)
    } else {
        primal_sweep::sweep(points)
    };
    r.unwrap().certificate.value
}

#[test]
fn hard_cases_claim_only_what_is_true() {
    let failures: Vec<String> = hard_cases()
        .iter()
        .filter_map(|case| {
            check_claims(&case.points, &exact(&case.points))
                .err()
                .map(|e| format!("{}: {}", case.name, e.0.lines().next().unwrap_or("")))
        })
        .collect();
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn the_cases_that_gave_false_claims_now_give_true_ones() {
    // Each gave an interval without D, or a value below the bound marked exact.
    for name in [
        "line-vertical-run-and-two",
        "lines-three-exact",
        "close-pair",
    ] {
        let case = hard_cases().into_iter().find(|c| c.name == name).unwrap();
        let d = primal_sweep::naive(&case.points).unwrap().certificate.value;
        if let Err(e) = check_claims(&case.points, &d) {
            panic!("{name}: {e}");
        }
    }
    // This one gives up for the sweep: the stopped runs' intervals are the search's own.
    let name = "line-vertical-run-and-two";
    let case = hard_cases().into_iter().find(|c| c.name == name).unwrap();
    let o = line_bound::bound_with(&case.points, &line_bound::Options::default()).unwrap();
    assert!(o.stats.sweep_fallback, "{name} no longer gives up");
}

#[test]
fn sampling_patterns_claim_only_what_is_true() {
    let sets = [
        sampling_patterns::uniform(300, 5),
        sampling_patterns::jittered_n(324, 5).unwrap(),
        sampling_patterns::halton(300),
        sampling_patterns::zaremba(233),
    ];
    for pts in &sets {
        let d = primal_sweep::sweep(pts).unwrap().certificate.value;
        if let Err(e) = check_claims(pts, &d) {
            panic!("{e}");
        }
    }
}

fn check(points: &[Point]) -> Result<(), TestCaseError> {
    let d = primal_sweep::naive(points).unwrap().certificate.value;
    check_claims(points, &d).map_err(|e| TestCaseError::fail(e.0))
}

edisc_tests::family_proptests!(40, check);
