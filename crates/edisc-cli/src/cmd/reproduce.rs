//! `edisc reproduce`: the paper's Tables 1, 3 and 4 regenerated, with our statistics beside the
//! printed values, and the scaling of the edge discrepancy with N for every pattern.
//!
//! Random patterns use seeds `seed, seed + 1, ...` for trials `0, 1, ...`, so every number is
//! reproducible. Trials run on all cores (results are collected in trial order), so
//! the results do not depend on the number of threads.

use super::Failure;
use crate::plot::{Reference, Series, loglog_svg};
use edisc::generate::{Pattern, PatternOptions, generate};
use geom_predicates::Point;
use geom_predicates::exact::to_f64;
use std::fmt::Write as _;
use std::time::Instant;

/// Which table to regenerate.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Table {
    /// Table 1: L2-star discrepancy T_N.
    #[value(name = "1")]
    One,
    /// Table 3: running times of the engines.
    #[value(name = "3")]
    Three,
    /// Table 4: edge discrepancy, with the modern patterns added.
    #[value(name = "4")]
    Four,
    /// Edge discrepancy against N (16 to 6400) for every pattern, as a table and a plot.
    Scaling,
}

/// Options of `edisc reproduce`.
#[derive(Clone, Debug)]
pub struct ReproduceOptions {
    /// Trials per random pattern (the paper used 100).
    pub trials: usize,
    /// Trials per random pattern in the scaling table.
    pub scaling_trials: usize,
    /// The first seed.
    pub seed: u64,
    /// The tables, in order.
    pub tables: Vec<Table>,
    /// Where to write the scaling plot.
    pub plot: Option<std::path::PathBuf>,
    /// The largest N for the O(N^3) engine in Table 3.
    pub naive_max: usize,
    /// The largest N for the dual arrangement (O(N^2) memory) in Table 3.
    pub dual_max: usize,
    /// Worker threads.
    pub threads: usize,
    /// Progress on stderr.
    pub progress: bool,
    /// Seeds per Monte Carlo search and size in Table 4, for N = 16, 256, 1600.
    pub search_seeds: [usize; 3],
}

/// Mean, standard deviation (n - 1) and standard error of the mean.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Summary {
    /// Sample mean.
    pub mean: f64,
    /// Sample standard deviation (0 for one sample).
    pub sd: f64,
    /// `sd / sqrt(n)`.
    pub se: f64,
}

/// Summarises samples.
pub fn summarise(xs: &[f64]) -> Summary {
    let n = xs.len() as f64;
    let mean = xs.iter().sum::<f64>() / n;
    let var = if xs.len() > 1 {
        xs.iter().map(|x| (x - mean) * (x - mean)).sum::<f64>() / (n - 1.0)
    } else {
        0.0
    };
    Summary {
        mean,
        sd: var.sqrt(),
        se: var.sqrt() / n.sqrt(),
    }
}

/// `f(0), ..., f(count - 1)` on `threads` threads (0: all cores), in index order whatever
/// the scheduling ([`primal_sweep::threads::map_in_order`]).
pub fn par_map<T: Send>(count: usize, threads: usize, f: impl Fn(usize) -> T + Sync) -> Vec<T> {
    primal_sweep::threads::map_in_order(threads.min(count.max(1)), (0..count).collect(), f)
}

const SIZES: [usize; 3] = [16, 256, 1600];

fn pattern_points(p: Pattern, n: usize, seed: u64) -> Result<Vec<Point>, Failure> {
    Ok(generate(p, n, seed, &PatternOptions::default())?)
}

fn edge_value(points: &[Point]) -> f64 {
    let r = primal_sweep::sweep(points).expect("patterns are not empty");
    to_f64(&r.certificate.value)
}

