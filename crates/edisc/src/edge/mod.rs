//! The edge discrepancy of a point set: [`edge`] runs the engine the options choose and
//! returns an [`EdgeReport`], a typed value that front ends render (text) or serialize
//! ([`EdgeReport::to_json`], the `edisc edge --json` object).

mod options;
mod report;

pub use options::{EdgeOptions, Gap, MAX_TIME_LIMIT, Plan, RmsOptions};
pub use report::{EdgeReport, Outcome};

use crate::certjson::TasksJson;
use crate::engine::Engine;
use crate::error::Error;
use crate::hooks::{Hooks, Phase};
use crate::tasks::TaskDriver;
use edge_core::{EdgeDiscrepancy, EngineError};
use geom_predicates::Point;
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::time::Instant;

/// Computes the edge discrepancy of `points` as `opts` say (checked first by
/// [`EdgeOptions::validate`], whose notes go to [`Hooks::note`]), writing the proof of
/// maximality when asked. Progress and stopping go through `hooks`.
///
/// ```
/// use edisc::{EdgeOptions, Hooks};
/// use geom_predicates::Point;
/// let pts = [Point::new(0.25, 0.25).unwrap(), Point::new(0.75, 0.5).unwrap()];
/// let r = edisc::edge(&pts, &EdgeOptions::default(), &Hooks::default()).unwrap();
/// assert!(r.is_exact());
/// assert_eq!(r.to_json().engine, "bound");
/// ```
///
/// # Errors
/// [`Error::Option`] for options refused, [`Error::Engine`] when the engine refuses the points,
/// [`Error::Write`] when the proof cannot be written. A `lower_bound` above the value is not
/// an error: the report says so ([`EdgeReport::refutation`]).
pub fn edge(points: &[Point], opts: &EdgeOptions, hooks: &Hooks) -> Result<EdgeReport, Error> {
    let plan = opts.validate(points.len())?;
    for note in &plan.notes {
        hooks.note(note);
    }
    let t = Instant::now();
    let outcome = run_engine(points, opts, &plan, hooks)?;
    finish_report(
        points,
        opts,
        plan.engine,
        outcome,
        t.elapsed().as_secs_f64(),
    )
}

/// The report of an engine's outcome: the proof written and the RMS estimated, when asked for.
/// Every run of [`edge`] ends here, and so does a run whose tasks ran elsewhere
/// ([`crate::tasks::TaskDriver::report`]).
pub(crate) fn finish_report(
    points: &[Point],
    opts: &EdgeOptions,
    engine: Engine,
    outcome: Outcome,
    seconds: f64,
) -> Result<EdgeReport, Error> {
    let mut report = EdgeReport {
        engine,
        outcome,
        seconds,
        shard: opts.shard,
        lower_bound: opts.lower_bound.clone(),
        proof: None,
        rms: None,
    };
    if let Some(path) = &opts.proof
        && report.refutation().is_none()
        && let Outcome::Bound { outcome, .. } = &mut report.outcome
    {
        report.proof = Some(crate::proof::write(path, outcome)?);
    }
    if let Some(rms) = &opts.rms {
        report.rms = Some((crate::rms::estimate(points, rms)?, *rms));
    }
    Ok(report)
}

