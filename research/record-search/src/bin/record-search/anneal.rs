//! Runs one threshold-accepting search ([`record_search::anneal`]) and writes its best pattern.
//!
//! ```text
//! cargo run --release -p record-search --example anneal -- N START ITERATIONS SEED [OUT] [key=value ...]
//! ```
//!
//! `START` is a start pattern (`examples/start_spec/mod.rs`: `jittered:S`, `halton`, `grid`,
//! `uniform:S`, `lattice:ANGLE,SHEAR,ASPECT,JITTER,S` or `file:PATH`). The optional `key=value` pairs override [`record_search::AnnealParams`]
//! fields: `stages`, `slack`, `step0`, `step1`, `aimed`, `near`, `bits`, `reset` (0/1). Prints the
//! start and final `D`, the budget and the counters; writes the best pattern (shortest
//! round-trip decimals) to `OUT`.
use record_search::{AnnealParams, anneal};
#[path = "start_spec/mod.rs"]
#[macro_use]
mod start_spec;
use start_spec::{start_pattern, write_points};
use std::time::Instant;

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    if args.len() < 4 {
        eprintln!("usage: anneal N START ITERATIONS SEED [OUT] [key=value ...]");
        std::process::exit(2);
    }
    let n: usize = args[0].parse().expect("N");
    let start = start_pattern(n, &args[1]);
    assert_eq!(start.len(), n, "the start has {} points", start.len());
    let mut params = AnnealParams {
        iterations: args[2].parse().expect("ITERATIONS"),
        seed: args[3].parse().expect("SEED"),
        ..AnnealParams::default()
    };
    let mut out = None;
    for a in &args[4..] {
        match a.split_once('=') {
            Some(("near", v)) => params.near_lines = v.parse().unwrap(),
            Some((k, v)) if set_schedule!(params, k, v) => {}
            Some((k, _)) => panic!("unknown parameter {k}"),
            None => out = Some(a.clone()),
        }
    }
    let t = Instant::now();
    let r = anneal(start, &params).expect("valid parameters");
    let f = geom_predicates::exact::to_f64;
    println!(
        "anneal n={n} start={} D_start={:.6} D={:.6} ({}) iterations={} accepted={} \
         evaluations={} seconds={:.2} improvements={} params={params:?}",
        args[1],
        f(&r.start),
        f(&r.discrepancy.certificate.value),
        r.discrepancy.certificate.value,
        r.budget.iterations,
        r.budget.accepted,
        r.budget.evaluations,
        t.elapsed().as_secs_f64(),
        r.trace.len() - 1,
    );
    if let Some(path) = out {
        write_points(&path, &r.points);
    }
}
