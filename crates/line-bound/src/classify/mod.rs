//! The hot loop: classifying points against one line of a cell, with proven float margins.
//!
//! The points of a cell are kept as flat arrays in the frame of the cell's family: their
//! coordinates rounded to `f32` and their index in a shared [`Table`] of the exact (`f64`)
//! coordinates and weights (12 bytes a point; see [`Soa`]). Splitting a cell halves one side;
//! the lower half keeps the parent's lowest line and gets a new highest line, the upper half
//! the reverse. So each child tests every undecided point of the parent against ONE line
//! `y = a + s x`: the lower child drops the points proven strictly above its new line, the
//! upper child drops and weighs those proven strictly below its new one. [`Soa::split`] makes
//! both in one pass, compacting branch-free (the lower half in place), with the [`Kernel`] of
//! the CPU (the portable loop or AVX2, eight points a step); [`Soa::keep_not_above`] and
//! [`Soa::keep_not_below`] are the one-sided compactions of a root's points.
//!
//! Each point is decided by two filters in turn. The `f32` filter decides almost all of them
//! at eight lanes a step; a point it leaves within its margin goes to the `f64` filter on the
//! exact coordinates of the table. A point neither decides stays undecided, which is always
//! safe (it only loosens the bound; the leaves are exact).
//!
//! # The f64 margin
//! `a` and `s` are exact (`a` a cell corner, `s` a difference of two corners, see
//! [`cell`](crate::cell)), `|a| <= 2`, `|s| <= 3`, `x` in `[0, 1]`, and `t = a + s x` is a
//! height of a line of the cell (between its heights `u` and `v` in `[-1, 2]`), so `|t| <= 2`
//! on the square. The computed `fl(a + fl(s x))` has error at most
//! `|s x| u + |t + s x d| u + eta <= 3u + 2.01u + eta < 6u` (`u = 2^-53`, `eta` the underflow
//! of `s x`, below `2^-1074`). Rounding is monotone and exact on representable values, so
//! `fl(y - fl(t)) > MARGIN = 8u` implies `y - fl(t) > 8u` and hence `y - t > 2u > 0`: the point
//! is strictly above the line. Likewise `fl(fl(t) - y) > MARGIN` proves it strictly below.
//!
//! # The f32 margin
//! With `v = 2^-24` (the unit roundoff of `f32`): the stored `x' = fl32(x)`, `y' = fl32(y)` are
//! within `v/2` of `x`, `y` (values in `[0, 1]`, where the spacing of `f32` is at most `2^-24`;
//! below `2^-126` the error is at most `2^-150`); the line's `a' = fl32(a)` is within `v` of
//! `a` (`|a| <= 2`) and `s' = fl32(s)` within `2v` of `s` (`|s| <= 3`). Then
//! `|s' x' - s x| <= |s' - s| x' + |s| |x' - x| <= 2v + 1.5v`, the product's rounding adds at
//! most `3v` (`|s' x'| <= 3`), `|a' - a| <= v`, and the sum's rounding at most `2.01v` (its
//! exact value is within `10v` of `t`, `|t| <= 2`): the computed `t'` is within `9.51v` of
//! `t` (plus `2^-149` of underflow). So `fl32(y' - t') > MARGIN32 = 16v = 2^-20` gives
//! `y' - t' > 16v` (monotone rounding) and `y - t > 16v - v/2 - 9.51v - 2^-149 > 5.9v > 0`:
//! strictly above. Likewise below. When `a` and `s` are exact in `f32` (`a' = a`, `s' = s`: a
//! cell's corners at most about 22 halvings deep), the operands add only `1.5v` and the sum's
//! exact value is within `4.5v` of `t`, so `t'` is within `6.51v` of `t`, and the margin
//! `MARGIN32_EXACT = 8v` leaves `y - t > 8v - v/2 - 6.51v > 0.98v > 0` ([`margin32`] picks).
//!
//! # The two filters decide as the f64 filter alone
//! A point the `f32` filter decides has `|y - t| > 0.98v`, about `5.8e-8`, far beyond the
//! `f64` filter's `8u + 6u`: the `f64` filter decides it too, the same way. A point within the
//! `f32` margin (`|fl32(y' - t')| <= margin`) is decided by the `f64` filter alone; one
//! beyond it on the far side (`fl32(y' - t') < -margin`) is strictly on the other side, which
//! the `f64` filter cannot decide for this side either. So the decisions are exactly those of
//! the `f64` filter on every point, whatever the kernel: the counters do not depend on it.

