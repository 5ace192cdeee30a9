//! Every subcommand of `record-search` runs on a small budget, prints its result line and writes
//! the point files it promises; a bad argument fails with a message instead.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn run(dir: &Path, args: &str) -> Output {
    Command::new(env!("CARGO_BIN_EXE_record-search"))
        .current_dir(dir)
        .args(args.split_whitespace())
        .output()
        .expect("the record-search binary runs")
}

fn ok(dir: &Path, args: &str) -> String {
    let out = run(dir, args);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "record-search {args}: {stderr}");
    String::from_utf8(out.stdout).unwrap()
}

/// The number of points in a written file (each line two round-trip decimals in `[0, 1]`).
fn points_in(path: PathBuf) -> usize {
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path:?}: {e}"));
    for line in text.lines() {
        let v: Vec<f64> = line.split(' ').map(|t| t.parse().unwrap()).collect();
        assert!(
            v.len() == 2 && v.iter().all(|c| (0.0..=1.0).contains(c)),
            "{line}"
        );
    }
    text.lines().count()
}

fn scratch_dir(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("record-search-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

#[test]
fn a_basin_hopping_cycle_runs_end_to_end() {
    let dir = scratch_dir("cycle");
    let line = ok(
        &dir,
        "anneal 16 jittered:1 1000 1 a.txt --slack 0.1 --stages=5",
    );
    assert!(line.starts_with("anneal n=16 start=jittered:1 "), "{line}");
    assert_eq!(points_in(dir.join("a.txt")), 16);
    let line = ok(&dir, "bound_anneal 16 file:a.txt 0 1");
    assert!(line.starts_with("start n=16 start=file:a.txt D="), "{line}");
    ok(
        &dir,
        "bound_anneal 16 file:a.txt 300 2 b.txt --slack=0.05 --stages=2 --reset=0 --step0=0.05 \
         --step1=0.05 --aimed=0.95 --worst=0.8 --band=0.01 --threads=1",
    );
    assert_eq!(points_in(dir.join("b.txt")), 16);
    assert_eq!(points_in(dir.join("b.txt.last")), 16);
    let line = ok(
        &dir,
        "minimax 16 file:b.txt.last 10 c.txt --level=0.05 --one_sided=1 --threads=1",
    );
    assert!(line.starts_with("minimax n=16 "), "{line}");
    assert_eq!(points_in(dir.join("c.txt")), 16);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn the_small_n_programs_run() {
    let dir = scratch_dir("small");
    ok(&dir, "population 8 6 3 10 1 p.txt --start halton --bits 20");
    assert_eq!(points_in(dir.join("p.txt")), 8);
    assert_eq!(points_in(dir.join("p.txt.last")), 8);
    ok(&dir, "metropolis 9 grid 200 1 m.txt --t0 0.02");
    assert_eq!(points_in(dir.join("m.txt")), 9);
    ok(&dir, "symmetric 12 c2 100 1 s.txt --stages 2 --jump 0.1");
    assert_eq!(points_in(dir.join("s.txt")), 12);
    // The centre of the 3 x 3 grid is on both midlines.
    let out = ok(&dir, "midline_fan 9 grid f.txt --steps 4 --bits 6");
    assert!(out.contains("midline="), "{out}");
    assert_eq!(points_in(dir.join("f.txt")), 9);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn bad_arguments_fail_with_a_message() {
    let dir = scratch_dir("bad");
    for (args, says) in [
        ("anneal 16 grid 100 1 slack=0.1", "spell it --slack=0.1"),
        ("anneal 15 grid 100 1", "has 16 points, not 15"),
        ("anneal 16 file:missing.txt 100 1", "missing.txt"),
        ("anneal 16 grid 100 1 --aimed 2", "aimed"),
        ("minimax 16 grid 10 --one_sided 2", "neither 0 nor 1"),
        ("symmetric 10 c4 100 1", "multiple of the orbit size"),
    ] {
        let out = run(&dir, args);
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert!(!out.status.success(), "{args} succeeded");
        assert!(stderr.contains(says), "{args}: {stderr}");
    }
    let _ = std::fs::remove_dir_all(&dir);
}
