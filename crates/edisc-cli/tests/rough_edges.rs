//! The rough edges a new user met (issue 9, items 7 to 13), each held end to end through the
//! binary: what `verify` proves, flags that do not apply, thread and memory limits, `gen -n`,
//! progress and its clearing, long-run estimates, input edge cases and wording.

mod common;
use common::{edisc, interrupt, run, text};

use std::io::{BufRead, BufReader, Write};
use std::process::{Command, Output, Stdio};
use std::time::Duration;

fn temp_file(name: &str, content: &[u8]) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("edisc-rough-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    std::fs::write(&path, content).unwrap();
    path
}

/// Exit 2, nothing on stdout, and `message` on stderr.
fn refused(out: &Output, message: &str) {
    assert_eq!(out.status.code(), Some(2), "stderr: {}", text(&out.stderr));
    assert!(out.stdout.is_empty(), "stdout: {}", text(&out.stdout));
    let err = text(&out.stderr);
    assert!(err.contains(message), "expected {message:?} in {err:?}");
}

const PTS: &str = "0.1 0.2\n0.7 0.3\n0.4 0.9\n0.4 0.9\n0 0\n1 0.5\n";

#[test]
fn verify_says_what_it_proves_and_checks_value_f64() {
    let out = edisc(&["edge", "-", "--json"], PTS);
    assert_eq!(out.status.code(), Some(0));
    let points = temp_file("pts.txt", PTS.as_bytes());
    let cert = temp_file("cert.json", &out.stdout);
    let ok = edisc(
        &["verify", points.to_str().unwrap(), cert.to_str().unwrap()],
        "",
    );
    assert_eq!(ok.status.code(), Some(0), "{}", text(&ok.stderr));
    let said = text(&ok.stdout);
    assert!(said.contains("this proves D >= "), "{said}");
    assert!(
        said.contains("does not prove that no line is worse"),
        "{said}"
    );

    let mut v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let f = v["value_f64"].as_f64().unwrap();
    v["value_f64"] = serde_json::json!(f * 2.0);
    let bad = temp_file("bad-f64.json", v.to_string().as_bytes());
    let r = edisc(
        &["verify", points.to_str().unwrap(), bad.to_str().unwrap()],
        "",
    );
    assert_eq!(r.status.code(), Some(1));
    assert!(
        text(&r.stderr).contains("value_f64: claimed"),
        "{}",
        text(&r.stderr)
    );

    let help = text(&edisc(&["verify", "--help"], "").stdout);
    assert!(help.contains("AT LEAST"), "{help}");
}

#[test]
fn flags_that_do_not_apply_are_refused() {
    refused(
        &edisc(&["edge", "-", "--engine", "naive", "--threads", "2"], PTS),
        "--threads applies only to the sweep and bound engines, not to --engine naive",
    );
    refused(
        &edisc(&["edge", "-", "--memory-limit", "100"], PTS),
        "--memory-limit applies only to the dual engine, not to --engine bound",
    );
    refused(
        &edisc(
            &["edge", "-", "--engine", "float", "--svg", "/tmp/x.svg"],
            PTS,
        ),
        "--svg applies only to the sweep, naive, dual and bound engines",
    );
    refused(
        &edisc(
            &["edge", "-", "--engine", "sweep", "--time-limit", "1"],
            PTS,
        ),
        "--time-limit applies only to the bound engine, not to --engine sweep",
    );
    refused(
        &edisc(&["edge", "-", "--engine", "dual", "--shard", "0/2"], PTS),
        "--shard applies only to the bound engine, not to --engine dual",
    );
}

#[test]
fn threads_zero_means_all_cores_and_too_many_are_capped_with_a_note() {
    let all = edisc(&["edge", "-", "--json", "--threads", "0"], PTS);
    assert_eq!(all.status.code(), Some(0), "{}", text(&all.stderr));
    assert!(all.stderr.is_empty(), "{}", text(&all.stderr));
    let many = edisc(&["edge", "-", "--json", "--threads", "100000"], PTS);
    assert_eq!(many.status.code(), Some(0));
    assert!(
        text(&many.stderr).contains("note: --threads 100000 capped at the"),
        "{}",
        text(&many.stderr)
    );
    let value = |o: &Output| {
        serde_json::from_slice::<serde_json::Value>(&o.stdout).unwrap()["value"].clone()
    };
    assert_eq!(value(&all), value(&many));
}

#[test]
fn memory_limits_neither_wrap_nor_cap_silently() {
    // 2^44 MiB is 2^64 bytes: it used to wrap to a limit of 0.
    refused(
        &edisc(
            &[
                "edge",
                "-",
                "--engine",
                "dual",
                "--memory-limit",
                "17592186044416",
            ],
            PTS,
        ),
        "more bytes than a 64-bit count holds",
    );
    refused(
        &edisc(
            &["edge", "-", "--engine", "dual", "--memory-limit", "0"],
            PTS,
        ),
        "at least 1",
    );
    let big = edisc(
        &["edge", "-", "--engine", "dual", "--memory-limit", "100000"],
        PTS,
    );
    assert_eq!(big.status.code(), Some(0));
    assert!(
        text(&big.stderr).contains("address at most 65535 MiB"),
        "{}",
        text(&big.stderr)
    );
    let arr = edisc(
        &["arrangement", "-", "--memory-limit", "17592186044416"],
        PTS,
    );
    refused(&arr, "more bytes than a 64-bit count holds");
}

