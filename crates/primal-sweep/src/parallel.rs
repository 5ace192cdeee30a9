//! The sweep on several threads: pivot chunks on scoped threads, merged exactly in chunk order.
//!
//! Each chunk of pivots feeds its own [`BestLine`]; the trackers are merged in the order of
//! their chunks, and a merge replaces the held line only by a strictly larger one. So the result
//! is the one a single thread visiting the chunks in order would hold: the same rational and
//! the same certificate, whatever the number of threads and however the chunks were scheduled.

use crate::{Multiset, sweep_pivots};
use edge_core::{BestLine, EdgeDiscrepancy, EngineError};
use geom_predicates::Point;
use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};

/// [`sweep`](crate::sweep) on `threads` threads (at least 1). `progress(done, total)` is called
/// after each chunk of pivots, from the worker that finished it.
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
    let next = AtomicUsize::new(0);
    let done = AtomicUsize::new(0);
    let slots: Mutex<Vec<Option<BestLine>>> = Mutex::new((0..chunks).map(|_| None).collect());
    std::thread::scope(|s| {
        for _ in 0..threads.clamp(1, chunks) {
            s.spawn(|| {
                loop {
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
        merged.merge(best.expect("every chunk ran"));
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
}
