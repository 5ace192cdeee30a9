//! The running maximum of exact rational values, decided in floating point whenever proven
//! enclosures decide, and exactly otherwise: the workspace's one filtered maximum.
//!
//! Each offered item comes with an [`Enclosure`] that is *proven* to contain its exact value.
//! An item whose enclosure lies strictly below the held one's is dropped, one whose enclosure
//! lies strictly above replaces it, and only when the two overlap are the exact values computed
//! ([`Contender::evaluate`], cached) and compared. So no comparison is ever decided on a rounded
//! value, and exact arithmetic runs only on near-ties.
//!
//! Invariant: the held item has the largest exact value of every item offered so far; among
//! equal maxima it is the first offered, unless [`Contender::wins_tie`] prefers a later one
//! (an engine that needs a canonical winner, independent of the order of the offers, defines a
//! total order there). Two maxima over disjoint streams [`merge`](FilteredMax::merge) into the
//! maximum of the union by the same rule, so work splits freely across threads and machines.
//!
//! ```
//! use geom_predicates::exact::rational;
//! use geom_predicates::filtered_max::{Contender, FilteredMax};
//! use geom_predicates::Enclosure;
//! use num_rational::BigRational;
//!
//! /// A dyadic value known exactly, with a deliberately loose enclosure.
//! struct Dyadic(f64);
//! impl Contender for Dyadic {
//!     type Context = ();
//!     type Exact = BigRational;
//!     fn evaluate(&self, _: &()) -> BigRational { rational(self.0) }
//!     fn value(exact: &BigRational) -> &BigRational { exact }
//! }
//! let enclose = |v: f64| Enclosure { lo: v - 0.1, hi: v + 0.1 };
//! let mut max = FilteredMax::new(());
//! for v in [0.25, 0.75, 0.5, 0.7] {
//!     max.offer(Dyadic(v), enclose(v));
//! }
//! let (best, exact) = max.finish().unwrap();
//! assert_eq!(best.0, 0.75);
//! assert_eq!(exact, rational(0.75));
//! ```

use crate::Enclosure;
use num_rational::BigRational;

/// An item whose exact value can be computed on demand.
pub trait Contender {
    /// What the exact evaluation needs besides the item (a pattern size, a point set).
    type Context: Clone + std::fmt::Debug;
    /// The exact evaluation: the value and whatever else it produced that is worth keeping.
    type Exact: Clone + std::fmt::Debug;
    /// Computes the exact evaluation. Called at most once per held item.
    fn evaluate(&self, ctx: &Self::Context) -> Self::Exact;
    /// The exact value inside an evaluation.
    fn value(exact: &Self::Exact) -> &BigRational;
    /// Whether `self` should replace `held` when their exact values are equal. The default keeps
    /// the first offered.
    fn wins_tie(&self, _held: &Self) -> bool {
        false
    }
}

#[derive(Clone, Debug)]
struct Held<T: Contender> {
    item: T,
    enclosure: Enclosure,
    exact: Option<T::Exact>,
}

impl<T: Contender> Held<T> {
    fn exact(&mut self, ctx: &T::Context, evaluations: &mut u64) -> &T::Exact {
        let item = &self.item;
        self.exact.get_or_insert_with(|| {
            *evaluations += 1;
            item.evaluate(ctx)
        })
    }
}

/// The running maximum of the exact values of the items offered.
#[derive(Clone, Debug)]
pub struct FilteredMax<T: Contender> {
    ctx: T::Context,
    best: Option<Held<T>>,
    exact_evaluations: u64,
}

impl<T: Contender> FilteredMax<T> {
    /// An empty maximum; `ctx` is handed to every exact evaluation.
    pub fn new(ctx: T::Context) -> FilteredMax<T> {
        FilteredMax {
            ctx,
            best: None,
            exact_evaluations: 0,
        }
    }

    /// The context given to [`new`](Self::new).
    pub fn context(&self) -> &T::Context {
        &self.ctx
    }

    /// How many exact evaluations have run so far.
    pub fn exact_evaluations(&self) -> u64 {
        self.exact_evaluations
    }

    /// The item held now, if any.
    pub fn best(&self) -> Option<&T> {
        self.best.as_ref().map(|h| &h.item)
    }

    /// The proven enclosure of the held item's value, if any.
    pub fn best_enclosure(&self) -> Option<Enclosure> {
        self.best.as_ref().map(|h| h.enclosure)
    }

    /// Offers an item whose exact value lies in `enclosure` (the caller's proven claim). Returns
    /// whether it is now the held item.
    #[inline]
    pub fn offer(&mut self, item: T, enclosure: Enclosure) -> bool {
        if let Some(cur) = &self.best
            && enclosure.hi < cur.enclosure.lo
        {
            return false;
        }
        self.consider(Held {
            item,
            enclosure,
            exact: None,
        })
    }

