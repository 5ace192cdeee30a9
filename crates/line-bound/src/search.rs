//! The depth-first branch and bound over the cells of both families, on one or many threads.
//!
//! One search keeps a stack of cells, each with its undecided points in one arena ([`Soa`])
//! in stack order: a popped cell's points are the top of the live part of the arena, its
//! children are classified into the space above and moved down, so memory is `O(depth * N)`
//! and no cell allocates (the arena only grows, to its high-water mark). The child of higher
//! bound is visited first (pushed last).
//!
//! For a cell `C` with `below` the weight proven strictly below its lowest line `(u0, v0)` and
//! `und` the weight of its undecided points, every line `L` of `C` has
//! `d(L) <= UB(C) = max(A(u1, v1) - below/N, (below + und)/N - A(u0, v0))`
//! (crate doc); [`upper_bound`] is a proven f64 upper bound of it. A cell is dropped when that
//! bound is strictly below `best_lo`, a proven lower bound of the best exact `d` found by any
//! thread ([`Shared`]).
//!
//! # Threads
//! A first search (one thread) descends to [`TASK_DEPTH`] halvings and hands out the cells it
//! reaches as [`Task`]s, each with a copy of its points; a rayon pool
//! ([`primal_sweep::threads::map_in_order`]) runs one search per task (work stealing), all
//! sharing the proven lower bound through an atomic. Each search keeps its own [`Tracker`];
//! they are merged at the end, in task order. Once every task has started, a search that sees
//! a worker waiting hands it the bottom cell of its stack (with at least [`LEND_POINTS`]
//! points, and a copy of them) by `rayon::join`, keeping the cell's bound in its own open bound
//! until the other search is merged back into it.
//!
//! # The canonical line
//! The value is the exact maximum whatever the order. The certificate is made independent of
//! the order (and so of the thread count) by the canonical choice among lines of equal value
//! that every engine makes: the least line by `edge_core::canonical::line_order`, an order of
//! lines as point sets, written canonically at the end. That this minimum is the same in every
//! run (and the sweep's) follows from the strict drop rules: a
//! cell is dropped only when its bound is *strictly* below a proven lower bound of the best
//! value, and a line is skipped only when its enclosure is strictly below it; a line of the
//! maximal value `D` has `d = D >= best_lo`, so neither rule ever removes it or a cell that
//! holds it. The leaves themselves are fixed by the halving rule and the points (not by the
//! bound), so every run offers exactly the same set of lines of value `D`, and keeps its minimum.
//! The work counters do depend on the order (how early good lines are found).

use crate::cell::{Cell, Family, Half};
use crate::classify::{Kernel, PAD, Soa, Table};
use crate::give_up;
use crate::hash::points_sha256;
use crate::leaf::Leaf;
use crate::proof::{Node, Proof, terminal_key, trees};
use edge_core::discrepancy::{d_enclosure, d_enclosure_from_area};
use edge_core::{Candidate, CandidateKind, Certificate, EngineError, Side, SideCounts, count_left};
use geom_predicates::area_uv::area_below_uv_enclosure;
use geom_predicates::exact::U;
use geom_predicates::filtered_max::FilteredMax;
use geom_predicates::{Enclosure, Point};
use primal_sweep::threads::map_in_order;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, AtomicU64, AtomicUsize, Ordering};
use std::time::{Duration, Instant};

/// The depth (halvings of both sides together) at which the first search hands out tasks:
/// at most `2^6 = 64` cells per family.
pub const TASK_DEPTH: u8 = 6;

/// A callback that sees the certified interval `[lower, upper]` of a running search (proven
/// f64 bounds of the best value found and of the value still open), a few times a second.
/// It is called from the worker threads, never with the search's locks held.
#[derive(Clone)]
pub struct ProgressFn(pub Arc<dyn Fn(f64, f64) + Send + Sync>);

impl std::fmt::Debug for ProgressFn {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("ProgressFn(..)")
    }
}

/// The fewest points of a cell a search hands to a waiting worker (the search module doc, "Threads").
pub const LEND_POINTS: usize = 64;

/// The cells a search pops before a passed deadline stops it, if it evaluates no leaf first
/// (a dive to a leaf is at most `2 * 44` halvings; see `Shared::stopped_from_outside`).
pub const FIRST_DIVE_CELLS: u64 = 1024;

/// How often [`Options::progress`] is called at most.
pub const PROGRESS_EVERY: Duration = Duration::from_millis(200);

