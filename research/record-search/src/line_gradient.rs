//! First-order changes of a line's area and of an orientation when the points that define them
//! move: the linear model behind [`minimax`](crate::minimax()) proposals.
//!
//! Everything here is `f64` and only proposes moves; no decision is taken on these values (every
//! proposed pattern is evaluated exactly).

use geom_predicates::Point;

/// The chord of the line `a + t (b - a)` inside the unit square, as the parameter interval
/// `[t0, t1]` (`None` when the line misses the square's interior).
fn chord(a: Point, b: Point) -> Option<(f64, f64)> {
    let (mut t0, mut t1) = (f64::NEG_INFINITY, f64::INFINITY);
    for (p, d) in [(a.x(), b.x() - a.x()), (a.y(), b.y() - a.y())] {
        if d == 0.0 {
            if !(0.0..=1.0).contains(&p) {
                return None;
            }
            continue;
        }
        let (lo, hi) = ((0.0 - p) / d, (1.0 - p) / d);
        t0 = t0.max(lo.min(hi));
        t1 = t1.min(lo.max(hi));
    }
    (t0 < t1).then_some((t0, t1))
}

/// `perp(b - a)`: `b - a` turned a quarter counter-clockwise (the left normal times `|b - a|`).
fn perp(a: Point, b: Point) -> [f64; 2] {
    [-(b.y() - a.y()), b.x() - a.x()]
}

/// The gradient of the area strictly left of the directed line `a -> b` with respect to `a` and
/// to `b`, the line turning with its two points.
///
/// Moving `a` by `da` and `b` by `db` moves the chord's point at parameter `t` by
/// `(1 - t) da + t db`; its component along the left normal, integrated over the chord, is the
/// area lost on the left. With the chord at `t` in `[t0, t1]`:
/// `grad_a = -(I0 - I1) perp(b - a)`, `grad_b = -I1 perp(b - a)`, where `I0 = t1 - t0` and
/// `I1 = (t1^2 - t0^2) / 2`.
pub(crate) fn area_gradient_pivot(a: Point, b: Point) -> ([f64; 2], [f64; 2]) {
    let Some((t0, t1)) = chord(a, b) else {
        return ([0.0; 2], [0.0; 2]);
    };
    let (i0, i1) = (t1 - t0, 0.5 * (t1 * t1 - t0 * t0));
    let n = perp(a, b);
    (
        [-(i0 - i1) * n[0], -(i0 - i1) * n[1]],
        [-i1 * n[0], -i1 * n[1]],
    )
}

/// The gradient of the area left of `a -> b` with respect to a point of the line when the line
/// keeps its direction (a translation): `-(t1 - t0) perp(b - a)`. This is the first-order change
/// of a line whose direction is stationary (a special slope) or fixed (a vertical).
pub(crate) fn area_gradient_translation(a: Point, b: Point) -> [f64; 2] {
    let Some((t0, t1)) = chord(a, b) else {
        return [0.0; 2];
    };
    let n = perp(a, b);
    [-(t1 - t0) * n[0], -(t1 - t0) * n[1]]
}

/// `orient(a, b, k) = (b - a) x (k - a)` in `f64`, with its gradient with respect to `a`, `b` and
/// `k`.
pub(crate) fn orientation_gradient(a: Point, b: Point, k: Point) -> (f64, [[f64; 2]; 3]) {
    let (ax, ay, bx, by, kx, ky) = (a.x(), a.y(), b.x(), b.y(), k.x(), k.y());
    let f = (bx - ax) * (ky - ay) - (by - ay) * (kx - ax);
    (
        f,
        [[by - ky, kx - bx], [ky - ay, ax - kx], [ay - by, bx - ax]],
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use geom_predicates::area_left_f64;

    fn p(x: f64, y: f64) -> Point {
        Point::new(x, y).unwrap()
    }

    /// Central differences of the float area, against the formulas.
    /// `q` moved by `s` along the axis (0: x, 1: y).
    fn shifted(q: Point, axis: usize, s: f64) -> Point {
        if axis == 0 {
            p(q.x() + s, q.y())
        } else {
            p(q.x(), q.y() + s)
        }
    }

    #[test]
    fn the_gradients_match_central_differences() {
        let h = 1e-7;
        let lines = [
            (p(0.2, 0.3), p(0.7, 0.45)),
            (p(0.9, 0.1), p(0.15, 0.8)),
            (p(0.5, 0.05), p(0.52, 0.9)),
            (p(0.1, 0.1), p(0.3, 0.2)),
        ];
        for (a, b) in lines {
            let (ga, gb) = area_gradient_pivot(a, b);
            let gt = area_gradient_translation(a, b);
            for axis in 0..2 {
                let shift = |q: Point, s: f64| shifted(q, axis, s);
                let da =
                    (area_left_f64(shift(a, h), b) - area_left_f64(shift(a, -h), b)) / (2.0 * h);
                let db =
                    (area_left_f64(a, shift(b, h)) - area_left_f64(a, shift(b, -h))) / (2.0 * h);
                let both = (area_left_f64(shift(a, h), shift(b, h))
                    - area_left_f64(shift(a, -h), shift(b, -h)))
                    / (2.0 * h);
                assert!(
                    (da - ga[axis]).abs() < 1e-6,
                    "{a:?} {b:?} {axis}: {da} {}",
                    ga[axis]
                );
                assert!(
                    (db - gb[axis]).abs() < 1e-6,
                    "{a:?} {b:?} {axis}: {db} {}",
                    gb[axis]
                );
                assert!(
                    (both - gt[axis]).abs() < 1e-6,
                    "{a:?} {b:?} {axis}: {both} {}",
                    gt[axis]
                );
            }
        }
    }

    #[test]
    fn the_orientation_gradient_matches_central_differences() {
        let (a, b, k) = (p(0.2, 0.3), p(0.7, 0.45), p(0.4, 0.9));
        let (f, g) = orientation_gradient(a, b, k);
        let orient = |a: Point, b: Point, k: Point| orientation_gradient(a, b, k).0;
        // (b - a) x (k - a) = 0.5 * 0.6 - 0.15 * 0.2.
        assert!((f - 0.27).abs() < 1e-15, "{f}");
        let h = 1e-6;
        for axis in 0..2 {
            let e = |q: Point, s: f64| shifted(q, axis, s);
            let d = [
                (orient(e(a, h), b, k) - orient(e(a, -h), b, k)) / (2.0 * h),
                (orient(a, e(b, h), k) - orient(a, e(b, -h), k)) / (2.0 * h),
                (orient(a, b, e(k, h)) - orient(a, b, e(k, -h))) / (2.0 * h),
            ];
            for (i, (di, gi)) in d.iter().zip(&g).enumerate() {
                assert!((di - gi[axis]).abs() < 1e-8, "{i} {axis}");
            }
        }
    }
}
