//! The branch-and-bound engine (`line_bound`) against the sweep and `naive`: the same rational
//! on the named hard cases and on every property generator, with and without dropping cells
//! (the "no dropping" mode refines every cell to leaves, so agreement there and with dropping
//! shows that the pruning rule, not luck, gives the value).

use edisc_tests::hard_cases::{NAIVE_MAX, hard_cases};
use edisc_tests::uniform;
use geom_predicates::Point;
use line_bound::{Options, bound, bound_with};
use proptest::prelude::*;

fn no_dropping() -> Options {
    Options {
        prune: false,
        leaf_size: 2,
        ..Options::default()
    }
}

#[test]
fn hard_cases_equal_the_sweep_and_certificates_verify() {
    let mut failures = Vec::new();
    for case in hard_cases() {
        let sweep = primal_sweep::sweep(&case.points).unwrap();
        let b = bound(&case.points).unwrap();
        if let Err(e) = edge_verify::verify(&case.points, &b.certificate) {
            failures.push(format!("{}: certificate fails: {e:?}", case.name));
        }
        if b.certificate.value != sweep.certificate.value {
            failures.push(format!(
                "{}: bound {} != sweep {}",
                case.name, b.certificate.value, sweep.certificate.value
            ));
        }
        if case.points.len() <= NAIVE_MAX / 4 {
            let nd = bound_with(&case.points, &no_dropping()).unwrap();
            if nd.result.certificate.value != sweep.certificate.value {
                failures.push(format!(
                    "{}: bound without dropping {} != sweep {}",
                    case.name, nd.result.certificate.value, sweep.certificate.value
                ));
            }
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

fn check(points: &[Point]) -> Result<(), TestCaseError> {
    let want = primal_sweep::naive(points).unwrap().certificate.value;
    let b = bound(points).unwrap();
    prop_assert_eq!(&b.certificate.value, &want, "points: {:?}", points);
    prop_assert!(edge_verify::verify(points, &b.certificate).is_ok());
    let nd = bound_with(points, &no_dropping()).unwrap();
    prop_assert_eq!(
        &nd.result.certificate.value,
        &want,
        "no dropping: {:?}",
        points
    );
    prop_assert!(nd.upper.is_none());
    Ok(())
}

edisc_tests::family_proptests!(150, check);

proptest! {
    #![proptest_config(ProptestConfig::with_cases(150))]

    #[test]
    fn larger_random_sets_equal_the_sweep(points in uniform(300)) {
        let want = primal_sweep::sweep(&points).unwrap().certificate.value;
        prop_assert_eq!(bound(&points).unwrap().certificate.value, want);
    }
}

/// Small time and gap limits on random and degenerate sets: the interval contains the exact
/// value, and its lower end is the value of the certificate's line.
#[test]
fn interrupted_runs_give_intervals_that_contain_the_exact_value() {
    use std::time::{Duration, Instant};
    let mut sets: Vec<Vec<Point>> = hard_cases()
        .into_iter()
        .filter(|c| c.points.len() >= 200)
        .map(|c| c.points)
        .take(6)
        .collect();
    sets.push(sampling_patterns::uniform(2000, 9));
    sets.push(sampling_patterns::jittered_n(2000, 9).unwrap());
    let mut stopped = 0;
    for pts in &sets {
        let exact = bound(pts).unwrap().certificate.value;
        for opts in [
            Options {
                deadline: Some(Instant::now()),
                ..Options::default()
            },
            Options {
                deadline: Some(Instant::now() + Duration::from_millis(3)),
                ..Options::default()
            },
            Options {
                gap: Some(0.05),
                ..Options::default()
            },
            Options {
                gap: Some(1e-4),
                ..Options::default()
            },
        ] {
            let o = bound_with(pts, &opts).unwrap();
            let lo = &o.result.certificate.value;
            assert!(edge_verify::verify(pts, &o.result.certificate).is_ok());
            match &o.upper {
                None => assert_eq!(lo, &exact),
                Some(up) => {
                    stopped += 1;
                    assert!(lo <= &exact && &exact <= up, "{exact} not in [{lo}, {up}]");
                }
            }
        }
    }
    assert!(
        stopped >= sets.len(),
        "the limits stopped only {stopped} runs"
    );
}