/// How the search runs. The default is the exact engine on all cores.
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
    /// Stop once the proven upper bound is within this of the best value found; meanwhile a
    /// cell whose bound is within it of the best line found is dropped unsearched, its bound
    /// kept as part of the upper end (so the run ends long before the exact run would).
    pub gap: Option<f64>,
    /// Stop once the proven upper bound is within this fraction of the best value found
    /// (`0.01`: within 1% of it), dropping cells within it as [`Options::gap`] does. A stop
    /// rule only: the interval returned is proven either way.
    pub gap_relative: Option<f64>,
    /// Worker threads: `0` all available cores, `1` the calling thread, `n` a pool of `n`
    /// ([`primal_sweep::threads`], the meaning every engine gives it; the sweep it falls back
    /// to runs on as many). Neither the value nor the certificate depends on it.
    pub threads: usize,
    /// A lower bound `t` of the value believed in advance (for example another shard's
    /// result), used to drop cells from the start: every cell whose bound is below the largest
    /// f64 at most `t` is dropped. If the maximum over the lines searched is at least `t`, the
    /// result is that maximum exactly. If not, the dropped cells may have held it, and the
    /// outcome says so ([`BoundOutcome::below_lower_bound`](crate::BoundOutcome)): the value is
    /// only the best line found and `upper` a proven bound below which the maximum lies.
    pub lower_bound: Option<num_rational::BigRational>,
    /// Stop (as with a deadline) once this flag is set, e.g. on Ctrl-C.
    pub stop: Option<Arc<AtomicBool>>,
    /// Stop as soon as a line whose value is proven at least this is found: the answer to
    /// "is D >= target?" for searches that only need to know whether a set beats a value.
    /// The answer is the exact comparison `value >= target` of the outcome's value: yes, the
    /// certificate proves `D >= target` (the outcome is then usually an interval, `upper` a
    /// proven bound); no, and with no other stop rule and no missed lower bound
    /// ([`BoundOutcome::upper`](crate::BoundOutcome) is `None`), the value is the exact
    /// maximum, below the target. A fallback to the sweep ignores the target and finishes.
    pub target: Option<f64>,
    /// Called with the certified interval as the search runs ([`ProgressFn`]).
    pub progress: Option<ProgressFn>,
    /// Record the search tree as a proof of maximality ([`crate::proof`]); the proof is kept
    /// only when the search finishes over both whole roots. A run that gives up for the sweep
    /// ([`crate::give_up`]) proves its value by each family's root as one leaf, which the
    /// verifier checks by a radial sweep about every point.
    pub proof: bool,
    /// Search only the lines that may separate these two points: a cell whose every line is
    /// proven to have both strictly on one side ([`Cell::separates_neither`]) is dropped.
    /// Moving one point from the first to the second changes the value of no dropped line,
    /// so a search that moves points needs only these ([`crate`] doc, "Regions"). When the
    /// outcome is exact (`upper` is `None`), its value is the exact maximum over a set of
    /// candidate lines that holds every one through or between the two points (the cells
    /// kept, the six corner lines, and after a fallback to the sweep every line): a lower
    /// bound of `D`, and `D` itself if `D` is attained by a line of the region. `upper` and
    /// [`BoundOutcome::below_lower_bound`](crate::BoundOutcome) speak of that maximum, not of
    /// `D`. No proof is recorded.
    pub separating: Option<[Point; 2]>,
    /// Also collect every offered candidate line whose `d` may be at least this
    /// ([`BoundOutcome::collected`](crate::BoundOutcome::collected)): cells and lines are then
    /// dropped only below `min(best, collect_above)`, so the collection holds every candidate
    /// line of the cells searched with `d >= collect_above` (and some below it whose
    /// enclosure reaches it). No fallback to the sweep.
    pub collect_above: Option<f64>,
    /// The classification loop ([`Kernel`]): by default [`Kernel::configured`], the widest the
    /// CPU has unless the environment variable `EDISC_SIMD` says otherwise. Every kernel makes
    /// the same decisions, so neither the value, the certificate nor the counters depend on it.
    pub kernel: Kernel,
}

impl Default for Options {
    fn default() -> Options {
        Options {
            prune: true,
            leaf_size: 4,
            stall_splits: 4,
            deadline: None,
            gap: None,
            gap_relative: None,
            threads: 0,
            lower_bound: None,
            stop: None,
            target: None,
            progress: None,
            proof: false,
            separating: None,
            collect_above: None,
            kernel: Kernel::configured(),
        }
    }
}

/// What the search did.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct BoundStats {
    /// Cells popped from the stacks (split, dropped, made leaves or handed out as tasks).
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
    /// Whether the search gave up for the sweep (module doc of [`crate`]).
    pub sweep_fallback: bool,
    /// The kernel that classified the points ([`Options::kernel`], or the scalar loop where
    /// the CPU cannot run it); merged counters keep the narrowest. `None` before any search.
    pub kernel: Option<Kernel>,
}

impl BoundStats {
    pub(crate) fn add(&mut self, o: &BoundStats) {
        self.cells += o.cells;
        self.classifications += o.classifications;
        self.leaves += o.leaves;
        self.leaf_lines += o.leaf_lines;
        self.offered += o.offered;
        self.exact_evaluations += o.exact_evaluations;
        self.sweep_fallback |= o.sweep_fallback;
        self.kernel = match (self.kernel, o.kernel) {
            (Some(a), Some(b)) => Some(a.min(b)),
            (a, b) => a.or(b),
        };
    }
}

/// The order of candidate descriptions that lists each collected line once
/// ([`Options::collect_above`]): the bits of the four coordinates of the two points through it
/// (all non-negative, so the bit order is the numeric order), then the open and closed counts.
pub fn description_key(c: &Candidate) -> [u64; 6] {
    let [a, b] = c.through;
    [
        a.x().to_bits(),
        a.y().to_bits(),
        b.x().to_bits(),
        b.y().to_bits(),
        c.counts.open as u64,
        c.counts.closed as u64,
    ]
}

/// What the threads share: the proven lower bound of the best value (the bits of a
/// non-negative f64, whose bit order is its numeric order) and the stop rules.
#[derive(Debug)]
pub struct Shared {
    best_lo: AtomicU64,
    /// The proven lower bound of the best value found (f64 bits): `best_lo` without the
    /// [`Options::lower_bound`], the level a gap is measured from.
    found_lo: AtomicU64,
    deadline: Option<Instant>,
    gap: Option<f64>,
    gap_relative: Option<f64>,
    stop: Option<Arc<AtomicBool>>,
    target: Option<f64>,
    progress: Option<ProgressFn>,
    /// When `progress` was last called (nanoseconds since `start`).
    last_progress: AtomicU64,
    start: Instant,
    /// The open bound of every task (f64 bits): its root bound before it starts, the largest
    /// bound over its stack while it runs, 0 when finished.
    pub(crate) open: Vec<AtomicU64>,
    /// The work so far, in classifications ([`crate::give_up`]): cells, classifications and
    /// leaves, as each search flushes them.
    work: AtomicU64,
    /// The work beyond which the search may give up for the sweep (`u64::MAX`: never, on the
    /// work; the probe may still give up), and the sweep's own ([`crate::give_up`]).
    work_budget: u64,
    sweep_work: u64,
    /// The tasks' weights (their points squared): all of them, and those finished.
    task_weight: u64,
    task_weight_done: AtomicU64,
    /// Set when the budget is exceeded: every search stops.
    pub(crate) give_up: AtomicBool,
    /// [`Options::collect_above`].
    collect_above: Option<f64>,
    /// The second phase's workers (0 outside it: no search hands work out) and its counts:
    /// searches running, tasks not yet started, cells handed out and not yet started
    /// ([`Search::run`], "Sharing").
    pub(crate) workers: usize,
    running: AtomicUsize,
    pub(crate) unstarted: AtomicUsize,
    offered: AtomicUsize,
}

