//! The points of a large pattern as a density image: a `cells x cells` histogram of the square,
//! each cell holding how many of its points are counted and how many are not, written out as
//! runs of equal-looking cells along each row so that the SVG stays small.
//!
//! A cell's look is quantised: its share of counted points to tenths, its opacity (the number of
//! points against twice the mean per cell, so an average cell is half opaque and a cell with
//! twice the mean or more fully opaque) to twentieths, with a least visible step for a cell
//! holding any point. An empty cell is not drawn.

/// How many opacity steps a cell's density is rounded to.
pub const ALPHA_STEPS: u32 = 20;
/// How many steps a cell's share of counted points is rounded to.
pub const SHARE_STEPS: u32 = 10;

/// Counts of points per cell of the unit square, rows from the top (y = 1) down.
#[derive(Clone, Debug)]
pub struct Histogram {
    cells: usize,
    counted: Vec<u32>,
    other: Vec<u32>,
    total: u64,
}

/// Consecutive cells of one row, `[col0, col1)`, that look the same.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Run {
    /// The row, 0 at the top of the square.
    pub row: usize,
    /// The first column, 0 at the left.
    pub col0: usize,
    /// One past the last column.
    pub col1: usize,
    /// The counted share of the run's points in steps of `1 / SHARE_STEPS`.
    pub share: u32,
    /// The opacity in steps of `1 / ALPHA_STEPS`, from 1 to `ALPHA_STEPS`.
    pub alpha: u32,
}

impl Histogram {
    /// An empty histogram of `cells x cells` cells (`cells >= 1`).
    pub fn new(cells: usize) -> Histogram {
        assert!(cells >= 1, "bug: a histogram of no cells");
        Histogram {
            cells,
            counted: vec![0; cells * cells],
            other: vec![0; cells * cells],
            total: 0,
        }
    }

    /// Adds the point `(x, y)` of the square, counted or not. Points on the right or top edge
    /// fall in the last column or the top row.
    pub fn add(&mut self, (x, y): (f64, f64), counted: bool) {
        let k = self.cells as f64;
        let last = self.cells - 1;
        let col = ((x * k) as usize).min(last);
        let row = (((1.0 - y) * k) as usize).min(last);
        let i = row * self.cells + col;
        if counted {
            self.counted[i] += 1;
        } else {
            self.other[i] += 1;
        }
        self.total += 1;
    }

    /// The non-empty cells as runs of equal look, row by row, left to right.
    pub fn runs(&self) -> Vec<Run> {
        let mean = self.total as f64 / (self.cells * self.cells) as f64;
        let look = |i: usize| -> Option<(u32, u32)> {
            let (c, o) = (self.counted[i], self.other[i]);
            let t = c + o;
            (t > 0).then(|| {
                let share = (f64::from(c) / f64::from(t) * f64::from(SHARE_STEPS)).round();
                let alpha = (f64::from(t) / (2.0 * mean) * f64::from(ALPHA_STEPS)).round();
                (share as u32, (alpha as u32).clamp(1, ALPHA_STEPS))
            })
        };
        let mut runs = Vec::new();
        for row in 0..self.cells {
            let mut col = 0;
            while col < self.cells {
                let Some(l) = look(row * self.cells + col) else {
                    col += 1;
                    continue;
                };
                let mut end = col + 1;
                while end < self.cells && look(row * self.cells + end) == Some(l) {
                    end += 1;
                }
                runs.push(Run {
                    row,
                    col0: col,
                    col1: end,
                    share: l.0,
                    alpha: l.1,
                });
                col = end;
            }
        }
        runs
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cells_count_their_points_and_equal_neighbours_merge() {
        let mut h = Histogram::new(2);
        // Top-left cell: two counted points; top-right: two counted; bottom-left: one of each.
        h.add((0.1, 0.9), true);
        h.add((0.2, 0.8), true);
        h.add((0.9, 0.9), true);
        h.add((1.0, 1.0), true);
        h.add((0.1, 0.1), true);
        h.add((0.2, 0.0), false);
        // Mean 1.5 per cell: two points are 2 / 3 of twice the mean, 13 of 20 steps.
        assert_eq!(
            h.runs(),
            vec![
                Run {
                    row: 0,
                    col0: 0,
                    col1: 2,
                    share: 10,
                    alpha: 13
                },
                Run {
                    row: 1,
                    col0: 0,
                    col1: 1,
                    share: 5,
                    alpha: 13
                },
            ]
        );
    }

    #[test]
    fn a_crowded_cell_is_fully_opaque_and_a_sparse_one_still_visible() {
        let mut h = Histogram::new(4);
        for _ in 0..1000 {
            h.add((0.1, 0.1), false);
        }
        h.add((0.9, 0.9), false);
        let runs = h.runs();
        assert_eq!(runs.len(), 2);
        assert_eq!((runs[0].alpha, runs[0].share), (1, 0));
        assert_eq!((runs[1].alpha, runs[1].share), (ALPHA_STEPS, 0));
    }
}
