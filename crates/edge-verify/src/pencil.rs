//! The lines through one point, in angular order, with the weight on each side: the proof
//! replay's own radial sweep (it shares no code with the engines').
//!
//! Each other item `q` (a weighted point, or a point of weight 0 that only defines a line) is
//! reduced to the upper half-plane about the pivot `p`: its vector `v = q - p` is *flipped* to
//! `-v` when `v_y < 0`, or `v_y = 0` and `v_x < 0` (exact comparisons of coordinates). The
//! reduced vectors are sorted by angle in `[0, pi)` with the exact orientation as comparator
//! (`a` before `b` iff `a x b > 0`), and equal angles form one line through `p`.
//!
//! Invariant of the turn: with the direction `u(theta)` turning from `0-` to `pi`, `left` is the
//! weight strictly left of `u` before each group: at `0-` every unflipped item, then at a group
//! its unflipped members leave the left side (they are on the line) and after it its flipped
//! members join it. So each line's counts cost O(1) after an `O(K log K)` sort of `K` items,
//! instead of `O(K)` each.

use std::cmp::Ordering;

/// An item about the pivot: a point, its weight (0 for a point that only defines a line) and
/// its index among the data points (`None` for the others).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Item {
    pub point: (f64, f64),
    pub weight: u64,
    pub index: Option<usize>,
}

/// One line through the pivot as the turn reaches it.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Line {
    /// A point of the line other than the pivot.
    pub through: (f64, f64),
    /// Whether the reduced direction of the line points to `x > 0` (it is not vertical then).
    pub rightward: bool,
    /// Whether the line is vertical.
    pub vertical: bool,
    /// The weight strictly left of the reduced direction, and on the line (the pivot's own
    /// weight not included).
    pub left: u64,
    pub on: u64,
    /// The least data index on the line (the pivot's not included).
    pub least_index: Option<usize>,
}

/// Calls `visit` with every line through `p` and an item, once each, in angular order;
/// `orient` is the exact orientation `(b - a) x (c - a)`. Stops at the first error.
pub(crate) fn turn<E>(
    p: (f64, f64),
    items: &mut [Item],
    mut orient: impl FnMut((f64, f64), (f64, f64), (f64, f64)) -> Ordering,
    mut visit: impl FnMut(Line) -> Result<(), E>,
) -> Result<(), E> {
    let flipped = |q: (f64, f64)| q.1 < p.1 || (q.1 == p.1 && q.0 < p.0);
    // a x b for reduced vectors: the orientation, negated once per flip.
    let mut cross = |a: (f64, f64), b: (f64, f64)| {
        let o = orient(p, a, b);
        if flipped(a) != flipped(b) {
            o.reverse()
        } else {
            o
        }
    };
    items.sort_by(|a, b| cross(b.point, a.point));
    let mut left: u64 = items
        .iter()
        .filter(|it| !flipped(it.point))
        .map(|it| it.weight)
        .sum();
    let mut start = 0;
    while start < items.len() {
        let mut end = start + 1;
        while end < items.len() && cross(items[start].point, items[end].point) == Ordering::Equal {
            end += 1;
        }
        let group = &items[start..end];
        let (mut on, mut leaving, mut joining) = (0, 0, 0);
        for it in group {
            on += it.weight;
            if flipped(it.point) {
                joining += it.weight;
            } else {
                leaving += it.weight;
            }
        }
        let q = group[0].point;
        // The reduced direction: q - p, or p - q when flipped.
        let dx = if flipped(q) { p.0 - q.0 } else { q.0 - p.0 };
        let open = left - leaving;
        visit(Line {
            through: q,
            rightward: dx > 0.0,
            vertical: q.0 == p.0,
            left: open,
            on,
            least_index: group.iter().filter_map(|it| it.index).min(),
        })?;
        left = open + joining;
        start = end;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn orient(a: (f64, f64), b: (f64, f64), c: (f64, f64)) -> Ordering {
        let d = (b.0 - a.0) * (c.1 - a.1) - (b.1 - a.1) * (c.0 - a.0);
        d.partial_cmp(&0.0).unwrap()
    }

    #[test]
    fn every_line_has_the_counts_of_a_direct_count() {
        // Small dyadic coordinates: the f64 orientation is exact.
        let pts = [
            (0.5, 0.5),
            (0.25, 0.25),
            (0.75, 0.75),
            (0.5, 0.875),
            (0.125, 0.625),
            (0.875, 0.5),
            (0.0, 0.0),
            (0.25, 0.5),
            (0.75, 0.25),
        ];
        let p = pts[0];
        let mut items: Vec<Item> = pts[1..]
            .iter()
            .enumerate()
            .map(|(j, &q)| Item {
                point: q,
                weight: 1 + j as u64 % 2,
                index: Some(j),
            })
            .collect();
        let all = items.clone();
        let mut lines = 0;
        turn::<()>(p, &mut items, orient, |l| {
            lines += 1;
            // The reduced direction u, and the counts against it directly.
            let flip = l.through.1 < p.1 || (l.through.1 == p.1 && l.through.0 < p.0);
            let u = if flip {
                (p.0 - l.through.0, p.1 - l.through.1)
            } else {
                (l.through.0 - p.0, l.through.1 - p.1)
            };
            let side = |q: (f64, f64)| {
                let c = u.0 * (q.1 - p.1) - u.1 * (q.0 - p.0);
                c.partial_cmp(&0.0).unwrap()
            };
            let left: u64 = all
                .iter()
                .filter(|it| side(it.point) == Ordering::Greater)
                .map(|it| it.weight)
                .sum();
            let on: u64 = all
                .iter()
                .filter(|it| side(it.point) == Ordering::Equal)
                .map(|it| it.weight)
                .sum();
            assert_eq!((l.left, l.on), (left, on), "{l:?}");
            assert_eq!(l.rightward, u.0 > 0.0);
            Ok(())
        })
        .unwrap();
        // (0.25, 0.25), (0.75, 0.75), (0, 0) are one line through the centre; so are (0.25, 0.5)
        // and (0.875, 0.5), the horizontal: 8 items on 5 lines.
        assert_eq!(lines, 5);
    }
}
