//! The records table: the lowest edge discrepancy found at each N, kept in a
//! directory (`data/records/` by default) as plain point files with their certificates and an
//! index, `records.json`.
//!
//! # Layout
//! - `records.json`: a JSON array of [`RecordEntry`], one per N, sorted by N;
//! - `nNNNNN.txt`: the points (`x y` per line, shortest round-trip decimals, a `#` header);
//! - `nNNNNN.cert.json`: the certificate, as `edisc edge --json` writes it.
//!
//! # Checks (`--verify`)
//! For every entry: the point file parses and has `n` points; the certificate parses, claims the
//! entry's value and is confirmed by the independent verifier (`edge_verify::verify`: count,
//! area and value from scratch); an exact engine (`primal_sweep::sweep`, or `line_bound` above
//! [`SWEEP_MAX`] points) finds exactly that value, so the certificate's line is a worst line. Any failure names the entry; exit code 1.
//!
//! # Replacing an entry (`--submit FILE`)
//! The submitted set is evaluated exactly (the same engine), its certificate verified, and it becomes the
//! entry for its N only if there is none or its value is strictly lower; the method, seed and
//! budget given on the command line are stored with it.

use crate::certjson::{EdgeJson, parse_certificate, parse_rational, rational_string};
use crate::error::Error;
use crate::pointfile::{format_points, parse_points};
use geom_predicates::Point;
use geom_predicates::exact::to_f64;
use num_rational::BigRational;
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};

/// The paper's low-water marks (Dobkin & Mitchell 1993, Table 4: the better of the on-line and
/// off-line searches) as `(N, D)`.
pub const PAPER_LOW_WATER: [(usize, f64); 2] = [(16, 0.106), (256, 0.0215)];

/// One entry of `records.json`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RecordEntry {
    /// Number of points.
    pub n: usize,
    /// The exact edge discrepancy, `"p/q"`.
    pub value: String,
    /// The nearest f64 to `value`.
    pub value_f64: f64,
    /// The point file, relative to the records directory.
    pub file: String,
    /// The certificate file, relative to the records directory.
    pub certificate: String,
    /// How the set was found (e.g. the command that produced it).
    pub method: String,
    /// The seed of that method.
    pub seed: u64,
    /// The search's wall time in seconds, if known.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub seconds: Option<f64>,
    /// The search's iterations (moves proposed), if known.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub iterations: Option<u64>,
    /// The search's exact whole-pattern evaluations, if known.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub evaluations: Option<u64>,
}

/// A set offered for the table.
#[derive(Clone, Debug)]
pub struct Submission {
    /// The point file.
    pub file: PathBuf,
    /// How it was found.
    pub method: String,
    /// The seed of that method.
    pub seed: u64,
    /// Wall time of the search.
    pub seconds: Option<f64>,
    /// Iterations of the search.
    pub iterations: Option<u64>,
    /// Exact evaluations of the search.
    pub evaluations: Option<u64>,
}

mod built_in {
    include!(concat!(env!("OUT_DIR"), "/records.rs"));
}

/// Where a table is read from.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Source {
    /// A records directory.
    Dir(PathBuf),
    /// The table built into this library (the workspace's `data/records/` when it was built).
    BuiltIn,
}

impl Source {
    /// The directory `data/records` when it holds a table (a checkout of the repository), else
    /// the built-in table.
    pub fn default_here() -> Source {
        let dir = Path::new("data/records");
        if dir.join(INDEX).exists() {
            Source::Dir(dir.to_path_buf())
        } else {
            Source::BuiltIn
        }
    }

    /// A file of the table, as text.
    fn read(&self, name: &str) -> Result<String, Error> {
        match self {
            Source::Dir(dir) => crate::input::read_text(&dir.join(name)),
            Source::BuiltIn => built_in::BUILT_IN
                .iter()
                .find(|(n, _)| *n == name)
                .map(|(_, text)| (*text).to_string())
                .ok_or_else(|| {
                    Error::Input(format!(
                        "{}: not in the table built into this binary (give --dir)",
                        self.name(name)
                    ))
                }),
        }
    }

    /// How a file of the table is named in output: its path, or `built-in:NAME`.
    pub fn name(&self, file: &str) -> String {
        match self {
            Source::Dir(dir) => dir.join(file).display().to_string(),
            Source::BuiltIn => format!("built-in:{file}"),
        }
    }

    /// The table's own name: the directory, or "the table built into this binary".
    pub fn describe(&self) -> String {
        match self {
            Source::Dir(dir) => dir.display().to_string(),
            Source::BuiltIn => "the table built into this binary".to_string(),
        }
    }
}

