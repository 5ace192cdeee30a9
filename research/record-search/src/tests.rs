//! The research searches track the exact value of every accepted state (against the
//! from-scratch sweep) and check their parameters, on random and degenerate patterns.

use crate::SearchError;
use geom_predicates::Point;
use num_rational::BigRational;

fn p(x: f64, y: f64) -> Point {
    Point::new(x, y).unwrap()
}

fn scratch(points: &[Point]) -> BigRational {
    primal_sweep::sweep(points).unwrap().certificate.value
}

#[test]
fn anneal_tracks_the_exact_value_of_every_accepted_state() {
    for (seed, start) in [
        (1, sampling_patterns::jittered(4, 2).unwrap()),
        (2, sampling_patterns::halton(20)),
        // Degenerate: a 3 x 3 grid with a duplicate and a corner.
        (3, {
            let mut g = sampling_patterns::grid(3);
            g.push(g[4]);
            g.push(Point::CORNERS[2]);
            g
        }),
    ] {
        let params = crate::AnnealParams {
            iterations: 1_500,
            seed,
            stages: 5,
            grid_bits: 6, // a coarse grid: many collinear points and ties
            ..crate::AnnealParams::default()
        };
        let mut states = 0;
        let start_coords: Vec<f64> = start.iter().flat_map(|q| [q.x(), q.y()]).collect();
        let r = crate::anneal_observed(start, &params, |pts, d| {
            assert_eq!(d, &scratch(pts));
            states += 1;
        })
        .unwrap();
        assert!(states > 20, "seed {seed}: only {states} states");
        assert_eq!(r.budget.accepted + 1, states as u64);
        assert!(r.discrepancy.certificate.value <= r.start);
        assert_eq!(r.trace.last().unwrap().d, r.discrepancy.certificate.value);
        // Every new coordinate is on the 2^-6 grid (or an untouched start coordinate).
        for q in &r.points {
            for v in [q.x(), q.y()] {
                assert!(
                    (v * 64.0).fract() == 0.0 || start_coords.contains(&v),
                    "{v}"
                );
            }
        }
    }
}

#[test]
fn anneal_is_reproducible_and_checks_its_parameters() {
    let start = sampling_patterns::jittered(3, 1).unwrap();
    let params = crate::AnnealParams {
        iterations: 500,
        seed: 9,
        ..crate::AnnealParams::default()
    };
    let a = crate::anneal(start.clone(), &params).unwrap();
    let b = crate::anneal(start.clone(), &params).unwrap();
    assert_eq!(a.points, b.points);
    assert_eq!(a.trace, b.trace);
    for bad in [
        crate::AnnealParams {
            stages: 0,
            ..params
        },
        crate::AnnealParams {
            grid_bits: 0,
            ..params
        },
        crate::AnnealParams {
            step_end: 0.0,
            ..params
        },
        crate::AnnealParams {
            aimed_fraction: 1.5,
            ..params
        },
        crate::AnnealParams {
            slack_start: f64::NAN,
            ..params
        },
    ] {
        assert!(matches!(
            crate::anneal(start.clone(), &bad),
            Err(SearchError::InvalidParameter(_))
        ));
    }
    assert_eq!(
        crate::anneal(Vec::new(), &params).unwrap_err(),
        SearchError::EmptyPattern
    );
}

