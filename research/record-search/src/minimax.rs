//! Minimax descent: every point moves at once, by a linear program over the lines near the
//! maximum, and the exact engine accepts the step only when `D` strictly drops.
//!
//! A pattern polished by single-point moves has hundreds to thousands of lines within 1% of its
//! maximum, so a move of one point lowers `D` only once every line near the top has been lowered
//! by some other move: single-point searches ([`bound_anneal`](crate::bound_anneal())) crawl
//! there. This search moves all the points that define those lines together.
//!
//! # One round
//! 1. The band: every candidate line with `d >= theta = (1 - level) D`, from a run of the
//!    branch-and-bound engine with [`line_bound::Options::collect_above`].
//! 2. The linear model. A band line through two data points turns with them; its counts stay
//!    the same as long as no other point crosses it, and its area changes to first order by
//!    the gradient of `line_gradient` (a line through a point and a corner turns about the
//!    corner; a special slope or a vertical translates with its point). Each of the line's two
//!    terms, `A - C_open / N` and `C_closed / N - A`, that reaches `theta` is a linear function
//!    of the moves.
//! 3. The step: the linear program "minimise `t` such that every term of the model is at most
//!    `t`, every move is within the trust radius `r` in each coordinate, and every other point
//!    within `guard * r` of a band line that turns with its points keeps its side of it (the
//!    linearised orientation; a line that translates is not guarded);
//!    with `one_sided`, only the crossings that raise the line are forbidden (a point may leave
//!    the side that holds too many points). Solved in `f64` (an interior point, a first-order
//!    method or a simplex, by size: `Lp`); moves are rounded to the `2^-grid_bits` grid and
//!    clamped to the square.
//! 4. The decision, exact: the branch-and-bound engine with the current `D` as its target
//!    ("is `D(P') >= D(P)`?") either finds a line at least `D(P)` (the step is rejected, `r`
//!    halves) or finishes below it with the exact `D(P')` and the lines at `(1 - level) D(P)`
//!    (the step is accepted, `r` grows by half). Those are the next band, unless `D` fell by
//!    more than a quarter of the band's depth: then one more run collects the band of `P'`.
//!
//! Only step 4 decides, and it is exact: the linear model, the solver and the rounding only
//! propose. So every accepted state's `D` is exact and strictly below the previous one, and
//! the final value is re-checked from scratch.
//!
//! ```
//! use record_search::{MinimaxParams, minimax};
//! let start = sampling_patterns::jittered(8, 1).unwrap();
//! let params = MinimaxParams { rounds: 10, level: 0.05, threads: 1, ..MinimaxParams::default() };
//! let r = minimax(start, &params).unwrap();
//! // Every accepted step strictly lowered the exact D, and the last value is the engine's.
//! assert!(r.trace.windows(2).all(|w| w[1].d < w[0].d));
//! assert_eq!(r.trace.last().unwrap().d, r.discrepancy.certificate.value);
//! assert_eq!(r.discrepancy.certificate.value, primal_sweep::sweep(&r.points).unwrap().certificate.value);
//! ```
//!
//! # What it does, and where it stops
//! Each accepted step leaves the lines it lowered tied near the new maximum, so the band grows
//! (at `N = 4096`, 1%: from about 500 lines to 8 000) until the active lines are about as many
//! as the moving coordinates; the combinatorics (which point is on which side of which line)
//! never change, and the descent stalls in a local minimum of `D` over patterns with those
//! combinatorics. It is then a polishing step: the records search alternates it with a short
//! threshold-accepting run that changes the combinatorics (basin hopping, `docs/records.md`).
//! One stall it returns to even from there: a point on the midline `y = 1/2` (or `x = 1/2`)
//! whose fan of steep (flat) lines holds the maximum. Those lines' areas all equal the point's
//! abscissa (ordinate), whatever their other point, so `D` is half the spread of the fan's
//! counts and only moves that change the counts can lower it (`docs/records.md`, "the midline
//! floor").

