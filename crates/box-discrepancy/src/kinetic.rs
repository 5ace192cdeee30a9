//! A kinetic segment tree: the maximum at a rising time `b` of the lines `s_i b + w_i / N`,
//! under range additions to the integers `w_i`, every decision exact.
//!
//! # What it maintains
//! Lines `i = 0..M` with strictly increasing slopes `s_i` (binary64, `|s_i| <= 1`) and
//! integer numerators `w_i` (`|w_i| <= N < 2^53`). Operations: add `delta` to `w_i` for `i`
//! in a range; advance the time `b` (non-decreasing, `b` in `[0, 1]`); read the line that
//! is maximal at the current time. Among lines of equal value the leftmost (smallest slope)
//! or the rightmost (largest slope) wins, fixed at construction: the star sweeps use this to
//! report the canonical box.
//!
//! # Invariant
//! Every node of a segment tree over the lines stores the winner of its range at the
//! current time `now`, the winner's numerator (with every addition applied at or below the
//! node), the additions pending for its whole range (`lazy`: never pushed down, since a
//! comparison of two children's winners only needs their difference), and `melt`, a lower
//! bound on the first time after `now` at which the winner of any node of its subtree can
//! change. Advancing to `b` revisits only the nodes with `melt <= b`.
//!
//! # Why it is fast
//! The two children of a node hold lines of disjoint slope ranges, all right slopes larger,
//! so (upper envelope of the right) - (upper envelope of the left) is strictly increasing in
//! `b`: between two range additions that cut a node, its own comparison flips at most once.
//! Each addition cuts `O(log M)` nodes, so the flips number `O(M + Q log M)` for `Q`
//! additions, and each costs `O(log M)` to reach and to pass up: `O((M + Q) log^2 M)` in
//! all (a kinetic tournament, Basch, Guibas and Hershberger 1999; here the "motions" change
//! only by additions). The float lower bounds on `melt` add at most a constant number of
//! visits per flip (the exact flip time is within relative `20 * 2^-53` of the bound, an
//! interval holding at most 41 binary64 values, and the times are distinct queries).
//!
//! # Exactness
//! Which of two lines is larger at `b` is the sign of
//! `R = N b (s_r - s_l) + (w_r - w_l)`. Filter: with `u = 2^-53`, the float evaluation
//! `d = s_r - s_l`, `t = d * b`, `p = t * N`, `r = p + dw` has every operation within a
//! factor `1 + u` of its exact result, except that a product may also underflow by at most
//! `2^-1075` (a subtraction whose result is subnormal is exact, and `N >= 1` only enlarges
//! products). So `|p - N b (s_r - s_l)| <= 3.0001 u E + (2N + 1) 2^-1075` with
//! `E = N b |s_r - s_l| <= p (1 + 4u) + ...`, and `|r - R| <= 4.0002 u (p + |dw|) +
//! (2N + 2) 2^-1075`; the code's bound `8 u (p + |dw|) + (N + 1) 2^-1072` exceeds that even
//! after its own roundings. When `|r|` does not exceed the bound, `R` is evaluated exactly
//! on big integers. The melt time of a node whose left child wins is
//! `beta = (w_l - w_r) / (N (s_r - s_l)) >= now >= 0`; its float quotient `q` is within
//! relative `3.01 u` of `beta` (three roundings, none underflowing when `q >= 2^-1000`), so
//! `q (1 - 16u)` rounded is below `beta`; a tiny `q` gives the bound 0 and an infinite one
//! the bound +infinity. A melt bound only decides when a node is revisited, never a winner.

use geom_predicates::exact::to_common_scale;
use num_bigint::BigInt;
use num_traits::Signed;
use std::cmp::Ordering;

/// Unit roundoff of binary64.
const U: f64 = f64::EPSILON / 2.0;
/// `2^-1072`: the absolute part of the comparison filter, per point.
const TINY: f64 = f64::from_bits(4);
/// Quotients below this give the melt bound 0 (their relative error is not proven).
const TINY_MELT: f64 = f64::from_bits((1023 - 1000) << 52); // 2^-1000

#[derive(Clone, Copy)]
struct Node {
    /// Lower bound of the next time a winner in this subtree can change.
    melt: f64,
    /// The winner's numerator, additions at or below this node included.
    ww: i64,
    /// Additions pending for the whole range of this node.
    lazy: i64,
    /// The winning line.
    win: u32,
    /// Its slope (a copy of `s[win]`, for locality).
    sw: f64,
}

