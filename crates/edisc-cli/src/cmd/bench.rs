//! `edisc bench speed-error`: what the fast, inexact methods cost in accuracy.
//!
//! On each pattern and size it runs the exact sweep (the reference, and the dual engine where
//! its memory allows), then the approximate methods a user could pick, each with its knob:
//! - `float`: the plain-f64 sweep (no knob);
//! - `lines K`: K random lines, uniform for the motion-invariant measure on the lines meeting
//!   the square (direction uniform, signed distance from the centre uniform, rejected when the
//!   line misses the square): an exact lower bound;
//! - `pivots s`: the exact radial sweep about s random distinct pivots (plus the corner lines):
//!   an exact lower bound that reaches the exact value at s = N (the subsets are prefixes of
//!   one random order, so the bound grows with s);
//! - `bound --time-limit T`, `bound --gap G`: the bound engine stopped early (one thread), with
//!   its certified interval `[lower, upper]`: `lower` is an exact lower bound with a
//!   certificate, `upper - lower` the gap it proves; run to the end it is exact (and counted
//!   among the exact engines, checked equal to the sweep).
//!
//! The error of a method is `|value - D| / D` with `D` the exact value; for the bound engine
//! `value` is `lower`, so its error is the true one, `(D - lower) / D`, beside the certified
//! gap. Every method is timed by the wall clock and by the process's CPU time (one thread each,
//! so on a loaded machine the CPU time is the work; a time limit is wall-clock).

use super::Failure;
use crate::plot::{Series, loglog_svg};
use edge_core::BestLine;
use edisc::generate::{Pattern, PatternOptions, generate};
use geom_predicates::Point;
use geom_predicates::exact::to_f64;
use num_rational::BigRational;
use primal_sweep::Multiset;
use sampling_patterns::rng::PatternRng;
use std::fmt::Write as _;
use std::time::Instant;

/// Options of the speed-against-error benchmark.
#[derive(Clone, Debug)]
pub struct SpeedErrorOptions {
    /// Point counts.
    pub sizes: Vec<usize>,
    /// Seed of the patterns and of the random methods.
    pub seed: u64,
    /// Where to write the SVG plot.
    pub plot: Option<std::path::PathBuf>,
    /// The largest N for the dual engine.
    pub dual_max: usize,
    /// Progress on stderr.
    pub progress: bool,
}

/// One measured method on one input.
#[derive(Clone, Debug)]
struct Measure {
    method: String,
    family: &'static str,
    /// Wall-clock and process CPU seconds.
    seconds: f64,
    cpu: f64,
    value: f64,
    /// The proven width `upper - lower` of a method that gives an interval (0 when exact).
    gap: Option<f64>,
}

/// The wall-clock and CPU seconds of `f`.
#[derive(Clone, Copy, Debug)]
struct Times {
    wall: f64,
    cpu: f64,
}

fn timed<T>(f: impl FnOnce() -> T) -> (T, Times) {
    let (t, c) = (Instant::now(), cpu_time::ProcessTime::now());
    let v = f();
    let times = Times {
        wall: t.elapsed().as_secs_f64(),
        cpu: c.elapsed().as_secs_f64(),
    };
    (v, times)
}

impl Measure {
    fn new(method: impl Into<String>, family: &'static str, t: Times, value: f64) -> Measure {
        Measure {
            method: method.into(),
            family,
            seconds: t.wall,
            cpu: t.cpu,
            value,
            gap: None,
        }
    }

    fn with_gap(self, gap: f64) -> Measure {
        Measure {
            gap: Some(gap),
            ..self
        }
    }
}

/// The time limits (seconds) and gaps the bound engine is stopped at.
pub const BOUND_LIMITS: [f64; 3] = [0.001, 0.01, 0.1];
/// See [`BOUND_LIMITS`].
pub const BOUND_GAPS: [f64; 1] = [0.01];

/// The bound engine on one thread, exact and stopped at each limit of [`BOUND_LIMITS`] and
/// [`BOUND_GAPS`]; every interval is checked to contain the exact value `exact`.
fn measure_bound(points: &[Point], exact: &BigRational) -> Vec<Measure> {
    let run = |o: line_bound::Options| {
        timed(|| {
            line_bound::bound_with(points, &line_bound::Options { threads: 1, ..o })
                .expect("non-empty")
        })
    };
    let mut out = Vec::new();
    let (r, t) = run(line_bound::Options::default());
    assert!(r.upper.is_none(), "bug: an unlimited search stopped early");
    assert_eq!(&r.result.certificate.value, exact, "bug: engines disagree");
    out.push(Measure::new("bound (exact)", "exact", t, to_f64(exact)).with_gap(0.0));
    let limited = BOUND_LIMITS
        .iter()
        .map(|&l| {
            let o = line_bound::Options {
                deadline: Some(Instant::now() + std::time::Duration::from_secs_f64(l)),
                ..line_bound::Options::default()
            };
            (format!("bound --time-limit {l}"), o)
        })
        .chain(BOUND_GAPS.iter().map(|&g| {
            let o = line_bound::Options {
                gap: Some(g),
                ..line_bound::Options::default()
            };
            (format!("bound --gap {g}"), o)
        }));
    for (method, o) in limited {
        // The deadline is set just before the run; `run` starts the clock at once.
        let (r, t) = run(o);
        let lower = &r.result.certificate.value;
        let upper = r.upper.as_ref().unwrap_or(lower);
        assert!(
            lower <= exact && exact <= upper,
            "bug: {method}: the interval misses the exact value"
        );
        let gap = to_f64(&(upper - lower));
        out.push(Measure::new(method, "bound (stopped)", t, to_f64(lower)).with_gap(gap));
    }
    out
}

