//! When pruning does not pay: the search's work measured against the sweep's, and the probe
//! that sees it coming before the search starts.
//!
//! # The cost model
//! Work is counted in point classifications (about 1.4 ns each): a candidate line visited by a
//! radial sweep, the sweep's or a leaf's, costs [`LINE`] of them (about 67 ns: the sweep of
//! 1024 points visits `1024 * 1033` lines in 0.07 s), a cell popped [`CELL`] (its two
//! children's bounds, areas and stack traffic: fitted on 256 Halton and jittered points, whose
//! searches pop about 11,000 cells in 3 to 4 ms with 257,000 classifications and 7,000 to
//! 16,000 leaf lines; 2-core Intel Xeon @ 2.60 GHz). So the sweep of `m` distinct points costs
//! [`sweep_cost`]`(m) = LINE * m * (m + 9)` (each pivot turns through the other points, the
//! four corners, up to four chord ends and its vertical), and a leaf of `k` points
//! [`leaf_cost`]`(k) = LINE * k * (k + 9)`. The model is within about a factor of two of the
//! time on generic sets; collinear points slow a leaf and the sweep alike (exact re-sorting).
//!
//! # The rule
//! The search gives up for the sweep once its own work (cells, classifications, the lines of
//! its leaves) passes `(1/6 + f)` sweeps, with `f` the share of its tasks finished ([`gives_up`],
//! past [`budget`]`(m)`, a sixth of the sweep's cost), and before a leaf that alone would cost
//! more than the sweep. The allowance grows with the progress, since the hardest tasks run
//! first; a search that finishes has spent at most about 1.17 sweeps, one that gives up costs
//! about 1.2 sweeps (the model is a model: 1.1 to 1.35 measured on the records' sets). The
//! price is on inputs whose whole search costs between a sixth of a sweep and one and that
//! finish no task early (the 4096-point record: 0.73 sweeps to finish, about 1.3 now). On the
//! benchmark patterns from `N = 256` on a whole search costs under two thirds of a sweep and
//! finishes tasks steadily, so the rule does not fire there.

//! # The probe
//! On points on a few lines the first leaf the depth-first order reaches already holds most of
//! the points. [`first_leaf`] finds it without searching: from a root, it follows the child the
//! search would visit first (the higher bound, the upper half on ties; no cell dropped, so it
//! depends on the points and the leaf rules only, not on a lower bound, a deadline or the
//! threads) down to a leaf, for a few classifications per point. When that leaf alone would
//! pass a sixth of the sweep the search gives up before it starts, and, since the probe is the same in
//! every shard, every shard of such an input gives up alike and sweeps only its share of the
//! pivots (`primal_sweep::sweep_part`): the shards' sweeps add up to one sweep, and their
//! merge is the whole sweep's result. Shards never give up otherwise (their budgets would
//! differ), and finish their part of the search.

use crate::cell::Cell;
use crate::classify::Soa;
use crate::search::{Frame, Options};

/// A candidate line visited by a radial sweep, in classifications (module doc).
pub const LINE: u64 = 48;

/// A cell popped, in classifications (module doc).
pub const CELL: u64 = 70;

/// The search may give up once its work passes this fraction (its inverse) of the sweep's.
pub const BUDGET_SHARE: u64 = 6;

/// The sweep's work on `m` distinct points (module doc).
pub fn sweep_cost(m: u64) -> u64 {
    LINE.saturating_mul(m).saturating_mul(m + 9)
}

/// A leaf's work on `k` points (module doc).
pub fn leaf_cost(k: u64) -> u64 {
    LINE.saturating_mul(k).saturating_mul(k + 9)
}

/// The work after which a search of `m` distinct points may give up for the sweep
/// ([`gives_up`]): a sixth of the sweep's, and at least a sweep of 64 points' (below that
/// either is a fraction of a millisecond). The probe compares its leaf with the sixth alone
/// ([`probe_gives_up`]).
pub fn budget(m: u64) -> u64 {
    (sweep_cost(m) / BUDGET_SHARE).max(sweep_cost(64))
}

