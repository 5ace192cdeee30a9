//! Criterion benchmarks of the exact box discrepancies at the sizes of the performance
//! targets (one thread): L2-star of 10^6 points (under 1 s), each L2-family measure of 10^6
//! points (under 2 s), L-infinity star of 10^5 points (under 0.5 s) and of 10^6 points
//! (under 10 s). Each benchmark first checks its algorithm against the reference one on a
//! smaller set, and checks the timed result itself.

use box_discrepancy::{
    L2Kind, l2_discrepancy, l2_family, l2_star, l2_star_warnock, star_discrepancy,
    star_discrepancy_naive, star_discrepancy_quadratic,
};
use criterion::{Criterion, criterion_group, criterion_main};
use sampling_patterns as sp;
use std::hint::black_box;
use std::time::Duration;

fn l2(c: &mut Criterion) {
    let small = sp::uniform(2000, 1);
    assert_eq!(l2_star(&small).unwrap(), l2_star_warnock(&small).unwrap());
    let mut g = c.benchmark_group("l2_star");
    g.sample_size(10).measurement_time(Duration::from_secs(10));
    for (name, pts) in [
        ("uniform_1e6", sp::uniform(1_000_000, 7)),
        ("zaremba_1e6", sp::zaremba(1_000_000)),
    ] {
        let t = l2_star(&pts).unwrap();
        // T^2 is positive and below the Poisson expectation's order.
        assert!(t.squared_f64 > 0.0 && t.squared_f64 < 10.0 * (0.25 - 1.0 / 9.0) / 1e6);
        g.bench_function(name, |b| {
            b.iter(|| {
                let r = l2_star(black_box(&pts)).unwrap();
                assert_eq!(r.squared, t.squared);
                r
            })
        });
    }
    g.finish();
}

fn family(c: &mut Criterion) {
    // Each measure alone equals the shared computation (held to the direct formula by the
    // tests).
    let small = sp::uniform(500, 2);
    let all = l2_family(&small).unwrap();
    for d in &all {
        assert_eq!(d, &l2_discrepancy(&small, d.kind).unwrap());
    }
    let pts = sp::uniform(1_000_000, 7);
    let mut g = c.benchmark_group("l2_family");
    g.sample_size(10).measurement_time(Duration::from_secs(20));
    for (name, kind) in [
        ("centered_uniform_1e6", L2Kind::Centered),
        ("wraparound_uniform_1e6", L2Kind::WrapAround),
        ("mixture_uniform_1e6", L2Kind::Mixture),
    ] {
        let want = l2_discrepancy(&pts, kind).unwrap();
        assert!(want.squared_f64 > 0.0 && want.squared_f64 < 1e-5);
        g.bench_function(name, |b| {
            b.iter(|| {
                let r = l2_discrepancy(black_box(&pts), kind).unwrap();
                assert_eq!(r.squared, want.squared);
                r
            })
        });
    }
    g.finish();
}

fn star(c: &mut Criterion) {
    for pts in [sp::uniform(200, 2), sp::zaremba(128), sp::grid(12)] {
        let fast = star_discrepancy(&pts).unwrap();
        assert_eq!(fast, star_discrepancy_naive(&pts).unwrap());
    }
    let check = sp::uniform(20_000, 5);
    assert_eq!(
        star_discrepancy(&check).unwrap(),
        star_discrepancy_quadratic(&check).unwrap()
    );
    let mut g = c.benchmark_group("star_discrepancy");
    g.sample_size(10).measurement_time(Duration::from_secs(30));
    for (name, pts) in [
        ("uniform_1e5", sp::uniform(100_000, 3)),
        ("sobol_1e5", sp::sobol(100_000)),
        ("uniform_1e6", sp::uniform(1_000_000, 3)),
    ] {
        let d = star_discrepancy(&pts).unwrap();
        assert!(d.worst.check(&pts));
        g.bench_function(name, |b| {
            b.iter(|| {
                let r = star_discrepancy(black_box(&pts)).unwrap();
                assert_eq!(r.value, d.value);
                r
            })
        });
    }
    g.finish();
}

criterion_group!(benches, l2, family, star);
criterion_main!(benches);