use crate::cell::Family;
use geom_predicates::Point;
use std::ops::Range;
use std::sync::Arc;

#[cfg(target_arch = "x86_64")]
mod avx2;
mod kernel;
mod scalar;

pub use kernel::{ENV, Kernel, KernelError};

/// A line `y = a + s x` of a cell's frame, as `(a, s)`: its height at `x = 0` and its slope
/// ([`Cell::low_line`](crate::cell::Cell::low_line), [`high_line`](crate::cell::Cell::high_line)).
pub type Line = (f64, f64);

/// The f64 filter's margin of a proven strict side (module doc): `8 * 2^-53`.
pub const MARGIN: f64 = 8.0 * (f64::EPSILON / 2.0);

/// The f32 filter's margin of a proven strict side (module doc): `16 * 2^-24 = 2^-20`.
pub const MARGIN32: f32 = 16.0 * (f32::EPSILON / 2.0);

/// The f32 filter's margin for a line whose `a` and `s` are exact in `f32` (module doc): `8 *
/// 2^-24`. The corners of cells at most about 22 halvings deep are.
pub const MARGIN32_EXACT: f32 = 8.0 * (f32::EPSILON / 2.0);

/// The f32 filter's margin for `line`: [`MARGIN32_EXACT`] when its `a` and `s` round to `f32`
/// exactly, else [`MARGIN32`].
#[inline]
pub fn margin32((a, s): Line) -> f32 {
    if f64::from(a as f32) == a && f64::from(s as f32) == s {
        MARGIN32_EXACT
    } else {
        MARGIN32
    }
}

/// The exact points of one frame: coordinates and weights by index.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Table {
    /// `(x, y)` side by side: the f64 filter's one lookup per point is one cache line.
    xy: Vec<[f64; 2]>,
    ws: Vec<u32>,
    /// Every weight is 1, so a decided block's weight is its number of points.
    unit: bool,
}

impl Table {
    /// The distinct points in both frames ([`Family::frame`]): index `i` is the `i`-th point in
    /// the shallow frame, `n + i` the same point in the steep (reflected) frame.
    pub fn both_frames(distinct: &[(Point, u32)]) -> Arc<Table> {
        let mut t = Table {
            unit: distinct.iter().all(|&(_, w)| w == 1),
            ..Table::default()
        };
        for family in Family::BOTH {
            for &(p, w) in distinct {
                let q = family.frame(p);
                t.xy.push([q.x(), q.y()]);
                t.ws.push(w);
            }
        }
        Arc::new(t)
    }

    /// The point of index `i`: `(x, y, weight)`.
    #[inline]
    pub fn point(&self, i: u32) -> (f64, f64, u32) {
        let i = i as usize;
        let [x, y] = self.xy[i];
        (x, y, self.ws[i])
    }

    /// The weight of point `i` (1 without a lookup when every weight is 1).
    #[inline]
    pub fn weight(&self, i: u32) -> u64 {
        if self.unit {
            1
        } else {
            u64::from(self.ws[i as usize])
        }
    }

    /// The f64 filter (module doc) on point `i`: proven strictly above the `line` (`ABOVE`), or
    /// strictly below it.
    #[inline]
    pub(crate) fn decides<const ABOVE: bool>(&self, i: u32, (a, s): Line) -> bool {
        let [x, y] = self.xy[i as usize];
        if ABOVE {
            y - (a + s * x) > MARGIN
        } else {
            (a + s * x) - y > MARGIN
        }
    }

