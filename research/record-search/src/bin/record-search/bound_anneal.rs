//! Runs one threshold-accepting search on the branch-and-bound engine
//! ([`record_search::bound_anneal()`]) and writes its best pattern.
//!
//! ```text
//! cargo run --release -p record-search --example bound_anneal -- N START ITERATIONS SEED [OUT] [key=value ...]
//! ```
//!
//! `START` is a start pattern (`examples/start_spec/mod.rs`: `jittered:S`, `halton`, `grid`,
//! `uniform:S`, `lattice:ANGLE,SHEAR,ASPECT,JITTER,S` or `file:PATH`); with `ITERATIONS = 0`
//! it only prints the start's exact `D`. The optional `key=value` pairs override
//! [`record_search::BoundAnnealParams`] fields: `stages`, `slack`, `step0`, `step1`, `aimed`,
//! `pool`, `bits`, `reset` (0/1), `region` (0/1: `region_tests`), `worst` (`worst_share`),
//! `threads`, `band`. Prints progress to stderr (every 1000 iterations), the start
//! and final `D`, the budget and the counters; writes the best pattern (shortest round-trip
//! decimals) to `OUT` and the last accepted state to `OUT.last` (the perturbation step of a
//! basin-hopping chain: anneal, then polish with the `minimax` example), and while it runs,
//! the best so far at most once a minute.
use record_search::{BoundAnnealParams, bound_anneal_observed};
#[path = "start_spec/mod.rs"]
#[macro_use]
mod start_spec;
use sampling_patterns::Point;
use start_spec::{start_pattern, write_points};
use std::time::Instant;

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    if args.len() < 4 {
        eprintln!("usage: bound_anneal N START ITERATIONS SEED [OUT] [key=value ...]");
        std::process::exit(2);
    }
    let n: usize = args[0].parse().expect("N");
    let start = start_pattern(n, &args[1]);
    assert_eq!(start.len(), n, "the start has {} points", start.len());
    let f = geom_predicates::exact::to_f64;
    let t = Instant::now();
    let iterations: u64 = args[2].parse().expect("ITERATIONS");
    if iterations == 0 {
        let opts = line_bound::Options {
            threads: 1,
            ..line_bound::Options::default()
        };
        let r = line_bound::bound_with(&start, &opts)
            .expect("not empty")
            .result;
        println!(
            "start n={n} start={} D={:.8} D*N^(3/4)={:.4} seconds={:.3}",
            args[1],
            f(&r.certificate.value),
            f(&r.certificate.value) * (n as f64).powf(0.75),
            t.elapsed().as_secs_f64()
        );
        return;
    }
    let mut params = BoundAnnealParams {
        iterations,
        seed: args[3].parse().expect("SEED"),
        ..BoundAnnealParams::default()
    };
    let mut out = None;
    for a in &args[4..] {
        match a.split_once('=') {
            Some(("pool", v)) => params.pool = v.parse().unwrap(),
            Some(("region", v)) => params.region_tests = v == "1",
            Some(("worst", v)) => params.worst_share = v.parse().unwrap(),
            Some(("threads", v)) => params.threads = v.parse().unwrap(),
            Some(("band", v)) => params.band = v.parse().unwrap(),
            Some((k, v)) if set_schedule!(params, k, v) => {}
            Some((k, _)) => panic!("unknown parameter {k}"),
            None => out = Some(a.clone()),
        }
    }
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
            write_points(&format!("{path}.partial"), pts);
            last_write = Instant::now();
            improved = false;
        }
    })
    .expect("valid parameters");
    println!(
        "bound_anneal n={n} start={} D_start={:.8} D={:.8} ({}) D*N^(3/4)={:.4} iterations={} \
         accepted={} evaluations={} seconds={:.2} improvements={} stats={:?} params={params:?}",
        args[1],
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
        write_points(&path, &r.points);
        write_points(&format!("{path}.last"), &last);
    }
}
