//! The claims the bound engine makes besides its exact value, held to a known exact `D`: the
//! certified interval of a run stopped by its deadline, and the answer to a lower bound that
//! may be wrong (`line_bound::Options::lower_bound`).
//!
//! The gap runs (`Options::gap`, `Options::gap_relative`) are held to the same contract, and
//! their intervals to the width asked.
//!
//! Contract checked by [`check_claims`] on every run:
//! - the certificate verifies and its value is a lower bound of `D`;
//! - `upper = None` means the value is `D`; `upper = Some(u)` means `D <= u <= 1`;
//! - given a lower bound `t <= D`, the unstopped run is exact; given `t > D`, it is never
//!   exact, says so (`below_lower_bound`), carries no proof, and its `upper` is at most `t`.

use crate::fuzz_checks::{CheckFailure, PointSet};
use geom_predicates::Point;
use line_bound::{BoundOutcome, Options, bound_with};
use num_rational::BigRational;
use num_traits::{One, Zero};
use std::time::{Duration, Instant};

/// How long the shorter of the two stopped runs may search: long enough to pass the first
/// dive on small sets, short enough to stop most runs of a few hundred points.
pub const TINY_LIMIT: Duration = Duration::from_micros(50);

/// The lower bounds tried against `d`: at it, just below, just above and far above (the last
/// two only when `d < 1`), each with whether it is at most `d`.
pub fn lower_bounds_around(d: &BigRational) -> Vec<(&'static str, BigRational, bool)> {
    let tiny = BigRational::new(1.into(), num_bigint::BigInt::from(1) << 70usize);
    let mut out = vec![("at D", d.clone(), true)];
    if !d.is_zero() {
        out.push(("just below D", d - d * &tiny, true));
    }
    if *d < BigRational::one() {
        let room = BigRational::one() - d;
        out.push(("just above D", d + &room * &tiny, false));
        out.push((
            "far above D",
            d + room / BigRational::from_integer(2.into()),
            false,
        ));
    }
    out
}

/// Holds one outcome to the contract of the module doc; `bound` is the lower bound given,
/// `stopped` whether a stop rule may have fired.
fn check_outcome(
    points: &[Point],
    d: &BigRational,
    o: &BoundOutcome,
    bound: Option<&BigRational>,
    stopped: bool,
) -> Result<(), String> {
    let value = &o.result.certificate.value;
    edge_verify::verify(points, &o.result.certificate)
        .map_err(|e| format!("the certificate does not verify: {e:?}"))?;
    if value > d {
        return Err(format!("the value {value} is above D = {d}"));
    }
    match &o.upper {
        None if value != d => return Err(format!("exact {value}, but D = {d}")),
        Some(u) if u < d || *u > BigRational::one() || u < value => {
            return Err(format!("the interval [{value}, {u}] misses D = {d}"));
        }
        _ => {}
    }
    let Some(t) = bound else { return Ok(()) };
    if t <= d {
        if !stopped && o.upper.is_some() {
            return Err(format!("a bound {t} <= D = {d} gave no exact value"));
        }
        if o.below_lower_bound {
            return Err(format!("a bound {t} <= D = {d} was called missed"));
        }
        return Ok(());
    }
    let Some(u) = &o.upper else {
        return Err(format!(
            "a bound {t} above D = {d} gave the exact value {value}"
        ));
    };
    let said_so = o.below_lower_bound && o.proof.is_none() && u <= t;
    if !(stopped || said_so) {
        return Err(format!(
            "a bound {t} above D = {d}: below_lower_bound {}, proof {}, upper {u}",
            o.below_lower_bound,
            o.proof.is_some()
        ));
    }
    Ok(())
}

/// The stopped runs (deadline now and [`TINY_LIMIT`] ahead, on 1 and 2 threads) and the
/// lower-bound runs ([`lower_bounds_around`], on 1 and 2 threads, one of them with a proof
/// asked for) of the bound engine on `points`, whose exact edge discrepancy is `d`, each
/// held to the contract of the module doc.
pub fn check_claims(points: &[Point], d: &BigRational) -> Result<(), CheckFailure> {
    let input = PointSet(points.to_vec());
    let run = |what: String, opts: &Options, bound: Option<&BigRational>, stopped: bool| {
        let o = bound_with(points, opts)
            .map_err(|e| CheckFailure(format!("{what}: failed with {e:?}\npoints: {input:?}")))?;
        check_outcome(points, d, &o, bound, stopped)
            .map_err(|m| CheckFailure(format!("{what}: {m}\npoints: {input:?}")))
    };
    for threads in [1, 2] {
        for limit in [Duration::ZERO, TINY_LIMIT] {
            let opts = Options {
                threads,
                deadline: Some(Instant::now() + limit),
                ..Options::default()
            };
            run(
                format!("stopped after {limit:?} on {threads} threads"),
                &opts,
                None,
                true,
            )?;
        }
        for (what, t, _) in lower_bounds_around(d) {
            let opts = Options {
                threads,
                lower_bound: Some(t.clone()),
                proof: threads == 1,
                ..Options::default()
            };
            run(
                format!("lower bound {what} ({t}) on {threads} threads"),
                &opts,
                Some(&t),
                false,
            )?;
            let stopped = Options {
                deadline: Some(Instant::now()),
                ..opts
            };
            run(
                format!("lower bound {what} ({t}), stopped at once, on {threads} threads"),
                &stopped,
                Some(&t),
                true,
            )?;
        }
        check_gaps(points, d, threads)?;
    }
    Ok(())
}

/// The gap runs (`Options::gap` at half of `D`, `Options::gap_relative` at 10%, and the first
/// with a lower bound far above `D`) on `threads` threads: each holds the contract, and an
/// interval without a lower bound is at most the gap wide (the cells dropped within the gap
/// of the best line found are its upper end).
fn check_gaps(points: &[Point], d: &BigRational, threads: usize) -> Result<(), CheckFailure> {
    use geom_predicates::exact::to_f64;
    let input = PointSet(points.to_vec());
    let half = to_f64(d) / 2.0;
    let far = lower_bounds_around(d)
        .into_iter()
        .find(|(w, _, _)| *w == "far above D");
    let runs = [
        (Some(half), None, None),
        (None, Some(0.1), None),
        (Some(half), None, far.map(|(_, t, _)| t)),
    ];
    for (gap, gap_relative, lower_bound) in runs {
        let what = format!(
            "gap {gap:?} / {gap_relative:?}, lower bound {lower_bound:?}, {threads} threads"
        );
        let opts = Options {
            threads,
            gap,
            gap_relative,
            lower_bound: lower_bound.clone(),
            ..Options::default()
        };
        let o = bound_with(points, &opts)
            .map_err(|e| CheckFailure(format!("{what}: failed with {e:?}\npoints: {input:?}")))?;
        check_outcome(points, d, &o, lower_bound.as_ref(), true)
            .map_err(|m| CheckFailure(format!("{what}: {m}\npoints: {input:?}")))?;
        if let (Some(u), None) = (&o.upper, &lower_bound) {
            let lo = to_f64(&o.result.certificate.value);
            let width = to_f64(u) - lo;
            let asked = gap.unwrap_or_else(|| gap_relative.unwrap_or(0.0) * lo);
            // The width is computed from two rounded ends; the rule compares proven f64 bounds.
            if width > asked * (1.0 + 1e-9) + 1e-15 {
                return Err(CheckFailure(format!(
                    "{what}: the interval [{lo}, {}] is wider than {asked}\npoints: {input:?}",
                    to_f64(u)
                )));
            }
        }
    }
    Ok(())
}
