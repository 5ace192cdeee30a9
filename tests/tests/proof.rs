//! Proofs of maximality (`line_bound::proof`, replayed by `edge_verify::proof`): every proof
//! the engine writes replays in the independent verifier, and the replay refuses proofs that
//! do not prove the value (a leaf turned into a dropped cell above the value, a missing cell,
//! a too-small value, another point set), naming what failed.

use edge_core::Certificate;
use edge_verify::proof::{ProofError, verify_proof};
use edisc_tests::hard_cases::hard_cases;
use geom_predicates::Point;
use line_bound::proof::{Node, Proof};
use line_bound::{Options, bound_with};
use num_rational::BigRational;
use proptest::prelude::*;

fn prove(points: &[Point]) -> (Certificate, Proof) {
    let o = bound_with(
        points,
        &Options {
            proof: true,
            ..Options::default()
        },
    )
    .unwrap();
    (
        o.result.certificate,
        *o.proof.expect("a finished search has a proof"),
    )
}

fn replay(points: &[Point], proof: &Proof) -> Result<(), ProofError> {
    verify_proof(points, &proof.value, &proof.to_bytes()).map(|_| ())
}

fn check(points: &[Point]) -> Result<(), TestCaseError> {
    let want = primal_sweep::naive(points).unwrap().certificate.value;
    let (cert, proof) = prove(points);
    prop_assert_eq!(&cert.value, &want);
    prop_assert_eq!(&proof.value, &want);
    let r = replay(points, &proof);
    prop_assert!(r.is_ok(), "{:?} on {:?}", r, points);
    Ok(())
}

edisc_tests::family_proptests!(100, check);

