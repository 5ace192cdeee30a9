//! The engines a run can use, by the names both front ends take.

use crate::error::{Opt, OptionError, text};

/// The engines of `edisc edge` and `edisc.edge`. All but [`Engine::Float`] give the same exact
/// rational and the same certificate; [`Engine::Bound`] is the default (faster than the sweep
/// on every benchmark pattern from a few hundred points on), the sweep its cross-check.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Engine {
    /// The O(N^2 log N) radial sweep, O(N) memory: the cross-check of the default.
    Sweep,
    /// The O(N^3) brute force over every candidate line: the reference, slow beyond N ~ 1000.
    Naive,
    /// The O(N^2) dual line arrangement: fast, but O(N^2) memory (refused above its memory
    /// limit).
    Dual,
    /// The radial sweep in plain f64 with no filter: fast and NOT exact; for measuring error.
    Float,
    /// Branch and bound over boxes of lines (the default): exact and output-sensitive.
    Bound,
}

/// The names an engine may be given by, in the order front ends list them; `auto` is the
/// default, the bound engine.
pub const ENGINE_NAMES: [&str; 6] = ["auto", "sweep", "dual", "naive", "float", "bound"];

impl Engine {
    /// Every engine, the default last.
    pub const ALL: [Engine; 5] = [
        Engine::Sweep,
        Engine::Naive,
        Engine::Dual,
        Engine::Float,
        Engine::Bound,
    ];

    /// The engine `auto` stands for.
    pub const DEFAULT: Engine = Engine::Bound;

    /// The engine's name in output (`auto` is reported as the engine it chose).
    pub fn name(self) -> &'static str {
        match self {
            Engine::Sweep => "sweep",
            Engine::Naive => "naive",
            Engine::Dual => "dual",
            Engine::Float => "float",
            Engine::Bound => "bound",
        }
    }

    /// One line on what the engine is, for `--help` and docstrings.
    pub fn summary(self) -> &'static str {
        match self {
            Engine::Sweep => {
                "The O(N^2 log N) radial sweep, O(N) memory: the cross-check of the default."
            }
            Engine::Naive => {
                "The O(N^3) brute force over every candidate line: the reference, slow beyond N ~ 1000."
            }
            Engine::Dual => {
                "The O(N^2) dual line arrangement: fast, but O(N^2) memory (refused above --memory-limit)."
            }
            Engine::Float => {
                "The radial sweep in plain f64 with no filter: fast and NOT exact; for measuring error."
            }
            Engine::Bound => {
                "Branch and bound over boxes of lines (the default): exact and output-sensitive (fast on large N; where pruning fails it gives up for the sweep); with --time-limit or --gap it may stop early with a certified interval."
            }
        }
    }

    /// Whether the engine's answer is exact (all but the float engine).
    pub fn is_exact(self) -> bool {
        self != Engine::Float
    }

    /// The engine named `name` (one of [`ENGINE_NAMES`]; `auto` is [`Engine::DEFAULT`]).
    ///
    /// ```
    /// use edisc::Engine;
    /// assert_eq!(Engine::parse("auto").unwrap(), Engine::Bound);
    /// assert_eq!(Engine::parse("dual").unwrap(), Engine::Dual);
    /// assert!(Engine::parse("fast").unwrap_err().to_string().contains("is not known"));
    /// ```
    ///
    /// # Errors
    /// An [`OptionError`] naming the known engines.
    pub fn parse(name: &str) -> Result<Engine, OptionError> {
        if name == "auto" {
            return Ok(Engine::DEFAULT);
        }
        Engine::ALL
            .into_iter()
            .find(|e| e.name() == name)
            .ok_or_else(|| {
                OptionError::about(Opt::Engine)
                    .given(Opt::Engine, text(name))
                    .text(format!(
                        " is not known; engines: {}",
                        ENGINE_NAMES.join(", ")
                    ))
            })
    }
}
