//! Re-checking a certificate with the independent verifier ([`edge_verify`]), and replaying a
//! proof of maximality ([`edge_verify::proof`]).
//!
//! What a passing certificate check proves: the certificate's line, side and count have the
//! claimed exact value, so the edge discrepancy D of the points is at least that value. It does
//! not prove that no other line is worse; a proof of maximality does (the bound engine's search
//! tree, replayed with the verifier's own arithmetic), or recomputing D with another exact
//! engine.

use crate::certjson::{CertError, EdgeJson, parse_edge_json, rational_display, rational_string};
use crate::error::Error;
use edge_core::Certificate;
use geom_predicates::Point;
use geom_predicates::exact::to_f64;
use num_rational::BigRational;
use std::time::Instant;

/// A certificate to check, with the f64 its JSON claims for the value (absent when the
/// certificate did not come from JSON).
#[derive(Clone, Debug, PartialEq)]
pub struct Claim {
    /// The certificate.
    pub certificate: Certificate,
    /// The JSON's `value_f64`, checked to be the nearest f64 to the value.
    pub value_f64: Option<f64>,
    /// The JSON's `points_hash`: named in the report when the certificate does not hold and
    /// was written for another point set.
    pub points_hash: Option<String>,
}

impl Claim {
    /// The claim of an `edge --json` text; `name` (the file, or `certificate`) starts every
    /// message.
    ///
    /// # Errors
    /// [`Error::Input`] when the text holds no certificate, naming the field at fault.
    pub fn from_json_text(text: &str, name: &str) -> Result<Claim, Error> {
        Claim::from_json(
            parse_edge_json(text).map_err(|e| cert_error(name, e))?,
            name,
        )
    }

    /// The claim of an `edge --json` object.
    ///
    /// # Errors
    /// As [`Claim::from_json_text`].
    pub fn from_json(json: EdgeJson, name: &str) -> Result<Claim, Error> {
        let certificate = json.to_certificate().map_err(|e| cert_error(name, e))?;
        Ok(Claim {
            certificate,
            value_f64: Some(json.value_f64),
            points_hash: json.points_hash,
        })
    }
}

fn cert_error(name: &str, e: CertError) -> Error {
    Error::Input(format!("{name}: {e}"))
}

/// What a proof's replay did.
#[derive(Clone, Debug)]
pub struct Replay {
    /// The proof's name in messages (its path, or `(bytes)`).
    pub name: String,
    /// The replay's work.
    pub stats: edge_verify::proof::ReplayStats,
    /// The budget it ran under.
    pub max_replay: u64,
    /// Wall-clock seconds.
    pub seconds: f64,
}

/// What [`verify`] confirmed.
#[derive(Clone, Debug)]
pub struct VerifyReport {
    /// The certificate checked.
    pub certificate: Certificate,
    /// The points (with multiplicity).
    pub n: usize,
    /// The recomputed count, area and value.
    pub verified: edge_verify::Recomputed,
    /// The proof replayed, if one was given: then `D` equals the value.
    pub replay: Option<Replay>,
}

/// A proof of maximality to replay: its name in messages and its bytes.
#[derive(Clone, Copy, Debug)]
pub struct ProofInput<'a> {
    /// The path, or `(bytes)`.
    pub name: &'a str,
    /// The file's contents.
    pub bytes: &'a [u8],
    /// The most leaf work the replay may spend
    /// ([`edge_verify::proof::verify_proof_within`]).
    pub max_replay: u64,
}

/// Checks the claim against `points`, then replays the proof if one is given.
///
/// # Errors
/// [`Error::NotVerified`] naming each claim that does not hold (`value_f64` included);
/// [`Error::Proof`] naming what in the proof fails, or its cost over the budget.
pub fn verify(
    points: &[Point],
    claim: &Claim,
    proof: Option<ProofInput<'_>>,
) -> Result<VerifyReport, Error> {
    let cert = &claim.certificate;
    let (verified, mut wrong) = match edge_verify::verify(points, cert) {
        Ok(v) => (Some(v), Vec::new()),
        Err(list) => (None, list.iter().map(|m| m.to_string()).collect()),
    };
    let nearest = to_f64(&cert.value);
    if let Some(claimed) = claim.value_f64
        && claimed.to_bits() != nearest.to_bits()
    {
        wrong.push(format!(
            "value_f64: claimed {claimed:?}, the nearest f64 to value {} is {nearest:?}",
            rational_display(&cert.value)
        ));
    }
    if !wrong.is_empty()
        && let Some(theirs) = &claim.points_hash
    {
        let ours = line_bound::hash::points_hash(points);
        if *theirs != ours {
            wrong.push(format!(
                "points_hash: the certificate was written for another point set (points hash \
                 {theirs}; these points are {ours})"
            ));
        }
    }
    let verified = match verified {
        Some(v) if wrong.is_empty() => v,
        _ => {
            return Err(Error::NotVerified {
                value: rational_string(&cert.value),
                mismatches: wrong,
            });
        }
    };
    let replay = proof.map(|p| replay(points, &cert.value, p)).transpose()?;
    Ok(VerifyReport {
        certificate: cert.clone(),
        n: points.len(),
        verified,
        replay,
    })
}

/// Replays a proof of maximality for `points` and `value`.
///
/// # Errors
/// [`Error::Proof`].
pub fn replay(points: &[Point], value: &BigRational, p: ProofInput<'_>) -> Result<Replay, Error> {
    let t = Instant::now();
    let stats = edge_verify::proof::verify_proof_within(points, value, p.bytes, p.max_replay)
        .map_err(|e| Error::Proof {
            name: p.name.to_string(),
            replayed: !matches!(e, edge_verify::proof::ProofError::OverBudget { .. }),
            reason: e.to_string(),
        })?;
    Ok(Replay {
        name: p.name.to_string(),
        stats,
        max_replay: p.max_replay,
        seconds: t.elapsed().as_secs_f64(),
    })
}
