//! The sweep on several threads: pivot chunks on a rayon pool, merged exactly in chunk order.
//!
//! The distinct pivots are cut into at most 64 chunks of consecutive pivots; each chunk feeds
//! its own [`BestLine`] on a worker of a rayon pool of the requested size. The trackers come
//! back in chunk order (an indexed parallel `collect` keeps order whatever the scheduling) and
//! are merged in that order; a merge replaces the held line only by a strictly larger one. So
//! the result is the one a single thread visiting the chunks in order would hold: the same
//! rational and the same certificate, whatever the number of threads.
//!
//! Complexity: that of [`sweep`](crate::sweep), divided among the threads; memory O(N) per
//! worker.

use crate::{Multiset, sweep_pivots};
use edge_core::{BestLine, EdgeDiscrepancy, EngineError};
use geom_predicates::Point;
use rayon::prelude::*;
use std::sync::atomic::{AtomicUsize, Ordering};

/// [`sweep`](crate::sweep) on `threads` threads (0 is taken as 1). `progress(done, total)` is
/// called after each chunk of pivots, from the worker that finished it, with `done` the
/// pivots swept so far and `total` the distinct pivots.
///
/// The result, certificate included, does not depend on `threads`:
///
/// ```
/// use geom_predicates::Point;
/// let pts: Vec<Point> = (0..40u32)
///     .map(|i| Point::new(f64::from(i * 7 % 40) / 40.0, f64::from(i * 11 % 41) / 41.0).unwrap())
///     .collect();
/// let one = primal_sweep::sweep(&pts).unwrap();
/// let two = primal_sweep::sweep_threads(&pts, 2, |done, total| assert!(done <= total)).unwrap();
/// assert_eq!(one.certificate, two.certificate);
/// ```
///
/// # Errors
/// [`EngineError::EmptyInput`] for no points.
pub fn sweep_threads(
    points: &[Point],
    threads: usize,
    progress: impl Fn(usize, usize) + Sync,
) -> Result<EdgeDiscrepancy, EngineError> {
    if points.is_empty() {
        return Err(EngineError::EmptyInput);
    }
    let set = Multiset::new(points);
    let total = set.distinct().len();
    let chunk = total.div_ceil(64).max(1);
    let chunks = total.div_ceil(chunk);
    let done = AtomicUsize::new(0);
    let sweep_chunk = |c: usize| {
        let pivots = c * chunk..((c + 1) * chunk).min(total);
        let swept = pivots.len();
        let mut best = BestLine::new(set.len());
        sweep_pivots(&set, pivots, &mut best);
        let d = done.fetch_add(swept, Ordering::Relaxed) + swept;
        progress(d, total);
        best
    };
    // A pool that cannot start (no threads to be had) changes the speed, not the answer: the
    // chunks then run here, in order.
    let trackers: Vec<BestLine> = match rayon::ThreadPoolBuilder::new()
        .num_threads(threads.clamp(1, chunks))
        .build()
    {
        Ok(pool) => pool.install(|| (0..chunks).into_par_iter().map(sweep_chunk).collect()),
        Err(_) => (0..chunks).map(sweep_chunk).collect(),
    };
    let mut merged = BestLine::new(set.len());
    for best in trackers {
        merged.merge(best);
    }
    merged.offer_corner_pairs(points);
    merged.into_result()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn threads_change_nothing_not_even_the_certificate() {
        let pts: Vec<Point> = (0..300u64)
            .map(|i| {
                let x = ((i * 7919) % 300) as f64 / 300.0;
                let y = ((i * 104_729) % 307) as f64 / 307.0;
                Point::new(x, y).unwrap()
            })
            .collect();
        let one = crate::sweep(&pts).unwrap();
        for t in [0, 1, 2, 3, 8] {
            let many = sweep_threads(&pts, t, |_, _| {}).unwrap();
            assert_eq!(many.certificate, one.certificate, "{t} threads");
            assert_eq!(many.stats.candidates, one.stats.candidates);
        }
        assert_eq!(
            sweep_threads(&[], 2, |_, _| {}),
            Err(EngineError::EmptyInput)
        );
    }

    #[test]
    fn progress_reaches_the_total_once() {
        let pts: Vec<Point> = (0..130u64)
            .map(|i| Point::new((i % 13) as f64 / 13.0, (i / 13) as f64 / 10.0).unwrap())
            .collect();
        let seen = std::sync::Mutex::new(Vec::new());
        sweep_threads(&pts, 2, |d, t| seen.lock().unwrap().push((d, t))).unwrap();
        let seen = seen.into_inner().unwrap();
        let total = seen[0].1;
        assert_eq!(seen.iter().filter(|&&(d, _)| d == total).count(), 1);
        assert!(seen.iter().all(|&(d, t)| t == total && d <= t));
    }
}
