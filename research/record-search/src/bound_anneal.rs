//! Threshold accepting for large `N`, with the branch-and-bound engine ([`line_bound`]) as the
//! exact test in the loop instead of an incremental line table.
//!
//! # Why
//! [`anneal`](crate::anneal()) keeps every candidate line of the pattern in a table, so an
//! accepted move costs O(N^2): about 8 M lines (0.5 GiB) at `N = 4096`. Threshold accepting only
//! needs the answer to "is `D(P') < t`?" for a threshold `t`, and
//! [`line_bound::Options::target`] answers it: the search stops as soon as it proves a line of
//! value `>= t` (a rejection), and otherwise finishes with the exact value, below `t`. Memory is
//! O(N); no table.
//!
//! # The search
//! The state is a pattern `P` and its exact `D(P)`. Each of `iterations` steps proposes moving one
//! point to `q`; with the slack `s` of the current stage the move is made iff `D(P') < D(P) + s`
//! exactly. The best pattern seen is kept and returned.
//!
//! **Moves** (the same two kinds as [`anneal`](crate::anneal())). With probability
//! `aimed_fraction` the move is aimed at a *hot line*: the current worst line (the certificate of
//! `D(P)`) with probability 1/2, else one of the last `pool` lines that proved a rejection (a line
//! of `P'` with `d >= t`, so of `P` with `d >= t - 1/N`). If the line has too many points on its
//! counted side, one of the three points nearest to it on that side (or on it) is moved across, to
//! distance `u * step` beyond it (`u` uniform in `(0, 1)`); if too few, one of the three nearest on
//! the other side is moved in. Otherwise the move is local: a uniform index and a triangular
//! displacement on `(-step, step)` in each coordinate. New coordinates are rounded to multiples of
//! `2^-grid_bits` and clamped to `[0, 1]`; a move that rounds to no change is skipped.
//!
//! **The test of one move.** First the hot lines are re-counted for `P'` (exact orientations,
//! O(N) each) and their `d` enclosed ([`edge_core::discrepancy::d_enclosure`]): a proven
//! `d >= D + s` rejects at once. Otherwise the engine runs with `target = t`, the least f64 `>=
//! D + s`, one thread, and `lower_bound` the largest proven lower end of those enclosures (and of
//! `D - 1/N`: one moved point changes every `d` by at most `1/N`), so cells that cannot beat a
//! known line are dropped from the start. If it stops at the target, the line it found has a
//! value proven `>= t >= D + s`: reject. If it finishes, its value is `D(P')` exactly and the move
//! is accepted iff `D(P') < D + s` (an exact comparison of rationals).
//!
//! **Moves that keep the worst line** (with `region_tests`, the default): when the old and the
//! new position of the moved point are strictly on the same side of the current worst line
//! `L` (two exact orientations), every line that has both strictly on one side keeps its
//! value, `L` among them, so `D(P') >= D` and `D(P') = max(D, R)` where `R` is the maximum
//! over the lines that may separate the two positions: a run of the engine restricted to them
//! ([`line_bound::Options::separating`]), with `D` as its lower bound, costs a small part of a
//! full run (the lines through a short segment are a thin strip of the line space). If the
//! global maximum `L'` of `P'` exceeds `D`, its value changed, so `L'` separates or touches the
//! two positions and the region run finds it; otherwise `D(P') = D`, which `L` attains. In the
//! last stage (no slack) such a move cannot be accepted and is rejected without the engine.
//! A move across the worst line is tested over the same region first (with slack `s > 0`):
//! the lines outside it keep values at most `D < D + s`, so `D(P') >= D + s` iff the region
//! holds a line of value `>= D + s`, and a rejection costs a region run. Only an accepted move
//! across the worst line takes a full run, for the exact value of `D(P')` (with the region's
//! maximum as its lower bound); in the last stage these moves take the full test.
//!
//! **The band** (`band > 0`, 1% by default, with region tests). Moves across the worst line
//! still need the new maximum over the lines the move leaves unchanged. The search keeps it:
//! the *band* holds every candidate line of the current pattern whose `d` may be at least a
//! level `theta` (collected by a full run with [`line_bound::Options::collect_above`], at
//! `theta` just below `(1 - band) D`). A move is then one region run that also collects the
//! region's lines at `theta`; with `R` its maximum and `M` the exact maximum over the band's
//! lines that the move leaves unchanged (two exact orientations per line, values evaluated
//! lazily and kept), every candidate line of `P'` is in the region, in the band or below
//! `theta`, so `D(P') = max(R, M)` whenever that is at least `theta`, and the band of `P'` is
//! the unchanged lines plus the region's. Otherwise (every near-maximal line moved) a full run
//! gives `D(P')` and a fresh band, as it does when `D` has fallen to `(1 - band/2)` of the level
//! it was built at, and at each stage's reset. The invariant and its proof are in
//! `band.rs`. At `N = 4096` a band of 1% holds about 700 lines and 300 moves take 2 s of CPU
//! instead of 27 s.
//!
//! **Schedule.** As [`anneal`](crate::anneal()): `stages` equal stages; in stage `k` of `K` the
//! slack is `slack_start (K-1-k)/(K-1) / N` (linear to 0, the last stage a strict descent) and the
//! step `step_start (step_end/step_start)^(k/(K-1)) / sqrt(N)` (geometric); with `reset_to_best`
//! each stage starts from the best pattern so far.
//!
//! **Exactness and reproducibility.** Every acceptance is an exact comparison; the tracked `D` is
//! the engine's exact value of the accepted pattern; the returned pattern is re-evaluated from
//! scratch (by [`line_bound::bound_with`]) and asserted equal. Floats only propose moves and
//! filter with proven bounds. The engine's answer does not depend on its thread count or on
//! timing, so the run is a function of the start, the parameters and the seed.
//!
//! **Cost.** A rejection by a hot line: O(N) per line. An engine run costs about the proof of
//! its answer, whatever the lower bound: on the `N = 1024` record a full evaluation pops about
//! 350 000 cells (0.3 s on one core), a rejection at `t = 0.999 D` about 6 000; on a jittered
//! set at `N = 4096` a full evaluation about 390 000 and the same rejection half of that, and the
//! full evaluations grow as the search equalises the lines near the maximum (about 1.5 M cells
//! at `N = 4096`, `D = 0.0030`). A region run costs a small part of that (about 5 000 cells at
//! `N = 4096`), so with region tests the cost is one full run per accepted move across the
//! worst line (`docs/pattern-search.md` has the measurements).
//!
//! ```
//! use record_search::bound_anneal::{BoundAnnealParams, bound_anneal};
//! let start = sampling_patterns::jittered(4, 1).unwrap();
//! let params = BoundAnnealParams { iterations: 300, seed: 3, ..BoundAnnealParams::default() };
//! let r = bound_anneal(start, &params).unwrap();
//! assert!(r.discrepancy.certificate.value <= r.start);
//! assert_eq!(r.discrepancy.certificate.value, primal_sweep::sweep(&r.points).unwrap().certificate.value);
//! ```

