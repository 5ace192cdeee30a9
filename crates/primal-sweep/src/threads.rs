//! The one meaning of a `threads` option, and the one way the engines run work on a pool.
//!
//! Every engine that takes `threads` (this crate's [`sweep_threads`](crate::sweep_threads) and
//! its relatives, `line_bound::Options::threads`) reads it the same way:
//! - `0`: all available cores ([`std::thread::available_parallelism`], 1 when it is unknown);
//! - `1`: the calling thread, no pool;
//! - `n`: a rayon pool of `n` workers (fewer when there are fewer items than `n`).
//!
//! The results never depend on it: [`map_in_order`] returns the results in the items' order
//! whatever the scheduling, so an engine that merges them in that order gets what one thread
//! would. A pool that cannot start (no threads to be had) changes the speed, not the answer: the
//! items then run on the calling thread, in order. (This crate is the lowest one that both
//! parallel engines use and that has rayon; `edge-core` has none.)

use rayon::prelude::*;

/// The number of workers `threads` asks for: `threads` itself, or all available cores for `0`
/// (module doc). At least 1.
///
/// ```
/// use primal_sweep::threads::workers;
/// assert_eq!(workers(3), 3);
/// assert_eq!(workers(1), 1);
/// assert!(workers(0) >= 1);
/// ```
pub fn workers(threads: usize) -> usize {
    if threads == 0 {
        std::thread::available_parallelism().map_or(1, |n| n.get())
    } else {
        threads
    }
}

/// `f` applied to every item, on [`workers(threads)`](workers) workers (at most one per item),
/// the results in the items' order whatever the scheduling. One worker is the calling thread
/// (no pool is started); so is a pool that cannot start. Each item is moved into its call, so it
/// can be dropped there as soon as it is used.
///
/// ```
/// use primal_sweep::threads::map_in_order;
/// let squares = map_in_order(3, (0..10u64).collect(), |i| i * i);
/// assert_eq!(squares, (0..10u64).map(|i| i * i).collect::<Vec<_>>());
/// assert_eq!(map_in_order(0, vec!["a", "b"], str::len), [1, 1]);
/// ```
pub fn map_in_order<T: Send, R: Send>(
    threads: usize,
    items: Vec<T>,
    f: impl Fn(T) -> R + Sync,
) -> Vec<R> {
    let workers = workers(threads).min(items.len());
    if workers <= 1 {
        return items.into_iter().map(f).collect();
    }
    match rayon::ThreadPoolBuilder::new().num_threads(workers).build() {
        // An indexed parallel `collect` keeps the items' order.
        Ok(pool) => pool.install(|| items.into_par_iter().map(&f).collect()),
        Err(_) => items.into_iter().map(f).collect(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::sync::Mutex;

    #[test]
    fn one_thread_is_the_calling_thread() {
        let here = std::thread::current().id();
        let ids = map_in_order(1, vec![(); 5], |()| std::thread::current().id());
        assert!(ids.iter().all(|&id| id == here));
    }

    #[test]
    fn order_is_kept_whatever_the_threads() {
        for threads in [0, 1, 2, 5, 64] {
            let seen = Mutex::new(Vec::new());
            let out = map_in_order(threads, (0..100usize).collect(), |i| {
                seen.lock().unwrap().push(i);
                i * 3
            });
            assert_eq!(out, (0..100).map(|i| i * 3).collect::<Vec<_>>());
            assert_eq!(seen.into_inner().unwrap().len(), 100);
        }
        assert!(map_in_order(4, Vec::<u8>::new(), |x| x).is_empty());
    }

    #[test]
    fn zero_is_every_core() {
        let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
        assert_eq!(workers(0), cores);
    }
}