/// Samples of `measure` over the trials of a pattern (one sample for deterministic ones).
fn samples(
    p: Pattern,
    n: usize,
    trials: usize,
    opts: &ReproduceOptions,
    measure: impl Fn(&[Point]) -> f64 + Sync,
) -> Result<Vec<f64>, Failure> {
    let t = if p.is_random() { trials } else { 1 };
    let out = par_map(t, opts.threads, |i| {
        pattern_points(p, n, opts.seed + i as u64).map(|pts| measure(&pts))
    });
    out.into_iter().collect()
}

/// A standard deviation or error for the table: `-` when there is one sample.
fn spread(v: f64, samples: usize) -> String {
    if samples > 1 {
        format!("{v:.2e}")
    } else {
        "-".into()
    }
}

fn row(s: &mut String, name: &str, n: usize, paper: Option<f64>, xs: &[f64]) {
    let sm = summarise(xs);
    let paper_s = paper.map_or("-".to_string(), |v| format!("{v}"));
    let dev = match paper {
        Some(v) if xs.len() > 1 && sm.se > 0.0 => format!("{:+.1}", (sm.mean - v) / sm.se),
        Some(v) if xs.len() == 1 => format!("{:+.2e} (exact)", sm.mean - v),
        _ => "-".into(),
    };
    let _ = writeln!(
        s,
        "| {name} | {n} | {paper_s} | {:.4e} | {} | {} | {} | {dev} |",
        sm.mean,
        spread(sm.sd, xs.len()),
        spread(sm.se, xs.len()),
        xs.len()
    );
}

const HEADER: &str = "| pattern | N | paper | ours (mean) | sd | se | trials | (ours - paper) / se |\n|---|---|---|---|---|---|---|---|\n";

fn table1(opts: &ReproduceOptions) -> Result<String, Failure> {
    let paper: [(Pattern, &str, [f64; 3]); 4] = [
        (Pattern::Zaremba, "Zaremba", [0.0358, 0.00255, 0.000438]),
        (Pattern::Jittered, "jittered", [0.0501, 0.00627, 0.00161]),
        (Pattern::Dart, "dart throwing", [0.0521, 0.00794, 0.00258]),
        (Pattern::Poisson, "Poisson", [0.0900, 0.0211, 0.00867]),
    ];
    let mut s = String::from("### Table 1: L2-star discrepancy T_N\n\n");
    s.push_str(HEADER);
    for (p, name, values) in paper {
        for (k, &n) in SIZES.iter().enumerate() {
            let xs = samples(p, n, opts.trials, opts, |pts| {
                box_discrepancy::l2_star(pts).expect("non-empty").value
            })?;
            row(&mut s, name, n, Some(values[k]), &xs);
        }
    }
    s.push_str("\nPoisson theory: E[T_N^2] = (1/4 - 1/9)/N, so sqrt(E[T^2]) = ");
    for n in SIZES {
        let _ = write!(s, "{:.4e} (N={n}) ", ((0.25 - 1.0 / 9.0) / n as f64).sqrt());
    }
    s.push_str("; the mean of T sits a little below it (Jensen).\n");
    s.push_str("\nJittered theory (k x k cells, N = k^2): E[T_N^2] = (6k - 1) / (36 k^4), so sqrt(E[T^2]) = ");
    for n in SIZES {
        let k = (n as f64).sqrt();
        let _ = write!(
            s,
            "{:.4e} (N={n}) ",
            ((6.0 * k - 1.0) / (36.0 * k.powi(4))).sqrt()
        );
    }
    s.push_str("; again an upper bound on E[T].\n");
    Ok(s)
}