use crate::SearchError;
use crate::anneal::Budget;
use crate::band::{Band, strictly_one_side};
use crate::threshold::{Best, Schedule, move_across, propose_move, schedule_from_params};
use edge_core::best::ExactLine;
use edge_core::discrepancy::d_enclosure;
use edge_core::{Candidate, Certificate, EdgeDiscrepancy, Side, count_left};
use geom_predicates::exact::{f64_at_least, rational, to_f64};
use geom_predicates::{Enclosure, Point};
use num_rational::BigRational;
use pattern_search::rng::SearchRng;
use std::collections::VecDeque;
use std::time::Instant;

/// Parameters of [`bound_anneal`]; see the module doc for their meaning.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BoundAnnealParams {
    /// Moves proposed.
    pub iterations: u64,
    /// Seed of the moves.
    pub seed: u64,
    /// Stages of the schedule (at least 1; with 1 the search is a strict descent).
    pub stages: u32,
    /// The first stage's slack, in units of `1/N` (non-negative).
    pub slack_start: f64,
    /// The first stage's step, in units of `1/sqrt(N)` (positive).
    pub step_start: f64,
    /// The last stage's step, in units of `1/sqrt(N)` (positive).
    pub step_end: f64,
    /// The fraction of moves aimed at hot lines, in `[0, 1]`.
    pub aimed_fraction: f64,
    /// How many recent rejecting lines are kept as hot lines (at least 1).
    pub pool: usize,
    /// New coordinates are multiples of `2^-grid_bits` (1 to 52).
    pub grid_bits: u32,
    /// Start every stage from the best pattern so far.
    pub reset_to_best: bool,
    /// Test a move that keeps the worst line (both positions of the moved point strictly on
    /// one side of it) over the lines between its two positions only (module doc).
    pub region_tests: bool,
    /// The share of aimed moves aimed at the worst line (the others at the pool), in `[0, 1]`.
    pub worst_share: f64,
    /// Threads of the full runs that have no target (the start, accepted moves across the
    /// worst line, the final check; `0`: all cores). Their value and certificate do not depend
    /// on it, so neither does the search. Runs with a target use one thread: the line a stopped
    /// run returns depends on timing on more.
    pub threads: usize,
    /// With region tests: keep every line within this fraction of `D` below it (the band,
    /// module doc), so that every move takes only a region run (`0`: no band; at most 0.5).
    pub band: f64,
}

