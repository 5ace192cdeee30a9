//! Plain Metropolis simulated annealing over single-point Gaussian moves, with the exact edge
//! discrepancy of every proposed set computed from scratch by [`primal_sweep::sweep`].
//!
//! ```text
//! record-search metropolis N START ITERATIONS SEED [OUT] [--t0 T] [--t1 T] [--sigma S]
//!     [--target A] [--bits B]
//! ```
//!
//! `START` is a start pattern (`start.rs`: `jittered:S`, `halton`, `grid`, `uniform:S`,
//! `lattice:...` or `file:PATH`). Options: `--t0` (first temperature, default `0.01`), `--t1`
//! (last, default `1e-6`), `--sigma` (first step, default `0.05`), `--target` (acceptance rate
//! the step is adapted to, default `0.4`), `--bits` (coordinates are multiples of `2^-bits`,
//! default 30).
//!
//! **Move.** One point, chosen uniformly, gets a Gaussian step of standard deviation `sigma` in
//! each coordinate (`record_search::population::gaussian_move`: Box-Muller on the seeded
//! [`SearchRng`]); the new point is clamped to `[0, 1]` and rounded to the `2^-bits` grid, so
//! every coordinate stays an exact short dyadic.
//!
//! **Acceptance.** With `D` and `D'` the exact values before and after, the move is taken with
//! probability `min(1, exp(-(D' - D)/T))`, using the f64 values of the exact rationals: the
//! acceptance is a heuristic. Only the exact value decides the best set, which is kept and
//! re-evaluated from scratch at the end (asserted equal).
//!
//! **Schedule.** Geometric cooling: `T_i = t0 (t1/t0)^(i/M)` over the `M = ITERATIONS` moves.
//! Every 500 moves the step is multiplied by 1.1 if the acceptance rate of those moves was above
//! `target`, divided by 1.1 otherwise (kept in `[1e-7, 0.5]`), so it shrinks as `T` falls.
//!
//! Prints the start and best `D` (exact and f64), the budget (moves, evaluations, accepted,
//! seconds, evaluations per second), and writes the best set (shortest round-trip decimals) to
//! `OUT`, also every time the best improves (so a run cut short leaves its best set).
use crate::start::{Error, RunArgs, write_points};
use geom_predicates::Point;
use geom_predicates::exact::to_f64;
use num_rational::BigRational;
use pattern_search::rng::SearchRng;
use record_search::population::gaussian_move;
use std::time::Instant;

/// The exact edge discrepancy of `p`.
fn exact_d(p: &[Point]) -> BigRational {
    primal_sweep::sweep(p)
        .expect("a valid point set")
        .certificate
        .value
}

/// `record-search metropolis`: plain Metropolis annealing, every set evaluated from scratch.
#[derive(Debug, clap::Args)]
#[command(mut_arg("out", |a| {
    a.help("Where to write the best set (also whenever it improves)")
}))]
pub struct Args {
    #[command(flatten)]
    run: RunArgs,
    /// The first temperature.
    #[arg(long, default_value_t = 0.01)]
    t0: f64,
    /// The last temperature.
    #[arg(long, default_value_t = 1e-6)]
    t1: f64,
    /// The first step's standard deviation.
    #[arg(long, default_value_t = 0.05)]
    sigma: f64,
    /// The acceptance rate the step is adapted to.
    #[arg(long, default_value_t = 0.4)]
    target: f64,
    /// Coordinates are multiples of 2^-bits (1 to 52).
    #[arg(long, default_value_t = 30)]
    bits: u32,
}

/// Runs the chain and prints its result line.
pub fn run(args: Args) -> Result<(), Error> {
    let Args {
        t0,
        t1,
        mut sigma,
        target,
        bits,
        ..
    } = args;
    let (n, iterations, seed) = (args.run.n, args.run.iterations, args.run.seed);
    let out = args.run.out;
    if !(t0 > 0.0 && t1 > 0.0 && sigma > 0.0 && (1..=52).contains(&bits)) {
        return Err("t0, t1 and sigma must be positive and bits in 1..=52".into());
    }
    let scale = (bits as f64).exp2();
    let mut rng = SearchRng::from_seed(seed);
    let mut cur: Vec<Point> = args
        .run
        .start
        .pattern(n)?
        .into_iter()
        .map(|p| {
            let r = |c: f64| (c * scale).round() / scale;
            Point::new(r(p.x()), r(p.y())).expect("in the unit square")
        })
        .collect();

    let clock = Instant::now();
    let mut d_cur = exact_d(&cur);
    let d_start = d_cur.clone();
    let mut f_cur = to_f64(&d_cur);
    let mut best = cur.clone();
    let mut d_best = d_cur.clone();
    let (mut evaluations, mut accepted, mut window_acc, mut improvements) = (1u64, 0u64, 0u64, 0);
    let ratio = t1 / t0;
    for i in 0..iterations {
        let t = t0 * ratio.powf(i as f64 / iterations as f64);
        let k = rng.below(n as u64) as usize;
        let old = cur[k];
        let q = gaussian_move(&mut rng, old, sigma, bits);
        let u = rng.unit();
        if q != old {
            cur[k] = q;
            let d_new = exact_d(&cur);
            evaluations += 1;
            let f_new = to_f64(&d_new);
            if f_new <= f_cur || u < (-(f_new - f_cur) / t).exp() {
                accepted += 1;
                window_acc += 1;
                f_cur = f_new;
                if d_new < d_best {
                    d_best = d_new.clone();
                    best = cur.clone();
                    improvements += 1;
                    if let Some(path) = &out {
                        write_points(path, &best)?;
                    }
                }
                d_cur = d_new;
            } else {
                cur[k] = old;
            }
        }
        if (i + 1) % 500 == 0 {
            sigma = if window_acc as f64 / 500.0 > target {
                sigma * 1.1
            } else {
                sigma / 1.1
            }
            .clamp(1e-7, 0.5);
            window_acc = 0;
        }
    }
    let seconds = clock.elapsed().as_secs_f64();
    assert_eq!(
        exact_d(&best),
        d_best,
        "the best set re-evaluates to its value"
    );
    assert_eq!(
        exact_d(&cur),
        d_cur,
        "the current set re-evaluates to its value"
    );
    println!(
        "metropolis n={n} start={} seed={seed} D_start={:.6} D={:.8} ({d_best}) \
         below_0.125={:.2}% iterations={iterations} evaluations={evaluations} accepted={accepted} \
         improvements={improvements} seconds={seconds:.2} evals_per_s={:.0} t0={t0} t1={t1} \
         final_sigma={sigma:.3e} bits={bits}",
        args.run.start,
        to_f64(&d_start),
        to_f64(&d_best),
        100.0 * (1.0 - to_f64(&d_best) / 0.125),
        evaluations as f64 / seconds,
    );
    if let Some(path) = out {
        write_points(&path, &best)?;
    }
    Ok(())
}
