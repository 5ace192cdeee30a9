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

/// The default search on the calling thread alone.
fn on_one_thread(pts: &[Point]) -> crate::BoundOutcome {
    let opts = Options {
        threads: 1,
        ..Options::default()
    };
    bound_with(pts, &opts).unwrap()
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
        let one = on_one_thread(&pts);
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
    for k in [1, 2, 3, 7, 128, 600] {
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

fn diagonal(n: u32) -> Vec<Point> {
    (0..n)
        .map(|i| {
            let t = f64::from(i) / f64::from(n);
            Point::new(t, t).unwrap()
        })
        .collect()
}

/// The interval `[value, upper]` of an outcome, as rationals.
fn interval(o: &crate::BoundOutcome) -> (num_rational::BigRational, num_rational::BigRational) {
    let lo = o.result.certificate.value.clone();
    let hi = o.upper.clone().unwrap_or_else(|| lo.clone());
    (lo, hi)
}

#[test]
fn a_target_answers_whether_the_value_reaches_it() {
    use geom_predicates::exact::to_f64;
    for (n, seed) in [(50, 41), (300, 42)] {
        let pts = random(n, seed);
        let d = primal_sweep::sweep(&pts).unwrap().certificate.value;
        let df = to_f64(&d);
        // Below the value: the search stops with a proven lower end at least the target.
        let below = Options {
            target: Some(df * 0.9),
            ..Options::default()
        };
        let o = bound_with(&pts, &below).unwrap();
        let (lo, hi) = interval(&o);
        assert!(to_f64(&lo) >= df * 0.9 && lo <= d && d <= hi, "n = {n}");
        // Above it: the search finishes, exact.
        let above = Options {
            target: Some(df * 1.1),
            ..Options::default()
        };
        let o = bound_with(&pts, &above).unwrap();
        assert!(o.upper.is_none());
        assert_eq!(o.result.certificate.value, d);
    }
}

#[test]
fn a_set_stop_flag_gives_an_interval_that_holds_the_value() {
    use std::sync::Arc;
    use std::sync::atomic::AtomicBool;
    // Random points, and points on one line (the sweep fallback stops too).
    for pts in [random(500, 51), diagonal(600)] {
        let d = primal_sweep::sweep(&pts).unwrap().certificate.value;
        let opts = Options {
            stop: Some(Arc::new(AtomicBool::new(true))),
            ..Options::default()
        };
        let o = bound_with(&pts, &opts).unwrap();
        let (lo, hi) = interval(&o);
        assert!(o.upper.is_some());
        assert!(lo <= d && d <= hi);
    }
}

#[test]
fn the_fallback_sweep_honours_the_deadline() {
    // The search gives up for the sweep within milliseconds; the deadline then falls inside
    // the sweep (about a second here), which stops between chunks.
    let pts = diagonal(6000);
    let d = bound(&pts).unwrap().certificate.value;
    let opts = Options {
        deadline: Some(std::time::Instant::now() + std::time::Duration::from_millis(50)),
        ..Options::default()
    };
    let t = std::time::Instant::now();
    let o = bound_with(&pts, &opts).unwrap();
    let (lo, hi) = interval(&o);
    assert!(lo <= d && d <= hi);
    // Not a timing assertion on the answer: only that it stopped, with an interval.
    assert!(o.upper.is_some() || t.elapsed().as_millis() < 50);
}

#[test]
fn every_reported_interval_holds_the_value() {
    use geom_predicates::exact::to_f64;
    use std::sync::{Arc, Mutex};
    let pts = random(20000, 61);
    let d = to_f64(&bound(&pts).unwrap().certificate.value);
    let seen = Arc::new(Mutex::new(Vec::new()));
    let sink = Arc::clone(&seen);
    let opts = Options {
        progress: Some(crate::search::ProgressFn(Arc::new(move |lo, hi| {
            sink.lock().unwrap().push((lo, hi));
        }))),
        threads: 2,
        ..Options::default()
    };
    bound_with(&pts, &opts).unwrap();
    let seen = seen.lock().unwrap();
    assert!(!seen.is_empty(), "the first report is due at once");
    for &(lo, hi) in seen.iter() {
        // Proven f64 bounds; d is the nearest f64 of the value (one rounding away).
        assert!(lo <= d.next_up() && d.next_down() <= hi, "{lo} {d} {hi}");
    }
}

#[test]
fn small_roots_start_with_their_points_decided() {
    use crate::bound_cells;
    use crate::cell::{Cell, Family, Half};
    // The 128 cells at three halvings per side as roots cover both families: the same value
    // as the whole run, and each root's points above or below it are decided at once (no
    // fallback).
    let mut cells: Vec<Cell> = Family::BOTH.map(Cell::root).to_vec();
    for _ in 0..6 {
        cells = cells
            .iter()
            .flat_map(|c| {
                let along_u = c.split_axis().unwrap();
                [Half::Low, Half::High].map(|h| c.half(along_u, h))
            })
            .collect();
    }
    assert_eq!(cells.len(), 128);
    for (n, seed) in [(200, 71), (2000, 72)] {
        let pts = random(n, seed);
        let want = bound(&pts).unwrap().certificate.value;
        let o = bound_cells(&pts, &cells, &Options::default()).unwrap();
        assert_eq!(o.result.certificate.value, want, "n = {n}");
        assert!(!o.stats.sweep_fallback);
    }
}

/// Whether both points are strictly on the same side of the line through `l`.
fn same_strict_side(l: [Point; 2], a: Point, b: Point) -> bool {
    let (sa, sb) = (
        geom_predicates::orient(l[0], l[1], a).signum(),
        geom_predicates::orient(l[0], l[1], b).signum(),
    );
    sa != 0 && sa == sb
}

/// Moves `pts[i]` to `to` and checks the region search of the move against the sweep: it
/// never exceeds `D(P')`, finds it whenever the move raised the maximum, and with the old
/// worst line kept (both positions strictly on one side of it) `D(P') = max(D(P), region)`,
/// also when given `D(P)` as its lower bound, as `record_search::bound_anneal` runs it.
/// Returns which of the two checks applied: (raised, kept).
fn check_region_of_move(pts: &[Point], i: usize, to: Point, what: &str) -> (bool, bool) {
    let from = pts[i];
    let mut moved = pts.to_vec();
    moved[i] = to;
    let before = primal_sweep::sweep(pts).unwrap().certificate;
    let after = primal_sweep::sweep(&moved).unwrap().certificate.value;
    let lower =
        geom_predicates::exact::rational(geom_predicates::exact::to_f64(&before.value).next_down());
    for lower_bound in [None, Some(lower)] {
        let opts = Options {
            separating: Some([from, to]),
            lower_bound: lower_bound.clone(),
            threads: 1,
            ..Options::default()
        };
        let o = bound_with(&moved, &opts).unwrap();
        assert!(o.proof.is_none(), "{what}");
        // Exact, or (given D(P) as the bound) a region whose maximum stays below it.
        assert_eq!(o.upper.is_some(), o.below_lower_bound, "{what}");
        if let Some(up) = &o.upper {
            let t = lower_bound.as_ref().expect("below a bound given");
            assert!(o.result.certificate.value < *t && up <= t, "{what}");
        }
        let region = o.result.certificate.value;
        assert!(region <= after, "{what}: the region exceeds D(P')");
        if after > before.value {
            assert_eq!(region, after, "{what}: a raised maximum is in the region");
        }
        if same_strict_side(before.through, from, to) {
            assert_eq!(region.max(before.value.clone()), after, "{what}");
        }
    }
    (
        after > before.value,
        same_strict_side(before.through, from, to),
    )
}

#[test]
fn a_separating_region_holds_every_line_a_move_changes() {
    let mut seed = 77u64;
    let (mut raised, mut kept) = (0, 0);
    for (n, moves) in [(3, 30), (12, 40), (40, 40), (150, 20)] {
        let pts = random(n, seed);
        for m in 0..moves {
            let i = (lcg(&mut seed) * n as f64) as usize;
            // Long moves, short ones, and moves on the 2^-20 grid that bound_anneal makes.
            let step = [0.5, 0.05, 1e-3, 1e-6][m % 4];
            let snap = |v: f64| ((v * 1048576.0).round() / 1048576.0).clamp(0.0, 1.0);
            let to = Point::new(
                snap(pts[i].x() + step * (lcg(&mut seed) - 0.5)),
                snap(pts[i].y() + step * (lcg(&mut seed) - 0.5)),
            )
            .unwrap();
            let (r, k) = check_region_of_move(&pts, i, to, &format!("n = {n}, move {m}"));
            raised += usize::from(r);
            kept += usize::from(k);
        }
    }
    // Both checks ran, many times.
    assert!(raised >= 10 && kept >= 40, "raised {raised}, kept {kept}");
}

#[test]
fn a_separating_region_holds_on_degenerate_moves() {
    // A 6 x 6 grid of the closed square: rows and columns of collinear points.
    let mut grid = vec![];
    for i in 0..6 {
        for j in 0..6 {
            grid.push(Point::new(f64::from(i) / 5.0, f64::from(j) / 5.0).unwrap());
        }
    }
    let p = |x: f64, y: f64| Point::new(x, y).unwrap();
    let cases = [
        (
            7,
            p(0.2, 0.6),
            "along its column onto another point (a duplicate)",
        ),
        (7, p(0.3, 0.2), "within its row, between two points"),
        (0, p(1.0, 1.0), "from one corner onto the opposite corner"),
        (14, p(0.0, 0.0), "onto a corner"),
        (14, p(0.4, 0.4f64.next_up()), "by one ulp"),
        (20, p(0.5, 0.5), "to the centre, on both diagonals"),
        (21, p(1.0, 0.3), "onto the right edge"),
    ];
    for (i, to, what) in cases {
        let _ = check_region_of_move(&grid, i, to, what);
    }
    let mut dup = random(10, 5);
    dup.extend_from_slice(&dup.clone());
    let _ = check_region_of_move(&dup, 3, dup[4], "one of two copies onto another point");
    let _ = check_region_of_move(
        &dup,
        3,
        Point::new(0.5, 1.0).unwrap(),
        "one of two copies away",
    );
}

#[test]
fn a_collection_holds_every_line_at_or_above_its_level() {
    use edge_core::{Candidate, CandidateKind, count_left};
    use geom_predicates::filtered_max::Contender;
    use geom_predicates::orient;
    let mut grid = vec![];
    for i in 0..5 {
        for j in 0..5 {
            grid.push(Point::new(f64::from(i) / 4.0, f64::from(j) / 4.0).unwrap());
        }
    }
    for (pts, what) in [(random(30, 8), "random"), (grid, "grid")] {
        let n = pts.len();
        let d = bound(&pts).unwrap().certificate.value;
        let level = geom_predicates::exact::to_f64(&d) * 0.8;
        for separating in [None, Some([pts[3], pts[7]])] {
            let o = bound_with(
                &pts,
                &Options {
                    collect_above: Some(level),
                    separating,
                    ..Options::default()
                },
            )
            .unwrap();
            let exact = |c: &Candidate| c.evaluate(&n).value().clone();
            // Every line through two points, or a point and a corner, at or above the level
            // (and, with a region, with the two region points not strictly on one side).
            let mut wanted = 0;
            let ends: Vec<Point> = pts.iter().copied().chain(Point::CORNERS).collect();
            for (i, &a) in pts.iter().enumerate() {
                for &b in &ends[i + 1..] {
                    if a == b {
                        continue;
                    }
                    if let Some([p, q]) = separating {
                        let (sp, sq) = (orient(a, b, p).signum(), orient(a, b, q).signum());
                        if sp != 0 && sp == sq {
                            continue;
                        }
                    }
                    let line = Candidate {
                        through: [a, b],
                        counts: count_left(&pts, a, b),
                        kind: CandidateKind::PointPair,
                    };
                    let v = exact(&line);
                    if geom_predicates::exact::to_f64(&v) < level {
                        continue;
                    }
                    wanted += 1;
                    let found = o.collected.iter().any(|(c, _)| {
                        let [x, y] = c.through;
                        orient(x, y, a).signum() == 0
                            && orient(x, y, b).signum() == 0
                            && exact(c) == v
                    });
                    assert!(
                        found,
                        "{what}: the line through {a:?}, {b:?} (d = {v}) is missing"
                    );
                }
            }
            assert!(wanted >= 3, "{what}: only {wanted} lines reach the level");
            // Everything collected is a real line at or above the level (within enclosure).
            assert!(o.collected.iter().all(|(_, e)| e.hi >= level));
            assert!(o.collected.iter().all(|(c, _)| exact(c) <= d));
        }
    }
}

/// A gap drops the cells whose bound is within it of the best line found: the run returns an
/// interval that holds `D`, is about as narrow as asked (its upper end is the largest bound
/// dropped), and costs fewer classifications than the exact run.
#[test]
fn a_gap_drops_the_cells_within_it_and_returns_a_proven_interval() {
    let pts = random(5000, 71);
    let one = Options {
        threads: 1,
        ..Options::default()
    };
    let exact = bound_with(&pts, &one).unwrap();
    let d = exact.result.certificate.value.clone();
    let df = geom_predicates::exact::to_f64(&d);
    for (gap, relative) in [
        (Some(0.1), None),
        (Some(df * 0.05), None),
        (None, Some(0.02)),
    ] {
        let opts = Options {
            gap,
            gap_relative: relative,
            ..one.clone()
        };
        let o = bound_with(&pts, &opts).unwrap();
        let (lo, hi) = interval(&o);
        assert!(lo <= d && d <= hi, "{gap:?} {relative:?}: {lo} {d} {hi}");
        let width = geom_predicates::exact::to_f64(&(hi.clone() - lo.clone()));
        let asked = gap.unwrap_or_else(|| relative.unwrap() * geom_predicates::exact::to_f64(&lo));
        assert!(
            width <= asked * 1.000001,
            "{gap:?} {relative:?}: width {width} > {asked}"
        );
        assert!(
            o.stats.classifications < exact.stats.classifications,
            "{gap:?} {relative:?}: {} classifications, the exact run {}",
            o.stats.classifications,
            exact.stats.classifications
        );
    }
}

/// On a flat pattern the threads run out of tasks at different times, and a search hands the
/// bottom cell of its stack to a waiting worker (`Search::run`, "Sharing"): the value and the
/// certificate are still the single thread's, every interval reported along the way holds
/// the value, and a proof is still recorded.
#[test]
fn a_search_that_hands_out_cells_gives_the_single_threads_answer() {
    use geom_predicates::exact::to_f64;
    use std::sync::{Arc, Mutex};
    let pts = sampling_patterns::halton(20000);
    let one = on_one_thread(&pts);
    let d = to_f64(&one.result.certificate.value);
    for threads in [2, 3] {
        let seen = Arc::new(Mutex::new(Vec::new()));
        let sink = Arc::clone(&seen);
        let opts = Options {
            threads,
            proof: true,
            progress: Some(crate::search::ProgressFn(Arc::new(move |lo, hi| {
                sink.lock().unwrap().push((lo, hi));
            }))),
            ..Options::default()
        };
        let many = bound_with(&pts, &opts).unwrap();
        assert_eq!(many.result.certificate, one.result.certificate, "{threads}");
        assert!(many.upper.is_none() && many.proof.is_some(), "{threads}");
        for &(lo, hi) in seen.lock().unwrap().iter() {
            assert!(lo <= d.next_up() && d.next_down() <= hi, "{lo} {d} {hi}");
        }
    }
}