impl Shared {
    /// Adds `w` to the work; gives up (and says so) by the rule of [`crate::give_up`].
    fn add_work(&self, w: u64) -> bool {
        let total = self.work.fetch_add(w, Ordering::Relaxed).saturating_add(w);
        if total <= self.work_budget {
            return false;
        }
        let done = self.task_weight_done.load(Ordering::Relaxed);
        let over = give_up::gives_up(total, self.sweep_work, done, self.task_weight);
        if over {
            self.give_up.store(true, Ordering::Relaxed);
        }
        over
    }

    pub(crate) fn new(opts: &Options) -> Shared {
        Shared {
            best_lo: AtomicU64::new(lower_bound_f64(opts).to_bits()),
            found_lo: AtomicU64::new(0),
            deadline: opts.deadline,
            gap: opts.gap,
            gap_relative: opts.gap_relative,
            stop: opts.stop.clone(),
            target: opts.target,
            progress: opts.progress.clone(),
            last_progress: AtomicU64::new(0),
            start: Instant::now(),
            open: Vec::new(),
            work: AtomicU64::new(0),
            work_budget: u64::MAX,
            sweep_work: u64::MAX,
            task_weight: 0,
            task_weight_done: AtomicU64::new(0),
            give_up: AtomicBool::new(false),
            collect_above: opts.collect_above,
            workers: 0,
            running: AtomicUsize::new(0),
            unstarted: AtomicUsize::new(0),
            offered: AtomicUsize::new(0),
        }
    }

    /// The level below which cells and lines are dropped: the best value found, or the
    /// collection's level when that is lower.
    #[inline]
    fn drop_below(&self) -> f64 {
        let b = self.best_lo();
        self.collect_above.map_or(b, |c| b.min(c))
    }

    /// The proven lower bound of the best value found by any thread.
    #[inline]
    pub fn best_lo(&self) -> f64 {
        f64::from_bits(self.best_lo.load(Ordering::Relaxed))
    }

    fn raise(&self, lo: f64) {
        if lo > 0.0 {
            self.best_lo.fetch_max(lo.to_bits(), Ordering::Relaxed);
            self.found_lo.fetch_max(lo.to_bits(), Ordering::Relaxed);
        }
    }

    /// Whether a worker waits for work: every task started, and fewer searches running (or
    /// about to run a cell handed out) than workers.
    fn wants_work(&self) -> bool {
        self.workers > 1
            && self.unstarted.load(Ordering::Relaxed) == 0
            && self.running.load(Ordering::Relaxed) + self.offered.load(Ordering::Relaxed)
                < self.workers
    }

    /// Whether a cell of proven bound `ub` is within the gap of [`Options::gap`] or
    /// [`Options::gap_relative`] of the best line found: every line of it is then proven
    /// within the gap of that line, so the search drops it and keeps `ub` as part of its open
    /// bound ([`Search::gap_open`]) rather than search it. A stop rule: the interval returned
    /// stays proven.
    #[inline]
    fn within_gap(&self, ub: f64) -> bool {
        if self.gap.is_none() && self.gap_relative.is_none() || self.collect_above.is_some() {
            return false;
        }
        let found = f64::from_bits(self.found_lo.load(Ordering::Relaxed));
        found > 0.0
            && (self.gap.is_some_and(|g| ub <= found + g)
                || self.gap_relative.is_some_and(|r| ub <= found * (1.0 + r)))
    }

    fn open_bound(&self) -> f64 {
        self.open
            .iter()
            .map(|a| f64::from_bits(a.load(Ordering::Relaxed)))
            .fold(0.0, f64::max)
    }

    /// Whether an outside rule (the stop flag, the deadline, the target) ends a search that
    /// has done `work` so far. The deadline ends a search only once it has evaluated a leaf or
    /// popped [`FIRST_DIVE_CELLS`] cells: even a zero time limit then gives each task's best
    /// line along its first dive (higher bound first), not only the corner lines, for a few
    /// classifications of each task's points (a small multiple of `N` in all).
    fn stopped_from_outside(&self, work: &BoundStats) -> bool {
        let dived = work.leaves > 0 || work.cells >= FIRST_DIVE_CELLS;
        self.stop
            .as_ref()
            .is_some_and(|s| s.load(Ordering::Relaxed))
            || (dived && self.deadline.is_some_and(|d| Instant::now() >= d))
            || self.target.is_some_and(|t| self.best_lo() >= t)
    }

    /// Calls the progress callback if it is due (at most every [`PROGRESS_EVERY`]; one
    /// thread wins the slot).
    fn report(&self) {
        let Some(p) = &self.progress else { return };
        let now = self.start.elapsed().as_nanos() as u64;
        let last = self.last_progress.load(Ordering::Relaxed);
        if now < last + PROGRESS_EVERY.as_nanos() as u64 && last != 0 {
            return;
        }
        if self
            .last_progress
            .compare_exchange(last, now.max(1), Ordering::Relaxed, Ordering::Relaxed)
            .is_ok()
        {
            let lo = self.best_lo();
            (p.0)(lo, self.open_bound().max(lo).min(1.0));
        }
    }
}

/// The running best line of one search, and its counters.
#[derive(Debug)]
pub struct Tracker<'s> {
    n: usize,
    pub(crate) max: FilteredMax<Candidate>,
    shared: &'s Shared,
    /// The lines collected ([`Options::collect_above`]).
    collected: Vec<(Candidate, Enclosure)>,
    /// Counters.
    pub stats: BoundStats,
}

impl<'s> Tracker<'s> {
    pub(crate) fn new(n: usize, shared: &'s Shared) -> Tracker<'s> {
        Tracker {
            n,
            max: FilteredMax::new(n),
            shared,
            collected: Vec::new(),
            stats: BoundStats::default(),
        }
    }

    /// Offers a line with its counts on the left of `through[0] -> through[1]`. Lines whose
    /// proven upper bound is strictly below the shared lower bound cannot be the maximum and
    /// are skipped.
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
        if e.hi < self.shared.drop_below() {
            return;
        }
        let cand = Candidate {
            through,
            counts,
            kind,
        };
        if let Some(c) = self.shared.collect_above
            && e.hi >= c
        {
            self.collected.push((cand, e));
        }
        if e.hi < self.shared.best_lo() {
            return;
        }
        if self.max.offer(cand, e) {
            self.shared.raise(e.lo);
        }
    }