impl Default for BoundAnnealParams {
    /// 10^4 iterations, seed 1, 20 stages, slack from `0.05/N`, steps from `0.3/sqrt(N)` to
    /// `0.01/sqrt(N)`, 80% of the moves aimed (half of them at the worst line), 16 hot lines, a
    /// `2^-24` grid, stages from the best, region tests with a band of 1%, one thread.
    fn default() -> Self {
        BoundAnnealParams {
            iterations: 10_000,
            seed: 1,
            stages: 20,
            slack_start: 0.05,
            step_start: 0.3,
            step_end: 0.01,
            aimed_fraction: 0.8,
            pool: 16,
            grid_bits: 24,
            reset_to_best: true,
            region_tests: true,
            worst_share: 0.5,
            threads: 1,
            band: 0.01,
        }
    }
}

/// Counters of [`bound_anneal`].
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct BoundAnnealStats {
    /// Moves that rounded to no change (or found no point to move).
    pub skipped: u64,
    /// Moves rejected by a hot line's proven enclosure, without the engine.
    pub rejected_by_hot_line: u64,
    /// Moves rejected by the engine stopping at the target.
    pub rejected_by_engine: u64,
    /// Moves the engine evaluated exactly and found at or above the threshold (rare: the
    /// threshold is not an f64, or a tie).
    pub rejected_exact: u64,
    /// Moves that kept the worst line in the last stage (no slack): `D(P') >= D`, rejected
    /// without the engine.
    pub rejected_kept_worst: u64,
    /// Moves made.
    pub accepted: u64,
    /// Full engine runs (one per move the hot lines did not reject and that did not keep the
    /// worst line, the start's and the final check's).
    pub engine_runs: u64,
    /// Cells the full runs popped, summed.
    pub engine_cells: u64,
    /// Engine runs over a move's region (moves that kept the worst line).
    pub region_runs: u64,
    /// Cells the region runs popped, summed.
    pub region_cells: u64,
    /// Bands built from scratch (one full run each, two when the value is not yet known: the
    /// start, each stage's reset, and when the value fell near the band's floor).
    pub band_refreshes: u64,
    /// Lines in the last band built from scratch.
    pub band_lines: u64,
}

