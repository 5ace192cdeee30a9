//! The claims the bound engine makes besides its exact value, held to a known exact `D`: the
//! certified interval of a run stopped by its deadline, and the answer to a lower bound that
//! may be wrong (`line_bound::Options::lower_bound`).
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
    }
    Ok(())
}
