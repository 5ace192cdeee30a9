//! The per-orientation error profile `D(theta)`: for a direction `theta`, the largest `d(L)`
//! over the lines `L` of that direction. Its maximum over `theta` is the edge discrepancy.
//!
//! # Directions are exact
//! A direction is given by two points `a != b` (of the plane's f64 grid) and is exactly the
//! direction of `b - a`. [`profile`] evaluates `D` exactly at
//! - `K` evenly spaced directions `theta_j = pi j / K`, each the exact direction from
//!   `(1/2, 1/2)` to the f64 point nearest `(1/2 + cos(theta_j)/2, 1/2 + sin(theta_j)/2)` (so
//!   `theta` is `pi j / K` to within about `1e-16`; the reported `theta` is the exact
//!   direction's angle, rounded);
//! - in each of the `K` bins `[pi j / K, pi (j+1) / K)`, the direction of the candidate line (of
//!   the sweep's pivot lines: through two points, a point and a corner, a special chord, a
//!   vertical) with the largest `d`, chosen by float estimate only (the value at that direction
//!   is then computed exactly): this is where `D(theta)` has its largest local maximum in the
//!   bin, since every local maximum of `D(theta)` is attained by a candidate line;
//! - the direction of the sweep's worst line, where `D(theta)` equals the edge discrepancy.
//!
//! So the profile's maximum is exactly the edge discrepancy (`D(theta) <= D` everywhere, and
//! the worst line's direction attains it).
//!
//! # One direction, exactly
//! With `v = b - a`, put `k(z) = v_x z_y - v_y z_x`; a point `z` is left of the line through `p`
//! of direction `v` iff `k(z) > k(p)`. Over the lines of direction `v`, the counts only change
//! at the points and the area left, `1 - G(k(p))` with `G(t)` the area of `{z in [0,1]^2 : k(z)
//! <= t}`, is monotone between them, so the supremum of `|A - C/N|` is attained at the lines
//! through the points, with their open and closed counts: `D(v) = max_p d(L_p)`. With
//! `k(z) = alpha x + beta y` (`alpha = -v_y`, `beta = v_x`) made non-negative by the
//! substitutions `x -> 1 - x`, `y -> 1 - y`,
//! `G(t) = (R(t) - R(t - alpha) - R(t - beta) + R(t - alpha - beta)) / (2 alpha beta)`,
//! `R(u) = max(u, 0)^2` (inclusion-exclusion over the corner triangle), or `clamp(t / beta, 0,
//! 1)` when `alpha = 0` (and symmetrically). Everything is computed on integers: all
//! coordinates over one common power of two ([`to_common_scale`]), the keys and `G`'s numerator
//! as `BigInt`s over one denominator, one comparison of integers per point, and one rational at
//! the end. O(N log N) big-integer operations per direction.
//!
//! # Cost
//! [`profile`]: `N` pivot sweeps, O(N^2 log N), for the bin estimates, one sweep for the
//! worst line, and at most `2K + 1` exact directions, O(K N log N). [`profile_with`] takes the
//! worst line from the caller (the run layer finds it with the bound engine, far faster than a
//! sweep on large N) and shares the pivot sweeps and the directions among threads.
//!
//! ```
//! use primal_sweep::profile::profile;
//! use geom_predicates::Point;
//! let pts = sampling_patterns::jittered(4, 1).unwrap();
//! let p = profile(&pts, 36).unwrap();
//! assert_eq!(p.max, primal_sweep::sweep(&pts).unwrap().certificate.value);
//! assert!(p.directions.len() >= 36);
//! assert!(p.directions.windows(2).all(|w| w[0].theta <= w[1].theta));
//! ```

use crate::sweep::PivotSweep;
use edge_core::discrepancy::d_enclosure;
use edge_core::{EdgeDiscrepancy, EngineError};
use geom_predicates::Point;
use geom_predicates::exact::to_common_scale;
use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{Signed, Zero};
use std::f64::consts::PI;
use std::ops::ControlFlow;

/// Why a direction's discrepancy cannot be computed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum ProfileError {
    /// No points.
    Empty,
    /// The two points given for a direction are equal.
    ZeroDirection,
}

impl std::fmt::Display for ProfileError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            ProfileError::Empty => "no points",
            ProfileError::ZeroDirection => "a direction needs two different points",
        })
    }
}

impl std::error::Error for ProfileError {}

/// Why a direction was evaluated.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DirectionKind {
    /// One of the `K` evenly spaced directions.
    Even,
    /// The best candidate line's direction in a bin (a local maximum's direction).
    BinMaximum,
    /// The direction of the sweep's worst line.
    Worst,
}

