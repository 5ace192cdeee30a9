//! What the command line adds to the run layer's options: the syntax of a few values clap
//! parses (with messages about what the value means), and notes on stderr. Every rule about
//! an option's meaning lives in the run layer (`edisc::EdgeOptions::validate` and its like).

use num_rational::BigRational;

/// Prints a note on stderr: something the user asked for was adjusted, or is worth knowing
/// before a long run.
pub fn note(message: &str) {
    eprintln!("edisc: note: {message}");
}

/// The run layer's notes, printed on stderr as they come.
pub fn note_hook() -> edisc::hooks::NoteFn {
    std::sync::Arc::new(|n: &edisc::Note| note(&n.render(edisc::Front::Cli)))
}

/// The worker threads for `--threads` of the commands that run many engines (absent or 0:
/// all cores; more than the cores is capped, with a note): [`edisc::threads::resolve`].
pub fn threads(requested: Option<usize>) -> usize {
    let (n, capped) = edisc::threads::resolve(requested);
    if let Some(c) = capped {
        note(&c.to_string());
    }
    n
}

/// Parses a point count N (`gen -n`): a whole number, with a message about N for anything
/// else (`-5`, `ten`); 0 passes, for the run layer to refuse with its message.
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
    t.parse::<usize>()
        .map_err(|_| format!("N must be a positive whole number of points, not `{t}`"))
}

/// Parses `I/K` (indices from 0); whether the shard exists is the run layer's rule.
///
/// # Errors
/// The message, for clap to print.
pub fn parse_shard(s: &str) -> Result<(usize, usize), String> {
    let (i, k) = s
        .split_once('/')
        .ok_or_else(|| format!("`{s}` is not of the form `I/K`"))?;
    match (i.trim().parse(), k.trim().parse()) {
        (Ok(i), Ok(k)) => Ok((i, k)),
        _ => Err(format!("`{s}` is not two whole numbers `I/K`")),
    }
}

/// Parses `--lower-bound p/q`.
///
/// # Errors
/// The message, for clap to print.
pub fn parse_lower_bound(s: &str) -> Result<BigRational, String> {
    edisc::certjson::parse_rational("--lower-bound", s).map_err(|e| e.to_string())
}

/// Parses `--generator G1,G2`.
///
/// # Errors
/// The message, for clap to print.
pub fn parse_generator(s: &str) -> Result<[u64; 2], String> {
    let parts: Vec<&str> = s.split(',').map(str::trim).collect();
    match parts.as_slice() {
        [a, b] => match (a.parse(), b.parse()) {
            (Ok(a), Ok(b)) => Ok([a, b]),
            _ => Err(format!("`{s}` is not two whole numbers `G1,G2`")),
        },
        _ => Err(format!("`{s}` is not of the form `G1,G2`")),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn counts_get_a_message_about_n() {
        assert_eq!(parse_count("16"), Ok(16));
        assert!(parse_count("-5").unwrap_err().contains("not -5"));
        assert!(parse_count("ten").unwrap_err().contains("`ten`"));
    }

    #[test]
    fn shards_and_generators_parse() {
        assert_eq!(parse_shard("3/8"), Ok((3, 8)));
        assert!(parse_shard("3").is_err());
        assert_eq!(parse_generator("1, 40"), Ok([1, 40]));
        assert!(parse_generator("1").is_err());
    }
}