/// What to do with the table (other than offering a set: [`submit`]).
#[derive(Clone, Debug)]
pub struct RecordsOptions {
    /// Where the table is.
    pub source: Source,
    /// Re-check every entry.
    pub verify: bool,
    /// Also compute the best library pattern at each N, random ones over seeds `1..=K`
    /// (0: not computed).
    pub baseline_seeds: u64,
    /// Threads of the exact engine.
    pub threads: usize,
}

/// The best library pattern at one N.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Baseline {
    /// The pattern's `edisc gen` name.
    pub pattern: String,
    /// Its seed (`None` for deterministic patterns).
    pub seed: Option<u64>,
    /// Its exact edge discrepancy.
    pub value: String,
    /// The nearest f64.
    pub value_f64: f64,
}

/// One row of `edisc records --json`.
#[derive(Clone, Debug, Serialize)]
#[allow(missing_docs)] // The entry's fields, with the paths joined to the directory.
pub struct EntryJson<'a> {
    pub n: usize,
    pub value: &'a str,
    pub value_f64: f64,
    pub file: String,
    pub certificate: String,
    pub method: &'a str,
    pub seed: u64,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub seconds: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub iterations: Option<u64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub evaluations: Option<u64>,
    /// `D N^(3/4)`.
    pub d_n34: f64,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub verified: Option<bool>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub best_library_pattern: Option<Baseline>,
}

const INDEX: &str = "records.json";

fn bad(m: String) -> Error {
    Error::Input(m)
}

/// Reads the table's `records.json` (an empty table if a directory has none and
/// `missing_ok`).
///
/// # Errors
/// [`Error::Input`] when it cannot be read or is no index.
pub fn read_index(source: &Source, missing_ok: bool) -> Result<Vec<RecordEntry>, Error> {
    if let Source::Dir(dir) = source
        && missing_ok
        && !dir.join(INDEX).exists()
    {
        return Ok(Vec::new());
    }
    let text = source.read(INDEX)?;
    let mut entries: Vec<RecordEntry> = serde_json::from_str(&text)
        .map_err(|e| bad(format!("{}: not a records index: {e}", source.name(INDEX))))?;
    entries.sort_by_key(|e| e.n);
    Ok(entries)
}

/// Sets larger than this are evaluated by the branch and bound (`line_bound`), smaller ones by
/// the sweep: both are exact, the bound is much faster at large N (about 0.1 s against 1.3 s on
/// one thread at N = 4096, `docs/performance.md`).
pub const SWEEP_MAX: usize = 2048;

/// The exact engine used for `points`, by name (`"sweep"` or `"bound"`; [`SWEEP_MAX`]).
pub fn engine_name(n: usize) -> &'static str {
    if n > SWEEP_MAX { "bound" } else { "sweep" }
}

fn exact_value(points: &[Point], threads: usize) -> Result<edge_core::EdgeDiscrepancy, String> {
    let engine = if points.len() > SWEEP_MAX {
        crate::Engine::Bound
    } else {
        crate::Engine::Sweep
    };
    let opts = crate::EdgeOptions {
        engine: Some(engine),
        threads: Some(threads),
        ..crate::EdgeOptions::default()
    };
    let report = crate::edge(points, &opts, &crate::Hooks::default()).map_err(|e| e.to_string())?;
    report
        .result()
        .cloned()
        .ok_or_else(|| "the exact engine gave no certificate".to_string())
}

/// The records' fitted slopes are taken over this range of N.
pub const SLOPE_RANGE: (usize, usize) = (64, 4096);

/// The least-squares slope of `log D` against `log N` over the `(N, D)` with N in
/// [`SLOPE_RANGE`], with the number of points used (`None` with fewer than two).
pub fn fitted_slope(points: &[(usize, f64)]) -> Option<(f64, usize)> {
    let xy: Vec<(f64, f64)> = points
        .iter()
        .filter(|(n, d)| (SLOPE_RANGE.0..=SLOPE_RANGE.1).contains(n) && *d > 0.0)
        .map(|&(n, d)| ((n as f64).ln(), d.ln()))
        .collect();
    if xy.len() < 2 {
        return None;
    }
    let k = xy.len() as f64;
    let mx = xy.iter().map(|p| p.0).sum::<f64>() / k;
    let my = xy.iter().map(|p| p.1).sum::<f64>() / k;
    let sxy: f64 = xy.iter().map(|p| (p.0 - mx) * (p.1 - my)).sum();
    let sxx: f64 = xy.iter().map(|p| (p.0 - mx) * (p.0 - mx)).sum();
    Some((sxy / sxx, xy.len()))
}

