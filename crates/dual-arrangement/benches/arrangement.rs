//! Build and full evaluation of the dual arrangement on uniform points.
//!
//! `cargo bench -p dual-arrangement` runs N = 400 and N = 1600; set `EDISC_BENCH_6400=1` to add
//! N = 6400 (about 2 GB and tens of seconds per iteration). Each iteration's result is checked:
//! the arrangement against Euler's formula and its vertex count in general position, and the
//! discrepancy against the evaluation of its own certificate from scratch.

use criterion::{Criterion, criterion_group, criterion_main};
use dual_arrangement::{Arrangement, Options};
use edge_core::line_discrepancy;
use geom_predicates::Point;
use std::hint::black_box;
use std::time::Duration;

/// N uniform points on the `2^-53` grid, the patterns crate's reproducible stream.
fn uniform(n: usize, seed: u64) -> Vec<Point> {
    sampling_patterns::uniform(n, seed)
}

fn bench(c: &mut Criterion) {
    let mut sizes = vec![400, 1600];
    if std::env::var_os("EDISC_BENCH_6400").is_some() {
        sizes.push(6400);
    }
    let mut group = c.benchmark_group("dual");
    group.sample_size(10);
    group.warm_up_time(Duration::from_millis(500));
    group.measurement_time(Duration::from_secs(5));
    for n in sizes {
        let pts = uniform(n, 2026);
        group.bench_function(format!("build/{n}"), |b| {
            b.iter(|| {
                let arr = Arrangement::build(black_box(&pts), &Options::default()).unwrap();
                let c = arr.counts();
                // Uniform points are in general position (checked by the vertex count).
                assert_eq!(c.vertices, (n + 4) * (n + 3) / 2 - 2);
                assert_eq!(c.vertices as i64 - c.edges as i64 + c.faces as i64, 1);
                arr
            })
        });
        group.bench_function(format!("evaluate/{n}"), |b| {
            b.iter(|| {
                let d = dual_arrangement::edge_discrepancy(black_box(&pts)).unwrap();
                let cert = &d.certificate;
                let re = line_discrepancy(&pts, cert.through[0], cert.through[1]).unwrap();
                assert_eq!(re.value, cert.value);
                d
            })
        });
    }
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