/// `D` at one exact direction.
#[derive(Clone, Debug, PartialEq)]
pub struct DirectionValue {
    /// The direction's angle in `[0, pi)`, rounded (the direction itself is `b - a` exactly).
    pub theta: f64,
    /// Two points whose difference is the direction.
    pub along: [Point; 2],
    /// The exact largest `d` over the lines of this direction.
    pub value: BigRational,
    /// A point of the data on a line of this direction attaining `value`.
    pub through: Point,
    /// Why this direction is in the profile.
    pub kind: DirectionKind,
}

/// The profile of a pattern.
#[derive(Clone, Debug, PartialEq)]
pub struct Profile {
    /// The exact maximum over the evaluated directions: the edge discrepancy.
    pub max: BigRational,
    /// The evaluated directions by increasing `theta`.
    pub directions: Vec<DirectionValue>,
    /// The index in `directions` of the worst line's direction.
    pub worst: usize,
}

fn angle(a: Point, b: Point) -> f64 {
    let t = (b.y() - a.y()).atan2(b.x() - a.x());
    let t = if t < 0.0 { t + PI } else { t };
    if t >= PI { 0.0 } else { t }
}

/// `R(u) = max(u, 0)^2`.
fn ramp2(u: BigInt) -> BigInt {
    if u.is_positive() {
        &u * &u
    } else {
        BigInt::zero()
    }
}

/// `G(t)`, the area of `{alpha x + beta y <= t}` in the unit square, as `below(t) / den` for
/// integer `alpha, beta` on a scale where 1 is `s` and `t` on the scale `s^2` (module doc).
struct LevelArea {
    alpha: BigInt,
    beta: BigInt,
    a_s: BigInt,
    b_s: BigInt,
    shift: BigInt,
    den: BigInt,
}

impl LevelArea {
    /// `alpha, beta` not both zero.
    fn new(mut alpha: BigInt, mut beta: BigInt, s: &BigInt) -> LevelArea {
        // x -> 1 - x and y -> 1 - y make both coefficients non-negative.
        let mut shift = BigInt::zero();
        if alpha.is_negative() {
            shift -= &alpha * s;
            alpha = -alpha;
        }
        if beta.is_negative() {
            shift -= &beta * s;
            beta = -beta;
        }
        let (a_s, b_s) = (&alpha * s, &beta * s);
        let den = if alpha.is_zero() {
            b_s.clone()
        } else if beta.is_zero() {
            a_s.clone()
        } else {
            BigInt::from(2) * &alpha * &beta * s * s
        };
        LevelArea {
            alpha,
            beta,
            a_s,
            b_s,
            shift,
            den,
        }
    }

    fn below(&self, t: &BigInt) -> BigInt {
        let t = t + &self.shift;
        if self.alpha.is_zero() || self.beta.is_zero() {
            let top = if self.alpha.is_zero() {
                &self.b_s
            } else {
                &self.a_s
            };
            t.clamp(BigInt::zero(), top.clone())
        } else {
            ramp2(t.clone()) - ramp2(&t - &self.a_s) - ramp2(&t - &self.b_s)
                + ramp2(&t - &self.a_s - &self.b_s)
        }
    }
}

/// The exact area of `{(x, y) in [0, 1]^2 : alpha x + beta y > t}`.
///
/// # Panics
/// If `alpha` and `beta` are both zero, or a value is not finite.
pub fn area_above(alpha: f64, beta: f64, t: f64) -> BigRational {
    assert!(
        alpha != 0.0 || beta != 0.0,
        "a line needs a non-zero normal"
    );
    let (ints, _) = to_common_scale(&[1.0, alpha, beta, t]);
    let s = &ints[0];
    let g = LevelArea::new(ints[1].clone(), ints[2].clone(), s);
    let below = g.below(&(&ints[3] * s));
    BigRational::new(&g.den - below, g.den)
}

