//! Named hard inputs for numerical stability: exact collinearity and concurrency, one-ulp
//! perturbations, points on the boundary, duplicates, tight clusters, extreme and subnormal
//! coordinates, non-dyadic decimals, near-vertical and near-horizontal worst lines, and the
//! 1600-point patterns of the paper.
//!
//! Every case is generated here by code (nothing is pasted), so that the suite in
//! `tests/tests/hard_cases.rs`, the report in `examples/hard_cases_report.rs` and
//! `docs/hard-cases.md` all describe the same points.
//!
//! ```
//! let cases = edisc_tests::hard_cases::hard_cases();
//! assert!(cases.iter().any(|c| c.name == "dyadic-grid-17x17"));
//! assert!(cases.iter().all(|c| !c.points.is_empty()));
//! ```

use crate::pt;
use geom_predicates::Point;
use geom_predicates::exact::to_f64;
use num_rational::BigRational;

/// One named hard input.
#[derive(Clone, Debug)]
pub struct HardCase {
    /// A short stable name (kebab case), used in test messages and in `docs/hard-cases.md`.
    pub name: &'static str,
    /// What the case stresses, in one sentence.
    pub stresses: &'static str,
    /// The points.
    pub points: Vec<Point>,
}

/// The largest N for which the tests also run the O(N^3) `naive` engine.
pub const NAIVE_MAX: usize = 300;

/// One ulp up, staying in `[0, 1]` (1 stays 1).
pub fn ulp_up(v: f64) -> f64 {
    if v >= 1.0 { 1.0 } else { v.next_up() }
}

/// One ulp down, staying in `[0, 1]` (0 stays 0).
pub fn ulp_down(v: f64) -> f64 {
    if v <= 0.0 { 0.0 } else { v.next_down() }
}

/// The grid `{0, 1/k, ..., 1}^2` ((k + 1)^2 points, corners and edges included); dyadic when
/// `k` is a power of two.
pub fn closed_grid(k: u32) -> Vec<Point> {
    let mut v = Vec::new();
    for i in 0..=k {
        for j in 0..=k {
            v.push(pt(i as f64 / k as f64, j as f64 / k as f64));
        }
    }
    v
}

/// The cell-centred grid `{(i + 1/2) / k}^2` (k^2 points, none on the boundary).
pub fn centred_grid(k: u32) -> Vec<Point> {
    let mut v = Vec::new();
    for i in 0..k {
        for j in 0..k {
            v.push(pt((i as f64 + 0.5) / k as f64, (j as f64 + 0.5) / k as f64));
        }
    }
    v
}

/// A deterministic 64-bit mixer (SplitMix64), so that "pseudo-random" choices in the cases do
/// not depend on any other crate.
pub fn splitmix(mut z: u64) -> u64 {
    z = z.wrapping_add(0x9e37_79b9_7f4a_7c15);
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    z ^ (z >> 31)
}

