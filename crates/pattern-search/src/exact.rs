//! Exact decisions about `d(L)`, filtered by the kernel's proven enclosures.
//!
//! Every "is this line at least the threshold" and every maximum is decided like
//! [`geom_predicates::BestLine`] decides: by the f64 enclosure of `d` when it separates the two
//! values, otherwise by exact rationals ([`area_left_exact`] and [`d_exact`]).

use crate::SearchStats;
use geom_predicates::discrepancy::{d_enclosure_from_area, d_exact};
use geom_predicates::exact::to_f64;
use geom_predicates::{Enclosure, Point, SideCounts, area_left_exact};
use num_rational::BigRational;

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

/// The running exact maximum of `d` over lines with known area enclosures; the same rule as
/// `BestLine` (replace only when provably or exactly strictly larger).
#[derive(Clone, Debug)]
pub(crate) struct MaxD {
    n: usize,
    best: Option<Held>,
}

#[derive(Clone, Debug)]
struct Held {
    a: Point,
    b: Point,
    counts: SideCounts,
    enc: Enclosure,
    exact: Option<BigRational>,
}

impl Held {
    fn exact(&mut self, n: usize, stats: &mut SearchStats) -> &BigRational {
        let (a, b, c) = (self.a, self.b, self.counts);
        self.exact.get_or_insert_with(|| {
            stats.exact_evaluations += 1;
            d_of(a, b, c, n)
        })
    }
}

impl MaxD {
    pub fn new(n: usize) -> MaxD {
        MaxD { n, best: None }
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
        let enc = d_enclosure_from_area(area, counts, self.n);
        let Some(cur) = self.best.as_mut() else {
            self.best = Some(Held {
                a,
                b,
                counts,
                enc,
                exact: None,
            });
            return;
        };
        if enc.hi < cur.enc.lo {
            return;
        }
        let mut new = Held {
            a,
            b,
            counts,
            enc,
            exact: None,
        };
        let replace = enc.lo > cur.enc.hi || {
            let cur_d = cur.exact(self.n, stats).clone();
            *new.exact(self.n, stats) > cur_d
        };
        if replace {
            self.best = Some(new);
        }
    }

    /// The lower end of the enclosure of the maximum so far (`-inf` before any line): every
    /// line whose `d` is provably below it can be skipped.
    pub fn lo(&self) -> f64 {
        self.best.as_ref().map_or(f64::NEG_INFINITY, |h| h.enc.lo)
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
        let n = self.n;
        self.best.map(|mut h| {
            let d = h.exact(n, stats).clone();
            (d, (h.a, h.b, h.counts))
        })
    }
}
