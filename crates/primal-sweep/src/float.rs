//! The honest float engine: the radial sweep of [`sweep`](crate::sweep) written the way a user
//! would write it with plain `f64`, with no filter and no exact fallback. It exists to be
//! measured, not trusted.
//!
//! What differs from the exact sweep: directions are ordered by `atan2` of the rounded vector and
//! grouped only when the rounded angles are equal (so collinear points whose angles round apart
//! are counted on the wrong side of each other); the area comes from the slope-intercept closed
//! form `(h(m + b) - h(b)) / m` evaluated in `f64` (the kernel's unproven
//! [`area_left_closed_form_f64`], which loses accuracy for tiny and huge slopes); and the maximum
//! is taken on the rounded values. The result is an f64 value and the line it chose; its count
//! is the engine's own claim, which may be wrong.

use crate::Multiset;
use edge_core::{CandidateKind, EngineError};
use geom_predicates::area::area_left_closed_form_f64;
use geom_predicates::{Point, special_chords};

/// What the float engine returns: its value, the line it chose, and its own (unverified) claims.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FloatLine {
    /// Number of points.
    pub n: usize,
    /// The engine's value of the edge discrepancy.
    pub value: f64,
    /// Two points on the chosen line.
    pub through: [Point; 2],
    /// The count the engine believes is left of `through[0] -> through[1]` (with the line if
    /// `counts_on_line`).
    pub count: usize,
    /// Whether that count includes the points on the line.
    pub counts_on_line: bool,
    /// The engine's f64 area left of the line.
    pub area: f64,
    /// The candidate kind.
    pub kind: CandidateKind,
}

struct Dir {
    q: Point,
    angle: f64,
    flipped: bool,
    weight: u32,
    kind: CandidateKind,
}

/// The float radial sweep: O(N^2 log N), every decision on rounded values.
pub fn float_sweep(points: &[Point]) -> Result<FloatLine, EngineError> {
    float_sweep_with_progress(points, |_, _| {})
}

