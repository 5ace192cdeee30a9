//! `edisc edge`: the exact edge discrepancy of a point set and its certificate.

use super::Failure;
use crate::certjson::{EdgeJson, SearchStatsJson, ShardJson, rational_display, rational_string};
use crate::progress::Progress;
use dual_arrangement::Phase;
use edge_core::{EdgeDiscrepancy, EngineError};
use geom_predicates::Point;
use geom_predicates::exact::to_f64;
use num_rational::BigRational;
use std::fmt::Write as _;
use std::time::Instant;

/// The engines `edisc edge --engine` can run. All but `float` give the same exact rational;
/// `bound` is the default (faster than the sweep on every benchmark pattern from N = 1600 on,
/// `docs/performance.md`, and from about 200 points; below 100 the sweep is up to twice as fast,
/// by under a millisecond), the sweep its cross-check.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Engine {
    /// The O(N^2 log N) radial sweep, O(N) memory: the cross-check of the default.
    Sweep,
    /// The O(N^3) brute force over every candidate line: the reference, slow beyond N ~ 1000.
    Naive,
    /// The O(N^2) dual line arrangement: fast, but O(N^2) memory (refused above --memory-limit).
    Dual,
    /// The radial sweep in plain f64 with no filter: fast and NOT exact; for measuring error.
    Float,
    /// Branch and bound over boxes of lines (the default): exact and output-sensitive (fast on
    /// large N; where pruning fails it gives up for the sweep, at about 1.2 times its time); with --time-limit or --gap
    /// it may stop early with a certified interval.
    Bound,
}

