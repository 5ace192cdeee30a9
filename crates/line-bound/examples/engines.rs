//! Times `bound` against the sweep on the benchmark patterns, with the work counters.
//!
//! `cargo run --release -p line-bound --example engines -- [--no-sweep] PATTERN:N ...`
//! (patterns: uniform, jittered, halton, sobol, zaremba, dart, grid, diagonal, rows,
//! fibonacci (N = the Fibonacci index); seed 1). Environment:
//! `THREADS` (bound's threads, default all cores; the sweep runs on one), `LEAF`, `STALL`.
//! Reports process CPU time (all threads) and wall time.

use geom_predicates::Point;
use std::time::Instant;

/// This process's CPU time so far (all threads, user + system), in seconds: on a loaded machine,
/// a truer measure of the work than the wall clock (`cpu_time::ProcessTime`).
fn cpu_seconds() -> f64 {
    cpu_time::ProcessTime::now().as_duration().as_secs_f64()
}

fn pattern(name: &str, n: usize) -> Vec<Point> {
    use sampling_patterns as sp;
    match name {
        "uniform" => sp::uniform(n, 1),
        "jittered" => sp::jittered_n(n, 1).expect("jittered"),
        "halton" => sp::halton(n),
        "sobol" => sp::sobol(n),
        "zaremba" => sp::zaremba(n),
        "dart" => sp::dart_throwing(n, sp::DEFAULT_RELATIVE_RADIUS, 100_000_000, 1).expect("dart"),
        "grid" => sp::grid((n as f64).sqrt().round() as usize),
        // Worst cases for pruning: all points on one line, or on four lines.
        "diagonal" => (0..n)
            .map(|i| {
                let t = i as f64 / n as f64;
                Point::new(t, t).unwrap()
            })
            .collect(),
        "rows" => (0..n)
            .map(|i| Point::new(i as f64 / n as f64, ((i % 4) as f64 + 0.5) / 4.0).unwrap())
            .collect(),
        "fibonacci" => sp::fibonacci_lattice(n as u32).expect("a Fibonacci index"),
        other => panic!("unknown pattern {other}"),
    }
}

fn main() {
    let mut sweep = true;
    for arg in std::env::args().skip(1) {
        if arg == "--no-sweep" {
            sweep = false;
            continue;
        }
        let (name, n) = arg.split_once(':').expect("PATTERN:N");
        let n: usize = n.parse().expect("N");
        let pts = pattern(name, n);
        let mut opts = line_bound::Options::default();
        if let Ok(v) = std::env::var("LEAF") {
            opts.leaf_size = v.parse().expect("LEAF");
        }
        if let Ok(v) = std::env::var("THREADS") {
            opts.threads = v.parse().expect("THREADS");
        }
        if let Ok(v) = std::env::var("STALL") {
            opts.stall_splits = v.parse().expect("STALL");
        }
        let (t, c) = (Instant::now(), cpu_seconds());
        let o = line_bound::bound_with(&pts, &opts).unwrap();
        let (wb, tb) = (t.elapsed().as_secs_f64(), cpu_seconds() - c);
        let s = o.stats;
        let mut line = format!(
            "{name:9} N={:6} bound cpu {tb:8.3}s wall {wb:8.3}s cells {:.2e} class {:.2e} leaves {:.2e} leaf-lines {:.2e} offered {:.2e} exact {}",
            pts.len(),
            s.cells as f64,
            s.classifications as f64,
            s.leaves as f64,
            s.leaf_lines as f64,
            s.offered as f64,
            s.exact_evaluations
        );
        if sweep {
            let c = cpu_seconds();
            let r = primal_sweep::sweep(&pts).unwrap();
            let ts = cpu_seconds() - c;
            assert_eq!(
                r.certificate.value, o.result.certificate.value,
                "{name} {n}"
            );
            line += &format!(" | sweep cpu {ts:8.3}s  x{:.1}", ts / tb);
        }
        println!("{line}");
    }
}
