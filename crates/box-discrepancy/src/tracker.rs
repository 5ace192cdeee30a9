//! The running maximum of anchored-box candidates: float-filtered, decided exactly, with a
//! canonical tie rule.
//!
//! Each candidate arrives with its f64 value, within [`EPS`] of its exact value (the callers
//! prove this bound: `x*y` and `c/N` rounded, then one subtraction, all in `[-1, 1]`: at most
//! `3 * 2^-54 < 2^-52`). A candidate is kept as a contender when its float value is within
//! [`SLACK`] `= 2 EPS` of the best float value so far: a box whose exact value is the maximum
//! has a float value at least `max - EPS >= best_float - 2 EPS`, so no maximiser is ever
//! dropped. Contenders are compared exactly (`BigRational`) when their list grows long and at
//! the end.
//!
//! Tie rule (canonical, independent of the order of the offers): among boxes of equal exact
//! value, the one with the smallest `y`, then the smallest `x`, then open before closed. Every
//! star algorithm of this crate reports that box, so they can be compared box for box.

use crate::star::{AnchoredBox, BoxKind};
use num_rational::BigRational;
use std::cmp::Ordering;

/// Upper bound on the error of a candidate's float value: `2^-52 > 3 * 2^-54`.
pub(crate) const EPS: f64 = f64::EPSILON;
/// A contender's float value is within this of the best float value: twice [`EPS`].
const SLACK: f64 = 2.0 * EPS;

/// The canonical order key of a box: smaller is preferred among equal values.
fn key(x: f64, y: f64, kind: BoxKind) -> (u64, u64, u8) {
    let k = match kind {
        BoxKind::Open => 0,
        BoxKind::Closed => 1,
    };
    (y.to_bits(), x.to_bits(), k)
}

struct Contender {
    v: f64,
    x: f64,
    y: f64,
    kind: BoxKind,
    count: usize,
    exact: Option<BigRational>,
}

/// The running maximum (see the module doc).
pub(crate) struct Tracker {
    n: usize,
    best: f64,
    /// Candidates with a float value below this cannot be maximisers.
    pub(crate) threshold: f64,
    list: Vec<Contender>,
}

impl Tracker {
    const LIMIT: usize = 256;

    pub(crate) fn new(n: usize) -> Tracker {
        Tracker {
            n,
            best: f64::NEG_INFINITY,
            threshold: f64::NEG_INFINITY,
            list: Vec::new(),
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
        if v > self.best {
            self.best = v;
            self.threshold = v - SLACK;
        }
        self.list.push(Contender {
            v,
            x,
            y,
            kind,
            count,
            exact: None,
        });
        if self.list.len() > Self::LIMIT {
            let t = self.threshold;
            self.list.retain(|c| c.v >= t);
            if self.list.len() > Self::LIMIT {
                self.resolve();
            }
        }
    }

    /// Replaces the list by its exact maximum (canonical on ties).
    fn resolve(&mut self) {
        let t = self.threshold;
        let mut best: Option<(BigRational, Contender)> = None;
        for mut c in self.list.drain(..).filter(|c| c.v >= t).collect::<Vec<_>>() {
            let e = match c.exact.take() {
                Some(e) => e,
                None => AnchoredBox::from_count(c.x, c.y, c.kind, c.count, self.n).value,
            };
            let better = match &best {
                None => true,
                Some((b, bc)) => match e.cmp(b) {
                    Ordering::Greater => true,
                    Ordering::Less => false,
                    Ordering::Equal => key(c.x, c.y, c.kind) < key(bc.x, bc.y, bc.kind),
                },
            };
            if better {
                best = Some((e, c));
            }
        }
        if let Some((e, mut c)) = best {
            c.exact = Some(e);
            self.list.push(c);
        }
    }

    /// The exact maximum, as a checked box. Panics (a bug) when nothing was offered.
    pub(crate) fn finish(mut self) -> AnchoredBox {
        self.resolve();
        let c = self
            .list
            .pop()
            .expect("bug: the star discrepancy sweep offered no candidate");
        let b = AnchoredBox::from_count(c.x, c.y, c.kind, c.count, self.n);
        debug_assert_eq!(Some(&b.value), c.exact.as_ref());
        b
    }
}

/// True when box `a` is preferred to box `b` of the same exact value (the tie rule).
pub(crate) fn preferred(a: &AnchoredBox, b: &AnchoredBox) -> bool {
    key(a.x, a.y, a.kind) < key(b.x, b.y, b.kind)
}