/// A random line meeting the square as two points of its chord, from the motion-invariant
/// measure: direction uniform in [0, pi), signed distance from the centre uniform in
/// [-sqrt(2)/2, sqrt(2)/2], rejected unless the chord has length > 0.
pub fn random_line(rng: &mut PatternRng) -> (Point, Point) {
    loop {
        let theta = std::f64::consts::PI * rng.unit();
        let r = (rng.unit() - 0.5) * std::f64::consts::SQRT_2;
        let (c, s) = (theta.cos(), theta.sin());
        // Points (0.5, 0.5) + r (c, s) + t (-s, c); clip t to the square.
        let (px, py) = (0.5 + r * c, 0.5 + r * s);
        let (dx, dy) = (-s, c);
        let Some((t0, t1)) = crate::clip::clip_to_unit_square((px, py), (dx, dy)) else {
            continue;
        };
        if t0 >= t1 {
            continue;
        }
        let at = |t: f64| Point::new((px + t * dx).clamp(0.0, 1.0), (py + t * dy).clamp(0.0, 1.0));
        if let (Ok(a), Ok(b)) = (at(t0), at(t1))
            && a != b
        {
            return (a, b);
        }
    }
}

fn measure_all(points: &[Point], n: usize, seed: u64, dual_max: usize) -> (f64, Vec<Measure>) {
    let mut out = Vec::new();
    let (exact, t) = timed(|| primal_sweep::sweep(points).expect("non-empty"));
    let d = to_f64(&exact.certificate.value);
    out.push(Measure::new("sweep (exact)", "exact", t, d).with_gap(0.0));
    if n <= dual_max {
        let (r, t) = timed(|| dual_arrangement::edge_discrepancy(points));
        if let Ok(r) = r {
            assert_eq!(
                r.certificate.value, exact.certificate.value,
                "bug: engines disagree"
            );
            out.push(Measure::new("dual (exact)", "exact", t, d).with_gap(0.0));
        }
    }
    out.extend(measure_bound(points, &exact.certificate.value));
    let (f, t) = timed(|| primal_sweep::float_sweep(points).expect("non-empty"));
    out.push(Measure::new("float sweep", "float", t, f.value));
    for k in [1_000usize, 10_000, 100_000] {
        let mut rng = PatternRng::from_seed(seed ^ 0x5eed_0001 ^ k as u64);
        let (r, t) = timed(|| {
            let lines: Vec<(Point, Point)> = (0..k).map(|_| random_line(&mut rng)).collect();
            primal_sweep::lines_bound(points, &lines).expect("non-empty")
        });
        let v = to_f64(&r.certificate.value);
        out.push(Measure::new(format!("lines K={k}"), "random lines", t, v));
    }
    let set = Multiset::new(points);
    let m = set.distinct().len();
    // One random order of the distinct pivots (Fisher-Yates); each knob takes a prefix, so the
    // bounds are nested and grow with s.
    let mut rng = PatternRng::from_seed(seed ^ 0x5eed_0002);
    let mut idx: Vec<usize> = (0..m).collect();
    for i in (1..m).rev() {
        idx.swap(i, rng.below(i as u64 + 1) as usize);
    }
    for div in [64usize, 16, 4] {
        let s = (m / div).max(1);
        let (r, t) = timed(|| {
            let mut best = BestLine::new(set.len());
            primal_sweep::sweep_pivots(&set, idx[..s].iter().copied(), &mut best);
            best.offer_corner_pairs(points);
            best.into_result(points).expect("non-empty")
        });
        let v = to_f64(&r.certificate.value);
        out.push(Measure::new(format!("pivots s={s}"), "pivot subset", t, v));
    }
    (d, out)
}

