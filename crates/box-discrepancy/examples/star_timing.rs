//! Times the exact L-infinity star discrepancy once per pattern:
//! `cargo run --release -p box-discrepancy --example star_timing -- [N] [--quadratic]`
//! (default N = 100000; uniform seed 7, Sobol, Halton and the centred grid of about N points).
use box_discrepancy::{star_discrepancy, star_discrepancy_quadratic};
use std::time::Instant;

fn main() {
    let n: usize = std::env::args()
        .nth(1)
        .and_then(|a| a.parse().ok())
        .unwrap_or(100_000);
    let quadratic = std::env::args().any(|a| a == "--quadratic");
    let k = (n as f64).sqrt().round() as usize;
    for (name, pts) in [
        ("uniform", sampling_patterns::uniform(n, 7)),
        ("sobol", sampling_patterns::sobol(n)),
        ("halton", sampling_patterns::halton(n)),
        ("grid", sampling_patterns::grid(k)),
    ] {
        let (t0, c0) = (Instant::now(), cpu_seconds());
        let d = star_discrepancy(&pts).unwrap();
        let (dt, dc) = (t0.elapsed().as_secs_f64(), cpu_seconds() - c0);
        println!(
            "star {name:8} N = {:8}: D* = {:.6e} ({:?} box) in {dt:.3} s (CPU {dc:.3} s)",
            pts.len(),
            d.value_f64,
            d.worst.kind
        );
        if quadratic {
            let t0 = Instant::now();
            let q = star_discrepancy_quadratic(&pts).unwrap();
            let dt = t0.elapsed().as_secs_f64();
            assert_eq!(q, d);
            println!("  quadratic: equal, in {dt:.3} s");
        }
    }
}

/// This process's CPU time so far (all threads, user + system), in seconds: on a loaded machine,
/// a truer measure of the work than the wall clock (`cpu_time::ProcessTime`).
fn cpu_seconds() -> f64 {
    cpu_time::ProcessTime::now().as_duration().as_secs_f64()
}