    /// Offers a line whatever the shared bound (the corner lines, so that every search holds a
    /// line even when given a lower bound above everything it sees).
    fn offer_always(&mut self, through: [Point; 2], counts: SideCounts, kind: CandidateKind) {
        self.stats.offered += 1;
        let e = d_enclosure(through[0], through[1], counts, self.n);
        let cand = Candidate {
            through,
            counts,
            kind,
        };
        if self.max.offer(cand, e) {
            self.shared.raise(e.lo);
        }
    }

    pub(crate) fn merge(&mut self, other: Tracker<'_>) {
        self.stats.add(&other.stats);
        self.collected.extend(other.collected);
        self.max.merge(other.max);
    }

    /// The certificate of the best line, with the counters (exact evaluations filled in).
    pub fn finish(self) -> Result<(Certificate, BoundStats), EngineError> {
        let n = self.n;
        let mut stats = self.stats;
        let (line, exact, evaluations) =
            self.max.finish_counted().ok_or(EngineError::EmptyInput)?;
        stats.exact_evaluations = evaluations;
        let cand = line;
        let closed = exact.closed_wins();
        Ok((
            Certificate {
                n,
                through: cand.through,
                side: Side::Left,
                count: if closed {
                    cand.counts.closed
                } else {
                    cand.counts.open
                },
                counts_on_line: closed,
                area: exact.area().clone(),
                value: exact.value().clone(),
                kind: cand.kind,
            },
            stats,
        ))
    }
}

/// One cell on a stack: its points are `arena[off..off + len]`.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Frame {
    pub(crate) cell: Cell,
    pub(crate) off: usize,
    pub(crate) len: usize,
    pub(crate) below: u64,
    pub(crate) und: u64,
    pub(crate) ub: f64,
    pub(crate) stall: u8,
    /// The outward enclosure of the area below the lowest line (its `lo`) and below the
    /// highest (its `hi`), [`corner_areas`]: a half shares one corner with its parent.
    pub(crate) area: [f64; 2],
}

/// The lower end of the enclosure of the area below the cell's lowest line and the upper end
/// of that below its highest line.
pub(crate) fn corner_areas(cell: &Cell) -> [f64; 2] {
    [
        area_below_uv_enclosure(cell.u[0], cell.v[0]).lo,
        area_below_uv_enclosure(cell.u[1], cell.v[1]).hi,
    ]
}

impl Frame {
    /// The frame of `cell` with `len` points at `off`, `below` the weight proven strictly
    /// below it, `und` the undecided weight, `stall` splits in a row that kept every point,
    /// for `nf` points in all.
    pub(crate) fn new(
        cell: Cell,
        (off, len): (usize, usize),
        (below, und): (u64, u64),
        stall: u8,
        nf: f64,
    ) -> Frame {
        let area = corner_areas(&cell);
        Frame {
            cell,
            off,
            len,
            below,
            und,
            ub: bound_from_areas(area, below, und, nf),
            stall,
            area,
        }
    }

    /// Halves the cell along `u` (`along_u`) or `v`, the one rule of a split: the two halves
    /// (low first), each with its undecided points classified into the arena, the weight
    /// proven strictly below its lowest line, its undecided weight, its proven bound for `nf`
    /// points, and its stall count (splits in a row that kept every point). One pass
    /// ([`Soa::split`]): the high half's points go above the frame's, at `off + len + PAD` (the
    /// arena grows as needed), the low half's are compacted in place, at `off` (overwriting
    /// the parent's, and the [`PAD`] points after them). Makes `2 * len` classifications.
    pub(crate) fn halve(&self, arena: &mut Soa, along_u: bool, nf: f64) -> [Frame; 2] {
        let lo = self.cell.half(along_u, Half::Low);
        let hi = self.cell.half(along_u, Half::High);
        let (o, k) = (self.off, self.len);
        let hi_off = o + k + PAD;
        let [(k_lo, above_w), (k_hi, below_w)] =
            arena.split(o..o + k, (lo.high_line(), hi.low_line()), hi_off);
        let stall = |len: usize| if len == k { self.stall + 1 } else { 0 };
        // Each half shares one corner (and its area) with the parent.
        let [lo_low, hi_high] = self.area;
        let lo_area = [lo_low, area_below_uv_enclosure(lo.u[1], lo.v[1]).hi];
        let hi_area = [area_below_uv_enclosure(hi.u[0], hi.v[0]).lo, hi_high];
        let (lo_below, lo_und) = (self.below, self.und - above_w);
        let (hi_below, hi_und) = (self.below + below_w, self.und - below_w);
        [
            Frame {
                cell: lo,
                off: o,
                len: k_lo,
                below: lo_below,
                und: lo_und,
                ub: bound_from_areas(lo_area, lo_below, lo_und, nf),
                stall: stall(k_lo),
                area: lo_area,
            },
            Frame {
                cell: hi,
                off: hi_off,
                len: k_hi,
                below: hi_below,
                und: hi_und,
                ub: bound_from_areas(hi_area, hi_below, hi_und, nf),
                stall: stall(k_hi),
                area: hi_area,
            },
        ]
    }
}

/// A cell handed out by the first search, with its own copy of its undecided points.
#[derive(Clone, Debug)]
pub struct Task {
    /// The cell.
    pub cell: Cell,
    pub(crate) points: Soa,
    pub(crate) below: u64,
    pub(crate) und: u64,
    /// Its proven upper bound.
    pub ub: f64,
    pub(crate) stall: u8,
}

impl Task {
    /// Its share of the search's work, as the progress of the give-up rule counts it: its
    /// number of undecided points.
    fn weight(&self) -> u64 {
        self.points.len() as u64
    }
}

