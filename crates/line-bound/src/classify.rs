//! The hot loop: classifying points against one line of a cell, with a proven float margin.
//!
//! The points of a cell are kept as flat arrays (`xs`, `ys`, `ws`: structure of arrays) in
//! the frame of the cell's family. Splitting a cell halves one side; the lower half keeps the
//! parent's lowest line and gets a new highest line, the upper half the reverse. So each child
//! tests every undecided point of the parent against ONE line `y = a + s x`:
//! [`Soa::keep_not_above`] drops the points proven strictly above it (for the lower child),
//! [`Soa::keep_not_below`] drops and weighs the points proven strictly below it (for the upper
//! child).
//! Both compact branch-free into a destination slice.
//!
//! # The margin
//! `a` and `s` are exact (`a` a cell corner, `s` a difference of two corners, see
//! [`cell`](crate::cell)), `|a| <= 2`, `|s| <= 3`, `x` in `[0, 1]`, so `t = a + s x` has
//! `|t| <= 2` on the square. The computed `fl(a + fl(s x))` has error at most
//! `|s x| u + |t + s x d| u + eta <= 3u + 2.01u + eta < 6u` (`u = 2^-53`, `eta` the underflow
//! of `s x`, below `2^-1074`). Rounding is monotone and exact on representable values, so
//! `fl(y - fl(t)) > MARGIN = 8u` implies `y - fl(t) > 8u` and hence `y - t > 2u > 0`: the point
//! is strictly above the line. Likewise `fl(fl(t) - y) > MARGIN` proves it strictly below. A
//! point within the margin stays undecided, which is always safe (it only loosens the bound).

use std::ops::Range;

/// A line `y = a + s x` of a cell's frame, as `(a, s)`: its height at `x = 0` and its slope
/// ([`Cell::low_line`](crate::cell::Cell::low_line), [`high_line`](crate::cell::Cell::high_line)).
pub type Line = (f64, f64);

/// The float margin of a proven strict side (module doc): `8 * 2^-53`.
pub const MARGIN: f64 = 8.0 * (f64::EPSILON / 2.0);

/// Points as three parallel arrays.
#[derive(Clone, Debug, Default)]
pub struct Soa {
    /// x coordinates in the frame.
    pub xs: Vec<f64>,
    /// y coordinates in the frame.
    pub ys: Vec<f64>,
    /// Weights (multiplicities).
    pub ws: Vec<u32>,
}

impl Soa {
    /// The number of points.
    pub fn len(&self) -> usize {
        self.xs.len()
    }

    /// True when there are none.
    pub fn is_empty(&self) -> bool {
        self.xs.is_empty()
    }

    /// Appends one point.
    pub fn push(&mut self, x: f64, y: f64, w: u32) {
        self.xs.push(x);
        self.ys.push(y);
        self.ws.push(w);
    }

    /// Grows (with zeros) or shrinks to `len` points.
    pub fn resize(&mut self, len: usize) {
        self.xs.resize(len, 0.0);
        self.ys.resize(len, 0.0);
        self.ws.resize(len, 0);
    }

    /// Copies the points `src..src + len` to `dst..` (the ranges may overlap).
    pub fn copy_within(&mut self, src: usize, len: usize, dst: usize) {
        self.xs.copy_within(src..src + len, dst);
        self.ys.copy_within(src..src + len, dst);
        self.ws.copy_within(src..src + len, dst);
    }

    /// Copies the points `src` that are NOT proven strictly above the `line`, `y = a + s x`,
    /// to `dst..` (with `dst >= src.end`, and room for `src.len()` points there); returns how
    /// many, and the total weight of those proven above.
    #[inline]
    pub fn keep_not_above(&mut self, src: Range<usize>, dst: usize, line: Line) -> (usize, u64) {
        keep_undecided::<true>(self, src, dst, line)
    }

