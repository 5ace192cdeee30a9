//! `edisc edge`: the arguments, mapped onto [`edisc::EdgeOptions`]; the run; the report
//! rendered as text or JSON.

use super::Failure;
use crate::progress::RunDisplay;
use edisc::certjson::{rational_display, rational_string};
use edisc::edge::Outcome;
use edisc::{EdgeOptions, EdgeReport, Engine, Hooks, RmsOptions};
use geom_predicates::exact::to_f64;
use num_rational::BigRational;
use std::fmt::Write as _;
use std::path::PathBuf;
use std::time::Duration;

/// An engine as `--engine` takes it: the run layer's names, `auto` included.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct EngineArg(pub Option<Engine>);

impl clap::ValueEnum for EngineArg {
    fn value_variants<'a>() -> &'a [Self] {
        const ALL: [EngineArg; 6] = [
            EngineArg(Some(Engine::Bound)),
            EngineArg(None),
            EngineArg(Some(Engine::Sweep)),
            EngineArg(Some(Engine::Naive)),
            EngineArg(Some(Engine::Dual)),
            EngineArg(Some(Engine::Float)),
        ];
        &ALL
    }

    fn to_possible_value(&self) -> Option<clap::builder::PossibleValue> {
        Some(match self.0 {
            Some(e) => clap::builder::PossibleValue::new(e.name()).help(e.summary()),
            None => clap::builder::PossibleValue::new("auto").help("The default engine (bound)."),
        })
    }
}

/// The arguments of `edisc edge`.
#[derive(clap::Args, Debug)]
pub struct EdgeArgs {
    /// The point file (text, or a NumPy .npy array of shape (n, 2)), or `-` for standard
    /// input; omit for the built-in default pattern.
    file: Option<PathBuf>,
    /// The engine: all but `float` compute the same exact value; `bound` (the default) is
    /// the fastest from a few hundred points on, the sweep its cross-check.
    #[arg(long, value_enum, default_value_t = EngineArg(Some(Engine::Bound)))]
    engine: EngineArg,
    /// Print one JSON object (value, certificate, statistics) instead of text.
    #[arg(long)]
    json: bool,
    /// No progress display on stderr.
    #[arg(long, short)]
    quiet: bool,
    /// Also draw the points and the worst line on top of them (counted side shaded) into this
    /// SVG file; above 20,000 points the points are drawn as a density image.
    #[arg(long, value_name = "OUT.svg")]
    svg: Option<PathBuf>,
    /// Memory limit of the dual engine in MiB (default: half of the machine's memory or
    /// of the cgroup's `memory.max`, whichever is less). The dual arrangement's 32-bit
    /// handles cap it at 65535 MiB whatever the limit. Refused with other engines.
    #[arg(long, value_name = "MIB")]
    memory_limit: Option<u64>,
    /// Threads of the sweep and bound engines (default or 0: all cores; more than the cores
    /// is capped, with a note); the answer and the certificate do not depend on it. Refused
    /// with other engines, which run on one thread.
    #[arg(long)]
    threads: Option<usize>,
    /// Bound engine: stop after SECONDS with a certified interval `D in [lower, upper]`
    /// (JSON `"exact": false`, `"lower"`, `"upper"`) unless the search finishes first.
    #[arg(long, value_name = "SECONDS", allow_negative_numbers = true)]
    time_limit: Option<f64>,
    /// Bound engine: stop once the proven interval is at most G wide, or (`P%`) at most P
    /// percent of its lower end.
    #[arg(long, value_name = "G|P%", allow_negative_numbers = true,
          value_parser = |s: &str| edisc::edge::Gap::parse(s).map_err(|e| e.to_string()))]
    gap: Option<edisc::edge::Gap>,
    /// Bound engine: solve only part I of K of the line space (I from 0 to K-1, K at most
    /// 65536): the K shards share one plan of tasks (8 per shard, at least 1024), dealt by
    /// their cost estimates; combine the K results with `edisc merge`.
    #[arg(long, value_name = "I/K", value_parser = super::flags::parse_shard)]
    shard: Option<(usize, usize)>,
    /// Bound engine: a known lower bound p/q of the edge discrepancy (for example from a
    /// faster run) to prune with. If D >= p/q the result is D exactly; if not, the run
    /// says so: `"exact": false`, `"below_lower_bound": true`, the best line found as
    /// `lower`, a proven `upper` below p/q, a note on stderr and exit code 3. A shard whose
    /// part stays below the bound exits 0 (another part may reach it); `edisc merge`
    /// refuses a bound above the merged value.
    #[arg(long, value_name = "p/q", value_parser = super::flags::parse_lower_bound)]
    lower_bound: Option<BigRational>,
    /// Bound engine: write the search tree to OUT as a proof that no line is worse than
    /// the certificate's (a few bits per cell); `edisc verify POINTS CERT --proof OUT`
    /// replays it. Needs the whole search to finish (no --time-limit, --gap, --shard).
    #[arg(long, value_name = "OUT")]
    proof: Option<PathBuf>,
    /// Bound engine: run by tasks, writing each finished task's result into DIR as it
    /// finishes (write, then rename). Started again with the same DIR, a killed or stopped
    /// run runs only the tasks not yet recorded and gives the same exact value and
    /// certificate; a DIR written for other points or options is refused.
    #[arg(long, value_name = "DIR")]
    checkpoint: Option<PathBuf>,
    /// Bound engine: run by about N tasks (default with --checkpoint: 1024); the answer does
    /// not depend on N.
    #[arg(long, value_name = "N")]
    tasks: Option<usize>,
    /// Also estimate the RMS error over random lines crossing the square (seeded Monte
    /// Carlo with a 95% confidence interval).
    #[arg(long)]
    rms: bool,
    /// With --rms: random lines to sample [default: 100000].
    #[arg(long, value_name = "LINES")]
    rms_lines: Option<u64>,
    /// With --rms: the seed of the random lines [default: 1].
    #[arg(long)]
    rms_seed: Option<u64>,
}

