//! Writing the bound engine's proof of maximality (its search tree, [`line_bound::proof`]) to
//! a file, as `edisc edge --proof` and `edisc.edge(..., proof=PATH)` do.

use crate::certjson::ProofJson;
use crate::error::Error;
use std::path::Path;
use std::time::Instant;

/// Writes the search tree of a finished bound run to `path` and frees it; the JSON object that
/// describes the file.
///
/// # Errors
/// [`Error::Write`] when the file cannot be written; [`Error::Internal`] when the outcome has
/// no tree (a search run without `proof`, or stopped early: [`crate::EdgeOptions::validate`]
/// refuses both).
pub fn write(path: &Path, o: &mut line_bound::BoundOutcome) -> Result<ProofJson, Error> {
    let t = Instant::now();
    let proof = o
        .proof
        .take()
        .ok_or_else(|| Error::Internal("the bound search finished without its proof".into()))?;
    let (bytes, cells) = (proof.to_bytes(), proof.cells() as u64);
    drop(proof);
    std::fs::write(path, &bytes).map_err(|source| Error::Write {
        path: path.to_path_buf(),
        what: "the proof",
        source,
    })?;
    Ok(ProofJson {
        file: path.display().to_string(),
        bytes: bytes.len() as u64,
        cells,
        write_seconds: t.elapsed().as_secs_f64(),
    })
}
