//! Runs the minimax descent ([`record_search::minimax()`]) from a start and writes its result.
//!
//! ```text
//! record-search minimax N START ROUNDS [OUT] [--level L] [--radius R] [--guard G]
//!     [--one_sided 0|1] [--ipm_vars V] [--fo_vars V] [--fo_iters I] [--bits B] [--threads T]
//! ```
//!
//! `START` as in `bound_anneal` (`file:PATH`, `jittered:S`, ...). The options override
//! [`record_search::MinimaxParams`] fields (`--ipm_vars` is `interior_point_vars`, `--fo_vars`
//! `first_order_vars`, `--fo_iters` `first_order_iterations`, `--bits` `grid_bits`). Prints each
//! accepted round to stderr (and writes its pattern to `OUT.partial`), then the start and final
//! `D`, the time and the counters; writes the final pattern (shortest round-trip decimals) to
//! `OUT`.
use crate::start::{Error, StartSpec, Switch, out_path, write_points};
use record_search::{MinimaxParams, minimax_observed};
use std::time::Instant;

/// `record-search minimax`: every point moved at once by a linear program, decided exactly.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Points of the pattern.
    n: usize,
    /// The start pattern (jittered:S, halton, grid, uniform:S, lattice:..., file:PATH).
    start: StartSpec,
    /// Steps proposed.
    rounds: u32,
    /// Where to write the final pattern (and OUT.partial after each accepted round).
    #[arg(value_parser = out_path)]
    out: Option<String>,
    /// The band's depth: lines with d >= (1 - level) D enter the model (`level`).
    #[arg(long, default_value_t = MinimaxParams::default().level)]
    level: f64,
    /// The first trust radius, in units of 1/N (`radius`).
    #[arg(long, default_value_t = MinimaxParams::default().radius)]
    radius: f64,
    /// Other points within guard * r of a turning band line keep their side (`guard`).
    #[arg(long, default_value_t = MinimaxParams::default().guard)]
    guard: f64,
    /// 1: guard only the crossings that raise a line (`one_sided`).
    #[arg(long = "one_sided", value_name = "0|1")]
    #[arg(default_value_t = Switch(MinimaxParams::default().one_sided))]
    one_sided: Switch,
    /// Programs with at most this many variables go to the interior point
    /// (`interior_point_vars`).
    #[arg(long = "ipm_vars", default_value_t = MinimaxParams::default().interior_point_vars)]
    interior_point_vars: usize,
    /// Programs with more than this many variables go to the first-order method
    /// (`first_order_vars`).
    #[arg(long = "fo_vars", default_value_t = MinimaxParams::default().first_order_vars)]
    first_order_vars: usize,
    /// The first-order method's iteration budget per program (`first_order_iterations`).
    #[arg(long = "fo_iters", default_value_t = MinimaxParams::default().first_order_iterations)]
    first_order_iterations: usize,
    /// New coordinates are multiples of 2^-bits (`grid_bits`).
    #[arg(long, default_value_t = MinimaxParams::default().grid_bits)]
    bits: u32,
    /// Engine threads, 0 for all cores (`threads`).
    #[arg(long, default_value_t = MinimaxParams::default().threads)]
    threads: usize,
}

/// Runs the descent and prints its result line.
pub fn run(args: Args) -> Result<(), Error> {
    let n = args.n;
    let start = args.start.pattern(n)?;
    let params = MinimaxParams {
        rounds: args.rounds,
        level: args.level,
        radius: args.radius,
        guard: args.guard,
        one_sided: args.one_sided.0,
        interior_point_vars: args.interior_point_vars,
        first_order_vars: args.first_order_vars,
        first_order_iterations: args.first_order_iterations,
        grid_bits: args.bits,
        threads: args.threads,
    };
    let out = args.out;
    let f = geom_predicates::exact::to_f64;
    let t = Instant::now();
    let r = minimax_observed(start, &params, |round, pts, d, s| {
        eprintln!(
            "round={round} D={:.8} t={:.1}s accepted={} lines={} constraints={} lp={:.1}s \
             engine={:.1}s radius={:.3}",
            f(d),
            t.elapsed().as_secs_f64(),
            s.accepted,
            s.band_lines,
            s.constraints,
            s.lp_seconds,
            s.engine_seconds,
            s.radius
        );
        // A failed snapshot does not stop the run: the final write reports the path.
        if let Some(path) = &out
            && let Err(e) = write_points(&format!("{path}.partial"), pts)
        {
            eprintln!("record-search: {e}");
        }
    })?;
    println!(
        "minimax n={n} start={} D_start={:.8} D={:.8} ({}) D*N^(3/4)={:.4} rounds={} \
         seconds={:.2} stats={:?} params={params:?}",
        args.start,
        f(&r.trace[0].d),
        f(&r.discrepancy.certificate.value),
        r.discrepancy.certificate.value,
        f(&r.discrepancy.certificate.value) * (n as f64).powf(0.75),
        params.rounds,
        t.elapsed().as_secs_f64(),
        r.stats,
    );
    if let Some(path) = out {
        write_points(&path, &r.points)?;
    }
    Ok(())
}
