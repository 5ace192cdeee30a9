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
use crate::start::{Error, StartSpec, Switch, out_path, write_points};
use record_search::{AnnealParams, anneal};
use std::time::Instant;

/// `record-search anneal`: threshold accepting on the off-line search's line table.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Points of the pattern.
    n: usize,
    /// The start pattern (jittered:S, halton, grid, uniform:S, lattice:..., file:PATH).
    start: StartSpec,
    /// Moves proposed.
    iterations: u64,
    /// Seed of the moves.
    seed: u64,
    /// Where to write the best pattern.
    #[arg(value_parser = out_path)]
    out: Option<String>,
    /// Stages of the schedule (`AnnealParams::stages`).
    #[arg(long, default_value_t = AnnealParams::default().stages)]
    stages: u32,
    /// The first stage's slack, in units of 1/N (`slack_start`).
    #[arg(long, default_value_t = AnnealParams::default().slack_start)]
    slack: f64,
    /// The first stage's step, in units of 1/sqrt(N) (`step_start`).
    #[arg(long, default_value_t = AnnealParams::default().step_start)]
    step0: f64,
    /// The last stage's step, in units of 1/sqrt(N) (`step_end`).
    #[arg(long, default_value_t = AnnealParams::default().step_end)]
    step1: f64,
    /// The fraction of moves aimed at near-maximum lines (`aimed_fraction`).
    #[arg(long, default_value_t = AnnealParams::default().aimed_fraction)]
    aimed: f64,
    /// How many near-maximum lines the aimed moves choose from (`near_lines`).
    #[arg(long, default_value_t = AnnealParams::default().near_lines)]
    near: usize,
    /// New coordinates are multiples of 2^-bits (`grid_bits`).
    #[arg(long, default_value_t = AnnealParams::default().grid_bits)]
    bits: u32,
    /// 1: start every stage from the best pattern so far (`reset_to_best`).
    #[arg(long, value_name = "0|1")]
    #[arg(default_value_t = Switch(AnnealParams::default().reset_to_best))]
    reset: Switch,
}

/// Runs the search and prints its result line.
pub fn run(args: Args) -> Result<(), Error> {
    let n = args.n;
    let start = args.start.pattern(n)?;
    let params = AnnealParams {
        iterations: args.iterations,
        seed: args.seed,
        stages: args.stages,
        slack_start: args.slack,
        step_start: args.step0,
        step_end: args.step1,
        aimed_fraction: args.aimed,
        near_lines: args.near,
        grid_bits: args.bits,
        reset_to_best: args.reset.0,
    };
    let t = Instant::now();
    let r = anneal(start, &params)?;
    let f = geom_predicates::exact::to_f64;
    println!(
        "anneal n={n} start={} D_start={:.6} D={:.6} ({}) iterations={} accepted={} \
         evaluations={} seconds={:.2} improvements={} params={params:?}",
        args.start,
        f(&r.start),
        f(&r.discrepancy.certificate.value),
        r.discrepancy.certificate.value,
        r.budget.iterations,
        r.budget.accepted,
        r.budget.evaluations,
        t.elapsed().as_secs_f64(),
        r.trace.len() - 1,
    );
    if let Some(path) = args.out {
        write_points(&path, &r.points)?;
    }
    Ok(())
}
