//! Population annealing: `R` Metropolis chains cooled together and resampled by their Boltzmann
//! weights at every temperature step, each proposed set's exact edge discrepancy computed from
//! scratch by [`primal_sweep::sweep`]. A population search for small `N` (the records table's
//! N = 16): one annealing chain falls into the first deep basin it meets; resampling moves the
//! population's effort to the basins that stay low as the temperature falls.
//!
//! **Start.** `R` sets: each the given start, or `N` uniform points from the seeded
//! [`SearchRng`]; on the `2^-grid_bits` grid.
//!
//! **Schedule.** `steps` temperatures, geometric from `t0` to `t1`
//! (`T_k = t0 (t1/t0)^(k/(steps-1))`). At each, every chain makes `moves` Metropolis moves at
//! `T_k`: one point, chosen uniformly, gets a Gaussian step of deviation `sigma` in each
//! coordinate ([`gaussian_move`]), taken with probability `min(1, exp(-(D' - D)/T_k))` on the
//! f64 values of the exact rationals (the acceptance is a heuristic; no result depends on it
//! being exact). `sigma` is the population's: after each temperature it is multiplied by 1.1 if
//! more than `target` of that temperature's proposals were taken, divided by 1.1 otherwise
//! (kept in `[1e-7, 0.5]`).
//!
//! **Resampling.** Before each temperature after the first, chain `i` gets the weight
//! `exp(-(1/T_k - 1/T_{k-1}) (D_i - D_min))` and `R` chains are drawn by [`systematic`]
//! resampling (one uniform draw), a chain copied about `R w_i / sum w` times: chains in high
//! basins die out, low ones multiply. [`StepReport::families`] counts the distinct first-step
//! ancestors left; at 1 the run has become a single annealing.
//!
//! **Invariants.** Every chain's tracked value is the exact `D` of its set (the tests re-evaluate
//! every chain after every step); the best set is decided by exact comparisons only and is
//! re-evaluated from scratch at the end ([`PopulationResult::discrepancy`]). Reproducible from
//! the seed.
//!
//! ```
//! use record_search::population::{PopulationParams, population_anneal};
//! let params = PopulationParams { n: 6, chains: 8, steps: 4, moves: 20, ..Default::default() };
//! let r = population_anneal(None, &params, |_| {}).unwrap();
//! assert_eq!(r.points.len(), 6);
//! assert!(r.discrepancy.certificate.value <= r.start_best);
//! ```

use crate::SearchError;
use crate::anneal::Budget;
use crate::threshold::grid_snap;
use edge_core::EdgeDiscrepancy;
use geom_predicates::Point;
use geom_predicates::exact::to_f64;
use num_rational::BigRational;
use pattern_search::rng::SearchRng;
use std::time::Instant;

/// The parameters of [`population_anneal`] (module doc).
#[derive(Clone, Debug, PartialEq)]
pub struct PopulationParams {
    /// Points per set (ignored with a start, which gives it).
    pub n: usize,
    /// Chains in the population, `R` (at least 1).
    pub chains: usize,
    /// Temperature steps (at least 1).
    pub steps: usize,
    /// Metropolis moves of each chain at each temperature.
    pub moves: u64,
    /// The first temperature (> 0).
    pub t0: f64,
    /// The last temperature (> 0, at most `t0`).
    pub t1: f64,
    /// The first step deviation (> 0).
    pub sigma: f64,
    /// The acceptance rate the step is adapted to, in (0, 1).
    pub target: f64,
    /// Coordinates are multiples of `2^-grid_bits` (1 to 52).
    pub grid_bits: u32,
    /// The seed of the whole run.
    pub seed: u64,
}

impl Default for PopulationParams {
    fn default() -> PopulationParams {
        PopulationParams {
            n: 16,
            chains: 100,
            steps: 100,
            moves: 500,
            t0: 0.01,
            t1: 1e-6,
            sigma: 0.05,
            target: 0.4,
            grid_bits: 30,
            seed: 1,
        }
    }
}

/// One chain of the population: its set and the exact `D` tracked for it.
#[derive(Clone, Debug, PartialEq)]
pub struct Chain {
    /// The chain's set.
    pub points: Vec<Point>,
    /// Its exact edge discrepancy.
    pub d: BigRational,
    /// The index of its first-step ancestor.
    pub family: usize,
    /// `to_f64(&d)`, kept so that acceptance and resampling do not convert it again.
    f: f64,
}

/// What [`population_anneal`] reports after each temperature step.
#[derive(Debug)]
pub struct StepReport<'a> {
    /// The step, from 0.
    pub step: usize,
    /// Its temperature.
    pub temperature: f64,
    /// The population after the step's moves.
    pub chains: &'a [Chain],
    /// The exact best value so far.
    pub best: &'a BigRational,
    /// Distinct first-step ancestors among the chains.
    pub families: usize,
    /// The share of the step's proposals that were taken.
    pub acceptance: f64,
    /// The step deviation for the next step.
    pub sigma: f64,
}