/// Runs the benchmark; returns the markdown table (and writes the plot).
pub fn speed_error(opts: &SpeedErrorOptions) -> Result<String, Failure> {
    let patterns = [
        (Pattern::Jittered, "jittered"),
        (Pattern::Poisson, "Poisson"),
        (Pattern::Zaremba, "Zaremba"),
    ];
    let mut s = String::from(
        "| pattern | N | method | wall s | CPU s | value | relative error | certified gap |\n\
         |---|---|---|---|---|---|---|---|\n",
    );
    let mut by_family: Vec<(String, Vec<(f64, f64)>)> = Vec::new();
    let mut plot = |family: &str, point: (f64, f64)| {
        let slot = match by_family.iter_mut().find(|(f, _)| f == family) {
            Some(slot) => slot,
            None => {
                by_family.push((family.to_string(), Vec::new()));
                by_family.last_mut().expect("just pushed")
            }
        };
        slot.1.push(point);
    };
    for &(p, name) in &patterns {
        for &n in &opts.sizes {
            let points = generate(p, n, opts.seed, &PatternOptions::default())?;
            let (d, ms) = measure_all(&points, n, opts.seed, opts.dual_max);
            for m in &ms {
                let err = (m.value - d).abs() / d;
                let exact = m.family == "exact";
                let _ = writeln!(
                    s,
                    "| {name} | {n} | {} | {:.4} | {:.4} | {:.10e} | {} | {} |",
                    m.method,
                    m.seconds,
                    m.cpu,
                    m.value,
                    if exact {
                        "0 (exact)".to_string()
                    } else {
                        format!("{err:.2e}")
                    },
                    match m.gap {
                        None => "none".to_string(),
                        Some(0.0) => "0".to_string(),
                        Some(g) => format!("{g:.2e}"),
                    }
                );
                // Zero error cannot sit on a log axis: it is drawn at 1e-17 and listed as 0.
                // The time on the plot is the CPU time (the work, on a loaded machine too).
                let t = m.cpu.max(1e-6);
                plot(m.family, (t, err.max(1e-17)));
                if let (Some(g), false) = (m.gap, exact) {
                    plot("bound: certified gap / D", (t, (g / d).max(1e-17)));
                }
            }
            if opts.progress {
                eprintln!("speed-error: {name} N = {n} done");
            }
        }
    }
    if let Some(path) = &opts.plot {
        let series: Vec<Series> = by_family
            .into_iter()
            .map(|(f, pts)| Series {
                name: if f == "exact" {
                    "exact engines (error 0)".to_string()
                } else {
                    f
                },
                points: pts,
                joined: false,
            })
            .collect();
        let svg = loglog_svg(
            "Speed against error (jittered, Poisson, Zaremba; errors of 0 drawn at 1e-17)",
            "CPU seconds",
            "relative error |value - D| / D",
            &series,
            &[],
        );
        std::fs::write(path, svg)
            .map_err(|e| Failure::BadInput(format!("{}: cannot write: {e}", path.display())))?;
    }
    Ok(s)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn random_lines_meet_the_square() {
        let mut rng = PatternRng::from_seed(9);
        for _ in 0..1000 {
            let (a, b) = random_line(&mut rng);
            assert_ne!(a, b);
            // Both ends lie on the boundary of the square.
            for p in [a, b] {
                let on_edge = |v: f64| v.abs() < 1e-12 || (v - 1.0).abs() < 1e-12;
                assert!(on_edge(p.x()) || on_edge(p.y()), "{p:?}");
            }
        }
    }

    #[test]
    fn every_method_is_at_most_the_exact_value_except_float() {
        let pts = generate(Pattern::Jittered, 64, 3, &PatternOptions::default()).unwrap();
        let (d, ms) = measure_all(&pts, 64, 3, 64);
        for m in &ms {
            if m.family != "float" {
                assert!(m.value <= d, "{} gave {} above {d}", m.method, m.value);
            }
            // Exact methods prove a gap of 0; the interval of a stopped one contains D.
            if m.family == "exact" {
                assert_eq!(m.gap, Some(0.0), "{}", m.method);
            }
            if let Some(g) = m.gap {
                assert!(m.value + g >= d * (1.0 - 1e-12), "{}: {m:?}", m.method);
            }
        }
        let methods: Vec<&str> = ms.iter().map(|m| m.method.as_str()).collect();
        for bound in [
            "bound (exact)",
            "bound --time-limit 0.001",
            "bound --gap 0.01",
        ] {
            assert!(methods.contains(&bound), "{methods:?}");
        }
    }

    #[test]
    fn a_stopped_bound_search_gives_its_interval() {
        // Large enough that a millisecond does not finish the search.
        let pts = generate(Pattern::Jittered, 10_000, 3, &PatternOptions::default()).unwrap();
        let exact = line_bound::bound(&pts).unwrap().certificate.value;
        let ms = measure_bound(&pts, &exact);
        let d = to_f64(&exact);
        let stopped = &ms[1];
        assert_eq!(stopped.method, "bound --time-limit 0.001");
        let gap = stopped.gap.unwrap();
        assert!(
            gap > 0.0 && stopped.value <= d && d <= stopped.value + gap,
            "{stopped:?}"
        );
    }
}