/// The outcome of [`bound_anneal`]: the discrepancy from scratch by [`line_bound::bound`].
pub type BoundAnnealResult = crate::anneal::AnnealResult<BoundAnnealStats>;

schedule_from_params!(BoundAnnealParams);

fn check(params: &BoundAnnealParams) -> Result<(), SearchError> {
    Schedule::from(params).check()?;
    if params.pool == 0 {
        return Err(SearchError::invalid("pool", "must be at least 1"));
    }
    if !(0.0..=0.5).contains(&params.band) {
        return Err(SearchError::invalid("band", "must be in [0, 0.5]"));
    }
    if !(0.0..=1.0).contains(&params.worst_share) {
        return Err(SearchError::invalid("worst_share", "must be in [0, 1]"));
    }
    Ok(())
}

/// A line to aim at: two points on it, the unit normal pointing into the counted side, and
/// whether that side has too many points (`true`) or too few.
#[derive(Clone, Copy, Debug, PartialEq)]
struct HotLine {
    a: Point,
    b: Point,
    normal: (f64, f64),
    excess: bool,
}

impl HotLine {
    fn from_certificate(c: &Certificate) -> Option<HotLine> {
        let [a, b] = c.through;
        let (ex, ey) = (b.x() - a.x(), b.y() - a.y());
        let len = (ex * ex + ey * ey).sqrt();
        if len == 0.0 || !len.is_finite() {
            return None;
        }
        let sign = match c.side {
            Side::Left => 1.0,
            Side::Right => -1.0,
        };
        let excess = c.count as f64 / c.n as f64 > to_f64(&c.area);
        Some(HotLine {
            a,
            b,
            normal: (-sign * ey / len, sign * ex / len),
            excess,
        })
    }

    /// The line of a candidate with its exact evaluation (counted on its left).
    fn from_line(c: &Candidate, e: &ExactLine, n: usize) -> Option<HotLine> {
        let count = if e.closed_wins() {
            c.counts.closed
        } else {
            c.counts.open
        };
        HotLine::from_certificate(&Certificate {
            n,
            through: c.through,
            side: Side::Left,
            count,
            counts_on_line: e.closed_wins(),
            area: e.area().clone(),
            value: e.value().clone(),
            kind: c.kind,
        })
    }

    /// Exactly: are both points strictly on the same side of the line?
    fn keeps_side(&self, p: Point, q: Point) -> bool {
        strictly_one_side(self.a, self.b, p, q)
    }
}

/// The exact state: a pattern, its `D` and its worst line.
struct State {
    points: Vec<Point>,
    d: BigRational,
    worst: Option<HotLine>,
    /// The band of `points` (with `params.band > 0`).
    band: Option<Band>,
}

impl State {
    /// The start's state: its exact value and worst line by a full run, and with `banded` its
    /// band of depth `band`.
    fn start(engine: &mut Engine, points: Vec<Point>, band: f64, banded: bool) -> State {
        let (first, band) = if banded {
            let (first, band) = engine.full_band(&points, band, None);
            (first, Some(band))
        } else {
            (engine.exact(&points, None), None)
        };
        State {
            d: first.certificate.value.clone(),
            worst: HotLine::from_certificate(&first.certificate),
            points,
            band,
        }
    }

    /// The best state so far, as the start of a stage (with `banded`, its band rebuilt).
    fn from_best(
        engine: &mut Engine,
        best: &Best<Option<HotLine>>,
        band: f64,
        banded: bool,
    ) -> State {
        let band = banded.then(|| engine.full_band(&best.points, band, Some(&best.d)).1);
        State {
            points: best.points.clone(),
            d: best.d.clone(),
            worst: best.extra,
            band,
        }
    }
}

/// The hot lines of the last rejections by the engine, oldest first, at most `cap` of them.
struct Pool {
    lines: VecDeque<HotLine>,
    cap: usize,
}

impl Pool {
    fn new(cap: usize) -> Pool {
        Pool {
            lines: VecDeque::with_capacity(cap),
            cap,
        }
    }