/// The exact `D` over the lines parallel to `a -> b`, and a data point on a line attaining it.
///
/// # Errors
/// [`ProfileError::Empty`] for no points, [`ProfileError::ZeroDirection`] for `a == b`.
pub fn direction_discrepancy(
    points: &[Point],
    a: Point,
    b: Point,
) -> Result<(BigRational, Point), ProfileError> {
    if points.is_empty() {
        return Err(ProfileError::Empty);
    }
    if a == b {
        return Err(ProfileError::ZeroDirection);
    }
    let n = points.len();
    let mut vals = vec![1.0, a.x(), a.y(), b.x(), b.y()];
    vals.extend(points.iter().flat_map(|p| [p.x(), p.y()]));
    let (ints, _) = to_common_scale(&vals);
    // `s` is 1 on the common scale; `vx, vy` the exact direction.
    let s = ints[0].clone();
    let vx = &ints[3] - &ints[1];
    let vy = &ints[4] - &ints[2];
    // Keys on the scale s^2: k(p) = vx py - vy px.
    let mut keyed: Vec<(BigInt, usize)> = (0..n)
        .map(|i| (&vx * &ints[6 + 2 * i] - &vy * &ints[5 + 2 * i], i))
        .collect();
    keyed.sort_unstable_by(|x, y| x.0.cmp(&y.0));
    // k(z) = alpha x + beta y with alpha = -vy, beta = vx (on the scale s).
    let g = LevelArea::new(-vy, vx, &s);
    let den = g.den.clone();
    let big_n = BigInt::from(n);
    let mut best: Option<(BigInt, usize)> = None;
    let mut lo = 0;
    while lo < n {
        let mut hi = lo + 1;
        while hi < n && keyed[hi].0 == keyed[lo].0 {
            hi += 1;
        }
        // Points lo..hi are on the line; n - hi strictly left, n - lo left or on.
        let (open, closed) = (BigInt::from(n - hi), BigInt::from(n - lo));
        let area_num = &den - g.below(&keyed[lo].0); // area left = area_num / den
        let x = &area_num * &big_n - &open * &den; // (A - open/N) den N
        let y = &closed * &den - &area_num * &big_n; // (closed/N - A) den N
        let d = x.max(y);
        if best.as_ref().is_none_or(|(b, _)| d > *b) {
            best = Some((d, keyed[lo].1));
        }
        lo = hi;
    }
    let (num, at) = best.expect("n >= 1");
    Ok((BigRational::new(num, den * big_n), points[at]))
}

/// The profile of `points` with `k` evenly spaced directions and `k` bins (see the module doc).
///
/// # Errors
/// [`EngineError::EmptyInput`] for no points; the sweep's errors.
///
/// # Panics
/// If `k == 0`, or (a bug) if the maximum differs from the sweep's edge discrepancy.
pub fn profile(points: &[Point], k: usize) -> Result<Profile, EngineError> {
    let worst = crate::sweep(points)?;
    Ok(profile_with(points, k, &worst, 1, |_, _| {}))
}

/// Pivots per task of [`profile_with`]'s bin estimates.
const PIVOTS_PER_TASK: usize = 64;

/// [`profile`] given the edge discrepancy's worst line (from any exact engine: they all
/// return the same certificate), on `threads` threads (0: all cores;
/// [`crate::threads::workers`]), calling `progress(done, total)` with the pivots swept for the
/// bin estimates (then the directions evaluated, counted as one pivot each). The result does
/// not depend on the thread count: the bins of each task are merged in task order, the
/// earlier line kept on a tie, as one thread would.
///
/// # Panics
/// If `k == 0`, if `points` is empty, or (a bug) if the maximum differs from `worst`'s value.
pub fn profile_with(
    points: &[Point],
    k: usize,
    worst: &EdgeDiscrepancy,
    threads: usize,
    progress: impl Fn(u64, u64) + Sync,
) -> Profile {
    assert!(k > 0, "at least one direction");
    assert!(!points.is_empty(), "at least one point");
    let centre = Point::new(0.5, 0.5).expect("in the square");
    let mut dirs: Vec<([Point; 2], DirectionKind)> = (0..k)
        .map(|j| {
            let t = PI * j as f64 / k as f64;
            let b = Point::new(0.5 + 0.5 * t.cos(), 0.5 + 0.5 * t.sin())
                .expect("cos and sin are in [-1, 1]");
            ([centre, b], DirectionKind::Even)
        })
        .collect();
    let n = points.len();
    // Pivots, then at most 2 k + 1 directions (the bins found, which may be fewer).
    let total = (n + 2 * k + 1) as u64;
    let done = std::sync::atomic::AtomicU64::new(0);
    let report = |more: u64| {
        let now = done.fetch_add(more, std::sync::atomic::Ordering::Relaxed) + more;
        progress(now, total);
    };
    // The best candidate line of each bin, by float estimate, per task of pivots.
    let tasks: Vec<std::ops::Range<usize>> = (0..n)
        .step_by(PIVOTS_PER_TASK)
        .map(|s| s..(s + PIVOTS_PER_TASK).min(n))
        .collect();
    let per_task = crate::threads::map_in_order(threads, tasks, |range| {
        let bins = bin_estimates(points, range.clone(), k);
        report(range.len() as u64);
        bins
    });
    let mut bins: Vec<Option<(f64, [Point; 2])>> = vec![None; k];
    for task in per_task {
        for (bin, found) in bins.iter_mut().zip(task) {
            if let Some((est, ab)) = found
                && bin.is_none_or(|(e, _)| est > e)
            {
                *bin = Some((est, ab));
            }
        }
    }
    dirs.extend(
        bins.into_iter()
            .flatten()
            .map(|(_, ab)| (ab, DirectionKind::BinMaximum)),
    );
    dirs.push((worst.certificate.through, DirectionKind::Worst));
    let mut out = crate::threads::map_in_order(threads, dirs, |([a, b], kind)| {
        let (value, through) =
            direction_discrepancy(points, a, b).expect("points are not empty and a != b");
        report(1);
        DirectionValue {
            theta: angle(a, b),
            along: [a, b],
            value,
            through,
            kind,
        }
    });
    progress(total, total);
    out.sort_by(|x, y| x.theta.total_cmp(&y.theta));
    let worst_idx = out
        .iter()
        .position(|d| d.kind == DirectionKind::Worst)
        .expect("pushed above");
    let max = out.iter().map(|d| &d.value).max().expect("k >= 1").clone();
    assert_eq!(
        max, worst.certificate.value,
        "bug: the profile's maximum is not the edge discrepancy"
    );
    Profile {
        max,
        directions: out,
        worst: worst_idx,
    }
}

