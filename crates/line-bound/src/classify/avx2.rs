//! The AVX2 classification loop: eight points per step, the same decisions as the scalar loop.
//!
//! Each step loads eight `f32` points and their indices, computes `fl32(a' + fl32(s' x'))` and
//! the difference with the same roundings as the scalar loop (a multiply, then an add: no
//! fused multiply-add, whose single rounding could decide a point at the margin differently;
//! not that it would matter for the result, since both filters' decisions are proven), and
//! compares it with the f32 margin; the lanes within it go to the f64 filter one by one. The
//! undecided lanes are packed to the front by a permutation from a table indexed by the 8-bit
//! mask (AVX2 has no compress-store) and stored as whole vectors at the output position, which
//! then advances by their number; the lanes stored past it are overwritten by the next step or
//! lie past the result. The last step masks out the lanes past the source's end.
//!
//! This is the crate's only `unsafe` code: the intrinsics' loads and stores through raw
//! pointers, and the call of a function compiled for AVX2, made only after the CPU was seen to
//! have it ([`Kernel::available`](super::Kernel::available)).

#![allow(unsafe_code)]

use super::{Arrays, Line, MARGIN32, PAD, Table};
use std::arch::x86_64::*;

/// For each 8-bit mask of kept lanes, the lane indices that move the kept 32-bit lanes to the
/// front, in order (the rest zero).
const PACK: [[u32; 8]; 256] = pack_table();

const fn pack_table() -> [[u32; 8]; 256] {
    let mut t = [[0u32; 8]; 256];
    let mut m = 0;
    while m < 256 {
        let (mut k, mut lane) = (0, 0);
        while lane < 8 {
            if m & (1 << lane) != 0 {
                t[m][k] = lane as u32;
                k += 1;
            }
            lane += 1;
        }
        m += 1;
    }
    t
}

/// [`keep_undecided`](super::keep_undecided) with AVX2: copies the points `src..src + len` of
/// the arrays not proven strictly above (`ABOVE`) or below the line to `dst..`; returns how
/// many, and the total weight of the others. The last step reads up to [`PAD`] points past the
/// source's end and writes up to as many past the result's (its lanes past the source are
/// masked out).
///
/// # Panics
/// Unless `src + len <= dst` and the arrays hold `dst + len + PAD` points (the caller's
/// invariants), or if the CPU has no AVX2 (the kernel is chosen only where it has).
pub(super) fn keep_undecided<const ABOVE: bool>(
    (xs, ys, ids): Arrays<'_>,
    (src, len, dst): (usize, usize, usize),
    line: Line,
    table: &Table,
) -> (usize, u64) {
    let room = dst + len + PAD;
    assert!(src + len <= dst && xs.len() >= room && ys.len() >= room && ids.len() >= room);
    assert!(
        super::Kernel::Avx2.available(),
        "bug: the AVX2 kernel chosen on a CPU without AVX2"
    );
    // SAFETY: the CPU has AVX2, POPCNT and BMI1, and the arrays have the room the loop relies
    // on (both checked above).
    unsafe {
        if table.unit {
            keep_undecided_avx2::<ABOVE, true>((xs, ys, ids), (src, len, dst), line, table)
        } else {
            keep_undecided_avx2::<ABOVE, false>((xs, ys, ids), (src, len, dst), line, table)
        }
    }
}

/// The loop itself; `UNIT`: every weight of the table is 1, so the weight dropped is the
/// number of points dropped.
///
/// # Safety
/// The CPU has AVX2, POPCNT and BMI1; `src + len <= dst` and the three arrays hold at least
/// `dst + len + PAD` points.
#[target_feature(enable = "avx2,popcnt,bmi1")]
unsafe fn keep_undecided_avx2<const ABOVE: bool, const UNIT: bool>(
    (xs, ys, ids): Arrays<'_>,
    (src, len, dst): (usize, usize, usize),
    line: Line,
    table: &Table,
) -> (usize, u64) {
    let (px, py, pi) = (xs.as_mut_ptr(), ys.as_mut_ptr(), ids.as_mut_ptr());
    let (va, vs) = (_mm256_set1_ps(line.0 as f32), _mm256_set1_ps(line.1 as f32));
    let (vm, sign) = (_mm256_set1_ps(MARGIN32), _mm256_set1_ps(-0.0));
    let mut dropped = 0u64;
    // The next point read (a) and written (b); a step writes at most as many as it reads, so
    // b - dst <= a - src.
    let (mut a, mut b, end) = (src, dst, src + len);
    while a < end {
        // The lanes of this step inside the source (all eight but in the last step).
        let valid = if end - a >= 8 {
            0xFF
        } else {
            (1u32 << (end - a)) - 1
        };
        // SAFETY: a < end = src + len, so this step reads [a, a + 8), below
        // src + len + PAD <= dst + PAD; and b < dst + len, so it writes [b, b + 8), below
        // dst + len + PAD: inside the arrays. Lanes read past the source's end hold some earlier
        // point or a result of this loop, and are masked out of every decision and weight.
        unsafe {
            let x = _mm256_loadu_ps(px.add(a));
            let y = _mm256_loadu_ps(py.add(a));
            let id = _mm256_loadu_si256(pi.add(a).cast());
            let t = _mm256_add_ps(va, _mm256_mul_ps(vs, x));
            let d = if ABOVE {
                _mm256_sub_ps(y, t)
            } else {
                _mm256_sub_ps(t, y)
            };
            let mut decided = _mm256_movemask_ps(_mm256_cmp_ps::<_CMP_GT_OQ>(d, vm)) as u32;
            let near = _mm256_cmp_ps::<_CMP_LE_OQ>(_mm256_andnot_ps(sign, d), vm);
            let near = _mm256_movemask_ps(near) as u32 & valid;
            if near != 0 {
                decided |= decided_near::<ABOVE>(table, pi.add(a), near, line);
            }
            let kept = !decided & valid;
            let p = _mm256_loadu_si256(PACK[kept as usize].as_ptr().cast());
            _mm256_storeu_ps(px.add(b), _mm256_permutevar8x32_ps(x, p));
            _mm256_storeu_ps(py.add(b), _mm256_permutevar8x32_ps(y, p));
            let ik = _mm256_permutevar8x32_epi32(id, p);
            _mm256_storeu_si256(pi.add(b).cast(), ik);
            if !UNIT {
                let lane_ids = std::slice::from_raw_parts(pi.add(a), 8);
                dropped += table.weight_of(lane_ids, decided & valid);
            }
            b += kept.count_ones() as usize;
        }
        a += 8;
    }
    let k = b - dst;
    if UNIT {
        dropped = (len - k) as u64;
    }
    (k, dropped)
}

/// The lanes of `near` (within the f32 margin) that the f64 filter decides, on the table's
/// exact coordinates: rare (about 0.2% of the points of a 10^5-point Halton set), so kept out
/// of the loop, whose registers it would otherwise take.
///
/// # Safety
/// `ids` points to eight readable indices of the table.
#[cold]
#[inline(never)]
unsafe fn decided_near<const ABOVE: bool>(
    table: &Table,
    ids: *const u32,
    near: u32,
    line: Line,
) -> u32 {
    // SAFETY: the caller's.
    let ids = unsafe { std::slice::from_raw_parts(ids, 8) };
    let (mut m, mut decided) = (near, 0);
    while m != 0 {
        let j = m.trailing_zeros();
        if table.decides::<ABOVE>(ids[j as usize], line) {
            decided |= 1 << j;
        }
        m &= m - 1;
    }
    decided
}