    /// Adds the line of a rejection, dropping the oldest when full.
    fn push(&mut self, line: HotLine) {
        if self.lines.len() == self.cap {
            self.lines.pop_front();
        }
        self.lines.push_back(line);
    }
}

/// The slack `s` of the current stage, exact, and whether it is zero (the last stage, a strict
/// descent).
struct Slack {
    exact: BigRational,
    zero: bool,
}

/// An accepted move: the exact `D(P')` (below the threshold), its worst line, and (with a band)
/// a fresh band when the move left the old one (the band itself is updated otherwise).
struct Accepted {
    value: BigRational,
    worst: Option<HotLine>,
    fresh: Option<Band>,
}

/// The decision on a trial.
enum Decision {
    /// A line of value proven at least the threshold.
    Reject(Option<HotLine>),
    /// The exact value is at least the threshold.
    RejectExact,
    /// The move is made.
    Accept(Accepted),
}

/// What the engine said about a trial.
enum Test {
    /// A line of value proven at least the threshold (the line, to aim at later).
    Reject(Option<HotLine>),
    /// The exact value (below the threshold, unless the threshold is not an f64).
    Below(EdgeDiscrepancy),
}

struct Engine {
    stats: BoundAnnealStats,
    threads: usize,
}

impl Engine {
    fn exact(&mut self, points: &[Point], lower: Option<f64>) -> EdgeDiscrepancy {
        self.exact_band(points, lower, None).0
    }

    /// The exact value, and with `collect` the lines whose `d` may reach it.
    fn exact_band(
        &mut self,
        points: &[Point],
        lower: Option<f64>,
        collect: Option<f64>,
    ) -> (EdgeDiscrepancy, Vec<(Candidate, Enclosure)>) {
        let opts = line_bound::Options {
            threads: self.threads,
            lower_bound: lower.map(rational),
            collect_above: collect,
            ..line_bound::Options::default()
        };
        let out = line_bound::bound_with(points, &opts).expect("the pattern is not empty");
        self.stats.engine_runs += 1;
        self.stats.engine_cells += out.stats.cells;
        assert!(out.upper.is_none(), "bug: an unbounded run stopped early");
        (out.result, out.collected)
    }

    /// The exact value and the band `band` below it: the collection at the level below `known`
    /// (the exact value when the caller has it, which the run then confirms), else a full run
    /// for the value first.
    fn full_band(
        &mut self,
        points: &[Point],
        band: f64,
        known: Option<&BigRational>,
    ) -> (EdgeDiscrepancy, Band) {
        let value = match known {
            Some(v) => v.clone(),
            None => self.exact(points, None).certificate.value,
        };
        let theta = (to_f64(&value) * (1.0 - band)).next_down();
        let lower = Some(to_f64(&value).next_down());
        let (full, lines) = self.exact_band(points, lower, Some(theta));
        assert_eq!(
            full.certificate.value, value,
            "bug: the band's D is not exact"
        );
        self.stats.band_refreshes += 1;
        self.stats.band_lines = lines.len() as u64;
        (full, Band::new(theta, lines))
    }