/// Each library pattern's fitted slope over the sizes of the table where it is defined (at
/// least three in [`SLOPE_RANGE`]), from its best value at each `N`.
pub fn pattern_slopes(
    entries: &[RecordEntry],
    by_pattern: &[PatternBests],
) -> Vec<(String, f64, usize)> {
    let mut names: Vec<&String> = by_pattern.iter().flatten().map(|(p, _)| p).collect();
    names.sort();
    names.dedup();
    names
        .into_iter()
        .filter_map(|name| {
            let pts: Vec<(usize, f64)> = entries
                .iter()
                .zip(by_pattern)
                .filter_map(|(e, ps)| ps.iter().find(|(p, _)| p == name).map(|(_, v)| (e.n, *v)))
                .collect();
            fitted_slope(&pts)
                .filter(|&(_, k)| k >= 3)
                .map(|(s, k)| (name.clone(), s, k))
        })
        .collect()
}

/// Every problem of one entry (empty: it verifies).
fn check_entry(source: &Source, e: &RecordEntry, threads: usize) -> Vec<String> {
    let mut wrong = Vec::new();
    let claimed = match parse_rational("value", &e.value) {
        Ok(v) => v,
        Err(err) => return vec![format!("records.json: {err}")],
    };
    if e.value_f64 != to_f64(&claimed) {
        wrong.push(format!(
            "value_f64 {} is not the nearest f64 to {}",
            e.value_f64, e.value
        ));
    }
    let points = match source
        .read(&e.file)
        .and_then(|t| parse_points(&t).map_err(|err| bad(format!("{}: {err}", e.file))))
    {
        Ok(p) => p,
        Err(f) => {
            wrong.push(f.to_string());
            return wrong;
        }
    };
    if points.len() != e.n {
        wrong.push(format!(
            "{} has {} points, not {}",
            e.file,
            points.len(),
            e.n
        ));
        return wrong;
    }
    match source
        .read(&e.certificate)
        .and_then(|t| parse_certificate(&t).map_err(|err| bad(format!("{}: {err}", e.certificate))))
    {
        Err(f) => wrong.push(f.to_string()),
        Ok(cert) => {
            if cert.value != claimed {
                wrong.push(format!(
                    "{} claims {}, the index {}",
                    e.certificate,
                    rational_string(&cert.value),
                    e.value
                ));
            }
            if let Err(ms) = edge_verify::verify(&points, &cert) {
                for m in ms {
                    wrong.push(format!("{}: verifier: {m}", e.certificate));
                }
            }
        }
    }
    match exact_value(&points, threads) {
        Err(m) => wrong.push(format!("{}: {m}", e.file)),
        Ok(r) if r.certificate.value != claimed => wrong.push(format!(
            "the exact engine finds D = {} ~ {:.6e}, not the recorded {}",
            rational_string(&r.certificate.value),
            to_f64(&r.certificate.value),
            e.value
        )),
        Ok(_) => {}
    }
    wrong
}

/// `N^(3/4)`.
pub fn n34(n: usize) -> f64 {
    (n as f64).powf(0.75)
}

/// The table, checked when asked, with the library baselines when asked.
#[derive(Clone, Debug)]
pub struct RecordsReport {
    /// Where the table was read.
    pub source: Source,
    /// The entries, by N.
    pub entries: Vec<RecordEntry>,
    /// Whether every entry was verified (certificate, independent verifier, exact engine).
    pub verified: bool,
    /// The best library pattern at each entry's N (when asked).
    pub baselines: Vec<Option<Baseline>>,
    /// Each library pattern's best at each entry's N (when asked).
    pub by_pattern: Vec<PatternBests>,
}

impl RecordsReport {
    /// The rows of `edisc records --json`.
    pub fn to_json(&self) -> Vec<EntryJson<'_>> {
        self.entries
            .iter()
            .zip(&self.baselines)
            .map(|(e, b)| EntryJson {
                n: e.n,
                value: &e.value,
                value_f64: e.value_f64,
                file: self.source.name(&e.file),
                certificate: self.source.name(&e.certificate),
                method: &e.method,
                seed: e.seed,
                seconds: e.seconds,
                iterations: e.iterations,
                evaluations: e.evaluations,
                d_n34: e.value_f64 * n34(e.n),
                verified: self.verified.then_some(true),
                best_library_pattern: b.clone(),
            })
            .collect()
    }
}

