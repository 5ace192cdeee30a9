//! The options of an edge-discrepancy run, and [`EdgeOptions::validate`]: the one place where
//! each rule about them lives (which engines an option applies to, which options exclude each
//! other, the range of each value), for the command line and Python alike.

use crate::engine::Engine;
use crate::error::{Note, Opt, OptionError, Value, number, text};
use num_rational::BigRational;
use num_traits::{One, Zero};
use std::path::PathBuf;
use std::time::Duration;

/// The Monte Carlo RMS error over random lines, asked for beside the exact value.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct RmsOptions {
    /// Random lines to sample (at least 2).
    pub lines: u64,
    /// The seed of the random lines.
    pub seed: u64,
}

impl RmsOptions {
    /// The estimate asked for by a front end's three arguments: `rms` on, with the lines and
    /// seed given or their defaults. A count or seed given without `rms` is refused, not
    /// ignored.
    ///
    /// # Errors
    /// [`OptionError`] for `lines` or `seed` without `rms`.
    pub fn from_arguments(
        rms: bool,
        lines: Option<u64>,
        seed: Option<u64>,
    ) -> Result<Option<RmsOptions>, OptionError> {
        if !rms {
            for (opt, given) in [
                (Opt::RmsLines, lines.is_some()),
                (Opt::RmsSeed, seed.is_some()),
            ] {
                if given {
                    return Err(OptionError::about(opt)
                        .name(opt)
                        .text(" applies only with ")
                        .name(Opt::Rms));
                }
            }
            return Ok(None);
        }
        let d = RmsOptions::default();
        Ok(Some(RmsOptions {
            lines: lines.unwrap_or(d.lines),
            seed: seed.unwrap_or(d.seed),
        }))
    }
}

impl Default for RmsOptions {
    fn default() -> Self {
        RmsOptions {
            lines: 100_000,
            seed: 1,
        }
    }
}

/// How close the bound engine's interval must get before it stops.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Gap {
    /// At most this wide.
    Absolute(f64),
    /// At most this fraction of its lower end wide (`0.01`: 1%).
    Relative(f64),
}

impl Gap {
    /// `G` (absolute) or `P%` (relative to the lower end), as both front ends take it.
    ///
    /// ```
    /// use edisc::edge::Gap;
    /// assert_eq!(Gap::parse("0.01").unwrap(), Gap::Absolute(0.01));
    /// assert_eq!(Gap::parse("1%").unwrap(), Gap::Relative(0.01));
    /// assert!(Gap::parse("1 percent").is_err());
    /// ```
    ///
    /// # Errors
    /// A text that is neither form.
    pub fn parse(s: &str) -> Result<Gap, OptionError> {
        let t = s.trim();
        let parsed = match t.strip_suffix('%') {
            Some(p) => p.trim().parse::<f64>().map(|p| Gap::Relative(p / 100.0)),
            None => t.parse::<f64>().map(Gap::Absolute),
        };
        parsed.map_err(|_| {
            OptionError::about(Opt::Gap)
                .given(Opt::Gap, text(t))
                .text(" is neither a width G nor a percentage P% of the lower end")
        })
    }

    /// The gap as given: `0.5` or `1%`.
    pub fn shown(self) -> Value {
        match self {
            Gap::Absolute(g) => number(g),
            Gap::Relative(r) => Value::Number(format!("{}%", r * 100.0)),
        }
    }

    fn value(self) -> f64 {
        match self {
            Gap::Absolute(g) | Gap::Relative(g) => g,
        }
    }
}