    /// The total weight of the points whose indices are `ids[j]` for the set bits `j` of
    /// `mask`.
    #[inline]
    pub(crate) fn weight_of(&self, ids: &[u32], mask: u32) -> u64 {
        if self.unit {
            return u64::from(mask.count_ones());
        }
        let (mut m, mut w) = (mask, 0u64);
        while m != 0 {
            w += u64::from(self.ws[ids[m.trailing_zeros() as usize] as usize]);
            m &= m - 1;
        }
        w
    }
}

/// The points of a cell as parallel arrays: `f32` coordinates for the first filter and the
/// index of each point in the shared exact [`Table`]; and the kernel that classifies them.
///
/// Invariants: `xs[i] = fl32(table.x(ids[i]))`, `ys[i] = fl32(table.y(ids[i]))` for every `i`
/// below [`Soa::len`] (every operation keeps the three arrays in step), and the kernel is one
/// this CPU runs (checked when the Soa is made).
#[derive(Clone, Debug, Default)]
pub struct Soa {
    kernel: Kernel,
    table: Arc<Table>,
    xs: Vec<f32>,
    ys: Vec<f32>,
    ids: Vec<u32>,
}

impl Soa {
    /// No points, classified by `kernel` (the table is adopted from the first
    /// [`append`](Soa::append)).
    pub fn new(kernel: Kernel) -> Soa {
        Soa {
            kernel: kernel.or_scalar(),
            ..Soa::default()
        }
    }

    /// The points `(x, y, weight)` (frame coordinates in `[0, 1]`), classified by `kernel`.
    ///
    /// # Panics
    /// With more than `u32::MAX` points (the engines refuse those first).
    pub fn from_points(kernel: Kernel, points: impl IntoIterator<Item = (f64, f64, u32)>) -> Soa {
        let mut t = Table {
            unit: true,
            ..Table::default()
        };
        for (x, y, w) in points {
            t.xy.push([x, y]);
            t.ws.push(w);
            t.unit &= w == 1;
        }
        let n = u32::try_from(t.xy.len()).expect("at most u32::MAX points");
        Soa {
            kernel: kernel.or_scalar(),
            xs: t.xy.iter().map(|p| p[0] as f32).collect(),
            ys: t.xy.iter().map(|p| p[1] as f32).collect(),
            ids: (0..n).collect(),
            table: Arc::new(t),
        }
    }

    /// Every point of a [`Table::both_frames`] in the frame of `family`.
    ///
    /// # Panics
    /// With more than `u32::MAX / 2` distinct points.
    pub fn for_family(kernel: Kernel, table: &Arc<Table>, family: Family) -> Soa {
        let n = table.xy.len() / 2;
        let start = match family {
            Family::Shallow => 0,
            Family::Steep => n,
        };
        let ids = start..start + n;
        Soa {
            kernel: kernel.or_scalar(),
            xs: table.xy[ids.clone()].iter().map(|p| p[0] as f32).collect(),
            ys: table.xy[ids.clone()].iter().map(|p| p[1] as f32).collect(),
            ids: ids
                .map(|i| u32::try_from(i).expect("at most u32::MAX / 2 distinct points"))
                .collect(),
            table: Arc::clone(table),
        }
    }

    /// Appends the points of `other`, which shares this Soa's table (or this Soa is empty and
    /// adopts `other`'s).
    ///
    /// # Panics
    /// If the tables differ (a bug: one search has one table).
    pub fn append(&mut self, other: &Soa) {
        if self.is_empty() {
            self.table = Arc::clone(&other.table);
            self.xs.clear();
            self.ys.clear();
            self.ids.clear();
        }
        assert!(
            Arc::ptr_eq(&self.table, &other.table),
            "bug: points of two tables in one arena"
        );
        self.xs.extend_from_slice(&other.xs);
        self.ys.extend_from_slice(&other.ys);
        self.ids.extend_from_slice(&other.ids);
    }

    /// The points `range` as a Soa of their own (sharing the table).
    pub fn slice(&self, range: Range<usize>) -> Soa {
        Soa {
            kernel: self.kernel,
            table: Arc::clone(&self.table),
            xs: self.xs[range.clone()].to_vec(),
            ys: self.ys[range.clone()].to_vec(),
            ids: self.ids[range].to_vec(),
        }
    }