/// A proven f64 upper bound of `UB(C)`: the area enclosures are outward, `k / N` is within `u`
/// of its value (both integers are exact in f64 below 2^53), each subtraction adds at most `2u`
/// (operands at most 2), and the final `+ 8u` covers these and its own rounding.
pub fn upper_bound(cell: &Cell, below: u64, und: u64, nf: f64) -> f64 {
    bound_from_areas(corner_areas(cell), below, und, nf)
}

/// [`upper_bound`] from the cell's [`corner_areas`].
#[inline]
fn bound_from_areas([a_lo, a_hi]: [f64; 2], below: u64, und: u64, nf: f64) -> f64 {
    let b = below as f64 / nf;
    let c = (below + und) as f64 / nf;
    (a_hi - b).max(c - a_lo) + 8.0 * U
}

/// One depth-first search.
pub(crate) struct Search<'a, 's> {
    opts: &'a Options,
    nf: f64,
    arena: Soa,
    stack: Vec<Frame>,
    leaf: Leaf,
    pub(crate) tracker: Tracker<'s>,
    /// Hand out cells at this depth as tasks instead of searching them.
    pub(crate) emit_depth: Option<u8>,
    /// With [`Search::emit_depth`], hand out only cells with at most this many points (or
    /// that would be leaves), splitting the others (the refinement of [`crate::tasks`]).
    pub(crate) emit_points: Option<usize>,
    pub(crate) tasks: Vec<Task>,
    /// This search's slot in `Shared::open`.
    pub(crate) slot: Option<usize>,
    /// The terminal cells so far ([`crate::proof::terminal_key`]), when a proof is recorded.
    pub(crate) terminals: Option<Vec<u128>>,
    /// The work of cells and classifications already added to [`Shared`]'s.
    flushed: u64,
    /// The largest bound of a cell dropped within the gap ([`Shared::within_gap`]), 0 when
    /// none was: part of the open bound, and a search that dropped one has not finished.
    gap_open: f64,
    /// The bounds of the cells handed to other workers and not yet merged back (one per
    /// nested hand-out), and the largest open bound of those merged back unfinished: both part
    /// of the open bound.
    lent: Vec<f64>,
    lent_open: f64,
    /// A search handed a cell by another: it reports no open bound of its own.
    lent_search: bool,
}

impl<'a, 's> Search<'a, 's> {
    pub(crate) fn new(n: usize, opts: &'a Options, shared: &'s Shared) -> Search<'a, 's> {
        let mut tracker = Tracker::new(n, shared);
        tracker.stats.kernel = Some(opts.kernel.or_scalar());
        Search {
            opts,
            nf: n as f64,
            arena: Soa::new(opts.kernel),
            stack: Vec::new(),
            leaf: Leaf::default(),
            tracker,
            emit_depth: None,
            emit_points: None,
            tasks: Vec::new(),
            slot: None,
            terminals: opts.proof.then(Vec::new),
            flushed: 0,
            gap_open: 0.0,
            lent: Vec::new(),
            lent_open: 0.0,
            lent_search: false,
        }
    }

    /// Adds the cells and classifications since the last call to the shared work
    /// ([`crate::give_up`]).
    fn flush_work(&mut self) {
        let s = &self.tracker.stats;
        let work = give_up::CELL * s.cells + s.classifications;
        self.tracker.shared.add_work(work - self.flushed);
        self.flushed = work;
    }

    fn record(&mut self, cell: &Cell, node: Node) {
        if let Some(t) = &mut self.terminals {
            t.push(terminal_key(cell, node));
        }
    }

    pub(crate) fn push_root(&mut self, cell: Cell, points: &Soa, below: u64, und: u64, stall: u8) {
        let off = self.arena.len();
        self.arena.append(points);
        self.stack.push(Frame::new(
            cell,
            (off, points.len()),
            (below, und),
            stall,
            self.nf,
        ));
    }

    pub(crate) fn open_bound(&self) -> f64 {
        let lent = self.lent.iter().copied().fold(self.lent_open, f64::max);
        let outside = self.gap_open.max(lent);
        self.stack.iter().map(|f| f.ub).fold(outside, f64::max)
    }

    /// Runs until the stack is empty (returns `true`, or `false` when it dropped cells within
    /// the gap or was merged with an unfinished search, whose bounds `open_bound` keeps) or a
    /// stop rule fires (`false`, with every unfinished frame still on the stack, so that
    /// `open_bound` bounds them).
    ///
    /// # Sharing
    /// In the second phase, once every task has started, a worker that waits gets work: a
    /// search that sees one waiting ([`Shared::wants_work`]) hands the bottom cell of its stack
    /// (the shallowest, the largest it holds) with a copy of its points to a search of its
    /// own, run beside the rest of this one by `rayon::join` (so an idle worker takes it), and
    /// merges its tracker, counters and terminal cells back. Until then the cell's bound stays
    /// part of this search's open bound, so every interval reported holds.
    pub(crate) fn run(&mut self) -> bool {
        let mut since_check = u32::MAX - 1;
        while let Some(f) = self.stack.pop() {
            if self.tracker.shared.give_up.load(Ordering::Relaxed) {
                // The frame stays open: its bound is part of the interval of a stopped run.
                self.stack.push(f);
                return false;
            }
            since_check = since_check.wrapping_add(1);
            if since_check >= 256 {
                since_check = 0;
                self.flush_work();
                self.stack.push(f);
                if self.should_stop() {
                    return false;
                }
                if self.slot.is_some() && self.tracker.shared.wants_work() && self.lends() {
                    return self.run_beside_lent();
                }
                self.stack.pop();
            }
            self.tracker.stats.cells += 1;
            self.step(f);
        }
        // Cells dropped within the gap stay open: their bound is the search's.
        if let Some(s) = self.slot.filter(|_| !self.lent_search) {
            let open = self.open_bound();
            self.tracker.shared.open[s].store(open.to_bits(), Ordering::Relaxed);
        }
        self.gap_open == 0.0 && self.lent_open == 0.0
    }

    /// Whether the stack holds a cell worth handing out: at least two cells, the bottom one
    /// with at least [`LEND_POINTS`] points, inside a pool's worker.
    fn lends(&self) -> bool {
        self.stack.len() >= 2
            && self.stack[0].len >= LEND_POINTS
            && rayon::current_thread_index().is_some()
    }

