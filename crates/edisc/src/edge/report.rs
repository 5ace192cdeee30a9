//! The report of an edge-discrepancy run, and its JSON.

use crate::certjson::{
    EdgeJson, ProofJson, RmsJson, SearchStatsJson, ShardJson, TasksJson, rational_string,
};
use crate::edge::RmsOptions;
use crate::engine::Engine;
use crate::error::{Note, Opt, number};
use edge_core::EdgeDiscrepancy;
use num_rational::BigRational;
use primal_sweep::rms::RmsEstimate;

/// What the engine returned.
#[derive(Clone, Debug)]
pub enum Outcome {
    /// An exact engine's value and certificate.
    Exact(EdgeDiscrepancy),
    /// The float engine's rounded value and the line it chose (no claim is exact).
    Float(primal_sweep::FloatLine),
    /// The bound engine's best line, its interval when it stopped early or stayed below the
    /// lower bound, and its work; with the name of the point multiset (for `merge`).
    Bound {
        /// The search's outcome.
        outcome: Box<line_bound::BoundOutcome>,
        /// [`line_bound::hash::points_hash`] of the points.
        points_hash: String,
        /// The tasks, for a run by tasks.
        tasks: Option<TasksJson>,
    },
}

/// The report of [`crate::edge()`]: a typed value; [`EdgeReport::to_json`] is its JSON.
#[derive(Clone, Debug)]
pub struct EdgeReport {
    /// The engine that ran.
    pub engine: Engine,
    /// What it returned.
    pub outcome: Outcome,
    /// Wall-clock seconds of the engine (not counting the proof's writing).
    pub seconds: f64,
    /// The shard `(I, K)` solved, if only one.
    pub shard: Option<(usize, usize)>,
    /// The lower bound the run pruned with.
    pub lower_bound: Option<BigRational>,
    /// The proof of maximality written.
    pub proof: Option<ProofJson>,
    /// The RMS estimate asked for, with its options.
    pub rms: Option<(RmsEstimate, RmsOptions)>,
}

impl EdgeReport {
    /// The exact engines' result: the best line found with its exact value (None for the float
    /// engine). For an interval it is the lower end.
    pub fn result(&self) -> Option<&EdgeDiscrepancy> {
        match &self.outcome {
            Outcome::Exact(r) => Some(r),
            Outcome::Bound { outcome, .. } => Some(&outcome.result),
            Outcome::Float(_) => None,
        }
    }

    /// The bound engine's outcome, if it ran.
    pub fn bound(&self) -> Option<&line_bound::BoundOutcome> {
        match &self.outcome {
            Outcome::Bound { outcome, .. } => Some(outcome),
            _ => None,
        }
    }

    /// The number of points (with multiplicity).
    pub fn n(&self) -> usize {
        match &self.outcome {
            Outcome::Float(f) => f.n,
            _ => self.result().map_or(0, |r| r.certificate.n),
        }
    }

    /// True when the value is the exact edge discrepancy (of the shard's part, for a shard).
    pub fn is_exact(&self) -> bool {
        match &self.outcome {
            Outcome::Exact(_) => true,
            Outcome::Float(_) => false,
            Outcome::Bound { outcome, .. } => outcome.upper.is_none(),
        }
    }

    /// A proven lower bound (the best line's exact value); None for the float engine.
    pub fn lower(&self) -> Option<&BigRational> {
        self.result().map(|r| &r.certificate.value)
    }

    /// A proven upper bound (the value itself for an exact run); None for the float engine.
    pub fn upper(&self) -> Option<&BigRational> {
        match &self.outcome {
            Outcome::Bound { outcome, .. } => outcome.upper.as_ref().or(self.lower()),
            _ => self.lower(),
        }
    }

    /// True when the bound engine's value stayed below the given lower bound.
    pub fn below_lower_bound(&self) -> bool {
        self.bound().is_some_and(|o| o.below_lower_bound)
    }

    /// For a whole run whose value missed its `lower_bound`: what that refutes (the bound was
    /// above the edge discrepancy), for the command line's stderr and Python's warning.
    /// A shard's part may stay below the bound with no refutation (another part may reach
    /// it).
    pub fn refutation(&self) -> Option<Note> {
        let o = self.bound().filter(|o| o.below_lower_bound)?;
        if self.shard.is_some() {
            return None;
        }
        let t = rational_string(self.lower_bound.as_ref()?);
        let upper = o.upper.as_ref().map_or_else(String::new, rational_string);
        Some(
            Note::about(Opt::LowerBound)
                .given(Opt::LowerBound, number(&t))
                .text(format!(
                    " is above the edge discrepancy: no line reaches it, so D < {t} (proven D in \
                     [{}, {upper}]); rerun without it for the exact value",
                    rational_string(&o.result.certificate.value),
                )),
        )
    }

    /// The `edisc edge --json` object.
    pub fn to_json(&self) -> EdgeJson {
        let name = self.engine.name();
        let seconds = Some(self.seconds);
        let mut json = match &self.outcome {
            Outcome::Exact(r) => EdgeJson::new(name, r, seconds),
            Outcome::Float(f) => EdgeJson::inexact(name, f, seconds),
            Outcome::Bound {
                outcome,
                points_hash,
                tasks,
            } => {
                let mut json = EdgeJson::new(name, &outcome.result, seconds);
                add_bound_fields(&mut json, outcome);
                json.points_hash = Some(points_hash.clone());
                json.tasks = *tasks;
                json
            }
        };
        json.shard = self.shard.map(|(index, count)| ShardJson {
            index,
            count,
            lower_bound: self.lower_bound.as_ref().map(rational_string),
        });
        json.proof.clone_from(&self.proof);
        json.rms = self.rms.as_ref().map(|(r, o)| RmsJson::new(r, o.seed));
        json
    }

    /// The JSON text (pretty, with a final newline).
    pub fn json_text(&self) -> String {
        crate::certjson::to_text(&self.to_json())
    }
}

/// The bound engine's interval and work counters in the JSON.
fn add_bound_fields(json: &mut EdgeJson, o: &line_bound::BoundOutcome) {
    json.exact = o.upper.is_none();
    json.below_lower_bound = o.below_lower_bound;
    if let Some(up) = &o.upper {
        json.lower = Some(rational_string(&o.result.certificate.value));
        json.upper = Some(rational_string(up));
    }
    let s = o.stats;
    json.search = Some(SearchStatsJson {
        cells_visited: s.cells,
        point_classifications: s.classifications,
        leaves: s.leaves,
        leaf_lines: s.leaf_lines,
        exact_evaluations: s.exact_evaluations,
        sweep_fallback: s.sweep_fallback,
        kernel: s.kernel.map(|k| k.name().to_string()),
    });
}
