//! Property tests: the arrangement stays valid after every insertion on degenerate point sets,
//! its levels are the counts of points above, and its discrepancy equals exactly both primal
//! engines (`primal_sweep::naive`, the brute force, and `primal_sweep::sweep`).

use dual_arrangement::{Arrangement, ArrangementBuilder, Options, VertexKind, edge_discrepancy};
use edisc_tests::{any_family, boundary, coarse_grid, collinear, duplicates, shared_x, uniform};
use geom_predicates::{Orientation, Point, orient};
use proptest::prelude::*;

/// Inserts the points one at a time, validating after each insertion, and checks that the
/// result has the counts of a one-shot build.
fn incremental(points: &[Point]) -> Result<Arrangement, TestCaseError> {
    let mut builder = ArrangementBuilder::new();
    let mut arr = builder.clone().freeze();
    for (i, &p) in points.iter().enumerate() {
        builder.insert(p);
        arr = builder.clone().freeze();
        if let Err(e) = arr.validate() {
            return Err(TestCaseError::fail(format!(
                "after inserting {i} ({p:?}) of {points:?}: {e}"
            )));
        }
    }
    let built = Arrangement::build(points, &Options::default()).unwrap();
    built
        .validate()
        .map_err(|e| TestCaseError::fail(e.to_string()))?;
    prop_assert_eq!(built.counts(), arr.counts());
    Ok(arr)
}

/// At every finite vertex, the least and greatest face levels around it are the numbers of
/// points strictly above its primal line and above or on it, counted directly.
fn levels_are_counts(arr: &Arrangement, points: &[Point]) -> Result<(), TestCaseError> {
    for v in arr.vertices() {
        prop_assert_eq!(arr.vertex_kind(v), VertexKind::Finite);
        let [a, b] = arr.primal_line(v).unwrap();
        prop_assert!(a.x() < b.x());
        let above = points
            .iter()
            .filter(|&&p| orient(a, b, p) == Orientation::CounterClockwise)
            .count();
        let on = points
            .iter()
            .filter(|&&p| orient(a, b, p) == Orientation::Collinear)
            .count();
        let c = arr.vertex_counts(v).unwrap();
        prop_assert_eq!((c.open, c.closed), (above, above + on), "vertex {:?}", v);
    }
    Ok(())
}

fn check(points: &[Point]) -> Result<(), TestCaseError> {
    let arr = incremental(points)?;
    levels_are_counts(&arr, points)?;
    let expected = primal_sweep::naive(points).unwrap().certificate.value;
    let dual = edge_discrepancy(points).unwrap();
    prop_assert_eq!(
        &dual.certificate.value,
        &expected,
        "naive, points {:?}",
        points
    );
    let sweep = primal_sweep::sweep(points).unwrap();
    prop_assert_eq!(
        &dual.certificate.value,
        &sweep.certificate.value,
        "sweep, points {:?}",
        points
    );
    prop_assert_eq!(
        &arr.edge_discrepancy().unwrap().certificate.value,
        &expected
    );
    // The certificate re-checks from scratch.
    let cert = &dual.certificate;
    let re = edge_core::line_discrepancy(points, cert.through[0], cert.through[1]).unwrap();
    prop_assert_eq!(&re.value, &cert.value);
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(96))]

    #[test]
    fn coarse_grid_points(points in coarse_grid(16)) {
        check(&points)?;
    }

    #[test]
    fn many_duplicates(points in duplicates(16)) {
        check(&points)?;
    }

    #[test]
    fn points_on_sides_and_corners(points in boundary(14)) {
        check(&points)?;
    }

    #[test]
    fn all_points_collinear(points in collinear(14)) {
        check(&points)?;
    }

    #[test]
    fn points_sharing_x(points in shared_x(14)) {
        check(&points)?;
    }

    #[test]
    fn uniform_points(points in uniform(14)) {
        check(&points)?;
    }

    #[test]
    fn any_family_of_points(points in any_family(18)) {
        check(&points)?;
    }

    #[test]
    fn larger_sets_against_the_sweep(points in prop_oneof![coarse_grid(80), shared_x(80), collinear(80), any_family(80)]) {
        let arr = Arrangement::build(&points, &Options::default()).unwrap();
        arr.validate().map_err(|e| TestCaseError::fail(format!("{e} for {points:?}")))?;
        levels_are_counts(&arr, &points)?;
        let sweep = primal_sweep::sweep(&points).unwrap();
        prop_assert_eq!(arr.edge_discrepancy().unwrap().certificate.value, sweep.certificate.value);
    }

    #[test]
    fn insertion_order_does_not_change_counts_or_value(points in any_family(14), seed in any::<u64>()) {
        let mut shuffled = points.clone();
        // Fisher-Yates with a splitmix64 stream.
        let mut s = seed;
        for i in (1..shuffled.len()).rev() {
            s = s.wrapping_add(0x9e37_79b9_7f4a_7c15);
            let mut z = s;
            z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
            z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
            z ^= z >> 31;
            shuffled.swap(i, (z % (i as u64 + 1)) as usize);
        }
        let a = Arrangement::build(&points, &Options::default()).unwrap();
        let b = Arrangement::build(&shuffled, &Options::default()).unwrap();
        b.validate().map_err(|e| TestCaseError::fail(e.to_string()))?;
        prop_assert_eq!(a.counts(), b.counts());
        prop_assert_eq!(a.edge_discrepancy().unwrap().certificate.value, b.edge_discrepancy().unwrap().certificate.value);
    }
}
