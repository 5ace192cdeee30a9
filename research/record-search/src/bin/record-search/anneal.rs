//! Runs one threshold-accepting search ([`record_search::anneal`]) and writes its best pattern.
//!
//! ```text
//! record-search anneal N START ITERATIONS SEED [OUT] [--stages K] [--slack S] [--step0 A]
//!     [--step1 B] [--aimed F] [--near L] [--bits G] [--reset 0|1]
//! ```
//!
//! `START` is a start pattern (`start.rs`: `jittered:S`, `halton`, `grid`, `uniform:S`,
//! `lattice:ANGLE,SHEAR,ASPECT,JITTER,S` or `file:PATH`). The options override
//! [`record_search::AnnealParams`] fields. Prints the start and final `D`, the budget and the
//! counters; writes the best pattern (shortest round-trip decimals) to `OUT`.
use crate::schedule::AnnealSchedule;
use crate::start::{Error, RunArgs, write_points};
use record_search::{AnnealParams, anneal};
use std::time::Instant;

/// `record-search anneal`: threshold accepting on the off-line search's line table.
#[derive(Debug, clap::Args)]
#[command(mut_arg("aimed", |a| {
    a.help("The fraction of moves aimed at near-maximum lines (`aimed_fraction`)")
}))]
pub struct Args {
    #[command(flatten)]
    run: RunArgs,
    #[command(flatten)]
    schedule: AnnealSchedule,
    /// How many near-maximum lines the aimed moves choose from (`near_lines`).
    #[arg(long, default_value_t = AnnealParams::default().near_lines)]
    near: usize,
}

/// Runs the search and prints its result line.
pub fn run(args: Args) -> Result<(), Error> {
    let n = args.run.n;
    let start = args.run.start_pattern()?;
    let params = args.schedule.apply(AnnealParams {
        iterations: args.run.iterations,
        seed: args.run.seed,
        near_lines: args.near,
        ..AnnealParams::default()
    });
    let t = Instant::now();
    let r = anneal(start, &params)?;
    let f = geom_predicates::exact::to_f64;
    println!(
        "anneal n={n} start={} D_start={:.6} D={:.6} ({}) iterations={} accepted={} \
         evaluations={} seconds={:.2} improvements={} params={params:?}",
        args.run.start,
        f(&r.start),
        f(&r.discrepancy.certificate.value),
        r.discrepancy.certificate.value,
        r.budget.iterations,
        r.budget.accepted,
        r.budget.evaluations,
        t.elapsed().as_secs_f64(),
        r.trace.len() - 1,
    );
    if let Some(path) = args.run.out {
        write_points(&path, &r.points)?;
    }
    Ok(())
}
