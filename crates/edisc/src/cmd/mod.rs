//! The subcommands of `edisc`, each a function from validated options to text on stdout.
//!
//! Every command either returns its whole output (printed only once it is complete, so a failure
//! never leaves partial output) or a [`Failure`] with the exit code to use.

pub mod arrangement;
pub mod bench;
pub mod bench_engines;
pub mod edge;
pub mod estimate;
pub mod flags;
pub mod generate;
pub mod merge;
pub mod profile;
pub mod records;
pub mod reproduce;
pub mod rms;
pub mod star;
pub mod verify;

use crate::pointfile::parse_points;
use geom_predicates::Point;
use std::fmt;
use std::io::Read;
use std::path::Path;

/// A command that did not succeed: what to print on stderr and the exit code.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Failure {
    /// The input is unreadable or invalid (exit code 2).
    BadInput(String),
    /// The command ran and the answer is "no", as when a certificate does not verify (exit 1).
    Rejected(String),
    /// The command ran and printed its answer (`output`, for stdout), which refutes what the
    /// user asserted: a `--lower-bound` above the edge discrepancy (exit 3, `message` on
    /// stderr).
    Refuted {
        /// The answer, printed on stdout as on success.
        output: String,
        /// What was refuted, for stderr.
        message: String,
    },
}

impl Failure {
    /// The process exit code for this failure.
    pub fn exit_code(&self) -> u8 {
        match self {
            Failure::BadInput(_) => 2,
            Failure::Rejected(_) => 1,
            Failure::Refuted { .. } => 3,
        }
    }
}

impl fmt::Display for Failure {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Failure::BadInput(m) | Failure::Rejected(m) => f.write_str(m),
            Failure::Refuted { message, .. } => f.write_str(message),
        }
    }
}

/// `"1 point"`, `"3 points"`: a count with its noun, plural unless it is one.
pub fn plural(n: usize, noun: &str) -> String {
    if n == 1 {
        format!("1 {noun}")
    } else {
        format!("{n} {noun}s")
    }
}

/// Reads a whole file, or standard input for `-`, as UTF-8 text.
pub fn read_text(path: &Path) -> Result<String, Failure> {
    let mut bytes = Vec::new();
    let res = if path == Path::new("-") {
        std::io::stdin().read_to_end(&mut bytes).map(|_| ())
    } else {
        std::fs::File::open(path)
            .and_then(|mut f| f.read_to_end(&mut bytes))
            .map(|_| ())
    };
    let name = path.display();
    res.map_err(|e| Failure::BadInput(format!("{name}: cannot read: {e}")))?;
    String::from_utf8(bytes).map_err(|e| {
        let upto = &e.as_bytes()[..e.utf8_error().valid_up_to()];
        let line = upto.iter().filter(|&&b| b == b'\n').count() + 1;
        Failure::BadInput(format!("{name}: line {line}: not UTF-8 text"))
    })
}

/// Reads and validates a point file (`-` for standard input).
pub fn read_points(path: &Path) -> Result<Vec<Point>, Failure> {
    let text = read_text(path)?;
    parse_points(&text).map_err(|e| Failure::BadInput(format!("{}: {e}", path.display())))
}

/// The points `edisc edge` uses without a file: the 256-point Zaremba pattern of the paper's
/// tables (`x_i = i/256`, `y_i` the folded radical inverse of `i`).
pub fn default_pattern() -> Vec<Point> {
    sampling_patterns::zaremba(256)
}

/// The points of `file` (a path, or `-` for standard input), or the built-in default pattern
/// when no file is given.
pub fn points_or_default(file: Option<&Path>) -> Result<Vec<Point>, Failure> {
    match file {
        Some(path) => read_points(path),
        None => Ok(default_pattern()),
    }
}

/// How pictures and reports name the input: the path, "standard input", or the default.
pub fn input_title(file: Option<&Path>) -> String {
    match file {
        None => "built-in default: 256-point Zaremba".into(),
        Some(f) if f.as_os_str() == "-" => "standard input".into(),
        Some(f) => f.display().to_string(),
    }
}
