//! The line space as many tasks that run alone: for other processes and machines, for shards
//! of any count, and for checkpoints.
//!
//! [`TaskPlan::new`] runs the search's first phase (one thread, down to
//! [`TASK_DEPTH`](crate::search::TASK_DEPTH) halvings), then refines its cells: a cell with more
//! than `total / count` undecided points (`total` over the first phase's cells, `count` the
//! tasks asked for) is halved again, by the search's own rule, until every cell is small enough
//! or would be a leaf. The cells reached are the tasks, in a fixed order (highest proven bound
//! first, ties by the cell), each with its cost estimate (its undecided points). A task keeps
//! no points: it runs by classifying its first-phase ancestor's points down to its cell
//! ([`TaskPlan::run`]), so the plan holds the first phase's copies and a few words per task.
//!
//! # Invariants
//! - **The same plan everywhere.** The plan is a function of the points and of the options
//!   that shape the tree ([`Options::prune`], `leaf_size`, `stall_splits`, `lower_bound`,
//!   `proof`), not of threads, stop rules or timing: every process that builds it from the
//!   same points gets the same tasks in the same order, which is what lets a task be named by
//!   its index alone.
//! - **A cover.** The tasks, the cells the plan dropped (proven below the best line the first
//!   phase found, or clipped) and the first phase's leaves cover both roots, disjoint up to
//!   shared boundaries: the exact maximum over the plan's lines and every task's is `D`.
//! - **Any split, one answer.** A task's cells and leaves are exactly those a whole run has
//!   below that cell, so [`TaskPlan::merge`] of all tasks' results gives the whole run's
//!   exact value and canonical certificate (`crate::search`, "The canonical line"), whatever
//!   machines ran them, in what order, and with what lower bounds, as long as each lower
//!   bound is at most `D`; only the counters differ.
//! - **A wrong lower bound is caught.** A task given a lower bound `t` drops cells proven below
//!   the largest f64 `l <= t` (its [`TaskResult::level`]). If the merged value is below some
//!   task's level, a dropped cell may have held the maximum: the outcome says so
//!   ([`BoundOutcome::below_lower_bound`](crate::BoundOutcome::below_lower_bound)) and its `upper` is that level, never a value
//!   claimed exact.
//! - **When pruning does not pay** (the first phase's probe gives up, `crate::give_up`), the
//!   tasks are the parts of the sweep's pivots (`primal_sweep::sweep_part_until`), `count` of
//!   them (fewer on small inputs: at least [`SWEEP_PART_PIVOTS`] pivots each), which merge
//!   into the whole sweep.
//!
//! ```
//! use line_bound::tasks::{RunTasks, TaskPlan};
//! use line_bound::Options;
//! let pts = sampling_patterns::jittered_n(300, 4).unwrap();
//! let plan = TaskPlan::new(pts.as_slice(), &Options::default(), 40).unwrap();
//! let all: Vec<usize> = (0..plan.len()).collect();
//! let results = plan.run(&all, &RunTasks::default(), &|_| {}).unwrap();
//! let merged = plan.merge(&results).unwrap();
//! assert_eq!(merged.result.certificate, line_bound::bound(&pts).unwrap().certificate);
//! ```

mod merge;
mod refine;

use crate::cell::{Cell, Family};
use crate::classify::Soa;
use crate::search::{
    BoundStats, FirstPhase, Frame, Options, ProgressFn, Search, Shared, Task, Tracker, cell_key,
    first_phase, lower_bound_f64, ordered_tasks,
};
use edge_core::{Candidate, Certificate, EngineError};
use geom_predicates::Point;
use num_rational::BigRational;
use primal_sweep::threads::map_in_order;
use std::fmt;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::time::Instant;

/// The task count a plan is asked for when the caller has no reason to ask for another.
pub const DEFAULT_TASKS: usize = 1024;

/// The fewest pivots a part of the sweep gets when the plan gives up for the sweep (fewer
/// parts than asked on small inputs).
pub const SWEEP_PART_PIVOTS: usize = 64;

