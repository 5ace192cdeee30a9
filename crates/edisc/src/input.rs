//! Reading the inputs of a run: point files (the format of [`crate::pointfile`]), JSON texts,
//! proof files; `-` is standard input. Every failure names the file, and the line where there
//! is one.

use crate::error::Error;
use crate::pointfile::{PointFile, binary_format, parse_point_file};
use geom_predicates::Point;
use std::io::Read;
use std::path::Path;

/// Reads a whole file, or standard input for `-`, as bytes.
///
/// # Errors
/// [`Error::Input`]: `"{path}: cannot read: {reason}"`.
pub fn read_bytes(path: &Path) -> Result<Vec<u8>, Error> {
    let mut bytes = Vec::new();
    let res = if path == Path::new("-") {
        std::io::stdin().read_to_end(&mut bytes).map(|_| ())
    } else {
        std::fs::File::open(path)
            .and_then(|mut f| f.read_to_end(&mut bytes))
            .map(|_| ())
    };
    res.map_err(|e| Error::Input(format!("{}: cannot read: {e}", path.display())))?;
    Ok(bytes)
}

/// Reads a whole file, or standard input for `-`, as UTF-8 text.
///
/// # Errors
/// [`Error::Input`] when it cannot be read or is not UTF-8 (naming the line).
pub fn read_text(path: &Path) -> Result<String, Error> {
    let bytes = read_bytes(path)?;
    if let Some(format) = binary_format(&bytes) {
        return Err(Error::Input(format!(
            "{}: {format}, not a text file; a point file is text, one `x y` per line (from \
             Python: numpy.savetxt(path, points), or give the array to edisc.edge)",
            path.display()
        )));
    }
    String::from_utf8(bytes).map_err(|e| {
        let upto = &e.as_bytes()[..e.utf8_error().valid_up_to()];
        let line = upto.iter().filter(|&&b| b == b'\n').count() + 1;
        Error::Input(format!("{}: line {line}: not UTF-8 text", path.display()))
    })
}

/// Reads and validates a point file (`-` for standard input), with the header line it skipped
/// ([`PointFile::header`]).
///
/// # Errors
/// [`Error::Input`] naming the file, the line and the problem.
pub fn read_point_file(path: &Path) -> Result<PointFile, Error> {
    let text = read_text(path)?;
    parse_point_file(&text).map_err(|e| Error::Input(format!("{}: {e}", path.display())))
}

/// Reads and validates a point file (`-` for standard input).
///
/// # Errors
/// [`Error::Input`] naming the file, the line and the problem.
pub fn read_points(path: &Path) -> Result<Vec<Point>, Error> {
    read_point_file(path).map(|f| f.points)
}

/// The note a skipped header line gets.
pub fn header_note(path: &Path, header: &(usize, String)) -> String {
    format!(
        "{}: line {} (`{}`) is a header, not a point: skipped",
        path.display(),
        header.0,
        header.1
    )
}

/// The points runs use without a file: the 256-point Zaremba pattern of the paper's tables
/// (`x_i = i/256`, `y_i` the folded radical inverse of `i`).
pub fn default_pattern() -> Vec<Point> {
    sampling_patterns::zaremba(256)
}

/// The points of `file` (a path, or `-` for standard input), or the built-in default pattern
/// when no file is given.
///
/// # Errors
/// As [`read_points`].
pub fn points_or_default(file: Option<&Path>) -> Result<Vec<Point>, Error> {
    match file {
        Some(path) => read_points(path),
        None => Ok(default_pattern()),
    }
}

/// How pictures and reports name the input: the path, "standard input", or the default.
pub fn input_title(file: Option<&Path>) -> String {
    match file {
        None => "built-in default: 256-point Zaremba".into(),
        Some(f) if f.as_os_str() == "-" => "standard input".into(),
        Some(f) => f.display().to_string(),
    }
}