/// What to compute for one point set. `Default` is the bound engine on every core, exact.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct EdgeOptions {
    /// The engine ([`Engine::DEFAULT`] when not chosen).
    pub engine: Option<Engine>,
    /// Threads of the sweep and bound engines (absent or 0: all cores;
    /// [`crate::threads::resolve`]).
    pub threads: Option<usize>,
    /// The dual engine's memory limit in MiB (absent: its default, half the machine's memory).
    pub memory_limit_mib: Option<u64>,
    /// Bound engine: stop after this many seconds with a certified interval.
    pub time_limit: Option<f64>,
    /// Bound engine: stop once the proven interval is at most this wide.
    pub gap: Option<Gap>,
    /// Bound engine: solve only part `I` of `K` of the line space (`(I, K)`).
    pub shard: Option<(usize, usize)>,
    /// Bound engine: a known lower bound of the value to prune with.
    pub lower_bound: Option<BigRational>,
    /// Bound engine: write the search tree here as a proof of maximality.
    pub proof: Option<PathBuf>,
    /// Draw the points and the worst line here (drawn by the front end; refused for the float
    /// engine, which has no certificate).
    pub svg: Option<PathBuf>,
    /// Also estimate the RMS error over random lines.
    pub rms: Option<RmsOptions>,
    /// Bound engine: run by tasks, recording each finished task in this directory, and
    /// resume from the tasks already there (`crate::tasks`).
    pub checkpoint: Option<PathBuf>,
    /// Bound engine: run by about this many tasks (`line_bound::tasks`); the default with a
    /// checkpoint is `line_bound::tasks::DEFAULT_TASKS`.
    pub tasks: Option<usize>,
}

/// Options checked and resolved: what the engines take.
#[derive(Clone, Debug)]
pub struct Plan {
    /// The engine.
    pub engine: Engine,
    /// Worker threads (at least 1).
    pub threads: usize,
    /// The dual engine's memory limit in bytes.
    pub memory_limit: Option<u64>,
    /// The bound engine's time budget.
    pub time_limit: Option<Duration>,
    /// The bound engine's classification kernel, as the environment variable `EDISC_SIMD`
    /// asks (`auto`, the default: the widest the CPU has).
    pub kernel: line_bound::classify::Kernel,
    /// What was adjusted, or is worth knowing before the run (front ends show these first).
    pub notes: Vec<Note>,
}

impl EdgeOptions {
    /// Whether the run goes by tasks (`crate::tasks`): a checkpoint or a task count given.
    pub fn by_tasks(&self) -> bool {
        self.checkpoint.is_some() || self.tasks.is_some()
    }

    /// The task count of a run by tasks.
    pub fn task_count(&self) -> usize {
        self.tasks.unwrap_or(line_bound::tasks::DEFAULT_TASKS)
    }

    fn check_tasks(&self) -> Result<(), OptionError> {
        if let Some(k) = self.tasks
            && !(1..=line_bound::tasks::MAX_TASKS).contains(&k)
        {
            return Err(OptionError::about(Opt::Tasks)
                .given(Opt::Tasks, number(k))
                .text(format!(
                    " is not a task count between 1 and {}",
                    line_bound::tasks::MAX_TASKS
                )));
        }
        if self.by_tasks()
            && let Some((i, k)) = self.shard
        {
            let opt = if self.checkpoint.is_some() {
                Opt::Checkpoint
            } else {
                Opt::Tasks
            };
            return Err(OptionError::about(opt)
                .name(opt)
                .text(" cannot be combined with ")
                .given(Opt::Shard, shard_value(i, k))
                .text(": a shard is one group of the tasks already"));
        }
        Ok(())
    }
}

/// Which engines each option applies to.
const APPLIES_TO: [(Opt, &[Engine]); 10] = [
    (Opt::MemoryLimit, &[Engine::Dual]),
    (Opt::Threads, &[Engine::Sweep, Engine::Bound]),
    (
        Opt::Svg,
        &[Engine::Sweep, Engine::Naive, Engine::Dual, Engine::Bound],
    ),
    (Opt::TimeLimit, &[Engine::Bound]),
    (Opt::Gap, &[Engine::Bound]),
    (Opt::Proof, &[Engine::Bound]),
    (Opt::Shard, &[Engine::Bound]),
    (Opt::LowerBound, &[Engine::Bound]),
    (Opt::Checkpoint, &[Engine::Bound]),
    (Opt::Tasks, &[Engine::Bound]),
];

/// The longest time limit taken, in seconds (about 30 years).
pub const MAX_TIME_LIMIT: f64 = 1e9;