/// The most tasks a plan may be asked for.
pub const MAX_TASKS: usize = 1 << 20;

/// One task of a plan, as the plan hands it out.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TaskInfo {
    /// Its index in the plan.
    pub index: usize,
    /// Its cell of the line space (a part of the sweep, [`TaskPlan::sweeps`]: the first
    /// family's root, for every part).
    pub cell: Cell,
    /// A proven upper bound of `d` over its lines (f64; a part of the sweep: 1).
    pub ub: f64,
    /// Its cost estimate: its undecided points (a sweep part: its share of the pivots).
    pub estimate: u64,
}

/// A task's cell with what it needs to run: its ancestor among the first phase's cells, and
/// the weights and stall count the search had reached there.
#[derive(Clone, Copy, Debug)]
struct Planned {
    base: usize,
    cell: Cell,
    below: u64,
    und: u64,
    ub: f64,
    stall: u8,
    points: usize,
}

/// The tasks of one point set (module doc).
pub struct TaskPlan {
    all: Arc<[Point]>,
    opts: Options,
    first: FirstPhase,
    /// The first phase's cells, with their points.
    bases: Vec<Task>,
    tasks: Vec<Planned>,
    /// `Some(k)` when the probe gave up: the tasks are the `k` parts of the sweep.
    sweep_parts: Option<usize>,
}

/// What a task found.
#[derive(Clone, Debug, PartialEq)]
pub struct TaskResult {
    /// The task's index in its plan.
    pub index: usize,
    /// The best line among the task's lines whose value may reach its level (`None` when
    /// every one is proven below it); not for a sweep part.
    pub best: Option<Candidate>,
    /// A sweep part's best line, canonical (`None` for a search task).
    pub swept: Option<Certificate>,
    /// What the task did.
    pub stats: BoundStats,
    /// The f64 level below which it dropped cells from the start (module doc).
    pub level: f64,
    /// `None` when the task finished; else a proven f64 upper bound over its unfinished cells.
    pub open: Option<f64>,
    /// Its terminal cells (opaque keys), when the plan records a proof and the task finished.
    pub fragment: Option<Vec<u128>>,
}

/// How [`TaskPlan::run`] runs tasks.
#[derive(Clone, Debug, Default)]
pub struct RunTasks {
    /// A lower bound of `D` known when the tasks start (the best value found so far): cells
    /// proven below it are dropped. Above `D`, the merge says so (module doc).
    pub lower_bound: Option<BigRational>,
    /// Worker threads, as [`Options::threads`]; the tasks of one call share their best line.
    pub threads: usize,
    /// Stop once this flag is set: tasks not finished come back with their open bound.
    pub stop: Option<Arc<AtomicBool>>,
    /// Called with the certified interval of the tasks of this call as they run.
    pub progress: Option<ProgressFn>,
    /// Stop at this instant, as [`Options::deadline`].
    pub deadline: Option<Instant>,
    /// Stop once the interval of this call's tasks is this narrow, as [`Options::gap`].
    pub gap: Option<f64>,
    /// As [`Options::gap_relative`].
    pub gap_relative: Option<f64>,
}

/// Why tasks could not run or merge.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum TaskError {
    /// No task has this index.
    Index {
        /// The index given.
        index: usize,
        /// The plan's task count.
        count: usize,
    },
    /// A task's result was given twice.
    Duplicate(usize),
    /// A task's result is missing from a merge of all tasks.
    Missing(usize),
    /// The count asked for is 0 or above [`MAX_TASKS`].
    Count(usize),
    /// The engine failed (no points).
    Engine(EngineError),
}

impl fmt::Display for TaskError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            TaskError::Index { index, count } => write!(
                f,
                "task {index} does not exist: the plan has {count} tasks (0 to {})",
                count.saturating_sub(1)
            ),
            TaskError::Duplicate(i) => write!(f, "task {i}'s result is given twice"),
            TaskError::Missing(i) => write!(f, "task {i}'s result is missing"),
            TaskError::Count(k) => {
                write!(f, "a task count must be between 1 and {MAX_TASKS}, not {k}")
            }
            TaskError::Engine(e) => e.fmt(f),
        }
    }
}

