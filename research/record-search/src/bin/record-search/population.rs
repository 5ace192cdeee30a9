//! Population annealing for the records table ([`record_search::population`]): `R` Metropolis
//! chains cooled together and resampled by their Boltzmann weights, every set evaluated exactly.
//!
//! ```text
//! record-search population N R STEPS MOVES SEED [OUT] [--t0 T] [--t1 T] [--sigma S]
//!     [--target A] [--bits B] [--start START]
//! ```
//!
//! The options override [`record_search::population::PopulationParams`] fields (`--bits` is
//! `grid_bits`); `--start` is a start pattern (`start.rs`) copied into every chain (by default
//! a fresh uniform set per chain). Ten progress lines go to standard error; the result line
//! (start and best `D`, exact and f64, the budget) to standard output, the best set (shortest
//! round-trip decimals) to `OUT`, and the final population's lowest chain to `OUT.last`.
use crate::start::{Error, StartSpec, out_path, write_points};
use geom_predicates::exact::to_f64;
use record_search::population::{PopulationParams, population_anneal};

/// `record-search population`: population annealing for small N.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Points per set (a file start gives its own).
    n: usize,
    /// Chains in the population, R.
    chains: usize,
    /// Temperature steps.
    steps: usize,
    /// Metropolis moves of each chain at each temperature.
    moves: u64,
    /// The seed of the whole run.
    seed: u64,
    /// Where to write the best set (and OUT.last, the final population's lowest chain).
    #[arg(value_parser = out_path)]
    out: Option<String>,
    /// The first temperature (`t0`).
    #[arg(long, default_value_t = PopulationParams::default().t0)]
    t0: f64,
    /// The last temperature (`t1`).
    #[arg(long, default_value_t = PopulationParams::default().t1)]
    t1: f64,
    /// The first step deviation (`sigma`).
    #[arg(long, default_value_t = PopulationParams::default().sigma)]
    sigma: f64,
    /// The acceptance rate the step is adapted to (`target`).
    #[arg(long, default_value_t = PopulationParams::default().target)]
    target: f64,
    /// Coordinates are multiples of 2^-bits (`grid_bits`).
    #[arg(long, default_value_t = PopulationParams::default().grid_bits)]
    bits: u32,
    /// A start pattern copied into every chain (default: a fresh uniform set per chain).
    #[arg(long)]
    start: Option<StartSpec>,
}

/// Runs the population and prints its result line.
pub fn run(args: Args) -> Result<(), Error> {
    let p = PopulationParams {
        n: args.n,
        chains: args.chains,
        steps: args.steps,
        moves: args.moves,
        t0: args.t0,
        t1: args.t1,
        sigma: args.sigma,
        target: args.target,
        grid_bits: args.bits,
        seed: args.seed,
    };
    let (out, start) = (args.out, args.start);
    let start_points = start.as_ref().map(|s| s.points(p.n)).transpose()?;
    let every = (p.steps / 10).max(1);
    let r = population_anneal(start_points.as_deref(), &p, |s| {
        if (s.step + 1) % every == 0 {
            let min = s
                .chains
                .iter()
                .map(|c| to_f64(&c.d))
                .fold(f64::INFINITY, f64::min);
            let mean = s.chains.iter().map(|c| to_f64(&c.d)).sum::<f64>() / s.chains.len() as f64;
            eprintln!(
                "step {}/{}: T={:.2e} best={:.7} population min={min:.7} mean={mean:.7} \
                 families={} acceptance={:.2} sigma={:.2e}",
                s.step + 1,
                p.steps,
                s.temperature,
                to_f64(s.best),
                s.families,
                s.acceptance,
                s.sigma
            );
        }
    })?;
    let d = &r.discrepancy.certificate.value;
    println!(
        "population n={} R={} steps={} moves={} seed={} start={} D_start={:.6} D={:.8} ({d}) \
         below_0.125={:.2}% iterations={} evaluations={} accepted={} seconds={:.1} t0={} t1={} bits={}",
        r.points.len(),
        p.chains,
        p.steps,
        p.moves,
        p.seed,
        start.map_or("uniform".to_string(), |s| s.to_string()),
        to_f64(&r.start_best),
        to_f64(d),
        100.0 * (1.0 - to_f64(d) / 0.125),
        r.budget.iterations,
        r.budget.evaluations,
        r.budget.accepted,
        r.budget.seconds,
        p.t0,
        p.t1,
        p.grid_bits,
    );
    if let Some(path) = out {
        write_points(&path, &r.points)?;
        // The final population's lowest chain, which differs from the best set when the run
        // started from a set it did not improve on: the input of a polish (basin hopping).
        let last = r
            .chains
            .iter()
            .min_by(|a, b| a.d.cmp(&b.d))
            .expect("R >= 1");
        write_points(&format!("{path}.last"), &last.points)?;
    }
    Ok(())
}
