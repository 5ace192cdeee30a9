//! The running maximum of anchored-box candidates, on the kernel's
//! [`FilteredMax`](geom_predicates::filtered_max::FilteredMax), with a canonical tie rule.
//!
//! Each candidate arrives with its f64 value `v`, within [`EPS`] of its exact value (the
//! callers prove this bound: `x*y` and `c/N` rounded, then one subtraction, all in `[-1, 1]`:
//! at most `3 * 2^-54 < 2^-52`). Its enclosure is `[v - EPS, v + EPS]` rounded outwards
//! (the roundings of the two ends are at most `2^-54` each, and `EPS - 3 * 2^-54 = 2^-54`).
//! The filtered maximum compares two candidates exactly only when their enclosures overlap.
//! The sweeps skip the call for a value below [`Tracker::threshold`], `lo - 2 EPS` for the
//! held enclosure `[lo, hi]`: such a candidate's enclosure ends below `lo`, so the filtered
//! maximum would drop it anyway.
//!
//! Tie rule (canonical, independent of the order of the offers): among boxes of equal exact
//! value, the one with the smallest `y`, then the smallest `x`, then open before closed. Every
//! star algorithm of this crate reports that box, so they can be compared box for box.

use crate::star::{AnchoredBox, BoxKind};
use geom_predicates::Enclosure;
use geom_predicates::filtered_max::{Contender, FilteredMax};
use num_rational::BigRational;

/// Upper bound on the error of a candidate's float value: `2^-52 > 3 * 2^-54`.
pub(crate) const EPS: f64 = f64::EPSILON;

/// The canonical order key of a box: smaller is preferred among equal values.
fn key(x: f64, y: f64, kind: BoxKind) -> (u64, u64, u8) {
    let k = match kind {
        BoxKind::Open => 0,
        BoxKind::Closed => 1,
    };
    (y.to_bits(), x.to_bits(), k)
}

/// One candidate box: its corner, kind and count.
#[derive(Clone, Debug)]
struct Candidate {
    x: f64,
    y: f64,
    kind: BoxKind,
    count: usize,
}

impl Contender for Candidate {
    /// The number of points `N`.
    type Context = usize;
    type Exact = BigRational;
    fn evaluate(&self, n: &usize) -> BigRational {
        AnchoredBox::from_count(self.x, self.y, self.kind, self.count, *n).value
    }
    fn value(exact: &BigRational) -> &BigRational {
        exact
    }
    fn wins_tie(&self, held: &Self) -> bool {
        key(self.x, self.y, self.kind) < key(held.x, held.y, held.kind)
    }
}

/// The running maximum (see the module doc).
pub(crate) struct Tracker {
    max: FilteredMax<Candidate>,
    /// Candidates with a float value below this cannot be maximisers.
    pub(crate) threshold: f64,
}

impl Tracker {
    pub(crate) fn new(n: usize) -> Tracker {
        Tracker {
            max: FilteredMax::new(n),
            threshold: f64::NEG_INFINITY,
        }
    }

    /// Offers the box with corner `(x, y)`, `count` points, and float value `v` (within
    /// [`EPS`] of the exact value).
    #[inline]
    pub(crate) fn offer(&mut self, v: f64, x: f64, y: f64, kind: BoxKind, count: usize) {
        if v >= self.threshold {
            self.push(v, x, y, kind, count);
        }
    }

    #[cold]
    #[inline(never)]
    fn push(&mut self, v: f64, x: f64, y: f64, kind: BoxKind, count: usize) {
        let enclosure = Enclosure {
            lo: v - EPS,
            hi: v + EPS,
        };
        if self.max.offer(Candidate { x, y, kind, count }, enclosure) {
            self.threshold = enclosure.lo - 2.0 * EPS;
        }
    }

    /// The exact maximum, as a checked box. Panics (a bug) when nothing was offered.
    pub(crate) fn finish(self) -> AnchoredBox {
        let n = *self.max.context();
        let (c, value) = self
            .max
            .finish()
            .expect("bug: the star discrepancy sweep offered no candidate");
        let b = AnchoredBox::from_count(c.x, c.y, c.kind, c.count, n);
        debug_assert_eq!(b.value, value);
        b
    }
}

/// True when box `a` is preferred to box `b` of the same exact value (the tie rule).
pub(crate) fn preferred(a: &AnchoredBox, b: &AnchoredBox) -> bool {
    key(a.x, a.y, a.kind) < key(b.x, b.y, b.kind)
}