use crate::SearchError;
use crate::line_gradient::{area_gradient_pivot, area_gradient_translation, orientation_gradient};
use crate::lp::{Choice, Lp};
use crate::threshold::grid_snap;
use edge_core::{Candidate, CandidateKind, EdgeDiscrepancy};
use geom_predicates::exact::{f64_at_least, to_f64};
use geom_predicates::{Enclosure, Point, area_left_f64};
use num_rational::BigRational;
use pattern_search::TraceStep;
use std::collections::HashMap;
use std::time::Instant;

/// Parameters of [`minimax`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MinimaxParams {
    /// Steps proposed (each costs one linear program and one engine run).
    pub rounds: u32,
    /// The band's depth: lines with `d >= (1 - level) D` enter the model (in `(0, 1)`).
    pub level: f64,
    /// The first trust radius, in units of `1 / N` (positive).
    pub radius: f64,
    /// Other points within `guard * r` of a band line that turns with its points keep their side
    /// of it (non-negative).
    pub guard: f64,
    /// Guard only the crossings that raise a line: a point may leave the side of a band line
    /// that holds too many points, or enter the side that holds too few.
    pub one_sided: bool,
    /// Linear programs with at most this many variables go to the interior point (two
    /// variables per moving point; the `lp` module says why).
    pub interior_point_vars: usize,
    /// Linear programs with more than this many variables go to the first-order method
    /// (restarted PDHG), those between the two thresholds to the simplex (none by default).
    pub first_order_vars: usize,
    /// The first-order method's iteration budget per program (positive; it stops earlier at a
    /// certified gap of 2% of its gain). On flattened maxima at `N = 4096` the budget binds;
    /// `docs/pattern-search.md` has the measurement behind the default.
    pub first_order_iterations: usize,
    /// New coordinates are multiples of `2^-grid_bits` (1 to 52).
    pub grid_bits: u32,
    /// Engine threads (`0`: all cores).
    pub threads: usize,
}

impl Default for MinimaxParams {
    fn default() -> MinimaxParams {
        MinimaxParams {
            rounds: 100,
            level: 0.01,
            radius: 0.01,
            guard: 4.0,
            one_sided: true,
            interior_point_vars: 4000,
            first_order_vars: 4000,
            first_order_iterations: 5_000,
            grid_bits: 40,
            threads: 0,
        }
    }
}

/// Counters of a [`minimax`] run.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct MinimaxStats {
    /// Steps accepted (each strictly lowered `D`).
    pub accepted: u32,
    /// Steps whose linear program found no move or failed.
    pub no_step: u32,
    /// Band lines at the last round.
    pub band_lines: usize,
    /// Linear-program constraints at the last round.
    pub constraints: usize,
    /// Seconds in the linear programs.
    pub lp_seconds: f64,
    /// Seconds in the engine.
    pub engine_seconds: f64,
    /// The trust radius at the end, in units of `1 / N`.
    pub radius: f64,
}

/// The outcome of [`minimax`].
#[derive(Clone, Debug)]
pub struct MinimaxResult {
    /// The final pattern.
    pub points: Vec<Point>,
    /// Its edge discrepancy, re-evaluated from scratch by [`line_bound::bound_with`] (on
    /// `threads` threads).
    pub discrepancy: EdgeDiscrepancy,
    /// `D` at the start and after each accepted step (iteration = round, 1-based).
    pub trace: Vec<TraceStep>,
    /// Counters.
    pub stats: MinimaxStats,
}

fn check(p: &MinimaxParams) -> Result<(), SearchError> {
    let bad = |name, rule| Err(SearchError::invalid(name, rule));
    if !(p.level > 0.0 && p.level < 1.0) {
        return bad("level", "must be in (0, 1)");
    }
    if !(p.radius > 0.0 && p.radius.is_finite()) {
        return bad("radius", "must be positive and finite");
    }
    if !(p.guard >= 0.0 && p.guard.is_finite()) {
        return bad("guard", "must be non-negative and finite");
    }
    if p.first_order_iterations == 0 {
        return bad("first_order_iterations", "must be positive");
    }
    if !(1..=52).contains(&p.grid_bits) {
        return bad("grid_bits", "must be in 1..=52");
    }
    Ok(())
}