impl std::error::Error for TaskError {}

impl From<EngineError> for TaskError {
    fn from(e: EngineError) -> TaskError {
        TaskError::Engine(e)
    }
}

/// The options that shape the tree (module doc), without stop rules or a proof of a part.
fn plan_options(opts: &Options) -> Options {
    Options {
        prune: opts.prune,
        leaf_size: opts.leaf_size,
        stall_splits: opts.stall_splits,
        lower_bound: opts.lower_bound.clone(),
        proof: opts.proof,
        threads: 1,
        ..Options::default()
    }
}

impl TaskPlan {
    /// The plan of about `count` tasks for `points` (module doc). The stop rules, threads,
    /// [`Options::separating`] and [`Options::collect_above`] of `opts` play no part. The
    /// plan keeps the points (an `Arc`, so a caller that has one shares it; a slice is copied).
    ///
    /// # Errors
    /// [`TaskError::Engine`] for no points, [`TaskError::Count`] for a count of 0 or above
    /// [`MAX_TASKS`].
    pub fn new(
        points: impl Into<Arc<[Point]>>,
        opts: &Options,
        count: usize,
    ) -> Result<Self, TaskError> {
        let points: Arc<[Point]> = points.into();
        if points.is_empty() {
            return Err(EngineError::EmptyInput.into());
        }
        if count == 0 || count > MAX_TASKS {
            return Err(TaskError::Count(count));
        }
        let opts = plan_options(opts);
        let set = primal_sweep::Multiset::new(&points);
        let distinct = set.distinct().len();
        let shared = Shared::new(&opts);
        let roots = Family::BOTH.map(Cell::root);
        let mut first = first_phase(set.distinct(), &points, &roots, &opts, &shared, opts.prune);
        drop(set);
        let bases = ordered_tasks(std::mem::take(&mut first.tasks));
        let n = points.len();
        let mut plan = TaskPlan {
            all: points,
            opts,
            first,
            bases: Vec::new(),
            tasks: Vec::new(),
            sweep_parts: None,
        };
        if shared.give_up.load(Ordering::Relaxed) {
            // Parts of at least SWEEP_PART_PIVOTS pivots: each part also sweeps the six
            // corner lines and sets up its pivots, a cost that must stay small.
            plan.sweep_parts = Some(count.min(distinct / SWEEP_PART_PIVOTS).max(1));
            return Ok(plan);
        }
        let refined = refine::refine_to(n, &plan.opts, &bases, count, &shared);
        plan.tasks = refined.tasks;
        if let (Some(all), Some(cells)) = (&mut plan.first.terminals, refined.terminals) {
            all.extend(cells);
        }
        plan.first.stats.add(&refined.stats);
        plan.tasks.sort_by(|a, b| {
            b.ub.total_cmp(&a.ub)
                .then_with(|| cell_key(&a.cell).cmp(&cell_key(&b.cell)))
        });
        plan.bases = bases;
        Ok(plan)
    }

    /// The number of tasks.
    pub fn len(&self) -> usize {
        self.sweep_parts.unwrap_or(self.tasks.len())
    }

    /// True when there are none (every line was decided by the plan itself).
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Whether pruning does not pay on these points and the tasks are parts of the sweep.
    pub fn sweeps(&self) -> bool {
        self.sweep_parts.is_some()
    }

    /// The points of the plan.
    pub fn points(&self) -> &[Point] {
        &self.all
    }

