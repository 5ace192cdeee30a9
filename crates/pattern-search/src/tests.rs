//! Incremental values against the from-scratch sweep, on random and degenerate patterns.

use crate::rng::SearchRng;
use crate::table::LineTable;
use crate::{OfflineSearch, OnlineSearch, SearchStats};
use geom_predicates::Point;
use num_rational::BigRational;

fn p(x: f64, y: f64) -> Point {
    Point::new(x, y).unwrap()
}

fn scratch(points: &[Point]) -> BigRational {
    primal_sweep::sweep(points).unwrap().certificate.value
}

/// A point on the grid of multiples of `1/g` (duplicates, collinear runs, edges, corners).
fn grid_point(rng: &mut SearchRng, g: u64) -> Point {
    let x = rng.below(g + 1) as f64 / g as f64;
    let y = rng.below(g + 1) as f64 / g as f64;
    p(x, y)
}

fn point(rng: &mut SearchRng, degenerate: bool) -> Point {
    if degenerate {
        grid_point(rng, 4)
    } else {
        rng.point()
    }
}

/// The on-line step's exact choice from scratch: the first candidate with the least
/// `D(points + q)`, and that value.
fn scratch_choice(points: &[Point], cands: &[Point]) -> (usize, BigRational) {
    let values: Vec<BigRational> = cands
        .iter()
        .map(|&q| {
            let mut with = points.to_vec();
            with.push(q);
            scratch(&with)
        })
        .collect();
    let min = values.iter().min().unwrap().clone();
    let first = values.iter().position(|v| *v == min).unwrap();
    (first, min)
}

#[test]
fn table_from_scratch_is_the_sweep() {
    let mut rng = SearchRng::from_seed(11);
    for trial in 0..40 {
        let n = 1 + trial % 9;
        let pts: Vec<Point> = (0..n).map(|_| point(&mut rng, trial % 2 == 0)).collect();
        let t = LineTable::build(&pts);
        t.check_counts(&pts);
        let mut stats = SearchStats::default();
        assert_eq!(t.max_d(n, &mut stats), scratch(&pts), "{pts:?}");
    }
}

#[test]
fn offline_replacements_are_exact_and_never_raise_d() {
    let mut rng = SearchRng::from_seed(5);
    let (mut accepted_total, mut rejected_total, mut exact_total) = (0, 0, 0);
    for trial in 0..12 {
        let degenerate = trial % 3 != 0;
        let n = 2 + trial % 7;
        let start: Vec<Point> = (0..n).map(|_| point(&mut rng, degenerate)).collect();
        let mut s = OfflineSearch::new(start).unwrap();
        assert_eq!(s.discrepancy(), &scratch(s.points()));
        for step in 0..60 {
            let i = rng.below(n as u64) as usize;
            let q = match step % 5 {
                0 => s.points()[i],            // no change
                1 => s.points()[(i + 1) % n],  // a duplicate
                2 => Point::CORNERS[step % 4], // a corner
                _ => point(&mut rng, degenerate),
            };
            let before = s.discrepancy().clone();
            let mut after_pts = s.points().to_vec();
            after_pts[i] = q;
            let after = scratch(&after_pts);
            let accepted = s.try_replace(i, q);
            assert_eq!(accepted, after < before, "trial {trial} step {step}");
            let expect = if accepted { after } else { before };
            assert_eq!(s.discrepancy(), &expect);
            assert_eq!(s.discrepancy(), &scratch(s.points()));
            s.check();
        }
        accepted_total += s.stats().accepted;
        rejected_total += s.stats().rejected_by_hot_line + s.stats().rejected_by_pivot_line;
        exact_total += s.stats().exact_evaluations;
    }
    // The test saw both outcomes, and ties that only exact arithmetic decides.
    assert!(accepted_total > 10 && rejected_total > 100 && exact_total > 0);
}

#[test]
fn online_choice_is_the_exact_first_best() {
    let mut rng = SearchRng::from_seed(9);
    for trial in 0..6 {
        let degenerate = trial % 2 == 1;
        let mut s = OnlineSearch::new();
        for k in 0..9 {
            let m = 1 + (k + trial) % 6;
            let cands: Vec<Point> = (0..m).map(|_| point(&mut rng, degenerate)).collect();
            let (first, min) = scratch_choice(s.points(), &cands);
            assert_eq!(s.add_best(&cands), Some(first), "trial {trial} k {k}");
            assert_eq!(s.discrepancy(), Some(&min));
            assert_eq!(s.discrepancy(), Some(&scratch(s.points())));
            s.check();
        }
        assert_eq!(s.add_best(&[]), None);
    }
}