    /// The kernel that classifies the points: the one asked for, or the scalar loop where this
    /// CPU cannot run it.
    pub fn kernel(&self) -> Kernel {
        self.kernel
    }

    /// The exact point at position `i`: `(x, y, weight)`.
    #[inline]
    pub fn point(&self, i: usize) -> (f64, f64, u32) {
        self.table.point(self.ids[i])
    }

    /// The number of points.
    pub fn len(&self) -> usize {
        self.xs.len()
    }

    /// True when there are none.
    pub fn is_empty(&self) -> bool {
        self.xs.is_empty()
    }

    /// Grows (with copies of the table's first point, kept consistent) or shrinks to `len`.
    pub fn resize(&mut self, len: usize) {
        let (x, y) = self
            .table
            .xy
            .first()
            .map_or((0.0, 0.0), |p| (p[0] as f32, p[1] as f32));
        self.xs.resize(len, x);
        self.ys.resize(len, y);
        self.ids.resize(len, 0);
    }

    /// Copies the points `src..src + len` to `dst..` (the ranges may overlap; the arrays grow
    /// as needed).
    pub fn copy_within(&mut self, src: usize, len: usize, dst: usize) {
        if self.xs.len() < dst + len {
            self.resize(dst + len);
        }
        self.xs.copy_within(src..src + len, dst);
        self.ys.copy_within(src..src + len, dst);
        self.ids.copy_within(src..src + len, dst);
    }

    /// Copies the points `src` that are NOT proven strictly above the `line`, `y = a + s x`,
    /// to `dst..`, in place or lower (`dst <= src.start`: the [`PAD`] points after the source
    /// are overwritten) or above the source (`dst >= src.end`; the arrays grow as needed);
    /// returns how many, and the total weight of those proven above.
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

impl Soa {
    /// Both halves of a split in one pass over the points `src`: the low half keeps those not
    /// proven strictly above `lo_line` (compacted in place, from `src.start`: the [`PAD`]
    /// points after the source are overwritten), the high half those not proven strictly below
    /// `hi_line` (from `hi_dst >= src.end + PAD`; the arrays grow as needed). Returns each
    /// half's count and the weight it dropped: the same as [`keep_not_below`](Soa::keep_not_below)
    /// to `hi_dst` and then [`keep_not_above`](Soa::keep_not_above) in place, reading each
    /// point once.
    pub fn split(
        &mut self,
        src: Range<usize>,
        (lo_line, hi_line): (Line, Line),
        hi_dst: usize,
    ) -> [(usize, u64); 2] {
        let (src, len) = (src.start, src.end - src.start);
        assert!(
            src + len + PAD <= hi_dst,
            "bug: a split's high half onto its source"
        );
        if self.xs.len() < hi_dst + len + PAD {
            self.resize(hi_dst + len + PAD);
        }
        let table = &*self.table;
        let arrays = (&mut self.xs[..], &mut self.ys[..], &mut self.ids[..]);
        let lines = (lo_line, hi_line);
        match self.kernel {
            Kernel::Scalar => scalar::split(arrays, (src, len, hi_dst), lines, table),
            #[cfg(target_arch = "x86_64")]
            Kernel::Avx2 => avx2::split(arrays, (src, len, hi_dst), lines, table),
            #[cfg(not(target_arch = "x86_64"))]
            Kernel::Avx2 => unreachable!("bug: the AVX2 kernel off x86-64"),
        }
    }
}

/// A whole Soa's arrays `(xs, ys, ids)`, which a kernel reads and writes by index.
pub(crate) type Arrays<'a> = (&'a mut [f32], &'a mut [f32], &'a mut [u32]);

/// The points past the end of a source or a result that a vector kernel may read and write
/// (one vector): a compaction in place overwrites up to this many points after its source.
pub const PAD: usize = 8;

