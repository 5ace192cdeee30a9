//! Rough running-time estimates, said on stderr before a run that would take long.
//!
//! The constants are fitted to the project machine (2-core AMD EPYC, rustc 1.95, release
//! build, uniform points; `docs/performance.md`): the sweep takes about 80 ns per candidate
//! line (about N^2 of them) at N = 6400 on one thread, growing with log N; the naive engine
//! about 2 ns per point per candidate line (8.3 s at N = 1600); the dual arrangement about
//! 0.45 us per vertex (18.6 s at N = 6400). They are orders of magnitude, not promises: the
//! point is to warn before an hour-long run, not to time it.

use crate::engine::Engine;
use crate::error::{Note, Opt};

/// Estimated seconds for `engine` on `n` points with `threads` threads (the sweep is the only
/// engine that uses more than one).
pub fn seconds(engine: Engine, n: usize, threads: usize) -> f64 {
    let n = n as f64;
    let log_growth = (n.max(2.0).log2() / 6400f64.log2()).max(0.5);
    match engine {
        // The bound engine is output-sensitive: its time does not follow from N. It is at most
        // about the sweep's (it falls back to the sweep where pruning fails), usually far less.
        Engine::Sweep | Engine::Bound => 80e-9 * n * n * log_growth / threads.max(1) as f64,
        Engine::Float => 80e-9 * n * n * log_growth,
        Engine::Naive => 2.0e-9 * n * n * n,
        Engine::Dual => 0.45e-6 * n * n,
    }
}

/// A duration for people: `40 s`, `12 min`, `3.5 hours`, `23 days`, `4 years`.
pub fn human(seconds: f64) -> String {
    if seconds < 90.0 {
        format!("{seconds:.0} s")
    } else if seconds < 90.0 * 60.0 {
        format!("{:.0} min", seconds / 60.0)
    } else if seconds < 48.0 * 3600.0 {
        format!("{:.1} hours", seconds / 3600.0)
    } else if seconds < 730.0 * 86400.0 {
        format!("{:.0} days", seconds / 86400.0)
    } else {
        format!("{:.0} years", seconds / (365.25 * 86400.0))
    }
}

/// The warning for a run estimated above a minute, or `None`. It names the default exact
/// engine, `bound`, which is usually far faster (its time does not follow from N), and the
/// sweep's estimate, which bounds it up to a factor of about two.
pub fn warning(engine: Engine, n: usize, threads: usize) -> Option<Note> {
    let t = seconds(engine, n, threads);
    // The bound engine's estimate is only an upper bound: no warning from it.
    if t < 60.0 || engine == Engine::Bound {
        return None;
    }
    let mut s = format!(
        "the {} engine at N = {n} will take about {} on the reference machine (2-core EPYC; \
         an order of magnitude, yours may differ)",
        engine.name(),
        human(t)
    );
    // (Engine::Bound never gets here.)
    s.push_str("; the bound engine (the default) computes the exact value, usually far faster");
    if engine != Engine::Sweep && engine != Engine::Float {
        let cores = crate::threads::cores();
        let _ = std::fmt::Write::write_fmt(
            &mut s,
            format_args!(
                ", and the sweep engine in about {} on {}",
                human(seconds(Engine::Sweep, n, cores)),
                crate::plural(cores, "thread")
            ),
        );
    }
    Some(Note::about(Opt::Engine).text(s))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn long_runs_are_announced_and_short_ones_are_not() {
        assert!(warning(Engine::Sweep, 6400, 1).is_none());
        assert!(warning(Engine::Naive, 1600, 1).is_none());
        let naive = warning(Engine::Naive, 100_000, 1).unwrap().to_string();
        assert!(
            naive.contains("days")
                && naive.contains("the bound engine (the default) computes the exact value")
                && naive.contains("and the sweep engine in about"),
            "{naive}"
        );
        let sweep = warning(Engine::Sweep, 10_000_000, 2).unwrap().to_string();
        assert!(
            sweep.contains("days") && sweep.contains("bound engine"),
            "{sweep}"
        );
        assert!(!sweep.contains("the sweep engine in about"), "{sweep}");
        // The default engine's time does not follow from N: no warning.
        assert!(warning(Engine::Bound, 10_000_000, 2).is_none());
    }

    #[test]
    fn durations_read_naturally() {
        assert_eq!(human(40.0), "40 s");
        assert_eq!(human(720.0), "12 min");
        assert_eq!(human(3.5 * 3600.0), "3.5 hours");
        assert_eq!(human(23.0 * 86400.0), "23 days");
    }
}
