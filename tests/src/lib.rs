//! Shared generators of point sets for the cross-crate tests: random ones and the degenerate
//! families every engine must agree on (coarse dyadic grids, duplicates, edges and corners,
//! collinear runs, shared x).

use geom_predicates::Point;
use proptest::prelude::*;

pub mod claims;
pub mod fuzz_checks;
pub mod hard_cases;
pub mod oracle;

/// Builds a point from coordinates known to be in range.
pub fn pt(x: f64, y: f64) -> Point {
    Point::new(x, y).expect("generator coordinates are in [0, 1]")
}

/// Uniform points on the 2^-53 grid.
pub fn uniform(max: usize) -> impl Strategy<Value = Vec<Point>> {
    prop::collection::vec((0u64..=1 << 53, 0u64..=1 << 53), 1..=max).prop_map(|v| {
        v.into_iter()
            .map(|(a, b)| {
                pt(
                    a as f64 / (1u64 << 53) as f64,
                    b as f64 / (1u64 << 53) as f64,
                )
            })
            .collect()
    })
}

/// Points on the grid `{0, 1/k, ..., 1}^2` for `k` in 1..=8: exact collinearity everywhere,
/// duplicates, edges and corners.
pub fn coarse_grid(max: usize) -> impl Strategy<Value = Vec<Point>> {
    (1u32..=8).prop_flat_map(move |k| {
        prop::collection::vec((0..=k, 0..=k), 1..=max).prop_map(move |v| {
            v.into_iter()
                .map(|(a, b)| pt(a as f64 / k as f64, b as f64 / k as f64))
                .collect()
        })
    })
}

/// A few distinct points, each repeated several times.
pub fn duplicates(max: usize) -> impl Strategy<Value = Vec<Point>> {
    (
        prop::collection::vec((0u32..=16, 0u32..=16), 1..=3),
        prop::collection::vec(0usize..3, 1..=max),
    )
        .prop_map(|(base, picks)| {
            picks
                .into_iter()
                .map(|i| {
                    let (a, b) = base[i % base.len()];
                    pt(a as f64 / 16.0, b as f64 / 16.0)
                })
                .collect()
        })
}

/// Points on the boundary of the square, corners included.
pub fn boundary(max: usize) -> impl Strategy<Value = Vec<Point>> {
    prop::collection::vec(
        (0u8..4, prop_oneof![Just(0.0), Just(1.0), 0.0..=1.0f64]),
        1..=max,
    )
    .prop_map(|v| {
        v.into_iter()
            .map(|(edge, t)| match edge {
                0 => pt(t, 0.0),
                1 => pt(1.0, t),
                2 => pt(t, 1.0),
                _ => pt(0.0, t),
            })
            .collect()
    })
}

/// All points on one line: the diagonal, the anti-diagonal, `x = 1/2`, `y = x/2 + 1/4`, with
/// coordinates on a dyadic grid so that the points are exactly on it.
pub fn collinear(max: usize) -> impl Strategy<Value = Vec<Point>> {
    (0u8..4, prop::collection::vec(0u32..=64, 1..=max)).prop_map(|(line, ts)| {
        ts.into_iter()
            .map(|t| {
                let s = t as f64 / 64.0;
                match line {
                    0 => pt(s, s),
                    1 => pt(s, 1.0 - s),
                    2 => pt(0.5, s),
                    _ => pt(s, s / 2.0 + 0.25),
                }
            })
            .collect()
    })
}

/// Points in a few vertical columns: many share their x coordinate.
pub fn shared_x(max: usize) -> impl Strategy<Value = Vec<Point>> {
    (
        prop::collection::vec(0.0..=1.0f64, 1..=3),
        prop::collection::vec((0usize..3, 0.0..=1.0f64), 1..=max),
    )
        .prop_map(|(xs, v)| {
            v.into_iter()
                .map(|(i, y)| pt(xs[i % xs.len()], y))
                .collect()
        })
}

/// Arbitrary binary64 values in [0, 1], tiny and non-dyadic ones included.
pub fn any_f64_points(max: usize) -> impl Strategy<Value = Vec<Point>> {
    let coord = prop_oneof![
        0.0..=1.0f64,
        Just(0.0),
        Just(1.0),
        Just(0.5),
        (1u32..60).prop_map(|e| 2f64.powi(-(e as i32))),
        // Below the kernel's well-scaled threshold (2^-300) and subnormal: the exact paths.
        (1u64..1000).prop_map(f64::from_bits),
        Just(1e-305),
        Just(3e-301),
    ];
    prop::collection::vec((coord.clone(), coord), 1..=max)
        .prop_map(|v| v.into_iter().map(|(x, y)| pt(x, y)).collect())
}

/// A mixture: grid points plus some of everything above.
pub fn mixed(max: usize) -> impl Strategy<Value = Vec<Point>> {
    (
        coarse_grid(max / 2 + 1),
        boundary(max / 4 + 1),
        collinear(max / 4 + 1),
    )
        .prop_map(|(mut a, b, c)| {
            a.extend(b);
            a.extend(c);
            a
        })
}

/// Any of the families above.
pub fn any_family(max: usize) -> impl Strategy<Value = Vec<Point>> {
    prop_oneof![
        any_f64_points(max),
        mixed(max),
        uniform(max),
        coarse_grid(max),
        duplicates(max),
        boundary(max),
        collinear(max),
        shared_x(max),
    ]
}

/// The README's Rust example, run as a doctest.
#[doc = include_str!("../../README.md")]
pub mod readme {}

/// Declares one property test per shared generator family (random, coarse dyadic grid,
/// duplicates, edges and corners, collinear, shared x, two families mixed), each with `cases`
/// cases and each calling `check(&points)`, a `fn(&[Point]) -> Result<(), TestCaseError>`:
/// every engine's agreement test runs the same table.
#[macro_export]
macro_rules! family_proptests {
    ($cases:expr, $check:ident) => {
        proptest::proptest! {
            #![proptest_config(proptest::prelude::ProptestConfig::with_cases($cases))]

            #[test]
            fn random_points(points in $crate::uniform(24)) { $check(&points)?; }

            #[test]
            fn coarse_dyadic_grid(points in $crate::coarse_grid(24)) { $check(&points)?; }

            #[test]
            fn many_duplicates(points in $crate::duplicates(16)) { $check(&points)?; }

            #[test]
            fn edges_and_corners(points in $crate::boundary(16)) { $check(&points)?; }

            #[test]
            fn all_collinear(points in $crate::collinear(16)) { $check(&points)?; }

            #[test]
            fn sharing_x(points in $crate::shared_x(16)) { $check(&points)?; }

            #[test]
            fn mixed_families(a in $crate::any_family(10), b in $crate::any_family(10)) {
                let mut points = a;
                points.extend(b);
                $check(&points)?;
            }
        }
    };
}