/// The one-sided compaction: drops the points proven strictly above the line (`ABOVE`) or
/// strictly below it (`!ABOVE`), by the two filters of the module doc, and weighs them. Always
/// the portable loop: the search classifies through [`Soa::split`], with the Soa's kernel; this
/// runs only on a root's points, twice per search.
#[inline(always)]
fn keep_undecided<const ABOVE: bool>(
    soa: &mut Soa,
    src: Range<usize>,
    dst: usize,
    line: Line,
) -> (usize, u64) {
    // A start and a length by subtraction: `src.len()` (the iterator's length) instead cost
    // about 15% of a whole single-threaded search (measured with the `engines` example).
    let (src, len) = (src.start, src.end - src.start);
    assert!(
        dst <= src || src + len <= dst,
        "bug: a compaction onto a later part of its own source"
    );
    let room = dst.max(src) + len + PAD;
    if soa.xs.len() < room {
        soa.resize(room);
    }
    let table = &*soa.table;
    let arrays = (&mut soa.xs[..], &mut soa.ys[..], &mut soa.ids[..]);
    scalar::keep_undecided::<ABOVE>(arrays, (src, len, dst), line, table)
}

#[cfg(test)]
mod tests {
    use super::*;
    use geom_predicates::exact::rational;

    /// The exact side: +1 above `y = a + s x`, -1 below, 0 on.
    fn exact_side(x: f64, y: f64, (a, s): Line) -> i32 {
        let d = rational(y) - (rational(a) + rational(s) * rational(x));
        d.cmp(&num_rational::BigRational::from_integer(0.into())) as i32
    }

    /// The f64 filter alone, the decisions every kernel must make (module doc).
    fn f64_filter(x: f64, y: f64, (a, s): Line) -> (bool, bool) {
        (y - (a + s * x) > MARGIN, (a + s * x) - y > MARGIN)
    }

    /// Classifies every point of `points` against `line` with `kernel`, both ways (a split with
    /// `line` as both halves' line): the ids kept not above and not below it and the weights
    /// dropped, checking that the one-sided compactions give the same.
    fn run(kernel: Kernel, points: &[(f64, f64, u32)], line: Line) -> [(Vec<u32>, u64); 2] {
        let mut soa = Soa::from_points(kernel, points.iter().copied());
        let n = soa.len();
        let [(ka, wa), (kb, wb)] = soa.split(0..n, (line, line), n + PAD);
        let above = (soa.ids[..ka].to_vec(), wa);
        let below = (soa.ids[n + PAD..n + PAD + kb].to_vec(), wb);
        // The one-sided compactions (the portable loop), in place and above: the same.
        for in_place in [true, false] {
            let mut soa = Soa::from_points(kernel, points.iter().copied());
            let dst = if in_place { 0 } else { n };
            let (k, w) = soa.keep_not_above(0..n, dst, line);
            assert_eq!(
                (&soa.ids[dst..dst + k], w),
                (&above.0[..], above.1),
                "{kernel}"
            );
            let mut soa = Soa::from_points(kernel, points.iter().copied());
            let (k, w) = soa.keep_not_below(0..n, dst, line);
            assert_eq!(
                (&soa.ids[dst..dst + k], w),
                (&below.0[..], below.1),
                "{kernel}"
            );
        }
        [above, below]
    }

    /// Every kernel this CPU runs makes exactly the f64 filter's decisions, and every decision
    /// is the exact side.
    fn check(points: &[(f64, f64, u32)], line: Line) {
        let mut expect: [(Vec<u32>, u64); 2] = Default::default();
        for (i, &(x, y, w)) in points.iter().enumerate() {
            let (above, below) = f64_filter(x, y, line);
            for (side, decided) in [(0, above), (1, below)] {
                if decided {
                    expect[side].1 += u64::from(w);
                    let exact = exact_side(x, y, line);
                    assert_eq!(exact, if side == 0 { 1 } else { -1 }, "({x}, {y}) {line:?}");
                } else {
                    expect[side].0.push(i as u32);
                }
            }
        }
        for kernel in Kernel::runnable() {
            assert_eq!(run(kernel, points, line), expect, "{kernel} on {line:?}");
        }
    }

    fn lcg(seed: &mut u64) -> u64 {
        *seed = seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        *seed >> 11
    }

