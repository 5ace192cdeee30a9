//! The CLI half of the parity table (`tests/parity/cases.json`): every case is accepted or
//! refused as the table says, a refusal with the table's message in the CLI's terms. The Python
//! suite (`crates/edisc-py/tests/test_parity.py`) runs the same table through both front ends.

mod common;

use common::{edisc, text};
use serde_json::Value;
use std::collections::BTreeMap;
use std::path::Path;

fn table() -> Value {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../tests/parity/cases.json");
    serde_json::from_str(&std::fs::read_to_string(path).expect("the table")).expect("JSON")
}

/// `{name}` and `{name=value}` in the CLI's terms (`--name`, `--name value`), and the files.
fn render(template: &str, options: &Value, files: &BTreeMap<&str, String>) -> String {
    let mut out = String::new();
    let mut rest = template;
    while let Some(open) = rest.find('{') {
        out.push_str(&rest[..open]);
        let close = open + rest[open..].find('}').expect("a closing brace");
        let body = &rest[open + 1..close];
        let (key, value) = match body.split_once('=') {
            Some((k, v)) => (k, Some(v.trim_matches('\''))),
            None => (body, None),
        };
        let flag = options[key][0].as_str().expect("a flag");
        match value {
            None => out.push_str(flag),
            Some(v) if flag.is_empty() => out.push_str(v),
            Some(v) => out.push_str(&format!("{flag} {v}")),
        }
        rest = &rest[close + 1..];
    }
    out.push_str(rest);
    substitute(&out, files)
}

fn substitute(s: &str, files: &BTreeMap<&str, String>) -> String {
    files
        .iter()
        .fold(s.to_string(), |acc, (k, v)| acc.replace(k, v))
}

fn scalar(v: &Value) -> String {
    match v {
        Value::String(s) => s.clone(),
        other => other.to_string(),
    }
}

/// The command line of a case.
fn args(case: &Value, options: &Value, files: &BTreeMap<&str, String>) -> Vec<String> {
    let command = case["command"].as_str().expect("a command");
    let points = substitute(case["points"].as_str().unwrap_or("$POINTS"), files);
    let mut rest: Vec<(&String, &Value)> = case["args"].as_object().expect("args").iter().collect();
    let mut line: Vec<String> = match command {
        "gen" => {
            let take = |rest: &mut Vec<(&String, &Value)>, key: &str| {
                let i = rest.iter().position(|(k, _)| *k == key).expect("given");
                scalar(rest.remove(i).1)
            };
            let pattern = take(&mut rest, "pattern");
            let n = take(&mut rest, "n");
            vec!["gen".into(), pattern, "-n".into(), n]
        }
        "verify" => {
            let cert = substitute(case["certificate"].as_str().unwrap_or("$CERT"), files);
            return vec!["verify".into(), points, cert];
        }
        other => vec![other.into(), points, "--json".into()],
    };
    if command == "edge" {
        line.push("-q".into());
    }
    for (key, value) in rest {
        let flag = options[key.as_str()][0].as_str().expect("a flag");
        line.push(match value {
            Value::Bool(true) => flag.to_string(),
            Value::Array(parts) => {
                let sep = if key == "shard" { "/" } else { "," };
                let parts: Vec<String> = parts.iter().map(scalar).collect();
                format!("{flag}={}", parts.join(sep))
            }
            v => format!("{flag}={}", substitute(&scalar(v), files)),
        });
    }
    line
}

#[test]
fn every_case_is_accepted_or_refused_as_the_table_says() {
    let table = table();
    let dir = std::env::temp_dir().join(format!("edisc-parity-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let points: String = table["points"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| format!("{} {}\n", p[0], p[1]))
        .collect();
    let points_path = dir.join("points.txt");
    std::fs::write(&points_path, &points).unwrap();
    let cert = edisc(&["edge", points_path.to_str().unwrap(), "--json", "-q"], "");
    assert!(cert.status.success());
    let cert_path = dir.join("cert.json");
    std::fs::write(&cert_path, &cert.stdout).unwrap();
    let files: BTreeMap<&str, String> = [
        ("$POINTS", points_path.display().to_string()),
        ("$CERT", cert_path.display().to_string()),
        ("$PROOF", dir.join("run.proof").display().to_string()),
        ("$MISSING", dir.join("missing.txt").display().to_string()),
    ]
    .into_iter()
    .collect();
    let options = &table["options"];
    let mut checked = 0;
    for case in table["cases"].as_array().unwrap() {
        let line = args(case, options, &files);
        let argv: Vec<&str> = line.iter().map(String::as_str).collect();
        let out = edisc(&argv, "");
        let stderr = text(&out.stderr);
        let refused = case.get("message").is_some()
            || case.get("syntax").is_some()
            || case.get("error").is_some();
        if !refused {
            assert!(out.status.success(), "{line:?}: {stderr}");
        } else {
            assert_eq!(out.status.code(), Some(2), "{line:?}: {stderr}");
        }
        if let Some(message) = case["message"].as_str() {
            let expected = format!("edisc: {}", render(message, options, &files));
            assert_eq!(
                stderr.trim_end().lines().last(),
                Some(expected.as_str()),
                "{line:?}"
            );
        }
        checked += 1;
    }
    assert!(checked >= 50, "the table has its cases");
    let _ = std::fs::remove_dir_all(&dir);
}
