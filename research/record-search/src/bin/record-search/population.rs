//! Population annealing for the records table ([`record_search::population`]): `R` Metropolis
//! chains cooled together and resampled by their Boltzmann weights, every set evaluated exactly.
//!
//! ```text
//! cargo run --release -p record-search --example population -- N R STEPS MOVES SEED [OUT] [key=value ...]
//! ```
//!
//! Keys: `t0` (first temperature, default `0.01`), `t1` (last, `1e-6`), `sigma` (first step,
//! `0.05`), `target` (acceptance rate, `0.4`), `bits` (the `2^-bits` grid, `30`), `start` (a
//! start pattern of `examples/start_spec` copied into every chain; default a fresh uniform set
//! per chain). Ten progress lines go to standard error; the result line (start and best `D`,
//! exact and f64, the budget) to standard output, the best set (shortest round-trip decimals)
//! to `OUT`, and the final population's lowest chain to `OUT.last`.
use geom_predicates::exact::to_f64;
use record_search::population::{PopulationParams, population_anneal};
#[path = "start_spec/mod.rs"]
mod start_spec;
use start_spec::{start_pattern, write_points};

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    if args.len() < 5 {
        eprintln!("usage: population N R STEPS MOVES SEED [OUT] [key=value ...]");
        std::process::exit(2);
    }
    let num = |k: usize, what: &str| -> u64 {
        args[k]
            .parse()
            .unwrap_or_else(|_| panic!("{what}: not a number"))
    };
    let mut p = PopulationParams {
        n: num(0, "N") as usize,
        chains: num(1, "R") as usize,
        steps: num(2, "STEPS") as usize,
        moves: num(3, "MOVES"),
        seed: num(4, "SEED"),
        ..PopulationParams::default()
    };
    let (mut out, mut start) = (None, None);
    for a in &args[5..] {
        let parse = |v: &str| {
            v.parse::<f64>()
                .unwrap_or_else(|_| panic!("bad value in {a}"))
        };
        match a.split_once('=') {
            Some(("t0", v)) => p.t0 = parse(v),
            Some(("t1", v)) => p.t1 = parse(v),
            Some(("sigma", v)) => p.sigma = parse(v),
            Some(("target", v)) => p.target = parse(v),
            Some(("bits", v)) => p.grid_bits = v.parse().expect("bits: an integer"),
            Some(("start", v)) => start = Some(v.to_string()),
            Some((k, _)) => panic!("unknown parameter {k}"),
            None => out = Some(a.clone()),
        }
    }
    let start_points = start.as_deref().map(|s| start_pattern(p.n, s));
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
    })
    .unwrap_or_else(|e| panic!("{e}"));
    let d = &r.discrepancy.certificate.value;
    println!(
        "population n={} R={} steps={} moves={} seed={} start={} D_start={:.6} D={:.8} ({d}) \
         below_0.125={:.2}% iterations={} evaluations={} accepted={} seconds={:.1} t0={} t1={} bits={}",
        r.points.len(),
        p.chains,
        p.steps,
        p.moves,
        p.seed,
        start.as_deref().unwrap_or("uniform"),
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
        write_points(&path, &r.points);
        // The final population's lowest chain, which differs from the best set when the run
        // started from a set it did not improve on: the input of a polish (basin hopping).
        let last = r
            .chains
            .iter()
            .min_by(|a, b| a.d.cmp(&b.d))
            .expect("R >= 1");
        write_points(&format!("{path}.last"), &last.points);
    }
}