    /// Task `index`, as handed out.
    ///
    /// # Errors
    /// [`TaskError::Index`] for no such task.
    pub fn info(&self, index: usize) -> Result<TaskInfo, TaskError> {
        let count = self.len();
        if index >= count {
            return Err(TaskError::Index { index, count });
        }
        Ok(match self.sweep_parts {
            Some(k) => TaskInfo {
                index,
                cell: Cell::root(Family::Shallow),
                ub: 1.0,
                estimate: (self.all.len() / k) as u64 + 1,
            },
            None => {
                let t = &self.tasks[index];
                TaskInfo {
                    index,
                    cell: t.cell,
                    ub: t.ub,
                    estimate: t.points as u64,
                }
            }
        })
    }

    /// Every task, in the plan's order.
    pub fn tasks(&self) -> Vec<TaskInfo> {
        (0..self.len()).filter_map(|i| self.info(i).ok()).collect()
    }

    /// The tasks split into `parts` groups of about equal estimated cost: each task, in
    /// decreasing order of its estimate (ties by index), to the group of least cost so far
    /// (ties to the lowest group). A fixed rule: every process gets the same groups.
    pub fn assign(&self, parts: usize) -> Vec<Vec<usize>> {
        let mut groups: Vec<Vec<usize>> = vec![Vec::new(); parts];
        if parts == 0 {
            return groups;
        }
        let mut order = self.tasks();
        order.sort_by(|a, b| b.estimate.cmp(&a.estimate).then(a.index.cmp(&b.index)));
        let mut cost = vec![0u64; parts];
        for t in order {
            let g = (0..parts).min_by_key(|&g| (cost[g], g)).unwrap_or(0);
            cost[g] += t.estimate.max(1);
            groups[g].push(t.index);
        }
        for g in &mut groups {
            g.sort_unstable();
        }
        groups
    }

    /// Runs the tasks `indices` (on [`RunTasks::threads`], sharing their best line), calling
    /// `on_done` with each result as it finishes or stops (from the worker threads; a stopped
    /// task's [`TaskResult::open`] is set); returns the results in the order of `indices`.
    ///
    /// # Errors
    /// [`TaskError::Index`] or [`TaskError::Duplicate`] for indices that name no task or one
    /// twice; [`TaskError::Engine`] if the sweep fails.
    pub fn run(
        &self,
        indices: &[usize],
        run: &RunTasks,
        on_done: &(dyn Fn(&TaskResult) + Sync),
    ) -> Result<Vec<TaskResult>, TaskError> {
        check_indices(indices, self.len())?;
        let mut opts = self.opts.clone();
        opts.lower_bound = max_bound(opts.lower_bound.take(), run.lower_bound.clone());
        opts.stop = run.stop.clone();
        opts.progress = run.progress.clone();
        opts.deadline = run.deadline;
        opts.gap = run.gap;
        opts.gap_relative = run.gap_relative;
        if let Some(k) = self.sweep_parts {
            return self.run_sweep_parts(indices, k, &opts, run.threads, on_done);
        }
        let mut shared = Shared::new(&opts);
        shared.open = indices
            .iter()
            .map(|&i| AtomicU64::new(self.tasks[i].ub.to_bits()))
            .collect();
        let level = lower_bound_f64(&opts);
        let jobs: Vec<(usize, usize)> = indices.iter().copied().enumerate().collect();
        let run_one = |(slot, index): (usize, usize)| {
            let r = self.run_task(index, slot, &opts, &shared, level);
            on_done(&r);
            r
        };
        Ok(map_in_order(run.threads, jobs, run_one))
    }

    fn run_task(
        &self,
        index: usize,
        slot: usize,
        opts: &Options,
        shared: &Shared,
        level: f64,
    ) -> TaskResult {
        let t = &self.tasks[index];
        if opts
            .stop
            .as_ref()
            .is_some_and(|s| s.load(Ordering::Relaxed))
        {
            return TaskResult {
                index,
                best: None,
                swept: None,
                stats: BoundStats::default(),
                level,
                open: Some(t.ub),
                fragment: None,
            };
        }
        let mut s = Search::new(self.all.len(), opts, shared);
        s.slot = Some(slot);
        let points = self.descend(t, &mut s.tracker.stats.classifications);
        s.push_root(t.cell, &points, t.below, t.und, t.stall);
        drop(points);
        let done = s.run();
        let open = (!done).then(|| s.open_bound());
        let fragment = s.terminals.take().filter(|_| done);
        let Tracker { max, stats, .. } = s.tracker;
        TaskResult {
            index,
            best: max.best().copied(),
            swept: None,
            stats,
            level,
            open,
            fragment,
        }
    }

