//! `edisc records`: the records table of the run layer ([`edisc::records`]) printed as a
//! markdown table or JSON, plotted, re-checked, or extended by a submission.

use super::Failure;
use edisc::certjson::rational_string;
use edisc::records::{
    Baseline, PAPER_LOW_WATER, PatternBests, RecordEntry, RecordsOptions, RecordsReport,
    SLOPE_RANGE, Submission, fitted_slope, n34, pattern_slopes,
};
use geom_predicates::exact::to_f64;
use std::fmt::Write as _;
use std::path::PathBuf;

/// What `edisc records` does.
#[derive(Clone, Debug)]
pub struct RecordsCommand {
    /// The table's options.
    pub table: RecordsOptions,
    /// Print JSON instead of a table.
    pub json: bool,
    /// With the table, the method column too.
    pub long: bool,
    /// Write the `D N^(3/4)` plot here.
    pub plot: Option<PathBuf>,
    /// Offer a set for the table (instead of printing it).
    pub submit: Option<Submission>,
}

/// Runs `edisc records`.
pub fn records(opts: &RecordsCommand) -> Result<String, Failure> {
    if let Some(sub) = &opts.submit {
        let edisc::records::Source::Dir(dir) = &opts.table.source else {
            return Err(Failure::BadInput(
                "--submit needs a records directory (--dir): the built-in table cannot change"
                    .into(),
            ));
        };
        let s = edisc::records::submit(dir, sub, opts.table.threads)?;
        let value = edisc::certjson::parse_rational("value", &s.entry.value)
            .map_err(|e| Failure::BadInput(e.to_string()))?;
        return Ok(format!(
            "new record for N = {}: D = {} ~ {:.6e}{} -> {}\n",
            s.entry.n,
            rational_string(&value),
            to_f64(&value),
            s.was.map_or(String::new(), |v| format!(" (was {v:.6e})")),
            s.path.display()
        ));
    }
    let r = edisc::records::records(&opts.table)?;
    if let Some(path) = &opts.plot {
        super::write_file(path, &plot(&r.entries, &r.baselines))?;
    }
    if opts.json {
        return Ok(edisc::certjson::to_text(&r.to_json()));
    }
    Ok(table(&r, opts.long))
}

/// One line naming the fitted slopes of the records and (when computed) the best library
/// patterns.
fn slope_line(
    entries: &[RecordEntry],
    baselines: &[Option<Baseline>],
    by_pattern: &[PatternBests],
) -> String {
    let rec: Vec<(usize, f64)> = entries.iter().map(|e| (e.n, e.value_f64)).collect();
    let base: Vec<(usize, f64)> = entries
        .iter()
        .zip(baselines)
        .filter_map(|(e, b)| b.as_ref().map(|b| (e.n, b.value_f64)))
        .collect();
    let show =
        |v: Option<(f64, usize)>| v.map_or("-".to_string(), |(s, k)| format!("{s:.4} ({k} sizes)"));
    let mut line = format!(
        "fitted slope of log D against log N (least squares, N = {} to {}): records {}",
        SLOPE_RANGE.0,
        SLOPE_RANGE.1,
        show(fitted_slope(&rec))
    );
    if !base.is_empty() {
        let _ = write!(line, ", best library pattern {}", show(fitted_slope(&base)));
    }
    line.push_str("; the optimal order is -0.75\n");
    let mut own = pattern_slopes(entries, by_pattern);
    if !own.is_empty() {
        own.sort_by(|a, b| a.1.total_cmp(&b.1));
        let list: Vec<String> = own
            .iter()
            .map(|(name, s, k)| format!("{name} {s:.4} ({k})"))
            .collect();
        let _ = writeln!(
            line,
            "each pattern's own slope (its best seed at each N, sizes in brackets), steepest first: {}",
            list.join(", ")
        );
    }
    line
}

