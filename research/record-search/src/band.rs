//! The band of [`bound_anneal`](crate::bound_anneal()): every candidate line of the current
//! pattern whose `d` may reach a level `theta`, so that a move needs only a run over its region.
//!
//! # Invariant
//! For the current pattern `P`, the band holds every candidate line `L` of `P` with
//! `d(L) >= theta`, with its exact counts (and some lines below `theta` whose enclosure reaches
//! it). A move of one point `p -> q` changes exactly the lines that do not have `p` and `q`
//! strictly on one side; the others, and their `d`, are the same in `P'`. So with `R` the exact
//! maximum over the move's region ([`line_bound::Options::separating`], which holds every
//! changed candidate line of `P'` and the six corner lines) and `M` the exact maximum over the
//! band's unchanged lines, every candidate line of `P'` is either in the region (at most `R`),
//! in the band (at most `M`) or unchanged and below `theta`: when `max(R, M) >= theta`,
//! `D(P') = max(R, M)` exactly. The band of `P'` is the unchanged lines plus the region's lines
//! collected at `theta` ([`line_bound::Options::collect_above`]); the invariant holds again.

use edge_core::Candidate;
use edge_core::best::ExactLine;
use geom_predicates::filtered_max::Contender;
use geom_predicates::{Enclosure, Point, orient};

/// One line of the band, with its exact value once it was needed.
#[derive(Clone, Debug)]
struct BandLine {
    line: Candidate,
    enclosure: Enclosure,
    exact: Option<ExactLine>,
}

/// Every candidate line whose `d` may reach `theta` (module doc), by upper end of the
/// enclosure, highest first.
#[derive(Clone, Debug)]
pub(crate) struct Band {
    /// The level (a proven f64).
    pub theta: f64,
    lines: Vec<BandLine>,
}

/// Exactly: are `p` and `q` strictly on the same side of the line through `a` and `b` (so that
/// moving a point from one to the other leaves the line's counts unchanged)?
pub(crate) fn strictly_one_side(a: Point, b: Point, p: Point, q: Point) -> bool {
    let sp = orient(a, b, p).signum();
    sp != 0 && sp == orient(a, b, q).signum()
}

/// Exactly: does the move `p -> q` change the line?
fn changes(line: &Candidate, p: Point, q: Point) -> bool {
    let [a, b] = line.through;
    !strictly_one_side(a, b, p, q)
}

impl Band {
    /// The band of a run collected at `theta` over the whole line space.
    pub fn new(theta: f64, collected: Vec<(Candidate, Enclosure)>) -> Band {
        let mut band = Band {
            theta,
            lines: Vec::new(),
        };
        band.extend(collected);
        band
    }

    fn extend(&mut self, collected: Vec<(Candidate, Enclosure)>) {
        self.lines
            .extend(collected.into_iter().map(|(line, enclosure)| BandLine {
                line,
                enclosure,
                exact: None,
            }));
        self.lines
            .sort_by(|a, b| b.enclosure.hi.total_cmp(&a.enclosure.hi));
    }

    /// The exact maximum over the lines the move `p -> q` leaves unchanged, with its line
    /// (`None` when every line changes). Lines are evaluated exactly only while their
    /// enclosure can still beat the best so far, and keep their value.
    pub fn max_unchanged(
        &mut self,
        n: usize,
        p: Point,
        q: Point,
    ) -> Option<(Candidate, ExactLine)> {
        let mut best: Option<usize> = None;
        let mut best_lo = f64::NEG_INFINITY;
        for k in 0..self.lines.len() {
            if self.lines[k].enclosure.hi < best_lo {
                break;
            }
            if changes(&self.lines[k].line, p, q) {
                continue;
            }
            if self.lines[k].exact.is_none() {
                self.lines[k].exact = Some(self.lines[k].line.evaluate(&n));
            }
            let value = |k: usize| self.lines[k].exact.as_ref().expect("evaluated").value();
            if best.is_none_or(|b| value(k) > value(b)) {
                best = Some(k);
                best_lo = best_lo.max(self.lines[k].enclosure.lo);
            }
        }
        best.map(|b| {
            let l = &self.lines[b];
            (l.line, l.exact.clone().expect("evaluated"))
        })
    }

    /// The band after the move `p -> q`: its unchanged lines and the region's `collected`.
    pub fn apply_move(&mut self, p: Point, q: Point, collected: Vec<(Candidate, Enclosure)>) {
        self.lines.retain(|l| !changes(&l.line, p, q));
        self.extend(collected);
    }
}
