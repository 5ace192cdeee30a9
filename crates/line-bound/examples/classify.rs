//! The classification loop alone: ns per point-against-line classification of each kernel, by
//! the size of the range classified (the cells of a search hold from a few points to all).
//!
//! `cargo run --release -p line-bound --example classify -- [SIZE ...]` (default 16 64 256
//! 1024 4096 65536). Points uniform in the square, lines through its middle (about half the
//! points kept each way), both sides per round, as a split classifies them.

use line_bound::classify::{Kernel, Soa};
use std::time::Instant;

fn main() {
    let sizes: Vec<usize> = std::env::args()
        .skip(1)
        .map(|a| a.parse().expect("a size"))
        .collect();
    let sizes = if sizes.is_empty() {
        vec![16, 64, 256, 1024, 4096, 65536]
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
        for kernel in Kernel::ALL.into_iter().filter(|k| k.available()) {
            let mut soa = Soa::from_points(kernel, pts.iter().copied());
            soa.resize(3 * n);
            let rounds = (200_000_000 / n).max(1);
            let (t, mut kept) = (Instant::now(), 0usize);
            for r in 0..rounds {
                let line = lines[r % lines.len()];
                let (a, _) = soa.keep_not_above(0..n, n, line);
                let (b, _) = soa.keep_not_below(0..n, n + a, line);
                kept += a + b;
            }
            let ns = t.elapsed().as_secs_f64() * 1e9 / (2 * rounds * n) as f64;
            println!("| {n} | {kernel} | {ns:.3} |");
            assert!(kept > 0);
        }
    }
}