    /// Copies the points `src` NOT proven strictly below the `line` to `dst..` (as
    /// [`keep_not_above`](Soa::keep_not_above)); returns how many, and the total weight of those
    /// proven below.
    #[inline]
    pub fn keep_not_below(&mut self, src: Range<usize>, dst: usize, line: Line) -> (usize, u64) {
        keep_undecided::<false>(self, src, dst, line)
    }
}

/// The one compaction loop: drops the points proven strictly above the line (`ABOVE`) or
/// strictly below it (`!ABOVE`), by the margin of the module doc, and weighs them. The side is a
/// constant, so each instance is a branch-free loop.
#[inline(always)]
fn keep_undecided<const ABOVE: bool>(
    soa: &mut Soa,
    src: Range<usize>,
    dst: usize,
    (a, s): Line,
) -> (usize, u64) {
    // A start and a length by subtraction: `src.len()` (the iterator's length) instead cost
    // about 15% of a whole single-threaded search (measured with the `engines` example).
    let (src, len) = (src.start, src.end - src.start);
    let (sx, dx) = soa.xs.split_at_mut(dst);
    let (sy, dy) = soa.ys.split_at_mut(dst);
    let (sw, dw) = soa.ws.split_at_mut(dst);
    let (sx, sy, sw) = (
        &sx[src..src + len],
        &sy[src..src + len],
        &sw[src..src + len],
    );
    let (dx, dy, dw) = (&mut dx[..len], &mut dy[..len], &mut dw[..len]);
    let mut k = 0;
    let mut dropped_w = 0u64;
    for i in 0..len {
        let (x, y) = (sx[i], sy[i]);
        let decided = if ABOVE {
            y - (a + s * x) > MARGIN
        } else {
            (a + s * x) - y > MARGIN
        };
        dx[k] = x;
        dy[k] = y;
        dw[k] = sw[i];
        k += usize::from(!decided);
        dropped_w += u64::from(sw[i]) * u64::from(decided);
    }
    (k, dropped_w)
}

#[cfg(test)]
mod tests {
    use super::*;
    use geom_predicates::exact::rational;

    /// The exact side: +1 above `y = a + s x`, -1 below, 0 on.
    fn exact_side(x: f64, y: f64, a: f64, s: f64) -> i32 {
        let d = rational(y) - (rational(a) + rational(s) * rational(x));
        d.cmp(&num_rational::BigRational::from_integer(0.into())) as i32
    }

    #[test]
    fn proven_sides_are_exact_sides() {
        let mut soa = Soa::default();
        let mut seed = 99u64;
        let mut lines = vec![];
        for _ in 0..400 {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            let x = (seed >> 11) as f64 / (1u64 << 53) as f64;
            let a = -1.0 + 3.0 * ((seed >> 30) % 1024) as f64 / 1024.0;
            let s = ((seed >> 40) % 64) as f64 / 32.0 - 1.0;
            // Points exactly on the line and a few ulps off, plus random heights.
            let on = a + s * x;
            for y in [on, on.next_up(), on.next_down(), x, 1.0 - x, 0.0, 1.0] {
                if (0.0..=1.0).contains(&y) {
                    soa.push(x, y, 1);
                    lines.push((a, s));
                }
            }
        }
        let n = soa.len();
        for (i, &(a, s)) in lines.iter().enumerate() {
            soa.resize(n + 1);
            let (x, y) = (soa.xs[i], soa.ys[i]);
            let (kept_a, wa) = soa.keep_not_above(i..i + 1, n, (a, s));
            let (kept_b, w) = soa.keep_not_below(i..i + 1, n, (a, s));
            let side = exact_side(x, y, a, s);
            if kept_a == 0 {
                assert_eq!(side, 1, "({x}, {y}) against {a} + {s} x");
                assert_eq!(wa, 1);
            }
            if kept_b == 0 {
                assert_eq!(side, -1, "({x}, {y}) against {a} + {s} x");
                assert_eq!(w, 1);
            }
            if side == 0 {
                assert_eq!((kept_a, kept_b), (1, 1));
            }
            soa.resize(n);
        }
    }
}
