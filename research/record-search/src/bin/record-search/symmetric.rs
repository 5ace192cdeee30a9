//! Threshold accepting over point sets invariant under a rotation of the square about its
//! centre: the half-turn (`c2`, orbits of 2) or the quarter-turn (`c4`, orbits of 4). The
//! square's symmetries map half-planes to half-planes, so the edge discrepancy is invariant under
//! them, and a symmetric set has `N / |G|` free points instead of `N`.
//!
//! ```text
//! record-search symmetric N c2|c4 ITERATIONS SEED [OUT] [--stages K] [--slack S] [--step0 A]
//!     [--step1 B] [--jump J]
//! ```
//!
//! The start takes `N / |G|` uniform points (from the seed's stream) as orbit representatives.
//! Each iteration moves one representative (a uniform index) by a triangular step of up to `step`
//! in each coordinate, or with probability `jump` to a uniform point; the whole orbit moves
//! with it. The move is accepted iff the new exact `D` (by `primal_sweep::sweep`, from scratch)
//! is below `D + slack`, an exact comparison of rationals. Schedule as
//! [`record_search::anneal`]: `stages` stages, slack falling linearly from `slack / N` to 0,
//! step geometrically from `step0 / sqrt(N)` to `step1 / sqrt(N)`, each stage from the best set.
//! Coordinates are multiples of `2^-20`, so every orbit point is exact (`1 - y` is exact).
//! Options: `--stages`, `--slack`, `--step0`, `--step1`, `--jump`. Writes the best set
//! (shortest round-trip decimals) to `OUT`.
use crate::start::{Error, out_path, write_points};
use geom_predicates::Point;
use geom_predicates::exact::{rational, to_f64};
use num_rational::BigRational;
use pattern_search::rng::SearchRng;
use std::time::Instant;

fn orbit(p: (f64, f64), group: usize) -> Vec<Point> {
    let (x, y) = p;
    let pts = match group {
        2 => vec![(x, y), (1.0 - x, 1.0 - y)],
        4 => vec![(x, y), (1.0 - y, x), (1.0 - x, 1.0 - y), (y, 1.0 - x)],
        _ => unreachable!(),
    };
    pts.into_iter()
        .map(|(a, b)| Point::new(a, b).expect("in the square"))
        .collect()
}

fn expand(reps: &[(f64, f64)], group: usize) -> Vec<Point> {
    reps.iter().flat_map(|&r| orbit(r, group)).collect()
}

fn d_of(reps: &[(f64, f64)], group: usize) -> BigRational {
    primal_sweep::sweep(&expand(reps, group))
        .expect("not empty")
        .certificate
        .value
}

/// The rotation group of the set.
#[derive(Clone, Copy, Debug, clap::ValueEnum)]
pub enum Group {
    /// The half-turn: orbits of 2.
    C2,
    /// The quarter-turn: orbits of 4.
    C4,
}

/// `record-search symmetric`: threshold accepting over sets invariant under a rotation.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Points of the pattern (a multiple of the orbit size).
    n: usize,
    /// The rotation group.
    #[arg(value_enum)]
    group: Group,
    /// Moves proposed.
    iterations: u64,
    /// Seed of the start and of the moves.
    seed: u64,
    /// Where to write the best set.
    #[arg(value_parser = out_path)]
    out: Option<String>,
    /// Stages of the schedule (at least 1).
    #[arg(long, default_value_t = 40)]
    stages: u64,
    /// The first stage's slack, in units of 1/N.
    #[arg(long = "slack", default_value_t = 0.3)]
    slack0: f64,
    /// The first stage's step, in units of 1/sqrt(N).
    #[arg(long, default_value_t = 0.3)]
    step0: f64,
    /// The last stage's step, in units of 1/sqrt(N).
    #[arg(long, default_value_t = 0.002)]
    step1: f64,
    /// The probability of a jump to a uniform point instead of a step.
    #[arg(long, default_value_t = 0.02)]
    jump: f64,
}

/// Runs the search and prints its result line.
pub fn run(args: Args) -> Result<(), Error> {
    let Args {
        n,
        group,
        iterations,
        seed,
        stages,
        slack0,
        step0,
        step1,
        jump,
        ..
    } = args;
    let group = match group {
        Group::C2 => 2,
        Group::C4 => 4,
    };
    if n == 0 || n % group != 0 {
        return Err(format!("N = {n} is not a positive multiple of the orbit size {group}").into());
    }
    if stages == 0 {
        return Err("--stages must be at least 1".into());
    }
    let t = Instant::now();
    let scale = (1u64 << 20) as f64;
    let snap = |v: f64| ((v * scale).round() / scale).clamp(0.0, 1.0);
    let mut rng = SearchRng::from_seed(seed);
    let k = n / group;
    let mut reps: Vec<(f64, f64)> = (0..k)
        .map(|_| (snap(rng.unit()), snap(rng.unit())))
        .collect();
    let mut d = d_of(&reps, group);
    let start = d.clone();
    let (mut best, mut best_d) = (reps.clone(), d.clone());
    let (mut accepted, mut stage, mut step, mut slack) = (0u64, u64::MAX, 0.0, rational(0.0));
    let nf = n as f64;
    for it in 1..=iterations {
        let s = ((it - 1) as u128 * stages as u128 / iterations as u128) as u64;
        if s != stage {
            stage = s;
            let frac = if stages == 1 {
                1.0
            } else {
                s as f64 / (stages - 1) as f64
            };
            if s > 0 && d > best_d {
                reps.clone_from(&best);
                d = best_d.clone();
            }
            slack = rational(slack0 * (1.0 - frac) / nf);
            step = step0 * (step1 / step0).powf(frac) / nf.sqrt();
        }
        let i = rng.below(k as u64) as usize;
        let (x, y) = reps[i];
        let q = if rng.unit() < jump {
            (snap(rng.unit()), snap(rng.unit()))
        } else {
            let dx = step * (rng.unit() - rng.unit());
            let dy = step * (rng.unit() - rng.unit());
            (snap(x + dx), snap(y + dy))
        };
        if q == reps[i] {
            continue;
        }
        let old = reps[i];
        reps[i] = q;
        let nd = d_of(&reps, group);
        if nd < &d + &slack {
            accepted += 1;
            d = nd;
            if d < best_d {
                best_d = d.clone();
                best.clone_from(&reps);
            }
        } else {
            reps[i] = old;
        }
    }
    let pts = expand(&best, group);
    assert_eq!(primal_sweep::sweep(&pts).unwrap().certificate.value, best_d);
    println!(
        "symmetric n={n} group=c{group} D_start={:.6} D={:.6} ({best_d}) D*N^(3/4)={:.4} \
         iterations={iterations} accepted={accepted} evaluations={} seconds={:.2} seed={seed}",
        to_f64(&start),
        to_f64(&best_d),
        to_f64(&best_d) * nf.powf(0.75),
        accepted + iterations,
        t.elapsed().as_secs_f64()
    );
    if let Some(path) = args.out {
        write_points(&path, &pts)?;
    }
    Ok(())
}
