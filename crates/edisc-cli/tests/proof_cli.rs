//! `edisc edge --engine bound --proof OUT` and `edisc verify POINTS CERT --proof OUT` end to
//! end: a proof replays and says D is exact; a damaged proof, one for other points and one
//! paired with another certificate are refused (exit 1) naming what failed; `--proof` where
//! it cannot be written is refused (exit 2).

mod common;

use std::path::{Path, PathBuf};
use std::process::Output;

fn edisc(args: &[&str]) -> Output {
    common::edisc(args, "")
}

use common::text;

fn dir() -> PathBuf {
    let d = std::env::temp_dir().join(format!("edisc-proof-cli-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// Writes `edisc gen PATTERN -n N --seed S` to a file.
fn generate(pattern: &str, n: usize, seed: u64) -> PathBuf {
    let path = dir().join(format!("{pattern}-{n}-{seed}.txt"));
    let out = edisc(&[
        "gen",
        pattern,
        "-n",
        &n.to_string(),
        "--seed",
        &seed.to_string(),
    ]);
    assert!(out.status.success());
    std::fs::write(&path, &out.stdout).unwrap();
    path
}

/// Runs the bound engine with a proof; the certificate's and the proof's paths.
fn prove(points: &Path) -> (PathBuf, PathBuf) {
    let cert = points.with_extension("cert.json");
    let proof = points.with_extension("proof");
    let out = edisc(&[
        "edge",
        points.to_str().unwrap(),
        "--engine",
        "bound",
        "--json",
        "--proof",
        proof.to_str().unwrap(),
    ]);
    assert!(out.status.success(), "{}", text(&out.stderr));
    let json: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let bytes = std::fs::metadata(&proof).unwrap().len();
    assert_eq!(json["proof"]["bytes"].as_u64(), Some(bytes));
    assert!(json["proof"]["cells"].as_u64().unwrap() > 0);
    std::fs::write(&cert, &out.stdout).unwrap();
    (cert, proof)
}

fn verify(points: &Path, cert: &Path, proof: &Path) -> Output {
    verify_with(points, cert, proof, &[])
}

/// [`verify`] with more arguments.
fn verify_with(points: &Path, cert: &Path, proof: &Path, extra: &[&str]) -> Output {
    let mut args = vec![
        "verify",
        points.to_str().unwrap(),
        cert.to_str().unwrap(),
        "--proof",
        proof.to_str().unwrap(),
    ];
    args.extend_from_slice(extra);
    edisc(&args)
}

#[test]
fn a_written_proof_replays_and_proves_the_value_exact() {
    for (pattern, n) in [("jittered", 500), ("grid", 400), ("zaremba", 256)] {
        let points = generate(pattern, n, 5);
        let (cert, proof) = prove(&points);
        let out = verify(&points, &cert, &proof);
        let said = text(&out.stdout);
        assert!(out.status.success(), "{pattern}: {}", text(&out.stderr));
        assert!(said.contains("no line is worse"), "{said}");
        assert!(said.contains("this proves D = "), "{said}");
        // Without --proof the verifier says what it does not prove.
        let out = edisc(&["verify", points.to_str().unwrap(), cert.to_str().unwrap()]);
        assert!(text(&out.stdout).contains("does not prove that no line is worse"));
    }
}

#[test]
fn a_damaged_or_foreign_proof_is_refused_naming_the_problem() {
    let points = generate("uniform", 300, 2);
    let (cert, proof) = prove(&points);
    let bytes = std::fs::read(&proof).unwrap();
    let bad = dir().join("damaged.proof");
    // Truncated: the second tree ends early.
    std::fs::write(&bad, &bytes[..bytes.len() - 1]).unwrap();
    let out = verify(&points, &cert, &bad);
    assert_eq!(out.status.code(), Some(1));
    assert!(
        text(&out.stderr).contains("ends inside"),
        "{}",
        text(&out.stderr)
    );
    // Every code of the last byte set to "leaf" or beyond: refused, whatever the reason.
    let mut flipped = bytes.clone();
    *flipped.last_mut().unwrap() ^= 0xff;
    std::fs::write(&bad, &flipped).unwrap();
    let out = verify(&points, &cert, &bad);
    assert_eq!(out.status.code(), Some(1), "{}", text(&out.stdout));
    assert!(text(&out.stderr).contains("the proof does not hold"));
    // The proof of another point file.
    let other = generate("uniform", 300, 3);
    let (other_cert, _) = prove(&other);
    let out = verify(&other, &other_cert, &proof);
    assert_eq!(out.status.code(), Some(1));
    assert!(
        text(&out.stderr).contains("another point set"),
        "{}",
        text(&out.stderr)
    );
    // Not a proof file at all.
    let out = verify(&points, &cert, &points);
    assert_eq!(out.status.code(), Some(1));
    assert!(
        text(&out.stderr).contains("EDISCPRF"),
        "{}",
        text(&out.stderr)
    );
}

#[test]
fn proof_needs_a_whole_finished_bound_search() {
    let points = generate("uniform", 50, 1);
    let p = points.to_str().unwrap();
    let out_path = dir().join("never.proof");
    let o = out_path.to_str().unwrap();
    for extra in [
        &["--time-limit", "1"][..],
        &["--gap", "0.01"],
        &["--shard", "0/2"],
    ] {
        let mut args = vec!["edge", p, "--engine", "bound", "--proof", o];
        args.extend_from_slice(extra);
        let out = edisc(&args);
        assert_eq!(out.status.code(), Some(2), "{extra:?}");
        assert!(
            text(&out.stderr).contains("--proof"),
            "{}",
            text(&out.stderr)
        );
    }
    let out = edisc(&["edge", p, "--engine", "sweep", "--proof", o]);
    assert_eq!(out.status.code(), Some(2));
    assert!(!out_path.exists());
}

#[test]
fn a_proof_over_the_replay_budget_is_refused_before_the_work() {
    let points = generate("uniform", 300, 4);
    let (cert, proof) = prove(&points);
    let out = verify(&points, &cert, &proof);
    assert!(out.status.success(), "{}", text(&out.stderr));
    let said = text(&out.stdout);
    // The confirmation says how much leaf work the replay took.
    let work: u64 = said
        .split("leaf work ")
        .nth(1)
        .and_then(|s| s.split(' ').next())
        .and_then(|s| s.parse().ok())
        .unwrap_or_else(|| panic!("no leaf work in {said}"));
    let p = |v: u64| v.to_string();
    let run = |budget: &str| verify_with(&points, &cert, &proof, &["--max-replay", budget]);
    assert!(run(&p(work)).status.success());
    let out = run(&p(work / 2));
    assert_eq!(out.status.code(), Some(1));
    assert!(out.stdout.is_empty());
    let err = text(&out.stderr);
    assert!(
        err.contains("not replayed") && err.contains("--max-replay"),
        "{err}"
    );
}
