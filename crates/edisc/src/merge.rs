//! Merging shard results of `edge --engine bound --shard I/K --json` combined exactly.
//!
//! The shards cover disjoint parts of the line space (`line_bound::shard`), so the edge
//! discrepancy is the exact maximum of their values, and the certificate the canonical line of
//! that maximum (the least line by `edge_core::canonical::line_order`, the rule every engine
//! applies), which is what one run over the whole space returns. The merge refuses
//! inputs that are not one complete set of shards of one point file: different points hashes,
//! point counts or shard counts, a missing or repeated shard. A shard that stopped early, or
//! whose part stayed below its `--lower-bound`, gives a proven upper bound of its part; the
//! result is an interval (`"exact": false`) when some such bound is above the best shard's
//! value, and exact otherwise. When a shard pruned with a `--lower-bound` above the merged
//! value, that bound was wrong and the merge says so (exit 1).

use crate::certjson::{EdgeJson, SearchStatsJson, StatsJson, parse_rational, rational_string};
use crate::error::Error;
use edge_core::Certificate;
use num_rational::BigRational;

/// One shard file, read and checked.
struct Shard {
    name: String,
    json: EdgeJson,
    cert: Certificate,
    index: usize,
}

/// Merges the shard results `(file name, JSON text)` into one result, the object one run
/// over the whole line space prints.
///
/// # Errors
/// [`Error::Input`] for inputs that are not one complete set of shards of one point file;
/// [`Error::Rejected`] when a shard pruned with a lower bound above the merged value.
pub fn merge(files: &[(String, String)]) -> Result<EdgeJson, Error> {
    let shards = read_shards(files)?;
    check_complete(&shards)?;
    check_one_kind(&shards)?;
    // The exact maximum; ties to the least line (the engine's own rule, edge_core::canonical).
    let best_cert = edge_core::canonical::best_of(shards.iter().map(|s| &s.cert));
    let best = shards
        .iter()
        .find(|s| Some(&s.cert) == best_cert)
        .ok_or_else(|| Error::Internal("the best shard is one of the shards".into()))?;
    let value = best.cert.value.clone();
    check_lower_bounds(&shards, &value)?;
    let upper = upper_bound(&shards, &value)?;
    let mut out = best.json.clone();
    out.below_lower_bound = false;
    out.shard = None;
    out.seconds = None;
    out.exact = upper.is_none();
    out.lower = upper.as_ref().map(|_| rational_string(&value));
    out.upper = upper.as_ref().map(rational_string);
    add_work(&mut out, &shards);
    Ok(out)
}

fn bad(name: &str, m: String) -> Error {
    Error::Input(format!("{name}: {m}"))
}

/// Reads and checks each shard file.
fn read_shards(files: &[(String, String)]) -> Result<Vec<Shard>, Error> {
    if files.is_empty() {
        return Err(Error::Input("no shard results to merge".into()));
    }
    let mut shards = Vec::new();
    for (name, text) in files {
        let json: EdgeJson = serde_json::from_str(text)
            .map_err(|e| bad(name, format!("not an `edge --json` result: {e}")))?;
        let Some(shard) = json.shard.clone() else {
            return Err(bad(
                name,
                "not a shard result (made without `--shard I/K`)".into(),
            ));
        };
        if json.points_hash.is_none() {
            return Err(bad(name, "records no points hash".into()));
        }
        let cert = json
            .to_certificate()
            .map_err(|e| bad(name, e.to_string()))?;
        shards.push(Shard {
            name: name.clone(),
            json,
            cert,
            index: shard.index,
        });
    }
    Ok(shards)
}

/// Refuses shards of different point files or shard counts, and a missing or repeated shard.
fn check_complete(shards: &[Shard]) -> Result<(), Error> {
    let first = &shards[0];
    let count = first.json.shard.as_ref().map_or(0, |s| s.count);
    for s in &shards[1..] {
        let same_points = s.json.points_hash == first.json.points_hash && s.json.n == first.json.n;
        if !same_points {
            return Err(Error::Input(format!(
                "{} and {} are results for different point files (points hash {} with {} points, {} with {})",
                first.name,
                s.name,
                first.json.points_hash.as_deref().unwrap_or("?"),
                first.json.n,
                s.json.points_hash.as_deref().unwrap_or("?"),
                s.json.n
            )));
        }
        let k = s.json.shard.as_ref().map_or(0, |s| s.count);
        if k != count {
            return Err(Error::Input(format!(
                "{} is a shard of {count} but {} of {k}",
                first.name, s.name
            )));
        }
    }
    let mut seen = vec![None; count];
    for s in shards {
        match seen.get_mut(s.index) {
            None => {
                return Err(bad(
                    &s.name,
                    format!("shard index {} is not below {count}", s.index),
                ));
            }
            Some(Some(other)) => {
                return Err(Error::Input(format!(
                    "shard {} of {count} is given twice: {other} and {}",
                    s.index, s.name
                )));
            }
            Some(slot) => *slot = Some(s.name.clone()),
        }
    }
    let missing: Vec<String> = (0..count)
        .filter(|&i| seen[i].is_none())
        .map(|i| i.to_string())
        .collect();
    if !missing.is_empty() {
        return Err(Error::Input(format!(
            "missing shard(s) {} of {count}",
            missing.join(", ")
        )));
    }
    Ok(())
}

