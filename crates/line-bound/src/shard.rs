//! Disjoint parts of the line space for many machines (with the point set's name, [`crate::hash::points_hash`],
//! that a merge compares).
//!
//! The line space is cut into the cells at depth [`SHARD_DEPTH`] per side of both roots
//! (`2 * 8 * 8 = 128` cells, in the order family, `u` index, `v` index); shard `I` of `K`
//! takes the cells whose position in that order is `I mod K`. These are the cells the first,
//! single-threaded phase of the search hands out as tasks (`search::TASK_DEPTH` = 6 halvings,
//! alternating sides); every shard runs that phase in full (it is cheap, `O(N)` per level) and
//! then only its own tasks, so its cells, points and leaves are exactly those of a whole run. The parts are disjoint up to
//! their shared boundaries (a line on a boundary is in two cells, which only evaluates it
//! twice) and together cover both roots, so the exact maximum over the shards' results (the
//! rule of [`FilteredMax`](geom_predicates::filtered_max::FilteredMax), with the canonical
//! choice among equal lines) is the edge discrepancy, with the certificate a single run gives.

use crate::cell::{Cell, Family};
use std::fmt;

/// Halvings of each side of a root for the shard cells: `8 x 8` cells per family.
pub const SHARD_DEPTH: u8 = 3;

/// The number of shard cells, an upper bound on a useful shard count.
pub const SHARD_CELLS: usize = 2 << (2 * SHARD_DEPTH);

/// A shard specification that does not name a part of the line space.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ShardError {
    /// `count` is 0 or above [`SHARD_CELLS`].
    Count(usize),
    /// `index` is not below `count`.
    Index {
        /// The index given.
        index: usize,
        /// The shard count.
        count: usize,
    },
}

impl fmt::Display for ShardError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ShardError::Count(k) => write!(
                f,
                "a shard count must be between 1 and {SHARD_CELLS}, not {k}"
            ),
            ShardError::Index { index, count } => write!(
                f,
                "shard index {index} is not below the shard count {count} (indices run from 0 to {})",
                count.saturating_sub(1)
            ),
        }
    }
}

impl std::error::Error for ShardError {}

/// Every shard cell in the fixed order: family, then `u` index, then `v` index.
pub fn all_cells() -> Vec<Cell> {
    let side = 1usize << SHARD_DEPTH;
    let w = 3.0 / side as f64;
    let mut out = Vec::with_capacity(SHARD_CELLS);
    for family in Family::BOTH {
        for i in 0..side {
            for j in 0..side {
                // Exact: multiples of 3/8 added to -1.
                let u0 = -1.0 + w * i as f64;
                let v0 = -1.0 + w * j as f64;
                out.push(Cell {
                    family,
                    u: [u0, u0 + w],
                    v: [v0, v0 + w],
                    du: SHARD_DEPTH,
                    dv: SHARD_DEPTH,
                });
            }
        }
    }
    out
}

/// The root cells of shard `index` of `count` (indices from 0).
///
/// ```
/// use line_bound::shard::{shard_cells, SHARD_CELLS};
/// let all: usize = (0..3).map(|i| shard_cells(i, 3).unwrap().len()).sum();
/// assert_eq!(all, SHARD_CELLS);
/// assert!(shard_cells(3, 3).is_err());
/// ```
pub fn shard_cells(index: usize, count: usize) -> Result<Vec<Cell>, ShardError> {
    if count == 0 || count > SHARD_CELLS {
        return Err(ShardError::Count(count));
    }
    if index >= count {
        return Err(ShardError::Index { index, count });
    }
    Ok(all_cells()
        .into_iter()
        .enumerate()
        .filter(|(k, _)| k % count == index)
        .map(|(_, c)| c)
        .collect())
}

/// The shard (of `count`) that owns a cell at depth [`SHARD_DEPTH`] per side, by its position
/// in [`all_cells`]; `None` for a cell at another depth.
pub fn shard_of(cell: &Cell, count: usize) -> Option<usize> {
    if cell.du != SHARD_DEPTH || cell.dv != SHARD_DEPTH || count == 0 {
        return None;
    }
    let side = 1usize << SHARD_DEPTH;
    let w = 3.0 / side as f64;
    // Exact: the corners are -1 + w i.
    let i = ((cell.u[0] + 1.0) / w) as usize;
    let j = ((cell.v[0] + 1.0) / w) as usize;
    let f = match cell.family {
        Family::Shallow => 0,
        Family::Steep => 1,
    };
    Some(((f * side + i) * side + j) % count)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_shard_cells_tile_both_roots() {
        let cells = all_cells();
        assert_eq!(cells.len(), SHARD_CELLS);
        for family in Family::BOTH {
            let area: f64 = cells
                .iter()
                .filter(|c| c.family == family)
                .map(|c| (c.u[1] - c.u[0]) * (c.v[1] - c.v[0]))
                .sum();
            assert_eq!(area, 9.0);
        }
        // The same cells as halving the root three times per side.
        let root = Cell::root(Family::Shallow);
        let mut c = root;
        for _ in 0..SHARD_DEPTH {
            c = c.half(true, crate::cell::Half::Low);
            c = c.half(false, crate::cell::Half::Low);
        }
        assert_eq!(c, cells[0]);
    }

    #[test]
    fn shards_partition_the_cells() {
        for k in [1, 2, 5, 128] {
            let mut all: Vec<Cell> = (0..k).flat_map(|i| shard_cells(i, k).unwrap()).collect();
            assert_eq!(all.len(), SHARD_CELLS);
            all.dedup();
            assert_eq!(all.len(), SHARD_CELLS);
        }
        for (pos, c) in all_cells().iter().enumerate() {
            assert_eq!(shard_of(c, 128), Some(pos));
        }
        assert_eq!(shard_cells(0, 0), Err(ShardError::Count(0)));
        assert_eq!(shard_cells(0, 129), Err(ShardError::Count(129)));
    }
}