/// The minimax descent from `start` (module doc). Deterministic: no randomness, and the engine's
/// value does not depend on the thread count.
///
/// # Errors
/// [`SearchError::EmptyPattern`] for an empty start, [`SearchError::InvalidParameter`] for a
/// parameter outside its range.
pub fn minimax(start: Vec<Point>, params: &MinimaxParams) -> Result<MinimaxResult, SearchError> {
    minimax_observed(start, params, |_, _, _, _| {})
}

/// [`minimax`], calling `observe(round, points, d, stats)` with the start (round 0) and every
/// accepted state, and the counters so far.
///
/// # Errors
/// As [`minimax`].
pub fn minimax_observed(
    start: Vec<Point>,
    params: &MinimaxParams,
    mut observe: impl FnMut(u32, &[Point], &BigRational, &MinimaxStats),
) -> Result<MinimaxResult, SearchError> {
    check(params)?;
    if start.is_empty() {
        return Err(SearchError::EmptyPattern);
    }
    let n = start.len();
    let mut stats = MinimaxStats::default();
    let mut points = start;
    let clock = Instant::now();
    let first = line_bound::bound_with(
        &points,
        &line_bound::Options {
            threads: params.threads,
            ..line_bound::Options::default()
        },
    )
    .map_err(|_| SearchError::EmptyPattern)?;
    let mut d = first.result.certificate.value;
    let mut band = collect(&points, &d, params, None).1;
    stats.engine_seconds += clock.elapsed().as_secs_f64();
    observe(0, &points, &d, &stats);
    let mut trace = vec![TraceStep {
        iteration: 0,
        d: d.clone(),
    }];
    let mut radius = params.radius;
    for round in 1..=params.rounds {
        let clock = Instant::now();
        let step = propose(&points, &band, to_f64(&d), radius / n as f64, params);
        stats.lp_seconds += clock.elapsed().as_secs_f64();
        stats.band_lines = band.len();
        let Some((trial, constraints)) = step else {
            stats.no_step += 1;
            radius *= 0.5;
            continue;
        };
        stats.constraints = constraints;
        let clock = Instant::now();
        let (below, lines) = collect(&trial, &d, params, Some(&d));
        stats.engine_seconds += clock.elapsed().as_secs_f64();
        match below {
            Some(value) => {
                points = trial;
                // The run collected the lines at `(1 - level)` of the old `D`; when `D` fell by
                // more than a quarter of the band's depth, collect the new band afresh (a step
                // that falls by more than `level` would otherwise leave it empty).
                let depth = to_f64(&d) * params.level;
                band = if to_f64(&d) - to_f64(&value) > 0.25 * depth {
                    let clock = Instant::now();
                    let fresh = collect(&points, &value, params, None).1;
                    stats.engine_seconds += clock.elapsed().as_secs_f64();
                    fresh
                } else {
                    lines
                };
                d = value;
                stats.accepted += 1;
                radius *= 1.5;
                stats.radius = radius;
                observe(round, &points, &d, &stats);
                trace.push(TraceStep {
                    iteration: u64::from(round),
                    d: d.clone(),
                });
            }
            None => radius *= 0.5,
        }
    }
    stats.radius = radius;
    let discrepancy = line_bound::bound_with(
        &points,
        &line_bound::Options {
            threads: params.threads,
            ..line_bound::Options::default()
        },
    )
    .map_err(|_| SearchError::EmptyPattern)?
    .result;
    assert_eq!(
        discrepancy.certificate.value, d,
        "bug: the tracked D differs from a fresh evaluation"
    );
    Ok(MinimaxResult {
        points,
        discrepancy,
        trace,
        stats,
    })
}

/// One engine run over `points` collecting the lines at `(1 - level) d`. With `target`: `None`
/// when some line is at least the target, else the exact value (strictly below it); without,
/// the exact value.
fn collect(
    points: &[Point],
    d: &BigRational,
    params: &MinimaxParams,
    target: Option<&BigRational>,
) -> (Option<BigRational>, Vec<(Candidate, Enclosure)>) {
    let theta = (to_f64(d) * (1.0 - params.level)).next_down();
    let target = target.map(f64_at_least);
    let opts = line_bound::Options {
        threads: params.threads,
        target,
        collect_above: Some(theta),
        ..line_bound::Options::default()
    };
    let out = line_bound::bound_with(points, &opts).expect("the pattern is not empty");
    if out.upper.is_some() {
        return (None, Vec::new());
    }
    let value = out.result.certificate.value;
    if target.is_some_and(|_| &value >= d) {
        return (None, Vec::new());
    }
    (Some(value), out.collected)
}

