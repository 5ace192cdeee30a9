//! `edisc bench engines`: the `bound` engine against the sweep, with the work counters.
//!
//! For each pattern and size: the bound engine's wall and process CPU time (all threads, from
//! `cpu_time::ProcessTime`; the honest clock on a shared machine), its counters,
//! and, up to `--sweep-max`, the one-thread sweep's time and the speed-up, after checking that
//! both engines return the same exact rational.

use super::Failure;
use edisc::generate::{Pattern, PatternOptions, generate};
use std::fmt::Write as _;
use std::time::Instant;

/// The patterns benchmarked by default.
pub const DEFAULT_PATTERNS: [super::gen_cmd::PatternArg; 7] = {
    use super::gen_cmd::PatternArg as P;
    [
        P(Pattern::Uniform),
        P(Pattern::Jittered),
        P(Pattern::Halton),
        P(Pattern::Sobol),
        P(Pattern::Zaremba),
        P(Pattern::Dart),
        P(Pattern::Grid),
    ]
};

/// Options of the engine benchmark.
#[derive(Clone, Debug)]
pub struct EnginesOptions {
    /// Point counts (the grid uses the nearest square).
    pub sizes: Vec<usize>,
    /// Patterns.
    pub patterns: Vec<Pattern>,
    /// Threads of the bound engine (`0`: all cores).
    pub threads: usize,
    /// The largest N at which the sweep runs too.
    pub sweep_max: usize,
    /// Seed of the random patterns.
    pub seed: u64,
    /// Progress on stderr.
    pub progress: bool,
}

/// This process's CPU time so far (all threads, user + system), in seconds: on a loaded machine,
/// a truer measure of the work than the wall clock (`cpu_time::ProcessTime`).
fn cpu_seconds() -> f64 {
    cpu_time::ProcessTime::now().as_duration().as_secs_f64()
}

/// Runs the benchmark and returns its markdown table.
pub fn engines(opts: &EnginesOptions) -> Result<String, Failure> {
    let mut out = String::from(
        "| pattern | N | bound wall s | bound CPU s | sweep CPU s | speed-up (CPU) | cells | classifications | leaves | leaf lines | exact evaluations | fallback |\n|---|---|---|---|---|---|---|---|---|---|---|---|\n",
    );
    for &n in &opts.sizes {
        for &pattern in &opts.patterns {
            let n = if pattern == Pattern::Grid {
                let k = (n as f64).sqrt().round() as usize;
                k * k
            } else {
                n
            };
            let popts = PatternOptions {
                max_attempts: (pattern == Pattern::Dart).then_some(100_000_000),
                ..PatternOptions::default()
            };
            let points = generate(pattern, n, opts.seed, &popts)?;
            let name = pattern.name().to_string();
            if opts.progress {
                eprintln!("bench engines: {name} N = {n}");
            }
            let bopts = line_bound::Options {
                threads: opts.threads,
                ..line_bound::Options::default()
            };
            let (t, c) = (Instant::now(), cpu_seconds());
            let b = line_bound::bound_with(&points, &bopts)
                .map_err(|e| Failure::BadInput(e.to_string()))?;
            let (wall, cpu) = (t.elapsed().as_secs_f64(), cpu_seconds() - c);
            let (sweep, ratio) = if n <= opts.sweep_max {
                let c = cpu_seconds();
                let s =
                    primal_sweep::sweep(&points).map_err(|e| Failure::BadInput(e.to_string()))?;
                let sc = cpu_seconds() - c;
                if s.certificate.value != b.result.certificate.value {
                    return Err(Failure::Rejected(format!(
                        "bug: bound and sweep disagree on {name} N = {n}"
                    )));
                }
                // Below a millisecond the ratio means little.
                let ratio = if cpu >= 0.001 && sc >= 0.001 {
                    format!("{:.1}x", sc / cpu)
                } else {
                    "-".into()
                };
                (format!("{sc:.3}"), ratio)
            } else {
                ("-".into(), "-".into())
            };
            let s = b.stats;
            let _ = writeln!(
                out,
                "| {name} | {n} | {wall:.3} | {cpu:.3} | {sweep} | {ratio} | {:.2e} | {:.2e} | {:.2e} | {:.2e} | {} | {} |",
                s.cells as f64,
                s.classifications as f64,
                s.leaves as f64,
                s.leaf_lines as f64,
                s.exact_evaluations,
                if s.sweep_fallback { "sweep" } else { "-" }
            );
        }
    }
    Ok(out)
}