impl EdgeOptions {
    /// The engine to run.
    pub fn engine(&self) -> Engine {
        self.engine.unwrap_or(Engine::DEFAULT)
    }

    fn given(&self, opt: Opt) -> bool {
        match opt {
            Opt::MemoryLimit => self.memory_limit_mib.is_some(),
            Opt::Threads => self.threads.is_some(),
            Opt::Svg => self.svg.is_some(),
            Opt::TimeLimit => self.time_limit.is_some(),
            Opt::Gap => self.gap.is_some(),
            Opt::Proof => self.proof.is_some(),
            Opt::Shard => self.shard.is_some(),
            Opt::LowerBound => self.lower_bound.is_some(),
            Opt::Checkpoint => self.checkpoint.is_some(),
            Opt::Tasks => self.tasks.is_some(),
            _ => false,
        }
    }

    /// Checks every rule and resolves the options for a run on `n` points.
    ///
    /// ```
    /// use edisc::{EdgeOptions, Engine};
    /// let opts = EdgeOptions { engine: Some(Engine::Naive), threads: Some(2), ..EdgeOptions::default() };
    /// let err = opts.validate(10).unwrap_err();
    /// assert_eq!(
    ///     err.to_string(),
    ///     "--threads applies only to the sweep and bound engines, not to --engine naive"
    /// );
    /// assert_eq!(
    ///     err.render(edisc::Front::Python),
    ///     "threads applies only to the sweep and bound engines, not to engine='naive'"
    /// );
    /// ```
    ///
    /// # Errors
    /// The first rule broken, as an [`OptionError`].
    pub fn validate(&self, n: usize) -> Result<Plan, OptionError> {
        let engine = self.engine();
        refuse_inapplicable(engine, |o| self.given(o))?;
        let mut notes = Vec::new();
        let memory_limit = match self.memory_limit_mib {
            None => None,
            Some(mib) => {
                let (bytes, note) = memory_limit_bytes(mib)?;
                notes.extend(note);
                Some(bytes)
            }
        };
        let (threads, note) = crate::threads::resolve(self.threads);
        notes.extend(note);
        if let Some(lb) = &self.lower_bound
            && (*lb < BigRational::zero() || *lb > BigRational::one())
        {
            return Err(OptionError::about(Opt::LowerBound)
                .name(Opt::LowerBound)
                .text(format!(
                    ": {} is outside [0, 1]",
                    crate::certjson::rational_string(lb)
                )));
        }
        if let Some(path) = &self.proof {
            let excluded = [
                (Opt::TimeLimit, self.time_limit.map(number)),
                (Opt::Gap, self.gap.map(Gap::shown)),
                (Opt::Shard, self.shard.map(|(i, k)| shard_value(i, k))),
            ];
            if let Some((opt, Some(v))) = excluded.into_iter().find(|(_, v)| v.is_some()) {
                return Err(OptionError::about(Opt::Proof)
                    .given(Opt::Proof, text(path.display()))
                    .text(" needs the whole search to finish: it cannot be combined with ")
                    .given(opt, v));
            }
        }
        let numbers = [
            (Opt::TimeLimit, self.time_limit.map(|t| (t, number(t)))),
            (Opt::Gap, self.gap.map(|g| (g.value(), g.shown()))),
        ];
        for (opt, v) in numbers {
            let Some((v, shown)) = v else { continue };
            if !(v.is_finite() && v >= 0.0) || (opt == Opt::TimeLimit && v > MAX_TIME_LIMIT) {
                return Err(OptionError::about(opt)
                    .given(opt, shown)
                    .text(" is not a non-negative number of reasonable size"));
            }
        }
        if let Some((i, k)) = self.shard {
            line_bound::shard::check(i, k).map_err(|e| {
                OptionError::about(Opt::Shard)
                    .given(Opt::Shard, shard_value(i, k))
                    .text(format!(": {e}"))
            })?;
        }
        self.check_tasks()?;
        if let Some(r) = &self.rms
            && r.lines < 2
        {
            return Err(OptionError::about(Opt::RmsLines)
                .name(Opt::RmsLines)
                .text(" must be at least 2"));
        }
        notes.extend(crate::estimate::warning(engine, n, threads));
        let kernel = line_bound::classify::Kernel::from_env()
            .map_err(|e| OptionError::about(Opt::Simd).text(e.to_string()))?;
        Ok(Plan {
            engine,
            threads,
            memory_limit,
            time_limit: self.time_limit.map(Duration::from_secs_f64),
            kernel,
            notes,
        })
    }
}

