//! The `edisc` binary end to end: outputs, exit codes, and errors that name the line.

mod common;
use common::{edisc, text};
use std::path::{Path, PathBuf};
use std::process::Output;

fn temp_file(name: &str, content: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("edisc-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    std::fs::write(&path, content).unwrap();
    path
}

#[test]
fn bad_input_exits_2_names_the_line_and_prints_nothing_on_stdout() {
    let cases = [
        ("", "no points"),
        ("0.5 0.5\n0.5 oops\n", "line 2: `oops` is not a number"),
        (
            "0.5 0.5\n\n# c\n0.5 nan\n",
            "line 4: `nan`: coordinate is NaN",
        ),
        ("inf 0\n", "line 1: `inf`: coordinate is infinite"),
        (
            "0.2 0.3\n1.0000001 0.5\n",
            "line 2: `1.0000001`: coordinate is outside the unit interval",
        ),
        ("0.1 0.2 0.3\n", "line 1: expected two coordinates"),
    ];
    for (input, message) in cases {
        for engine in ["sweep", "naive"] {
            let out = edisc(&["edge", "-", "--engine", engine, "--json"], input);
            assert_eq!(out.status.code(), Some(2), "input {input:?}");
            assert!(
                out.stdout.is_empty(),
                "stdout for {input:?}: {}",
                text(&out.stdout)
            );
            let err = text(&out.stderr);
            assert!(err.contains(message), "stderr for {input:?}: {err}");
        }
    }
}

#[test]
fn unreadable_file_is_a_clear_error() {
    let out = edisc(&["edge", "/nonexistent/points.txt"], "");
    assert_eq!(out.status.code(), Some(2));
    assert!(text(&out.stderr).contains("/nonexistent/points.txt: cannot read"));
    let bin = temp_file("binary.txt", "");
    std::fs::write(&bin, [0x30u8, 0x20, 0x30, 0x0a, 0xff, 0xfe]).unwrap();
    let out = edisc(&["edge", bin.to_str().unwrap()], "");
    assert_eq!(out.status.code(), Some(2));
    assert!(
        text(&out.stderr).contains("line 2: not UTF-8"),
        "{}",
        text(&out.stderr)
    );
}

#[test]
fn one_point_is_valid_and_its_value_is_derived_by_hand() {
    // One point at the centre: the vertical line x = 1/2 through it, counting the point, has
    // area 1/2 on either side and count 1 of 1: |1/2 - 1| = 1/2; no line does worse, since
    // every line through the centre halves the square and lines off the centre do better.
    let out = edisc(&["edge", "-", "--json"], "0.5 0.5\n");
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["n"], 1);
    assert_eq!(v["value"], "1/2");
    assert_eq!(v["value_f64"], 0.5);
}

/// The points of the JSON tests: a repeated point, a corner and a point on an edge among them.
const JSON_POINTS: &str = "0.1 0.2\n0.7 0.3\n0.4 0.9\n0.4 0.9\n0 0\n1 0.5\n";

/// `edisc edge --json` on [`JSON_POINTS`] (which must succeed): the parsed output, and files
/// of the points and of the certificate, named by `tag` (each test its own: they run in
/// parallel).
fn certified(tag: &str) -> (serde_json::Value, PathBuf, PathBuf) {
    let out = edisc(&["edge", "-", "--json"], JSON_POINTS);
    assert_eq!(out.status.code(), Some(0));
    let v = serde_json::from_slice(&out.stdout).unwrap();
    let points = temp_file(&format!("{tag}-pts.txt"), JSON_POINTS);
    let cert = temp_file(&format!("{tag}-cert.json"), &text(&out.stdout));
    (v, points, cert)
}

/// `edisc verify POINTS CERT`.
fn verify(points: &Path, cert: &Path) -> Output {
    edisc(
        &["verify", points.to_str().unwrap(), cert.to_str().unwrap()],
        "",
    )
}

#[test]
fn json_has_the_documented_fields() {
    let (v, _, _) = certified("fields");
    for key in ["n", "engine", "value", "value_f64", "certificate"] {
        assert!(v.get(key).is_some(), "missing {key}");
    }
    let c = &v["certificate"];
    for key in ["through", "side", "count", "counts_on_line", "area", "kind"] {
        assert!(c.get(key).is_some(), "missing certificate.{key}");
    }
}