/// Reads the table, re-checks every entry when asked and computes the library baselines when
/// asked.
///
/// # Errors
/// [`Error::Input`] for an unreadable index; [`Error::Rejected`] naming each entry that does
/// not verify.
pub fn records(opts: &RecordsOptions) -> Result<RecordsReport, Error> {
    let entries = read_index(&opts.source, false)?;
    if opts.verify {
        let mut failures = Vec::new();
        for e in &entries {
            let wrong = check_entry(&opts.source, e, opts.threads);
            if !wrong.is_empty() {
                failures.push(format!(
                    "entry N = {} ({}): {}",
                    e.n,
                    e.file,
                    wrong.join("; ")
                ));
            }
        }
        if !failures.is_empty() {
            return Err(Error::Rejected(format!(
                "records in {} do not verify:\n  {}",
                opts.source.describe(),
                failures.join("\n  ")
            )));
        }
    }
    let library: Vec<LibraryBest> = if opts.baseline_seeds > 0 {
        entries
            .iter()
            .map(|e| best_library_pattern(e.n, opts.baseline_seeds, opts.threads))
            .collect::<Result<_, _>>()?
    } else {
        entries.iter().map(|_| LibraryBest::default()).collect()
    };
    let (baselines, by_pattern) = library.into_iter().map(|l| (l.best, l.by_pattern)).unzip();
    Ok(RecordsReport {
        source: opts.source.clone(),
        entries,
        verified: opts.verify,
        baselines,
        by_pattern,
    })
}

/// Each library pattern at one `N` (its `edisc gen` name) with its lowest `D` over the seeds.
pub type PatternBests = Vec<(String, f64)>;

/// The library patterns at one `N`: the best of all, and each pattern's best.
#[derive(Clone, Debug, Default)]
pub struct LibraryBest {
    /// The lowest exact `D` over every pattern and seed.
    pub best: Option<Baseline>,
    /// Each pattern defined at `N`.
    pub by_pattern: PatternBests,
}

/// The best library pattern at `n`: every deterministic pattern defined at `n`, and every
/// seeded one over seeds `1..=seeds` (the Monte Carlo searches are not library patterns).
///
/// # Errors
/// An engine's error.
pub fn best_library_pattern(n: usize, seeds: u64, threads: usize) -> Result<LibraryBest, Error> {
    use crate::generate::{Pattern, PatternOptions, generate};
    let opts = PatternOptions::default();
    let mut best: Option<(BigRational, Baseline)> = None;
    let mut by_pattern = Vec::new();
    for pattern in Pattern::ALL {
        if matches!(
            pattern,
            Pattern::Online | Pattern::Offline | Pattern::Rank1 | Pattern::Poisson
        ) {
            continue;
        }
        let seed_list: Vec<Option<u64>> = if pattern.is_random() {
            (1..=seeds).map(Some).collect()
        } else {
            vec![None]
        };
        let name = pattern.name().to_string();
        let mut own: Option<BigRational> = None;
        for seed in seed_list {
            let Ok(points) = generate(pattern, n, seed.unwrap_or(1), &opts) else {
                continue; // not defined at this N (grid, Fibonacci)
            };
            if points.len() != n {
                continue;
            }
            let r = exact_value(&points, threads).map_err(bad)?;
            let v = r.certificate.value;
            if own.as_ref().is_none_or(|o| v < *o) {
                own = Some(v.clone());
            }
            if best.as_ref().is_none_or(|(b, _)| v < *b) {
                best = Some((
                    v.clone(),
                    Baseline {
                        pattern: name.clone(),
                        seed,
                        value: rational_string(&v),
                        value_f64: to_f64(&v),
                    },
                ));
            }
        }
        if let Some(v) = own {
            by_pattern.push((name, to_f64(&v)));
        }
    }
    Ok(LibraryBest {
        best: best.map(|(_, b)| b),
        by_pattern,
    })
}

/// What a submission changed: the new entry, and the value it replaced.
#[derive(Clone, Debug)]
pub struct Submitted {
    /// The new entry.
    pub entry: RecordEntry,
    /// The record it replaced, as an f64.
    pub was: Option<f64>,
    /// The point file written.
    pub path: PathBuf,
}