impl Engine {
    /// The engine's name in output.
    pub fn name(self) -> &'static str {
        match self {
            Engine::Sweep => "sweep",
            Engine::Naive => "naive",
            Engine::Dual => "dual",
            Engine::Float => "float",
            Engine::Bound => "bound",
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
    /// The bound engine stops after this many seconds with a certified interval.
    pub time_limit: Option<f64>,
    /// The bound engine stops once its proven interval is at most this wide.
    pub gap: Option<f64>,
    /// The bound engine solves only shard `I` of `K` of the line space.
    pub shard: Option<(usize, usize)>,
    /// A known lower bound of the value that the bound engine prunes with.
    pub lower_bound: Option<BigRational>,
    /// Where the bound engine writes its proof of maximality ([`line_bound::proof`]).
    pub proof: Option<std::path::PathBuf>,
}

/// Parses `I/K` (indices from 0).
pub fn parse_shard(s: &str) -> Result<(usize, usize), String> {
    let (i, k) = s
        .split_once('/')
        .ok_or_else(|| format!("`{s}` is not of the form `I/K`"))?;
    let (i, k) = match (i.trim().parse(), k.trim().parse()) {
        (Ok(i), Ok(k)) => (i, k),
        _ => return Err(format!("`{s}` is not two whole numbers `I/K`")),
    };
    line_bound::shard::shard_cells(i, k).map_err(|e| e.to_string())?;
    Ok((i, k))
}

/// The bound engine's options from the command line's.
pub fn bound_options(opts: &EdgeOptions) -> line_bound::Options {
    line_bound::Options {
        deadline: opts
            .time_limit
            .map(|s| Instant::now() + std::time::Duration::from_secs_f64(s)),
        gap: opts.gap,
        threads: opts.threads,
        lower_bound: opts.lower_bound.clone(),
        proof: opts.proof.is_some(),
        ..line_bound::Options::default()
    }
}

/// Runs the bound engine, over the whole line space or one shard of it.
pub fn run_bound(
    points: &[Point],
    opts: &EdgeOptions,
) -> Result<line_bound::BoundOutcome, EngineError> {
    run_bound_with(points, opts, &bound_options(opts))
}

/// [`run_bound`] with the certified interval shrinking on stderr when progress is on (see
/// [`Progress::interval`]): `D in [lower, upper]`, the gap, the elapsed time, and with
/// `--time-limit` a bar over the budget.
pub fn run_bound_shown(
    points: &[Point],
    opts: &EdgeOptions,
) -> Result<line_bound::BoundOutcome, EngineError> {
    let budget = opts.time_limit.map(std::time::Duration::from_secs_f64);
    let bar = Progress::interval("bound search", budget, opts.progress);
    let o = line_bound::Options {
        progress: bar.interval_callback(),
        ..bound_options(opts)
    };
    let r = run_bound_with(points, opts, &o);
    bar.finish();
    r
}

fn run_bound_with(
    points: &[Point],
    opts: &EdgeOptions,
    o: &line_bound::Options,
) -> Result<line_bound::BoundOutcome, EngineError> {
    match opts.shard {
        None => line_bound::bound_with(points, o),
        Some((i, k)) => line_bound::bound_shard(points, i, k, o).map_err(|e| match e {
            line_bound::ShardOrEngineError::Engine(e) => e,
            line_bound::ShardOrEngineError::Shard(e) => {
                panic!("bug: shard checked when parsed: {e}")
            }
        }),
    }
}

/// Checks the values of the bound engine's flags (which engines a flag applies to is
/// checked earlier, by [`super::flags::refuse_inapplicable`]).
fn check_flags(opts: &EdgeOptions) -> Result<(), Failure> {
    if let Some(lb) = &opts.lower_bound {
        use num_traits::{One, Zero};
        if *lb < BigRational::zero() || *lb > BigRational::one() {
            return Err(Failure::BadInput(format!(
                "--lower-bound: {} is outside [0, 1]",
                rational_string(lb)
            )));
        }
    }
    if opts.proof.is_some() {
        for (flag, given) in [
            ("--time-limit", opts.time_limit.is_some()),
            ("--gap", opts.gap.is_some()),
            ("--shard", opts.shard.is_some()),
        ] {
            if given {
                return Err(Failure::BadInput(format!(
                    "--proof needs the whole search to finish: it cannot be combined with {flag}"
                )));
            }
        }
    }
    for (name, v) in [("--time-limit", opts.time_limit), ("--gap", opts.gap)] {
        let Some(v) = v else { continue };
        if !(v.is_finite() && v >= 0.0) || (name == "--time-limit" && v > 1e9) {
            return Err(Failure::BadInput(format!(
                "{name}: `{v}` is not a non-negative number of reasonable size"
            )));
        }
    }
    Ok(())
}

/// Runs one exact engine, with progress on stderr when asked (see [`crate::progress`]).
/// [`edge`] runs the float and bound engines apart; they never reach here.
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
            // One bar per phase, each in its own work units (see `dual_arrangement::Phase`).
            let mut bar: Option<(Phase, Progress)> = None;
            let r = dual_arrangement::edge_discrepancy_with_progress(
                points,
                &dual_arrangement::Options {
                    memory_limit: opts.memory_limit,
                },
                |phase, done, total| {
                    if bar.as_ref().map(|(p, _)| *p) != Some(phase) {
                        // Clears the previous phase's bar before the next one is drawn.
                        drop(bar.take());
                        let (label, unit) = match phase {
                            Phase::Build => ("dual arrangement: build", "work units"),
                            Phase::Evaluate => ("dual arrangement: evaluate", "vertices"),
                        };
                        bar = Some((phase, Progress::bar(label, unit, total, show)));
                    }
                    if let Some((_, b)) = &bar {
                        b.set(done);
                    }
                },
            );
            drop(bar);
            r
        }
        Engine::Float => unreachable!("bug: the float engine is run by edge_float"),
        Engine::Bound => unreachable!("bug: the bound engine is run by run_bound_shown"),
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
    check_flags(opts)?;
    let t = Instant::now();
    let (r, outcome) = if opts.engine == Engine::Bound {
        let o = run_bound_shown(points, opts)
            .map_err(|e| Failure::BadInput(dual_arrangement::describe_error(&e)))?;
        (o.result.clone(), Some(o))
    } else {
        let r = run_engine(points, opts)
            .map_err(|e| Failure::BadInput(dual_arrangement::describe_error(&e)))?;
        (r, None)
    };
    let seconds = t.elapsed().as_secs_f64();
    // A whole run whose value missed the given lower bound: the bound was wrong.
    let missed = outcome
        .as_ref()
        .filter(|o| o.below_lower_bound && opts.shard.is_none());
    let proof = match (&opts.proof, &outcome) {
        (Some(path), Some(o)) if missed.is_none() => Some(write_proof(path, o)?),
        _ => None,
    };
    if let Some(path) = &opts.svg {
        let title = format!("{} ({} engine)", opts.title, opts.engine.name());
        let picture = crate::svg::worst_line_svg(points, &r.certificate, &title);
        std::fs::write(path, picture)
            .map_err(|e| Failure::BadInput(format!("{}: cannot write: {e}", path.display())))?;
    }
    if opts.json {
        let mut json = EdgeJson::new(opts.engine.name(), &r, Some(seconds));
        if let Some(o) = &outcome {
            add_bound_fields(&mut json, o);
            json.points_hash = Some(line_bound::shard::points_hash(points));
            json.shard = opts.shard.map(|(index, count)| ShardJson {
                index,
                count,
                lower_bound: opts.lower_bound.as_ref().map(rational_string),
            });
        }
        json.proof = proof;
        return refuted_if(missed, opts, pretty(&json));
    }
    let mut s = describe(&r, opts.engine.name(), seconds);
    if let Some(o) = &outcome {
        if o.upper.is_some() {
            // Not the exact value: the line found proves a lower bound.
            s = s.replacen("\n  D = ", "\n  D >= ", 1);
        }
        if let Some((i, k)) = opts.shard {
            s = s.replacen(
                "\n  D ",
                &format!("\n  shard {i} of {k}: the maximum over its part of the line space\n  D "),
                1,
            );
        }
        s.push_str(&describe_bound(o));
    }
    if let Some(p) = &proof {
        let _ = writeln!(
            s,
            "  proof of maximality: {} ({} bytes, {} cells, written in {:.3} s); replay it with \
             `edisc verify POINTS CERT.json --proof {}`",
            p.file, p.bytes, p.cells, p.write_seconds, p.file
        );
    }
    refuted_if(missed, opts, s)
}

