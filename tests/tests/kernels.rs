//! The bound engine's classification kernels (`line_bound::classify::Kernel`: the scalar loop
//! and each vector loop this CPU runs) give the same value, certificate, interval and work
//! counters on the named hard cases (collinear rows, 1-ulp perturbations, subnormals, points on
//! the boundary, duplicates, ...) and on the property generators' families. The fuzz target
//! `engines_agree` and its corpus test hold every input to the same check
//! (`check_engines` calls `check_kernels`). On a CPU with no vector kernel the tests compare
//! the scalar loop with itself, and say so.

use edisc_tests::fuzz_checks::check_kernels;
use edisc_tests::hard_cases::hard_cases;
use geom_predicates::Point;
use line_bound::classify::Kernel;
use proptest::prelude::*;

#[test]
fn a_vector_kernel_is_compared_where_the_cpu_has_one() {
    let wide: Vec<Kernel> = Kernel::runnable()
        .filter(|k| *k != Kernel::Scalar)
        .collect();
    eprintln!("vector kernels compared with the scalar loop: {wide:?}");
    assert_eq!(Kernel::runnable().next(), Some(Kernel::Scalar));
    #[cfg(target_arch = "x86_64")]
    let avx2 = std::arch::is_x86_feature_detected!("avx2")
        && std::arch::is_x86_feature_detected!("popcnt")
        && std::arch::is_x86_feature_detected!("bmi1");
    #[cfg(not(target_arch = "x86_64"))]
    let avx2 = false;
    assert_eq!(wide.contains(&Kernel::Avx2), avx2);
}

#[test]
fn kernels_agree_on_the_hard_cases() {
    for case in hard_cases() {
        if let Err(e) = check_kernels(&case.points) {
            panic!("{}: {e}", case.name);
        }
    }
}

fn check(points: &[Point]) -> Result<(), TestCaseError> {
    if points.is_empty() {
        return Ok(());
    }
    check_kernels(points).map_err(|e| TestCaseError::fail(e.to_string()))
}

edisc_tests::family_proptests!(100, check);