#[test]
fn gen_with_a_negative_or_zero_count_talks_about_n() {
    for n in ["-5", "0"] {
        let out = edisc(&["gen", "uniform", "-n", n], "");
        assert_eq!(out.status.code(), Some(2));
        let err = text(&out.stderr);
        assert!(err.contains("N must be"), "{err}");
        assert!(!err.contains("-- -5"), "{err}");
    }
}

#[test]
fn input_edge_cases_are_accepted_or_refused_by_name() {
    let bom = edisc(&["edge", "-", "--json"], "\u{feff}0.25 0.25\n0.75 0.75\n");
    assert_eq!(bom.status.code(), Some(0), "{}", text(&bom.stderr));
    refused(
        &edisc(&["edge", "-"], "0.5,,0.25\n"),
        "line 1: more than one comma",
    );
    let nul = temp_file("nul.txt", b"0.5 0.5\n0.5\x000.5\n");
    refused(
        &edisc(&["edge", nul.to_str().unwrap()], ""),
        "line 2: a NUL byte",
    );
    refused(
        &edisc(&["edge", "-"], "0.5 0.5\n1.0000000000000001 0.5\n"),
        "line 2: `1.0000000000000001`: above 1",
    );
    refused(
        &edisc(&["edge", "-"], "1e-400 0.5\n"),
        "line 1: `1e-400`: a nonzero number that underflows to 0",
    );
}

#[test]
fn wording_one_point_and_whole_values() {
    // One point at the corner (0, 0): the bottom edge y = 0 directed to +x has the whole
    // square (area 1) on its left and the point on the line, not counted: |1 - 0/1| = 1, and
    // no line does worse since area and count/N lie in [0, 1]. So D = 1, printed `1`.
    let out = edisc(&["edge", "-"], "0 0\n");
    assert_eq!(out.status.code(), Some(0));
    let s = text(&out.stdout);
    assert!(s.contains("edge discrepancy of 1 point (engine"), "{s}");
    assert!(s.contains("  D = 1\n"), "{s}");
    assert!(!s.contains("1/1") && !s.contains("1 points"), "{s}");
}

fn grid(n: usize) -> String {
    (0..n)
        .map(|i| {
            format!(
                "{} {}\n",
                (i * 37 % n) as f64 / n as f64,
                (i * 91 % (n + 3)) as f64 / (n + 3) as f64
            )
        })
        .collect()
}

#[test]
fn progress_is_drawn_by_time_and_cleared_at_the_end() {
    let out = run(
        &["edge", "-", "--engine", "naive", "--json"],
        &grid(250),
        &[("EDISC_PROGRESS", "always")],
    );
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    let err = text(&out.stderr);
    assert!(err.contains("naive: "), "{err:?}");
    assert!(err.contains("ETA"), "{err:?}");
    assert!(
        err.ends_with("\r\x1b[2K"),
        "the last thing written clears the line: {err:?}"
    );
    // stdout is the same JSON as without progress.
    let quiet = edisc(
        &["edge", "-", "--engine", "naive", "--json", "--quiet"],
        &grid(250),
    );
    let v = |o: &Output| {
        serde_json::from_slice::<serde_json::Value>(&o.stdout).unwrap()["value"].clone()
    };
    assert_eq!(v(&out), v(&quiet));
}

#[test]
fn the_dual_and_float_engines_show_a_bar_with_an_eta_too() {
    for (engine, labels) in [
        (
            "dual",
            &[
                "dual arrangement: build: ",
                " work units [",
                "dual arrangement: evaluate: ",
                " vertices [",
            ][..],
        ),
        ("float", &["float sweep: ", " pivots ["][..]),
    ] {
        let out = run(
            &["edge", "-", "--engine", engine, "--json"],
            &grid(250),
            &[("EDISC_PROGRESS", "always")],
        );
        assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
        let err = text(&out.stderr);
        for label in labels {
            assert!(err.contains(label), "{engine}: {label} in {err:?}");
        }
        assert!(err.contains("ETA"), "{engine}: {err:?}");
        assert!(
            err.ends_with("\r\x1b[2K"),
            "{engine}: the last thing written clears the line: {err:?}"
        );
    }
}

#[test]
fn a_long_run_is_announced_and_ctrl_c_clears_the_progress() {
    // About 2 ns x N^3 = 2 minutes at N = 4000 on the reference machine: announced.
    let mut child = Command::new(env!("CARGO_BIN_EXE_edisc"))
        .args(["edge", "-", "--engine", "naive"])
        .env("EDISC_PROGRESS", "always")
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    child
        .stdin
        .take()
        .unwrap()
        .write_all(grid(4000).as_bytes())
        .unwrap();
    let mut err = BufReader::new(child.stderr.take().unwrap());
    let mut first = String::new();
    err.read_line(&mut first).unwrap();
    assert!(
        first.contains("note: the naive engine at N = 4000 will take about")
            && first.contains("the bound engine (the default) computes the exact value")
            && first.contains("and the sweep engine in about"),
        "{first}"
    );
    // Let the bar draw, then interrupt as Ctrl-C would.
    interrupt(&child, Duration::from_millis(1500));
    let mut rest = String::new();
    std::io::Read::read_to_string(&mut err, &mut rest).unwrap();
    let status = child.wait().unwrap();
    assert_eq!(status.code(), Some(130), "{rest:?}");
    assert!(rest.contains("naive: "), "the bar was drawn: {rest:?}");
    assert!(
        rest.ends_with("\r\x1b[2Kedisc: interrupted\n"),
        "the line is cleared before the message: {rest:?}"
    );
}