impl EdgeArgs {
    /// The run layer's options for these arguments.
    ///
    /// # Errors
    /// `--rms-lines` or `--rms-seed` without `--rms`.
    pub fn options(&self) -> Result<EdgeOptions, edisc::OptionError> {
        Ok(EdgeOptions {
            engine: self.engine.0,
            threads: self.threads,
            memory_limit_mib: self.memory_limit,
            time_limit: self.time_limit,
            gap: self.gap,
            shard: self.shard,
            lower_bound: self.lower_bound.clone(),
            proof: self.proof.clone(),
            svg: self.svg.clone(),
            rms: RmsOptions::from_arguments(self.rms, self.rms_lines, self.rms_seed)?,
            checkpoint: self.checkpoint.clone(),
            tasks: self.tasks,
        })
    }
}

/// Runs `edisc edge`: its output, or the failure (with the output, for a refuted
/// `--lower-bound`).
pub fn run(args: &EdgeArgs) -> Result<String, Failure> {
    let opts = args.options()?;
    // Options are checked before the points are read, so a refused option is said first.
    opts.validate(0)?;
    let points = super::points_or_default(args.file.as_deref())?;
    let display = RunDisplay::new(
        opts.engine(),
        opts.time_limit.map(Duration::from_secs_f64),
        !args.quiet,
    );
    let all_notes = super::flags::note_hook();
    let quiet = args.quiet;
    let hooks = Hooks {
        progress: display.hook(),
        // Adjustments are always said; the estimate of a long run (a note about the engine)
        // goes with the progress display.
        notes: Some(std::sync::Arc::new(move |n: &edisc::Note| {
            if !(quiet && n.option == edisc::Opt::Engine) {
                all_notes(n);
            }
        })),
        stop: None,
    };
    let report = edisc::edge(&points, &opts, &hooks);
    display.finish();
    let report = report?;
    if let (Some(path), Some(r)) = (&args.svg, report.result()) {
        let title = format!(
            "{} ({} engine)",
            edisc::input::input_title(args.file.as_deref()),
            report.engine.name()
        );
        let picture = crate::svg::worst_line_svg(&points, &r.certificate, &title);
        super::write_file(path, &picture)?;
    }
    let output = if args.json {
        report.json_text()
    } else {
        let mut t = text(&report);
        if args.file.is_none() {
            let at = t.find('\n').map_or(t.len(), |i| i + 1);
            t.insert_str(
                at,
                "  points: the built-in default, the 256-point Zaremba pattern (give a FILE for yours)\n",
            );
        }
        if report.result().is_some() {
            let proof = report.proof.as_ref().map(|p| p.file.as_str());
            t.push_str(&verify_hint(args.file.as_deref(), proof));
        }
        t
    };
    match report.refutation() {
        None => Ok(output),
        Some(note) => {
            let mut message = note.to_string();
            if opts.proof.is_some() {
                message.push_str("; no proof was written");
            }
            Err(Failure::Refuted { output, message })
        }
    }
}