    /// The test of moving point `i` of `state` to `trial[i]` (giving `trial`) with the stage's
    /// `slack`: the hot lines first, then (with region tests) the lines between the two
    /// positions, with the band when there is one (module doc). Counts the rejections (the line
    /// of an engine's rejection joins the pool); the accepted move, `D(P') < D + s` proven.
    fn try_move(
        &mut self,
        state: &mut State,
        pool: &mut Pool,
        trial: &[Point],
        i: usize,
        slack: &Slack,
        params: &BoundAnnealParams,
    ) -> Option<Accepted> {
        let threshold = &state.d + &slack.exact;
        let Some(mut lower) = hot_line_bound(state, pool, trial, &threshold) else {
            self.stats.rejected_by_hot_line += 1;
            return None;
        };
        // With region tests (and slack), the lines between the two positions decide first:
        // every other line keeps its value, at most D < D + s (module doc).
        let (from, q) = (state.points[i], trial[i]);
        let kept = params.region_tests && state.worst.is_some_and(|w| w.keeps_side(from, q));
        if kept && slack.zero {
            self.stats.rejected_kept_worst += 1;
            return None;
        }
        if kept {
            lower = lower.max(to_f64(&state.d).next_down());
        }
        let region = (params.region_tests && !slack.zero).then_some([from, q]);
        let decision = match state.band.as_mut() {
            Some(band) => self.band_move(band, trial, &threshold, lower, [from, q], params.band),
            None => self.plain_move(state, trial, &threshold, lower, kept, region),
        };
        match decision {
            Decision::Reject(line) => {
                self.stats.rejected_by_engine += 1;
                if let Some(l) = line {
                    pool.push(l);
                }
                None
            }
            Decision::RejectExact => {
                self.stats.rejected_exact += 1;
                None
            }
            Decision::Accept(accepted) => Some(accepted),
        }
    }

    /// Makes the accepted move of point `i` to `q`, and near the band's floor (the value fallen
    /// to `1 - band/2` of the level it was built at) builds a fresh band below the new value.
    fn accept(&mut self, state: &mut State, (i, q): (usize, Point), a: Accepted, band: f64) {
        self.stats.accepted += 1;
        state.points[i] = q;
        state.d = a.value;
        state.worst = a.worst;
        if a.fresh.is_some() {
            state.band = a.fresh;
        }
        if let Some(theta) = state.band.as_ref().map(|b| b.theta)
            && to_f64(&state.d) * (1.0 - band / 2.0) < theta
        {
            state.band = Some(self.full_band(&state.points, band, Some(&state.d)).1);
        }
    }

    /// The test of a move without a band: the region first when given (the worst line
    /// `kept`, or across it with slack), a full run where the region does not decide.
    fn plain_move(
        &mut self,
        state: &State,
        trial: &[Point],
        threshold: &BigRational,
        lower: f64,
        kept: bool,
        region: Option<[Point; 2]>,
    ) -> Decision {
        let (value, worst) = match self.test(trial, threshold, lower, region, None).0 {
            Test::Reject(line) => return Decision::Reject(line),
            // The worst line kept: D' = max(D, R).
            Test::Below(r) if kept && r.certificate.value <= state.d => {
                (state.d.clone(), state.worst)
            }
            Test::Below(r) if kept || region.is_none() => (
                r.certificate.value.clone(),
                HotLine::from_certificate(&r.certificate),
            ),
            // Across the worst line, a region line at or above the threshold (not proven by
            // its enclosure, so the run finished): D' >= D + s.
            Test::Below(r) if r.certificate.value >= *threshold => return Decision::RejectExact,
            // Across the worst line, the region below the threshold: D' < D + s is proven,
            // and its exact value (at least R) takes a full run.
            Test::Below(r) => {
                let lo = lower.max(to_f64(&r.certificate.value).next_down());
                let full = self.exact(trial, Some(lo));
                assert!(
                    full.certificate.value < *threshold,
                    "bug: a move whose region is below the threshold is not"
                );
                let worst = HotLine::from_certificate(&full.certificate);
                (full.certificate.value, worst)
            }
        };
        if value >= *threshold {
            return Decision::RejectExact;
        }
        Decision::Accept(Accepted {
            value,
            worst,
            fresh: None,
        })
    }