/// The best candidate line of each of the `k` bins, by float estimate, over the lines whose
/// first point (in input order) is a pivot of `pivots`; the earliest line kept on a tie.
fn bin_estimates(
    points: &[Point],
    pivots: std::ops::Range<usize>,
    k: usize,
) -> Vec<Option<(f64, [Point; 2])>> {
    let n = points.len();
    let mut bins: Vec<Option<(f64, [Point; 2])>> = vec![None; k];
    let mut sweep = PivotSweep::default();
    for i in pivots {
        let p = points[i];
        let others = points
            .iter()
            .enumerate()
            .filter(move |&(j, _)| j != i)
            .map(|(j, &q)| (q, 1, j as u32));
        let _ = sweep.run::<()>(p, 1, others, |line| {
            let [a, b] = line.through;
            if a == b
                || line
                    .items
                    .iter()
                    .filter_map(|it| it.payload().tag())
                    .any(|t| t < i as u32)
            {
                // A line through an earlier point was seen from that point.
                return ControlFlow::Continue(());
            }
            let est = d_enclosure(a, b, line.counts, n).hi;
            let bin = ((angle(a, b) / PI * k as f64) as usize).min(k - 1);
            if bins[bin].is_none_or(|(e, _)| est > e) {
                bins[bin] = Some((est, [a, b]));
            }
            ControlFlow::Continue(())
        });
    }
    bins
}

#[cfg(test)]
mod tests {
    use super::*;
    use num_traits::One;

    fn p(x: f64, y: f64) -> Point {
        Point::new(x, y).unwrap()
    }

    /// The area of `{z in [0,1]^2 : v x (z - q) > 0}` by clipping the square (exact rationals,
    /// Sutherland-Hodgman, shoelace): independent of the closed form above.
    fn clipped_area(q: Point, v: (BigRational, BigRational)) -> BigRational {
        let r = |x: f64| geom_predicates::exact::rational(x);
        let (qx, qy) = (r(q.x()), r(q.y()));
        let f = |x: &BigRational, y: &BigRational| &v.0 * (y - &qy) - &v.1 * (x - &qx);
        let zero = BigRational::zero();
        let one = BigRational::one();
        let square = [
            (zero.clone(), zero.clone()),
            (one.clone(), zero.clone()),
            (one.clone(), one.clone()),
            (zero.clone(), one.clone()),
        ];
        let mut poly = Vec::new();
        for i in 0..4 {
            let (p0, p1) = (&square[i], &square[(i + 1) % 4]);
            let (f0, f1) = (f(&p0.0, &p0.1), f(&p1.0, &p1.1));
            if f0 > zero {
                poly.push(p0.clone());
            }
            if (f0 > zero) != (f1 > zero) && f0 != f1 {
                let t = &f0 / (&f0 - &f1);
                poly.push((&p0.0 + (&p1.0 - &p0.0) * &t, &p0.1 + (&p1.1 - &p0.1) * &t));
            }
        }
        let mut twice = BigRational::zero();
        for i in 0..poly.len() {
            let (a, b) = (&poly[i], &poly[(i + 1) % poly.len()]);
            twice += &a.0 * &b.1 - &b.0 * &a.1;
        }
        twice.abs() / BigRational::from_integer(2.into())
    }

