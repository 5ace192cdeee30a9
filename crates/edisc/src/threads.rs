//! Thread counts: one meaning of `threads` in every front end.
//!
//! Absent or `0` means every core this process may use; more than the cores is capped at the
//! cores, with a note (the answer never depends on the thread count; extra threads would only
//! share the cores).

use crate::error::{Note, Opt, number};

/// The cores this process may use (`available_parallelism`: affinity and cgroup CPU quotas
/// included), at least 1: what the engines take `threads = 0` for
/// ([`primal_sweep::threads::workers`]).
pub fn cores() -> usize {
    primal_sweep::threads::workers(0)
}

/// The worker threads for a request (absent or 0: all cores), and the note to give when the
/// request was capped.
///
/// ```
/// let (n, note) = edisc::threads::resolve(Some(1));
/// assert_eq!((n, note), (1, None));
/// assert_eq!(edisc::threads::resolve(Some(0)).0, edisc::threads::cores());
/// ```
pub fn resolve(requested: Option<usize>) -> (usize, Option<Note>) {
    resolve_for(requested, cores())
}

fn resolve_for(requested: Option<usize>, cores: usize) -> (usize, Option<Note>) {
    match requested {
        None | Some(0) => (cores, None),
        Some(t) if t > cores => (
            cores,
            Some(
                Note::about(Opt::Threads)
                    .given(Opt::Threads, number(t))
                    .text(format!(
                        " capped at the {} available here",
                        crate::plural(cores, "core")
                    )),
            ),
        ),
        Some(t) => (t, None),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn zero_threads_means_all_cores_and_too_many_are_capped_with_a_note() {
        assert_eq!(resolve_for(None, 4), (4, None));
        assert_eq!(resolve_for(Some(0), 4), (4, None));
        assert_eq!(resolve_for(Some(3), 4), (3, None));
        let (n, note) = resolve_for(Some(64), 4);
        assert_eq!(n, 4);
        assert_eq!(
            note.unwrap().to_string(),
            "--threads 64 capped at the 4 cores available here"
        );
        assert_eq!(
            resolve_for(Some(2), 1).1.unwrap().to_string(),
            "--threads 2 capped at the 1 core available here"
        );
    }
}
