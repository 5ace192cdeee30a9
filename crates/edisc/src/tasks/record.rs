//! One task's result as text: what a worker returns and what a checkpoint file holds. A record
//! round-trips exactly: coordinates and levels are f64 written as the shortest decimal that
//! reads back to the same bits (`serde_json`'s `float_roundtrip`); counts and keys are integers.

use crate::certjson::EdgeJson;
use crate::error::Error;
use edge_core::{Candidate, CandidateKind, EdgeDiscrepancy, FilterStats, SideCounts};
use geom_predicates::Point;
use line_bound::BoundStats;
use line_bound::tasks::TaskResult;
use serde::{Deserialize, Serialize};

/// One task's result as text (module doc).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, expecting = "an edisc task record")]
pub struct TaskRecord {
    /// The task's index in its plan.
    pub index: usize,
    /// Its best line, if it kept one.
    pub best: Option<LineRecord>,
    /// A sweep part's canonical best line, as `edisc edge --json` writes it.
    pub swept: Option<EdgeJson>,
    /// Its counters.
    pub stats: StatsRecord,
    /// The level it dropped cells below from the start.
    pub level: f64,
    /// `None` when it finished; else a proven bound over its unfinished cells.
    pub open: Option<f64>,
    /// Its terminal cells (hexadecimal keys), when a proof is recorded.
    pub fragment: Option<Vec<String>>,
}

/// A candidate line: two points and the counts on its left.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LineRecord {
    /// Two points on the line.
    pub through: [[f64; 2]; 2],
    /// Points strictly left of the first to the second.
    pub open: usize,
    /// Points left of or on it.
    pub closed: usize,
    /// What made it a candidate (`edge_core::CandidateKind::name`).
    pub kind: String,
}

/// A task's counters.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StatsRecord {
    /// Cells popped.
    pub cells: u64,
    /// Point classifications.
    pub classifications: u64,
    /// Leaves evaluated.
    pub leaves: u64,
    /// Lines visited at leaves.
    pub leaf_lines: u64,
    /// Lines offered.
    pub offered: u64,
    /// Exact evaluations.
    pub exact_evaluations: u64,
    /// A sweep part.
    pub sweep_fallback: bool,
    /// The classification kernel that ran it (`scalar`, `avx2`), absent for a sweep part.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub kernel: Option<String>,
}

impl TaskRecord {
    /// The record of a result.
    pub fn new(r: &TaskResult) -> TaskRecord {
        let s = &r.stats;
        TaskRecord {
            index: r.index,
            best: r.best.map(|c| LineRecord {
                through: c.through.map(|p| [p.x(), p.y()]),
                open: c.counts.open,
                closed: c.counts.closed,
                kind: c.kind.name().to_string(),
            }),
            swept: r.swept.as_ref().map(|c| {
                let r = EdgeDiscrepancy {
                    certificate: c.clone(),
                    stats: FilterStats::default(),
                };
                EdgeJson::new("sweep", &r, None)
            }),
            stats: StatsRecord {
                cells: s.cells,
                classifications: s.classifications,
                leaves: s.leaves,
                leaf_lines: s.leaf_lines,
                offered: s.offered,
                exact_evaluations: s.exact_evaluations,
                sweep_fallback: s.sweep_fallback,
                kernel: s.kernel.map(|k| k.name().to_string()),
            },
            level: r.level,
            open: r.open,
            fragment: r
                .fragment
                .as_ref()
                .map(|f| f.iter().map(|k| format!("{k:x}")).collect()),
        }
    }

    /// The record as one line of JSON.
    pub fn to_json(&self) -> String {
        serde_json::to_string(self).expect("a record always serializes")
    }

    /// Reads a record; `name` says where it came from, for messages.
    ///
    /// # Errors
    /// [`Error::Input`] naming `name` and the field at fault.
    pub fn parse(text: &str, name: &str) -> Result<TaskRecord, Error> {
        serde_json::from_str(text)
            .map_err(|e| Error::Input(format!("{name}: not a task record: {e}")))
    }

    /// The result it records.
    ///
    /// # Errors
    /// [`Error::Input`] naming `name` for a point outside the square, an unknown kind, a bad
    /// key or certificate.
    pub fn to_result(&self, name: &str) -> Result<TaskResult, Error> {
        let bad = |what: String| Error::Input(format!("{name}: {what}"));
        let best = match &self.best {
            None => None,
            Some(l) => {
                let point = |[x, y]: [f64; 2]| {
                    Point::new(x, y).map_err(|e| bad(format!("point ({x}, {y}): {e}")))
                };
                Some(Candidate {
                    through: [point(l.through[0])?, point(l.through[1])?],
                    counts: SideCounts {
                        open: l.open,
                        closed: l.closed,
                    },
                    kind: CandidateKind::from_name(&l.kind)
                        .ok_or_else(|| bad(format!("unknown kind {:?}", l.kind)))?,
                })
            }
        };
        let swept = match &self.swept {
            None => None,
            Some(j) => Some(j.to_certificate().map_err(|e| bad(e.to_string()))?),
        };
        let fragment = match &self.fragment {
            None => None,
            Some(keys) => Some(
                keys.iter()
                    .map(|k| u128::from_str_radix(k, 16).map_err(|_| bad(format!("bad key {k:?}"))))
                    .collect::<Result<Vec<u128>, Error>>()?,
            ),
        };
        let s = &self.stats;
        Ok(TaskResult {
            index: self.index,
            best,
            swept,
            stats: BoundStats {
                cells: s.cells,
                classifications: s.classifications,
                leaves: s.leaves,
                leaf_lines: s.leaf_lines,
                offered: s.offered,
                exact_evaluations: s.exact_evaluations,
                sweep_fallback: s.sweep_fallback,
                kernel: match &s.kernel {
                    None => None,
                    Some(name) => Some(
                        line_bound::classify::Kernel::from_name(name)
                            .ok_or_else(|| bad(format!("unknown kernel {name:?}")))?,
                    ),
                },
            },
            level: self.level,
            open: self.open,
            fragment,
        })
    }
}