fn table4(opts: &ReproduceOptions) -> Result<String, Failure> {
    let paper: [(Pattern, &str, [f64; 3]); 4] = [
        (Pattern::Zaremba, "Zaremba", [0.184, 0.0345, 0.0158]),
        (Pattern::Jittered, "jittered", [0.183, 0.0296, 0.00854]),
        (Pattern::Dart, "dart throwing", [0.180, 0.0339, 0.0118]),
        (Pattern::Poisson, "Poisson", [0.299, 0.0791, 0.0337]),
    ];
    let modern: [(Pattern, &str); 5] = [
        (Pattern::Hammersley, "Hammersley"),
        (Pattern::Halton, "Halton (2,3)"),
        (Pattern::Sobol, "Sobol (0,2)"),
        (Pattern::R2, "R2"),
        (Pattern::NRooks, "N-rooks"),
    ];
    let mut s = String::from("### Table 4: edge discrepancy D_N\n\n");
    s.push_str(HEADER);
    for (p, name, values) in paper {
        for (k, &n) in SIZES.iter().enumerate() {
            let xs = samples(p, n, opts.trials, opts, edge_value)?;
            row(&mut s, name, n, Some(values[k]), &xs);
        }
    }
    for (p, name) in modern {
        for n in SIZES {
            let xs = samples(p, n, opts.trials, opts, edge_value)?;
            row(&mut s, name, n, None, &xs);
        }
    }
    s.push_str(&search_rows(opts)?);
    for (m, n) in [(7u32, 13usize), (13, 233), (17, 1597)] {
        let pts = sampling_patterns::fibonacci_lattice(m)
            .map_err(|e| Failure::BadInput(e.to_string()))?;
        debug_assert_eq!(pts.len(), n);
        row(&mut s, "Fibonacci lattice", n, None, &[edge_value(&pts)]);
    }
    Ok(s)
}

/// The on-line (M = 10) and off-line (10^5 trials at N = 16 and 1600, 10^6 at 256) Monte Carlo
/// searches: the paper reports their best patterns as low-water marks, so each row gives the
/// minimum over its seeds (the "ours" column) and the mean in a note.
fn search_rows(opts: &ReproduceOptions) -> Result<String, Failure> {
    let mut s = String::new();
    let paper = [
        ("on-line MC (M = 10)", [0.169, 0.0281]),
        ("off-line MC", [0.106, 0.0215]),
    ];
    for (row, (name, values)) in paper.iter().enumerate() {
        for (k, &n) in SIZES.iter().enumerate() {
            let seeds = opts.search_seeds[k];
            let xs: Vec<f64> = par_map(seeds, opts.threads, |i| {
                let seed = opts.seed + i as u64;
                let r = if row == 0 {
                    pattern_search::online(&pattern_search::OnlineParams {
                        n,
                        candidates_per_point: 10,
                        seed,
                    })
                } else {
                    let iterations = if n == 256 { 1_000_000 } else { 100_000 };
                    pattern_search::offline(&pattern_search::OfflineParams {
                        n,
                        iterations,
                        seed,
                    })
                };
                r.map(|r| to_f64(&r.discrepancy.certificate.value))
            })
            .into_iter()
            .collect::<Result<_, _>>()
            .map_err(|e| Failure::BadInput(e.to_string()))?;
            let min = xs.iter().copied().fold(f64::INFINITY, f64::min);
            let sm = summarise(&xs);
            let paper_s = values.get(k).map_or("-".to_string(), |v| format!("{v}"));
            let dev = values
                .get(k)
                .map_or("-".to_string(), |v| format!("{:+.2e} (min)", min - v));
            let _ = writeln!(
                s,
                "| {name} | {n} | {paper_s} | {min:.4e} (min; mean {:.4e}) | {} | {} | {seeds} | {dev} |",
                sm.mean,
                spread(sm.sd, xs.len()),
                spread(sm.se, xs.len()),
            );
            if opts.progress {
                eprintln!("table 4: {name} N = {n} done");
            }
        }
    }
    Ok(s)
}

