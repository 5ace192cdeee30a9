//! Named regression tests for the failures the fuzz targets found, each with its root cause.
//! The inputs are written out (as pasteable Rust or as the smallest text that fails), so they
//! do not depend on the corpus files.
//!
//! A test of a bug that is not fixed yet would be `#[ignore]`d with the reason; every bug found
//! so far is fixed.

use edisc::certjson::parse_certificate;
use edisc_tests::fuzz_checks::{certificate_json, check_parsers};

/// A certificate whose value does not fit in an f64 (here `10^400`).
fn huge_value_certificate() -> String {
    let value = format!("1{}", "0".repeat(400));
    format!(
        r#"{{"n":1,"engine":"sweep","value":"{value}","value_f64":0.5,"certificate":{{"through":[[0,0],[1,1]],"side":"left","count":0,"counts_on_line":false,"area":"1/2","kind":"corner-pair"}}}}"#
    )
}

/// Found by the `parsers` target (artifact `crash-db816c77...`, a certificate with a 420-digit
/// value). Root cause: `edisc::certjson::parse_certificate` accepted any rational as the value
/// (it did not check that a discrepancy lies in `[0, 1]`), and `EdgeJson::new` turned a value
/// beyond the f64 range into an infinite `value_f64`, which serde_json writes as `null`; the
/// reader then rejected its own output. `edisc edge --json` never writes such a value, but the
/// reader and the writer disagreed on what a certificate is. Fixed in `certjson`: an area or a
/// value outside `[0, 1]` is rejected when read, naming the field.
#[test]
fn certificate_with_a_value_outside_the_unit_interval_is_rejected() {
    let text = huge_value_certificate();
    let err = parse_certificate(&text).expect_err("a value of 10^400 is no discrepancy");
    assert!(err.to_string().starts_with("value: "), "{err}");
    assert!(err.to_string().ends_with("is outside [0, 1]"), "{err}");
    // The fuzz oracle holds: a rejected input needs no round trip, and nothing panics.
    check_parsers(text.as_bytes()).unwrap();
    // A certificate inside the range still round-trips.
    let fine = huge_value_certificate().replace(&format!("1{}", "0".repeat(400)), "1/2");
    let cert = parse_certificate(&fine).unwrap();
    assert_eq!(parse_certificate(&certificate_json(&cert)), Ok(cert));
}
