//! The hot list: the lines of the table that can still reach the threshold after one change,
//! with the exact tie each of them is known to make.
//!
//! With `d = max(X, Y)`, `X = A - C_open / N` and `Y = C_closed / N - A`, a trial is usually
//! rejected by the line that attains the threshold `T` itself, with the term that attains it
//! unchanged: the new point falls on the same side as the point it is compared with, or the
//! change only moves the other term. Then that term equals `T` exactly and no enclosure can
//! separate them; deciding it with rationals would cost tens of microseconds per trial. So each
//! hot entry remembers its *reference counts* (in the configuration whose discrepancy is `T`)
//! and whether `X` and `Y` equal `T` exactly there (decided once, exactly, when the list is
//! built). In the reference configuration `X, Y <= T` (`T` is its maximum), so for a trial with
//! counts `(o, c)` against the reference `(o_r, c_r)`:
//! - if `o = o_r` and `X_r = T`, or `c = c_r` and `Y_r = T`: `d = T`, the trial reaches `T`;
//! - else if `o >= o_r` and `c <= c_r`: each term is unchanged and below `T`, or smaller than in
//!   the reference: `d < T`;
//! - else a term grew by `1/N`: the filtered exact test decides.

use crate::SearchStats;
use crate::exact::{Exact, TERM_MARGIN, reaches};
use crate::table::Line;
use edge_core::SideCounts;
use edge_core::discrepancy::d_enclosure_from_area;
use geom_predicates::area_left_exact;
use num_bigint::BigInt;
use num_rational::BigRational;

/// One hot line.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Hot {
    pub line: u32,
    pub reference: SideCounts,
    /// `X = T` exactly in the reference configuration.
    pub open_at_max: bool,
    /// `Y = T` exactly in the reference configuration.
    pub closed_at_max: bool,
}

/// The hot list, in move-to-front order.
#[derive(Clone, Debug, Default)]
pub(crate) struct HotList {
    entries: Vec<Hot>,
}

impl HotList {
    pub fn len(&self) -> usize {
        self.entries.len()
    }

    /// Rebuilds the list from `(line index, reference counts)` of the candidate hot lines, `n`
    /// points in the reference configuration whose discrepancy is `t`; sorted by decreasing
    /// reference `d`. O(h log h), plus one exact area per line with a term whose enclosure
    /// reaches `t`.
    pub fn rebuild(
        &mut self,
        lines: &[Line],
        hot: impl Iterator<Item = (u32, SideCounts)>,
        n: usize,
        t: &Exact,
        stats: &mut SearchStats,
    ) {
        let nf = n as f64;
        let mut v: Vec<(f64, Hot)> = hot
            .map(|(i, reference)| {
                let l = &lines[i as usize];
                // Each term within `half` of its float value: the area enclosure's half-width
                // plus `TERM_MARGIN` for the rounding of `k / N` and of the difference.
                let mid = 0.5 * (l.area.lo + l.area.hi);
                let half = 0.5 * (l.area.hi - l.area.lo) + TERM_MARGIN;
                let x_hi = mid - reference.open as f64 / nf + half;
                let y_hi = reference.closed as f64 / nf - mid + half;
                let (mut open_at_max, mut closed_at_max) = (false, false);
                if x_hi >= t.lo || y_hi >= t.lo {
                    stats.exact_evaluations += 1;
                    let area = area_left_exact(l.a, l.b);
                    let big_n = BigInt::from(n);
                    open_at_max = x_hi >= t.lo
                        && &area - BigRational::new(BigInt::from(reference.open), big_n.clone())
                            == t.value;
                    closed_at_max = y_hi >= t.lo
                        && BigRational::new(BigInt::from(reference.closed), big_n) - &area
                            == t.value;
                }
                let e = d_enclosure_from_area(l.area, reference, n);
                (
                    e.hi,
                    Hot {
                        line: i,
                        reference,
                        open_at_max,
                        closed_at_max,
                    },
                )
            })
            .collect();
        v.sort_unstable_by(|a, b| b.0.total_cmp(&a.0));
        self.entries.clear();
        self.entries.extend(v.into_iter().map(|(_, h)| h));
    }

    /// True when some hot line has `d >= t` with the counts `counts(line)` of `n` points;
    /// the line that says so moves to the front.
    #[inline]
    pub fn rejects(
        &mut self,
        lines: &[Line],
        counts: impl Fn(&Line) -> SideCounts,
        n: usize,
        t: &Exact,
        stats: &mut SearchStats,
    ) -> bool {
        for pos in 0..self.entries.len() {
            let h = self.entries[pos];
            let l = &lines[h.line as usize];
            stats.hot_line_tests += 1;
            let c = counts(l);
            let r = h.reference;
            let hit = if (c.open == r.open && h.open_at_max)
                || (c.closed == r.closed && h.closed_at_max)
            {
                true
            } else if c.open >= r.open && c.closed <= r.closed {
                false
            } else {
                reaches(l.a, l.b, l.area, c, n, t, stats)
            };
            if hit {
                self.entries[..=pos].rotate_right(1);
                return true;
            }
        }
        false
    }
}