    /// The test of the move `region = [p, q]` (giving `trial`) with a band ([`crate::band`]):
    /// one region run, and the band's maximum over its unchanged lines.
    fn band_move(
        &mut self,
        band: &mut Band,
        trial: &[Point],
        threshold: &BigRational,
        lower: f64,
        region: [Point; 2],
        width: f64,
    ) -> Decision {
        let n = trial.len();
        let [from, q] = region;
        let (test, collected) = self.test(trial, threshold, lower, Some(region), Some(band.theta));
        let r = match test {
            Test::Reject(line) => return Decision::Reject(line),
            Test::Below(r) => r,
        };
        if r.certificate.value >= *threshold {
            return Decision::RejectExact;
        }
        let mut value = r.certificate.value.clone();
        let mut worst = HotLine::from_certificate(&r.certificate);
        if let Some((line, e)) = band.max_unchanged(n, from, q)
            && *e.value() > value
        {
            value = e.value().clone();
            worst = HotLine::from_line(&line, &e, n);
        }
        if value >= *threshold {
            return Decision::RejectExact;
        }
        if value < rational(band.theta) {
            // D' may be any value in [value, theta): a full run, and a fresh band.
            let (full, fresh) = self.full_band(trial, width, None);
            assert!(
                full.certificate.value < *threshold,
                "bug: a value below the band is not below the threshold"
            );
            return Decision::Accept(Accepted {
                worst: HotLine::from_certificate(&full.certificate),
                value: full.certificate.value,
                fresh: Some(fresh),
            });
        }
        band.apply_move(from, q, collected);
        Decision::Accept(Accepted {
            value,
            worst,
            fresh: None,
        })
    }

    /// "Is `D(points) >= threshold`?": a line proving it, or the exact value below it; with
    /// `separating`, over the lines that may separate the two points only
    /// ([`line_bound::Options::separating`]), and with `collect`, the lines of the finished
    /// run at that level ([`line_bound::Options::collect_above`]).
    fn test(
        &mut self,
        points: &[Point],
        threshold: &BigRational,
        lower: f64,
        separating: Option<[Point; 2]>,
        collect: Option<f64>,
    ) -> (Test, Vec<(Candidate, Enclosure)>) {
        let opts = line_bound::Options {
            threads: 1,
            target: Some(f64_at_least(threshold)),
            lower_bound: Some(rational(lower)),
            separating,
            collect_above: collect,
            ..line_bound::Options::default()
        };
        let out = line_bound::bound_with(points, &opts).expect("the pattern is not empty");
        if separating.is_some() {
            self.stats.region_runs += 1;
            self.stats.region_cells += out.stats.cells;
        } else {
            self.stats.engine_runs += 1;
            self.stats.engine_cells += out.stats.cells;
        }
        // A region's maximum below `lower` is reported as found: every caller combines it with
        // lines known to reach `lower` (the kept worst line, the band) or runs in full.
        if out.upper.is_none() || (separating.is_some() && out.below_lower_bound) {
            return (Test::Below(out.result), out.collected);
        }
        if out.result.certificate.value >= *threshold {
            let line = HotLine::from_certificate(&out.result.certificate);
            return (Test::Reject(line), Vec::new());
        }
        // Stopped for no reason of ours (none is set): evaluate in full.
        assert!(
            separating.is_none() && collect.is_none(),
            "bug: a region run stopped for no reason"
        );
        (Test::Below(self.exact(points, Some(lower))), Vec::new())
    }
}

/// Threshold accepting on the branch-and-bound engine (see the module doc).
///
/// # Errors
/// [`SearchError::EmptyPattern`] for an empty start, [`SearchError::InvalidParameter`] for
/// parameters outside their documented ranges.
pub fn bound_anneal(
    start: Vec<Point>,
    params: &BoundAnnealParams,
) -> Result<BoundAnnealResult, SearchError> {
    bound_anneal_observed(start, params, |_, _, _| {})
}