/// The tree (see the module doc).
pub(crate) struct Kinetic {
    s: Vec<f64>,
    nodes: Vec<Node>,
    n: i64,
    nf: f64,
    right_on_tie: bool,
    now: f64,
}

impl Kinetic {
    /// Lines with slopes `s` (strictly increasing) and numerators 0, for a point count `n`,
    /// at time `now = 0`.
    pub(crate) fn new(s: Vec<f64>, n: usize, right_on_tie: bool) -> Kinetic {
        debug_assert!(s.windows(2).all(|w| w[0] < w[1]));
        assert!(
            !s.is_empty() && s.len() < u32::MAX as usize,
            "bug: line count"
        );
        let m = s.len();
        let leaf = Node {
            melt: f64::INFINITY,
            ww: 0,
            lazy: 0,
            win: 0,
            sw: 0.0,
        };
        let mut k = Kinetic {
            s,
            nodes: vec![leaf; 2 * m - 1],
            n: n as i64,
            nf: n as f64,
            right_on_tie,
            now: 0.0,
        };
        k.build(0, 0, m);
        k
    }

    fn build(&mut self, v: usize, l: usize, r: usize) {
        if r - l == 1 {
            self.nodes[v].win = l as u32;
            self.nodes[v].sw = self.s[l];
            return;
        }
        let mid = (l + r) / 2;
        let (a, c) = (v + 1, v + 2 * (mid - l));
        self.build(a, l, mid);
        self.build(c, mid, r);
        self.pull(v, a, c);
    }

    /// The winning line at the current time and its numerator.
    #[inline]
    pub(crate) fn winner(&self) -> (usize, i64) {
        (self.nodes[0].win as usize, self.nodes[0].ww)
    }

    /// Adds `delta` to `w_i` for `i` in `lo..hi`.
    pub(crate) fn add(&mut self, lo: usize, hi: usize, delta: i64) {
        if lo < hi {
            let m = self.s.len();
            self.add_rec(0, 0, m, lo, hi, delta);
        }
    }

    fn add_rec(&mut self, v: usize, l: usize, r: usize, lo: usize, hi: usize, delta: i64) {
        if hi <= l || r <= lo {
            return;
        }
        if lo <= l && r <= hi {
            let nd = &mut self.nodes[v];
            nd.lazy += delta;
            nd.ww += delta;
            return;
        }
        let mid = (l + r) / 2;
        let (a, c) = (v + 1, v + 2 * (mid - l));
        self.add_rec(a, l, mid, lo, hi, delta);
        self.add_rec(c, mid, r, lo, hi, delta);
        self.pull(v, a, c);
    }

    /// Moves the time to `b >= now`.
    pub(crate) fn advance(&mut self, b: f64) {
        debug_assert!(b >= self.now);
        self.now = b;
        let m = self.s.len();
        self.refresh(0, 0, m);
    }

    fn refresh(&mut self, v: usize, l: usize, r: usize) {
        if self.nodes[v].melt > self.now {
            return;
        }
        let mid = (l + r) / 2;
        let (a, c) = (v + 1, v + 2 * (mid - l));
        self.refresh(a, l, mid);
        self.refresh(c, mid, r);
        self.pull(v, a, c);
    }

    /// Recomputes node `v` from its children `a` (left) and `c` (right) at `now`.
    #[inline]
    fn pull(&mut self, v: usize, a: usize, c: usize) {
        let (na, nc) = (self.nodes[a], self.nodes[c]);
        let (sl, sr) = (na.sw, nc.sw);
        let ord = self.compare(sl, na.ww, sr, nc.ww);
        let right = match ord {
            Ordering::Greater => true,
            Ordering::Less => false,
            Ordering::Equal => self.right_on_tie,
        };
        let (win, sw, ww, own) = if right {
            // The right winner has the larger slope: the left one never overtakes it.
            (nc.win, sr, nc.ww, f64::INFINITY)
        } else {
            (na.win, sl, na.ww, self.melt_bound(sl, na.ww, sr, nc.ww))
        };
        let nd = &mut self.nodes[v];
        nd.win = win;
        nd.sw = sw;
        nd.ww = ww + nd.lazy;
        nd.melt = own.min(na.melt).min(nc.melt);
    }