/// A shard `I/K` as an option value.
fn shard_value(i: usize, k: usize) -> Value {
    Value::Number(format!("{i}/{k}"))
}

/// Refuses each given option that does not apply to `engine`, naming the engines it applies
/// to.
fn refuse_inapplicable(engine: Engine, given: impl Fn(Opt) -> bool) -> Result<(), OptionError> {
    for (opt, engines) in APPLIES_TO {
        if given(opt) && !engines.contains(&engine) {
            let names: Vec<&str> = engines.iter().map(|e| e.name()).collect();
            let which = match names.as_slice() {
                [one] => format!("the {one} engine"),
                [rest @ .., last] => format!("the {} and {last} engines", rest.join(", ")),
                [] => "no engine".to_string(),
            };
            return Err(OptionError::about(opt)
                .name(opt)
                .text(format!(" applies only to {which}, not to "))
                .given(Opt::Engine, text(engine.name())));
        }
    }
    Ok(())
}

/// A memory limit in MiB to bytes. Refuses 0 and values whose byte count overflows `u64`;
/// notes when the limit is above what the dual arrangement's 32-bit handles can address
/// ([`dual_arrangement::ADDRESSABLE_BYTES`]), which caps it whatever the limit.
fn memory_limit_bytes(mib: u64) -> Result<(u64, Option<Note>), OptionError> {
    if mib == 0 {
        return Err(OptionError::about(Opt::MemoryLimit)
            .name(Opt::MemoryLimit)
            .text(" must be at least 1 (MiB)"));
    }
    let bytes = mib.checked_mul(1 << 20).ok_or_else(|| {
        OptionError::about(Opt::MemoryLimit)
            .given(Opt::MemoryLimit, number(mib))
            .text(format!(
                " MiB is more bytes than a 64-bit count holds (at most {} MiB)",
                u64::MAX >> 20
            ))
    })?;
    let note = (bytes > dual_arrangement::ADDRESSABLE_BYTES).then(|| {
        Note::about(Opt::MemoryLimit)
            .given(Opt::MemoryLimit, number(mib))
            .text(format!(
                " MiB: the dual arrangement's 32-bit handles address at most {} MiB, so that \
                 is its effective limit",
                dual_arrangement::ADDRESSABLE_BYTES >> 20
            ))
    });
    Ok((bytes, note))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn memory_limits_do_not_wrap() {
        assert_eq!(memory_limit_bytes(1).unwrap().0, 1 << 20);
        // 2^44 MiB is 2^64 bytes: it used to wrap to 0.
        let err = memory_limit_bytes(1 << 44).unwrap_err().to_string();
        assert!(err.contains("at most 17592186044415 MiB"), "{err}");
        assert_eq!(
            memory_limit_bytes((1 << 44) - 1).unwrap().0,
            u64::MAX - (1 << 20) + 1
        );
        assert!(memory_limit_bytes(0).is_err());
        assert!(memory_limit_bytes(1 << 20).unwrap().1.is_some());
    }

    #[test]
    fn a_proof_needs_the_whole_search() {
        let opts = EdgeOptions {
            proof: Some("out.prf".into()),
            time_limit: Some(10.0),
            ..EdgeOptions::default()
        };
        let e = opts.validate(4).unwrap_err();
        assert_eq!(
            e.render(crate::Front::Python),
            "proof='out.prf' needs the whole search to finish: it cannot be combined with \
             time_limit=10"
        );
        let opts = EdgeOptions {
            proof: Some("out.prf".into()),
            ..EdgeOptions::default()
        };
        assert!(opts.validate(4).is_ok());
    }
}