/// What moves a band line: the data points it turns with (pivot) or translates with.
enum Motion {
    Pivot(Option<usize>, Option<usize>),
    Translate(usize),
    Fixed,
}

fn motion(line: &Candidate, index: &HashMap<(u64, u64), usize>) -> Motion {
    let key = |p: Point| index.get(&(p.x().to_bits(), p.y().to_bits())).copied();
    let [a, b] = line.through;
    let (ia, ib) = (key(a), key(b));
    match line.kind {
        CandidateKind::PointPair | CandidateKind::PointCorner => Motion::Pivot(ia, ib),
        CandidateKind::CornerPair => Motion::Fixed,
        CandidateKind::SpecialSlope | CandidateKind::Vertical => match (ia, ib) {
            (Some(_), Some(_)) => Motion::Pivot(ia, ib),
            (Some(i), None) | (None, Some(i)) => Motion::Translate(i),
            (None, None) => Motion::Fixed,
        },
    }
}

/// The step of the linear program (module doc, step 3), rounded; `None` when the solver fails
/// or the step moves nothing. Also returns the number of constraints.
fn propose(
    points: &[Point],
    band: &[(Candidate, Enclosure)],
    d: f64,
    r: f64,
    params: &MinimaxParams,
) -> Option<(Vec<Point>, usize)> {
    let nf = points.len() as f64;
    let theta = d * (1.0 - params.level);
    let index: HashMap<(u64, u64), usize> = points
        .iter()
        .enumerate()
        .map(|(i, p)| ((p.x().to_bits(), p.y().to_bits()), i))
        .collect();
    let mut model = StepModel::new(points, r);
    for (line, _) in band {
        let [a, b] = line.through;
        let area = area_left_f64(a, b);
        let terms = [
            (area - line.counts.open as f64 / nf, 1.0),
            (line.counts.closed as f64 / nf - area, -1.0),
        ];
        let motion = motion(line, &index);
        model.bound_terms(&terms, &area_gradients(&motion, a, b), theta, d);
        if let Motion::Pivot(ia, ib) = motion {
            // A point may cross a line freely where that lowers the line's active term: out
            // of its left side when the left holds too many points, into it when too few.
            let excess_left = terms[1].0 >= theta && terms[0].0 < theta;
            let deficit_left = terms[0].0 >= theta && terms[1].0 < theta;
            model.guard_sides([a, b], [ia, ib], (excess_left, deficit_left), params);
        }
    }
    model.solve(params)
}

/// The gradient of a band line's area with respect to each point that moves it.
fn area_gradients(motion: &Motion, a: Point, b: Point) -> Vec<(usize, [f64; 2])> {
    match *motion {
        Motion::Pivot(ia, ib) => {
            let (ga, gb) = area_gradient_pivot(a, b);
            [(ia, ga), (ib, gb)]
                .into_iter()
                .filter_map(|(i, g)| i.map(|i| (i, g)))
                .collect()
        }
        Motion::Translate(i) => vec![(i, area_gradient_translation(a, b))],
        Motion::Fixed => Vec::new(),
    }
}

/// The linear program of one step as it is built: the variable `t` (in units of `d`) and each
/// moving point's `(u, v)` (in units of the trust radius `r`, within the square), created on
/// first use in the order of the band, and the constraints so far.
struct StepModel<'a> {
    points: &'a [Point],
    r: f64,
    lp: Lp,
    t: usize,
    vars: HashMap<usize, [usize; 2]>,
    constraints: usize,
}

