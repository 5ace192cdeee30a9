//! The named hard cases of `edisc_tests::hard_cases`: the exact engines return the same
//! rational on every one, and every certificate they return verifies independently.
//!
//! The exact engines are `primal_sweep::sweep`, `primal_sweep::naive` (O(N^3), so only up to
//! `NAIVE_MAX` points) and `dual_arrangement::edge_discrepancy`.

use edge_core::EdgeDiscrepancy;
use edisc_tests::hard_cases::{HardCase, NAIVE_MAX, hard_cases, measure, report_tables};
use std::time::Instant;

fn check_certificate(case: &HardCase, engine: &str, r: &EdgeDiscrepancy) {
    if let Err(e) = edge_verify::verify(&case.points, &r.certificate) {
        panic!(
            "{}: the {engine} certificate {:?} does not verify: {e:?}",
            case.name, r.certificate
        );
    }
}

#[test]
fn exact_engines_agree_and_certificates_verify() {
    let mut failures = Vec::new();
    for case in hard_cases() {
        let t = Instant::now();
        let sweep = primal_sweep::sweep(&case.points).expect("non-empty");
        check_certificate(&case, "sweep", &sweep);
        let t_sweep = t.elapsed();
        if case.points.len() <= NAIVE_MAX {
            let naive = primal_sweep::naive(&case.points).expect("non-empty");
            check_certificate(&case, "naive", &naive);
            if naive.certificate.value != sweep.certificate.value {
                failures.push(format!(
                    "{}: sweep {} != naive {}",
                    case.name, sweep.certificate.value, naive.certificate.value
                ));
            }
        }
        let t_dual = Instant::now();
        let dual = dual_arrangement::edge_discrepancy(&case.points).expect("fits in memory");
        check_certificate(&case, "dual", &dual);
        if dual.certificate.value != sweep.certificate.value {
            failures.push(format!(
                "{}: sweep {} != dual {}",
                case.name, sweep.certificate.value, dual.certificate.value
            ));
        }
        eprintln!(
            "{:32} N = {:5} D ~ {:.6e} sweep {:.2?} dual {:.2?} total {:.2?}",
            case.name,
            case.points.len(),
            geom_predicates::exact::to_f64(&sweep.certificate.value),
            t_sweep,
            t_dual.elapsed(),
            t.elapsed(),
        );
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn case_names_are_unique_and_descriptions_present() {
    let cases = hard_cases();
    let mut names: Vec<_> = cases.iter().map(|c| c.name).collect();
    names.sort_unstable();
    names.dedup();
    assert_eq!(names.len(), cases.len());
    assert!(
        cases
            .iter()
            .all(|c| !c.stresses.is_empty() && !c.points.is_empty())
    );
}

#[test]
fn near_vertical_and_near_horizontal_cases_are_as_designed() {
    use num_rational::BigRational;
    let want =
        BigRational::new(2.into(), 5.into()) + BigRational::new(1.into(), num_bigint_pow2(51));
    for name in ["near-vertical-worst-line", "near-horizontal-worst-line"] {
        let case = hard_cases().into_iter().find(|c| c.name == name).unwrap();
        let r = primal_sweep::sweep(&case.points).unwrap();
        assert_eq!(r.certificate.value, want, "{name}: {:?}", r.certificate);
    }
}

fn num_bigint_pow2(k: u32) -> num_bigint::BigInt {
    num_bigint::BigInt::from(1u64 << k)
}

#[test]
fn no_line_beats_the_exact_value_and_the_doc_is_current() {
    // The line the float engine picks is some line, so its exact d is at most D: a check of
    // the exact engines by lines they did not choose.
    let cases = hard_cases();
    let measured: Vec<_> = cases.iter().map(|c| measure(&c.points)).collect();
    for (case, m) in cases.iter().zip(&measured) {
        assert!(
            m.float_line_d <= m.exact.value,
            "{}: the float engine's line {:?} has d = {} > D = {}",
            case.name,
            m.float.through,
            m.float_line_d,
            m.exact.value
        );
    }
    // docs/hard-cases.md holds the tables these measurements print.
    let doc = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../docs/hard-cases.md"
    ))
    .expect("docs/hard-cases.md exists");
    for table in report_tables(&cases, &measured).split("\n\n") {
        assert!(
            doc.contains(table.trim()),
            "docs/hard-cases.md is stale: run `cargo run --release -p edisc-tests --example \
             hard_cases_report` and paste its tables; expected\n{table}"
        );
    }
}
