//! `edisc star` end to end: every measure, `--measure` subsets, the JSON fields, errors.

mod common;
use common::run;

fn json(args: &[&str], stdin: &str) -> serde_json::Value {
    let out = run(args, stdin, &[]);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).unwrap()
}

const ALL_KEYS: [&str; 12] = [
    "l2",
    "l2_squared",
    "linf",
    "linf_f64",
    "worst_box",
    "centered",
    "centered_squared",
    "wraparound",
    "wraparound_squared",
    "mixture",
    "mixture_squared",
    "n",
];

#[test]
fn every_measure_of_the_centre_point_by_hand() {
    // One point at (1/2, 1/2), z = 0 in both coordinates (SciPy's formulas):
    // CD^2 = (13/12)^2 - 2 + 1 = 25/144; WD^2 = -(4/3)^2 + (3/2)^2 = 17/36;
    // MD^2 = (19/12)^2 - 2 (5/3)^2 + (15/8)^2 = (1444 - 3200 + 2025)/576 = 269/576;
    // Warnock: T^2 = 1/9 - (3/4)^2/2 + (1/2)^2 = 23/288; D* = 3/4 (closed box [0, 1/2]^2).
    let v = json(&["star", "-", "--json"], "0.5 0.5\n");
    for key in ALL_KEYS {
        assert!(v.get(key).is_some(), "missing {key}");
    }
    assert_eq!(v["n"], 1);
    assert_eq!(v["centered_squared"], "25/144");
    assert_eq!(v["centered"], 5.0 / 12.0);
    assert_eq!(v["wraparound_squared"], "17/36");
    assert_eq!(v["wraparound"], (17.0f64 / 36.0).sqrt());
    assert_eq!(v["mixture_squared"], "269/576");
    assert_eq!(v["l2_squared"], "23/288");
    assert_eq!(v["linf"], "3/4");
    assert_eq!(v["linf_f64"], 0.75);
    assert_eq!(v["worst_box"]["kind"], "closed");
    assert_eq!(v["worst_box"]["area"], "1/4");
}

#[test]
fn only_the_measures_asked_for() {
    let pts = "0.25 0.75\n0.5 0.5\n0.75 0.25\n0 1\n";
    let v = json(
        &["star", "-", "--json", "--measure", "centered,linf-star"],
        pts,
    );
    for key in [
        "n",
        "centered",
        "centered_squared",
        "linf",
        "linf_f64",
        "worst_box",
    ] {
        assert!(v.get(key).is_some(), "missing {key}");
    }
    for key in [
        "l2",
        "l2_squared",
        "wraparound",
        "mixture",
        "mixture_squared",
    ] {
        assert!(v.get(key).is_none(), "unasked {key}");
    }
    // The same values as in the full output.
    let all = json(&["star", "-", "--json", "--measure", "all"], pts);
    assert_eq!(v["centered_squared"], all["centered_squared"]);
    assert_eq!(v["linf"], all["linf"]);
    let one = json(&["star", "-", "--json", "--measure", "wraparound"], pts);
    assert_eq!(one["wraparound_squared"], all["wraparound_squared"]);
    assert!(one.get("linf").is_none());
}

#[test]
fn text_output_names_every_measure() {
    let out = run(&["star", "-"], "0.5 0.5\n0.1 0.2\n", &[]);
    assert_eq!(out.status.code(), Some(0));
    let t = String::from_utf8_lossy(&out.stdout);
    for label in [
        "L2-star",
        "L-inf star",
        "centered",
        "wrap-around",
        "mixture",
    ] {
        assert!(t.contains(label), "{label} missing from {t}");
    }
}

#[test]
fn bad_measure_and_bad_input_are_refused() {
    let bad = run(&["star", "-", "--measure", "l3"], "0.5 0.5\n", &[]);
    assert_eq!(bad.status.code(), Some(2));
    assert!(bad.stdout.is_empty());
    assert!(String::from_utf8_lossy(&bad.stderr).contains("--measure"));
    let bad = run(&["star", "-", "--json"], "0.5 0.5\n0.5 1.5\n", &[]);
    assert_ne!(bad.status.code(), Some(0));
    assert!(bad.stdout.is_empty());
    assert!(String::from_utf8_lossy(&bad.stderr).contains("line 2"));
}
