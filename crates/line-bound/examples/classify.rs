//! The classification loop alone: ns per point-against-line classification of each kernel, by
//! the size of the range classified (the cells of a search hold from a few points to all).
//!
//! `cargo run --release -p line-bound --example classify -- [SIZE ...]` (default 16 64 256
//! 1024 4096 65536 1048576). Points uniform in the square, lines through its middle (about half
//! the points kept each way), both halves of a split per round ([`Soa::split`]). Then the
//! machine's copy bandwidth (a 256 MiB buffer copied), the bound a memory-bound loop meets: a
//! split reads 12 bytes a point and writes about as many.

use line_bound::classify::{Kernel, PAD, Soa};
use std::time::Instant;

fn main() {
    let sizes: Vec<usize> = std::env::args()
        .skip(1)
        .map(|a| a.parse().expect("a size"))
        .collect();
    let sizes = if sizes.is_empty() {
        vec![16, 64, 256, 1024, 4096, 65536, 1 << 20]
    } else {
        sizes
    };
    let mut seed = 1u64;
    let mut next = || {
        seed = seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (seed >> 11) as f64 / (1u64 << 53) as f64
    };
    println!("| points per range | kernel | ns per classification |\n|---|---|---|");
    for &n in &sizes {
        let pts: Vec<(f64, f64, u32)> = (0..n).map(|_| (next(), next(), 1)).collect();
        let lines: Vec<(f64, f64)> = (0..64)
            .map(|_| (0.25 + next() / 2.0, next() - 0.5))
            .collect();
        for kernel in Kernel::runnable() {
            let fresh = Soa::from_points(kernel, pts.iter().copied());
            let rounds = (100_000_000 / n).max(1);
            let (t, mut kept) = (Instant::now(), 0usize);
            let mut soa = fresh.clone();
            for r in 0..rounds {
                // Each round splits the same points (the split overwrites them in place).
                if r % 64 == 0 {
                    soa = fresh.clone();
                }
                let line = lines[r % lines.len()];
                let [(a, _), (b, _)] = soa.split(0..n, ((line.0 + 0.01, line.1), line), n + PAD);
                kept += a + b;
            }
            let ns = t.elapsed().as_secs_f64() * 1e9 / (2 * rounds * n) as f64;
            println!("| {n} | {kernel} | {ns:.3} |");
            assert!(kept > 0);
        }
    }
    let mb = 256usize << 20;
    let src = vec![1u8; mb];
    let mut dst = vec![0u8; mb];
    let t = Instant::now();
    for _ in 0..8 {
        dst.copy_from_slice(&src);
        std::hint::black_box(&mut dst);
    }
    let gbs = (8 * 2 * mb) as f64 / t.elapsed().as_secs_f64() / 1e9;
    println!("\ncopy bandwidth, one thread: {gbs:.1} GB/s (bytes read + written)");
}