#[test]
fn bound_anneal_tracks_the_exact_value_of_every_accepted_state() {
    use crate::bound_anneal::{BoundAnnealParams, bound_anneal_observed};
    for (n_side, seed, region_tests, band) in [
        (3usize, 1u64, true, 0.0),
        (4, 2, true, 0.0),
        (5, 3, true, 0.0),
        (4, 2, false, 0.0),
        (7, 4, true, 0.0),
        (4, 5, true, 0.05),
        (6, 6, true, 0.02),
        (8, 7, true, 0.1),
    ] {
        let start = sampling_patterns::jittered(n_side, seed).unwrap();
        let params = BoundAnnealParams {
            iterations: 400,
            seed,
            stages: 4,
            slack_start: 0.5,
            grid_bits: 6 + seed as u32,
            region_tests,
            band,
            ..BoundAnnealParams::default()
        };
        let mut seen = 0;
        let r = bound_anneal_observed(start, &params, |_, pts, d| {
            assert_eq!(d, &scratch(pts), "an accepted state's tracked D");
            seen += 1;
        })
        .unwrap();
        assert!(seen > 20, "only {seen} states were accepted");
        assert_eq!(r.discrepancy.certificate.value, scratch(&r.points));
        assert_eq!(r.trace.last().unwrap().d, r.discrepancy.certificate.value);
        assert!(r.discrepancy.certificate.value < r.start);
        assert!(r.stats.rejected_by_engine + r.stats.rejected_by_hot_line > 0);
        // The region runs ran (and, tested above, kept the tracked D exact), or were off.
        assert_eq!(r.stats.region_runs > 10, region_tests, "{:?}", r.stats);
        assert_eq!(r.stats.band_refreshes > 0, band > 0.0, "{:?}", r.stats);
        // Every move on the grid of multiples of 2^-grid_bits (the start is on a finer one).
        let again =
            crate::bound_anneal(sampling_patterns::jittered(n_side, seed).unwrap(), &params)
                .unwrap();
        assert_eq!(again.points, r.points, "reproducible from the seed");
        let threaded = BoundAnnealParams {
            threads: 3,
            ..params
        };
        let again = crate::bound_anneal(
            sampling_patterns::jittered(n_side, seed).unwrap(),
            &threaded,
        )
        .unwrap();
        assert_eq!(again.points, r.points, "the same run on three threads");
    }
}

#[test]
fn lattice_starts_have_n_points_in_the_square() {
    for (n, angle, shear, aspect, jitter) in [
        (16, 0.0, 0.0, 1.0, 0.0),
        (64, 0.3, 0.5, 0.75f64.sqrt(), 0.5),
        (100, 1.1, 0.25, 1.0, 1.0),
    ] {
        let pts = crate::starts::lattice(n, angle, shear, aspect, jitter, 5).unwrap();
        assert_eq!(pts.len(), n);
    }
    assert!(crate::starts::lattice(0, 0.0, 0.0, 1.0, 0.0, 1).is_err());
    assert!(crate::starts::lattice(9, 0.0, 0.0, 1.0, 1.5, 1).is_err());
}

#[test]
fn bound_anneal_decides_region_lines_at_the_threshold_exactly() {
    // On a coarse grid (2^-12) many lines of a trial land at or just above D + s without an
    // enclosure that proves it: the region run then finishes, and the move must still be
    // rejected exactly (a full run is not asked to confirm a value below the threshold).
    use crate::bound_anneal::{BoundAnnealParams, bound_anneal_observed};
    let params = BoundAnnealParams {
        iterations: 1500,
        seed: 2,
        stages: 4,
        slack_start: 0.01,
        aimed_fraction: 0.9,
        grid_bits: 12,
        ..BoundAnnealParams::default()
    };
    for band in [0.0, 0.05] {
        let params = BoundAnnealParams { band, ..params };
        let mut seen = 0;
        let start = sampling_patterns::jittered(8, 2).unwrap();
        let r = bound_anneal_observed(start, &params, |_, pts, d| {
            assert_eq!(d, &scratch(pts), "an accepted state's tracked D");
            seen += 1;
        })
        .unwrap();
        assert!(seen > 50, "only {seen} states were accepted");
        let s = r.stats;
        assert!(s.rejected_exact > 0 && s.region_runs > 0, "{s:?}");
    }
}