    #[test]
    fn every_kernel_decides_as_the_f64_filter_and_exactly() {
        let mut seed = 99u64;
        for round in 0..300 {
            let a = -1.0 + 3.0 * (lcg(&mut seed) % 1024) as f64 / 1024.0;
            let s = (lcg(&mut seed) % 4096) as f64 / 1024.0 * 1.5 - 3.0;
            let s = if a + s > 2.0 || a + s < -1.0 {
                -s / 3.0
            } else {
                s
            };
            let line = (a, s);
            let mut pts = vec![];
            // Points exactly on the line, a few ulps off, random, and on the boundary.
            for j in 0..37 {
                let x = match j % 5 {
                    0 => 0.0,
                    1 => 1.0,
                    2 => f64::from_bits(1 + lcg(&mut seed) % 8),
                    _ => lcg(&mut seed) as f64 / (1u64 << 53) as f64,
                };
                let on = a + s * x;
                let w = 1 + (round % 3) as u32 * (j as u32 % 2);
                for y in [on, on.next_up(), on.next_down(), x, 1.0 - x, 0.0, 1.0] {
                    if (0.0..=1.0).contains(&y) {
                        pts.push((x, y, w));
                    }
                }
            }
            check(&pts, line);
        }
    }

    /// Points at the edges of every margin, on both sides: `y = t +- m` for `m` at and near the
    /// f32 margins (`16 * 2^-24`, and `8 * 2^-24` for lines exact in f32: these have 20-bit
    /// fractions), the bands where the f32 filter defers (down to `5.9` and `0.98 * 2^-24`),
    /// and the f64 margin (`8 * 2^-53`), each a few ulps either way.
    #[test]
    fn points_at_the_margins_are_decided_exactly() {
        let v = f64::from(f32::EPSILON) / 2.0;
        let u = f64::EPSILON / 2.0;
        let offsets = [
            16.0 * v,
            26.0 * v,
            10.0 * v,
            8.0 * v,
            5.9 * v,
            0.98 * v,
            14.0 * u,
            8.0 * u,
            2.0 * u,
        ];
        let mut seed = 7u64;
        for _ in 0..200 {
            let a = (lcg(&mut seed) % (1 << 20)) as f64 / (1u64 << 20) as f64;
            let s = ((lcg(&mut seed) % (1 << 20)) as f64 / (1u64 << 20) as f64 - 0.5) * (1.0 - a);
            let line = (a, s);
            let mut pts = vec![];
            for _ in 0..16 {
                let x = lcg(&mut seed) as f64 / (1u64 << 53) as f64;
                let t = a + s * x;
                for m in offsets {
                    for y in [t + m, t - m] {
                        let mut y = y;
                        for _ in 0..3 {
                            y = y.next_down();
                        }
                        for _ in 0..7 {
                            if (0.0..=1.0).contains(&y) {
                                pts.push((x, y, 1));
                            }
                            y = y.next_up();
                        }
                    }
                }
            }
            check(&pts, line);
        }
    }