/// [`bound_anneal`], calling `observe(iteration, points, d)` with the start (iteration 0) and with
/// every accepted state (its points and the exact `D` the search tracks for them).
///
/// # Errors
/// As [`bound_anneal`].
pub fn bound_anneal_observed(
    start: Vec<Point>,
    params: &BoundAnnealParams,
    mut observe: impl FnMut(u64, &[Point], &BigRational),
) -> Result<BoundAnnealResult, SearchError> {
    check(params)?;
    if start.is_empty() {
        return Err(SearchError::EmptyPattern);
    }
    if start.len() >= u32::MAX as usize {
        return Err(SearchError::TooManyPoints);
    }
    let clock = Instant::now();
    let mut engine = Engine {
        stats: BoundAnnealStats::default(),
        threads: params.threads,
    };
    let banded = params.band > 0.0 && params.region_tests;
    let mut state = State::start(&mut engine, start, params.band, banded);
    observe(0, &state.points, &state.d);
    let mut best = Best::start(&state.points, &state.d, state.worst);
    let mut pool = Pool::new(params.pool);
    let mut rng = SearchRng::from_seed(params.seed);
    let schedule = Schedule::from(params);
    let snap = schedule.snap();
    let mut step = 0.0;
    let mut slack = Slack {
        exact: rational(0.0),
        zero: true,
    };
    let mut trial = state.points.clone();
    for (it, stage) in schedule.iterations(params.iterations, state.points.len()) {
        if let Some(stage) = stage {
            step = stage.step;
            if params.reset_to_best && stage.index > 0 && state.d > best.d {
                state = State::from_best(&mut engine, &best, params.band, banded);
            }
            slack = Slack {
                exact: rational(stage.slack),
                zero: stage.slack == 0.0,
            };
        }
        let Some((i, q)) = propose(&state, &pool, params, step, &mut rng, &snap) else {
            engine.stats.skipped += 1;
            continue;
        };
        trial.copy_from_slice(&state.points);
        trial[i] = q;
        let Some(accepted) = engine.try_move(&mut state, &mut pool, &trial, i, &slack, params)
        else {
            continue;
        };
        engine.accept(&mut state, (i, q), accepted, params.band);
        observe(it, &state.points, &state.d);
        best.offer(it, &state.points, &state.d, state.worst);
    }
    let discrepancy = engine.exact(&best.points, None);
    let stats = engine.stats;
    let budget = Budget {
        iterations: params.iterations,
        accepted: stats.accepted,
        evaluations: stats.engine_runs + stats.region_runs,
        seconds: clock.elapsed().as_secs_f64(),
    };
    Ok(best.finish(discrepancy, "engine", stats, budget))
}

/// One proposed move `(index, new point)`, or `None` if it rounds to no change.
fn propose(
    state: &State,
    pool: &Pool,
    params: &BoundAnnealParams,
    step: f64,
    rng: &mut SearchRng,
    snap: &impl Fn(f64) -> f64,
) -> Option<(usize, Point)> {
    let pts = &state.points;
    let pool = &pool.lines;
    propose_move(pts, params.aimed_fraction, step, rng, snap, |rng| {
        let line = match state.worst {
            Some(w) if pool.is_empty() || rng.unit() < params.worst_share => w,
            _ if !pool.is_empty() => pool[rng.below(pool.len() as u64) as usize],
            _ => return None,
        };
        move_across(pts, line.a, line.normal, line.excess, step, rng)
    })
}

/// The hot lines (the worst line and the pool), re-counted for `trial` (exact orientations) and
/// their `d` enclosed: `None` when one proves `d >= threshold` (a free rejection), else a proven
/// lower bound of `D(P')`, the largest proven lower end of their enclosures and of `D - 1/N` (one
/// moved point changes every `d` by at most `1/N`).
fn hot_line_bound(
    state: &State,
    pool: &Pool,
    trial: &[Point],
    threshold: &BigRational,
) -> Option<f64> {
    let n = trial.len();
    let mut lower = (to_f64(&state.d) - 1.0 / n as f64).next_down().max(0.0);
    for l in state.worst.iter().chain(pool.lines.iter()) {
        let e = d_enclosure(l.a, l.b, count_left(trial, l.a, l.b), n);
        if rational(e.lo) >= *threshold {
            return None;
        }
        lower = lower.max(e.lo);
    }
    Some(lower)
}
