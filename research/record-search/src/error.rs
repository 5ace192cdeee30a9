//! Why a research search refused to run: the product's reasons ([`pattern_search::SearchError`])
//! and the research searches' own parameter ranges.

use std::fmt;

/// A parameter outside its documented range: its name and the rule it breaks.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Parameter {
    /// The parameter (or parameters), as the params struct names it.
    pub name: &'static str,
    /// The rule, worded to follow the name: `must be at least 1`.
    pub rule: &'static str,
}

/// Why a search did not run.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SearchError {
    /// An empty start pattern, or `n = 0`.
    EmptyPattern,
    /// The pattern would have `u32::MAX` points or more.
    TooManyPoints,
    /// A parameter outside its range.
    InvalidParameter(Parameter),
    /// No offset of a start lattice gave exactly `n` points in the square.
    NoLatticeOffset,
    /// A refusal of the paper's searches underneath.
    Search(pattern_search::SearchError),
}

impl SearchError {
    /// [`SearchError::InvalidParameter`] of `name` breaking `rule`.
    pub fn invalid(name: &'static str, rule: &'static str) -> SearchError {
        SearchError::InvalidParameter(Parameter { name, rule })
    }
}

impl fmt::Display for SearchError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SearchError::EmptyPattern => f.write_str("the pattern must have at least one point"),
            SearchError::TooManyPoints => {
                f.write_str("the pattern must have fewer than 2^32 - 1 points")
            }
            SearchError::InvalidParameter(p) => write!(f, "{} {}", p.name, p.rule),
            SearchError::NoLatticeOffset => {
                f.write_str("no offset gave exactly n lattice points in the square")
            }
            SearchError::Search(e) => e.fmt(f),
        }
    }
}

impl std::error::Error for SearchError {}

impl From<pattern_search::SearchError> for SearchError {
    fn from(e: pattern_search::SearchError) -> Self {
        match e {
            pattern_search::SearchError::EmptyPattern => SearchError::EmptyPattern,
            pattern_search::SearchError::TooManyPoints => SearchError::TooManyPoints,
            other => SearchError::Search(other),
        }
    }
}
