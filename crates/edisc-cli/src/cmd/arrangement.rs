//! `edisc arrangement`: the sizes of the dual arrangement, for researchers checking the structure.

use super::Failure;
use dual_arrangement::{Arrangement, Options};
use geom_predicates::Point;
use serde::Serialize;

#[derive(Serialize)]
struct ArrangementJson {
    points: usize,
    lines: usize,
    vertices: usize,
    edges: usize,
    faces: usize,
    euler_characteristic: i64,
    level_min: u32,
    level_max: u32,
    valid: bool,
}

/// `--memory-limit` in MiB as bytes, by the dual engine's rule
/// ([`edisc::EdgeOptions::validate`]), its notes on stderr.
pub fn memory_limit(mib: Option<u64>) -> Result<Option<u64>, Failure> {
    let plan = edisc::EdgeOptions {
        engine: Some(edisc::Engine::Dual),
        memory_limit_mib: mib,
        ..edisc::EdgeOptions::default()
    }
    .validate(0)?;
    for n in &plan.notes {
        super::flags::note(&n.to_string());
    }
    Ok(plan.memory_limit)
}

/// Builds the arrangement, validates it, and reports its counts and level range.
pub fn arrangement(
    points: &[Point],
    memory_limit: Option<u64>,
    json: bool,
) -> Result<String, Failure> {
    let arr =
        Arrangement::build(points, &Options { memory_limit }).map_err(edisc::Error::Engine)?;
    let c = arr.counts();
    let (lo, hi) = arr.level_range();
    let valid = arr.validate();
    let euler = c.vertices as i64 - c.edges as i64 + c.faces as i64;
    let out = if json {
        let j = ArrangementJson {
            points: c.points,
            lines: c.lines,
            vertices: c.vertices,
            edges: c.edges,
            faces: c.faces,
            euler_characteristic: euler,
            level_min: lo,
            level_max: hi,
            valid: valid.is_ok(),
        };
        edisc::certjson::to_text(&j)
    } else {
        format!(
            "dual arrangement of {} points: {} distinct lines (4 boundary lines included)\n  \
             vertices {}  edges {}  faces {}  (V - E + F = {euler})\n  \
             face levels {lo} ..= {hi}\n  validate(): {}\n",
            c.points,
            c.lines,
            c.vertices,
            c.edges,
            c.faces,
            match &valid {
                Ok(()) => "every invariant holds".to_string(),
                Err(e) => format!("FAILED: {e}"),
            }
        )
    };
    match valid {
        Ok(()) => Ok(out),
        Err(e) => Err(Failure::Rejected(format!(
            "bug: the arrangement is invalid: {e}\n{out}"
        ))),
    }
}
