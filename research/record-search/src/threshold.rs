//! The parts of threshold accepting that [`anneal`](crate::anneal()) and
//! [`bound_anneal`](crate::bound_anneal()) share: the [`Schedule`] of stages (its parameters
//! checked in one place, the slack and step of each stage), the [`Best`] pattern seen with its
//! trace, the proposal of a move (local, or aimed across a line), and the snapping to the `2^-k`
//! grid that every search which moves points uses. The floats here only propose; every
//! acceptance stays the searches' own exact test.

use crate::SearchError;
use crate::anneal::{AnnealResult, Budget};
use edge_core::EdgeDiscrepancy;
use geom_predicates::Point;
use num_rational::BigRational;
use pattern_search::TraceStep;
use pattern_search::rng::SearchRng;

/// The threshold-accepting schedule that [`anneal`](crate::anneal()) and
/// [`bound_anneal`](crate::bound_anneal()) share (their module docs): its parameters,
/// checked in one place, and the stage, slack and step of each iteration.
pub(crate) struct Schedule {
    pub stages: u32,
    pub slack_start: f64,
    pub step_start: f64,
    pub step_end: f64,
    pub aimed_fraction: f64,
    pub grid_bits: u32,
}

impl Schedule {
    pub(crate) fn check(&self) -> Result<(), SearchError> {
        let bad = |name, rule| Err(SearchError::invalid(name, rule));
        if self.stages == 0 {
            return bad("stages", "must be at least 1");
        }
        if !(self.slack_start >= 0.0 && self.slack_start.is_finite()) {
            return bad("slack_start", "must be a finite number >= 0");
        }
        let positive = |v: f64| v > 0.0 && v.is_finite();
        if !(positive(self.step_start) && positive(self.step_end)) {
            return bad("step_start and step_end", "must be finite and > 0");
        }
        if !(0.0..=1.0).contains(&self.aimed_fraction) {
            return bad("aimed_fraction", "must be in [0, 1]");
        }
        if !(1..=52).contains(&self.grid_bits) {
            return bad("grid_bits", "must be in 1..=52");
        }
        Ok(())
    }

    /// The stage (from 0) of iteration `it` (from 1) of `iterations`: equal stages.
    pub(crate) fn stage(&self, it: u64, iterations: u64) -> u64 {
        ((it - 1) as u128 * u128::from(self.stages) / u128::from(iterations)) as u64
    }

    /// The slack and the step of stage `s` for `n` points: the slack falls linearly from
    /// `slack_start / n` to 0 (the last stage a strict descent), the step geometrically from
    /// `step_start / sqrt(n)` to `step_end / sqrt(n)`.
    pub(crate) fn slack_and_step(&self, s: u64, n: usize) -> (f64, f64) {
        let frac = if self.stages == 1 {
            1.0
        } else {
            s as f64 / f64::from(self.stages - 1)
        };
        let n = n as f64;
        let slack = self.slack_start * (1.0 - frac) / n;
        let step = self.step_start * (self.step_end / self.step_start).powf(frac) / n.sqrt();
        (slack, step)
    }

    /// The snapping of a coordinate to the grid of multiples of `2^-grid_bits` in `[0, 1]`.
    pub(crate) fn snap(&self) -> impl Fn(f64) -> f64 + use<> {
        grid_snap(self.grid_bits)
    }

    /// The iterations `1..=iterations` of a search of `n` points, each with the [`Stage`] that
    /// starts at it (`None` within a stage).
    pub(crate) fn iterations(
        &self,
        iterations: u64,
        n: usize,
    ) -> impl Iterator<Item = (u64, Option<Stage>)> + '_ {
        let mut stage = u64::MAX;
        (1..=iterations).map(move |it| {
            let s = self.stage(it, iterations);
            let starts = (s != stage).then(|| {
                stage = s;
                let (slack, step) = self.slack_and_step(s, n);
                Stage {
                    index: s,
                    slack,
                    step,
                }
            });
            (it, starts)
        })
    }
}

/// The snapping of a coordinate to the grid of multiples of `2^-grid_bits` in `[0, 1]`
/// (`grid_bits` in 1 to 52), shared by every search that moves points.
pub(crate) fn grid_snap(grid_bits: u32) -> impl Fn(f64) -> f64 {
    let scale = (1u64 << grid_bits) as f64;
    move |v: f64| ((v * scale).round() / scale).clamp(0.0, 1.0)
}

/// `impl From<&P> for Schedule` for a parameter struct `P` with the schedule's six fields under
/// the same names ([`AnnealParams`](crate::AnnealParams), [`BoundAnnealParams`](crate::BoundAnnealParams)).
macro_rules! schedule_from_params {
    ($params:ty) => {
        impl From<&$params> for $crate::threshold::Schedule {
            fn from(p: &$params) -> $crate::threshold::Schedule {
                $crate::threshold::Schedule {
                    stages: p.stages,
                    slack_start: p.slack_start,
                    step_start: p.step_start,
                    step_end: p.step_end,
                    aimed_fraction: p.aimed_fraction,
                    grid_bits: p.grid_bits,
                }
            }
        }
    };
}
pub(crate) use schedule_from_params;

