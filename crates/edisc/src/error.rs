//! The one error type of the run layer, and the options it names in each front end's terms.
//!
//! Every message is written once, here or where the rule lives; what differs between the
//! command line and Python is only how an argument is spelled (`--time-limit 5` against
//! `time_limit=5`), so an [`OptionError`] keeps the options it mentions as [`Opt`]s and is
//! rendered for a [`Front`]. [`Error`]'s `Display` is the command line's wording.

use edge_core::EngineError;
use std::fmt;

/// Which front end a message is rendered for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Front {
    /// The `edisc` command: `--time-limit 5`.
    Cli,
    /// The Python package: `time_limit=5`.
    Python,
}

/// An option of a run, named as each front end names it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[allow(missing_docs)] // Each variant is the option of the same name.
pub enum Opt {
    Engine,
    Threads,
    MemoryLimit,
    TimeLimit,
    Gap,
    Shard,
    LowerBound,
    Proof,
    Svg,
    Rms,
    RmsLines,
    RmsSeed,
    MaxReplay,
    Pattern,
    Count,
    Seed,
    Radius,
    MaxAttempts,
    Generator,
    Candidates,
    Iterations,
    Measure,
    Directions,
    Checkpoint,
    Tasks,
    Executor,
    Trials,
    Size,
    Sizes,
    Functions,
    EdgeTrials,
    /// The environment variable `EDISC_SIMD` (the same name in every front end).
    Simd,
}

impl Opt {
    /// The option's name in `front`: `--time-limit` or `time_limit`.
    pub fn name(self, front: Front) -> &'static str {
        let (cli, py) = match self {
            Opt::Engine => ("--engine", "engine"),
            Opt::Threads => ("--threads", "threads"),
            Opt::MemoryLimit => ("--memory-limit", "memory_limit_mib"),
            Opt::TimeLimit => ("--time-limit", "time_limit"),
            Opt::Gap => ("--gap", "gap"),
            Opt::Shard => ("--shard", "shard"),
            Opt::LowerBound => ("--lower-bound", "lower_bound"),
            Opt::Proof => ("--proof", "proof"),
            Opt::Svg => ("--svg", "svg"),
            Opt::Rms => ("--rms", "rms"),
            Opt::RmsLines => ("--rms-lines", "rms_lines"),
            Opt::RmsSeed => ("--rms-seed", "rms_seed"),
            Opt::MaxReplay => ("--max-replay", "max_replay"),
            Opt::Pattern => ("PATTERN", "pattern"),
            Opt::Count => ("-n", "n"),
            Opt::Seed => ("--seed", "seed"),
            Opt::Radius => ("--radius", "radius"),
            Opt::MaxAttempts => ("--max-attempts", "max_attempts"),
            Opt::Generator => ("--generator", "generator"),
            Opt::Candidates => ("--candidates", "candidates"),
            Opt::Iterations => ("--iterations", "iterations"),
            Opt::Measure => ("--measure", "measures"),
            Opt::Directions => ("--directions", "directions"),
            Opt::Checkpoint => ("--checkpoint", "checkpoint"),
            Opt::Tasks => ("--tasks", "tasks"),
            // Python only: the command line runs tasks on other machines by --shard.
            Opt::Executor => ("executor", "executor"),
            Opt::Trials => ("--trials", "trials"),
            Opt::Size => ("--size", "size"),
            Opt::Sizes => ("--sizes", "sizes"),
            Opt::Functions => ("--functions", "functions"),
            Opt::EdgeTrials => ("--edge-trials", "edge_trials"),
            Opt::Simd => (line_bound::classify::ENV, line_bound::classify::ENV),
        };
        match front {
            Front::Cli => cli,
            Front::Python => py,
        }
    }

    /// The option with its value: `--engine naive` or `engine='naive'` (text values quoted in
    /// Python, as `repr` would).
    pub fn with_value(self, value: &Value, front: Front) -> String {
        let name = self.name(front);
        match (front, value) {
            (Front::Cli, Value::Text(v) | Value::Number(v)) if self == Opt::Pattern => v.clone(),
            (Front::Cli, Value::Text(v) | Value::Number(v)) => format!("{name} {v}"),
            (Front::Python, Value::Text(v)) => format!("{name}='{v}'"),
            (Front::Python, Value::Number(v)) => format!("{name}={v}"),
        }
    }
}