    /// Hands the bottom cell of the stack to a search of its own, runs both (the rest of this
    /// one on this thread, the other wherever a worker is free), merges the other back, and
    /// returns whether both finished.
    fn run_beside_lent(&mut self) -> bool {
        let f = self.stack.remove(0);
        let shared = self.tracker.shared;
        let mut other = Search::new(self.tracker.n, self.opts, shared);
        // It takes part in the stop rules of the second phase; its open bound is reported
        // through this search's slot (as `lent`), not by it.
        other.slot = self.slot;
        other.lent_search = true;
        other.push_root(
            f.cell,
            &self.arena.slice(f.off..f.off + f.len),
            f.below,
            f.und,
            f.stall,
        );
        self.lent.push(f.ub);
        shared.offered.fetch_add(1, Ordering::Relaxed);
        let (mine, (theirs, other)) = rayon::join(
            || self.run(),
            move || {
                shared.offered.fetch_sub(1, Ordering::Relaxed);
                shared.running.fetch_add(1, Ordering::Relaxed);
                let done = other.run();
                shared.running.fetch_sub(1, Ordering::Relaxed);
                (done, other)
            },
        );
        if !theirs {
            self.lent_open = self.lent_open.max(other.open_bound());
        }
        // After the merge: the bound of what it did not finish is in `lent_open`.
        self.lent.pop();
        self.tracker.merge(other.tracker);
        if let (Some(all), Some(cells)) = (&mut self.terminals, other.terminals) {
            all.extend(cells);
        }
        if let Some(s) = self.slot.filter(|_| !self.lent_search) {
            let open = self.open_bound();
            shared.open[s].store(open.to_bits(), Ordering::Relaxed);
        }
        mine && theirs
    }

    fn should_stop(&self) -> bool {
        let shared = self.tracker.shared;
        if let Some(s) = self.slot.filter(|_| !self.lent_search) {
            shared.open[s].store(self.open_bound().to_bits(), Ordering::Relaxed);
            shared.report();
        }
        if shared.stopped_from_outside(&self.tracker.stats) {
            return true;
        }
        if self.slot.is_some() && (shared.gap.is_some() || shared.gap_relative.is_some()) {
            // best_lo is a proven lower bound of the best: the real gap is at most this.
            let (lo, gap) = (shared.best_lo(), shared.open_bound() - shared.best_lo());
            return shared.gap.is_some_and(|g| gap <= g)
                || shared.gap_relative.is_some_and(|r| gap <= r * lo);
        }
        false
    }

    /// Whether the frame is handed out as a task: at [`Search::emit_depth`] and, when refining
    /// ([`Search::emit_points`]), once it holds at most that many points or would be a leaf.
    fn emits(&self, f: &Frame) -> bool {
        let Some(d) = self.emit_depth else {
            return false;
        };
        let opts = self.opts;
        f.cell.du + f.cell.dv >= d
            && self.emit_points.is_none_or(|k| {
                f.len <= k.max(opts.leaf_size)
                    || f.stall >= opts.stall_splits
                    || f.cell.split_axis().is_none()
            })
    }

    fn step(&mut self, f: Frame) {
        let opts = self.opts;
        if opts.prune && f.ub < self.tracker.shared.drop_below() {
            self.record(&f.cell, Node::Dropped);
            return;
        }
        if opts.prune && self.tracker.shared.within_gap(f.ub) {
            self.gap_open = self.gap_open.max(f.ub);
            return;
        }
        if self.emits(&f) {
            self.tasks.push(Task {
                cell: f.cell,
                points: self.arena.slice(f.off..f.off + f.len),
                below: f.below,
                und: f.und,
                ub: f.ub,
                stall: f.stall,
            });
            return;
        }
        let axis = f.cell.split_axis();
        let (Some(along_u), false) = (
            axis,
            f.len <= opts.leaf_size || f.stall >= opts.stall_splits,
        ) else {
            let (o, k) = (f.off, f.len);
            let shared = self.tracker.shared;
            // A leaf that alone would cost more than the sweep is not worth it; any other is
            // evaluated, and its lines counted as the work it was (collinear points make far
            // fewer lines than the k (k + 9) of the estimate).
            if give_up::leaf_cost(k as u64) > shared.sweep_work {
                shared.give_up.store(true, Ordering::Relaxed);
                self.stack.push(f);
                return;
            }
            self.tracker.stats.leaves += 1;
            self.record(&f.cell, Node::Leaf);
            let lines = self.tracker.stats.leaf_lines;
            let arena = &self.arena;
            self.leaf.evaluate(
                &f.cell,
                (o..o + k).map(|i| arena.point(i)),
                f.below,
                &mut self.tracker,
            );
            let lines = self.tracker.stats.leaf_lines - lines;
            shared.add_work(give_up::LINE.saturating_mul(lines));
            return;
        };
        let halves = f.halve(&mut self.arena, along_u, self.nf);
        self.tracker.stats.classifications += 2 * f.len as u64;
        let best_lo = self.tracker.shared.drop_below();
        let keep = |c: &Frame| {
            !(c.cell.is_clipped()
                || (opts.prune && c.ub < best_lo)
                || opts
                    .separating
                    .is_some_and(|[a, b]| c.cell.separates_neither(a, b)))
        };
        let [lo, hi] = halves;
        let (keep_lo, keep_hi) = (keep(&lo), keep(&hi));
        for (c, kept) in [(&lo, keep_lo), (&hi, keep_hi)] {
            if !kept {
                self.record(&c.cell, Node::Dropped);
            }
        }
        // Lower bound first (pushed first, popped last); on ties the lower half is pushed
        // first, a fixed rule. The arena must hold the stack's frames in stack order: the low
        // half lies at the frame's offset and the high half above it, so only when the high
        // half is pushed first is the low half's data moved, to above the high half's.
        match (keep_lo, keep_hi) {
            (true, true) if lo.ub > hi.ub => {
                let moved = hi.off + hi.len;
                self.arena.copy_within(lo.off, lo.len, moved);
                self.stack.push(hi);
                self.stack.push(Frame { off: moved, ..lo });
            }
            (true, true) => {
                self.stack.push(lo);
                self.stack.push(hi);
            }
            (true, false) => self.stack.push(lo),
            (false, true) => self.stack.push(hi),
            (false, false) => {}
        }
    }
}

