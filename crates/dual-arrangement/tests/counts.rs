//! Arrangements with hand-derived counts of vertices, edges and faces.
//!
//! With `L` lines, a vertex where `j` lines meet, and `k_l` vertices on line `l`, the counts are
//! `E = sum over lines of (k_l + 1)` and `F = 1 + E - V` (Euler, for the unbounded faces
//! included); each test derives `V` and the `k_l` from the geometry of its points.

use dual_arrangement::{Arrangement, Counts, Options};
use geom_predicates::{Orientation, Point, orient};

fn build(points: &[Point]) -> Arrangement {
    let arr = Arrangement::build(points, &Options::default()).expect("small");
    arr.validate().expect("valid");
    arr
}

fn vef(c: Counts) -> (usize, usize, usize) {
    (c.vertices, c.edges, c.faces)
}

#[test]
fn boundary_lines_alone_form_a_hash() {
    // b = 0 and b = 1 are parallel (x = 0), so are b = -m and b = 1 - m (x = 1): four
    // crossings, each line cut in three, nine faces.
    let arr = Arrangement::boundary();
    arr.validate().unwrap();
    assert_eq!(vef(arr.counts()), (4, 12, 9));
    assert_eq!(arr.counts().lines, 4);
    assert_eq!(arr.level_range(), (0, 0));
}

/// Points no three of which (corners included) are collinear, with x in (0, 1) all distinct.
fn general_position(n: usize) -> Vec<Point> {
    // x = i / (n + 1); y on a parabola folded into (0, 1): no three collinear, checked below.
    let pts: Vec<Point> = (1..=n)
        .map(|i| {
            let x = i as f64 / (n + 1) as f64;
            let y = 0.1 + 0.8 * ((i * i * 7) % 97) as f64 / 97.0;
            pt(x, y)
        })
        .collect();
    let mut all = pts.clone();
    all.extend(Point::CORNERS);
    for i in 0..all.len() {
        for j in i + 1..all.len() {
            for k in j + 1..all.len() {
                assert_ne!(
                    orient(all[i], all[j], all[k]),
                    Orientation::Collinear,
                    "{i} {j} {k}"
                );
            }
        }
    }
    pts
}

#[test]
fn lines_in_general_position() {
    for n in [1, 2, 5, 12] {
        let arr = build(&general_position(n));
        // n(n-1)/2 crossings among the data lines, 4n with the boundary lines, 4 among the
        // boundary lines; no three concurrent. A data line has n - 1 + 4 vertices, a boundary
        // line n + 2.
        let v = n * (n - 1) / 2 + 4 * n + 4;
        let e = n * (n + 4) + 4 * (n + 3);
        assert_eq!(vef(arr.counts()), (v, e, 1 + e - v), "n = {n}");
        assert_eq!(
            arr.vertices()
                .filter(|&x| arr.lines_through(x).len() == 2)
                .count(),
            v
        );
        assert_eq!(arr.level_range(), (0, n as u32));
    }
}

#[test]
fn a_pencil_of_concurrent_lines() {
    // k points on y = x/4 + 1/4 (no corner on it, not on a side or a diagonal): their k lines
    // meet at one vertex; each also meets the four boundary lines at distinct vertices. A data
    // line has 1 + 4 vertices, a boundary line k + 2.
    for k in [2usize, 3, 5, 9] {
        let pts: Vec<Point> = (1..=k)
            .map(|i| pt(i as f64 / 16.0, i as f64 / 64.0 + 0.25))
            .collect();
        let arr = build(&pts);
        let v = 1 + 4 * k + 4;
        let e = 6 * k + 4 * (k + 3);
        assert_eq!(vef(arr.counts()), (v, e, 1 + e - v), "k = {k}");
        let top = arr
            .vertices()
            .map(|x| arr.lines_through(x).len())
            .max()
            .unwrap();
        assert_eq!(top, k);
    }
}

#[test]
fn all_data_lines_parallel() {
    // k points on x = 1/2 (y never 1/2, so none on a diagonal): parallel lines, each crossing
    // the four boundary lines at its own vertices.
    let ys = [0.125, 0.25, 0.375, 0.625, 0.75];
    for k in 1..=ys.len() {
        let pts: Vec<Point> = ys[..k].iter().map(|&y| pt(0.5, y)).collect();
        let arr = build(&pts);
        let v = 4 * k + 4;
        let e = 5 * k + 4 * (k + 3);
        assert_eq!(vef(arr.counts()), (v, e, 1 + e - v), "k = {k}");
    }
}