/// An option's value as it appears in a message.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Value {
    /// A name or a path: quoted in Python.
    Text(String),
    /// A number, a pair or a fraction: written as it is.
    Number(String),
}

/// One piece of an [`OptionError`]'s message.
#[derive(Clone, Debug, PartialEq, Eq)]
enum Part {
    Text(String),
    Name(Opt),
    Given(Opt, Value),
}

/// An option's value, or a combination of options, that a run refuses. The message names the
/// options as the front end it is rendered for does ([`OptionError::render`]).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct OptionError {
    /// The option at fault (the first one named).
    pub option: Opt,
    parts: Vec<Part>,
}

/// A note on what was adjusted or is worth knowing before a long run, worded like an
/// [`OptionError`] (the options it names in each front end's terms).
pub type Note = OptionError;

impl OptionError {
    /// A message about `option`; continue it with [`text`](Self::text),
    /// [`name`](Self::name) and [`given`](Self::given).
    pub fn about(option: Opt) -> OptionError {
        OptionError {
            option,
            parts: Vec::new(),
        }
    }

    /// Appends plain text.
    #[must_use]
    pub fn text(mut self, s: impl Into<String>) -> OptionError {
        self.parts.push(Part::Text(s.into()));
        self
    }

    /// Appends an option's name: `--gap` or `gap`.
    #[must_use]
    pub fn name(mut self, opt: Opt) -> OptionError {
        self.parts.push(Part::Name(opt));
        self
    }

    /// Appends an option with the value given: `--gap 2` or `gap=2`.
    #[must_use]
    pub fn given(mut self, opt: Opt, value: Value) -> OptionError {
        self.parts.push(Part::Given(opt, value));
        self
    }

    /// The message as `front` shows it.
    pub fn render(&self, front: Front) -> String {
        self.parts
            .iter()
            .map(|p| match p {
                Part::Text(s) => s.clone(),
                Part::Name(o) => o.name(front).to_string(),
                Part::Given(o, v) => o.with_value(v, front),
            })
            .collect()
    }
}

impl fmt::Display for OptionError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.render(Front::Cli))
    }
}

/// A number as an option value.
pub fn number(v: impl fmt::Display) -> Value {
    Value::Number(v.to_string())
}

/// A name as an option value.
pub fn text(v: impl fmt::Display) -> Value {
    Value::Text(v.to_string())
}

/// Why a run did not give its report.
#[derive(Debug)]
pub enum Error {
    /// An option, or a combination of options, is refused.
    Option(OptionError),
    /// The input cannot be read or is not what the run takes (a point file, a certificate, a
    /// shard result); the message names the file and, where there is one, the line.
    Input(String),
    /// The engine refused the points (for example the dual arrangement over its memory limit).
    Engine(EngineError),
    /// The run finished and the answer is "no": a certificate or a proof that does not hold,
    /// a merge whose shards pruned with a bound above the value.
    Rejected(String),
    /// The run was stopped from outside ([`crate::Hooks::stop`]) before it had an answer.
    Stopped,
    /// A certificate that does not hold for the points.
    NotVerified {
        /// The value it claims, `p/q`.
        value: String,
        /// Each claim that does not hold.
        mismatches: Vec<String>,
    },
    /// A proof of maximality that does not hold, or was not replayed (over its budget).
    Proof {
        /// The proof's name (its path, or `(bytes)`).
        name: String,
        /// False when it was refused before the work, for its cost.
        replayed: bool,
        /// Why.
        reason: String,
    },
    /// A bug in edisc: something the run's own checks rule out happened.
    Internal(String),
    /// An output file cannot be written.
    Write {
        /// The file.
        path: std::path::PathBuf,
        /// What was being written ("the proof", "the picture").
        what: &'static str,
        /// The system's error.
        source: std::io::Error,
    },
}