/// A stage of a [`Schedule`] as it starts: its index (from 0), its slack and its step.
pub(crate) struct Stage {
    pub index: u64,
    pub slack: f64,
    pub step: f64,
}

/// The best pattern a search has seen, with its exact `D`, what else the search keeps with it
/// (`W`: for `bound_anneal` its worst line), the start's `D` and the trace of the improvements.
pub(crate) struct Best<W> {
    pub points: Vec<Point>,
    pub d: BigRational,
    pub extra: W,
    pub start: BigRational,
    pub trace: Vec<TraceStep>,
}

impl<W> Best<W> {
    /// The start as the first best (iteration 0 of the trace).
    pub(crate) fn start(points: &[Point], d: &BigRational, extra: W) -> Best<W> {
        Best {
            points: points.to_vec(),
            d: d.clone(),
            extra,
            start: d.clone(),
            trace: vec![TraceStep {
                iteration: 0,
                d: d.clone(),
            }],
        }
    }

    /// Keeps the state `(points, d, extra)` of iteration `it` if `d` is below the best (an exact
    /// comparison), recording the improvement in the trace.
    pub(crate) fn offer(&mut self, it: u64, points: &[Point], d: &BigRational, extra: W) {
        if *d < self.d {
            self.points.copy_from_slice(points);
            self.d = d.clone();
            self.extra = extra;
            self.trace.push(TraceStep {
                iteration: it,
                d: d.clone(),
            });
        }
    }

    /// The result, with `discrepancy` the best pattern's value from scratch `by` an exact engine:
    /// asserted equal to the tracked value.
    pub(crate) fn finish<S>(
        self,
        discrepancy: EdgeDiscrepancy,
        by: &str,
        stats: S,
        budget: Budget,
    ) -> AnnealResult<S> {
        assert_eq!(
            discrepancy.certificate.value, self.d,
            "bug: the tracked discrepancy differs from the {by} from scratch"
        );
        AnnealResult {
            points: self.points,
            discrepancy,
            start: self.start,
            trace: self.trace,
            stats,
            budget,
        }
    }
}

/// One proposed move `(index, new point)` of a threshold-accepting search, or `None` if it
/// rounds to no change (or `aimed` found no point to move): with probability `aimed_fraction`
/// the move `aimed` chooses, else a [`local_move`] of size `step`; snapped by `snap`.
pub(crate) fn propose_move(
    pts: &[Point],
    aimed_fraction: f64,
    step: f64,
    rng: &mut SearchRng,
    snap: &impl Fn(f64) -> f64,
    aimed: impl FnOnce(&mut SearchRng) -> Option<(usize, f64, f64)>,
) -> Option<(usize, Point)> {
    let (i, x, y) = if rng.unit() < aimed_fraction {
        aimed(rng)?
    } else {
        local_move(pts, step, rng)
    };
    let q = Point::new(snap(x), snap(y)).expect("snapped into [0, 1]");
    (q != pts[i]).then_some((i, q))
}

/// A local move: a uniform index and a triangular displacement on `(-step, step)` in each
/// coordinate; the new coordinates, not yet snapped.
fn local_move(pts: &[Point], step: f64, rng: &mut SearchRng) -> (usize, f64, f64) {
    let i = rng.below(pts.len() as u64) as usize;
    let p = pts[i];
    let dx = step * (rng.unit() - rng.unit());
    let dy = step * (rng.unit() - rng.unit());
    (i, p.x() + dx, p.y() + dy)
}

/// An aimed move across the line through `origin` with the unit normal `normal`, pointing into
/// its counted side: one of the three points nearest to it on the crowded side (`excess`: the
/// counted side or on the line; else the other side or on it), moved across it to `u * step`
/// beyond (`u` uniform in `(0, 1)`, at least `1e-3`); `None` when that side is empty.
pub(crate) fn move_across(
    pts: &[Point],
    origin: Point,
    normal: (f64, f64),
    excess: bool,
    step: f64,
    rng: &mut SearchRng,
) -> Option<(usize, f64, f64)> {
    let (ax, ay) = (origin.x(), origin.y());
    let (nx, ny) = normal;
    let mut near: Vec<(f64, usize)> = pts
        .iter()
        .enumerate()
        .filter_map(|(k, p)| {
            let s = (p.x() - ax) * nx + (p.y() - ay) * ny;
            let s = if excess { s } else { -s };
            (s >= 0.0).then_some((s, k))
        })
        .collect();
    if near.is_empty() {
        return None;
    }
    let m = near.len().min(3);
    near.select_nth_unstable_by(m - 1, |a, b| a.0.total_cmp(&b.0));
    let (dist, k) = near[rng.below(m as u64) as usize];
    let by = dist + step * rng.unit().max(1e-3);
    // Excess: towards the other side (against the normal); deficit: into the counted side.
    let sign = if excess { -1.0 } else { 1.0 };
    let p = pts[k];
    Some((k, p.x() + sign * by * nx, p.y() + sign * by * ny))
}
