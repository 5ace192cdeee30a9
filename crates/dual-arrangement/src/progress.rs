//! Progress of the dual engine in work units, for a caller's display (a bar with an ETA).
//!
//! The engine runs in two phases ([`Phase`]), each reported as `progress(phase, done, total)`
//! with `total` fixed for the phase, `done` strictly increasing, and `done == total` exactly
//! once, in the phase's last report; a phase with nothing to do reports `(0, 0)` once. Units are
//! chosen so that each costs about the same time, so the fraction done is the fraction of the
//! phase's time:
//! - [`Phase::Build`]: inserting a line into an arrangement of `k` lines counts `k` units (its
//!   zone has O(k) edges, by the zone theorem). The boundary lines come first, so the `i`-th
//!   new data line (from 0) counts `4 + i`, and `m` new lines `4m + m(m - 1)/2` in all, about
//!   `N^2 / 2` ([`build_work`]). One report per line inserted.
//! - [`Phase::Evaluate`]: one unit per vertex record of the frozen arrangement (the finite
//!   vertices and the lines' ends at infinity), reported every
//!   [`EVALUATE_REPORT_VERTICES`] vertices and once at the end (after the special slopes, the
//!   verticals and the corner lines, whose cost is below that of the vertices).
//!
//! There is no global state: the observer is a closure the caller passes, and it costs one call
//! per line inserted and one per `EVALUATE_REPORT_VERTICES` vertices.

/// A phase of the dual engine.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Phase {
    /// Inserting the data lines into the arrangement of the boundary lines.
    Build,
    /// Evaluating `d` at the candidate lines of the frozen arrangement.
    Evaluate,
}

/// The lines of the arrangement before the first data line: the duals of the four corners.
const BOUNDARY_LINES: u64 = 4;

/// Vertex records evaluated between two [`Phase::Evaluate`] reports.
pub const EVALUATE_REPORT_VERTICES: usize = 1 << 16;

/// The work units of inserting the `i`-th new data line (from 0): the lines already there.
#[inline]
pub(crate) fn insertion_work(i: usize) -> u64 {
    BOUNDARY_LINES + i as u64
}

/// The work units of [`Phase::Build`] for `new_lines` new data lines: `4m + m(m - 1)/2`.
///
/// ```
/// use dual_arrangement::build_work;
/// assert_eq!(build_work(0), 0);
/// assert_eq!(build_work(3), 4 + 5 + 6);
/// ```
pub fn build_work(new_lines: usize) -> u64 {
    let m = new_lines as u64;
    BOUNDARY_LINES * m + m * m.saturating_sub(1) / 2
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn build_work_is_the_sum_of_the_insertions() {
        for m in 0..50 {
            assert_eq!(build_work(m), (0..m).map(insertion_work).sum::<u64>());
        }
    }
}