impl Error {
    /// The message as `front` shows it (options named in its terms).
    pub fn render(&self, front: Front) -> String {
        match self {
            Error::Option(e) => e.render(front),
            other => other.to_string(),
        }
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::Option(e) => e.fmt(f),
            Error::Input(m) | Error::Rejected(m) => f.write_str(m),
            Error::NotVerified { value, mismatches } => write!(
                f,
                "certificate does not verify (value {value}):\n  {}",
                mismatches.join("\n  ")
            ),
            Error::Proof {
                name,
                replayed,
                reason,
            } => {
                let verdict = if *replayed {
                    "the proof does not hold"
                } else {
                    "not replayed"
                };
                write!(f, "proof {name}: {verdict}: {reason}")
            }
            Error::Engine(e) => f.write_str(&engine_message(e)),
            Error::Internal(m) => {
                write!(f, "this is a bug in edisc, please report it: {m}")
            }
            Error::Stopped => f.write_str("stopped before the end, with no answer"),
            Error::Write { path, what, source } => {
                write!(f, "{}: cannot write {what}: {source}", path.display())
            }
        }
    }
}

impl std::error::Error for Error {}

/// An engine's error worded with what to do about it: for a memory refusal, that the primal
/// sweep engine needs only O(N) memory.
///
/// ```
/// use edge_core::EngineError;
/// let e = edisc::Error::Engine(EngineError::MemoryLimit { needed: 3 << 30, limit: 1 << 30 });
/// assert!(e.to_string().contains("the sweep engine computes the same value"));
/// ```
fn engine_message(err: &EngineError) -> String {
    use dual_arrangement::ADDRESSABLE_BYTES;
    match err {
        EngineError::MemoryLimit { limit, .. } if *limit == ADDRESSABLE_BYTES => format!(
            "{err}: the dual arrangement's 32-bit handles address at most {} MiB, whatever the \
             memory limit; the sweep engine computes the same value in O(N) memory",
            ADDRESSABLE_BYTES >> 20
        ),
        EngineError::MemoryLimit { .. } => format!(
            "{err}: the dual arrangement needs O(N^2) memory; the sweep engine computes the same \
             value in O(N) memory (or raise the memory limit)"
        ),
        other => other.to_string(),
    }
}

impl From<OptionError> for Error {
    fn from(e: OptionError) -> Self {
        Error::Option(e)
    }
}

impl From<EngineError> for Error {
    fn from(e: EngineError) -> Self {
        Error::Engine(e)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_limit_capped_by_the_handles_says_so() {
        let e = Error::Engine(EngineError::MemoryLimit {
            needed: dual_arrangement::ADDRESSABLE_BYTES + 1,
            limit: dual_arrangement::ADDRESSABLE_BYTES,
        });
        assert!(e.to_string().contains("32-bit handles"), "{e}");
    }

    #[test]
    fn options_are_named_in_each_front_ends_terms() {
        let e = OptionError::about(Opt::Proof)
            .name(Opt::Proof)
            .text(" needs the whole search to finish: it cannot be combined with ")
            .given(Opt::TimeLimit, number(10));
        assert_eq!(
            e.render(Front::Cli),
            "--proof needs the whole search to finish: it cannot be combined with --time-limit 10"
        );
        assert_eq!(
            e.render(Front::Python),
            "proof needs the whole search to finish: it cannot be combined with time_limit=10"
        );
        let e = OptionError::about(Opt::Engine).given(Opt::Engine, text("fast"));
        assert_eq!(e.render(Front::Cli), "--engine fast");
        assert_eq!(e.render(Front::Python), "engine='fast'");
    }
}