/// Refuses a mix of shards that gave up for the sweep and shards that did not.
fn check_one_kind(shards: &[Shard]) -> Result<(), Error> {
    // A shard that gave up for the sweep covers the lines through its share of the pivots, the
    // others the lines of their cells: only all of one kind cover every line. The engine makes
    // that decision alike in every shard (line_bound::give_up); a mix comes from other versions.
    let fell_back = |s: &Shard| s.json.search.as_ref().is_some_and(|x| x.sweep_fallback);
    if let (Some(a), Some(b)) = (
        shards.iter().find(|s| fell_back(s)),
        shards.iter().find(|s| !fell_back(s)),
    ) {
        return Err(Error::Input(format!(
            "{} gave up for the sweep but {} did not: the shards come from different versions of \
             edisc, and together they need not cover every line; rerun them with one version",
            a.name, b.name
        )));
    }
    Ok(())
}

/// Refuses a merge whose shards pruned with a lower bound above the merged value.
fn check_lower_bounds(shards: &[Shard], value: &BigRational) -> Result<(), Error> {
    for s in shards {
        if let Some(lb) = s.json.shard.as_ref().and_then(|x| x.lower_bound.as_ref()) {
            let lb =
                parse_rational("shard.lower_bound", lb).map_err(|e| bad(&s.name, e.to_string()))?;
            if lb > *value {
                return Err(Error::Rejected(format!(
                    "{} pruned with --lower-bound {} but the merged value is {}: the bound was above the edge discrepancy, so the shards may have dropped its line; rerun without it",
                    s.name,
                    rational_string(&lb),
                    rational_string(value)
                )));
            }
        }
    }
    Ok(())
}

/// The largest proven upper bound of a shard that stopped early or stayed below its lower
/// bound, when it is above the best shard's value: the merged result is then an interval.
fn upper_bound(shards: &[Shard], value: &BigRational) -> Result<Option<BigRational>, Error> {
    let mut upper: Option<BigRational> = None;
    for s in shards {
        if !s.json.exact {
            let u = match &s.json.upper {
                Some(u) => parse_rational("upper", u).map_err(|e| bad(&s.name, e.to_string()))?,
                None => return Err(bad(&s.name, "neither exact nor with an upper bound".into())),
            };
            upper = Some(upper.map_or(u.clone(), |v: BigRational| v.max(u)));
        }
    }
    // A shard that stopped, or stayed below the lower bound, bounds its part; the interval
    // closes when no such bound is above the best shard's value.
    Ok(upper.filter(|u| u > value))
}

/// The work of every shard, summed.
fn add_work(out: &mut EdgeJson, shards: &[Shard]) {
    let sum = |f: fn(&StatsJson) -> u64| -> u64 {
        shards
            .iter()
            .filter_map(|s| s.json.stats.as_ref())
            .map(f)
            .sum()
    };
    out.stats = Some(StatsJson {
        candidates: sum(|s| s.candidates),
        exact_evaluations: sum(|s| s.exact_evaluations),
    });
    let ssum = |f: fn(&SearchStatsJson) -> u64| -> u64 {
        shards
            .iter()
            .filter_map(|s| s.json.search.as_ref())
            .map(f)
            .sum()
    };
    out.search = Some(SearchStatsJson {
        cells_visited: ssum(|s| s.cells_visited),
        point_classifications: ssum(|s| s.point_classifications),
        leaves: ssum(|s| s.leaves),
        leaf_lines: ssum(|s| s.leaf_lines),
        exact_evaluations: ssum(|s| s.exact_evaluations),
        sweep_fallback: shards
            .iter()
            .any(|s| s.json.search.as_ref().is_some_and(|x| x.sweep_fallback)),
        kernel: narrowest_kernel(
            shards
                .iter()
                .filter_map(|s| s.json.search.as_ref()?.kernel.as_deref()),
        ),
    });
}

/// The narrowest of the shards' kernels (by `line_bound::classify::Kernel`'s order; a name it
/// does not know counts as narrowest), or `None` when no shard names one.
fn narrowest_kernel<'a>(names: impl Iterator<Item = &'a str>) -> Option<String> {
    names
        .min_by_key(|n| line_bound::classify::Kernel::from_name(n))
        .map(str::to_string)
}