    /// The f32 margins' claims themselves (module doc): whenever the f32 difference, computed as
    /// the kernels compute it, is beyond the line's margin, the exact difference is beyond
    /// `5.9 v` (`MARGIN32`) or `0.98 v` (`MARGIN32_EXACT`) on the same side, on points placed
    /// around the margins, for lines exact in f32 and not.
    #[test]
    fn the_f32_margin_leaves_the_proven_distance() {
        let v = f64::from(f32::EPSILON) / 2.0;
        let mut seed = 11u64;
        let mut beyond = [0, 0];
        for round in 0..6000 {
            // Half the lines exact in f32 (20-bit fractions), half not (40-bit).
            let bits = if round % 2 == 0 { 20 } else { 40 };
            let scale = (1u64 << bits) as f64;
            let a = -1.0 + 3.0 * (lcg(&mut seed) % (1 << bits)) as f64 / scale;
            let s = -3.0 + 6.0 * (lcg(&mut seed) % (1 << bits)) as f64 / scale;
            let line = (a, s);
            let (margin, floor) = if margin32(line) == MARGIN32_EXACT {
                (MARGIN32_EXACT, rational(0.98 * v))
            } else {
                (MARGIN32, rational(5.9 * v))
            };
            let x = lcg(&mut seed) as f64 / (1u64 << 53) as f64;
            let t = a + s * x;
            if !(-1.0..=2.0).contains(&t) {
                continue;
            }
            let m = (4.0 + (lcg(&mut seed) % 24) as f64) * v;
            for y in [t + m, t - m] {
                if !(0.0..=1.0).contains(&y) {
                    continue;
                }
                let (a32, s32, x32, y32) = (a as f32, s as f32, x as f32, y as f32);
                let d = y32 - (a32 + s32 * x32);
                let exact = rational(y) - (rational(a) + rational(s) * rational(x));
                let slot = usize::from(margin == MARGIN32);
                if d > margin {
                    beyond[slot] += 1;
                    assert!(exact > floor, "({x}, {y}) against {a} + {s} x");
                } else if d < -margin {
                    beyond[slot] += 1;
                    assert!(exact < -floor.clone(), "({x}, {y}) against {a} + {s} x");
                }
            }
        }
        assert!(
            beyond.iter().all(|&b| b > 500),
            "points beyond the margins: {beyond:?}"
        );
    }

    /// The one-pass split is the two compactions: the same points kept, in the same order, with
    /// the same weights, for every kernel, on points around both lines.
    #[test]
    fn a_split_is_the_two_compactions() {
        let mut seed = 5u64;
        for n in [0, 1, 7, 8, 9, 31, 200] {
            for _ in 0..20 {
                let lo = (lcg(&mut seed) as f64 / (1u64 << 53) as f64 * 0.5, 0.25);
                let hi = (lo.0 + (lcg(&mut seed) % 64) as f64 * 2f64.powi(-30), 0.25);
                let pts: Vec<(f64, f64, u32)> = (0..n)
                    .map(|i| {
                        let x = lcg(&mut seed) as f64 / (1u64 << 53) as f64;
                        let t = if i % 2 == 0 { lo.0 } else { hi.0 } + 0.25 * x;
                        let y = match i % 3 {
                            0 => t,
                            1 => t + (lcg(&mut seed) % 1024) as f64 * 2f64.powi(-32),
                            _ => lcg(&mut seed) as f64 / (1u64 << 53) as f64,
                        };
                        (x, y.clamp(0.0, 1.0), 1 + (i % 3) as u32)
                    })
                    .collect();
                for kernel in Kernel::runnable() {
                    let mut two = Soa::from_points(kernel, pts.iter().copied());
                    let hi_dst = n + PAD;
                    let (k_hi, w_hi) = two.keep_not_below(0..n, hi_dst, hi);
                    let (k_lo, w_lo) = two.keep_not_above(0..n, 0, lo);
                    let mut one = Soa::from_points(kernel, pts.iter().copied());
                    let got = one.split(0..n, (lo, hi), hi_dst);
                    assert_eq!(got, [(k_lo, w_lo), (k_hi, w_hi)], "{kernel}, {n} points");
                    assert_eq!(one.ids[..k_lo], two.ids[..k_lo]);
                    assert_eq!(
                        one.ids[hi_dst..hi_dst + k_hi],
                        two.ids[hi_dst..hi_dst + k_hi]
                    );
                    assert_eq!(one.xs[..k_lo], two.xs[..k_lo]);
                    assert_eq!(one.ys[hi_dst..hi_dst + k_hi], two.ys[hi_dst..hi_dst + k_hi]);
                }
            }
        }
    }

    #[test]
    fn a_tail_shorter_than_a_vector_and_an_empty_range_are_classified() {
        for n in 0..20 {
            let pts: Vec<(f64, f64, u32)> = (0..n)
                .map(|i| {
                    (
                        i as f64 / 20.0,
                        ((i * 7) % 20) as f64 / 20.0,
                        1 + i as u32 % 2,
                    )
                })
                .collect();
            check(&pts, (0.25, 0.5));
        }
    }
}
