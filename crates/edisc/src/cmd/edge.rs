//! `edisc edge`: the exact edge discrepancy of a point set and its certificate.

use super::Failure;
use crate::certjson::{EdgeJson, rational_string};
use edge_core::{Certificate, EdgeDiscrepancy, EngineError, FilterStats, Side};
use geom_predicates::Point;
use geom_predicates::exact::{rational, to_f64};
use std::fmt::Write as _;
use std::io::IsTerminal;
use std::time::Instant;

/// The engines `edisc edge --engine` can run.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Engine {
    /// The O(N^2 log N) radial sweep (the default).
    Sweep,
    /// The O(N^3) brute force over every candidate line: the reference, slow beyond N ~ 1000.
    Naive,
    /// The O(N^2) dual line arrangement: fast, but O(N^2) memory (refused above --memory-limit).
    Dual,
    /// The radial sweep in plain f64 with no filter: fast and NOT exact; for measuring error.
    Float,
}

impl Engine {
    /// The engine's name in output.
    pub fn name(self) -> &'static str {
        match self {
            Engine::Sweep => "sweep",
            Engine::Naive => "naive",
            Engine::Dual => "dual",
            Engine::Float => "float",
        }
    }
}

/// Options of `edisc edge`.
#[derive(Clone, Debug)]
pub struct EdgeOptions {
    /// Which engine.
    pub engine: Engine,
    /// JSON instead of text.
    pub json: bool,
    /// Show progress on stderr (only when it is a terminal).
    pub progress: bool,
    /// Where to draw the worst line, if anywhere.
    pub svg: Option<std::path::PathBuf>,
    /// The picture's title.
    pub title: String,
    /// The dual engine's memory limit in bytes (`None`: half the machine's memory).
    pub memory_limit: Option<u64>,
    /// Worker threads of the sweep (the result does not depend on it).
    pub threads: usize,
}

/// Runs one engine, with progress on stderr for the sweep when asked.
pub fn run_engine(points: &[Point], opts: &EdgeOptions) -> Result<EdgeDiscrepancy, EngineError> {
    let progress = opts.progress;
    match opts.engine {
        Engine::Naive => primal_sweep::naive(points),
        Engine::Dual => dual_arrangement::edge_discrepancy_with(
            points,
            &dual_arrangement::Options {
                memory_limit: opts.memory_limit,
            },
        ),
        Engine::Float => float_as_result(points),
        Engine::Sweep => {
            let show = progress && points.len() >= 2000 && std::io::stderr().is_terminal();
            let r = primal_sweep::sweep_threads(points, opts.threads, |done, total| {
                if show {
                    eprint!("\rsweep: {done}/{total} pivots");
                }
            });
            if show {
                eprintln!();
            }
            r
        }
    }
}

/// Computes and formats the edge discrepancy.
pub fn edge(points: &[Point], opts: &EdgeOptions) -> Result<String, Failure> {
    let t = Instant::now();
    let r = run_engine(points, opts)
        .map_err(|e| Failure::BadInput(dual_arrangement::describe_error(&e)))?;
    let seconds = t.elapsed().as_secs_f64();
    if let Some(path) = &opts.svg {
        let title = format!("{} ({} engine)", opts.title, opts.engine.name());
        let picture = crate::svg::worst_line_svg(points, &r.certificate, &title);
        std::fs::write(path, picture)
            .map_err(|e| Failure::BadInput(format!("{}: cannot write: {e}", path.display())))?;
    }
    if opts.json {
        let mut json = EdgeJson::new(opts.engine.name(), &r, Some(seconds));
        if opts.engine == Engine::Float {
            json.stats = None;
        }
        let mut s =
            serde_json::to_string_pretty(&json).expect("serialising plain data cannot fail");
        s.push('\n');
        return Ok(s);
    }
    let mut s = describe(&r, opts.engine.name(), seconds);
    if opts.engine == Engine::Float {
        s.push_str("  float engine: value and area are its rounded f64 results, not exact; its certificate is unchecked\n");
    }
    Ok(s)
}

/// The human-readable report of a result.
pub fn describe(r: &EdgeDiscrepancy, engine: &str, seconds: f64) -> String {
    let c = &r.certificate;
    let mut s = String::new();
    let [a, b] = c.through;
    let _ = writeln!(s, "edge discrepancy of {} points (engine: {engine})", c.n);
    let _ = writeln!(s, "  D = {}", rational_string(&c.value));
    let _ = writeln!(s, "    ~ {:.12e}", to_f64(&c.value));
    let _ = writeln!(
        s,
        "  worst line: through ({:?}, {:?}) and ({:?}, {:?}) [{}]",
        a.x(),
        a.y(),
        b.x(),
        b.y(),
        c.kind.name()
    );
    let _ = writeln!(
        s,
        "  counted: {} of {} points {} of the direction from the first point to the second, {}",
        c.count,
        c.n,
        c.side.name(),
        if c.counts_on_line {
            "points on the line included"
        } else {
            "points on the line excluded"
        }
    );
    let _ = writeln!(
        s,
        "  area on that side: {} ~ {:.12}",
        rational_string(&c.area),
        to_f64(&c.area)
    );
    let _ = writeln!(
        s,
        "  D = |area - count/n|; check with `edisc verify POINTS CERT.json`"
    );
    let _ = writeln!(
        s,
        "  {} candidate lines, {} exact evaluations, {:.3} s",
        r.stats.candidates, r.stats.exact_evaluations, seconds
    );
    s
}

/// The float engine's line in the form of an exact engine's result: its rounded f64 area and
/// value read as rationals, NOT the exact ones (its certificate is unchecked), and no statistics.
pub fn float_as_result(points: &[Point]) -> Result<EdgeDiscrepancy, EngineError> {
    let f = primal_sweep::float_sweep(points)?;
    Ok(EdgeDiscrepancy {
        certificate: Certificate {
            n: f.n,
            through: f.through,
            side: Side::Left,
            count: f.count,
            counts_on_line: f.counts_on_line,
            area: rational(f.area),
            value: rational(f.value),
            kind: f.kind,
        },
        stats: FilterStats::default(),
    })
}