#[test]
fn duplicates_are_one_line_with_a_multiplicity() {
    let p = pt(0.25, 0.5);
    let once = build(&[p]);
    let thrice = build(&[p, p, p]);
    assert_eq!(vef(once.counts()), vef(thrice.counts()));
    // Its line crosses the four boundary lines at 4 distinct vertices (5 edges), and each
    // boundary line has 3 vertices (4 edges).
    assert_eq!(vef(once.counts()), (8, 5 + 4 * 4, 1 + 21 - 8));
    let l = thrice.line_of(p).unwrap();
    assert_eq!(thrice.line_multiplicity(l), 3);
    assert_eq!(thrice.counts().points, 3);
    assert_eq!(thrice.level_range(), (0, 3));
    // Across the line the level jumps by 3 on each of its edges.
    for h in thrice.line_edges(l) {
        let above = thrice.face_level(thrice.face(h)).unwrap();
        let below = thrice.face_level(thrice.face(h.twin())).unwrap();
        assert_eq!(below, above + 3);
    }
}

#[test]
fn points_at_corners_add_to_the_boundary_lines() {
    let arr = build(&[pt(0.0, 0.0), pt(1.0, 1.0), pt(1.0, 1.0)]);
    assert_eq!(vef(arr.counts()), (4, 12, 9));
    assert_eq!(arr.counts().lines, 4);
    assert_eq!(arr.line_multiplicity(arr.line_of(pt(1.0, 1.0)).unwrap()), 2);
    assert_eq!(arr.level_range(), (0, 3));
}

#[test]
fn the_centre_passes_through_the_diagonal_vertices() {
    // (1/2, 1/2) is on y = x (where b = 0 meets b = 1 - m) and on x + y = 1 (b = 1 meets
    // b = -m): no new vertex; its line has 2 vertices, each boundary line still 2.
    let arr = build(&[pt(0.5, 0.5)]);
    assert_eq!(vef(arr.counts()), (4, 3 + 12, 1 + 15 - 4));
    // The two diagonal vertices have three lines, y = 0 and y = 1 keep two.
    let triple = arr
        .vertices()
        .filter(|&v| arr.lines_through(v).len() == 3)
        .count();
    assert_eq!(triple, 2);
}

#[test]
fn a_point_on_the_bottom_side() {
    // (1/2, 0) is on y = 0, the vertex of b = 0 and b = -m: its line passes through it and
    // makes two new vertices with b = 1 - m and b = 1. Vertices on lines: new 3, b = 0: 2,
    // b = -m: 2, b = 1 - m: 3, b = 1: 3.
    let arr = build(&[pt(0.5, 0.0)]);
    assert_eq!(vef(arr.counts()), (6, 4 + 3 + 3 + 4 + 4, 1 + 18 - 6));
}

#[test]
fn a_point_on_the_left_side_gives_a_horizontal_line() {
    // (0, 1/2): b = 1/2, parallel to b = 0 and b = 1; it meets b = -m and b = 1 - m only.
    // Pairs: C(5, 2) minus 3 parallel at x = 0 and 1 at x = 1 = 6 vertices, all simple.
    let arr = build(&[pt(0.0, 0.5)]);
    assert_eq!(vef(arr.counts()), (6, 2 * 6 + 5, 1 + 17 - 6));
    let horizontal = arr.line_of(pt(0.0, 0.5)).unwrap();
    assert_eq!(arr.line_edges(horizontal).count(), 3);
}

#[test]
fn all_points_on_the_diagonal() {
    // Three points on y = x, not the centre: with (0,0) and (1,1) they are 5 collinear
    // points, so 5 lines meet at one vertex. The other pairs: each data line with b = -m and
    // b = 1 (the lines to (1,0) and (0,1)), and b = -m with b = 1 (x + y = 1), b = 0 (y = 0),
    // b = 1 with b = 1 - m (y = 1); no three of those concurrent.
    let pts = [pt(0.25, 0.25), pt(0.375, 0.375), pt(0.75, 0.75)];
    let arr = build(&pts);
    // Vertices: the pencil, then 2 per data point and 3 among the boundary lines.
    assert_eq!(arr.counts().vertices, 10);
    let pencil = arr
        .vertices()
        .map(|v| arr.lines_through(v).len())
        .max()
        .unwrap();
    assert_eq!(pencil, 5);
}

#[test]
fn insertion_order_does_not_matter() {
    let pts = [
        pt(0.25, 0.25),
        pt(0.5, 0.5),
        pt(0.5, 0.75),
        pt(0.0, 0.5),
        pt(1.0, 1.0),
        pt(0.75, 0.25),
        pt(0.25, 0.25),
        pt(0.5, 0.0),
        pt(0.125, 0.625),
    ];
    let reference = build(&pts);
    let d = reference.edge_discrepancy().unwrap().certificate.value;
    let mut perm = pts.to_vec();
    for round in 0..12 {
        // A deterministic sequence of permutations.
        perm.rotate_left(round % pts.len());
        perm.swap(round % pts.len(), (round * 5 + 3) % pts.len());
        let arr = build(&perm);
        assert_eq!(arr.counts(), reference.counts(), "order {perm:?}");
        assert_eq!(arr.edge_discrepancy().unwrap().certificate.value, d);
    }
}

fn pt(x: f64, y: f64) -> Point {
    Point::new(x, y).expect("test coordinates are in [0, 1]")
}
