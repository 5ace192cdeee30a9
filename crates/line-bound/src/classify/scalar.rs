//! The portable classification loop, one point at a time.

use super::{From, Line, MARGIN32, Table, To};

/// Copies the points of `from` not proven strictly above (`ABOVE`) or below the line to the
/// front of `to` (at least as long); returns how many, and the total weight of the others.
/// Each point is decided by the f32 filter, or within its margin by the f64 filter on the
/// table's exact coordinates ([`classify`](super)). Branch-free but for that rare case: every
/// point is stored, and the output position advances past the undecided ones only.
#[inline(always)]
pub(super) fn keep_undecided<const ABOVE: bool>(
    (sx, sy, si): From<'_>,
    (dx, dy, di): To<'_>,
    line: Line,
    table: &Table,
) -> (usize, u64) {
    let len = sx.len();
    let (sy, si) = (&sy[..len], &si[..len]);
    let (dx, dy, di) = (&mut dx[..len], &mut dy[..len], &mut di[..len]);
    let (a, s) = (line.0 as f32, line.1 as f32);
    let mut k = 0;
    let mut dropped_w = 0u64;
    for i in 0..len {
        let (x, y, id) = (sx[i], sy[i], si[i]);
        let d = if ABOVE {
            y - (a + s * x)
        } else {
            (a + s * x) - y
        };
        let mut decided = d > MARGIN32;
        // Within the f32 margin (rare; a test of `d` alone, so that the branch is predictable).
        if d.abs() <= MARGIN32 {
            decided = table.decides::<ABOVE>(id, line);
        }
        dx[k] = x;
        dy[k] = y;
        di[k] = id;
        k += usize::from(!decided);
        if !table.unit {
            dropped_w += u64::from(decided) * table.weight(id);
        }
    }
    if table.unit {
        dropped_w = (len - k) as u64;
    }
    (k, dropped_w)
}