fn table3(opts: &ReproduceOptions) -> Result<String, Failure> {
    let paper = [
        (100, 1.7, 3.2),
        (200, 6.8, 23.9),
        (400, 28.7, 178.7),
        (800, 120.2, 1399.5),
        (1600, 513.2, 11212.3),
        (3200, 2258.9, 89351.3),
        (6400, 9554.8, 738041.4),
    ];
    let mut s = String::from(
        "### Table 3: running time in seconds (uniform points, seed 1, one thread)\n\n\
         | N | paper fast (SparcStation 2) | paper slow | sweep | ns per candidate line | exact evaluations | dual | naive |\n\
         |---|---|---|---|---|---|---|---|\n",
    );
    for (n, fast, slow) in paper {
        let pts = pattern_points(Pattern::Uniform, n, 1)?;
        let t = Instant::now();
        let r = primal_sweep::sweep(&pts).expect("non-empty");
        let sweep_s = t.elapsed().as_secs_f64();
        let naive = if n <= opts.naive_max {
            let t = Instant::now();
            let slow_r = primal_sweep::naive(&pts).expect("non-empty");
            assert_eq!(
                slow_r.certificate.value, r.certificate.value,
                "bug: engines disagree"
            );
            format!("{:.3}", t.elapsed().as_secs_f64())
        } else {
            format!("(skipped above {})", opts.naive_max)
        };
        let dual = if n <= opts.dual_max {
            let t = Instant::now();
            match dual_arrangement::edge_discrepancy(&pts) {
                Ok(d) => {
                    assert_eq!(
                        d.certificate.value, r.certificate.value,
                        "bug: engines disagree"
                    );
                    format!("{:.3}", t.elapsed().as_secs_f64())
                }
                Err(e) => format!("({e})"),
            }
        } else {
            format!("(skipped above {})", opts.dual_max)
        };
        if opts.progress {
            eprintln!("table 3: N = {n} done");
        }
        let _ = writeln!(
            s,
            "| {n} | {fast} | {slow} | {sweep_s:.4} | {:.1} | {} of {} | {dual} | {naive} |",
            sweep_s * 1e9 / r.stats.candidates as f64,
            r.stats.exact_evaluations,
            r.stats.candidates
        );
    }
    Ok(s)
}

fn scaling(opts: &ReproduceOptions) -> Result<String, Failure> {
    let ns = [16usize, 32, 64, 128, 256, 512, 1024, 1600, 3200, 6400];
    let patterns = [
        (Pattern::Zaremba, "Zaremba"),
        (Pattern::Hammersley, "Hammersley"),
        (Pattern::Halton, "Halton"),
        (Pattern::Sobol, "Sobol"),
        (Pattern::R2, "R2"),
        (Pattern::Jittered, "jittered"),
        (Pattern::Dart, "dart throwing"),
        (Pattern::NRooks, "N-rooks"),
        (Pattern::Poisson, "Poisson"),
    ];
    let mut s = format!(
        "### Edge discrepancy against N (random patterns: mean of {} trials)\n\n| pattern |",
        opts.scaling_trials
    );
    for n in ns {
        let _ = write!(s, " {n} |");
    }
    s.push_str(" fitted slope |\n|---|");
    for _ in ns {
        s.push_str("---|");
    }
    s.push_str("---|\n");
    let mut series = Vec::new();
    for (p, name) in patterns {
        let mut pts = Vec::new();
        for n in ns {
            let xs = samples(p, n, opts.scaling_trials, opts, edge_value)?;
            pts.push((n as f64, summarise(&xs).mean));
            if opts.progress {
                eprintln!("scaling: {name} N = {n} done");
            }
        }
        let _ = write!(s, "| {name} |");
        for &(_, d) in &pts {
            let _ = write!(s, " {d:.3e} |");
        }
        let _ = writeln!(s, " {:.2} |", fitted_slope(&pts));
        series.push(Series {
            name: name.to_string(),
            points: pts,
            joined: true,
        });
    }
    let fib: Vec<(f64, f64)> = (7u32..=20)
        .filter_map(|m| sampling_patterns::fibonacci_lattice(m).ok())
        .filter(|p| p.len() >= 13 && p.len() <= 6765)
        .map(|p| (p.len() as f64, edge_value(&p)))
        .collect();
    s.push_str("\nThe Fibonacci lattice exists only for Fibonacci numbers N = F_m:\n\n| N |");
    for &(n, _) in &fib {
        let _ = write!(s, " {n} |");
    }
    s.push_str(" fitted slope |\n|---|");
    for _ in &fib {
        s.push_str("---|");
    }
    s.push_str("---|\n| D |");
    for &(_, d) in &fib {
        let _ = write!(s, " {d:.3e} |");
    }
    let _ = writeln!(s, " {:.2} |", fitted_slope(&fib));
    series.push(Series {
        name: "Fibonacci lattice".into(),
        points: fib,
        joined: true,
    });
    s.push_str(
        "\nThe fitted slope is the least-squares slope of log D against log N over N >= 256.\n",
    );
    if let Some(path) = &opts.plot {
        let refs = [
            Reference {
                name: "N^-1/2".into(),
                slope: -0.5,
                through: (16.0, 0.3),
            },
            Reference {
                name: "N^-3/4".into(),
                slope: -0.75,
                through: (16.0, 0.15),
            },
        ];
        let svg = loglog_svg(
            "Edge discrepancy against N",
            "N (points)",
            "edge discrepancy D",
            &series,
            &refs,
        );
        std::fs::write(path, svg)
            .map_err(|e| Failure::BadInput(format!("{}: cannot write: {e}", path.display())))?;
        let _ = writeln!(s, "\nPlot written to `{}`.", path.display());
    }
    Ok(s)
}