    #[inline(never)]
    fn consider(&mut self, mut new: Held<T>) -> bool {
        let Some(cur) = self.best.as_mut() else {
            self.best = Some(new);
            return true;
        };
        if new.enclosure.hi < cur.enclosure.lo {
            return false;
        }
        let replace = if new.enclosure.lo > cur.enclosure.hi {
            true
        } else {
            let ctx = &self.ctx;
            let cur_value = T::value(cur.exact(ctx, &mut self.exact_evaluations)).clone();
            let new_exact = new.exact(ctx, &mut self.exact_evaluations);
            match T::value(new_exact).cmp(&cur_value) {
                std::cmp::Ordering::Greater => true,
                std::cmp::Ordering::Less => false,
                std::cmp::Ordering::Equal => new.item.wins_tie(&cur.item),
            }
        };
        if replace {
            self.best = Some(new);
        }
        replace
    }

    /// Folds in a maximum over other items (with the same context): the result is what one
    /// maximum offered both streams (self's first) would hold. Exact evaluations add up.
    pub fn merge(&mut self, other: FilteredMax<T>) {
        self.exact_evaluations += other.exact_evaluations;
        if let Some(h) = other.best {
            self.consider(h);
        }
    }

    /// The held item and its exact evaluation, or `None` if nothing was offered; also the total
    /// number of exact evaluations (including this last one, if it was needed).
    pub fn finish_counted(mut self) -> Option<(T, T::Exact, u64)> {
        let mut held = self.best.take()?;
        let exact = held.exact(&self.ctx, &mut self.exact_evaluations).clone();
        Some((held.item, exact, self.exact_evaluations))
    }

    /// The held item and its exact evaluation, or `None` if nothing was offered.
    pub fn finish(self) -> Option<(T, T::Exact)> {
        self.finish_counted().map(|(item, exact, _)| (item, exact))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::exact::rational;

    /// A value with a deliberately wide enclosure and a label, for order checks.
    #[derive(Clone, Debug)]
    struct Item {
        v: f64,
        label: u32,
        prefer_low_label: bool,
    }

    impl Contender for Item {
        type Context = ();
        type Exact = BigRational;
        fn evaluate(&self, _: &()) -> BigRational {
            rational(self.v)
        }
        fn value(exact: &BigRational) -> &BigRational {
            exact
        }
        fn wins_tie(&self, held: &Self) -> bool {
            self.prefer_low_label && self.label < held.label
        }
    }

    fn item(v: f64, label: u32, prefer_low_label: bool) -> Item {
        Item {
            v,
            label,
            prefer_low_label,
        }
    }

    fn wide(v: f64) -> Enclosure {
        Enclosure {
            lo: v - 1e-3,
            hi: v + 1e-3,
        }
    }

    #[test]
    fn keeps_the_exact_maximum_and_evaluates_only_near_ties() {
        let mut m = FilteredMax::new(());
        // Far apart: decided by the enclosures alone.
        m.offer(item(0.1, 0, false), wide(0.1));
        m.offer(item(0.5, 1, false), wide(0.5));
        m.offer(item(0.2, 2, false), wide(0.2));
        assert_eq!(m.exact_evaluations(), 0);
        // Within the enclosure width: decided exactly.
        m.offer(item(0.5 + 1e-9, 3, false), wide(0.5 + 1e-9));
        assert_eq!(m.exact_evaluations(), 2);
        let (best, exact) = m.finish().unwrap();
        assert_eq!(best.label, 3);
        assert_eq!(exact, rational(0.5 + 1e-9));
    }

    #[test]
    fn ties_keep_the_first_unless_the_item_says_otherwise() {
        let mut first = FilteredMax::new(());
        first.offer(item(0.5, 7, false), wide(0.5));
        first.offer(item(0.5, 3, false), wide(0.5));
        assert_eq!(first.finish().unwrap().0.label, 7);

        let mut canonical = FilteredMax::new(());
        canonical.offer(item(0.5, 7, true), wide(0.5));
        canonical.offer(item(0.5, 3, true), wide(0.5));
        canonical.offer(item(0.5, 5, true), wide(0.5));
        assert_eq!(canonical.finish().unwrap().0.label, 3);
    }

    #[test]
    fn merge_equals_one_stream_and_adds_the_evaluations() {
        let values = [0.3, 0.9, 0.9 - 1e-12, 0.1, 0.9, 0.45];
        let mut all = FilteredMax::new(());
        let (mut left, mut right) = (FilteredMax::new(()), FilteredMax::new(()));
        for (i, &v) in values.iter().enumerate() {
            let it = item(v, i as u32, true);
            all.offer(it.clone(), wide(v));
            if i % 2 == 0 {
                left.offer(it, wide(v));
            } else {
                right.offer(it, wide(v));
            }
        }
        left.merge(right);
        let (a, ea) = all.finish().unwrap();
        let (b, eb) = left.finish().unwrap();
        assert_eq!(ea, eb);
        assert_eq!(a.label, b.label);
        assert_eq!(a.label, 1);
    }

    #[test]
    fn empty_has_nothing_to_finish() {
        assert!(FilteredMax::<Item>::new(()).finish().is_none());
    }
}