#[test]
fn online_matches_scratch_at_16_points_with_m_10() {
    let mut rng = SearchRng::from_seed(1);
    let mut s = OnlineSearch::new();
    for k in 0..16usize {
        let m = 10 * k.max(1);
        let cands: Vec<Point> = (0..m).map(|_| rng.point()).collect();
        let (first, _) = scratch_choice(s.points(), &cands);
        assert_eq!(s.add_best(&cands), Some(first), "k {k}");
    }
}

#[test]
fn long_offline_run_agrees_with_scratch_at_every_trial() {
    let mut rng = SearchRng::from_seed(21);
    let n = 12;
    let start: Vec<Point> = (0..n).map(|_| rng.point()).collect();
    let mut s = OfflineSearch::new(start).unwrap();
    for _ in 0..1500 {
        let i = rng.below(n as u64) as usize;
        let q = rng.point();
        let before = s.discrepancy().clone();
        let mut after_pts = s.points().to_vec();
        after_pts[i] = q;
        let after = scratch(&after_pts);
        assert_eq!(s.try_replace(i, q), after < before);
        assert_eq!(s.discrepancy(), &scratch(s.points()));
    }
    // The search got well below a random pattern's typical 0.3.
    assert!(s.stats().accepted > 10);
    s.check();
}

#[test]
fn stream_and_start_pattern_equal_sampling_patterns() {
    for seed in [0, 1, 7, u64::MAX] {
        let mut ours = SearchRng::from_seed(seed);
        let start: Vec<Point> = (0..50).map(|_| ours.point()).collect();
        assert_eq!(start, sampling_patterns::uniform(50, seed));
        let mut a = SearchRng::from_seed(seed);
        let mut b = sampling_patterns::rng::PatternRng::from_seed(seed);
        for _ in 0..20 {
            assert_eq!(a.below(13), b.below(13));
        }
    }
}

#[test]
fn offline_with_slack_accepts_exactly_below_the_threshold() {
    let mut rng = SearchRng::from_seed(17);
    let mut accepted_worse = 0;
    for trial in 0..8 {
        let degenerate = trial % 2 == 1;
        let n = 3 + trial % 6;
        let start: Vec<Point> = (0..n).map(|_| point(&mut rng, degenerate)).collect();
        let mut s = OfflineSearch::new(start).unwrap();
        for step in 0..80 {
            if step % 20 == 0 {
                // Slacks of 0, 1/(2N) and 1/N, and once exactly the gap to a tie.
                let k = (step / 20) % 3;
                s.set_slack(BigRational::new((k as i64).into(), (2 * n as i64).into()));
            }
            let i = rng.below(n as u64) as usize;
            let q = point(&mut rng, degenerate);
            let before = s.discrepancy().clone();
            let threshold = &before + s.slack();
            let mut after_pts = s.points().to_vec();
            after_pts[i] = q;
            let after = scratch(&after_pts);
            let accepted = s.try_replace(i, q);
            assert_eq!(accepted, after < threshold, "trial {trial} step {step}");
            if accepted && after > before {
                accepted_worse += 1;
            }
            assert_eq!(s.discrepancy(), &scratch(s.points()));
            s.check();
        }
    }
    assert!(accepted_worse > 5, "the slack never let a worse pattern in");
}

#[test]
fn slack_equal_to_a_gap_rejects_the_tie() {
    // Two points; moving one so that D rises by exactly the slack is rejected (strict <).
    let start = vec![p(0.25, 0.25), p(0.75, 0.75)];
    let mut s = OfflineSearch::new(start.clone()).unwrap();
    let q = p(0.875, 0.875);
    let after = scratch(&[q, start[1]]);
    let gap = &after - s.discrepancy();
    assert!(gap > BigRational::from_integer(0.into()));
    s.set_slack(gap.clone());
    assert!(!s.try_replace(0, q));
    s.set_slack(gap + BigRational::new(1.into(), 1_000_000.into()));
    assert!(s.try_replace(0, q));
    assert_eq!(s.discrepancy(), &after);
}