/// The least-squares slope of `log y` on `log x` over the points with `x >= 256`.
fn fitted_slope(pts: &[(f64, f64)]) -> f64 {
    let v: Vec<(f64, f64)> = pts
        .iter()
        .filter(|p| p.0 >= 256.0)
        .map(|&(x, y)| (x.ln(), y.ln()))
        .collect();
    let n = v.len() as f64;
    let (mx, my) = (
        v.iter().map(|p| p.0).sum::<f64>() / n,
        v.iter().map(|p| p.1).sum::<f64>() / n,
    );
    let sxy: f64 = v.iter().map(|p| (p.0 - mx) * (p.1 - my)).sum();
    let sxx: f64 = v.iter().map(|p| (p.0 - mx) * (p.0 - mx)).sum();
    sxy / sxx
}

/// Regenerates the requested tables as markdown.
pub fn reproduce(opts: &ReproduceOptions) -> Result<String, Failure> {
    let mut out = String::new();
    let machine = edisc::threads::cores();
    let _ = writeln!(
        out,
        "<!-- edisc reproduce: trials {}, first seed {}, {} worker threads on {machine} cores -->\n",
        opts.trials, opts.seed, opts.threads
    );
    for &t in &opts.tables {
        let start = Instant::now();
        let text = match t {
            Table::One => table1(opts)?,
            Table::Three => table3(opts)?,
            Table::Four => table4(opts)?,
            Table::Scaling => scaling(opts)?,
        };
        out.push_str(&text);
        let _ = writeln!(
            out,
            "\n(computed in {:.1} s)\n",
            start.elapsed().as_secs_f64()
        );
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn summary_statistics() {
        let s = summarise(&[1.0, 2.0, 3.0, 4.0]);
        assert_eq!(s.mean, 2.5);
        assert!((s.sd - (5.0f64 / 3.0).sqrt()).abs() < 1e-15);
        assert!((s.se - s.sd / 2.0).abs() < 1e-15);
        assert_eq!(summarise(&[7.0]).sd, 0.0);
    }

    #[test]
    fn par_map_keeps_order_whatever_the_threads() {
        let a = par_map(37, 1, |i| i * i);
        let b = par_map(37, 4, |i| i * i);
        assert_eq!(a, b);
        assert_eq!(a[36], 1296);
    }

    #[test]
    fn fitted_slope_of_a_power_law() {
        let pts: Vec<(f64, f64)> = [256.0, 1024.0, 4096.0]
            .iter()
            .map(|&n: &f64| (n, 3.0 * n.powf(-0.75)))
            .collect();
        assert!((fitted_slope(&pts) + 0.75).abs() < 1e-12);
    }
}
