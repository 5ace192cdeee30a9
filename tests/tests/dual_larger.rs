//! Larger and heavily degenerate inputs, held to the primal sweep (the O(N^3) brute force is too
//! slow here), and the error paths.

use dual_arrangement::{
    Arrangement, Options, SizeEstimate, edge_discrepancy, edge_discrepancy_with,
};
use edge_core::EngineError;
use edisc_tests::pt;
use geom_predicates::Point;

/// Uniform coordinates from the patterns crate's reproducible stream.
fn stream(seed: u64) -> impl FnMut() -> f64 {
    let mut rng = sampling_patterns::rng::PatternRng::from_seed(seed);
    move || rng.unit()
}

fn same_as_sweep(name: &str, points: &[Point]) {
    let arr = Arrangement::build(points, &Options::default()).unwrap();
    arr.validate().unwrap_or_else(|e| panic!("{name}: {e}"));
    let dual = arr.edge_discrepancy().unwrap();
    let sweep = primal_sweep::sweep(points).unwrap();
    assert_eq!(dual.certificate.value, sweep.certificate.value, "{name}");
    let c = arr.counts();
    assert_eq!(
        c.vertices as i64 - c.edges as i64 + c.faces as i64,
        1,
        "{name}"
    );
}

#[test]
fn uniform_points() {
    let mut r = stream(7);
    let pts: Vec<Point> = (0..300).map(|_| pt(r(), r())).collect();
    same_as_sweep("uniform 300", &pts);
    let arr = Arrangement::build(&pts, &Options::default()).unwrap();
    // Random points are in general position: every pair of non-parallel lines has its own
    // vertex, and the estimate is exact.
    let est = SizeEstimate::for_points(&pts);
    assert_eq!(arr.counts().vertices as u64, est.vertices);
    assert_eq!(arr.counts().edges as u64, est.edges);
}

#[test]
fn full_grid() {
    // Every point of the 17 x 17 grid: collinear runs of every slope, the corners, the sides.
    let pts: Vec<Point> = (0..=16)
        .flat_map(|i| (0..=16).map(move |j| pt(i as f64 / 16.0, j as f64 / 16.0)))
        .collect();
    same_as_sweep("grid 17 x 17", &pts);
}

#[test]
fn collinear_and_duplicated() {
    let mut pts: Vec<Point> = (0..=128)
        .map(|i| pt(i as f64 / 128.0, i as f64 / 256.0 + 0.25))
        .collect();
    pts.extend(pts.clone());
    pts.extend((0..40).map(|i| pt(0.5, i as f64 / 40.0)));
    same_as_sweep("collinear, doubled, and a column", &pts);
}

#[test]
fn boundary_heavy() {
    let mut r = stream(11);
    let mut pts = Vec::new();
    for i in 0..60 {
        let t = if i % 3 == 0 {
            (i / 3) as f64 / 20.0
        } else {
            r()
        };
        pts.push(match i % 4 {
            0 => pt(t, 0.0),
            1 => pt(1.0, t),
            2 => pt(t, 1.0),
            _ => pt(0.0, t),
        });
    }
    pts.extend(Point::CORNERS);
    pts.extend((0..40).map(|_| pt(r(), r())));
    same_as_sweep("sides, corners and some inside", &pts);
}

#[test]
fn empty_input_is_an_error_but_an_empty_arrangement_is_not() {
    assert_eq!(edge_discrepancy(&[]), Err(EngineError::EmptyInput));
    let arr = Arrangement::build(&[], &Options::default()).unwrap();
    arr.validate().unwrap();
    assert_eq!(arr.edge_discrepancy(), Err(EngineError::EmptyInput));
}

#[test]
fn the_memory_guard_refuses_before_building() {
    let mut r = stream(3);
    let pts: Vec<Point> = (0..200).map(|_| pt(r(), r())).collect();
    let est = SizeEstimate::for_points(&pts);
    let limit = est.bytes / 2;
    let err = edge_discrepancy_with(&pts, &Options::with_memory_limit(limit)).unwrap_err();
    assert_eq!(
        err,
        EngineError::MemoryLimit {
            needed: est.bytes,
            limit
        }
    );
    assert!(edisc::Error::Engine(err).to_string().contains("sweep"));
    // At the estimate itself it builds, and the arrays fit in it.
    let arr = Arrangement::build(&pts, &Options::with_memory_limit(est.bytes)).unwrap();
    assert!(arr.memory_bytes() <= est.bytes);
}
