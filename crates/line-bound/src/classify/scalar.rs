//! The portable classification loop, one point at a time.

use super::{Arrays, Line, Table, margin32};

/// Copies the points `src..src + len` of the arrays not proven strictly above (`ABOVE`) or below
/// the line to `dst..` (`dst <= src`, in place or lower, or `dst >= src + len`); returns how
/// many, and the total weight of the others. Each point is decided by the f32 filter, or within
/// its margin by the f64 filter on the table's exact coordinates ([`classify`](super)).
/// Branch-free but for that rare case: every point is stored, and the output position advances
/// past the undecided ones only (a point is read before any write reaches its position).
#[inline(always)]
pub(super) fn keep_undecided<const ABOVE: bool>(
    (xs, ys, ids): Arrays<'_>,
    (src, len, dst): (usize, usize, usize),
    line: Line,
    table: &Table,
) -> (usize, u64) {
    let (a, s) = (line.0 as f32, line.1 as f32);
    let margin = margin32(line);
    let mut k = 0;
    let mut dropped_w = 0u64;
    for i in src..src + len {
        let (x, y, id) = (xs[i], ys[i], ids[i]);
        let d = if ABOVE {
            y - (a + s * x)
        } else {
            (a + s * x) - y
        };
        let mut decided = d > margin;
        // Within the f32 margin (rare; a test of `d` alone, so that the branch is predictable).
        if d.abs() <= margin {
            decided = table.decides::<ABOVE>(id, line);
        }
        xs[dst + k] = x;
        ys[dst + k] = y;
        ids[dst + k] = id;
        k += usize::from(!decided);
        if !table.unit {
            dropped_w += u64::from(decided) * table.weight(id);
        }
    }
    if table.unit {
        dropped_w = (len - k) as u64;
    }
    (k, dropped_w)
}

/// [`Soa::split`](super::Soa::split) one point at a time: each point of `src..src + len` is
/// kept for the low half unless proven strictly above `lo_line` (written in place, from
/// `src`), and for the high half unless proven strictly below `hi_line` (written from
/// `hi_dst >= src + len`); returns each half's count and the weight it dropped.
#[inline(always)]
pub(super) fn split(
    (xs, ys, ids): Arrays<'_>,
    (src, len, hi_dst): (usize, usize, usize),
    (lo_line, hi_line): (Line, Line),
    table: &Table,
) -> [(usize, u64); 2] {
    let (la, ls) = (lo_line.0 as f32, lo_line.1 as f32);
    let (ha, hs) = (hi_line.0 as f32, hi_line.1 as f32);
    let (m_lo, m_hi) = (margin32(lo_line), margin32(hi_line));
    let (mut k_lo, mut k_hi) = (0, 0);
    let (mut w_lo, mut w_hi) = (0u64, 0u64);
    for i in src..src + len {
        let (x, y, id) = (xs[i], ys[i], ids[i]);
        let d_lo = y - (la + ls * x);
        let d_hi = (ha + hs * x) - y;
        let mut above = d_lo > m_lo;
        let mut below = d_hi > m_hi;
        // Within the f32 margin (rare; tests of `d` alone, so that the branches are
        // predictable).
        if d_lo.abs() <= m_lo {
            above = table.decides::<true>(id, lo_line);
        }
        if d_hi.abs() <= m_hi {
            below = table.decides::<false>(id, hi_line);
        }
        xs[hi_dst + k_hi] = x;
        ys[hi_dst + k_hi] = y;
        ids[hi_dst + k_hi] = id;
        k_hi += usize::from(!below);
        xs[src + k_lo] = x;
        ys[src + k_lo] = y;
        ids[src + k_lo] = id;
        k_lo += usize::from(!above);
        if !table.unit {
            w_lo += u64::from(above) * table.weight(id);
            w_hi += u64::from(below) * table.weight(id);
        }
    }
    if table.unit {
        (w_lo, w_hi) = ((len - k_lo) as u64, (len - k_hi) as u64);
    }
    [(k_lo, w_lo), (k_hi, w_hi)]
}
