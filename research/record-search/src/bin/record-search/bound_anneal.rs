//! Runs one threshold-accepting search on the branch-and-bound engine
//! ([`record_search::bound_anneal()`]) and writes its best pattern.
//!
//! ```text
//! record-search bound_anneal N START ITERATIONS SEED [OUT] [--stages K] [--slack S]
//!     [--step0 A] [--step1 B] [--aimed F] [--pool P] [--bits G] [--reset 0|1]
//!     [--region 0|1] [--worst W] [--threads T] [--band B]
//! ```
//!
//! `START` is a start pattern (`start.rs`: `jittered:S`, `halton`, `grid`, `uniform:S`,
//! `lattice:ANGLE,SHEAR,ASPECT,JITTER,S` or `file:PATH`); with `ITERATIONS = 0` it only prints
//! the start's exact `D`. The options override [`record_search::BoundAnnealParams`] fields
//! (`--region` is `region_tests`, `--worst` `worst_share`). Prints progress to stderr (every
//! 1000 iterations), the start and final `D`, the budget and the counters; writes the best
//! pattern (shortest round-trip decimals) to `OUT` and the last accepted state to `OUT.last`
//! (the perturbation step of a basin-hopping chain: anneal, then polish with `minimax`), and
//! while it runs, the best so far to `OUT.partial` at most once a minute.
use crate::schedule::BoundAnnealSchedule;
use crate::start::{Error, RunArgs, Switch, write_points};
use record_search::{BoundAnnealParams, bound_anneal_observed};
use sampling_patterns::Point;
use std::time::Instant;

/// `record-search bound_anneal`: threshold accepting with the branch-and-bound engine's test.
#[derive(Debug, clap::Args)]
#[command(mut_arg("iterations", |a| {
    a.help("Moves proposed; 0 only prints the start's exact D")
}))]
#[command(mut_arg("out", |a| {
    a.help("Where to write the best pattern (and OUT.last, OUT.partial)")
}))]
#[command(mut_arg("aimed", |a| {
    a.help("The fraction of moves aimed at hot lines (`aimed_fraction`)")
}))]
pub struct Args {
    #[command(flatten)]
    run: RunArgs,
    #[command(flatten)]
    schedule: BoundAnnealSchedule,
    /// How many recent rejecting lines are kept as hot lines (`pool`).
    #[arg(long, default_value_t = BoundAnnealParams::default().pool)]
    pool: usize,
    /// 1: test a move that keeps the worst line over the lines between its two positions only
    /// (`region_tests`).
    #[arg(long, value_name = "0|1")]
    #[arg(default_value_t = Switch(BoundAnnealParams::default().region_tests))]
    region: Switch,
    /// The share of aimed moves aimed at the worst line (`worst_share`).
    #[arg(long, default_value_t = BoundAnnealParams::default().worst_share)]
    worst: f64,
    /// Threads of the full runs without a target, 0 for all cores (`threads`).
    #[arg(long, default_value_t = BoundAnnealParams::default().threads)]
    threads: usize,
    /// With region tests, the band's depth as a fraction of D, 0 for none (`band`).
    #[arg(long, default_value_t = BoundAnnealParams::default().band)]
    band: f64,
}

/// Runs the search (or evaluates the start) and prints its result line.
pub fn run(args: Args) -> Result<(), Error> {
    let n = args.run.n;
    let start = args.run.start_pattern()?;
    let f = geom_predicates::exact::to_f64;
    let t = Instant::now();
    if args.run.iterations == 0 {
        let opts = line_bound::Options {
            threads: 1,
            ..line_bound::Options::default()
        };
        let r = line_bound::bound_with(&start, &opts)?.result;
        println!(
            "start n={n} start={} D={:.8} D*N^(3/4)={:.4} seconds={:.3}",
            args.run.start,
            f(&r.certificate.value),
            f(&r.certificate.value) * (n as f64).powf(0.75),
            t.elapsed().as_secs_f64()
        );
        return Ok(());
    }
    let params = args.schedule.apply(BoundAnnealParams {
        iterations: args.run.iterations,
        seed: args.run.seed,
        pool: args.pool,
        region_tests: args.region.0,
        worst_share: args.worst,
        threads: args.threads,
        band: args.band,
        ..BoundAnnealParams::default()
    });
    let out = args.run.out;
    let mut best = f64::INFINITY;
    let (mut last_print, mut last_write) = (0u64, Instant::now());
    let (mut accepted, mut improved) = (0u64, false);
    let mut last: Vec<Point> = Vec::new();
    let r = bound_anneal_observed(start, &params, |it, pts, d| {
        accepted += 1;
        last.clear();
        last.extend_from_slice(pts);
        let v = f(d);
        if v < best {
            best = v;
            improved = true;
        }
        if it >= last_print + 1000 {
            last_print = it - it % 1000;
            eprintln!(
                "it={it} accepted={accepted} D={v:.8} best={best:.8} t={:.0}s",
                t.elapsed().as_secs_f64()
            );
        }
        // The current state is the best one when it just improved it.
        if improved
            && v == best
            && last_write.elapsed().as_secs() >= 60
            && let Some(path) = &out
        {
            // A failed snapshot does not stop the run: the final write reports the path.
            if let Err(e) = write_points(&format!("{path}.partial"), pts) {
                eprintln!("record-search: {e}");
            }
            last_write = Instant::now();
            improved = false;
        }
    })?;
    println!(
        "bound_anneal n={n} start={} D_start={:.8} D={:.8} ({}) D*N^(3/4)={:.4} iterations={} \
         accepted={} evaluations={} seconds={:.2} improvements={} stats={:?} params={params:?}",
        args.run.start,
        f(&r.start),
        f(&r.discrepancy.certificate.value),
        r.discrepancy.certificate.value,
        f(&r.discrepancy.certificate.value) * (n as f64).powf(0.75),
        r.budget.iterations,
        r.budget.accepted,
        r.budget.evaluations,
        t.elapsed().as_secs_f64(),
        r.trace.len() - 1,
        r.stats,
    );
    if let Some(path) = out {
        write_points(&path, &r.points)?;
        write_points(&format!("{path}.last"), &last)?;
    }
    Ok(())
}
