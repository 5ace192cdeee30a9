//! Times the exact centered, wrap-around and mixture L2 discrepancies:
//! `cargo run --release -p box-discrepancy --example l2_family_timing -- [N]`
//! (default N = 1000000; uniform points with seed 7, and Zaremba).
use box_discrepancy::{L2Kind, l2_discrepancy, l2_family};
use std::time::Instant;

fn main() {
    let n: usize = std::env::args()
        .nth(1)
        .and_then(|a| a.parse().ok())
        .unwrap_or(1_000_000);
    for (name, pts) in [
        ("uniform", sampling_patterns::uniform(n, 7)),
        ("zaremba", sampling_patterns::zaremba(n)),
    ] {
        let (t0, c0) = (Instant::now(), cpu_seconds());
        let all = l2_family(&pts).unwrap();
        let (dt, dc) = (t0.elapsed().as_secs_f64(), cpu_seconds() - c0);
        println!(
            "l2_family {name} N = {n}: CD = {:.6e}, WD = {:.6e}, MD = {:.6e} in {dt:.3} s (CPU {dc:.3} s)",
            all[0].value, all[1].value, all[2].value
        );
        for kind in [L2Kind::Centered, L2Kind::WrapAround, L2Kind::Mixture] {
            let (t0, c0) = (Instant::now(), cpu_seconds());
            let d = l2_discrepancy(&pts, kind).unwrap();
            let (dt, dc) = (t0.elapsed().as_secs_f64(), cpu_seconds() - c0);
            println!(
                "  {kind:?}: squared {:.15e} in {dt:.3} s (CPU {dc:.3} s)",
                d.squared_f64
            );
        }
    }
}

/// This process's CPU time so far (all threads, user + system), in seconds: on a loaded machine,
/// a truer measure of the work than the wall clock (`cpu_time::ProcessTime`).
fn cpu_seconds() -> f64 {
    cpu_time::ProcessTime::now().as_duration().as_secs_f64()
}
