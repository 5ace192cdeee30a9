//! Liang-Barsky clipping of a line to the unit square, in f64, for drawing and for drawing
//! random lines: nothing exact is decided from it.
//!
//! The line is `p + t d`; the result is the parameter interval `[t0, t1]` of its part inside
//! `[0, 1]^2`. O(1).

/// The parameters `(t0, t1)` with `t0 <= t1` between which `p + t d` lies in the unit square,
/// or `None` when the line misses it. A zero direction component keeps the line parallel to
/// that axis: inside iff the coordinate of `p` is in `[0, 1]`.
pub(crate) fn clip_to_unit_square(p: (f64, f64), d: (f64, f64)) -> Option<(f64, f64)> {
    let (mut t0, mut t1) = (f64::NEG_INFINITY, f64::INFINITY);
    for (d, lo, hi) in [(d.0, -p.0, 1.0 - p.0), (d.1, -p.1, 1.0 - p.1)] {
        if d != 0.0 {
            let (u, v) = (lo / d, hi / d);
            t0 = t0.max(u.min(v));
            t1 = t1.min(u.max(v));
        } else if lo > 0.0 || hi < 0.0 {
            return None;
        }
    }
    (t0 <= t1).then_some((t0, t1))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn diagonal_vertical_and_missing_lines() {
        assert_eq!(
            clip_to_unit_square((0.25, 0.25), (0.25, 0.25)),
            Some((-1.0, 3.0))
        );
        assert_eq!(
            clip_to_unit_square((0.3, 0.2), (0.0, 0.7)),
            Some((-0.2 / 0.7, 0.8 / 0.7))
        );
        assert_eq!(clip_to_unit_square((1.5, 0.5), (0.0, 1.0)), None);
        assert_eq!(clip_to_unit_square((0.0, 3.0), (1.0, 1.0)), None);
    }
}