/// Whether a search that has done `work` (past its [`budget`]) gives up, with `sweep` the
/// sweep's cost and `done` of `total` task weight finished (`f = done / total`): when its
/// work passes `(1/6 + f)` sweeps, and in any case a whole sweep. A projection of the total by
/// `work / f` gives up far too often: `f` lags the work, the hardest tasks running first.
pub fn gives_up(work: u64, sweep: u64, done: u64, total: u64) -> bool {
    let lhs = u128::from(work) * u128::from(total) * u128::from(BUDGET_SHARE);
    let rhs = u128::from(sweep) * (u128::from(total) + u128::from(BUDGET_SHARE) * u128::from(done));
    work > sweep || lhs > rhs
}

/// Whether a first leaf of `k0` points, for `m` distinct points, makes the search give up
/// before it starts: its cost alone passes a sixth of the sweep's (it holds about 41% of the
/// points or more).
pub fn probe_gives_up(k0: u64, m: u64) -> bool {
    leaf_cost(k0) > sweep_cost(m) / BUDGET_SHARE
}

/// The number of undecided points of the first leaf that the depth-first search reaches from
/// the cell `cell` with undecided `points`, weight `below` strictly below it and undecided
/// weight `und`, for `n` points in all, with no cell dropped (module doc); adds the
/// classifications it makes to `classifications`. 0 when every path is clipped.
pub fn first_leaf(
    cell: Cell,
    points: &Soa,
    (below, und): (u64, u64),
    n: usize,
    opts: &Options,
    classifications: &mut u64,
) -> usize {
    let nf = n as f64;
    let mut arena = points.clone();
    let mut f = Frame::new(cell, (0, points.len()), (below, und), 0, nf);
    loop {
        let splits = f.len > opts.leaf_size && f.stall < opts.stall_splits;
        let Some(along_u) = f.cell.split_axis().filter(|_| splits) else {
            return f.len;
        };
        let [lo, hi] = f.halve(&mut arena, along_u, nf);
        *classifications += 2 * f.len as u64;
        // The search pushes the child of lower bound first, the lower half on ties, and pops
        // the other first.
        let next = if !hi.cell.is_clipped() && (lo.cell.is_clipped() || hi.ub >= lo.ub) {
            hi
        } else if !lo.cell.is_clipped() {
            lo
        } else {
            return 0;
        };
        arena.copy_within(next.off, next.len, 0);
        f = Frame { off: 0, ..next };
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cell::Family;
    use geom_predicates::Point;

    fn probe(points: &[Point]) -> usize {
        let set = primal_sweep::Multiset::new(points);
        let soa = Soa::from_points(
            crate::classify::Kernel::configured(),
            set.distinct().iter().map(|&(p, w)| (p.x(), p.y(), w)),
        );
        let mut cls = 0;
        let root = Cell::root(Family::Shallow);
        first_leaf(
            root,
            &soa,
            (0, points.len() as u64),
            points.len(),
            &Options::default(),
            &mut cls,
        )
    }

    #[test]
    fn the_probe_finds_the_line_that_holds_the_points() {
        let p = |x: f64, y: f64| Point::new(x, y).unwrap();
        // 200 points on y = x / 4 + 1/3 (rounded): one leaf holds them all.
        let line: Vec<Point> = (0..200)
            .map(|i| {
                let x = f64::from(i) / 199.0;
                p(x, x / 4.0 + 1.0 / 3.0)
            })
            .collect();
        assert!(probe(&line) >= 150, "{}", probe(&line));
        assert!(probe_gives_up(probe(&line) as u64, 200));
        // Uniform points: a small leaf.
        let uniform = sampling_patterns::uniform(2000, 3);
        assert!(probe(&uniform) <= 16, "{}", probe(&uniform));
        assert!(!probe_gives_up(probe(&uniform) as u64, 2000));
    }

    #[test]
    fn the_budget_is_a_sixth_of_a_sweep() {
        assert_eq!(budget(1000), sweep_cost(1000) / 6);
        assert_eq!(budget(3), sweep_cost(64));
        assert_eq!(leaf_cost(1000), sweep_cost(1000));
    }
}
