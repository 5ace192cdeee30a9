//! The sweep on several threads: pivot chunks on scoped threads, merged exactly in chunk order.
//!
//! Each chunk of pivots feeds its own [`BestLine`]; the trackers are merged in the order of
//! their chunks, and a merge replaces the held line only by a strictly larger one. So the result
//! is the one a single thread visiting the chunks in order would hold: the same rational and
//! the same certificate, whatever the number of threads, the chunk size, and however the chunks
//! were scheduled.
//!
//! Chunks are at most a 64th of the pivots and hold at most about [`CHUNK_ITEMS`] items
//! (pivots times points), so a chunk takes a fraction of a second at any N: that is how often
//! progress is reported and a stop request ([`sweep_threads_until`]) is seen.

use crate::{Multiset, sweep_pivots};
use edge_core::{BestLine, EdgeDiscrepancy, EngineError};
use geom_predicates::Point;
use std::sync::Mutex;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};

/// The most items (pivots times points) in one chunk of pivots: about 0.2 s of one core at the
/// measured 80 ns per candidate line (`docs/performance.md`).
pub const CHUNK_ITEMS: usize = 1 << 21;

/// [`sweep`](crate::sweep) on `threads` threads (at least 1). `progress(done, total)` is called
/// after each chunk of pivots, from the worker that finished it.
pub fn sweep_threads(
    points: &[Point],
    threads: usize,
    progress: impl Fn(usize, usize) + Sync,
) -> Result<EdgeDiscrepancy, EngineError> {
    let never = AtomicBool::new(false);
    let r = sweep_threads_until(points, threads, &never, progress)?;
    Ok(r.expect("a sweep that is never asked to stop runs to the end"))
}

/// [`sweep_threads`] that can be asked to stop: once `stop` is true, no worker starts another
/// chunk of pivots, and `Ok(None)` comes back as soon as the chunks under way end (a fraction
/// of a second, see the module doc). A run that was never stopped returns `Ok(Some(_))`, the
/// same result and certificate as [`sweep`](crate::sweep). Setting `stop` after the last chunk
/// has started may still return `Ok(Some(_))`: the answer is then complete and exact.
///
/// ```
/// use std::sync::atomic::AtomicBool;
/// let pts = sampling_patterns::uniform(50, 1);
/// let go = AtomicBool::new(false);
/// let r = primal_sweep::sweep_threads_until(&pts, 2, &go, |_, _| {}).unwrap().unwrap();
/// assert_eq!(r.certificate, primal_sweep::sweep(&pts).unwrap().certificate);
/// let stopped = AtomicBool::new(true);
/// assert!(primal_sweep::sweep_threads_until(&pts, 2, &stopped, |_, _| {}).unwrap().is_none());
/// ```
pub fn sweep_threads_until(
    points: &[Point],
    threads: usize,
    stop: &AtomicBool,
    progress: impl Fn(usize, usize) + Sync,
) -> Result<Option<EdgeDiscrepancy>, EngineError> {
    if points.is_empty() {
        return Err(EngineError::EmptyInput);
    }
    let set = Multiset::new(points);
    let total = set.distinct().len();
    let chunk = chunk_size(total, set.len());
    let chunks = total.div_ceil(chunk);
    let next = AtomicUsize::new(0);
    let done = AtomicUsize::new(0);
    let slots: Mutex<Vec<Option<BestLine>>> = Mutex::new((0..chunks).map(|_| None).collect());
    std::thread::scope(|s| {
        for _ in 0..threads.clamp(1, chunks) {
            s.spawn(|| {
                loop {
                    if stop.load(Ordering::Relaxed) {
                        break;
                    }
                    let c = next.fetch_add(1, Ordering::Relaxed);
                    if c >= chunks {
                        break;
                    }
                    let mut best = BestLine::new(set.len());
                    sweep_pivots(&set, c * chunk..((c + 1) * chunk).min(total), &mut best);
                    slots.lock().expect("no worker panics holding the lock")[c] = Some(best);
                    let d = done.fetch_add(1, Ordering::Relaxed) + 1;
                    progress((d * chunk).min(total), total);
                }
            });
        }
    });
    let mut merged = BestLine::new(set.len());
    for best in slots.into_inner().expect("workers are done") {
        match best {
            Some(best) => merged.merge(best),
            // Only a stop request leaves a chunk unrun.
            None => return Ok(None),
        }
    }
    merged.offer_corner_pairs(points);
    merged.into_result().map(Some)
}

/// Pivots per chunk: at most a 64th of the `total` pivots, at most [`CHUNK_ITEMS`] items of
/// `n` points each (when one pivot holds more, a chunk is one pivot), at least one.
fn chunk_size(total: usize, n: usize) -> usize {
    total.div_ceil(64).min(CHUNK_ITEMS / n.max(1)).max(1)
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
        for t in [1, 2, 3, 8] {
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
    fn a_stop_request_ends_the_run_between_chunks() {
        let pts: Vec<Point> = (0..400u64)
            .map(|i| {
                let x = ((i * 7919) % 400) as f64 / 400.0;
                let y = ((i * 104_729) % 401) as f64 / 401.0;
                Point::new(x, y).unwrap()
            })
            .collect();
        // Stop from the progress report of the first finished chunk: later chunks never start.
        let stop = AtomicBool::new(false);
        let reports = AtomicUsize::new(0);
        let r = sweep_threads_until(&pts, 1, &stop, |_, _| {
            reports.fetch_add(1, Ordering::Relaxed);
            stop.store(true, Ordering::Relaxed);
        });
        assert_eq!(r, Ok(None));
        assert_eq!(reports.load(Ordering::Relaxed), 1);
        // Not stopped: the whole answer, the one of the plain sweep.
        let go = AtomicBool::new(false);
        let r = sweep_threads_until(&pts, 2, &go, |_, _| {}).unwrap();
        assert_eq!(
            r.unwrap().certificate,
            crate::sweep(&pts).unwrap().certificate
        );
    }

    #[test]
    fn chunks_stay_small_at_large_n() {
        // 10^5 points: a 64th of the pivots would be 1563 pivots of 10^5 items each; the cap
        // keeps a chunk near CHUNK_ITEMS items.
        assert_eq!(chunk_size(100_000, 100_000), 20);
        // Up to about 18,000 points the chunks are those of a 64th, as before the cap.
        assert_eq!(chunk_size(6400, 6400), 100);
        assert_eq!(chunk_size(10, 10), 1);
        // More than CHUNK_ITEMS points: one pivot per chunk.
        assert_eq!(chunk_size(3_000_000, 3_000_000), 1);
    }
}