#[test]
fn minimax_tracks_the_exact_value_of_every_accepted_state() {
    use crate::minimax::{MinimaxParams, minimax_observed};
    let grid: Vec<Point> = (0..25)
        .map(|i| p(f64::from(i % 5) / 4.0, f64::from(i / 5) / 4.0))
        .collect();
    let mut with_duplicates = sampling_patterns::jittered(5, 9).unwrap();
    let copies = with_duplicates[..4].to_vec();
    with_duplicates.extend(copies);
    with_duplicates.push(p(0.0, 0.0));
    with_duplicates.push(p(1.0, 0.5));
    let starts = [
        (sampling_patterns::jittered(6, 1).unwrap(), 40),
        (sampling_patterns::jittered(10, 2).unwrap(), 40),
        (grid, 10),
        (with_duplicates, 10),
    ];
    for (k, (start, rounds)) in starts.into_iter().enumerate() {
        // The interior point, then the simplex (no program goes to the interior point), then
        // the first-order method (every program goes to it).
        let (ipm, simplex, first_order) = ((4000, usize::MAX), (0, usize::MAX), (0, 0));
        for (grid_bits, one_sided, (interior_point_vars, first_order_vars)) in [
            (12, false, ipm),
            (40, true, ipm),
            (40, false, simplex),
            (40, true, simplex),
            (12, false, first_order),
            (40, true, first_order),
        ] {
            let params = MinimaxParams {
                rounds,
                grid_bits,
                one_sided,
                interior_point_vars,
                first_order_vars,
                level: 0.05,
                threads: 1,
                ..MinimaxParams::default()
            };
            let mut seen = 0;
            let r = minimax_observed(start.clone(), &params, |_, pts, d, _| {
                assert_eq!(d, &scratch(pts), "an accepted state's tracked D");
                seen += 1;
            })
            .unwrap();
            assert_eq!(seen, r.trace.len());
            assert!(r.trace.windows(2).all(|w| w[1].d < w[0].d), "not a descent");
            assert_eq!(r.discrepancy.certificate.value, scratch(&r.points));
            if k < 2 {
                // On random starts the linear model finds real descents.
                assert!(seen > 5, "start {k}: only {seen} states were accepted");
            }
        }
    }
}

/// A step that lowers `D` by more than the band's depth (`level`) leaves no line of the old
/// band's depth above the new maximum's; the descent collects the new band afresh instead of
/// stopping on an empty one (a regression: from a poor start with a thin band, it used to
/// accept one step and then find no program to solve).
#[test]
fn minimax_keeps_descending_after_a_step_deeper_than_its_band() {
    use crate::minimax::{MinimaxParams, minimax};
    let params = MinimaxParams {
        rounds: 30,
        level: 0.002,
        threads: 1,
        ..MinimaxParams::default()
    };
    let r = minimax(sampling_patterns::jittered(6, 3).unwrap(), &params).unwrap();
    let deep = r
        .trace
        .windows(2)
        .filter(|w| {
            geom_predicates::exact::to_f64(&w[1].d)
                < geom_predicates::exact::to_f64(&w[0].d) * (1.0 - params.level)
        })
        .count();
    assert!(
        deep >= 1,
        "no step fell below the band's depth: the test tests nothing"
    );
    assert!(
        r.stats.accepted >= 5,
        "only {} steps accepted ({} without a program)",
        r.stats.accepted,
        r.stats.no_step
    );
}

#[test]
fn minimax_rejects_parameters_outside_their_ranges() {
    use crate::minimax::{MinimaxParams, minimax};
    let start = sampling_patterns::jittered(3, 1).unwrap();
    for params in [
        MinimaxParams {
            level: 0.0,
            ..MinimaxParams::default()
        },
        MinimaxParams {
            level: 1.0,
            ..MinimaxParams::default()
        },
        MinimaxParams {
            radius: 0.0,
            ..MinimaxParams::default()
        },
        MinimaxParams {
            guard: f64::NAN,
            ..MinimaxParams::default()
        },
        MinimaxParams {
            grid_bits: 0,
            ..MinimaxParams::default()
        },
        MinimaxParams {
            first_order_iterations: 0,
            ..MinimaxParams::default()
        },
    ] {
        assert!(matches!(
            minimax(start.clone(), &params),
            Err(SearchError::InvalidParameter(_))
        ));
    }
    assert!(matches!(
        minimax(Vec::new(), &MinimaxParams::default()),
        Err(SearchError::EmptyPattern)
    ));
}
