//! Exact decisions about `d(L)`, filtered by the kernel's proven enclosures.
//!
//! Every "is this line at least the threshold" and every maximum is decided like
//! [`edge_core::BestLine`] decides: by the f64 enclosure of `d` when it separates the two
//! values, otherwise by exact rationals ([`area_left_exact`] and [`d_exact`]).

use crate::SearchStats;
use edge_core::discrepancy::{d_enclosure_from_area, d_exact};
use edge_core::{Candidate, CandidateKind, SideCounts};
use geom_predicates::exact::{U, to_f64};
use geom_predicates::filtered_max::FilteredMax;
use geom_predicates::{Enclosure, Point, area_left_exact};
use num_rational::BigRational;

/// Margin added when a float sum `hi + k/N` (an enclosure's upper end plus one or two `1/N`
/// terms) is compared with an enclosure's lower end, so that "provably below" is never
/// claimed by rounding.
///
/// Proof: every quantity is below 3 in magnitude, so each of the at most three roundings
/// (the quotient `k/N` and two additions) errs by at most `3 u < 3.4e-16`; the total is below
/// `1.1e-15`, and `1e-14` covers it nine times over. The margin only ever keeps more lines
/// (candidates, hot lines) than needed: it decides nothing by itself.
pub(crate) const SUM_MARGIN: f64 = 1e-14;

/// The off-line scan's margin: [`SUM_MARGIN`] on each side of the comparison with the running
/// `max_lo` (itself a rounded lower end), so twice it: a dropped line has
/// `d + 1/N < D - 1.9e-14` with the float sums within `1e-15` of exact.
pub(crate) const SCAN_MARGIN: f64 = 2.0 * SUM_MARGIN;

/// Half-width added to each term `A - k/N` of a hot line beyond its area enclosure's half-width:
/// the rounding of `k / N` (`u/2`) and of the difference (`u` relative, terms below 2), `3u` in
/// all; `16u` is allowed.
pub(crate) const TERM_MARGIN: f64 = 16.0 * U;

/// An exact rational with an f64 enclosure of it.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Exact {
    pub value: BigRational,
    pub lo: f64,
    pub hi: f64,
}

impl Exact {
    /// `to_f64` is within one ulp; two steps each way enclose the value at any binade edge.
    pub fn new(value: BigRational) -> Exact {
        let f = to_f64(&value);
        Exact {
            lo: f.next_down().next_down(),
            hi: f.next_up().next_up(),
            value,
        }
    }
}

/// The exact `d` of the line through `a, b` with `counts` of `n` points.
pub(crate) fn d_of(a: Point, b: Point, counts: SideCounts, n: usize) -> BigRational {
    d_exact(&area_left_exact(a, b), counts, n).0
}

/// Exactly `d(L) >= t` for the line through `a, b` with the area enclosure `area`.
#[inline]
pub(crate) fn reaches(
    a: Point,
    b: Point,
    area: Enclosure,
    counts: SideCounts,
    n: usize,
    t: &Exact,
    stats: &mut SearchStats,
) -> bool {
    let e = d_enclosure_from_area(area, counts, n);
    if e.lo > t.hi {
        return true;
    }
    if e.hi < t.lo {
        return false;
    }
    stats.exact_evaluations += 1;
    d_of(a, b, counts, n) >= t.value
}

/// The running exact maximum of `d` over lines with known area enclosures: `edge-core`'s
/// candidate under the kernel's [`FilteredMax`] (replace only when provably or exactly strictly
/// larger), with its exact evaluations counted in the search's statistics.
#[derive(Clone, Debug)]
pub(crate) struct MaxD {
    max: FilteredMax<Candidate>,
}

impl MaxD {
    pub fn new(n: usize) -> MaxD {
        MaxD {
            max: FilteredMax::new(n),
        }
    }

    #[inline]
    pub fn consider(
        &mut self,
        a: Point,
        b: Point,
        area: Enclosure,
        counts: SideCounts,
        stats: &mut SearchStats,
    ) {
        let enc = d_enclosure_from_area(area, counts, *self.max.context());
        let before = self.max.exact_evaluations();
        let cand = Candidate {
            through: [a, b],
            counts,
            kind: CandidateKind::PointPair,
        };
        self.max.offer(cand, enc);
        stats.exact_evaluations += self.max.exact_evaluations() - before;
    }

    /// The lower end of the enclosure of the maximum so far (`-inf` before any line): every
    /// line whose `d` is provably below it can be skipped.
    pub fn lo(&self) -> f64 {
        self.max
            .best_enclosure()
            .map_or(f64::NEG_INFINITY, |e| e.lo)
    }

    /// The exact maximum; `None` if no line was considered.
    pub fn finish(self, stats: &mut SearchStats) -> Option<BigRational> {
        self.finish_with_line(stats).map(|(d, _)| d)
    }

    /// The exact maximum and the first line found attaining it (its two points and counts).
    pub fn finish_with_line(
        self,
        stats: &mut SearchStats,
    ) -> Option<(BigRational, (Point, Point, SideCounts))> {
        let before = self.max.exact_evaluations();
        let (cand, exact, total) = self.max.finish_counted()?;
        stats.exact_evaluations += total - before;
        let [a, b] = cand.through;
        Some((exact.value().clone(), (a, b, cand.counts)))
    }
}