/// How to re-check this run's line, with the files that run used: the commands that write the
/// certificate and verify it (and the points first, for the built-in default or standard input).
fn verify_hint(file: Option<&std::path::Path>, proof: Option<&str>) -> String {
    let (points, first) = match file {
        Some(f) if f.as_os_str() != "-" => (f.display().to_string(), String::new()),
        Some(_) => (
            "points.txt".to_string(),
            "save the points as points.txt, ".to_string(),
        ),
        None => (
            "points.txt".to_string(),
            "`edisc gen zaremba -n 256 > points.txt`, ".to_string(),
        ),
    };
    let (replay, claim) = match proof {
        Some(p) => (
            format!(" --proof {p}"),
            "this line has this value and that no line is worse (so D is this value)",
        ),
        None => (
            String::new(),
            "this line has this value (so D is at least it)",
        ),
    };
    format!(
        "  re-check: {first}`edisc edge {points} --json > cert.json` (this line), then `edisc \
         verify {points} cert.json{replay}` re-checks that {claim}\n"
    )
}

/// The human-readable report.
pub fn text(report: &EdgeReport) -> String {
    let mut s = match (&report.outcome, report.result()) {
        (Outcome::Float(f), _) => float_text(f, report.seconds),
        (_, Some(r)) => exact_text(report, r),
        (_, None) => String::new(),
    };
    if let Some(o) = report.bound() {
        s.push_str(&bound_text(o));
    }
    if let Some(p) = &report.proof {
        let _ = writeln!(
            s,
            "  proof of maximality: {} ({} bytes, {} cells, written in {:.3} s); the re-check \
             below replays it",
            p.file, p.bytes, p.cells, p.write_seconds
        );
    }
    if let Some((r, o)) = &report.rms {
        let _ = writeln!(
            s,
            "  RMS error over random lines crossing the square: {:.6e} (95% CI {:.6e} .. {:.6e}; \
             Monte Carlo, {} lines, seed {})",
            r.rms, r.low, r.high, r.lines, o.seed
        );
    }
    s
}

/// An exact engine's value and certificate (the lower end, for an interval).
fn exact_text(report: &EdgeReport, r: &edge_core::EdgeDiscrepancy) -> String {
    let c = &r.certificate;
    let mut s = String::new();
    let [a, b] = c.through;
    let _ = writeln!(
        s,
        "edge discrepancy of {} (engine: {})",
        edisc::plural(c.n, "point"),
        report.engine.name()
    );
    if let Some((i, k)) = report.shard {
        let _ = writeln!(
            s,
            "  shard {i} of {k}: the maximum over its part of the line space"
        );
    }
    // Not the exact value: the line found proves a lower bound.
    let relation = if report.is_exact() { "=" } else { ">=" };
    let _ = writeln!(s, "  D {relation} {}", rational_display(&c.value));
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
        edisc::plural(c.n, "point"),
        c.side.name(),
        on_line(c.counts_on_line)
    );
    let _ = writeln!(
        s,
        "  area on that side: {} ~ {:.12}",
        rational_display(&c.area),
        to_f64(&c.area)
    );
    let formula = if report.is_exact() {
        "D = |area - count/n|"
    } else {
        "this line's value, the lower end, is |area - count/n|"
    };
    let _ = writeln!(s, "  {formula}");
    let _ = writeln!(
        s,
        "  {} candidate lines, {} exact evaluations, {:.3} s",
        r.stats.candidates, r.stats.exact_evaluations, report.seconds
    );
    s
}

fn on_line(counts_on_line: bool) -> &'static str {
    if counts_on_line {
        "points on the line included"
    } else {
        "points on the line excluded"
    }
}

/// The float engine: its f64 value and the line it found, labelled as neither exact nor a
/// certificate.
fn float_text(f: &primal_sweep::FloatLine, seconds: f64) -> String {
    let mut s = String::new();
    let [a, b] = f.through;
    let points = edisc::plural(f.n, "point");
    let _ = writeln!(s, "edge discrepancy of {points} (engine: float, NOT exact)");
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
        "  its count: {} of {points} left of the direction from the first point to the second, \
         {}; its area {:.12}",
        f.count,
        on_line(f.counts_on_line),
        f.area
    );
    let _ = writeln!(
        s,
        "  float engine: the value, count and area are its rounded f64 results, not exact, \
         and the line is no certificate; leave out --engine float for the exact value"
    );
    let _ = writeln!(s, "  {seconds:.3} s");
    s
}

/// The bound engine's interval (when it stopped early) and work, as text.
fn bound_text(o: &line_bound::BoundOutcome) -> String {
    let mut s = String::new();
    let st = o.stats;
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
        st.cells, st.classifications, st.leaves, st.leaf_lines
    );
    s
}
