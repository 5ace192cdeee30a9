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

use super::{Arrays, Line, PAD, Table, margin32};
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

/// [`Soa::split`](super::Soa::split) with AVX2: both halves of a split in one pass over the
/// points `src..src + len`, the low half's compacted in place from `src`, the high half's from
/// `hi_dst`; returns each half's count and the weight it dropped.
///
/// # Panics
/// Unless `src + len + PAD <= hi_dst` and the arrays hold `hi_dst + len + PAD` points (the
/// caller's invariants), or if the CPU has no AVX2.
pub(super) fn split(
    (xs, ys, ids): Arrays<'_>,
    (src, len, hi_dst): (usize, usize, usize),
    lines: (Line, Line),
    table: &Table,
) -> [(usize, u64); 2] {
    let room = hi_dst + len + PAD;
    assert!(src + len + PAD <= hi_dst);
    assert!(xs.len() >= room && ys.len() >= room && ids.len() >= room);
    assert!(
        super::Kernel::Avx2.available(),
        "bug: the AVX2 kernel chosen on a CPU without AVX2"
    );
    // SAFETY: as for `keep_undecided`: checked above.
    unsafe {
        if table.unit {
            split_avx2::<true>((xs, ys, ids), (src, len, hi_dst), lines, table)
        } else {
            split_avx2::<false>((xs, ys, ids), (src, len, hi_dst), lines, table)
        }
    }
}

/// The loop of [`split`].
///
/// # Safety
/// The CPU has AVX2, POPCNT and BMI1; `src + len + PAD <= hi_dst`, and the three arrays hold
/// at least `hi_dst + len + PAD` points.
#[target_feature(enable = "avx2,popcnt,bmi1")]
unsafe fn split_avx2<const UNIT: bool>(
    (xs, ys, ids): Arrays<'_>,
    (src, len, hi_dst): (usize, usize, usize),
    (lo_line, hi_line): (Line, Line),
    table: &Table,
) -> [(usize, u64); 2] {
    let (px, py, pi) = (xs.as_mut_ptr(), ys.as_mut_ptr(), ids.as_mut_ptr());
    let (la, ls) = (
        _mm256_set1_ps(lo_line.0 as f32),
        _mm256_set1_ps(lo_line.1 as f32),
    );
    let (ha, hs) = (
        _mm256_set1_ps(hi_line.0 as f32),
        _mm256_set1_ps(hi_line.1 as f32),
    );
    let (vm_lo, vm_hi) = (
        _mm256_set1_ps(margin32(lo_line)),
        _mm256_set1_ps(margin32(hi_line)),
    );
    let sign = _mm256_set1_ps(-0.0);
    let (mut w_lo, mut w_hi) = (0u64, 0u64);
    // The next point read (a), and written for each half (b_lo in place, b_hi above).
    let (mut a, mut b_lo, mut b_hi, end) = (src, src, hi_dst, src + len);
    while a < end {
        let valid = if end - a >= 8 {
            0xFF
        } else {
            (1u32 << (end - a)) - 1
        };
        // SAFETY: a < end, so this step reads [a, a + 8), below src + len + PAD <= hi_dst.
        // b_lo <= a: the low half's store [b_lo, b_lo + 8) lies below a + 8 (never past
        // src + len + PAD, never on the high half's points) and overwrites only points this
        // step has loaded. b_hi - hi_dst <= a - src < len: the high half's store lies below
        // hi_dst + len + PAD. Lanes past the source's end are masked out of every decision.
        unsafe {
            let x = _mm256_loadu_ps(px.add(a));
            let y = _mm256_loadu_ps(py.add(a));
            let id = _mm256_loadu_si256(pi.add(a).cast());
            let d_lo = _mm256_sub_ps(y, _mm256_add_ps(la, _mm256_mul_ps(ls, x)));
            let d_hi = _mm256_sub_ps(_mm256_add_ps(ha, _mm256_mul_ps(hs, x)), y);
            let mut above = _mm256_movemask_ps(_mm256_cmp_ps::<_CMP_GT_OQ>(d_lo, vm_lo)) as u32;
            let mut below = _mm256_movemask_ps(_mm256_cmp_ps::<_CMP_GT_OQ>(d_hi, vm_hi)) as u32;
            let near_lo = _mm256_cmp_ps::<_CMP_LE_OQ>(_mm256_andnot_ps(sign, d_lo), vm_lo);
            let near_hi = _mm256_cmp_ps::<_CMP_LE_OQ>(_mm256_andnot_ps(sign, d_hi), vm_hi);
            let near_lo = _mm256_movemask_ps(near_lo) as u32 & valid;
            let near_hi = _mm256_movemask_ps(near_hi) as u32 & valid;
            if (near_lo | near_hi) != 0 {
                above |= decided_near::<true>(table, pi.add(a), near_lo, lo_line);
                below |= decided_near::<false>(table, pi.add(a), near_hi, hi_line);
            }
            let kept_hi = !below & valid;
            let p = _mm256_loadu_si256(PACK[kept_hi as usize].as_ptr().cast());
            _mm256_storeu_ps(px.add(b_hi), _mm256_permutevar8x32_ps(x, p));
            _mm256_storeu_ps(py.add(b_hi), _mm256_permutevar8x32_ps(y, p));
            let ik = _mm256_permutevar8x32_epi32(id, p);
            _mm256_storeu_si256(pi.add(b_hi).cast(), ik);
            if !UNIT {
                let lane_ids = std::slice::from_raw_parts(pi.add(a), 8);
                w_lo += table.weight_of(lane_ids, above & valid);
                w_hi += table.weight_of(lane_ids, below & valid);
            }
            let kept_lo = !above & valid;
            let p = _mm256_loadu_si256(PACK[kept_lo as usize].as_ptr().cast());
            _mm256_storeu_ps(px.add(b_lo), _mm256_permutevar8x32_ps(x, p));
            _mm256_storeu_ps(py.add(b_lo), _mm256_permutevar8x32_ps(y, p));
            _mm256_storeu_si256(pi.add(b_lo).cast(), _mm256_permutevar8x32_epi32(id, p));
            b_hi += kept_hi.count_ones() as usize;
            b_lo += kept_lo.count_ones() as usize;
        }
        a += 8;
    }
    let (k_lo, k_hi) = (b_lo - src, b_hi - hi_dst);
    if UNIT {
        (w_lo, w_hi) = ((len - k_lo) as u64, (len - k_hi) as u64);
    }
    [(k_lo, w_lo), (k_hi, w_hi)]
}

/// The lanes of `near` (within the f32 margin) that the f64 filter decides, on the table's
/// exact coordinates: rare (under 0.2% of the classifications of a 10^5-point Halton set), so kept out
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
