//! Discrepancy of point sets in the unit square for boxes anchored at the origin (section 3
//! of Dobkin & Mitchell 1993), computed exactly.
//!
//! - [`l2_star`] / [`l2_star_warnock`]: the L2-star discrepancy `T_N` by Warnock's formula,
//!   in `O(N log N)` and `O(N^2)`. The sums are accumulated exactly in integers (every f64 is
//!   dyadic), so `T_N^2` comes out as an exact rational and its f64 is correctly rounded;
//!   the float formula, as SciPy evaluates it, cancels away most digits at large `N`.
//! - [`l2_family()`] / [`l2_discrepancy`]: the centered, wrap-around and mixture L2
//!   discrepancies (SciPy's `CD`, `WD`, `MD`), their squares as exact rationals, in
//!   `O(N log N)`.
//! - [`star_discrepancy`]: the L-infinity star discrepancy `D*_N` over open and closed
//!   anchored boxes, exactly, in `O(N log^2 N)` (a kinetic segment tree over the candidate
//!   right edges), with the canonical worst box as a certificate ([`AnchoredBox`]);
//!   [`star_discrepancy_quadratic`] is the `O(N^2)` sweep and [`star_discrepancy_naive`] the
//!   `O(N^3)` brute force it is tested against, box for box.
//!
//! Inputs are [`Point`]s: finite binary64 coordinates in `[0, 1]`, duplicates counted with
//! their multiplicity, treated as the exact dyadic rationals they are.
//!
//! ```
//! use box_discrepancy::{l2_star, star_discrepancy};
//! let z = sampling_patterns::zaremba(16);
//! let t = l2_star(&z).unwrap();
//! assert_eq!(format!("{:.4}", t.value), "0.0358"); // Table 1 of the paper
//! let d = star_discrepancy(&z).unwrap();
//! assert!(d.worst.check(&z));
//! ```
//!
//! # References
//! - D. P. Dobkin, D. P. Mitchell, *Random-edge discrepancy of supersampling patterns*,
//!   Graphics Interface 1993, section 3 and Table 1.
//! - T. T. Warnock, *Computational investigations of low-discrepancy point sets*, 1972.
//! - H. Niederreiter, *Random Number Generation and Quasi-Monte Carlo Methods*, SIAM 1992.
//!
//! # Paths
//!
//! Deliberately, every item is used at the crate root (`box_discrepancy::l2_star`), and the
//! modules [`l2`], [`l2_family`](mod@l2_family) and [`star`] are public only for their docs
//! (what each computes, its invariant, its proofs). So their items have a second path through
//! the module, not to be used: [`L2Star`], [`l2_star`], [`l2_star_warnock`] (in [`l2`]);
//! [`L2Discrepancy`], [`L2Kind`], [`l2_discrepancy`], [`l2_family()`] (in
//! [`l2_family`](mod@l2_family)); [`AnchoredBox`], [`BoxKind`], [`StarDiscrepancy`],
//! [`star_discrepancy_naive`], [`star_discrepancy_quadratic`] (in [`star`]).
//! [`star_discrepancy`], [`star_discrepancy_with_progress`] and [`BoxError`] have the root path
//! only. [`Point`] is re-exported so that callers need not depend on `geom-predicates` to name
//! the input type; it is `geom_predicates::Point`.

#![forbid(unsafe_code)]

use std::fmt;

pub use geom_predicates::Point;

mod exact;
mod kinetic;
pub mod l2;
pub mod l2_family;
pub mod star;
mod star_fast;
mod tracker;
mod wide;

pub use l2::{L2Star, l2_star, l2_star_warnock};
pub use l2_family::{L2Discrepancy, L2Kind, l2_discrepancy, l2_family};
pub use star::{
    AnchoredBox, BoxKind, StarDiscrepancy, star_discrepancy_naive, star_discrepancy_quadratic,
};
pub use star_fast::{star_discrepancy, star_discrepancy_with_progress};

/// Why a discrepancy could not be computed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum BoxError {
    /// The point set is empty: the discrepancy `|area - count / N|` needs `N > 0`.
    Empty,
}

impl fmt::Display for BoxError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            BoxError::Empty => f.write_str("the discrepancy of an empty point set is undefined"),
        }
    }
}

impl std::error::Error for BoxError {}
