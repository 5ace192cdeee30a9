//! `edisc edge`: the exact edge discrepancy of a point set and its certificate.

use super::Failure;
use crate::certjson::{EdgeJson, rational_display};
use crate::progress::Progress;
use edge_core::{EdgeDiscrepancy, EngineError};
use geom_predicates::Point;
use geom_predicates::exact::to_f64;
use std::fmt::Write as _;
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
    /// The dual engine's memory limit in bytes (`None`: the dual engine's default).
    pub memory_limit: Option<u64>,
    /// Worker threads of the sweep (the result does not depend on it).
    pub threads: usize,
}

/// Runs one exact engine, with progress on stderr when asked (see [`crate::progress`]).
/// [`edge`] runs the float engine apart; it never reaches here.
fn run_engine(points: &[Point], opts: &EdgeOptions) -> Result<EdgeDiscrepancy, EngineError> {
    let show = opts.progress;
    match opts.engine {
        Engine::Naive => {
            let bar = Progress::bar("naive", "candidate lines", 0, show);
            let r = primal_sweep::naive_with_progress(points, |done, total| {
                bar.set_length(total);
                bar.set(done);
            });
            bar.finish();
            r
        }
        Engine::Dual => {
            let bar = Progress::spinner("dual arrangement", show);
            let r = dual_arrangement::edge_discrepancy_with(
                points,
                &dual_arrangement::Options {
                    memory_limit: opts.memory_limit,
                },
            );
            bar.finish();
            r
        }
        Engine::Float => unreachable!("bug: the float engine is run by edge_float"),
        Engine::Sweep => {
            let bar = Progress::bar("sweep", "pivots", 0, show);
            let r = primal_sweep::sweep_threads(points, opts.threads, |done, total| {
                bar.set_length(total as u64);
                bar.set(done as u64);
            });
            bar.finish();
            r
        }
    }
}

/// Computes and formats the edge discrepancy (the exact engines), or the float engine's
/// inexact value.
pub fn edge(points: &[Point], opts: &EdgeOptions) -> Result<String, Failure> {
    if opts.progress
        && let Some(w) = super::estimate::warning(opts.engine, points.len(), opts.threads)
    {
        super::flags::note(&w);
    }
    if opts.engine == Engine::Float {
        return edge_float(points, opts);
    }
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
        let json = EdgeJson::new(opts.engine.name(), &r, Some(seconds));
        return Ok(pretty(&json));
    }
    Ok(describe(&r, opts.engine.name(), seconds))
}

fn pretty(json: &EdgeJson) -> String {
    let mut s = serde_json::to_string_pretty(json).expect("serialising plain data cannot fail");
    s.push('\n');
    s
}

/// The float engine: its f64 value and the line it found, labelled as neither exact nor a
/// certificate.
fn edge_float(points: &[Point], opts: &EdgeOptions) -> Result<String, Failure> {
    let t = Instant::now();
    let bar = Progress::spinner("float sweep", opts.progress);
    let f = primal_sweep::float_sweep(points).map_err(|e| Failure::BadInput(e.to_string()));
    bar.finish();
    let f = f?;
    let seconds = t.elapsed().as_secs_f64();
    if opts.json {
        return Ok(pretty(&EdgeJson::inexact(
            opts.engine.name(),
            &f,
            Some(seconds),
        )));
    }
    let mut s = String::new();
    let [a, b] = f.through;
    let _ = writeln!(
        s,
        "edge discrepancy of {} (engine: float, NOT exact)",
        super::plural(f.n, "point")
    );
    let _ = writeln!(s, "  D ~ {:.12e} (the float engine's f64 value)", f.value);
    let _ = writeln!(
        s,
        "  line found: through ({:?}, {:?}) and ({:?}, {:?}) [{}]",
        a.x(),
        a.y(),
        b.x(),
        b.y(),
        f.kind.name()
    );
    let _ = writeln!(
        s,
        "  its count: {} of {} left of the direction from the first point to the second, {}; \
         its area {:.12}",
        f.count,
        super::plural(f.n, "point"),
        if f.counts_on_line {
            "points on the line included"
        } else {
            "points on the line excluded"
        },
        f.area
    );
    let _ = writeln!(
        s,
        "  float engine: the value, count and area are its rounded f64 results, not exact, \
         and the line is no certificate; use --engine sweep for the exact value"
    );
    let _ = writeln!(s, "  {seconds:.3} s");
    Ok(s)
}

/// The human-readable report of a result.
pub fn describe(r: &EdgeDiscrepancy, engine: &str, seconds: f64) -> String {
    let c = &r.certificate;
    let mut s = String::new();
    let [a, b] = c.through;
    let _ = writeln!(
        s,
        "edge discrepancy of {} (engine: {engine})",
        super::plural(c.n, "point")
    );
    let _ = writeln!(s, "  D = {}", rational_display(&c.value));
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
        "  counted: {} of {} {} of the direction from the first point to the second, {}",
        c.count,
        super::plural(c.n, "point"),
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
        rational_display(&c.area),
        to_f64(&c.area)
    );
    let _ = writeln!(
        s,
        "  D = |area - count/n|; `edisc verify POINTS CERT.json` re-checks that this line has \
         this value (so D is at least it)"
    );
    let _ = writeln!(
        s,
        "  {} candidate lines, {} exact evaluations, {:.3} s",
        r.stats.candidates, r.stats.exact_evaluations, seconds
    );
    s
}
