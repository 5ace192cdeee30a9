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
//!   one random order, so the bound grows with s).
//!
//! The error of a method is `|value - D| / D` with `D` the exact value.

use super::Failure;
use super::generate::{Pattern, PatternOptions, generate};
use crate::plot::{Series, loglog_svg};
use edge_core::BestLine;
use geom_predicates::Point;
use geom_predicates::exact::to_f64;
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
    seconds: f64,
    value: f64,
}

fn timed<T>(f: impl FnOnce() -> T) -> (T, f64) {
    let t = Instant::now();
    let v = f();
    (v, t.elapsed().as_secs_f64())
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
    out.push(Measure {
        method: "sweep (exact)".into(),
        family: "exact",
        seconds: t,
        value: d,
    });
    if n <= dual_max {
        let (r, t) = timed(|| dual_arrangement::edge_discrepancy(points));
        if let Ok(r) = r {
            assert_eq!(
                r.certificate.value, exact.certificate.value,
                "bug: engines disagree"
            );
            out.push(Measure {
                method: "dual (exact)".into(),
                family: "exact",
                seconds: t,
                value: d,
            });
        }
    }
    let (f, t) = timed(|| primal_sweep::float_sweep(points).expect("non-empty"));
    out.push(Measure {
        method: "float sweep".into(),
        family: "float",
        seconds: t,
        value: f.value,
    });
    for k in [1_000usize, 10_000, 100_000] {
        let mut rng = PatternRng::from_seed(seed ^ 0x5eed_0001 ^ k as u64);
        let (r, t) = timed(|| {
            let lines: Vec<(Point, Point)> = (0..k).map(|_| random_line(&mut rng)).collect();
            primal_sweep::lines_bound(points, &lines).expect("non-empty")
        });
        out.push(Measure {
            method: format!("lines K={k}"),
            family: "random lines",
            seconds: t,
            value: to_f64(&r.certificate.value),
        });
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
            best.into_result().expect("non-empty")
        });
        out.push(Measure {
            method: format!("pivots s={s}"),
            family: "pivot subset",
            seconds: t,
            value: to_f64(&r.certificate.value),
        });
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
        "| pattern | N | method | seconds | value | relative error |\n|---|---|---|---|---|---|\n",
    );
    let mut by_family: Vec<(&'static str, Vec<(f64, f64)>)> = Vec::new();
    for &(p, name) in &patterns {
        for &n in &opts.sizes {
            let points = generate(p, n, opts.seed, &PatternOptions::default())?;
            let (d, ms) = measure_all(&points, n, opts.seed, opts.dual_max);
            for m in &ms {
                let err = (m.value - d).abs() / d;
                let _ = writeln!(
                    s,
                    "| {name} | {n} | {} | {:.4} | {:.10e} | {} |",
                    m.method,
                    m.seconds,
                    m.value,
                    if m.family == "exact" {
                        "0 (exact)".to_string()
                    } else {
                        format!("{err:.2e}")
                    }
                );
                {
                    let slot = match by_family.iter_mut().find(|(f, _)| *f == m.family) {
                        Some(slot) => slot,
                        None => {
                            by_family.push((m.family, Vec::new()));
                            by_family.last_mut().expect("just pushed")
                        }
                    };
                    // Zero error cannot sit on a log axis: it is drawn at 1e-17 and listed as 0.
                    slot.1.push((m.seconds.max(1e-6), err.max(1e-17)));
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
                    f.to_string()
                },
                points: pts,
                joined: false,
            })
            .collect();
        let svg = loglog_svg(
            "Speed against error (jittered, Poisson, Zaremba; errors of 0 drawn at 1e-17)",
            "seconds",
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
        for m in ms {
            if m.family != "float" {
                assert!(m.value <= d, "{} gave {} above {d}", m.method, m.value);
            }
        }
    }
}