/// The output as it is, or with the exit status of a `--lower-bound` above `D`
/// ([`Failure::Refuted`]) when the whole run's value missed it.
fn refuted_if(
    missed: Option<&line_bound::BoundOutcome>,
    opts: &EdgeOptions,
    output: String,
) -> Result<String, Failure> {
    let (Some(o), Some(t)) = (missed, &opts.lower_bound) else {
        return Ok(output);
    };
    let upper = o.upper.as_ref().map_or_else(String::new, rational_string);
    let mut message = format!(
        "--lower-bound {} is above the edge discrepancy: no line reaches it, so D < {} \
         (proven D in [{}, {upper}]); rerun without it for the exact value",
        rational_string(t),
        rational_string(t),
        rational_string(&o.result.certificate.value),
    );
    if opts.proof.is_some() {
        message.push_str("; no proof was written");
    }
    Err(Failure::Refuted { output, message })
}

/// Writes the search tree of a finished bound run to `path`.
fn write_proof(
    path: &std::path::Path,
    o: &line_bound::BoundOutcome,
) -> Result<crate::certjson::ProofJson, Failure> {
    let t = Instant::now();
    let proof = o.proof.as_ref().ok_or_else(|| {
        Failure::BadInput("bug: a finished search over both roots has a proof".into())
    })?;
    let bytes = proof.to_bytes();
    std::fs::write(path, &bytes).map_err(|e| {
        Failure::BadInput(format!("{}: cannot write the proof: {e}", path.display()))
    })?;
    Ok(crate::certjson::ProofJson {
        file: path.display().to_string(),
        bytes: bytes.len() as u64,
        cells: proof.cells() as u64,
        write_seconds: t.elapsed().as_secs_f64(),
    })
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
    let bar = Progress::bar("float sweep", "pivots", 0, opts.progress);
    let f = primal_sweep::float_sweep_with_progress(points, |done, total| {
        bar.set_length(total);
        bar.set(done);
    })
    .map_err(|e| Failure::BadInput(e.to_string()));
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
         and the line is no certificate; leave out --engine float for the exact value"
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

/// The bound engine's interval and work counters in the JSON.
pub fn add_bound_fields(json: &mut EdgeJson, o: &line_bound::BoundOutcome) {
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
    });
}

/// The bound engine's interval (when it stopped early) and work, as text.
pub fn describe_bound(o: &line_bound::BoundOutcome) -> String {
    let mut s = String::new();
    let s_ = o.stats;
    if let Some(up) = &o.upper {
        let lo = &o.result.certificate.value;
        let why = if o.below_lower_bound {
            "below --lower-bound"
        } else {
            "stopped early"
        };
        let _ = writeln!(
            s,
            "  {why}: D in [{}, {}] ~ [{:.12e}, {:.12e}]",
            rational_string(lo),
            rational_string(up),
            to_f64(lo),
            to_f64(up)
        );
        let _ = writeln!(
            s,
            "    (the worst line found proves the lower end; the search's bound over the lines \
             it did not evaluate the upper)"
        );
    } else {
        let _ = writeln!(
            s,
            "  exact: the search visited every part of the line space"
        );
    }
    let _ = writeln!(
        s,
        "  search: {} cells, {} point classifications, {} leaves, {} leaf lines",
        s_.cells, s_.classifications, s_.leaves, s_.leaf_lines
    );
    s
}