#[test]
fn the_json_certificate_verifies() {
    let (_, points, cert) = certified("verifies");
    let ok = verify(&points, &cert);
    assert_eq!(ok.status.code(), Some(0), "{}", text(&ok.stderr));
    assert!(text(&ok.stdout).starts_with("ok: "));
}

#[test]
fn a_tampered_count_is_named_and_exits_1() {
    let (v, points, _) = certified("tampered");
    let mut bad = v.clone();
    bad["certificate"]["count"] =
        serde_json::json!(v["certificate"]["count"].as_u64().unwrap() + 1);
    let bad_cert = temp_file("tampered-bad.json", &bad.to_string());
    let out = verify(&points, &bad_cert);
    assert_eq!(out.status.code(), Some(1));
    assert!(
        text(&out.stderr).contains("count: claimed"),
        "{}",
        text(&out.stderr)
    );
    assert!(out.stdout.is_empty());
}

/// A certificate cut short: malformed JSON.
const CUT_SHORT: &str = "{\"n\": 3";

#[test]
fn a_malformed_certificate_is_bad_input_exit_2() {
    let (_, points, _) = certified("malformed");
    let junk = temp_file("malformed-junk.json", CUT_SHORT);
    let out = verify(&points, &junk);
    assert_eq!(out.status.code(), Some(2));
}

#[test]
fn engines_agree_through_the_cli() {
    let pts = "0 0\n0.25 0.25\n0.5 0.5\n0.75 0.75\n1 1\n0.5 0\n0 0.5\n0.5 0.5\n";
    let a: serde_json::Value =
        serde_json::from_slice(&edisc(&["edge", "-", "--json"], pts).stdout).unwrap();
    let b: serde_json::Value =
        serde_json::from_slice(&edisc(&["edge", "-", "--json", "--engine", "naive"], pts).stdout)
            .unwrap();
    assert_eq!(a["value"], b["value"]);
    assert_eq!(b["engine"], "naive");
}

#[test]
fn text_output_names_value_line_and_counts() {
    let out = edisc(&["edge", "-"], "0.25 0.25\n0.75 0.75\n");
    assert_eq!(out.status.code(), Some(0));
    let s = text(&out.stdout);
    assert!(
        s.contains("edge discrepancy of 2 points (engine: bound)"),
        "{s}"
    );
    assert!(s.contains("  D = "), "{s}");
    assert!(s.contains("worst line: through"), "{s}");
}

#[test]
fn svg_picture_is_written_beside_the_normal_output() {
    let out_path = std::env::temp_dir().join(format!("edisc-cli-{}-pic.svg", std::process::id()));
    let out = edisc(
        &["edge", "-", "--svg", out_path.to_str().unwrap()],
        "0.2 0.2\n0.8 0.8\n0.3 0.9\n",
    );
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    assert!(text(&out.stdout).contains("D = "));
    let svg = std::fs::read_to_string(&out_path).unwrap();
    assert!(
        svg.starts_with("<svg") && svg.contains("<polygon") && svg.matches("<circle").count() == 3
    );
    let bad = edisc(
        &["edge", "-", "--svg", "/nonexistent/dir/x.svg"],
        "0.5 0.5\n",
    );
    assert_eq!(bad.status.code(), Some(2));
    assert!(bad.stdout.is_empty());
}

#[test]
fn float_engine_reports_an_f64_and_the_line_it_found_not_a_certificate() {
    let pts = "0.1 0.2\n0.7 0.3\n0.4 0.9\n";
    let out = edisc(&["edge", "-", "--engine", "float", "--json"], pts);
    assert_eq!(out.status.code(), Some(0));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["engine"], "float");
    assert_eq!(v["exact"], false);
    assert!(
        v.get("value").is_none() && v.get("certificate").is_none(),
        "{v}"
    );
    assert!(v["line_found"]["through"].is_array());
    assert!(v["line_found"]["area_f64"].is_f64());
    let exact: serde_json::Value =
        serde_json::from_slice(&edisc(&["edge", "-", "--json"], pts).stdout).unwrap();
    assert_eq!(exact["exact"], true);
    let diff = (v["value_f64"].as_f64().unwrap() - exact["value_f64"].as_f64().unwrap()).abs();
    assert!(
        diff < 1e-12,
        "float {} vs exact {}",
        v["value_f64"],
        exact["value_f64"]
    );
    let text_out = text(&edisc(&["edge", "-", "--engine", "float"], pts).stdout);
    assert!(
        text_out.contains("not exact") && text_out.contains("line found"),
        "{text_out}"
    );
    assert!(!text_out.contains("D = "), "{text_out}");
    // Its output holds no certificate: verify refuses it as input (exit 2), saying why.
    let points = temp_file("float-pts.txt", pts);
    let cert = temp_file("float.json", &text(&out.stdout));
    let r = edisc(
        &["verify", points.to_str().unwrap(), cert.to_str().unwrap()],
        "",
    );
    assert_eq!(r.status.code(), Some(2));
    assert!(
        text(&r.stderr).contains("exact: false"),
        "{}",
        text(&r.stderr)
    );
}