/// The markdown table; `long`: with the method column (whole command lines).
fn table(r: &RecordsReport, long: bool) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "records in {}{}",
        r.source.describe(),
        if r.verified {
            " (all verified: certificate, independent verifier, exact engine)"
        } else {
            ""
        }
    );
    let _ = writeln!(s);
    let with_base = r.baselines.iter().any(Option::is_some);
    let _ = write!(s, "| N | D | D N^(3/4) | paper's low-water mark |");
    if with_base {
        let _ = write!(s, " best library pattern | its D | record below it |");
    }
    if long {
        let _ = write!(s, " method |");
    }
    let _ = writeln!(s, " seed | seconds | iterations | file |");
    let cols = 8 + usize::from(long) + if with_base { 3 } else { 0 };
    let _ = writeln!(s, "|{}", "---|".repeat(cols));
    for (e, b) in r.entries.iter().zip(&r.baselines) {
        let paper = PAPER_LOW_WATER
            .iter()
            .find(|p| p.0 == e.n)
            .map_or("-".to_string(), |p| p.1.to_string());
        let _ = write!(
            s,
            "| {} | {:.5} | {:.4} | {paper} |",
            e.n,
            e.value_f64,
            e.value_f64 * n34(e.n)
        );
        if with_base {
            match b {
                Some(b) => {
                    let _ = write!(
                        s,
                        " {}{} | {:.5} | {:.1}% |",
                        b.pattern,
                        b.seed.map_or(String::new(), |k| format!(" (seed {k})")),
                        b.value_f64,
                        100.0 * (1.0 - e.value_f64 / b.value_f64)
                    );
                }
                None => {
                    let _ = write!(s, " - | - | - |");
                }
            }
        }
        if long {
            let _ = write!(s, " {} |", e.method);
        }
        let opt = |v: Option<String>| v.unwrap_or_else(|| "-".into());
        let _ = writeln!(
            s,
            " {} | {} | {} | {} |",
            e.seed,
            opt(e.seconds.map(|t| format!("{t:.0}"))),
            opt(e.iterations.map(|t| t.to_string())),
            r.source.name(&e.file)
        );
    }
    let _ = writeln!(s);
    s.push_str(&slope_line(&r.entries, &r.baselines, &r.by_pattern));
    s
}

fn plot(entries: &[RecordEntry], baselines: &[Option<Baseline>]) -> String {
    use crate::plot::{Reference, Series, loglog_svg};
    let mut series = vec![Series {
        name: "records (this table)".into(),
        points: entries
            .iter()
            .map(|e| (e.n as f64, e.value_f64 * n34(e.n)))
            .collect(),
        joined: true,
    }];
    let base: Vec<(f64, f64)> = entries
        .iter()
        .zip(baselines)
        .filter_map(|(e, b)| b.as_ref().map(|b| (e.n as f64, b.value_f64 * n34(e.n))))
        .collect();
    if !base.is_empty() {
        series.push(Series {
            name: "best library pattern".into(),
            points: base,
            joined: true,
        });
    }
    series.push(Series {
        name: "paper's low-water marks (1993)".into(),
        points: PAPER_LOW_WATER
            .iter()
            .map(|&(n, d)| (n as f64, d * n34(n)))
            .collect(),
        joined: false,
    });
    let through = entries
        .first()
        .map_or((16.0, 1.0), |e| (e.n as f64, e.value_f64 * n34(e.n)));
    let rec: Vec<(usize, f64)> = entries.iter().map(|e| (e.n, e.value_f64)).collect();
    let title = match fitted_slope(&rec) {
        Some((slope, _)) => format!(
            "Record-low edge discrepancy, scaled by N^(3/4) (records fit N^{slope:.4} over N = {} to {})",
            SLOPE_RANGE.0, SLOPE_RANGE.1
        ),
        None => "Record-low edge discrepancy, scaled by N^(3/4)".to_string(),
    };
    loglog_svg(
        &title,
        "N (points)",
        "D * N^(3/4)",
        &series,
        &[
            Reference {
                name: "N^-3/4 (flat: the optimal order)".into(),
                slope: 0.0,
                through,
            },
            Reference {
                name: "N^-1/2 (random points)".into(),
                slope: 0.25,
                through,
            },
        ],
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_slope_line_names_each_patterns_own_slope() {
        let sizes = [64usize, 128, 256, 512, 1024, 4096];
        // Index rows as records.json holds them.
        let entries: Vec<RecordEntry> = sizes
            .iter()
            .map(|&n| {
                let row = format!(
                    r#"{{"n": {n}, "value": "1/2", "value_f64": 0.5, "file": "", "certificate": "",
                        "method": "", "seed": 1}}"#
                );
                serde_json::from_str(&row).expect("an index row")
            })
            .collect();
        let by_pattern: Vec<Vec<(String, f64)>> = sizes
            .iter()
            .map(|&n| vec![("a".to_string(), (n as f64).powf(-0.7))])
            .collect();
        let line = slope_line(&entries, &vec![None; sizes.len()], &by_pattern);
        assert!(line.contains("each pattern's own slope"), "{line}");
        assert!(line.contains("a -0.7000 (6)"), "{line}");
    }
}