/// Offers `sub` for the table in `dir`: evaluated exactly, its certificate verified, it becomes
/// the entry for its N only if there is none or its value is strictly lower.
///
/// # Errors
/// [`Error::Rejected`] when it is not below the record; [`Error::Input`] for files that cannot
/// be read or written.
pub fn submit(dir: &Path, sub: &Submission, threads: usize) -> Result<Submitted, Error> {
    let points = crate::input::read_points(&sub.file)?;
    let n = points.len();
    let r =
        exact_value(&points, threads).map_err(|m| bad(format!("{}: {m}", sub.file.display())))?;
    if let Err(ms) = edge_verify::verify(&points, &r.certificate) {
        let list: Vec<String> = ms.iter().map(|m| m.to_string()).collect();
        return Err(Error::Internal(format!(
            "the engine's certificate does not verify: {}",
            list.join("; ")
        )));
    }
    let value = r.certificate.value.clone();
    let mut entries = read_index(&Source::Dir(dir.to_path_buf()), true)?;
    if let Some(old) = entries.iter().find(|e| e.n == n) {
        let old_v = parse_rational("value", &old.value)
            .map_err(|e| bad(format!("{}: {e}", dir.join(INDEX).display())))?;
        if value >= old_v {
            return Err(Error::Rejected(format!(
                "{}: D = {} ~ {:.6e} is not below the record for N = {n}, {} ~ {:.6e}; nothing changed",
                sub.file.display(),
                rational_string(&value),
                to_f64(&value),
                old.value,
                old.value_f64
            )));
        }
    }
    std::fs::create_dir_all(dir)
        .map_err(|e| bad(format!("{}: cannot create: {e}", dir.display())))?;
    let file = format!("n{n:05}.txt");
    let certificate = format!("n{n:05}.cert.json");
    let mut text = format!(
        "# edisc record: N = {n}, D = {} ~ {:.6e}\n# method: {}; seed {}\n",
        rational_string(&value),
        to_f64(&value),
        sub.method.replace('\n', " "),
        sub.seed
    );
    text.push_str(&format_points(&points));
    let cert = crate::certjson::to_text(&EdgeJson::new(engine_name(n), &r, None));
    let write = |name: &str, body: &str| {
        std::fs::write(dir.join(name), body)
            .map_err(|e| bad(format!("{}: cannot write: {e}", dir.join(name).display())))
    };
    write(&file, &text)?;
    write(&certificate, &cert)?;
    let old = entries
        .iter()
        .position(|e| e.n == n)
        .map(|k| entries.remove(k));
    let entry = RecordEntry {
        n,
        value: rational_string(&value),
        value_f64: to_f64(&value),
        file: file.clone(),
        certificate,
        method: sub.method.clone(),
        seed: sub.seed,
        seconds: sub.seconds,
        iterations: sub.iterations,
        evaluations: sub.evaluations,
    };
    entries.push(entry.clone());
    entries.sort_by_key(|e| e.n);
    let index = crate::certjson::to_text(&entries);
    write(INDEX, &index)?;
    Ok(Submitted {
        entry,
        was: old.map(|o| o.value_f64),
        path: dir.join(file),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fitted_slope_recovers_a_power_law_inside_its_range() {
        let pts: Vec<(usize, f64)> = [16, 64, 256, 1024, 4096, 16384]
            .iter()
            .map(|&n| {
                (
                    n,
                    0.8 * (n as f64).powf(-0.75) * if n == 16 { 5.0 } else { 1.0 },
                )
            })
            .collect();
        // N = 16 and 16384 are outside the range, so the outlier at 16 does not count.
        let (s, k) = fitted_slope(&pts).unwrap();
        assert_eq!(k, 4);
        assert!((s + 0.75).abs() < 1e-12, "{s}");
        assert_eq!(fitted_slope(&pts[..2]), None);
    }

    #[test]
    fn each_pattern_gets_its_own_slope_over_the_sizes_where_it_is_defined() {
        let entry = |n: usize| RecordEntry {
            n,
            value: "1/2".into(),
            value_f64: 0.5,
            file: String::new(),
            certificate: String::new(),
            method: String::new(),
            seed: 1,
            seconds: None,
            iterations: None,
            evaluations: None,
        };
        let sizes = [64usize, 128, 256, 512, 1024, 4096];
        let entries: Vec<RecordEntry> = sizes.iter().map(|&n| entry(n)).collect();
        // "a" falls as N^-0.7 everywhere; "b" as N^-0.5 but is defined at two sizes only.
        let by_pattern: Vec<Vec<(String, f64)>> = sizes
            .iter()
            .map(|&n| {
                let mut v = vec![("a".to_string(), (n as f64).powf(-0.7))];
                if n == 64 || n == 1024 {
                    v.push(("b".to_string(), (n as f64).powf(-0.5)));
                }
                v
            })
            .collect();
        let own = pattern_slopes(&entries, &by_pattern);
        assert_eq!(own.len(), 1, "{own:?}");
        assert_eq!((own[0].0.as_str(), own[0].2), ("a", 6));
        assert!((own[0].1 + 0.7).abs() < 1e-12);
    }
}
