//! Unit tests of the whole search against the sweep on small sets.

use crate::{Options, bound, bound_with};
use geom_predicates::Point;

fn lcg(seed: &mut u64) -> f64 {
    *seed = seed
        .wrapping_mul(6364136223846793005)
        .wrapping_add(1442695040888963407);
    (*seed >> 11) as f64 / (1u64 << 53) as f64
}

fn random(n: usize, mut seed: u64) -> Vec<Point> {
    (0..n)
        .map(|_| Point::new(lcg(&mut seed), lcg(&mut seed)).unwrap())
        .collect()
}

#[test]
fn equals_the_sweep_on_random_sets() {
    for (n, seed) in [
        (1, 1),
        (2, 2),
        (5, 3),
        (30, 4),
        (100, 5),
        (400, 6),
        (1000, 7),
    ] {
        let pts = random(n, seed);
        let want = primal_sweep::sweep(&pts).unwrap().certificate.value;
        assert_eq!(bound(&pts).unwrap().certificate.value, want, "n = {n}");
    }
}

#[test]
fn no_dropping_gives_the_same_value() {
    for (n, seed) in [(3, 11), (12, 12), (20, 13)] {
        let pts = random(n, seed);
        let want = primal_sweep::sweep(&pts).unwrap().certificate.value;
        let opts = Options {
            prune: false,
            leaf_size: 2,
            ..Options::default()
        };
        let o = bound_with(&pts, &opts).unwrap();
        assert_eq!(o.result.certificate.value, want, "n = {n}");
        assert!(o.upper.is_none());
        assert!(o.stats.leaves > 1);
    }
}

#[test]
fn threads_change_neither_the_value_nor_the_certificate() {
    // A grid has many lines of equal value: the canonical choice must pick the same one.
    let mut grid = vec![];
    for i in 0..=12 {
        for j in 0..=12 {
            grid.push(Point::new(f64::from(i) / 12.0, f64::from(j) / 12.0).unwrap());
        }
    }
    for pts in [random(1500, 21), grid] {
        let one = bound_with(
            &pts,
            &Options {
                threads: 1,
                ..Options::default()
            },
        )
        .unwrap();
        for threads in [2, 3, 5] {
            let many = bound_with(
                &pts,
                &Options {
                    threads,
                    ..Options::default()
                },
            )
            .unwrap();
            assert_eq!(many.result.certificate, one.result.certificate, "{threads}");
        }
    }
}

#[test]
fn shards_of_any_count_merge_into_the_single_run() {
    use crate::bound_shard;
    let pts = random(300, 31);
    let whole = bound(&pts).unwrap().certificate;
    for k in [1, 2, 3, 7, 128] {
        let best = (0..k)
            .map(|i| {
                bound_shard(&pts, i, k, &Options::default())
                    .unwrap()
                    .result
                    .certificate
            })
            .max_by(|a, b| {
                let key = |c: &edge_core::Certificate| {
                    let [p, q] = c.through;
                    [p.x(), p.y(), q.x(), q.y()].map(f64::to_bits)
                };
                a.value.cmp(&b.value).then_with(|| key(b).cmp(&key(a)))
            })
            .unwrap();
        assert_eq!(best, whole, "{k} shards");
    }
}

#[test]
fn points_on_one_line_fall_back_to_the_sweep_with_the_same_value() {
    let diagonal: Vec<Point> = (0..400)
        .map(|i| {
            let t = f64::from(i) / 400.0;
            Point::new(t, t).unwrap()
        })
        .collect();
    let o = bound_with(&diagonal, &Options::default()).unwrap();
    assert!(o.stats.sweep_fallback);
    let want = primal_sweep::sweep(&diagonal).unwrap().certificate.value;
    assert_eq!(o.result.certificate.value, want);
    // Random points do not fall back.
    assert!(
        !bound_with(&random(400, 5), &Options::default())
            .unwrap()
            .stats
            .sweep_fallback
    );
}