/// The result of [`search`]: the best line, the counters, and the open bound (`None` when the
/// search finished).
pub struct Outcome {
    /// The canonical best line.
    pub certificate: Certificate,
    /// Counters summed over all threads.
    pub stats: BoundStats,
    /// A proven upper bound of `d` over the lines not searched, when stopped early.
    pub open: Option<f64>,
    /// The search tree, when asked for ([`Options::proof`]) and the search finished.
    pub proof: Option<Proof>,
    /// The lines collected ([`Options::collect_above`]), by [`description_key`]: each candidate
    /// (its two points and counts) once; a line through three or more points may appear once
    /// per pair of them.
    pub collected: Vec<(Candidate, Enclosure)>,
}

/// The search over `roots` for the distinct points `distinct` (multiplicities summing to
/// `all.len()`); the six lines through two corners are offered first (counted over `all`).
pub fn search(
    distinct: &[(Point, u32)],
    all: &[Point],
    roots: &[Cell],
    opts: &Options,
) -> Result<Outcome, EngineError> {
    let n = all.len();
    if n == 0 {
        return Err(EngineError::EmptyInput);
    }
    let mut shared = Shared::new(opts);
    // When pruning does not pay, the sweep instead (crate::give_up): on the probe or on the
    // work.
    let may_give_up = opts.prune && opts.collect_above.is_none();
    if may_give_up {
        shared.work_budget = give_up::budget(distinct.len() as u64);
        shared.sweep_work = give_up::sweep_cost(distinct.len() as u64);
    }
    let probe = may_give_up && opts.separating.is_none();
    let mut first = first_phase(distinct, all, roots, opts, &shared, probe);
    let tasks = ordered_tasks(std::mem::take(&mut first.tasks));
    shared.open = tasks
        .iter()
        .map(|t| AtomicU64::new(t.ub.to_bits()))
        .collect();
    shared.task_weight = tasks.iter().map(Task::weight).sum();
    shared.workers = primal_sweep::threads::workers(opts.threads).min(tasks.len());
    shared.unstarted = AtomicUsize::new(tasks.len());
    let merged = second_phase(first, tasks, n, opts, &shared);
    let whole = opts.separating.is_none() && roots == Family::BOTH.map(Cell::root).as_slice();
    if shared.give_up.load(Ordering::Relaxed) {
        return swept_instead(merged, all, opts, &shared, whole);
    }
    let Merged {
        mut tracker,
        open,
        stopped,
        terminals,
    } = merged;
    let mut collected = std::mem::take(&mut tracker.collected);
    collected.sort_by_key(|(c, _)| description_key(c));
    collected.dedup_by_key(|(c, _)| description_key(c));
    let (certificate, stats) = tracker.finish()?;
    let proof = terminals.filter(|_| whole && !stopped).map(|cells| Proof {
        n: n as u64,
        points_sha256: points_sha256(all),
        value: certificate.value.clone(),
        trees: trees(cells),
    });
    Ok(Outcome {
        certificate,
        stats,
        open: stopped.then_some(open),
        proof,
        collected,
    })
}

/// What the first phase of [`search`] leaves: its counters, its best line and collected lines,
/// the tasks it handed out, its open bound when a stop rule fired, and its terminal cells (when
/// a proof is recorded).
pub(crate) struct FirstPhase {
    pub(crate) stats: BoundStats,
    pub(crate) max: FilteredMax<Candidate>,
    collected: Vec<(Candidate, Enclosure)>,
    pub(crate) tasks: Vec<Task>,
    open: Option<f64>,
    pub(crate) terminals: Option<Vec<u128>>,
}

/// Phase 1 of [`search`]: one thread, from the roots (last first, so that the first is searched
/// first) down to [`TASK_DEPTH`], after the six lines through two corners. A root that is
/// clipped, or that separates neither point of [`Options::separating`], holds no line to
/// search. With `probe`, each root's first leaf decides whether to give up for the sweep
/// ([`crate::give_up`]).
pub(crate) fn first_phase(
    distinct: &[(Point, u32)],
    all: &[Point],
    roots: &[Cell],
    opts: &Options,
    shared: &Shared,
    probe: bool,
) -> FirstPhase {
    let n = all.len();
    let mut first = Search::new(n, opts, shared);
    first.emit_depth = Some(TASK_DEPTH);
    for [a, b] in Point::CORNER_PAIRS {
        first
            .tracker
            .offer_always([a, b], count_left(all, a, b), CandidateKind::CornerPair);
    }
    let table = Table::both_frames(distinct);
    for &cell in roots.iter().rev() {
        if cell.is_clipped()
            || opts
                .separating
                .is_some_and(|[a, b]| cell.separates_neither(a, b))
        {
            continue;
        }
        let stats = &mut first.tracker.stats;
        let (undecided, below, und) =
            root_points(&cell, &table, n, opts.kernel, &mut stats.classifications);
        if probe {
            let k0 = give_up::first_leaf(
                cell,
                &undecided,
                (below, und),
                n,
                opts,
                &mut stats.classifications,
            );
            if give_up::probe_gives_up(k0 as u64, distinct.len() as u64) {
                shared.give_up.store(true, Ordering::Relaxed);
            }
        }
        first.push_root(cell, &undecided, below, und, 0);
    }
    let done = first.run();
    FirstPhase {
        open: (!done).then(|| first.open_bound()),
        stats: first.tracker.stats,
        max: first.tracker.max,
        collected: first.tracker.collected,
        tasks: first.tasks,
        terminals: first.terminals,
    }
}