/// The outcome of [`population_anneal`].
#[derive(Clone, Debug)]
pub struct PopulationResult {
    /// The best set seen (at the end of a temperature step).
    pub points: Vec<Point>,
    /// Its exact evaluation from scratch, with the certificate.
    pub discrepancy: EdgeDiscrepancy,
    /// The least exact `D` of the starting population.
    pub start_best: BigRational,
    /// The final population.
    pub chains: Vec<Chain>,
    /// Proposals (`iterations`), moves taken, exact evaluations, seconds.
    pub budget: Budget,
}

/// The exact edge discrepancy of `p`, from scratch.
fn exact_d(p: &[Point]) -> BigRational {
    primal_sweep::sweep(p)
        .expect("a non-empty set of valid points")
        .certificate
        .value
}

/// `old` moved by a Gaussian step of deviation `sigma` in each coordinate (two
/// [`SearchRng::normal`] draws, `x` first), each coordinate clamped to `[0, 1]` and rounded to
/// a multiple of `2^-grid_bits` (1 to 52), so it stays an exact short dyadic.
pub fn gaussian_move(rng: &mut SearchRng, old: Point, sigma: f64, grid_bits: u32) -> Point {
    let snap = grid_snap(grid_bits);
    let (zx, zy) = (rng.normal(), rng.normal());
    Point::new(snap(old.x() + sigma * zx), snap(old.y() + sigma * zy))
        .expect("snapped into the unit square")
}

/// Systematic resampling: `weights.len()` indices, index `i` about `len w_i / sum w` times, from
/// one uniform draw `u` in `[0, 1)`; in increasing order. The weights are finite and
/// non-negative with a positive sum.
///
/// ```
/// use record_search::population::systematic;
/// assert_eq!(systematic(&[0.0, 3.0, 0.0, 1.0], 0.5), vec![1, 1, 1, 3]);
/// ```
pub fn systematic(weights: &[f64], u: f64) -> Vec<usize> {
    let r = weights.len();
    let total: f64 = weights.iter().sum();
    let mut picks = Vec::with_capacity(r);
    let (mut i, mut acc) = (0, weights.first().copied().unwrap_or(0.0));
    for k in 0..r {
        let target = (u + k as f64) / r as f64 * total;
        while acc < target && i + 1 < r {
            i += 1;
            acc += weights[i];
        }
        picks.push(i);
    }
    picks
}

fn check(params: &PopulationParams, start: Option<&[Point]>) -> Result<(), SearchError> {
    let n = start.map_or(params.n, <[Point]>::len);
    if n == 0 {
        return Err(SearchError::EmptyPattern);
    }
    let positive = |v: f64| v.is_finite() && v > 0.0;
    let bad = if params.chains == 0 {
        Some(("chains", "must be at least 1"))
    } else if params.steps == 0 {
        Some(("steps", "must be at least 1"))
    } else if !positive(params.t0) || !positive(params.t1) {
        Some(("t0 and t1", "must be finite and positive"))
    } else if params.t1 > params.t0 {
        Some(("t1", "must not exceed t0: the temperatures fall"))
    } else if !positive(params.sigma) {
        Some(("sigma", "must be finite and positive"))
    } else if !(params.target > 0.0 && params.target < 1.0) {
        Some(("target", "must be in (0, 1)"))
    } else if !(1..=52).contains(&params.grid_bits) {
        Some(("grid_bits", "must be in 1 to 52"))
    } else {
        None
    };
    bad.map_or(Ok(()), |(name, rule)| Err(SearchError::invalid(name, rule)))
}

