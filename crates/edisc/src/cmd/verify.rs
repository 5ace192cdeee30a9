//! `edisc verify`: re-checks a certificate against a point file with the independent verifier.
//!
//! What a passing check proves: the certificate's line, side and count have the claimed exact
//! value, so the edge discrepancy D of the points is at least that value. It does not prove
//! that no other line is worse; a proof of maximality does (`--proof`, the bound engine's
//! search tree replayed by [`edge_verify::proof`]), or recomputing D with another exact engine.

use super::Failure;
use crate::certjson::{parse_edge_json, rational_display};
use geom_predicates::Point;
use geom_predicates::exact::to_f64;

/// Verifies the JSON certificate `cert_text` for `points`, and replays the proof of
/// maximality `(name, bytes)` if one is given, within `max_replay` units of leaf work
/// ([`edge_verify::proof::verify_proof_within`]); the confirmation on success.
///
/// # Errors
/// [`Failure::BadInput`] when the text holds no certificate; [`Failure::Rejected`] naming
/// each claim that does not hold (`value_f64` included), or what in the proof fails.
pub fn verify(
    points: &[Point],
    cert_text: &str,
    cert_name: &str,
    proof: Option<&(String, Vec<u8>)>,
    max_replay: u64,
) -> Result<String, Failure> {
    let bad = |e: crate::certjson::CertError| Failure::BadInput(format!("{cert_name}: {e}"));
    let json = parse_edge_json(cert_text).map_err(bad)?;
    let cert = json.to_certificate().map_err(bad)?;
    let mut wrong: Vec<String> = match edge_verify::verify(points, &cert) {
        Ok(_) => Vec::new(),
        Err(list) => list.iter().map(|m| m.to_string()).collect(),
    };
    let nearest = to_f64(&cert.value);
    if json.value_f64.to_bits() != nearest.to_bits() {
        wrong.push(format!(
            "value_f64: claimed {:?}, the nearest f64 to value {} is {nearest:?}",
            json.value_f64,
            rational_display(&cert.value)
        ));
    }
    if !wrong.is_empty() {
        return Err(Failure::Rejected(format!(
            "certificate does not verify:\n  {}",
            wrong.join("\n  ")
        )));
    }
    let confirmed = format!(
        "ok: {} of {} on the {} side{}, area {}, value {} confirmed\n",
        cert.count,
        super::plural(points.len(), "point"),
        cert.side.name(),
        if cert.counts_on_line {
            " (line included)"
        } else {
            ""
        },
        rational_display(&cert.area),
        rational_display(&cert.value),
    );
    let Some((name, bytes)) = proof else {
        return Ok(format!(
            "{confirmed}this proves D >= {} (the line attains it); it does not prove that no \
             line is worse: give --proof (from `edge --engine bound --proof`) or recompute D \
             with another exact engine for that\n",
            rational_display(&cert.value)
        ));
    };
    let t = std::time::Instant::now();
    let stats = edge_verify::proof::verify_proof_within(points, &cert.value, bytes, max_replay)
        .map_err(|e| match e {
            edge_verify::proof::ProofError::OverBudget { .. } => {
                Failure::Rejected(format!("{name}: not replayed: {e}"))
            }
            e => Failure::Rejected(format!("{name}: the proof does not hold: {e}")),
        })?;
    Ok(format!(
        "{confirmed}proof {name}: replayed {} cells ({} dropped, {} leaves, {} leaf lines \
         checked, leaf work {} of the budget {max_replay}) in {:.3} s: no line is worse\n\
         this proves D = {} exactly\n",
        stats.cells,
        stats.dropped,
        stats.leaves,
        stats.leaf_lines,
        stats.leaf_work,
        t.elapsed().as_secs_f64(),
        rational_display(&cert.value)
    ))
}
