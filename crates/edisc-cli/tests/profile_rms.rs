//! `edisc profile` and `edisc edge --rms` end to end.

mod common;
use common::{edisc, text};

use std::process::Output;

fn json(o: &Output) -> serde_json::Value {
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    serde_json::from_slice(&o.stdout).unwrap()
}

#[test]
fn profile_max_is_the_edge_discrepancy_and_the_svg_marks_it() {
    for pattern in [["jittered", "25"], ["grid", "16"], ["halton", "30"]] {
        let pts = edisc(&["gen", pattern[0], "-n", pattern[1]], "");
        let pts = String::from_utf8(pts.stdout).unwrap();
        let svg = std::env::temp_dir().join(format!(
            "edisc-profile-{}-{}.svg",
            std::process::id(),
            pattern[0]
        ));
        let p = json(&edisc(
            &[
                "profile",
                "-",
                "--json",
                "--directions",
                "12",
                "--svg",
                svg.to_str().unwrap(),
            ],
            &pts,
        ));
        let e = json(&edisc(&["edge", "-", "--json"], &pts));
        assert_eq!(p["max"], e["value"], "{pattern:?}");
        let dirs = p["directions"].as_array().unwrap();
        assert!(dirs.len() >= 12);
        assert!(dirs.iter().any(|d| d["value"] == e["value"]));
        assert!(
            dirs.iter()
                .all(|d| d["theta"].as_f64().unwrap() < std::f64::consts::PI)
        );
        let picture = std::fs::read_to_string(&svg).unwrap();
        assert!(picture.starts_with("<svg") && picture.contains("worst direction"));
    }
}

#[test]
fn profile_rejects_bad_input_with_one_message() {
    let o = edisc(&["profile", "-", "--directions", "0"], "0.5 0.5\n");
    assert_eq!(o.status.code(), Some(2));
    assert!(o.stdout.is_empty());
    let o = edisc(&["profile", "-"], "0.5 2\n");
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("line 1"));
}

#[test]
fn rms_of_the_centre_point_contains_the_derived_value() {
    // One point at the centre: E[e^2] = sqrt(2)/15 - 1/30 (derived in docs/records.md).
    let exact = (2f64.sqrt() / 15.0 - 1.0 / 30.0).sqrt();
    let o = json(&edisc(
        &[
            "edge",
            "-",
            "--json",
            "--rms",
            "--rms-lines",
            "30000",
            "--rms-seed",
            "4",
        ],
        "0.5 0.5\n",
    ));
    let ci = o["rms"]["ci95"].as_array().unwrap();
    let (lo, hi) = (ci[0].as_f64().unwrap(), ci[1].as_f64().unwrap());
    assert!(lo <= exact && exact <= hi, "{lo} {hi} {exact}");
    assert_eq!(o["value"], "1/2");
    let text = edisc(&["edge", "-", "--rms", "--rms-lines", "1000"], "0.5 0.5\n");
    assert!(String::from_utf8_lossy(&text.stdout).contains("RMS error over random lines"));
    let bad = edisc(&["edge", "-", "--rms", "--rms-lines", "1"], "0.5 0.5\n");
    assert_eq!(bad.status.code(), Some(2));
}

#[test]
fn the_profile_does_not_depend_on_the_threads_and_shows_progress() {
    let pts = text(&edisc(&["gen", "halton", "-n", "300"], "").stdout);
    let one = edisc(
        &[
            "profile",
            "-",
            "--json",
            "--threads",
            "1",
            "--directions",
            "24",
        ],
        &pts,
    );
    let two = edisc(
        &[
            "profile",
            "-",
            "--json",
            "--threads",
            "2",
            "--directions",
            "24",
        ],
        &pts,
    );
    assert!(one.status.success() && two.status.success());
    assert_eq!(one.stdout, two.stdout);
    // A progress line when asked (forced, as stderr is no terminal here), none with --quiet.
    let shown = common::run(
        &["profile", "-", "--directions", "24"],
        &pts,
        &[("EDISC_PROGRESS", "always")],
    );
    assert!(
        text(&shown.stderr).contains("profile: "),
        "{}",
        text(&shown.stderr)
    );
    let quiet = common::run(
        &["profile", "-", "--directions", "24", "-q"],
        &pts,
        &[("EDISC_PROGRESS", "always")],
    );
    assert!(
        !text(&quiet.stderr).contains("profile: "),
        "{}",
        text(&quiet.stderr)
    );
}
