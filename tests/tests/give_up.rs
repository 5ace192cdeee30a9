//! Inputs on which the bound engine gives up for the sweep (or sometimes does, depending on
//! the order its threads prune in), and a grid where many lines attain `D`: the value and the
//! certificate are functions of the point multiset alone, the same on any thread count, in
//! every run, with any lower bound at or below `D`, and equal to the sweep's
//! (`edge_core::canonical`).

use edisc_tests::pt;
use geom_predicates::Point;
use line_bound::{Options, bound_with};

/// 160 points in columns of repeated coordinates, subnormal and near-one ones among them.
fn repeated_coordinates() -> Vec<Point> {
    let xs = [
        5e-324,
        0.6666666666666666,
        0.9999999999999999,
        0.0,
        0.5,
        2.2e-16,
        0.25,
        1.0,
        0.3333333333333333,
        0.75,
    ];
    let ys = [0.0, 2.2e-16, 0.5, 1.0, 0.1, 0.9, 0.3333333333333333, 0.75];
    let mut points = Vec::new();
    for (i, &x) in xs.iter().enumerate() {
        for k in 0..16 {
            points.push(pt(x, ys[(i + k) % ys.len()]));
        }
    }
    points
}

/// Two subnormal columns and a column at 1, 20 points each.
fn subnormal_columns() -> Vec<Point> {
    let mut points = Vec::new();
    for (c, x) in [5e-324, 1e-310, 1.0].into_iter().enumerate() {
        for k in 0..20u32 {
            points.push(pt(x, f64::from((k * 7 + c as u32 * 3) % 20) / 19.0));
        }
    }
    points
}

/// 40 points on each midline.
fn midlines() -> Vec<Point> {
    (0..40u32)
        .flat_map(|k| {
            let t = f64::from(k * 13 % 40) / 39.0;
            [pt(0.5, t), pt(t, 0.5)]
        })
        .collect()
}

/// 300 points within 1e-12 of the line y = 0.3 + 0.4 x.
fn near_collinear() -> Vec<Point> {
    (0..300u64)
        .map(|i| {
            let x = (edisc_tests::hard_cases::splitmix(i) >> 11) as f64 / (1u64 << 53) as f64;
            let e = ((edisc_tests::hard_cases::splitmix(i + 1000) >> 11) as f64
                / (1u64 << 53) as f64
                - 0.5)
                * 2e-12;
            pt(x, (0.3 + 0.4 * x + e).clamp(0.0, 1.0))
        })
        .collect()
}

fn inputs() -> Vec<(&'static str, Vec<Point>)> {
    vec![
        ("repeated coordinates", repeated_coordinates()),
        ("subnormal columns", subnormal_columns()),
        ("midlines", midlines()),
        ("near-collinear run", near_collinear()),
        // Not one that gives up, but one where many lines attain D: the tie rule decides.
        ("closed grid 9 x 9", edisc_tests::hard_cases::closed_grid(8)),
    ]
}

#[test]
fn the_certificate_is_the_sweeps_on_any_thread_count_and_in_every_run() {
    let mut gave_up = 0;
    for (name, pts) in inputs() {
        let want = primal_sweep::sweep(&pts).unwrap().certificate;
        for threads in [1, 2, 4] {
            for run in 0..if threads == 2 { 30 } else { 3 } {
                let o = bound_with(
                    &pts,
                    &Options {
                        threads,
                        ..Options::default()
                    },
                )
                .unwrap();
                gave_up += usize::from(o.stats.sweep_fallback);
                assert!(o.upper.is_none());
                assert_eq!(
                    o.result.certificate, want,
                    "{name}, {threads} threads, run {run}"
                );
            }
        }
    }
    assert!(gave_up > 0, "no input made the search give up");
}

#[test]
fn a_lower_bound_at_or_below_d_does_not_change_the_certificate() {
    for (name, pts) in inputs() {
        let want = primal_sweep::sweep(&pts).unwrap().certificate;
        let d = &want.value;
        let below = [
            d.clone(),
            d - num_rational::BigRational::new(1.into(), 1_000_000.into()),
            d / num_rational::BigRational::from_integer(2.into()),
        ];
        for t in below {
            for threads in [1, 2] {
                let o = bound_with(
                    &pts,
                    &Options {
                        threads,
                        lower_bound: Some(t.clone()),
                        ..Options::default()
                    },
                )
                .unwrap();
                assert!(o.upper.is_none());
                assert_eq!(
                    o.result.certificate, want,
                    "{name}, bound {t}, {threads} threads"
                );
            }
        }
    }
}

#[test]
fn every_engine_gives_the_same_certificate() {
    for (name, pts) in inputs() {
        let sweep = primal_sweep::sweep(&pts).unwrap().certificate;
        let dual = dual_arrangement::edge_discrepancy(&pts)
            .unwrap()
            .certificate;
        assert_eq!(dual, sweep, "{name}: dual");
        if pts.len() <= 200 {
            let naive = primal_sweep::naive(&pts).unwrap().certificate;
            assert_eq!(naive, sweep, "{name}: naive");
        }
    }
}

#[test]
fn shards_that_give_up_share_one_sweep_and_merge_exactly() {
    // Every shard of a near-collinear run gives up on the probe (the same decision in each)
    // and sweeps its share of the pivots: their lines add up to one sweep's, and the merge is
    // the single run's value and certificate.
    let pts = near_collinear();
    let single = bound_with(&pts, &Options::default()).unwrap();
    assert!(single.stats.sweep_fallback);
    let sweep = primal_sweep::sweep(&pts).unwrap();
    for k in [2, 8, 32] {
        let shards: Vec<_> = (0..k)
            .map(|i| line_bound::bound_shard(&pts, i, k, &Options::default()).unwrap())
            .collect();
        assert!(
            shards
                .iter()
                .all(|s| s.stats.sweep_fallback && s.upper.is_none())
        );
        let lines: u64 = shards.iter().map(|s| s.result.stats.candidates).sum();
        assert!(
            lines <= sweep.stats.candidates + 50 * k as u64,
            "{k} shards visit {lines} lines, one sweep {}",
            sweep.stats.candidates
        );
        let best =
            edge_core::canonical::best_of(shards.iter().map(|s| &s.result.certificate)).unwrap();
        assert_eq!(best, &single.result.certificate, "{k} shards");
    }
}

#[test]
fn a_proof_run_that_gives_up_proves_its_value_by_one_leaf_per_root() {
    let pts = near_collinear();
    let o = bound_with(
        &pts,
        &Options {
            proof: true,
            ..Options::default()
        },
    )
    .unwrap();
    assert!(o.stats.sweep_fallback && o.upper.is_none());
    let proof = o
        .proof
        .expect("a finished run with a proof asked for has one");
    assert_eq!(proof.cells(), 2);
    assert_eq!(proof.value, o.result.certificate.value);
    let r = edge_verify::proof::verify_proof(&pts, &proof.value, &proof.to_bytes());
    assert!(r.is_ok(), "{r:?}");
}
