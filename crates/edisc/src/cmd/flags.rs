//! Validation of command-line flags into the options the commands take: the one place where a
//! flag that does not apply is refused, a thread count is capped, a memory limit is converted
//! (without overflow), and notes about what was adjusted go to stderr.
//!
//! A new flag joins by adding a [`FlagUse`] row to its command's table in `main.rs` (which
//! engines it applies to) and, if it needs converting, a function here.

use super::Failure;
use super::edge::Engine;

/// One flag as given on the command line: its name, whether it was given, and the engines it
/// applies to.
#[derive(Clone, Copy, Debug)]
pub struct FlagUse {
    /// The flag as the user types it, `--threads`.
    pub name: &'static str,
    /// Whether it was given.
    pub given: bool,
    /// The engines it applies to.
    pub engines: &'static [Engine],
}

/// Refuses each given flag that does not apply to `engine`, naming the engines it applies to.
///
/// ```
/// use edisc::cmd::edge::Engine;
/// use edisc::cmd::flags::{FlagUse, refuse_inapplicable};
/// let threads = FlagUse { name: "--threads", given: true, engines: &[Engine::Sweep] };
/// assert!(refuse_inapplicable(Engine::Sweep, &[threads]).is_ok());
/// let err = refuse_inapplicable(Engine::Naive, &[threads]).unwrap_err();
/// assert!(err.to_string().contains("--threads applies only to the sweep engine"));
/// ```
///
/// # Errors
/// [`Failure::BadInput`] for the first flag that does not apply.
pub fn refuse_inapplicable(engine: Engine, flags: &[FlagUse]) -> Result<(), Failure> {
    for f in flags {
        if f.given && !f.engines.contains(&engine) {
            let names: Vec<&str> = f.engines.iter().map(|e| e.name()).collect();
            let which = match names.as_slice() {
                [one] => format!("the {one} engine"),
                more => format!("the {} engines", more.join(", ")),
            };
            return Err(Failure::BadInput(format!(
                "{} applies only to {which}, not to --engine {}",
                f.name,
                engine.name()
            )));
        }
    }
    Ok(())
}

/// Prints a note on stderr: something the user asked for was adjusted, or is worth knowing
/// before a long run.
pub fn note(message: &str) {
    eprintln!("edisc: note: {message}");
}

/// The cores this process may use (`available_parallelism`: affinity and cgroup CPU quotas
/// included), at least 1.
pub fn cores() -> usize {
    std::thread::available_parallelism().map_or(1, |n| n.get())
}

/// The worker threads for `--threads`: absent or 0 means all cores; more than the cores is
/// capped at the cores, with a note (the answer does not depend on it; the extra threads would
/// only share the cores).
pub fn threads(requested: Option<usize>) -> usize {
    threads_for(requested, cores(), note)
}

fn threads_for(requested: Option<usize>, cores: usize, note: impl Fn(&str)) -> usize {
    match requested {
        None | Some(0) => cores,
        Some(t) if t > cores => {
            note(&format!(
                "--threads {t} capped at the {} available here",
                super::plural(cores, "core")
            ));
            cores
        }
        Some(t) => t,
    }
}

/// `--memory-limit` in MiB to bytes. Refuses 0 and values whose byte count overflows `u64`;
/// notes when the limit is above what the dual arrangement's 32-bit handles can address
/// ([`dual_arrangement::ADDRESSABLE_BYTES`]), which caps it whatever the limit.
///
/// # Errors
/// [`Failure::BadInput`] for 0 or an overflowing value.
pub fn memory_limit(mib: Option<u64>) -> Result<Option<u64>, Failure> {
    let Some(mib) = mib else { return Ok(None) };
    let bytes = memory_limit_bytes(mib)?;
    if bytes > dual_arrangement::ADDRESSABLE_BYTES {
        note(&format!(
            "--memory-limit {mib} MiB: the dual arrangement's 32-bit handles address at most \
             {} MiB, so that is its effective limit",
            dual_arrangement::ADDRESSABLE_BYTES >> 20
        ));
    }
    Ok(Some(bytes))
}

fn memory_limit_bytes(mib: u64) -> Result<u64, Failure> {
    if mib == 0 {
        return Err(Failure::BadInput(
            "--memory-limit must be at least 1 (MiB)".into(),
        ));
    }
    mib.checked_mul(1 << 20).ok_or_else(|| {
        Failure::BadInput(format!(
            "--memory-limit {mib} MiB is more bytes than a 64-bit count holds (at most {} MiB)",
            u64::MAX >> 20
        ))
    })
}

/// Parses a point count N (`gen -n`): a whole number of at least 1, with a message about N for
/// anything else (`-5`, `0`, `ten`).
///
/// # Errors
/// The message, for clap to print.
pub fn parse_count(s: &str) -> Result<usize, String> {
    let t = s.trim();
    if t.starts_with('-') && t[1..].chars().all(|c| c.is_ascii_digit()) && t.len() > 1 {
        return Err(format!(
            "N must be a positive whole number of points, not {t}"
        ));
    }
    match t.parse::<usize>() {
        Ok(0) => Err("N must be at least 1 point, not 0".into()),
        Ok(n) => Ok(n),
        Err(_) => Err(format!(
            "N must be a positive whole number of points, not `{t}`"
        )),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::cell::RefCell;

    #[test]
    fn zero_threads_means_all_cores_and_too_many_are_capped_with_a_note() {
        let notes = RefCell::new(Vec::new());
        let log = |m: &str| notes.borrow_mut().push(m.to_string());
        assert_eq!(threads_for(None, 4, log), 4);
        assert_eq!(threads_for(Some(0), 4, log), 4);
        assert_eq!(threads_for(Some(3), 4, log), 3);
        assert!(notes.borrow().is_empty());
        assert_eq!(threads_for(Some(64), 4, log), 4);
        assert_eq!(
            notes.borrow().as_slice(),
            ["--threads 64 capped at the 4 cores available here"]
        );
        threads_for(Some(2), 1, log);
        assert_eq!(
            notes.borrow()[1],
            "--threads 2 capped at the 1 core available here"
        );
    }

    #[test]
    fn memory_limits_do_not_wrap() {
        assert_eq!(memory_limit_bytes(1).unwrap(), 1 << 20);
        // 2^44 MiB is 2^64 bytes: it used to wrap to 0.
        let err = memory_limit_bytes(1 << 44).unwrap_err().to_string();
        assert!(err.contains("at most 17592186044415 MiB"), "{err}");
        assert_eq!(
            memory_limit_bytes((1 << 44) - 1).unwrap(),
            u64::MAX - (1 << 20) + 1
        );
        assert!(memory_limit_bytes(0).is_err());
    }

    #[test]
    fn counts_get_a_message_about_n() {
        assert_eq!(parse_count("16"), Ok(16));
        assert!(parse_count("-5").unwrap_err().contains("not -5"));
        assert!(parse_count("0").unwrap_err().contains("at least 1"));
        assert!(parse_count("ten").unwrap_err().contains("`ten`"));
    }
}