/// The undecided points of the root `cell` (in its family's frame), the weight proven strictly
/// below its lowest line, and the undecided weight. A root smaller than the family's (a shard's
/// cells, a search's region): its points proven above its highest line or below its lowest line
/// are decided (no-ops for the whole roots, whose lines run below and above the square).
fn root_points(
    cell: &Cell,
    table: &Arc<Table>,
    n: usize,
    kernel: Kernel,
    classifications: &mut u64,
) -> (Soa, u64, u64) {
    let mut pts = Soa::for_family(kernel, table, cell.family);
    let k = pts.len();
    pts.resize(3 * k);
    let (k1, above) = pts.keep_not_above(0..k, k, cell.high_line());
    let (k2, below) = pts.keep_not_below(k..k + k1, 2 * k, cell.low_line());
    *classifications += (k + k1) as u64;
    (
        pts.slice(2 * k..2 * k + k2),
        below,
        n as u64 - above - below,
    )
}

/// The first phase's tasks in the order they are handed out: highest bound first (ties by the
/// cell, a fixed order), so that good lines come early.
pub(crate) fn ordered_tasks(mut tasks: Vec<Task>) -> Vec<Task> {
    tasks.sort_by(|a, b| {
        b.ub.total_cmp(&a.ub)
            .then_with(|| cell_key(&a.cell).cmp(&cell_key(&b.cell)))
    });
    tasks
}

/// Both phases merged: one tracker (the first phase's best line and collected lines, every
/// search's counters), the largest open bound of a stopped search, whether any stopped, and
/// the terminal cells (when a proof is recorded).
struct Merged<'s> {
    tracker: Tracker<'s>,
    open: f64,
    stopped: bool,
    terminals: Option<Vec<u128>>,
}

/// Phase 2 of [`search`]: one search per task on the pool (work stealing), merged in task order
/// whatever the threads (a pool that cannot start runs the tasks here, in order, as on one
/// thread: `primal_sweep::threads`), with the first phase.
fn second_phase<'s>(
    first: FirstPhase,
    tasks: Vec<Task>,
    n: usize,
    opts: &Options,
    shared: &'s Shared,
) -> Merged<'s> {
    let run_task = |(i, t): (usize, Task)| {
        let mut s = Search::new(n, opts, shared);
        s.slot = Some(i);
        s.push_root(t.cell, &t.points, t.below, t.und, t.stall);
        let weight = t.weight();
        drop(t);
        shared.running.fetch_add(1, Ordering::Relaxed);
        shared.unstarted.fetch_sub(1, Ordering::Relaxed);
        let done = s.run();
        shared.running.fetch_sub(1, Ordering::Relaxed);
        if done {
            shared.task_weight_done.fetch_add(weight, Ordering::Relaxed);
        }
        let open = if done { 0.0 } else { s.open_bound() };
        (s.tracker, open, s.terminals)
    };
    let tasks: Vec<(usize, Task)> = tasks.into_iter().enumerate().collect();
    let results: Vec<(Tracker<'_>, f64, Option<Vec<u128>>)> =
        map_in_order(opts.threads, tasks, run_task);
    let mut merged = Tracker::new(n, shared);
    merged.max = first.max;
    merged.collected = first.collected;
    let mut terminals = first.terminals;
    let mut open = first.open.unwrap_or(0.0);
    let mut stopped = first.open.is_some();
    for (t, o, cells) in results {
        if o > 0.0 {
            stopped = true;
            open = open.max(o);
        }
        merged.merge(t);
        if let (Some(all), Some(cells)) = (&mut terminals, cells) {
            all.extend(cells);
        }
    }
    let mut stats = first.stats;
    stats.add(&merged.stats);
    merged.stats = stats;
    Merged {
        tracker: merged,
        open,
        stopped,
        terminals,
    }
}

/// The end of a search that gave up (pruning does not pay on this input: points on few
/// lines): the exact sweep instead, under the same stop rules (checked after each of its
/// chunks). With `whole` (a whole run), its proof is each family's root as one leaf.
fn swept_instead(
    merged: Merged<'_>,
    all: &[Point],
    opts: &Options,
    shared: &Shared,
    whole: bool,
) -> Result<Outcome, EngineError> {
    let Merged {
        tracker: mut merged,
        open,
        ..
    } = merged;
    let halt = AtomicBool::new(false);
    let swept = primal_sweep::sweep_part_until(all, None, opts.threads, &halt, |_, _| {
        if shared
            .stop
            .as_ref()
            .is_some_and(|s| s.load(Ordering::Relaxed))
            || shared.deadline.is_some_and(|d| Instant::now() >= d)
        {
            halt.store(true, Ordering::Relaxed);
        }
    })?;
    let mut stats = merged.stats;
    stats.sweep_fallback = true;
    if let Some(r) = swept {
        stats.exact_evaluations += r.stats.exact_evaluations;
        stats.offered += r.stats.candidates;
        // A proof of a search that gave up: each family's root as one leaf, which the
        // verifier checks by a radial sweep about every point (about two sweeps' work).
        let proof = (opts.proof && whole).then(|| Proof {
            n: all.len() as u64,
            points_sha256: points_sha256(all),
            value: r.certificate.value.clone(),
            trees: [vec![Node::Leaf], vec![Node::Leaf]],
        });
        return Ok(Outcome {
            certificate: r.certificate,
            stats,
            open: None,
            proof,
            collected: Vec::new(),
        });
    }
    // Stopped: the interval of the branch and bound when it gave up (its unfinished cells
    // are all open, including the leaf it gave up on).
    merged.stats = stats;
    let (certificate, stats) = merged.finish()?;
    Ok(Outcome {
        certificate,
        stats,
        open: Some(open),
        proof: None,
        collected: Vec::new(),
    })
}

/// The level the search drops cells below from the start: the largest f64 at most
/// [`Options::lower_bound`] (not negative), or 0.
pub fn lower_bound_f64(opts: &Options) -> f64 {
    opts.lower_bound
        .as_ref()
        .map_or(0.0, geom_predicates::exact::f64_at_most)
        .max(0.0)
}

/// A total order of cells for ties: family, then corners.
pub(crate) fn cell_key(c: &Cell) -> (u8, [u64; 4]) {
    // Corners lie in [-1, 2]: shift to non-negative so that the bit order is the numeric one.
    let k = |v: f64| (v + 1.0).to_bits();
    (c.family as u8, [k(c.u[0]), k(c.u[1]), k(c.v[0]), k(c.v[1])])
}