/// Runs the engine of `plan`.
fn run_engine(
    points: &[Point],
    opts: &EdgeOptions,
    plan: &Plan,
    hooks: &Hooks,
) -> Result<Outcome, Error> {
    // The engines that stop read this flag: the caller's, or one never raised.
    let never = AtomicBool::new(false);
    let stop = hooks.stop.as_deref().unwrap_or(&never);
    let exact = |r: Result<Option<EdgeDiscrepancy>, EngineError>| {
        r?.map(Outcome::Exact).ok_or(Error::Stopped)
    };
    match plan.engine {
        Engine::Naive => exact(primal_sweep::naive_until(points, stop, |done, total| {
            hooks.work(Phase::NaiveLines, done, total);
        })),
        Engine::Dual => exact(dual_arrangement::edge_discrepancy_until(
            points,
            &dual_arrangement::Options {
                memory_limit: plan.memory_limit,
            },
            stop,
            |phase, done, total| {
                let phase = match phase {
                    dual_arrangement::Phase::Build => Phase::DualBuild,
                    dual_arrangement::Phase::Evaluate => Phase::DualEvaluate,
                };
                hooks.work(phase, done, total);
            },
        )),
        Engine::Sweep => exact(primal_sweep::sweep_threads_until(
            points,
            plan.threads,
            stop,
            |done: usize, total: usize| {
                hooks.work(Phase::SweepPivots, done as u64, total as u64);
            },
        )),
        Engine::Float => Ok(Outcome::Float(primal_sweep::float_sweep_with_progress(
            points,
            |done, total| hooks.work(Phase::FloatPivots, done, total),
        )?)),
        Engine::Bound => {
            let o = bound_options(opts, plan, hooks);
            let mut tasks = None;
            let outcome = match opts.shard {
                None if opts.by_tasks() => {
                    let (outcome, t) = by_tasks(points, opts, &o, hooks)?;
                    tasks = Some(t);
                    outcome
                }
                None => line_bound::bound_with(points, &o)?,
                Some((i, k)) => line_bound::bound_shard(points, i, k, &o).map_err(|e| match e {
                    line_bound::ShardOrEngineError::Engine(e) => Error::Engine(e),
                    line_bound::ShardOrEngineError::Shard(e) => {
                        unreachable!("bug: shard {i}/{k} passed validate: {e}")
                    }
                })?,
            };
            Ok(Outcome::Bound {
                outcome: Box::new(outcome),
                points_hash: line_bound::hash::points_hash(points),
                tasks,
            })
        }
    }
}

/// The bound engine by tasks, resuming from and recording into the checkpoint if one is given
/// (`crate::tasks`).
fn by_tasks(
    points: &[Point],
    opts: &EdgeOptions,
    o: &line_bound::Options,
    hooks: &Hooks,
) -> Result<(line_bound::BoundOutcome, TasksJson), Error> {
    let mut driver = TaskDriver::new(points, o, opts.task_count(), opts.checkpoint.as_deref())?;
    let total = driver.plan().len() as u64;
    if driver.resumed() > 0 {
        hooks.note(
            &crate::error::Note::about(crate::error::Opt::Checkpoint).text(format!(
                "resuming: {} of {total} tasks were already done",
                driver.resumed()
            )),
        );
    }
    let done = AtomicU64::new(driver.done() as u64);
    hooks.work(Phase::Tasks, done.load(Ordering::Relaxed), total);
    let run = line_bound::tasks::RunTasks {
        lower_bound: None,
        threads: o.threads,
        stop: o.stop.clone(),
        progress: o.progress.clone(),
        deadline: o.deadline,
        gap: o.gap,
        gap_relative: o.gap_relative,
    };
    driver.run_pending(&run, &|| {
        let d = done.fetch_add(1, Ordering::Relaxed) + 1;
        hooks.work(Phase::Tasks, d, total);
    })?;
    let tasks = TasksJson {
        count: driver.plan().len(),
        resumed: driver.resumed(),
    };
    Ok((driver.finish()?, tasks))
}

/// The bound engine's options for a run with `opts`, resolved as `plan`.
pub(crate) fn bound_options(opts: &EdgeOptions, plan: &Plan, hooks: &Hooks) -> line_bound::Options {
    line_bound::Options {
        deadline: plan.time_limit.map(|d| Instant::now() + d),
        gap: match opts.gap {
            Some(Gap::Absolute(g)) => Some(g),
            _ => None,
        },
        gap_relative: match opts.gap {
            Some(Gap::Relative(r)) => Some(r),
            _ => None,
        },
        threads: plan.threads,
        lower_bound: opts.lower_bound.clone(),
        proof: opts.proof.is_some(),
        progress: hooks.interval_fn(),
        stop: hooks.stop.clone(),
        kernel: plan.kernel,
        ..line_bound::Options::default()
    }
}
