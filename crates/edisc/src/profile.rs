//! The per-orientation error profile `D(theta)` of a point set ([`primal_sweep::profile`]):
//! the largest error over the lines of each direction, exact at evenly spaced directions, at
//! the best candidate of each bin and at the worst line's; its maximum is the edge
//! discrepancy.

use crate::certjson::rational_string;
use crate::error::{Error, Note, Opt, OptionError};
use crate::hooks::{Hooks, Phase};
use geom_predicates::Point;
use geom_predicates::exact::to_f64;
use primal_sweep::profile::{DirectionKind, Profile};
use serde::Serialize;

/// What to compute.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ProfileOptions {
    /// Evenly spaced directions (and bins) in [0, 180) degrees, at least 1.
    pub directions: usize,
    /// Worker threads (absent or 0: all cores); the profile does not depend on it.
    pub threads: Option<usize>,
}

impl Default for ProfileOptions {
    fn default() -> Self {
        ProfileOptions {
            directions: 180,
            threads: None,
        }
    }
}

impl ProfileOptions {
    /// Checks the options.
    ///
    /// # Errors
    /// No directions.
    pub fn validate(&self) -> Result<(), OptionError> {
        if self.directions == 0 {
            return Err(OptionError::about(Opt::Directions)
                .name(Opt::Directions)
                .text(" must be at least 1"));
        }
        Ok(())
    }
}

/// The name of a direction's kind: `even`, `bin-maximum`, `worst`.
pub fn kind_name(k: DirectionKind) -> &'static str {
    match k {
        DirectionKind::Even => "even",
        DirectionKind::BinMaximum => "bin-maximum",
        DirectionKind::Worst => "worst",
    }
}

/// Computes the profile of `points`: the worst line by the default engine, then the bins'
/// estimates (one pivot sweep per point, the cost of a sweep of the points: O(N^2 log N)) and
/// the directions exactly, on every thread asked for. Progress goes to `hooks`
/// ([`Phase::Profile`]); a run estimated at more than a minute gets a note first.
///
/// # Errors
/// [`Error::Option`] for no directions, [`Error::Engine`] for no points.
pub fn profile(points: &[Point], opts: &ProfileOptions, hooks: &Hooks) -> Result<Profile, Error> {
    opts.validate()?;
    let (threads, capped) = crate::threads::resolve(opts.threads);
    if let Some(note) = capped {
        hooks.note(&note);
    }
    let seconds = crate::estimate::seconds(crate::Engine::Sweep, points.len(), threads);
    if seconds > 60.0 {
        hooks.note(&Note::about(Opt::Directions).text(format!(
            "the profile of N = {} points sweeps about every point once: about {} on the \
             reference machine (an order of magnitude)",
            points.len(),
            crate::estimate::human(seconds)
        )));
    }
    let worst = crate::edge(
        points,
        &crate::EdgeOptions {
            threads: opts.threads,
            ..crate::EdgeOptions::default()
        },
        // Its notes would repeat the profile's own (the thread count); only the stop is shared.
        &Hooks {
            stop: hooks.stop.clone(),
            ..Hooks::default()
        },
    )?;
    let worst = worst
        .result()
        .ok_or_else(|| Error::Internal("the default engine gave no certificate".into()))?;
    Ok(primal_sweep::profile::profile_with(
        points,
        opts.directions,
        worst,
        threads,
        |done, total| hooks.work(Phase::Profile, done, total),
    ))
}

/// One direction in JSON.
#[derive(Clone, Debug, Serialize)]
pub struct DirectionJson {
    /// The direction in radians, in [0, pi).
    pub theta: f64,
    /// The same in degrees.
    pub theta_degrees: f64,
    /// D(theta), `p/q`.
    pub value: String,
    /// The nearest f64 to it.
    pub value_f64: f64,
    /// `even`, `bin-maximum` or `worst`.
    pub kind: &'static str,
    /// Two points on the direction's worst line.
    pub along: [[f64; 2]; 2],
}

/// The output of `edisc profile --json`.
#[derive(Clone, Debug, Serialize)]
pub struct ProfileJson {
    /// The points.
    pub n: usize,
    /// The maximum of D(theta) (the edge discrepancy), `p/q`.
    pub max: String,
    /// The nearest f64 to it.
    pub max_f64: f64,
    /// The direction of the maximum.
    pub worst_theta: f64,
    /// Every direction evaluated.
    pub directions: Vec<DirectionJson>,
}

/// The JSON of a profile of `n` points.
pub fn to_json(p: &Profile, n: usize) -> ProfileJson {
    ProfileJson {
        n,
        max: rational_string(&p.max),
        max_f64: to_f64(&p.max),
        worst_theta: p.directions[p.worst].theta,
        directions: p
            .directions
            .iter()
            .map(|d| DirectionJson {
                theta: d.theta,
                theta_degrees: d.theta.to_degrees(),
                value: rational_string(&d.value),
                value_f64: to_f64(&d.value),
                kind: kind_name(d.kind),
                along: d.along.map(|q| [q.x(), q.y()]),
            })
            .collect(),
    }
}