/// [`float_sweep`], calling `progress(done, total)` after each pivot, with `done` the distinct
/// pivots swept and `total` all of them (each costs the same O(N log N) sort, so the fraction
/// done is the fraction of the time): `done` strictly increases and equals `total` exactly
/// once, in the last call.
///
/// # Errors
/// As [`float_sweep`]; then `progress` is not called.
///
/// ```
/// use geom_predicates::Point;
/// let p = |x, y| Point::new(x, y).unwrap();
/// let pts = [p(0.25, 0.5), p(0.75, 0.5), p(0.75, 0.5)];
/// let mut reports = Vec::new();
/// let record = |done, total| reports.push((done, total));
/// let f = primal_sweep::float_sweep_with_progress(&pts, record).unwrap();
/// assert_eq!(reports, [(1, 2), (2, 2)]); // two distinct pivots
/// assert_eq!(f, primal_sweep::float_sweep(&pts).unwrap());
/// ```
pub fn float_sweep_with_progress(
    points: &[Point],
    mut progress: impl FnMut(u64, u64),
) -> Result<FloatLine, EngineError> {
    if points.is_empty() {
        return Err(EngineError::EmptyInput);
    }
    EngineError::check_count(points.len())?;
    let set = Multiset::new(points);
    let n = set.len();
    let nf = n as f64;
    let mut best: Option<FloatLine> = None;
    let mut consider = |through: [Point; 2], open: usize, closed: usize, kind| {
        let area = area_left_closed_form_f64(through[0], through[1]);
        let (lo, hi) = (area - open as f64 / nf, closed as f64 / nf - area);
        let (value, count, counts_on_line) = if hi > lo {
            (hi, closed, true)
        } else {
            (lo, open, false)
        };
        if best.is_none_or(|b| value > b.value) {
            best = Some(FloatLine {
                n,
                value,
                through,
                count,
                counts_on_line,
                area,
                kind,
            });
        }
    };
    let mut dirs: Vec<Dir> = Vec::new();
    let pivots = set.distinct().len() as u64;
    for (k, &(p, mult)) in set.distinct().iter().enumerate() {
        dirs.clear();
        let mut push = |q: Point, weight: u32, kind| {
            let (vx, vy) = (q.x() - p.x(), q.y() - p.y());
            let flipped = vy < 0.0 || (vy == 0.0 && vx < 0.0);
            let (rx, ry) = if flipped { (-vx, -vy) } else { (vx, vy) };
            dirs.push(Dir {
                q,
                angle: ry.atan2(rx),
                flipped,
                weight,
                kind,
            });
        };
        for (j, &(q, m)) in set.distinct().iter().enumerate() {
            if j != k {
                push(q, m, CandidateKind::PointPair);
            }
        }
        for c in Point::CORNERS {
            if c != p {
                push(c, 0, CandidateKind::PointCorner);
            }
        }
        for (e, _) in special_chords(p) {
            push(e, 0, CandidateKind::SpecialSlope);
        }
        let v = Point::new(p.x(), if p.y() == 0.0 { 1.0 } else { 0.0 }).expect("in range");
        push(v, 0, CandidateKind::Vertical);
        dirs.sort_by(|a, b| a.angle.total_cmp(&b.angle));
        let mut left: usize = dirs
            .iter()
            .filter(|d| !d.flipped)
            .map(|d| d.weight as usize)
            .sum();
        let mut i = 0;
        while i < dirs.len() {
            let mut j = i + 1;
            while j < dirs.len() && dirs[j].angle == dirs[i].angle {
                j += 1;
            }
            let (mut on, mut leaving, mut joining) = (0, 0, 0);
            for d in &dirs[i..j] {
                on += d.weight as usize;
                if d.flipped {
                    joining += d.weight as usize;
                } else {
                    leaving += d.weight as usize;
                }
            }
            let open = left - leaving;
            let q = &dirs[i];
            let through = if q.flipped { [q.q, p] } else { [p, q.q] };
            consider(through, open, open + on + mult as usize, q.kind);
            left = open + joining;
            i = j;
        }
        progress(k as u64 + 1, pivots);
    }
    // The four edges and two diagonals, counted with the float cross product.
    for [a, b] in Point::CORNER_PAIRS {
        let (mut open, mut on) = (0, 0);
        for &p in points {
            let cross = (b.x() - a.x()) * (p.y() - a.y()) - (b.y() - a.y()) * (p.x() - a.x());
            if cross > 0.0 {
                open += 1;
            } else if cross == 0.0 {
                on += 1;
            }
        }
        consider([a, b], open, open + on, CandidateKind::CornerPair);
    }
    Ok(best.expect("at least the corner lines were considered"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn float_engine_is_close_on_easy_input_and_honest_about_its_claims() {
        let pts: Vec<Point> = [(0.13, 0.71), (0.52, 0.33), (0.91, 0.64), (0.37, 0.08)]
            .iter()
            .map(|&(x, y)| Point::new(x, y).unwrap())
            .collect();
        let exact = crate::sweep(&pts).unwrap().certificate.value;
        let f = float_sweep(&pts).unwrap();
        let exact_f = geom_predicates::exact::to_f64(&exact);
        assert!(
            (f.value - exact_f).abs() < 1e-12,
            "{} vs {exact_f}",
            f.value
        );
        assert_eq!(f.n, 4);
    }

    #[test]
    fn progress_is_monotone_and_reaches_the_total_once_at_the_end() {
        let mut pts = sampling_patterns::uniform(60, 3);
        pts.extend_from_within(..10); // duplicates are not pivots of their own
        let mut reports = Vec::new();
        let f = float_sweep_with_progress(&pts, |done, total| reports.push((done, total))).unwrap();
        assert_eq!(f, float_sweep(&pts).unwrap());
        assert_eq!(reports.len(), 60);
        assert!(reports.iter().all(|&(_, total)| total == 60));
        assert!(reports.windows(2).all(|w| w[0].0 < w[1].0));
        assert_eq!(reports.iter().filter(|&&(d, t)| d == t).count(), 1);
        assert_eq!(reports.last(), Some(&(60, 60)));
    }
}