/// Population annealing (module doc) from `start` (every chain a copy) or from uniform sets of
/// `params.n` points; `observe` sees each step's report.
///
/// # Errors
/// [`SearchError::EmptyPattern`] for no points, [`SearchError::InvalidParameter`] for
/// parameters outside their documented ranges.
pub fn population_anneal(
    start: Option<&[Point]>,
    params: &PopulationParams,
    mut observe: impl FnMut(&StepReport<'_>),
) -> Result<PopulationResult, SearchError> {
    check(params, start)?;
    let clock = Instant::now();
    let n = start.map_or(params.n, <[Point]>::len);
    let mut rng = SearchRng::from_seed(params.seed);
    let mut chains = first_population(start, n, params, &mut rng);
    let mut budget = Budget {
        evaluations: params.chains as u64,
        ..Budget::default()
    };
    let first = lowest(&chains);
    let (mut best, mut best_d) = (first.points.clone(), first.d.clone());
    let start_best = best_d.clone();
    let temperature = |k: usize| match params.steps {
        1 => params.t0,
        s => params.t0 * (params.t1 / params.t0).powf(k as f64 / (s - 1) as f64),
    };
    let mut sigma = params.sigma;
    for k in 0..params.steps {
        let t = temperature(k);
        if k > 0 {
            chains = resample(&chains, 1.0 / t - 1.0 / temperature(k - 1), &mut rng);
        }
        let (tried, taken) = metropolis_moves(&mut chains, t, sigma, params, &mut rng, &mut budget);
        budget.accepted += taken;
        let low = lowest(&chains);
        if low.d < best_d {
            (best, best_d) = (low.points.clone(), low.d.clone());
        }
        let acceptance = if tried == 0 {
            0.0
        } else {
            taken as f64 / tried as f64
        };
        sigma = if acceptance > params.target {
            sigma * 1.1
        } else {
            sigma / 1.1
        }
        .clamp(1e-7, 0.5);
        observe(&StepReport {
            step: k,
            temperature: t,
            chains: &chains,
            best: &best_d,
            families: families(&chains),
            acceptance,
            sigma,
        });
    }
    let discrepancy = primal_sweep::sweep(&best).expect("a non-empty set of valid points");
    assert_eq!(
        discrepancy.certificate.value, best_d,
        "the best set re-evaluates to its value"
    );
    budget.seconds = clock.elapsed().as_secs_f64();
    Ok(PopulationResult {
        points: best,
        discrepancy,
        start_best,
        chains,
        budget,
    })
}

/// The first population: `params.chains` chains, each a copy of `start` or (without one) `n`
/// uniform points drawn in turn, snapped to the grid and evaluated exactly; chain `k` founds
/// family `k`.
fn first_population(
    start: Option<&[Point]>,
    n: usize,
    params: &PopulationParams,
    rng: &mut SearchRng,
) -> Vec<Chain> {
    let snap = grid_snap(params.grid_bits);
    (0..params.chains)
        .map(|family| {
            let raw: Vec<Point> = match start {
                Some(s) => s.to_vec(),
                None => (0..n).map(|_| rng.point()).collect(),
            };
            let points: Vec<Point> = raw
                .iter()
                .map(|p| Point::new(snap(p.x()), snap(p.y())).expect("snapped into the square"))
                .collect();
            let d = exact_d(&points);
            Chain {
                f: to_f64(&d),
                points,
                d,
                family,
            }
        })
        .collect()
}

/// The chain of the least exact `D` (the first of them).
fn lowest(chains: &[Chain]) -> &Chain {
    chains
        .iter()
        .min_by(|a, b| a.d.cmp(&b.d))
        .expect("chains >= 1")
}

/// The population resampled for the step from inverse temperature `beta` to `beta +
/// beta_step`: systematic resampling (one uniform draw) by the Boltzmann weights
/// `exp(-beta_step (f - f_min))`, shifted by the least `f` so that they stay finite.
fn resample(chains: &[Chain], beta_step: f64, rng: &mut SearchRng) -> Vec<Chain> {
    let f_min = chains.iter().map(|c| c.f).fold(f64::INFINITY, f64::min);
    let weights: Vec<f64> = chains
        .iter()
        .map(|c| (-beta_step * (c.f - f_min)).exp())
        .collect();
    let picks = systematic(&weights, rng.unit());
    picks.into_iter().map(|i| chains[i].clone()).collect()
}

/// `params.moves` Metropolis moves of each chain in turn at temperature `t`: a uniform point
/// gets a [`gaussian_move`] of deviation `sigma`, evaluated exactly from scratch and taken with
/// probability `min(1, exp(-(f' - f)/t))` on the f64 values (a move that rounds to no change is
/// not tried). Counts the proposals and evaluations in `budget`; returns the moves tried and
/// taken.
fn metropolis_moves(
    chains: &mut [Chain],
    t: f64,
    sigma: f64,
    params: &PopulationParams,
    rng: &mut SearchRng,
    budget: &mut Budget,
) -> (u64, u64) {
    let (mut tried, mut taken) = (0u64, 0u64);
    for c in chains {
        let n = c.points.len();
        for _ in 0..params.moves {
            budget.iterations += 1;
            let i = rng.below(n as u64) as usize;
            let old = c.points[i];
            let q = gaussian_move(rng, old, sigma, params.grid_bits);
            let u = rng.unit();
            if q == old {
                continue;
            }
            tried += 1;
            c.points[i] = q;
            let d = exact_d(&c.points);
            budget.evaluations += 1;
            let f = to_f64(&d);
            if f <= c.f || u < (-(f - c.f) / t).exp() {
                taken += 1;
                (c.f, c.d) = (f, d);
            } else {
                c.points[i] = old;
            }
        }
    }
    (tried, taken)
}

/// Distinct first-step ancestors among the chains.
fn families(chains: &[Chain]) -> usize {
    let mut families: Vec<usize> = chains.iter().map(|c| c.family).collect();
    families.sort_unstable();
    families.dedup();
    families.len()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn systematic_resampling_copies_by_weight() {
        assert_eq!(systematic(&[1.0, 1.0, 1.0, 1.0], 0.5), vec![0, 1, 2, 3]);
        assert_eq!(systematic(&[0.0, 3.0, 0.0, 1.0], 0.5), vec![1, 1, 1, 3]);
        assert_eq!(systematic(&[1.0, 0.0, 0.0, 0.0], 0.99), vec![0, 0, 0, 0]);
        // A vanishing weight holds no copy; a dominant one holds all.
        assert!(!systematic(&[1.0, 1e-300, 1.0, 1.0], 0.0).contains(&1));
        assert_eq!(systematic(&[1e-300, 1.0, 1e-300], 0.3), vec![1, 1, 1]);
    }

    #[test]
    fn every_chain_tracks_its_sets_exact_value_at_every_step() {
        let params = PopulationParams {
            n: 7,
            chains: 6,
            steps: 6,
            moves: 30,
            seed: 5,
            ..Default::default()
        };
        let mut steps = 0;
        let mut last_best: Option<BigRational> = None;
        let r = population_anneal(None, &params, |s| {
            steps += 1;
            for c in s.chains {
                assert_eq!(exact_d(&c.points), c.d, "step {}", s.step);
            }
            // The best never rises and is no worse than the population's.
            assert!(s.chains.iter().all(|c| s.best <= &c.d));
            if let Some(b) = &last_best {
                assert!(s.best <= b);
            }
            last_best = Some(s.best.clone());
            assert!((1..=params.chains).contains(&s.families));
        })
        .unwrap();
        assert_eq!(steps, params.steps);
        assert_eq!(Some(r.discrepancy.certificate.value.clone()), last_best);
        assert!(r.discrepancy.certificate.value <= r.start_best);
        assert_eq!(r.budget.iterations, 6 * 6 * 30);
        // Reproducible from the seed.
        let again = population_anneal(None, &params, |_| {}).unwrap();
        assert_eq!(again.points, r.points);
        assert_eq!(again.chains, r.chains);
    }

    #[test]
    fn with_one_move_a_step_every_accepted_state_is_re_evaluated() {
        // One move per chain and step: each state a chain accepts is the state the report after
        // that step shows, and each must be its set's exact value.
        let params = PopulationParams {
            n: 6,
            chains: 4,
            steps: 60,
            moves: 1,
            t0: 0.05,
            t1: 1e-3,
            seed: 9,
            ..Default::default()
        };
        let mut reports = 0;
        let r = population_anneal(None, &params, |s| {
            reports += 1;
            for (i, c) in s.chains.iter().enumerate() {
                assert_eq!(exact_d(&c.points), c.d, "step {} chain {i}", s.step);
            }
        })
        .unwrap();
        assert_eq!(reports, 60);
        assert!(
            r.budget.accepted > 10,
            "moves were taken: {}",
            r.budget.accepted
        );
        assert!(r.budget.accepted <= 4 * 60);
    }

    #[test]
    fn a_start_is_copied_into_every_chain_on_the_grid() {
        let start = vec![
            Point::new(0.1, 0.2).unwrap(),
            Point::new(0.7, 0.6).unwrap(),
            Point::new(1.0 / 3.0, 0.5).unwrap(),
        ];
        let params = PopulationParams {
            chains: 3,
            steps: 1,
            moves: 0,
            grid_bits: 4,
            ..Default::default()
        };
        let r = population_anneal(Some(&start), &params, |_| {}).unwrap();
        let snapped = vec![
            Point::new(0.125, 0.1875).unwrap(),
            Point::new(0.6875, 0.625).unwrap(),
            Point::new(0.3125, 0.5).unwrap(),
        ];
        assert!(r.chains.iter().all(|c| c.points == snapped));
        assert_eq!(r.points, snapped);
    }

    #[test]
    fn bad_parameters_are_refused() {
        let ok = PopulationParams::default();
        let refused = |p: &PopulationParams| population_anneal(None, p, |_| {}).unwrap_err();
        let empty = PopulationParams { n: 0, ..ok.clone() };
        assert_eq!(refused(&empty), SearchError::EmptyPattern);
        let mut invalid = vec![ok.clone(); 6];
        invalid[0].chains = 0;
        invalid[1].t1 = 0.0;
        invalid[2].target = 1.0;
        invalid[3].grid_bits = 53;
        invalid[4].sigma = f64::NAN;
        invalid[5].t1 = 2.0 * ok.t0;
        for p in &invalid {
            assert!(
                matches!(refused(p), SearchError::InvalidParameter(_)),
                "{p:?}"
            );
        }
    }
}