    /// A lower bound of `beta = (wl - wr) / (N (sr - sl))`, the time at which the right
    /// line overtakes the left one (see the module doc).
    #[inline]
    fn melt_bound(&self, sl: f64, wl: i64, sr: f64, wr: i64) -> f64 {
        let q = (wl - wr) as f64 / (self.nf * (sr - sl));
        if q.is_infinite() {
            f64::INFINITY
        } else if q < TINY_MELT {
            0.0
        } else {
            q * (1.0 - 16.0 * U)
        }
    }

    /// The sign of (right line - left line) at `now`: the sign of
    /// `N now (sr - sl) + (wr - wl)`, exactly.
    #[inline]
    fn compare(&self, sl: f64, wl: i64, sr: f64, wr: i64) -> Ordering {
        let b = self.now;
        // Exact shortcuts: at b = 0 only the numerators count; with equal numerators the
        // larger slope wins for b > 0.
        if b == 0.0 || wr == wl {
            return if b == 0.0 {
                wr.cmp(&wl)
            } else {
                Ordering::Greater
            };
        }
        let p = (sr - sl) * b * self.nf;
        let dw = (wr - wl) as f64;
        let r = p + dw;
        let err = 8.0 * U * (p + dw.abs()) + (self.nf + 1.0) * TINY;
        if r > err {
            Ordering::Greater
        } else if r < -err {
            Ordering::Less
        } else {
            self.compare_exact(sl, wl, sr, wr)
        }
    }

    #[cold]
    #[inline(never)]
    fn compare_exact(&self, sl: f64, wl: i64, sr: f64, wr: i64) -> Ordering {
        // now, sr, sl = ints * 2^e, e <= 0 (all in [-1, 1]), so the sign is that of
        // N B (R - L) + (wr - wl) 2^(-2e).
        let (v, e) = to_common_scale(&[self.now, sr, sl]);
        let lhs = BigInt::from(self.n) * &v[0] * (&v[1] - &v[2]);
        let rhs = BigInt::from(wr - wl) << ((-2 * e.min(0)) as usize);
        let t = lhs + rhs;
        if t.is_positive() {
            Ordering::Greater
        } else if t.is_negative() {
            Ordering::Less
        } else {
            Ordering::Equal
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use geom_predicates::exact::rational;
    use num_rational::BigRational;

    /// The maximal line by exact evaluation, leftmost or rightmost among ties.
    fn brute(s: &[f64], w: &[i64], n: usize, b: f64, right: bool) -> usize {
        let val = |i: usize| {
            rational(s[i]) * rational(b) + BigRational::new(w[i].into(), (n as i64).into())
        };
        let mut best = 0;
        for i in 1..s.len() {
            let c = val(i).cmp(&val(best));
            if c == Ordering::Greater || (c == Ordering::Equal && right) {
                best = i;
            }
        }
        best
    }

    #[test]
    fn follows_brute_force_through_additions_and_time() {
        let mut z = 0x1234_5678_u64;
        let mut next = || {
            z = z
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            z >> 33
        };
        for trial in 0..40 {
            let m = 1 + (trial * 7) % 37;
            let n = 50;
            // Slopes on a coarse grid (many exact ties) or arbitrary.
            let mut s: Vec<f64> = (0..m)
                .map(|i| {
                    if trial % 2 == 0 {
                        i as f64 / 64.0 - 0.25
                    } else {
                        (next() % 1_000_000) as f64 / 1e6
                    }
                })
                .collect();
            s.sort_by(f64::total_cmp);
            s.dedup();
            let m = s.len();
            for right in [false, true] {
                let mut k = Kinetic::new(s.clone(), n, right);
                let mut w = vec![0i64; m];
                let mut b = 0.0;
                for _ in 0..60 {
                    if next() % 3 == 0 {
                        b = (b + (next() % 8) as f64 / 64.0).min(1.0);
                        k.advance(b);
                    } else {
                        let lo = (next() as usize) % m;
                        let hi = lo + (next() as usize) % (m - lo + 1);
                        let d = if next() % 2 == 0 { 1 } else { -1 };
                        k.add(lo, hi, d);
                        for x in &mut w[lo..hi] {
                            *x += d;
                        }
                    }
                    let (i, wi) = k.winner();
                    assert_eq!(i, brute(&s, &w, n, b, right), "trial {trial}");
                    assert_eq!(wi, w[i]);
                }
            }
        }
    }
}