#[test]
fn gen_writes_a_file_that_edge_reads_and_bad_parameters_exit_2() {
    let out = edisc(&["gen", "jittered", "-n", "16", "--seed", "3"], "");
    assert_eq!(out.status.code(), Some(0));
    assert_eq!(text(&out.stdout).lines().count(), 16);
    let again = edisc(&["gen", "jittered", "-n", "16", "--seed", "3"], "");
    assert_eq!(out.stdout, again.stdout, "seeded output is reproducible");
    let edge = edisc(&["edge", "-", "--json"], &text(&out.stdout));
    assert_eq!(edge.status.code(), Some(0));
    let bad = edisc(&["gen", "grid", "-n", "10"], "");
    assert_eq!(bad.status.code(), Some(2));
    assert!(text(&bad.stderr).contains("not a square"));
    assert!(bad.stdout.is_empty());
}

#[test]
fn star_prints_both_discrepancies() {
    // One point at (1/2, 1/2). A box holding it has x, y >= 1/2, so area >= 1/4 and error
    // 1 - area <= 3/4, reached by the closed box [0, 1/2]^2. A box missing it has x <= 1/2 or
    // y <= 1/2 (open at the point), so area <= 1/2 and error <= 1/2. Hence D* = 3/4.
    let out = edisc(&["star", "-", "--json"], "0.5 0.5\n");
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    for key in ["n", "l2", "l2_squared", "linf", "linf_f64", "worst_box"] {
        assert!(v.get(key).is_some(), "missing {key}");
    }
    assert_eq!(v["linf"], "3/4");
    let t = edisc(&["star"], "");
    assert!(text(&t.stdout).contains("L2-star"));
}

#[test]
fn dual_engine_agrees_and_refuses_politely_over_its_memory_limit() {
    let pts = "0 0\n0.25 0.25\n0.5 0.5\n0.5 0\n0 0.5\n0.5 0.5\n1 1\n0.3 0.7\n";
    let a: serde_json::Value =
        serde_json::from_slice(&edisc(&["edge", "-", "--json"], pts).stdout).unwrap();
    let d = edisc(&["edge", "-", "--json", "--engine", "dual"], pts);
    assert_eq!(d.status.code(), Some(0), "{}", text(&d.stderr));
    let d: serde_json::Value = serde_json::from_slice(&d.stdout).unwrap();
    assert_eq!(a["value"], d["value"]);
    let many: String = (0..3000)
        .map(|i| format!("{} {}\n", i as f64 / 3000.0, (i * 7 % 3000) as f64 / 3000.0))
        .collect();
    let r = edisc(
        &["edge", "-", "--engine", "dual", "--memory-limit", "1"],
        &many,
    );
    assert_eq!(r.status.code(), Some(2));
    assert!(text(&r.stderr).contains("sweep"), "{}", text(&r.stderr));
    assert!(r.stdout.is_empty());
}

#[test]
fn arrangement_counts_satisfy_euler() {
    let out = edisc(
        &["arrangement", "-", "--json"],
        "0.25 0.25\n0.75 0.5\n0.5 0.75\n",
    );
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["euler_characteristic"], 1);
    assert_eq!(v["valid"], true);
    assert_eq!(v["points"], 3);
    assert_eq!(v["lines"], 7);
    assert_eq!(v["level_min"], 0);
    assert_eq!(v["level_max"], 3);
}

#[test]
fn threads_change_neither_the_value_nor_the_certificate() {
    let pts: String = (0..400)
        .map(|i| {
            format!(
                "{} {}\n",
                (i * 37 % 401) as f64 / 401.0,
                (i * 91 % 409) as f64 / 409.0
            )
        })
        .collect();
    let run = |t: &str| {
        let out = edisc(&["edge", "-", "--json", "--threads", t], &pts);
        assert_eq!(out.status.code(), Some(0));
        let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
        (v["value"].clone(), v["certificate"].clone())
    };
    assert_eq!(run("1"), run("3"));
}
