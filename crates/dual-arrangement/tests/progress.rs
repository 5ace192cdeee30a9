//! The dual engine's progress hook: per phase, a fixed total, strictly increasing `done`, the
//! total reached exactly once and last; the build's total is the sum of the insertions' work;
//! the result is the same as without the hook.

use dual_arrangement::{
    EVALUATE_REPORT_VERTICES, Options, Phase, build_work, edge_discrepancy_with,
    edge_discrepancy_with_progress,
};
use geom_predicates::Point;

fn p(x: f64, y: f64) -> Point {
    Point::new(x, y).unwrap()
}

/// Runs the engine with the hook and checks the reports; returns them per phase.
fn check(points: &[Point]) -> [Vec<(u64, u64)>; 2] {
    let mut reports: [Vec<(u64, u64)>; 2] = [Vec::new(), Vec::new()];
    let mut phases = Vec::new();
    let opts = Options::default();
    let d = edge_discrepancy_with_progress(points, &opts, |phase, done, total| {
        if phases.last() != Some(&phase) {
            phases.push(phase);
        }
        reports[phase as usize].push((done, total));
    })
    .unwrap();
    assert_eq!(d, edge_discrepancy_with(points, &opts).unwrap());
    assert_eq!(
        phases,
        [Phase::Build, Phase::Evaluate],
        "one build, then one evaluation"
    );
    for r in &reports {
        let total = r[0].1;
        assert!(r.iter().all(|&(_, t)| t == total), "a fixed total: {r:?}");
        assert!(
            r.windows(2).all(|w| w[0].0 < w[1].0),
            "strictly increasing: {r:?}"
        );
        assert_eq!(r.last(), Some(&(total, total)), "the total, last");
        assert_eq!(r.iter().filter(|&&(d, _)| d == total).count(), 1, "once");
    }
    reports
}

#[test]
fn the_build_reports_each_insertion_in_units_of_the_lines_present() {
    // Distinct points off the corners: 4 + i units for the i-th line.
    let pts = sampling_patterns::uniform(30, 7);
    let [build, _] = check(&pts);
    assert_eq!(build.len(), 30);
    assert_eq!(build[0], (4, build_work(30)));
    assert_eq!(build_work(30), 4 * 30 + 30 * 29 / 2);
}

#[test]
fn duplicates_and_corners_insert_no_line() {
    // Two new lines (the centre twice, (1/4, 3/4)); the corners add to the boundary lines.
    let pts = [
        p(0.5, 0.5),
        p(0.0, 0.0),
        p(0.5, 0.5),
        p(1.0, 1.0),
        p(0.25, 0.75),
    ];
    let [build, _] = check(&pts);
    assert_eq!(build, [(4, 9), (9, 9)]);
    // Only corners: no line to insert, one report (0, 0).
    let [build, _] = check(&[p(0.0, 1.0), p(1.0, 0.0)]);
    assert_eq!(build, [(0, 0)]);
}

#[test]
fn the_evaluation_reports_by_vertices() {
    // About N^2 / 2 = 80000 vertices: at least one report before the last.
    let pts = sampling_patterns::uniform(400, 3);
    let [_, evaluate] = check(&pts);
    let total = evaluate.last().unwrap().1;
    assert!(total > EVALUATE_REPORT_VERTICES as u64);
    assert_eq!(
        evaluate.len() as u64,
        total / EVALUATE_REPORT_VERTICES as u64 + 1
    );
    assert_eq!(evaluate[0].0, EVALUATE_REPORT_VERTICES as u64);
}
