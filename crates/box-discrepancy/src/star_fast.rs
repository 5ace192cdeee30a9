//! The L-infinity star discrepancy in `O(N log^2 N)`: two sweeps over `y` with a kinetic
//! segment tree over the candidate right edges.
//!
//! # What it computes
//! The same number and the same (canonical) worst box as
//! [`star_discrepancy_quadratic`](crate::star_discrepancy_quadratic): the maximum of
//! `x y - C_open(x, y) / N` over `x in X + {1}`, `y in Y + {1}` and of
//! `C_closed(x, y) / N - x y` over `x in X`, `y in Y` (see [`crate::star`]).
//!
//! # Algorithm
//! Open boxes: sweep the top edge `b` up over `Y + {1}`. For every candidate right edge `a`
//! keep the line `f_a(b) = a b - c_a / N`, with `c_a` the number of points already passed
//! (`y < b`) with `x < a`. Passing a point `(p, q)` adds 1 to `c_a` for the suffix of the
//! `a > p`; at each `b` the maximum over `a` of `f_a(b)` is the best open box with top edge
//! `b`. Closed boxes: the same sweep with the points `y <= b` passed, the lines
//! `g_a(b) = c'_a / N - a b` (`c'_a` counts `x <= a`), a prefix of the `a` in decreasing
//! order gaining 1 per point. The lines live in a `Kinetic` tree, which answers the
//! maximum exactly, leftmost (smallest `a`) among equal lines; each sweep step offers one box
//! to the exact running maximum of `tracker`, which breaks ties canonically.
//!
//! # Complexity
//! `O(N log N)` to sort, `N` range additions and at most `N + 1` time steps per sweep on a
//! tree over at most `N + 1` lines: `O(N log^2 N)` time (see `kinetic`), `O(N)`
//! memory. Exact arithmetic runs only on near-ties (grids, duplicates), never on the values
//! that merely are close.

use crate::kinetic::Kinetic;
use crate::star::{BoxKind, StarDiscrepancy};
use crate::tracker::Tracker;
use crate::{BoxError, Point};

/// The sorted distinct values of `v`.
fn distinct(mut v: Vec<f64>) -> Vec<f64> {
    v.sort_unstable_by_key(|a| a.to_bits());
    v.dedup();
    v
}

/// The L-infinity star discrepancy `D*_N`, exactly, with the canonical worst box (the
/// smallest `y`, then the smallest `x`, then open before closed, among boxes of the maximal
/// value): `O(N log^2 N)` time.
///
/// Errors with [`BoxError::Empty`] for no points.
///
/// ```
/// use box_discrepancy::{star_discrepancy, BoxKind, Point};
/// // One point at the centre: the closed box [0, 1/2]^2 holds it with area 1/4: 3/4.
/// let d = star_discrepancy(&[Point::new(0.5, 0.5).unwrap()]).unwrap();
/// assert_eq!(d.value.to_string(), "3/4");
/// assert_eq!((d.worst.x, d.worst.y, d.worst.kind), (0.5, 0.5, BoxKind::Closed));
/// ```
pub fn star_discrepancy(points: &[Point]) -> Result<StarDiscrepancy, BoxError> {
    star_discrepancy_with_progress(points, |_| {})
}

/// [`star_discrepancy`], calling `progress(k)` now and then with the number `k` of sweep
/// steps done out of `2 N`.
pub fn star_discrepancy_with_progress(
    points: &[Point],
    mut progress: impl FnMut(usize),
) -> Result<StarDiscrepancy, BoxError> {
    let n = points.len();
    if n == 0 {
        return Err(BoxError::Empty);
    }
    let xs = distinct(points.iter().map(|p| p.x()).collect());
    // Each point as (y, rank of its x among the distinct x values), in y order.
    let mut by_x: Vec<(u64, u64)> = points
        .iter()
        .map(|p| (p.x().to_bits(), p.y().to_bits()))
        .collect();
    by_x.sort_unstable();
    let mut by_y: Vec<(f64, usize)> = Vec::with_capacity(n);
    let mut rank = 0;
    for (k, &(x, y)) in by_x.iter().enumerate() {
        if k > 0 && x != by_x[k - 1].0 {
            rank += 1;
        }
        by_y.push((f64::from_bits(y), rank));
    }
    drop(by_x);
    by_y.sort_unstable_by_key(|&(y, r)| (y.to_bits(), r));
    let cn: Vec<f64> = (0..=n).map(|c| c as f64 / n as f64).collect();
    let mut tr = Tracker::new(n);
    open_sweep(&by_y, &xs, &cn, &mut tr, &mut progress);
    closed_sweep(&by_y, &xs, &cn, &mut tr, &mut progress);
    let worst = tr.finish();
    Ok(StarDiscrepancy {
        n,
        value_f64: geom_predicates::exact::to_f64(&worst.value),
        value: worst.value.clone(),
        worst,
    })
}

/// How often (in points) the sweeps report progress.
const PROGRESS_EVERY: usize = 1 << 14;

fn open_sweep(
    by_y: &[(f64, usize)],
    xs: &[f64],
    cn: &[f64],
    tr: &mut Tracker,
    progress: &mut impl FnMut(usize),
) {
    let mut a = xs.to_vec();
    if *a.last().expect("n > 0") < 1.0 {
        a.push(1.0);
    }
    let m = a.len();
    let mut k = Kinetic::new(a.clone(), by_y.len(), false);
    let offer = |k: &Kinetic, b: f64, tr: &mut Tracker| {
        let (i, w) = k.winner();
        let c = (-w) as usize;
        // x b and c / N rounded, one subtraction, all in [-1, 1]: within 3 * 2^-54.
        tr.offer(a[i] * b - cn[c], a[i], b, BoxKind::Open, c);
    };
    let mut i = 0;
    while i < by_y.len() {
        let b = by_y[i].0;
        k.advance(b);
        offer(&k, b, tr);
        while i < by_y.len() && by_y[i].0 == b {
            // The a > p: from the rank of p on (a holds the distinct x values first).
            k.add(by_y[i].1 + 1, m, -1);
            i += 1;
            if i % PROGRESS_EVERY == 0 {
                progress(i);
            }
        }
    }
    if by_y[by_y.len() - 1].0 < 1.0 {
        k.advance(1.0);
        offer(&k, 1.0, tr);
    }
}

fn closed_sweep(
    by_y: &[(f64, usize)],
    xs: &[f64],
    cn: &[f64],
    tr: &mut Tracker,
    progress: &mut impl FnMut(usize),
) {
    // Lines g_a(b) = c'_a / N - a b by increasing slope -a: a decreasing.
    let a: Vec<f64> = xs.iter().rev().copied().collect();
    let s: Vec<f64> = a.iter().map(|&v| -v).collect();
    let n = by_y.len();
    let mut k = Kinetic::new(s, n, true);
    let mut i = 0;
    while i < n {
        let b = by_y[i].0;
        k.advance(b);
        while i < n && by_y[i].0 == b {
            // The a >= p: a prefix of the decreasing a, up to p's position.
            k.add(0, a.len() - by_y[i].1, 1);
            i += 1;
            if i % PROGRESS_EVERY == 0 {
                progress(n + i);
            }
        }
        let (j, w) = k.winner();
        let c = w as usize;
        tr.offer(cn[c] - a[j] * b, a[j], b, BoxKind::Closed, c);
    }
    progress(2 * n);
}