    /// The undecided points of task `t`: its first-phase ancestor's, classified down the
    /// halvings to its cell (the rule of [`Frame::halve`], one half kept at each).
    fn descend(&self, t: &Planned, classifications: &mut u64) -> Soa {
        let base = &self.bases[t.base];
        let nf = self.all.len() as f64;
        let mut arena = base.points.clone();
        let mut f = Frame::new(
            base.cell,
            (0, base.points.len()),
            (base.below, base.und),
            base.stall,
            nf,
        );
        while f.cell != t.cell {
            let Some(along_u) = f.cell.split_axis() else {
                break;
            };
            let [lo, hi] = f.halve(&mut arena, along_u, nf);
            *classifications += 2 * f.len as u64;
            let next = if contains(&hi.cell, &t.cell) { hi } else { lo };
            arena.copy_within(next.off, next.len, 0);
            f = Frame { off: 0, ..next };
        }
        arena.resize(f.len);
        arena
    }

    fn run_sweep_parts(
        &self,
        indices: &[usize],
        k: usize,
        opts: &Options,
        threads: usize,
        on_done: &(dyn Fn(&TaskResult) + Sync),
    ) -> Result<Vec<TaskResult>, TaskError> {
        let halt = AtomicBool::new(false);
        let stop = opts.stop.clone();
        let part = |index: usize| -> Result<TaskResult, EngineError> {
            let swept =
                primal_sweep::sweep_part_until(&self.all, Some((index, k)), 1, &halt, |_, _| {
                    if stop.as_ref().is_some_and(|s| s.load(Ordering::Relaxed)) {
                        halt.store(true, Ordering::Relaxed);
                    }
                })?;
            let stats = BoundStats {
                sweep_fallback: true,
                offered: swept.as_ref().map_or(0, |r| r.stats.candidates),
                exact_evaluations: swept.as_ref().map_or(0, |r| r.stats.exact_evaluations),
                ..BoundStats::default()
            };
            let r = TaskResult {
                index,
                best: None,
                open: swept.is_none().then_some(1.0),
                swept: swept.map(|r| r.certificate),
                stats,
                level: 0.0,
                fragment: None,
            };
            on_done(&r);
            Ok(r)
        };
        map_in_order(threads, indices.to_vec(), part)
            .into_iter()
            .map(|r| r.map_err(TaskError::Engine))
            .collect()
    }
}

/// Whether the cell `outer` holds the cell `inner` (same family, its corners inside).
fn contains(outer: &Cell, inner: &Cell) -> bool {
    outer.family == inner.family
        && outer.u[0] <= inner.u[0]
        && inner.u[1] <= outer.u[1]
        && outer.v[0] <= inner.v[0]
        && inner.v[1] <= outer.v[1]
}

fn max_bound(a: Option<BigRational>, b: Option<BigRational>) -> Option<BigRational> {
    match (a, b) {
        (Some(a), Some(b)) => Some(a.max(b)),
        (a, b) => a.or(b),
    }
}

fn check_indices(indices: &[usize], count: usize) -> Result<(), TaskError> {
    let mut seen = vec![false; count];
    for &index in indices {
        let slot = seen
            .get_mut(index)
            .ok_or(TaskError::Index { index, count })?;
        if std::mem::replace(slot, true) {
            return Err(TaskError::Duplicate(index));
        }
    }
    Ok(())
}

fn missing(indices: &[usize], count: usize) -> Option<usize> {
    let mut seen = vec![false; count];
    for &i in indices {
        seen[i] = true;
    }
    seen.iter().position(|&s| !s)
}