/// A value on the `2^-53` grid of `[0, 1)` from a seed.
fn unit(seed: u64) -> f64 {
    (splitmix(seed) >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
}

fn dyadic_grid_ulp_diagonal() -> Vec<Point> {
    // The 16 x 16 centred grid with the points of the main diagonal moved one ulp right and
    // those of the anti-diagonal one ulp down: the long collinear runs (and the concurrency at
    // the centre) break by the smallest possible amount.
    let k = 16u32;
    let mut v = Vec::new();
    for i in 0..k {
        for j in 0..k {
            let (mut x, mut y) = ((i as f64 + 0.5) / k as f64, (j as f64 + 0.5) / k as f64);
            if i == j {
                x = ulp_up(x);
            }
            if i + j == k - 1 {
                y = ulp_down(y);
            }
            v.push(pt(x, y));
        }
    }
    v
}

fn dyadic_grid_ulp_scattered() -> Vec<Point> {
    // The closed 17 x 17 grid with a pseudo-random third of the interior coordinates nudged
    // by one ulp up or down (0 and 1 stay, so the set stays well scaled and on the fast path;
    // `ulp-inside-edges` covers the nudges off the boundary): nearly every collinear triple of
    // the grid becomes a triple that is off by a few ulps.
    closed_grid(16)
        .into_iter()
        .enumerate()
        .map(|(i, p)| {
            let r = splitmix(i as u64 ^ 0x5eed);
            let nudge = |v: f64, bits: u64| match bits % 6 {
                _ if v == 0.0 || v == 1.0 => v,
                0 => ulp_up(v),
                1 => ulp_down(v),
                _ => v,
            };
            pt(nudge(p.x(), r), nudge(p.y(), r >> 8))
        })
        .collect()
}

fn dyadic_grid_ulp_one_point() -> Vec<Point> {
    // The 8 x 8 closed grid with only the centre moved one ulp up and right: a single tiny
    // perturbation in a sea of exact collinearity; the lines through the centre split apart.
    closed_grid(8)
        .into_iter()
        .map(|p| {
            if p.to_pair() == (0.5, 0.5) {
                pt(ulp_up(0.5), ulp_up(0.5))
            } else {
                p
            }
        })
        .collect()
}

fn ulp_inside_edges() -> Vec<Point> {
    // The closed 5 x 5 grid with every boundary coordinate moved one ulp inwards (0 becomes
    // 2^-1074, 1 becomes 1 - 2^-53), and the four exact corners: lines through a corner and a
    // point one ulp off the edge are almost the edge.
    let inward = |v: f64| {
        if v == 0.0 {
            ulp_up(v)
        } else if v == 1.0 {
            ulp_down(v)
        } else {
            v
        }
    };
    let mut v: Vec<Point> = closed_grid(4)
        .into_iter()
        .map(|p| pt(inward(p.x()), inward(p.y())))
        .collect();
    v.extend(Point::CORNERS);
    v
}

fn on_diagonal() -> Vec<Point> {
    // 100 points (t, t) with t not dyadic (i / 99): exactly on the diagonal because x == y.
    (0..100)
        .map(|i| i as f64 / 99.0)
        .map(|t| pt(t, t))
        .collect()
}

fn on_anti_diagonal() -> Vec<Point> {
    // (t, 1 - t) with t = i / 99: `1 - t` is rounded for t < 1/2, so these points are only
    // nearly collinear, each off the anti-diagonal by at most half an ulp.
    (0..100)
        .map(|i| i as f64 / 99.0)
        .map(|t| pt(t, 1.0 - t))
        .collect()
}

fn on_half_vertical() -> Vec<Point> {
    // 64 points on x = 1/2, y = i / 63: all dual lines parallel; the worst line is vertical or
    // through two of them (a vertical line again).
    (0..64).map(|i| pt(0.5, i as f64 / 63.0)).collect()
}

fn vertical_run_and_two() -> Vec<Point> {
    // 32 points on the dyadic vertical x = 11/128 at coordinates of a 2^-16 grid, and two
    // points off it: one leaf holds the whole run, so the search gives up for the sweep.
    let ys = [
        0.0776824951171875,
        0.4492645263671875,
        0.2630615234375,
        0.3668060302734375,
        0.09136962890625,
        0.6624908447265625,
        0.7698516845703125,
        0.20751953125,
        0.271148681640625,
        0.78936767578125,
        0.4297943115234375,
        0.4005889892578125,
        0.79876708984375,
        0.9563140869140625,
        0.093963623046875,
        0.376068115234375,
        0.4059295654296875,
        0.71710205078125,
        0.693359375,
        0.4783935546875,
        0.1432037353515625,
        0.78155517578125,
        0.195709228515625,
        0.62457275390625,
        0.583099365234375,
        0.43341064453125,
        0.208465576171875,
        0.5081939697265625,
        0.4941253662109375,
        0.244781494140625,
        0.2812957763671875,
        0.62957763671875,
    ];
    let mut points: Vec<Point> = ys.iter().map(|&y| pt(0.0859375, y)).collect();
    points.push(pt(0.11187744140625, 0.82513427734375));
    points.push(pt(0.559356689453125, 0.435028076171875));
    points
}

fn three_exact_lines() -> Vec<Point> {
    // 197 points on three exact lines: 150 on x = 3/16, 30 on y = 5/8, 17 on the diagonal,
    // at pseudo-random dyadic positions along each.
    let along = |i: u64, k: u64| (splitmix(i * 7919 + k) >> 48) as f64 / 65536.0;
    let mut points: Vec<Point> = (0..150).map(|i| pt(0.1875, along(i, 1))).collect();
    points.extend((0..30).map(|i| pt(along(i, 2), 0.625)));
    points.extend((0..17).map(|i| {
        let t = along(i, 3);
        pt(t, t)
    }));
    points
}

fn close_pair() -> Vec<Point> {
    // Two points 1.2e-15 apart near the centre: D = 0.592 is attained by a line between them.
    vec![
        pt(0.41460407597137994, 0.49175481636980695),
        pt(0.4146040759713811, 0.4917548163698059),
    ]
}

fn on_general_line() -> Vec<Point> {
    // y = x / 2 + 1/4 at dyadic x: all 65 points exactly collinear on a line of slope 1/2.
    (0..=64)
        .map(|i| i as f64 / 64.0)
        .map(|x| pt(x, x / 2.0 + 0.25))
        .collect()
}

fn edges_and_corners() -> Vec<Point> {
    // Every corner twice, and 9 non-dyadic points on each edge (i / 10): vertices on the
    // boundary lines of the dual, dual lines equal to boundary lines.
    let mut v = Vec::new();
    for c in Point::CORNERS {
        v.push(c);
        v.push(c);
    }
    for i in 1..10 {
        let t = i as f64 / 10.0;
        v.extend([pt(t, 0.0), pt(1.0, t), pt(t, 1.0), pt(0.0, t)]);
    }
    v
}

fn corners_only() -> Vec<Point> {
    // The four corners only: every candidate line is a boundary line or a diagonal.
    Point::CORNERS.to_vec()
}

fn many_duplicates() -> Vec<Point> {
    // 150 copies of one point, 100 of another, 45 of a third (a non-dyadic one): coincident
    // dual lines with large multiplicity, counts that jump by 100 at once.
    let mut v = vec![pt(0.3, 0.7); 150];
    v.extend(vec![pt(0.75, 0.25); 100]);
    v.extend(vec![pt(0.1, 0.1); 45]);
    v
}

fn single_point_repeated() -> Vec<Point> {
    // One point 257 times: N > 1 but a single distinct point.
    vec![pt(0.6, 0.35); 257]
}

fn clusters_1e15() -> Vec<Point> {
    // Three 5 x 5 clusters with spacing 1e-15 (a few ulps at 0.5, many at 0.1) and the
    // corners of a triangle: lines through two cluster points have wildly different slopes.
    let mut v = Vec::new();
    for &(cx, cy) in &[(0.5, 0.5), (0.1, 0.9), (0.9, 0.2)] {
        for i in 0..5 {
            for j in 0..5 {
                v.push(pt(cx + i as f64 * 1e-15, cy + j as f64 * 1e-15));
            }
        }
    }
    v
}

fn clusters_1e15_corner() -> Vec<Point> {
    // A 6 x 6 cluster of spacing 1e-15 at the origin (coordinates 0, 1e-15, ...) and one at
    // (1, 1) going inwards, plus a point at the centre.
    let mut v = Vec::new();
    for i in 0..6 {
        for j in 0..6 {
            v.push(pt(i as f64 * 1e-15, j as f64 * 1e-15));
            v.push(pt(1.0 - i as f64 * 1e-15, 1.0 - j as f64 * 1e-15));
        }
    }
    v.push(pt(0.5, 0.5));
    v
}

/// The extreme coordinates of the `extreme-coordinates` case.
pub const EXTREME_VALUES: [f64; 8] = [
    0.0,
    5e-324,                     // the smallest subnormal, 2^-1074
    2.225_073_858_507_201e-308, // the largest subnormal
    1e-300,
    4.909093465297727e-91, // 2^-300, the smallest well-scaled value
    0.5,
    0.9999999999999999, // 1 - 2^-53
    1.0,
];

fn extreme_coordinates() -> Vec<Point> {
    // Every pair of the extreme values: subnormals, values below the filters' proven range
    // (the exact big-integer path), and 1 - 2^-53 next to 1.
    let mut v = Vec::new();
    for &x in &EXTREME_VALUES {
        for &y in &EXTREME_VALUES {
            v.push(pt(x, y));
        }
    }
    v
}

fn subnormals_only() -> Vec<Point> {
    // All coordinates subnormal or zero, plus (1, 1): the whole set sits in a corner of width
    // 2^-1022, so areas and counts differ from the corner point's by less than any float ulp
    // at 1.
    let mut v = Vec::new();
    for i in 0..8u64 {
        for j in 0..8u64 {
            v.push(pt(
                f64::from_bits(i * 0x000f_ffff_ffff_ffff / 7),
                f64::from_bits(j * 3 + 1),
            ));
        }
    }
    v.push(pt(1.0, 1.0));
    v
}

fn tiny_and_near_one() -> Vec<Point> {
    // Points at 1e-300, 1e-200, ... and at 1 - k 2^-53: near the corners (0, 0) and (1, 1) at
    // very different scales.
    let mut v = Vec::new();
    let tiny = [1e-300, 1e-250, 1e-200, 1e-150, 1e-100, 1e-50];
    for (i, &t) in tiny.iter().enumerate() {
        let near_one = 1.0 - (i as f64 + 1.0) * f64::EPSILON / 2.0;
        v.extend([
            pt(t, near_one),
            pt(near_one, t),
            pt(t, t),
            pt(near_one, near_one),
        ]);
    }
    v
}

fn decimals_grid() -> Vec<Point> {
    // {0.1, ..., 0.9}^2 as the decimals parse (i / 10 correctly rounded): a grid that is only
    // nearly a grid, with near-collinear triples everywhere, plus 0.1 + 0.2.
    let mut v = Vec::new();
    for i in 1..10 {
        for j in 1..10 {
            v.push(pt(i as f64 / 10.0, j as f64 / 10.0));
        }
    }
    v.push(pt(0.1 + 0.2, 0.3));
    v.push(pt(0.3, 0.1 + 0.2));
    v
}

fn decimals_thirds() -> Vec<Point> {
    // Multiples of 1/3, 1/7 and 1/10 as f64: none of the "collinear" triples are exact.
    let mut v = Vec::new();
    for i in 0..=6 {
        for j in 0..=3 {
            v.push(pt(i as f64 / 6.0, j as f64 / 3.0));
            v.push(pt(j as f64 / 3.0, i as f64 / 7.0));
        }
    }
    v
}

/// The x coordinate of the second heavy point of `near-vertical-worst-line`: `1/2 + 2^-50`.
pub const NEAR_VERTICAL_X: f64 = 0.5 + 1.0 / (1u64 << 50) as f64;

fn near_vertical_worst_line() -> Vec<Point> {
    // Twenty copies each of p = (1/2, 1/8) and q = (1/2 + 2^-50, 7/8), and columns of five
    // points at x = 1/10 and x = 9/10. The worst line is pq (slope 0.75 * 2^50): its left
    // side has area 1/2 + 2^-51 and 5 points strictly inside, d = 2/5 + 2^-51, which beats
    // the vertical x = 1/2 (d = 2/5) by 2^-51, a relative 2^-50 of the value.
    let mut v = vec![pt(0.5, 0.125); 20];
    v.extend(vec![pt(NEAR_VERTICAL_X, 0.875); 20]);
    for i in 0..5 {
        let y = (2 * i + 1) as f64 / 10.0;
        v.push(pt(0.1, y));
        v.push(pt(0.9, y));
    }
    v
}

fn near_horizontal_worst_line() -> Vec<Point> {
    // The transpose of `near-vertical-worst-line` (a reflection in the diagonal keeps areas
    // and counts): the worst line through the two heavy points has slope 2^-50 / 0.75.
    near_vertical_worst_line()
        .into_iter()
        .map(|p| pt(p.y(), p.x()))
        .collect()
}

fn near_vertical_pairs() -> Vec<Point> {
    // 40 points in pairs (x, y) and (x + k ulp, y') for small k: every pair spans a nearly
    // vertical line, their slopes range over 2^40 .. 2^53.
    let mut v = Vec::new();
    for i in 0..20u64 {
        let x = 0.2 + 0.6 * unit(i);
        let mut x2 = x;
        for _ in 0..(i % 5 + 1) {
            x2 = x2.next_up();
        }
        v.push(pt(x, 0.3 * unit(50 + i)));
        v.push(pt(x2, 0.7 + 0.3 * unit(90 + i)));
    }
    v
}

fn uniform_2e53(n: usize, seed: u64) -> Vec<Point> {
    (0..n as u64)
        .map(|i| pt(unit(seed ^ (2 * i)), unit(seed ^ (2 * i + 1))))
        .collect()
}

/// All the hard cases, in a fixed order: by family, in the order below (`docs/hard-cases.md`
/// lists them in this order).
pub fn hard_cases() -> Vec<HardCase> {
    [
        grid_cases(),
        line_cases(),
        boundary_and_duplicate_cases(),
        scale_cases(),
        decimal_cases(),
        steep_line_cases(),
        pattern_cases(),
    ]
    .concat()
}

/// A hard case.
fn case(name: &'static str, stresses: &'static str, points: Vec<Point>) -> HardCase {
    HardCase {
        name,
        stresses,
        points,
    }
}

/// Grids: exact collinearity and concurrency, and grids perturbed by one ulp.
fn grid_cases() -> Vec<HardCase> {
    vec![
        case(
            "dyadic-grid-9x9",
            "The closed grid {0, 1/8, ..., 1}^2: exact collinearity and concurrency everywhere, corners and edges included.",
            closed_grid(8),
        ),
        case(
            "dyadic-grid-17x17",
            "The closed grid {0, 1/16, ..., 1}^2 (289 points): long collinear runs in many directions, vertices of high degree.",
            closed_grid(16),
        ),
        case(
            "dyadic-grid-centred-16x16",
            "The cell-centred grid ((i + 1/2) / 16)^2: collinear runs, no boundary points; special-slope chords pass through other points.",
            centred_grid(16),
        ),
        case(
            "dyadic-grid-ulp-diagonals",
            "The centred 16 x 16 grid with the diagonal moved one ulp right and the anti-diagonal one ulp down: collinear runs broken by the smallest amount.",
            dyadic_grid_ulp_diagonal(),
        ),
        case(
            "dyadic-grid-ulp-scattered",
            "The closed 17 x 17 grid with a pseudo-random third of the interior coordinates moved one ulp: near-collinear triples off by a few ulps.",
            dyadic_grid_ulp_scattered(),
        ),
        case(
            "dyadic-grid-ulp-centre",
            "The closed 9 x 9 grid with only the centre moved one ulp up and right: one tiny perturbation among exact collinearity.",
            dyadic_grid_ulp_one_point(),
        ),
        case(
            "ulp-inside-edges",
            "The closed 5 x 5 grid with each 0 moved up to 2^-1074 and each 1 down to 1 - 2^-53, plus the exact corners: lines almost equal to the edges.",
            ulp_inside_edges(),
        ),
    ]
}

/// Points on lines (exact, rounded, vertical, three at once) and a close pair between which the worst line passes.
fn line_cases() -> Vec<HardCase> {
    vec![
        case(
            "line-diagonal",
            "100 points (t, t), t = i / 99: all exactly on the diagonal, non-dyadic positions along it.",
            on_diagonal(),
        ),
        case(
            "line-anti-diagonal-rounded",
            "100 points (t, 1 - t), t = i / 99, with 1 - t rounded: nearly collinear, each within half an ulp of the anti-diagonal.",
            on_anti_diagonal(),
        ),
        case(
            "line-x-half",
            "64 points on x = 1/2: all dual lines parallel; the worst lines are vertical.",
            on_half_vertical(),
        ),
        case(
            "line-vertical-run-and-two",
            "32 points on the vertical x = 11/128 and two off it: the search gives up for the sweep, and a stopped run's interval must still hold D.",
            vertical_run_and_two(),
        ),
        case(
            "lines-three-exact",
            "197 points on three exact lines (150 on a vertical, a horizontal, the diagonal): long collinear runs in three directions, leaves of over a hundred collinear points.",
            three_exact_lines(),
        ),
        case(
            "close-pair",
            "Two points 1.2e-15 apart: the worst line passes between them, in a cell that a lower bound above D drops.",
            close_pair(),
        ),
        case(
            "line-slope-half",
            "65 points exactly on y = x/2 + 1/4: one line holds every point.",
            on_general_line(),
        ),
    ]
}

/// Points on the boundary and repeated points.
fn boundary_and_duplicate_cases() -> Vec<HardCase> {
    vec![
        case(
            "edges-and-corners",
            "Each corner twice and 9 non-dyadic points on each edge: dual lines equal to the boundary lines, vertices on them.",
            edges_and_corners(),
        ),
        case(
            "corners-only",
            "The four corners: every candidate is an edge or a diagonal of the square.",
            corners_only(),
        ),
        case(
            "duplicates-heavy",
            "150, 100 and 45 copies of three points: coincident dual lines of high multiplicity.",
            many_duplicates(),
        ),
        case(
            "duplicates-single-point",
            "One point 257 times: a single distinct point with N > 1.",
            single_point_repeated(),
        ),
    ]
}

/// Tight clusters, extreme and subnormal coordinates: the ill-conditioned and the exact big-integer paths.
fn scale_cases() -> Vec<HardCase> {
    vec![
        case(
            "clusters-1e-15",
            "Three 5 x 5 clusters of spacing 1e-15 at (0.5, 0.5), (0.1, 0.9), (0.9, 0.2): slopes between cluster points are ill-conditioned.",
            clusters_1e15(),
        ),
        case(
            "clusters-1e-15-corners",
            "6 x 6 clusters of spacing 1e-15 in the corners (0, 0) and (1, 1), and the centre: tiny areas next to near-total ones.",
            clusters_1e15_corner(),
        ),
        case(
            "extreme-coordinates",
            "All 64 pairs of 0, 2^-1074, the largest subnormal, 1e-300, 2^-300, 1/2, 1 - 2^-53 and 1: subnormals (the exact big-integer path) next to 1.",
            extreme_coordinates(),
        ),
        case(
            "subnormals-only",
            "64 points with subnormal or zero coordinates, and (1, 1): the exact big-integer path, areas within 2^-1022 of a corner.",
            subnormals_only(),
        ),
        case(
            "tiny-and-near-one",
            "Coordinates 1e-300 ... 1e-50 and 1 - k 2^-53: near both corners (0, 0) and (1, 1) at very different scales.",
            tiny_and_near_one(),
        ),
    ]
}

/// Non-dyadic decimals and fractions rounded to binary64: near-collinear triples that are not exact.
fn decimal_cases() -> Vec<HardCase> {
    vec![
        case(
            "decimals-grid",
            "{0.1, ..., 0.9}^2 as rounded decimals, with 0.1 + 0.2: nearly a grid, near-collinear triples everywhere.",
            decimals_grid(),
        ),
        case(
            "decimals-thirds-sevenths",
            "Multiples of 1/6, 1/3 and 1/7 rounded to binary64: nearly collinear triples that are not exact.",
            decimals_thirds(),
        ),
    ]
}

/// Near-vertical and near-horizontal worst lines, and near-vertical pairs.
fn steep_line_cases() -> Vec<HardCase> {
    vec![
        case(
            "near-vertical-worst-line",
            "The worst line has slope 0.75 * 2^50 and its d = 2/5 + 2^-51 beats the vertical x = 1/2 (d = 2/5) by 2^-51.",
            near_vertical_worst_line(),
        ),
        case(
            "near-horizontal-worst-line",
            "The transpose: the worst line has slope 2^-50 / 0.75 and beats the horizontal y = 1/2 by 2^-51.",
            near_horizontal_worst_line(),
        ),
        case(
            "near-vertical-pairs",
            "20 pairs of points 1 to 5 ulps apart in x: slopes of 2^40 to 2^53 between them.",
            near_vertical_pairs(),
        ),
    ]
}

/// The paper's 1600-point patterns and a uniform baseline.
fn pattern_cases() -> Vec<HardCase> {
    vec![
        case(
            "zaremba-1600",
            "The paper's 1600-point Zaremba pattern: x = i / 1600 (non-dyadic), many near-collinear triples.",
            sampling_patterns::zaremba(1600),
        ),
        case(
            "jittered-40x40",
            "The paper's 1600-point jittered pattern (one point per cell of a 40 x 40 grid, seed 1993).",
            sampling_patterns::jittered(40, 1993).expect("40 strata are allowed"),
        ),
        case(
            "uniform-256",
            "256 uniform points on the 2^-53 grid: a baseline with no designed degeneracy.",
            uniform_2e53(256, 0x1993),
        ),
    ]
}

/// What the engines return on one hard case: the exact value, and the float engine measured
/// against it. Built by [`measure`]; printed by `examples/hard_cases_report.rs`.
#[derive(Clone, Debug)]
pub struct Measured {
    /// The exact edge discrepancy (from `primal_sweep::sweep`).
    pub exact: edge_core::Certificate,
    /// The float engine's answer.
    pub float: primal_sweep::FloatLine,
    /// `float.value - D`, computed exactly and then rounded (NaN if the float value is not
    /// finite).
    pub float_error: f64,
    /// The float engine's line and claims as a certificate (side left, `area` and `value` the
    /// exact values of its f64 area and value).
    pub float_certificate: edge_core::Certificate,
    /// What `edge_verify::verify` says about that certificate.
    pub float_verdict: Result<(), Vec<edge_verify::Mismatch>>,
    /// The true count on the float line's left side (with the line when the float engine
    /// counted it).
    pub true_count: usize,
    /// The exact `d` of the line the float engine chose.
    pub float_line_d: BigRational,
}

/// Runs the exact sweep and the float engine on a case and compares them.
pub fn measure(points: &[Point]) -> Measured {
    use edge_core::{Certificate, Side, count_left, line_discrepancy};
    use geom_predicates::exact::{rational, to_f64};
    let exact = primal_sweep::sweep(points)
        .expect("hard cases are not empty")
        .certificate;
    let float = primal_sweep::float_sweep(points).expect("hard cases are not empty");
    let finite = |v: f64| if v.is_finite() { v } else { 0.0 };
    let float_error = if float.value.is_finite() {
        to_f64(&(rational(float.value) - &exact.value))
    } else {
        f64::NAN
    };
    let float_certificate = Certificate {
        n: float.n,
        through: float.through,
        side: Side::Left,
        count: float.count,
        counts_on_line: float.counts_on_line,
        area: rational(finite(float.area)),
        value: rational(finite(float.value)),
        kind: float.kind,
    };
    let float_verdict = edge_verify::verify(points, &float_certificate).map(|_| ());
    let [a, b] = float.through;
    let counts = count_left(points, a, b);
    let true_count = if float.counts_on_line {
        counts.closed
    } else {
        counts.open
    };
    let float_line_d = line_discrepancy(points, a, b)
        .expect("the float engine's line is through two distinct points")
        .value;
    Measured {
        exact,
        float,
        float_error,
        float_certificate,
        float_verdict,
        true_count,
        float_line_d,
    }
}

/// A rational as `p/q` when short, else as its value and the size of its denominator.
fn show_rational(r: &BigRational) -> String {
    let s = format!("{}/{}", r.numer(), r.denom());
    if s.len() <= 24 {
        format!("`{s}`")
    } else {
        format!("{:.6e} (q: {} bits)", to_f64(r), r.denom().bits())
    }
}

fn verdict(m: &Measured) -> String {
    match &m.float_verdict {
        Ok(()) => "yes".into(),
        Err(mismatches) => {
            let mut what: Vec<&str> = mismatches
                .iter()
                .map(|w| match w {
                    edge_verify::Mismatch::PointCount { .. } => "n",
                    edge_verify::Mismatch::DegenerateLine => "line",
                    edge_verify::Mismatch::Count { .. } => "count",
                    edge_verify::Mismatch::Area { .. } => "area",
                    edge_verify::Mismatch::Value { .. } => "value",
                })
                .collect();
            what.dedup();
            format!("no ({})", what.join(", "))
        }
    }
}

/// The two markdown tables of `docs/hard-cases.md` (exact values, then the float engine),
/// separated by a blank line, for the given cases and their [`measure`]s.
pub fn report_tables(cases: &[HardCase], measured: &[Measured]) -> String {
    use std::fmt::Write;
    let mut out = String::new();
    writeln!(
        out,
        "| case | N | what it stresses | exact D | kind of the worst line |"
    )
    .expect("writing to a String cannot fail");
    writeln!(out, "|---|---:|---|---|---|").expect("writing to a String cannot fail");
    for (case, m) in cases.iter().zip(measured) {
        writeln!(
            out,
            "| `{}` | {} | {} | {} | {} |",
            case.name,
            case.points.len(),
            case.stresses,
            show_rational(&m.exact.value),
            m.exact.kind.name()
        )
        .expect("writing to a String cannot fail");
    }
    out.push('\n');
    writeln!(out,
        "| case | float value | float - D | certificate verifies | count right | exact d of its line | D - d(its line) |"
    ).expect("writing to a String cannot fail");
    writeln!(out, "|---|---|---|---|---|---|---|").expect("writing to a String cannot fail");
    for (case, m) in cases.iter().zip(measured) {
        let loss = &m.exact.value - &m.float_line_d;
        writeln!(
            out,
            "| `{}` | {:.17e} | {:.3e} | {} | {} | {} | {} |",
            case.name,
            m.float.value,
            m.float_error,
            verdict(m),
            if m.true_count == m.float.count {
                "yes".to_string()
            } else {
                format!("no ({} claimed, {} true)", m.float.count, m.true_count)
            },
            show_rational(&m.float_line_d),
            if loss == BigRational::from_integer(0.into()) {
                "0".to_string()
            } else {
                format!("{:.3e}", to_f64(&loss))
            },
        )
        .expect("writing to a String cannot fail");
    }
    out
}
