//! Runs the minimax descent ([`record_search::minimax()`]) from a start and writes its result.
//!
//! ```text
//! cargo run --release -p record-search --example minimax -- N START ROUNDS [OUT] [key=value ...]
//! ```
//!
//! `START` as in the `bound_anneal` example (`file:PATH`, `jittered:S`, ...). The `key=value`
//! pairs override [`record_search::MinimaxParams`] fields: `level`, `radius`, `guard`, `one_sided` (0/1), `ipm_vars`
//! (`interior_point_vars`), `fo_vars` (`first_order_vars`), `fo_iters`
//! (`first_order_iterations`), `bits`,
//! `threads`. Prints each accepted round to stderr, then the start and final `D`, the time and
//! the counters; writes the final pattern (shortest round-trip decimals) to `OUT`.
use record_search::{MinimaxParams, minimax_observed};
#[path = "start_spec/mod.rs"]
#[macro_use]
mod start_spec;
use start_spec::{start_pattern, write_points};
use std::time::Instant;

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    if args.len() < 3 {
        eprintln!("usage: minimax N START ROUNDS [OUT] [key=value ...]");
        std::process::exit(2);
    }
    let n: usize = args[0].parse().expect("N");
    let start = start_pattern(n, &args[1]);
    assert_eq!(start.len(), n, "the start has {} points", start.len());
    let mut params = MinimaxParams {
        rounds: args[2].parse().expect("ROUNDS"),
        ..MinimaxParams::default()
    };
    let mut out = None;
    for a in &args[3..] {
        match a.split_once('=') {
            Some(("level", v)) => params.level = v.parse().unwrap(),
            Some(("radius", v)) => params.radius = v.parse().unwrap(),
            Some(("guard", v)) => params.guard = v.parse().unwrap(),
            Some(("ipm_vars", v)) => params.interior_point_vars = v.parse().unwrap(),
            Some(("fo_vars", v)) => params.first_order_vars = v.parse().unwrap(),
            Some(("fo_iters", v)) => params.first_order_iterations = v.parse().unwrap(),
            Some(("one_sided", v)) => params.one_sided = v == "1",
            Some(("bits", v)) => params.grid_bits = v.parse().unwrap(),
            Some(("threads", v)) => params.threads = v.parse().unwrap(),
            Some((k, _)) => panic!("unknown parameter {k}"),
            None => out = Some(a.clone()),
        }
    }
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
        if let Some(path) = &out {
            write_points(&format!("{path}.partial"), pts);
        }
    })
    .expect("valid parameters");
    println!(
        "minimax n={n} start={} D_start={:.8} D={:.8} ({}) D*N^(3/4)={:.4} rounds={} \
         seconds={:.2} stats={:?} params={params:?}",
        args[1],
        f(&r.trace[0].d),
        f(&r.discrepancy.certificate.value),
        r.discrepancy.certificate.value,
        f(&r.discrepancy.certificate.value) * (n as f64).powf(0.75),
        params.rounds,
        t.elapsed().as_secs_f64(),
        r.stats,
    );
    if let Some(path) = out {
        write_points(&path, &r.points);
    }
}