#[test]
fn every_hard_case_proof_replays() {
    let mut failures = Vec::new();
    for case in hard_cases() {
        let (cert, proof) = prove(&case.points);
        if let Err(e) = edge_verify::verify(&case.points, &cert) {
            failures.push(format!("{}: certificate: {e:?}", case.name));
        }
        if let Err(e) = replay(&case.points, &proof) {
            failures.push(format!("{}: {e}", case.name));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

fn small_set() -> Vec<Point> {
    sampling_patterns::uniform(40, 7)
}

fn positions(proof: &Proof, node: Node) -> Vec<(usize, usize)> {
    (0..2)
        .flat_map(|f| {
            proof.trees[f]
                .iter()
                .enumerate()
                .filter(move |(_, n)| **n == node)
                .map(move |(k, _)| (f, k))
        })
        .collect()
}

#[test]
fn a_dropped_cell_made_a_leaf_still_replays() {
    let pts = small_set();
    let (_, proof) = prove(&pts);
    let dropped = positions(&proof, Node::Dropped);
    assert!(dropped.len() > 10);
    for &(f, k) in dropped.iter().step_by(dropped.len() / 10) {
        let mut p = proof.clone();
        p.trees[f][k] = Node::Leaf;
        assert_eq!(replay(&pts, &p), Ok(()), "cell {k} of tree {f}");
    }
}

#[test]
fn a_leaf_made_a_dropped_cell_above_the_value_is_refused() {
    let pts = small_set();
    let (_, proof) = prove(&pts);
    let leaves = positions(&proof, Node::Leaf);
    let mut refused = 0;
    for &(f, k) in &leaves {
        let mut p = proof.clone();
        p.trees[f][k] = Node::Dropped;
        match replay(&pts, &p) {
            Ok(()) => {}
            Err(ProofError::DroppedAboveValue { cell, bound }) => {
                assert_eq!(cell.index, k as u64);
                assert!(*bound > proof.value);
                refused += 1;
            }
            Err(e) => panic!("cell {k}: unexpected {e}"),
        }
    }
    // The leaf holding the worst line has a bound above the value (it holds lines of value D
    // and its corner lines are not all of them).
    assert!(refused >= 1, "no leaf's bound exceeds the value");
}

#[test]
fn a_missing_cell_is_refused() {
    let pts = small_set();
    let (_, proof) = prove(&pts);
    let mut p = proof.clone();
    p.trees[1].pop();
    let e = replay(&pts, &p).unwrap_err();
    assert!(matches!(e, ProofError::Incomplete(_)), "{e}");
    assert!(e.to_string().contains("do not cover"), "{e}");
    // A cell taken out of the middle shifts the rest: refused, for one reason or another.
    let mut p = proof.clone();
    let mid = p.trees[0].len() / 2;
    p.trees[0].remove(mid);
    assert!(replay(&pts, &p).is_err());
    // A code after a complete tree.
    let mut p = proof.clone();
    p.trees[0].push(Node::Leaf);
    assert!(matches!(replay(&pts, &p), Err(ProofError::Trailing(_))));
}

#[test]
fn a_proof_of_a_smaller_value_is_refused() {
    let pts = small_set();
    let (cert, mut proof) = prove(&pts);
    proof.value = &cert.value - BigRational::new(1.into(), 1_000_000.into());
    let e = replay(&pts, &proof).unwrap_err();
    assert!(
        matches!(
            e,
            ProofError::LineAboveValue { .. } | ProofError::DroppedAboveValue { .. }
        ),
        "{e}"
    );
}

#[test]
fn a_proof_for_other_points_or_another_value_is_refused() {
    let pts = small_set();
    let (_, proof) = prove(&pts);
    let mut other = pts.clone();
    other[3] = Point::new(other[3].x(), 0.5).unwrap();
    assert_eq!(replay(&other, &proof), Err(ProofError::PointsHash));
    assert!(matches!(
        replay(&pts[1..], &proof),
        Err(ProofError::PointCount { .. })
    ));
    let wrong = BigRational::new(1.into(), 3.into());
    let e = verify_proof(&pts, &wrong, &proof.to_bytes()).unwrap_err();
    assert!(matches!(e, ProofError::Value { .. }), "{e}");
    // The same multiset in another order is the same point set.
    let mut shuffled = pts.clone();
    shuffled.reverse();
    assert_eq!(replay(&shuffled, &proof), Ok(()));
}

#[test]
fn threads_change_the_tree_but_every_proof_replays() {
    let pts = sampling_patterns::uniform(3000, 11);
    for threads in [1, 2] {
        let o = bound_with(
            &pts,
            &Options {
                proof: true,
                threads,
                ..Options::default()
            },
        )
        .unwrap();
        let proof = o.proof.unwrap();
        assert_eq!(replay(&pts, &proof), Ok(()), "{threads} threads");
    }
}

#[test]
fn a_proof_catches_a_wrong_lower_bound() {
    // A lower bound above D drops cells that hold the worst line: the search then reports a
    // smaller value, and its own proof does not replay.
    let pts = small_set();
    let (cert, _) = prove(&pts);
    // The outcome of such a run says it missed its bound and carries no proof; the search
    // underneath still records the tree, and that tree is what must not replay.
    let too_high = &cert.value * BigRational::new(3.into(), 2.into());
    let opts = Options {
        proof: true,
        lower_bound: Some(too_high),
        ..Options::default()
    };
    let o = bound_with(&pts, &opts).unwrap();
    assert!(o.below_lower_bound && o.proof.is_none() && o.upper.is_some());
    let set = primal_sweep::Multiset::new(&pts);
    let roots = line_bound::cell::Family::BOTH.map(line_bound::cell::Cell::root);
    let raw = line_bound::search::search(set.distinct(), &pts, &roots, &opts).unwrap();
    assert!(raw.certificate.value < cert.value);
    let proof = raw.proof.unwrap();
    assert!(matches!(
        replay(&pts, &proof),
        Err(ProofError::DroppedAboveValue { .. } | ProofError::LineAboveValue { .. })
    ));
}

#[test]
fn a_proof_of_one_leaf_per_root_replays_as_a_sweep_within_its_budget() {
    // The proof a search that gave up writes: each root one leaf, checked by a radial sweep
    // about every point, O(k^2 log k); a budget below that is refused before the leaf's work.
    use edge_verify::proof::{leaf_work, verify_proof_within};
    let pts = sampling_patterns::uniform(2000, 3);
    let d = primal_sweep::sweep(&pts).unwrap().certificate.value;
    let one_leaf = |value: BigRational| Proof {
        n: pts.len() as u64,
        points_sha256: line_bound::hash::points_sha256(&pts),
        value,
        trees: [vec![Node::Leaf], vec![Node::Leaf]],
    };
    let proof = one_leaf(d.clone());
    let stats = verify_proof(&pts, &d, &proof.to_bytes()).unwrap();
    assert_eq!(stats.leaf_work, 2 * leaf_work(2000));
    // A value below D does not replay: the leaf holds a line above it.
    let below = &d * BigRational::new(99.into(), 100.into());
    let e = verify_proof(&pts, &below, &one_leaf(below.clone()).to_bytes()).unwrap_err();
    assert!(matches!(e, ProofError::LineAboveValue { .. }), "{e}");
    match verify_proof_within(&pts, &d, &proof.to_bytes(), leaf_work(2000) - 1).unwrap_err() {
        ProofError::OverBudget { points, work, .. } => {
            assert_eq!(points, 2000);
            // The replay's total when refused: this leaf's work, plus the other root's when
            // the two roots' replays (on two threads) claimed theirs at the same time.
            assert!(
                work == leaf_work(2000) || work == 2 * leaf_work(2000),
                "{work}"
            );
        }
        e => panic!("not refused for its cost: {e}"),
    }
    // Such a proof of 120,000 points would take about an hour: the default budget refuses it
    // before its leaf's work (this test would not end otherwise).
    let many = sampling_patterns::uniform(120_000, 4);
    let forged = Proof {
        n: many.len() as u64,
        points_sha256: line_bound::hash::points_sha256(&many),
        value: BigRational::new(1.into(), 2.into()),
        trees: [vec![Node::Leaf], vec![Node::Leaf]],
    };
    let e = verify_proof(&many, &forged.value, &forged.to_bytes()).unwrap_err();
    assert!(
        matches!(
            e,
            ProofError::OverBudget {
                points: 120_000,
                ..
            }
        ),
        "{e}"
    );
}

#[test]
fn the_budget_is_the_leaf_work_an_honest_replay_reports() {
    use edge_verify::proof::{DEFAULT_MAX_LEAF_WORK, verify_proof_within};
    let pts = small_set();
    let (_, proof) = prove(&pts);
    let bytes = proof.to_bytes();
    let stats = verify_proof(&pts, &proof.value, &bytes).unwrap();
    assert!(stats.leaf_work > 0);
    // Exactly its own work passes; one point test less is refused.
    assert!(verify_proof_within(&pts, &proof.value, &bytes, stats.leaf_work).is_ok());
    let e = verify_proof_within(&pts, &proof.value, &bytes, stats.leaf_work - 1).unwrap_err();
    assert!(matches!(e, ProofError::OverBudget { .. }), "{e}");
    // Every hard case's honest proof stays below a thousandth of the default budget.
    for case in hard_cases() {
        let (_, proof) = prove(&case.points);
        let s = verify_proof(&case.points, &proof.value, &proof.to_bytes()).unwrap();
        assert!(
            s.leaf_work < DEFAULT_MAX_LEAF_WORK / 1000,
            "{}: leaf work {}",
            case.name,
            s.leaf_work
        );
    }
}
