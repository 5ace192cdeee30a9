//! The depth-first branch and bound over the cells of both families.
//!
//! One stack of cells (both families), each cell with its undecided points in one arena
//! ([`Soa`]) in stack order: a popped cell's points are the top of the live part of the arena,
//! its children are classified into the space above and moved down, so memory is
//! `O(depth * N)` and no cell allocates (the arena only grows, to its high-water mark). The child of higher bound is visited first (pushed last).
//!
//! For a cell `C` with `below` the weight proven strictly below its lowest line `(u0, v0)` and
//! `und` the weight of its undecided points, every line `L` of `C` has
//! `d(L) <= UB(C) = max(A(u1, v1) - below/N, (below + und)/N - A(u0, v0))`
//! (crate doc); [`upper_bound`] is a proven f64 upper bound of it. A cell is dropped when that
//! bound is strictly below `best_lo`, a proven lower bound of the best exact `d` found.

use crate::cell::{Cell, Half};
use crate::classify::{Soa, keep_not_above, keep_not_below};
use crate::leaf::Leaf;
use edge_core::discrepancy::{d_enclosure, d_enclosure_from_area};
use edge_core::{BestLine, Candidate, CandidateKind, SideCounts, count_left};
use geom_predicates::area_uv::area_below_uv_enclosure;
use geom_predicates::exact::U;
use geom_predicates::{Enclosure, Point};
use std::time::Instant;

/// How the search runs. The default is the exact engine.
#[derive(Clone, Debug)]
pub struct Options {
    /// Drop cells whose bound is below the best value (`false`: refine every cell to leaves,
    /// the check that the pruning rule, not luck, gives the answer).
    pub prune: bool,
    /// A cell with at most this many undecided distinct points is a leaf.
    pub leaf_size: usize,
    /// A cell whose undecided set did not shrink over this many splits in a row is a leaf.
    pub stall_splits: u8,
    /// Stop at this instant with a certified interval instead of the exact value.
    pub deadline: Option<Instant>,
    /// Stop once the proven upper bound is within this of the best value found.
    pub gap: Option<f64>,
}

impl Default for Options {
    fn default() -> Options {
        Options {
            prune: true,
            leaf_size: 4,
            stall_splits: 4,
            deadline: None,
            gap: None,
        }
    }
}

/// What the search did.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct BoundStats {
    /// Cells popped from the stack (split, dropped or made leaves).
    pub cells: u64,
    /// Point-against-line classifications.
    pub classifications: u64,
    /// Leaf cells evaluated.
    pub leaves: u64,
    /// Lines visited at leaves (before the membership test).
    pub leaf_lines: u64,
    /// Lines in their cell whose value was compared with the best.
    pub offered: u64,
    /// Exact (big rational) evaluations of `d`.
    pub exact_evaluations: u64,
}

/// The running best line and its proven f64 lower bound.
#[derive(Debug)]
pub struct Tracker {
    n: usize,
    /// The exact maximum so far.
    pub best: BestLine,
    /// A proven lower bound of the best exact `d` so far (the lower end of its enclosure).
    pub best_lo: f64,
    /// Counters.
    pub stats: BoundStats,
}

impl Tracker {
    /// A tracker for `n` points.
    pub fn new(n: usize) -> Tracker {
        Tracker {
            n,
            best: BestLine::new(n),
            best_lo: f64::NEG_INFINITY,
            stats: BoundStats::default(),
        }
    }

    /// Offers a line with its counts on the left of `through[0] -> through[1]`. Lines whose
    /// proven upper bound is strictly below `best_lo` cannot be the maximum and are skipped.
    pub fn offer(&mut self, through: [Point; 2], counts: SideCounts, kind: CandidateKind) {
        let e = d_enclosure(through[0], through[1], counts, self.n);
        self.offer_enclosed(through, counts, kind, e);
    }

    /// [`offer`](Self::offer) with a proven enclosure of the line's area on the counted side,
    /// from which a proven enclosure of its `d` follows (`d` is 1-Lipschitz in the area).
    pub fn offer_with_area(
        &mut self,
        through: [Point; 2],
        counts: SideCounts,
        kind: CandidateKind,
        area: Enclosure,
    ) {
        let e = d_enclosure_from_area(area, counts, self.n);
        self.offer_enclosed(through, counts, kind, e);
    }

    fn offer_enclosed(
        &mut self,
        through: [Point; 2],
        counts: SideCounts,
        kind: CandidateKind,
        e: Enclosure,
    ) {
        self.stats.offered += 1;
        if e.hi < self.best_lo {
            return;
        }
        self.best.offer(Candidate {
            through,
            counts,
            kind,
        });
        if e.lo > self.best_lo {
            self.best_lo = e.lo;
        }
    }
}

/// One cell on the stack: its points are `arena[off..off + len]`.
#[derive(Clone, Copy, Debug)]
struct Frame {
    cell: Cell,
    off: usize,
    len: usize,
    below: u64,
    und: u64,
    ub: f64,
    stall: u8,
}

/// A proven f64 upper bound of `UB(C)`: the area enclosures are outward, `k / N` is within `u`
/// of its value (both integers are exact in f64 below 2^53), each subtraction adds at most `2u`
/// (operands at most 2), and the final `+ 8u` covers these and its own rounding.
pub fn upper_bound(cell: &Cell, below: u64, und: u64, nf: f64) -> f64 {
    let a_hi = area_below_uv_enclosure(cell.u[1], cell.v[1]).hi;
    let a_lo = area_below_uv_enclosure(cell.u[0], cell.v[0]).lo;
    let b = below as f64 / nf;
    let c = (below + und) as f64 / nf;
    (a_hi - b).max(c - a_lo) + 8.0 * U
}