impl<'a> StepModel<'a> {
    fn new(points: &'a [Point], r: f64) -> StepModel<'a> {
        let mut lp = Lp::default();
        let t = lp.add_var((0.0, 2.0));
        StepModel {
            points,
            r,
            lp,
            t,
            vars: HashMap::new(),
            constraints: 0,
        }
    }

    /// The variables `(u, v)` of point `i`'s move.
    fn var(&mut self, i: usize) -> [usize; 2] {
        let (lp, p, r) = (&mut self.lp, self.points[i], self.r);
        *self.vars.entry(i).or_insert_with(|| {
            let range = |c: f64| (((0.0 - c) / r).max(-1.0), ((1.0 - c) / r).min(1.0));
            [lp.add_var(range(p.x())), lp.add_var(range(p.y()))]
        })
    }

    /// For each term `(value, sign)` of a band line at or above `theta`: `value + sign * grad .
    /// (r w) <= t d`, in units of `d`, with `grads` the area's gradients.
    fn bound_terms(
        &mut self,
        terms: &[(f64, f64); 2],
        grads: &[(usize, [f64; 2])],
        theta: f64,
        d: f64,
    ) {
        let r = self.r;
        for &(value, sign) in terms {
            if value < theta {
                continue;
            }
            let mut expr: Vec<(usize, f64)> = vec![(self.t, -1.0)];
            for &(i, g) in grads {
                let [u, v] = self.var(i);
                expr.push((u, sign * g[0] * r / d));
                expr.push((v, sign * g[1] * r / d));
            }
            self.lp.add_le(expr, -value / d);
            self.constraints += 1;
        }
    }

    /// The other points within `guard * r` (scaled by their position along it) of the line
    /// through `a` and `b`, which turns with its points `ia` and `ib`, keep their side of it
    /// (the linearised orientation); with `one_sided`, a point may leave the left side when it
    /// holds too many points (`excess_left`) or enter it when too few (`deficit_left`).
    fn guard_sides(
        &mut self,
        [a, b]: [Point; 2],
        [ia, ib]: [Option<usize>; 2],
        (excess_left, deficit_left): (bool, bool),
        params: &MinimaxParams,
    ) {
        let r = self.r;
        let len2 = (b.x() - a.x()).powi(2) + (b.y() - a.y()).powi(2);
        let len = len2.sqrt();
        for (k, &pk) in self.points.iter().enumerate() {
            if Some(k) == ia || Some(k) == ib {
                continue;
            }
            let (f, g) = orientation_gradient(a, b, pk);
            if f == 0.0
                || params.one_sided && ((excess_left && f > 0.0) || (deficit_left && f < 0.0))
            {
                continue;
            }
            let s = (pk.x() - a.x()) * (b.x() - a.x()) + (pk.y() - a.y()) * (b.y() - a.y());
            let tk = s / len2;
            let reach = params.guard * r * (1.0 + tk.abs() + (1.0 - tk).abs());
            if (f / len).abs() > reach {
                continue;
            }
            // sign(f) * (f + sum grad . (r w)) >= 0, in units of r * len.
            let sf = f.signum();
            let mut expr: Vec<(usize, f64)> = Vec::new();
            for (i, gi) in [(ia, g[0]), (ib, g[1]), (Some(k), g[2])] {
                if let Some(i) = i {
                    let [u, v] = self.var(i);
                    expr.push((u, -sf * gi[0] / len));
                    expr.push((v, -sf * gi[1] / len));
                }
            }
            self.lp.add_le(expr, f.abs() / (r * len));
            self.constraints += 1;
        }
    }

    /// The program solved (minimising `t`, by the solver its size picks) and its moves rounded
    /// to the grid, with the number of constraints; `None` when nothing moves, the solver fails
    /// or the rounded step moves nothing.
    fn solve(self, params: &MinimaxParams) -> Option<(Vec<Point>, usize)> {
        if self.vars.is_empty() {
            return None;
        }
        let choice = Choice {
            interior_point_vars: params.interior_point_vars,
            first_order_vars: params.first_order_vars,
            first_order_iterations: params.first_order_iterations,
        };
        let solution = self.lp.minimise(self.t, &choice)?;
        let snap = grid_snap(params.grid_bits);
        let (points, r) = (self.points, self.r);
        let mut trial = points.to_vec();
        let mut moved = false;
        for (&i, &[u, v]) in &self.vars {
            let p = points[i];
            let q =
                Point::new(snap(p.x() + r * solution[u]), snap(p.y() + r * solution[v])).ok()?;
            moved |= q != p;
            trial[i] = q;
        }
        moved.then_some((trial, self.constraints))
    }
}
