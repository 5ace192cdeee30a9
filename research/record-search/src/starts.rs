//! Structured starts for the searches: rotated and sheared lattices cut to exactly `N` points,
//! optionally jittered.
//!
//! A lattice `{c + i e1 + j e2}` with `e1 = h R(angle) (1, 0)` and `e2 = h R(angle) (shear,
//! aspect)` has density `1 / (h^2 aspect)`; [`lattice`] keeps its points in `[0, 1)^2` and
//! chooses `h` (by bisection) and the offset `c` (from the seed) so that exactly `N` remain. The
//! square grid is `angle = 0, shear = 0, aspect = 1`; the hexagonal lattice `shear = 1/2,
//! aspect = sqrt(3)/2`.
//!
//! Every lattice has rows of about `sqrt(N)` collinear points along its short vectors, and a line
//! through a row of `k` points has `d >= k / (2N)` (the row counts on one side of it and not on
//! the other), so an unperturbed lattice stays at order `N^-1/2` whatever its angle. `jitter`
//! moves each point uniformly within `jitter` times its lattice cell (`u1 e1 + u2 e2`, `u1, u2`
//! uniform in `(-jitter/2, jitter/2)`), reflected at the square's edges, which breaks the rows:
//! `jitter = 1` is a jittered (stratified) sample of the rotated lattice's cells. Coordinates are
//! rounded to multiples of `2^-30`, so they are exact and short.
//!
//! ```
//! let pts = record_search::starts::lattice(100, 0.3, 0.0, 1.0, 0.5, 7).unwrap();
//! assert_eq!(pts.len(), 100);
//! ```

use crate::SearchError;
use geom_predicates::Point;
use pattern_search::rng::SearchRng;

/// `n` points of the lattice of `angle` (radians), `shear` and `aspect`, jittered by `jitter` in
/// `[0, 1]`, offset and jitter drawn from `seed` (module doc).
///
/// # Errors
/// [`SearchError::EmptyPattern`] for `n = 0`; [`SearchError::InvalidParameter`] for `aspect` not
/// positive, `jitter` outside `[0, 1]`, non-finite parameters, or when no offset among the 100
/// tried gives exactly `n` points (a lattice whose points enter the square in large groups).
pub fn lattice(
    n: usize,
    angle: f64,
    shear: f64,
    aspect: f64,
    jitter: f64,
    seed: u64,
) -> Result<Vec<Point>, SearchError> {
    if n == 0 {
        return Err(SearchError::EmptyPattern);
    }
    if !(angle.is_finite() && shear.is_finite() && aspect.is_finite() && aspect > 0.0) {
        return Err(SearchError::invalid(
            "angle and shear",
            "must be finite and aspect finite and > 0",
        ));
    }
    if !(0.0..=1.0).contains(&jitter) {
        return Err(SearchError::invalid("jitter", "must be in [0, 1]"));
    }
    let (c, s) = (angle.cos(), angle.sin());
    let rot = |x: f64, y: f64| (c * x - s * y, s * x + c * y);
    let b1 = rot(1.0, 0.0);
    let b2 = rot(shear, aspect);
    let mut rng = SearchRng::from_seed(seed);
    for _ in 0..100 {
        let (o1, o2) = (rng.unit(), rng.unit());
        let points_at = |h: f64| lattice_points(h, b1, b2, (o1, o2), aspect);
        // Bisection on h: points_at(lo) has at least n points, points_at(hi) fewer.
        let h0 = 1.0 / (n as f64 * aspect).sqrt();
        let (mut lo, mut hi) = (0.5 * h0, 2.0 * h0);
        if points_at(lo).len() < n || points_at(hi).len() >= n {
            continue;
        }
        for _ in 0..80 {
            let mid = 0.5 * (lo + hi);
            if points_at(mid).len() >= n {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        let cells = points_at(lo);
        if cells.len() != n {
            continue;
        }
        let scale = (1u64 << 30) as f64;
        let reflect = |v: f64| {
            let v = if v < 0.0 { -v } else { v };
            let v = if v > 1.0 { 2.0 - v } else { v };
            ((v * scale).round() / scale).clamp(0.0, 1.0)
        };
        let pts = cells
            .iter()
            .map(|&(x, y)| {
                let u1 = jitter * (rng.unit() - 0.5);
                let u2 = jitter * (rng.unit() - 0.5);
                let px = x + lo * (u1 * b1.0 + u2 * b2.0);
                let py = y + lo * (u1 * b1.1 + u2 * b2.1);
                Point::new(reflect(px), reflect(py)).expect("reflected into [0, 1]")
            })
            .collect();
        return Ok(pts);
    }
    Err(SearchError::NoLatticeOffset)
}

/// The points `h ((i + o1) b1 + (j + o2) b2)` in `[0, 1)^2`, for the `i, j` that can reach it.
fn lattice_points(
    h: f64,
    b1: (f64, f64),
    b2: (f64, f64),
    o: (f64, f64),
    aspect: f64,
) -> Vec<(f64, f64)> {
    // |i b1 + j b2| <= sqrt(2) / h is needed to land in the square (from the origin, a corner),
    // and the basis is no worse conditioned than its Gram matrix says.
    let det = (b1.0 * b2.1 - b1.1 * b2.0).abs().max(1e-12 * aspect);
    let len = (b1.0.hypot(b1.1)).max(b2.0.hypot(b2.1));
    let reach = (2.0f64.sqrt() / h * len / det).ceil() as i64 + 2;
    let mut out = Vec::new();
    for i in -reach..=reach {
        for j in -reach..=reach {
            let (a, b) = (i as f64 + o.0, j as f64 + o.1);
            let x = h * (a * b1.0 + b * b2.0);
            let y = h * (a * b1.1 + b * b2.1);
            if (0.0..1.0).contains(&x) && (0.0..1.0).contains(&y) {
                out.push((x, y));
            }
        }
    }
    out
}
