//! The Monte Carlo RMS error over random lines crossing the square ([`primal_sweep::rms`]),
//! asked for beside the exact edge discrepancy.

use crate::edge::RmsOptions;
use crate::error::Error;
use geom_predicates::Point;
use primal_sweep::rms::{RmsEstimate, rms_error};

/// The estimate for `points` with `opts.lines` random lines drawn from the patterns' seeded
/// stream (`sampling_patterns::rng::PatternRng`): the same seed gives the same lines on every
/// platform.
///
/// # Errors
/// [`Error::Engine`] for an empty point set.
pub fn estimate(points: &[Point], opts: &RmsOptions) -> Result<RmsEstimate, Error> {
    let mut rng = sampling_patterns::rng::PatternRng::from_seed(opts.seed);
    Ok(rms_error(points, opts.lines, || rng.unit())?)
}
