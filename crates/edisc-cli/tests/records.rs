//! `edisc records`: submitting, printing, verifying, and failing on corrupted entries.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn edisc(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_edisc"))
        .args(args)
        .output()
        .expect("the binary runs")
}

fn text(b: &[u8]) -> String {
    String::from_utf8_lossy(b).into_owned()
}

fn fresh_dir(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("edisc-records-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

/// A records directory with two entries (N = 4 and N = 9), from `edisc gen` patterns.
fn table_with_two(dir: &Path) {
    for (pattern, n) in [("jittered", "4"), ("grid", "9")] {
        let out = edisc(&["gen", pattern, "-n", n, "--seed", "3"]);
        assert!(out.status.success());
        let f = dir.join(format!("sub-{n}.txt"));
        std::fs::write(&f, &out.stdout).unwrap();
        let out = edisc(&[
            "records",
            "--dir",
            s(&dir.join("rec")),
            "--submit",
            s(&f),
            "--method",
            &format!("edisc gen {pattern} -n {n} --seed 3"),
            "--seed",
            "3",
            "--seconds",
            "0.5",
        ]);
        assert!(out.status.success(), "{}", text(&out.stderr));
        assert!(text(&out.stdout).starts_with("new record for N = "));
    }
}

#[test]
fn submitted_entries_print_verify_and_appear_in_json() {
    let dir = fresh_dir("ok");
    table_with_two(&dir);
    let rec = dir.join("rec");
    let out = edisc(&["records", "--dir", s(&rec), "--verify", "--json"]);
    assert!(out.status.success(), "{}", text(&out.stderr));
    let rows: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let rows = rows.as_array().unwrap();
    assert_eq!(rows.len(), 2);
    // The grid of 9 cell centres: the sweep's exact value, recomputed here by `edisc edge`.
    for row in rows {
        let n = row["n"].as_u64().unwrap();
        let file = row["file"].as_str().unwrap();
        assert!(file.ends_with(&format!("n{n:05}.txt")));
        assert_eq!(row["verified"], true);
        assert_eq!(row["seed"], 3);
        assert!(row["method"].as_str().unwrap().starts_with("edisc gen"));
        let edge = edisc(&["edge", file, "--json"]);
        let edge: serde_json::Value = serde_json::from_slice(&edge.stdout).unwrap();
        assert_eq!(row["value"], edge["value"]);
        assert_eq!(row["value_f64"], edge["value_f64"]);
    }
    let table = edisc(&["records", "--dir", s(&rec)]);
    assert!(table.status.success());
    let t = text(&table.stdout);
    assert!(t.contains("| 4 |") && t.contains("| 9 |"), "{t}");
    // A well-formed markdown table: the header, the rule and the rows have the same columns.
    let bars: Vec<usize> = t
        .lines()
        .filter(|l| l.starts_with('|'))
        .map(|l| l.matches('|').count())
        .collect();
    assert_eq!(bars.len(), 4, "{t}");
    assert!(bars.iter().all(|&b| b == bars[0]), "{t}");
}

#[test]
fn only_a_strictly_lower_set_replaces_an_entry() {
    let dir = fresh_dir("replace");
    table_with_two(&dir);
    let rec = dir.join("rec");
    let before = std::fs::read_to_string(rec.join("records.json")).unwrap();
    // The same set again: not lower, refused with exit 1, nothing changed.
    let same = dir.join("sub-9.txt");
    let out = edisc(&[
        "records",
        "--dir",
        s(&rec),
        "--submit",
        s(&same),
        "--method",
        "again",
        "--seed",
        "1",
    ]);
    assert_eq!(out.status.code(), Some(1));
    assert!(text(&out.stderr).contains("is not below the record for N = 9"));
    assert!(out.stdout.is_empty());
    assert_eq!(
        std::fs::read_to_string(rec.join("records.json")).unwrap(),
        before
    );
    // A worse 9-point set (all points in one corner) is refused too.
    let worse = dir.join("worse.txt");
    let pts: String = (0..9).map(|k| format!("0.0{k} 0.0{k}\n")).collect();
    std::fs::write(&worse, pts).unwrap();
    let out = edisc(&[
        "records",
        "--dir",
        s(&rec),
        "--submit",
        s(&worse),
        "--method",
        "m",
        "--seed",
        "1",
    ]);
    assert_eq!(out.status.code(), Some(1));
    // A better one for N = 4 (the 2 x 2 grid of cell centres beats a jittered draw) replaces it.
    let better = dir.join("better.txt");
    std::fs::write(&better, "0.25 0.25\n0.75 0.25\n0.25 0.75\n0.75 0.75\n").unwrap();
    let old4 = edisc(&["edge", s(&rec.join("n00004.txt")), "--json"]);
    let old4: serde_json::Value = serde_json::from_slice(&old4.stdout).unwrap();
    let new4 = edisc(&["edge", s(&better), "--json"]);
    let new4: serde_json::Value = serde_json::from_slice(&new4.stdout).unwrap();
    let lower = new4["value_f64"].as_f64().unwrap() < old4["value_f64"].as_f64().unwrap();
    let out = edisc(&[
        "records",
        "--dir",
        s(&rec),
        "--submit",
        s(&better),
        "--method",
        "grid",
        "--seed",
        "0",
    ]);
    assert_eq!(out.status.success(), lower, "{}", text(&out.stderr));
    let out = edisc(&["records", "--dir", s(&rec), "--verify", "--json"]);
    assert!(out.status.success());
    let rows: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let four = &rows.as_array().unwrap()[0];
    let expect = if lower { &new4 } else { &old4 };
    assert_eq!(four["value"], expect["value"]);
}

#[test]
fn verify_fails_on_each_kind_of_corrupted_entry_and_names_it() {
    type Corrupt = fn(&Path);
    let corruptions: [(&str, Corrupt); 5] = [
        ("a moved point", |rec| {
            let f = rec.join("n00009.txt");
            let t = std::fs::read_to_string(&f).unwrap();
            assert!(t.contains("\n0.5 0.8333333333333334\n"));
            // A top-row point of the 3 x 3 grid moved to a corner: D rises from 1/6 to 5/18.
            let t = t.replacen("0.5 0.8333333333333334", "0 0", 1);
            std::fs::write(&f, t).unwrap();
        }),
        ("a missing point", |rec| {
            let f = rec.join("n00009.txt");
            let t = std::fs::read_to_string(&f).unwrap();
            let kept: Vec<&str> = t.lines().collect();
            std::fs::write(&f, kept[..kept.len() - 1].join("\n")).unwrap();
        }),
        ("a changed value in the index", |rec| {
            let f = rec.join("records.json");
            let t = std::fs::read_to_string(&f).unwrap();
            let v: serde_json::Value = serde_json::from_str(&t).unwrap();
            let old = v[1]["value"].as_str().unwrap().to_string();
            let (p, q) = old.split_once('/').unwrap();
            let lower = format!("{}/{q}", p.parse::<u128>().unwrap() - 1);
            std::fs::write(&f, t.replace(&old, &lower)).unwrap();
        }),
        ("a wrong count in the certificate", |rec| {
            let f = rec.join("n00009.cert.json");
            let t = std::fs::read_to_string(&f).unwrap();
            let mut v: serde_json::Value = serde_json::from_str(&t).unwrap();
            let c = v["certificate"]["count"].as_u64().unwrap();
            v["certificate"]["count"] = (c + 1).into();
            std::fs::write(&f, v.to_string()).unwrap();
        }),
        ("a deleted certificate", |rec| {
            std::fs::remove_file(rec.join("n00009.cert.json")).unwrap();
        }),
    ];
    for (what, corrupt) in corruptions {
        let dir = fresh_dir(&what.replace(' ', "-"));
        table_with_two(&dir);
        let rec = dir.join("rec");
        assert!(
            edisc(&["records", "--dir", s(&rec), "--verify"])
                .status
                .success()
        );
        corrupt(&rec);
        let out = edisc(&["records", "--dir", s(&rec), "--verify"]);
        assert_eq!(out.status.code(), Some(1), "{what}: {}", text(&out.stderr));
        let err = text(&out.stderr);
        assert!(err.contains("entry N = 9 (n00009.txt)"), "{what}: {err}");
        assert!(!err.contains("entry N = 4"), "{what}: {err}");
        assert!(out.stdout.is_empty(), "{what}");
    }
}

#[test]
fn the_repository_table_verifies() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../data/records");
    if !root.join("records.json").exists() {
        return; // the table is added in the same branch; nothing to check before it exists
    }
    let out = edisc(&["records", "--dir", s(&root), "--verify", "--json"]);
    assert!(out.status.success(), "{}", text(&out.stderr));
    let rows: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert!(
        rows.as_array()
            .unwrap()
            .iter()
            .all(|r| r["verified"] == true)
    );
}

#[test]
fn the_table_is_found_from_any_directory_and_fits_a_terminal() {
    // Run where there is no data/records: the table built into the binary.
    let elsewhere = fresh_dir("elsewhere");
    let run = |args: &[&str]| {
        std::process::Command::new(env!("CARGO_BIN_EXE_edisc"))
            .args(args)
            .current_dir(&elsewhere)
            .output()
            .unwrap()
    };
    let out = run(&["records"]);
    assert!(out.status.success(), "{}", text(&out.stderr));
    let t = text(&out.stdout);
    assert!(
        t.starts_with("records in the table built into this binary"),
        "{t}"
    );
    assert!(
        t.contains("| 16 |") && t.contains("built-in:n00016.txt"),
        "{t}"
    );
    let widest = t
        .lines()
        .filter(|l| l.starts_with('|'))
        .map(str::len)
        .max()
        .unwrap();
    assert!(widest <= 100, "a row of {widest} characters:\n{t}");
    // The method (whole command lines) with --long, and in the JSON.
    let long = text(&run(&["records", "--long"]).stdout);
    assert!(long.contains("| method |"), "{long}");
    let json: serde_json::Value =
        serde_json::from_slice(&run(&["records", "--json"]).stdout).unwrap();
    assert!(json[0]["method"].as_str().is_some_and(|m| !m.is_empty()));
    // The built-in table verifies, as the directory it was built from does.
    let verified = run(&["records", "--verify", "--json"]);
    assert!(verified.status.success(), "{}", text(&verified.stderr));
    let _ = std::fs::remove_dir_all(&elsewhere);
}