    /// `D` over the lines of direction `a -> b` by brute force: for each point, counts by exact
    /// cross products against every point, area by clipping.
    fn brute(points: &[Point], a: Point, b: Point) -> BigRational {
        let r = |x: f64| geom_predicates::exact::rational(x);
        let v = (r(b.x()) - r(a.x()), r(b.y()) - r(a.y()));
        let n = BigRational::from_integer(points.len().into());
        let mut best = BigRational::zero();
        for &q in points {
            let side = |z: Point| &v.0 * (r(z.y()) - r(q.y())) - &v.1 * (r(z.x()) - r(q.x()));
            let open = points
                .iter()
                .filter(|&&z| side(z) > BigRational::zero())
                .count();
            let closed = points
                .iter()
                .filter(|&&z| side(z) >= BigRational::zero())
                .count();
            let area = clipped_area(q, v.clone());
            let x = &area - BigRational::from_integer(open.into()) / &n;
            let y = BigRational::from_integer(closed.into()) / &n - &area;
            best = best.max(x).max(y);
        }
        best
    }

    #[test]
    fn one_direction_equals_the_brute_force() {
        let mut rng = sampling_patterns::rng::PatternRng::from_seed(4);
        let sets = [
            sampling_patterns::uniform(12, 3),
            sampling_patterns::grid(4),
            vec![
                p(0.0, 0.0),
                p(1.0, 1.0),
                p(0.5, 0.5),
                p(0.5, 0.5),
                p(1.0, 0.0),
            ],
            vec![p(0.3, 0.7)],
            (0..9).map(|i| p(i as f64 / 8.0, 0.25)).collect(),
        ];
        for pts in &sets {
            let mut dirs = vec![
                (p(0.0, 0.0), p(1.0, 0.0)), // horizontal
                (p(0.0, 0.0), p(0.0, 1.0)), // vertical
                (p(0.0, 0.0), p(1.0, 1.0)),
                (p(1.0, 0.0), p(0.0, 1.0)),
                (pts[0], p(0.9, 0.1)),
            ];
            for _ in 0..6 {
                let a = p(rng.unit(), rng.unit());
                let b = p(rng.unit(), rng.unit());
                dirs.push((a, b));
            }
            for (a, b) in dirs {
                if a == b {
                    continue;
                }
                let (d, at) = direction_discrepancy(pts, a, b).unwrap();
                assert_eq!(d, brute(pts, a, b), "{pts:?} along {a:?} -> {b:?}");
                assert!(pts.contains(&at));
                // The reverse direction gives the same lines.
                assert_eq!(direction_discrepancy(pts, b, a).unwrap().0, d);
            }
        }
        assert_eq!(
            direction_discrepancy(&sets[0], p(0.2, 0.2), p(0.2, 0.2)),
            Err(ProfileError::ZeroDirection)
        );
        assert_eq!(
            direction_discrepancy(&[], p(0.0, 0.0), p(1.0, 0.0)),
            Err(ProfileError::Empty)
        );
    }

    #[test]
    fn area_above_is_the_kernels_area_left() {
        // Points on the 1/64 grid: the normal and offset of the line through them are exact.
        let mut rng = sampling_patterns::rng::PatternRng::from_seed(8);
        let mut g = || rng.below(65) as f64 / 64.0;
        for _ in 0..300 {
            let (a, b) = (p(g(), g()), p(g(), g()));
            if a == b {
                continue;
            }
            let (alpha, beta) = (-(b.y() - a.y()), b.x() - a.x());
            let t = alpha * a.x() + beta * a.y();
            assert_eq!(
                area_above(alpha, beta, t),
                geom_predicates::area_left_exact(a, b),
                "{a:?} -> {b:?}"
            );
        }
    }

    #[test]
    fn the_worst_lines_direction_attains_the_edge_discrepancy() {
        for pts in [
            sampling_patterns::jittered(5, 2).unwrap(),
            sampling_patterns::zaremba(16),
            sampling_patterns::grid(3),
        ] {
            let w = crate::sweep(&pts).unwrap().certificate;
            let (d, _) = direction_discrepancy(&pts, w.through[0], w.through[1]).unwrap();
            assert_eq!(d, w.value);
        }
    }
}