/// The search state.
pub struct Search<'a> {
    opts: &'a Options,
    nf: f64,
    arena: Soa,
    stack: Vec<Frame>,
    leaf: Leaf,
    /// The best line and counters.
    pub tracker: Tracker,
}

impl<'a> Search<'a> {
    /// A search over `distinct` points (with multiplicities summing to `n`), both roots pushed.
    /// The six lines through two corners are offered at once (counted over `all`).
    pub fn new(
        distinct: &[(Point, u32)],
        all: &[Point],
        roots: &[Cell],
        opts: &'a Options,
    ) -> Search<'a> {
        let n = all.len();
        let mut s = Search {
            opts,
            nf: n as f64,
            arena: Soa::default(),
            stack: Vec::new(),
            leaf: Leaf::default(),
            tracker: Tracker::new(n),
        };
        let c = Point::CORNERS;
        for (i, j) in [(0, 1), (1, 2), (2, 3), (3, 0), (0, 2), (1, 3)] {
            let (a, b) = (c[i], c[j]);
            s.tracker
                .offer([a, b], count_left(all, a, b), CandidateKind::CornerPair);
        }
        // Roots in reverse, so that the first is searched first.
        for &cell in roots.iter().rev() {
            if cell.is_clipped() {
                continue;
            }
            let off = s.arena.len();
            for &(p, w) in distinct {
                let q = cell.family.frame(p);
                s.arena.push(q.x(), q.y(), w);
            }
            let und = n as u64;
            s.stack.push(Frame {
                cell,
                off,
                len: distinct.len(),
                below: 0,
                und,
                ub: upper_bound(&cell, 0, und, s.nf),
                stall: 0,
            });
        }
        s
    }

    /// The largest proven upper bound over the cells not yet finished (`-inf` when none).
    pub fn open_bound(&self) -> f64 {
        self.stack
            .iter()
            .map(|f| f.ub)
            .fold(f64::NEG_INFINITY, f64::max)
    }

    /// Runs until the stack is empty (returns `true`) or a stop rule fires (`false`).
    pub fn run(&mut self) -> bool {
        let mut since_check = 0u32;
        while let Some(f) = self.stack.pop() {
            since_check += 1;
            if since_check >= 256 {
                since_check = 0;
                if self.should_stop(&f) {
                    self.stack.push(f);
                    return false;
                }
            }
            self.tracker.stats.cells += 1;
            self.step(f);
        }
        true
    }

    fn should_stop(&self, top: &Frame) -> bool {
        if let Some(d) = self.opts.deadline
            && Instant::now() >= d
        {
            return true;
        }
        if let Some(g) = self.opts.gap {
            let open = self.open_bound().max(top.ub);
            // best_lo is a lower bound of the best: the real gap is at most this.
            return open - self.tracker.best_lo <= g;
        }
        false
    }

    fn step(&mut self, f: Frame) {
        let opts = self.opts;
        if opts.prune && f.ub < self.tracker.best_lo {
            return;
        }
        let axis = f.cell.split_axis();
        let (Some(along_u), false) = (
            axis,
            f.len <= opts.leaf_size || f.stall >= opts.stall_splits,
        ) else {
            self.tracker.stats.leaves += 1;
            let (o, k) = (f.off, f.len);
            self.leaf.evaluate(
                &f.cell,
                &self.arena.xs[o..o + k],
                &self.arena.ys[o..o + k],
                &self.arena.ws[o..o + k],
                f.below,
                &mut self.tracker,
            );
            return;
        };
        let lo = f.cell.half(along_u, Half::Low);
        let hi = f.cell.half(along_u, Half::High);
        let (o, k) = (f.off, f.len);
        if self.arena.len() < o + 3 * k {
            self.arena.resize(o + 3 * k);
        }
        let (a, s) = lo.high_line();
        let (k_lo, above_w) = keep_not_above(&mut self.arena, o, k, o + k, a, s);
        let (a, s) = hi.low_line();
        let (k_hi, below_w) = keep_not_below(&mut self.arena, o, k, o + k + k_lo, a, s);
        self.tracker.stats.classifications += 2 * k as u64;
        let child = |cell: Cell, len: usize, below: u64, und: u64| Frame {
            cell,
            off: 0,
            len,
            below,
            und,
            ub: upper_bound(&cell, below, und, self.nf),
            stall: if len == k { f.stall + 1 } else { 0 },
        };
        let c_lo = child(lo, k_lo, f.below, f.und - above_w);
        let c_hi = child(hi, k_hi, f.below + below_w, f.und - below_w);
        let src_lo = o + k;
        let src_hi = o + k + k_lo;
        let keep =
            |c: &Frame| !(c.cell.is_clipped() || (opts.prune && c.ub < self.tracker.best_lo));
        let mut kids: Vec<(Frame, usize)> = Vec::with_capacity(2);
        for (c, src) in [(c_lo, src_lo), (c_hi, src_hi)] {
            if keep(&c) {
                kids.push((c, src));
            }
        }
        // Lower bound first (pushed first, popped last); ties: the lower half first, so the
        // upper half is searched first, a fixed rule.
        if kids.len() == 2 && kids[0].0.ub > kids[1].0.ub {
            kids.swap(0, 1);
        }
        let mut top = o;
        for (mut c, src) in kids {
            self.arena.copy_within(src, c.len, top);
            c.off = top;
            top += c.len;
            self.stack.push(c);
        }
    }
}
