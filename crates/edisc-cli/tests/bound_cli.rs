//! `edisc edge --engine bound` end to end: the exact value, the certified interval of a run
//! stopped by `--time-limit` or `--gap`, the work counters, and flags refused elsewhere.

mod common;

use common::interrupt;
use num_rational::BigRational;
use std::process::{Command, Output};
use std::time::Duration;

fn edisc(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_edisc"))
        .args(args)
        .output()
        .expect("the binary runs")
}

fn json(out: &Output) -> serde_json::Value {
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).expect("JSON on stdout")
}

fn rational(v: &serde_json::Value) -> BigRational {
    v.as_str().expect("a \"p/q\" string").parse().expect("p/q")
}

/// A point file of `n` jittered points (written by `edisc gen`).
fn points_file(n: usize) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("edisc-bound-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(format!("jittered-{n}.txt"));
    let out = edisc(&["gen", "jittered", "-n", &n.to_string(), "--seed", "3"]);
    assert!(out.status.success());
    // Tests running at once write the same file: each writes its own copy and renames it into
    // place, so no reader sees a file half written.
    let own = path.with_extension(format!("{:?}.tmp", std::thread::current().id()));
    std::fs::write(&own, &out.stdout).unwrap();
    std::fs::rename(&own, &path).unwrap();
    path
}

#[test]
fn bound_equals_the_sweep_and_reports_its_work() {
    let file = points_file(400);
    let f = file.to_str().unwrap();
    let b = json(&edisc(&["edge", f, "--engine", "bound", "--json"]));
    let s = json(&edisc(&["edge", f, "--engine", "sweep", "--json"]));
    assert_eq!(b["value"], s["value"]);
    assert_eq!(b["engine"], "bound");
    assert_eq!(b["exact"], true);
    assert!(b.get("lower").is_none() && b.get("upper").is_none());
    for key in [
        "cells_visited",
        "point_classifications",
        "leaves",
        "leaf_lines",
        "exact_evaluations",
    ] {
        assert!(b["search"][key].as_u64().unwrap() > 0, "{key}: {b}");
    }
    // The certificate verifies through the CLI.
    let cert = file.with_extension("cert.json");
    std::fs::write(&cert, serde_json::to_string(&b).unwrap()).unwrap();
    let v = edisc(&["verify", f, cert.to_str().unwrap()]);
    assert!(v.status.success(), "{}", String::from_utf8_lossy(&v.stderr));
}

#[test]
fn bound_is_the_default_engine_and_the_sweep_its_cross_check() {
    let file = points_file(300);
    let f = file.to_str().unwrap();
    let default = json(&edisc(&["edge", f, "--json"]));
    let sweep = json(&edisc(&["edge", f, "--json", "--engine", "sweep"]));
    assert_eq!(default["engine"], "bound");
    assert_eq!(default["exact"], true);
    assert_eq!(default["value"], sweep["value"]);
    let help = String::from_utf8_lossy(&edisc(&["edge", "--help"]).stdout).into_owned();
    assert!(help.contains("[default: bound]"), "{help}");
}

#[test]
fn an_interrupted_run_gives_an_interval_that_contains_the_exact_value() {
    let file = points_file(3000);
    let f = file.to_str().unwrap();
    let exact = rational(&json(&edisc(&["edge", f, "--engine", "bound", "--json"]))["value"]);
    for limit in [
        &["--time-limit", "0"][..],
        &["--gap", "0.01"][..],
        &["--gap", "0.001", "--time-limit", "0.05"][..],
    ] {
        let mut args = vec!["edge", f, "--engine", "bound", "--json"];
        args.extend_from_slice(limit);
        let r = json(&edisc(&args));
        if r["exact"] == true {
            // The search finished within the limit: then the value is the exact one.
            assert_eq!(rational(&r["value"]), exact, "{limit:?}");
            continue;
        }
        let (lo, up) = (rational(&r["lower"]), rational(&r["upper"]));
        assert_eq!(lo, rational(&r["value"]));
        assert!(
            lo <= exact && exact <= up,
            "{limit:?}: {exact} not in [{lo}, {up}]"
        );
        if limit[0] == "--gap" && limit.len() == 2 {
            let gap: BigRational = "1/100".parse().unwrap();
            // The stop rule compares proven floats: the rational interval is within the gap
            // up to the roundings of the bound (far below 1e-12).
            let slack: BigRational = "1/1000000000000".parse().unwrap();
            assert!(&up - &lo <= gap + slack, "[{lo}, {up}]");
        }
    }
    // The text form says the interval.
    let out = edisc(&["edge", f, "--engine", "bound", "--time-limit", "0"]);
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(text.contains("stopped early: D in ["), "{text}");
}

#[test]
fn bound_only_flags_are_refused_elsewhere_and_checked() {
    let file = points_file(10);
    let f = file.to_str().unwrap();
    for args in [
        &["edge", f, "--engine", "sweep", "--time-limit", "1"][..],
        &["edge", f, "--engine", "bound", "--gap=-1"][..],
        &["edge", f, "--engine", "bound", "--time-limit", "nan"][..],
    ] {
        let out = edisc(args);
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        assert!(out.stdout.is_empty());
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(
            err.contains("--time-limit") || err.contains("--gap"),
            "{args:?}: {err}"
        );
    }
}

#[test]
fn four_shards_as_separate_processes_merge_into_the_single_run() {
    let file = points_file(600);
    let f = file.to_str().unwrap();
    let single = json(&edisc(&["edge", f, "--engine", "bound", "--json"]));
    let children: Vec<_> = (0..4)
        .map(|i| {
            Command::new(env!("CARGO_BIN_EXE_edisc"))
                .args(["edge", f, "--engine", "bound", "--json", "--threads", "1"])
                .arg("--shard")
                .arg(format!("{i}/4"))
                .stdout(std::process::Stdio::piped())
                .spawn()
                .expect("the binary runs")
        })
        .collect();
    let mut paths = vec![];
    for (i, c) in children.into_iter().enumerate() {
        let out = c.wait_with_output().unwrap();
        let v = json(&out);
        assert_eq!(v["shard"]["index"], i);
        let path = file.with_extension(format!("shard{i}.json"));
        std::fs::write(&path, &out.stdout).unwrap();
        paths.push(path);
    }
    let args: Vec<&str> = std::iter::once("merge")
        .chain(paths.iter().map(|p| p.to_str().unwrap()))
        .collect();
    let merged = json(&edisc(&args));
    assert_eq!(merged["value"], single["value"]);
    assert_eq!(merged["certificate"], single["certificate"]);
    assert_eq!(merged["exact"], true);
    assert!(merged.get("shard").is_none());
    let cert = file.with_extension("merged.json");
    std::fs::write(&cert, serde_json::to_string(&merged).unwrap()).unwrap();
    let v = edisc(&["verify", f, cert.to_str().unwrap()]);
    assert!(v.status.success(), "{}", String::from_utf8_lossy(&v.stderr));

    // A missing shard, a repeated one and a shard of another point file are refused.
    let other = points_file(599);
    let o = edisc(&[
        "edge",
        other.to_str().unwrap(),
        "--engine",
        "bound",
        "--json",
        "--shard",
        "3/4",
    ]);
    let other_shard = file.with_extension("other3.json");
    std::fs::write(&other_shard, &o.stdout).unwrap();
    let p = |i: usize| paths[i].to_str().unwrap();
    for (args, message) in [
        (vec!["merge", p(0), p(1), p(2)], "missing shard(s) 3 of 4"),
        (vec!["merge", p(0), p(1), p(2), p(2)], "given twice"),
        (
            vec!["merge", p(0), p(1), p(2), other_shard.to_str().unwrap()],
            "different point files",
        ),
        (vec!["merge", f], "not an `edge --json` result"),
    ] {
        let out = edisc(&args);
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        assert!(out.stdout.is_empty());
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains(message), "{args:?}: {err}");
    }
}

#[test]
fn a_lower_bound_prunes_and_a_wrong_one_is_caught_by_the_merge() {
    let file = points_file(400);
    let f = file.to_str().unwrap();
    let single = json(&edisc(&["edge", f, "--engine", "bound", "--json"]));
    let value = single["value"].as_str().unwrap().to_string();
    // With the exact value as the bound, the shards still find the line.
    let run = |lb: &str, i: usize| {
        let out = edisc(&[
            "edge",
            f,
            "--engine",
            "bound",
            "--json",
            "--lower-bound",
            lb,
            "--shard",
            &format!("{i}/2"),
        ]);
        let path = file.with_extension(format!("lb{i}-{}.json", lb.len()));
        std::fs::write(&path, &out.stdout).unwrap();
        path
    };
    let a = [run(&value, 0), run(&value, 1)];
    let merged = json(&edisc(&[
        "merge",
        a[0].to_str().unwrap(),
        a[1].to_str().unwrap(),
    ]));
    assert_eq!(merged["value"], single["value"]);
    let b = [run("1/2", 0), run("1/2", 1)];
    let out = edisc(&["merge", b[0].to_str().unwrap(), b[1].to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&out.stderr).contains("the bound was above"));
}

/// stderr of a forced progress display with the cursor movements taken out: the lines drawn.
fn drawn(stderr: &[u8]) -> String {
    String::from_utf8_lossy(stderr).replace("\r\x1b[2K", "\n")
}

#[test]
fn the_progress_shows_the_interval_and_the_time_budget_then_clears() {
    // About 3 s of search on one thread: stopped by the limit, drawn a few times before.
    let file = points_file(50_000);
    let out = Command::new(env!("CARGO_BIN_EXE_edisc"))
        .args([
            "edge",
            file.to_str().unwrap(),
            "--engine",
            "bound",
            "--json",
        ])
        .args(["--threads", "1", "--time-limit", "0.6"])
        .env("EDISC_PROGRESS", "always")
        .output()
        .unwrap();
    let r = json(&out);
    let err = String::from_utf8_lossy(&out.stderr);
    let lines = drawn(&out.stderr);
    assert!(lines.contains("bound search: D in ["), "{err:?}");
    assert!(lines.contains("], gap "), "{err:?}");
    assert!(lines.contains("] of 0.6 s"), "the budget bar: {err:?}");
    // The search reported an interval above the starting [0, 1] before it stopped.
    assert!(
        lines
            .lines()
            .any(|l| l.contains("D in [") && !l.contains("D in [0.000e0, 1.000e0]")),
        "{err:?}"
    );
    assert!(err.ends_with("\r\x1b[2K"), "cleared at the end: {err:?}");
    // stdout is the JSON alone.
    assert_eq!(r["engine"], "bound");
}

#[test]
fn ctrl_c_clears_the_bound_progress() {
    let file = points_file(100_000);
    let child = Command::new(env!("CARGO_BIN_EXE_edisc"))
        .args(["edge", file.to_str().unwrap(), "--engine", "bound"])
        .args(["--threads", "1"])
        .env("EDISC_PROGRESS", "always")
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    interrupt(&child, Duration::from_millis(1500));
    let out = child.wait_with_output().unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(130), "{err:?}");
    assert!(err.contains("bound search: D in ["), "drawn: {err:?}");
    assert!(
        err.ends_with("\r\x1b[2Kedisc: interrupted\n"),
        "cleared before the message: {err:?}"
    );
    assert!(out.stdout.is_empty());
}

#[test]
fn a_zero_time_limit_gives_an_interval_that_contains_the_exact_value() {
    let dir = std::env::temp_dir().join(format!("edisc-bound-zero-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let generated = |args: &[&str]| {
        let out = edisc(args);
        assert!(out.status.success());
        String::from_utf8(out.stdout).unwrap()
    };
    let diagonal: String = (0..300)
        .map(|i| format!("{0} {0}\n", f64::from(i) / 299.0))
        .collect();
    let rows: String = (0..400)
        .map(|i| {
            format!(
                "{} {}\n",
                f64::from(i % 100) / 99.0,
                f64::from(i / 100) / 3.0
            )
        })
        .collect();
    let cases = [
        (
            "jittered",
            generated(&["gen", "jittered", "-n", "5000", "--seed", "4"]),
        ),
        ("halton", generated(&["gen", "halton", "-n", "2000"])),
        ("grid", generated(&["gen", "grid", "-n", "900"])),
        // Points on one line (the search gives up for the sweep) and on four rows.
        ("diagonal", diagonal),
        ("rows", rows),
        (
            "duplicates",
            "0.5 0.5\n0.5 0.5\n0.5 0.5\n0.25 0.75\n".to_string(),
        ),
    ];
    for (name, text) in cases {
        let path = dir.join(format!("{name}.txt"));
        std::fs::write(&path, text).unwrap();
        let f = path.to_str().unwrap();
        let exact = rational(&json(&edisc(&["edge", f, "--engine", "sweep", "--json"]))["value"]);
        let out = edisc(&[
            "edge",
            f,
            "--engine",
            "bound",
            "--json",
            "--time-limit",
            "0",
        ]);
        let r = json(&out);
        let lo = rational(&r["value"]);
        let up = if r["exact"] == true {
            assert!(r.get("upper").is_none(), "{name}: {r}");
            lo.clone()
        } else {
            assert_eq!(rational(&r["lower"]), lo, "{name}");
            rational(&r["upper"])
        };
        assert!(
            lo <= exact && exact <= up,
            "{name}: {exact} not in [{lo}, {up}]"
        );
        assert!(up <= BigRational::from_integer(1.into()), "{name}: {up}");
        // The lower end is the value of a real line: its certificate verifies.
        let cert = dir.join(format!("{name}.json"));
        std::fs::write(&cert, &out.stdout).unwrap();
        let v = edisc(&["verify", f, cert.to_str().unwrap()]);
        assert!(
            v.status.success(),
            "{name}: {}",
            String::from_utf8_lossy(&v.stderr)
        );
    }
}

fn write_points(name: &str, text: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("edisc-bound-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    path
}

/// 32 points on one vertical and two off it: the search gives up for the sweep.
fn vertical_run_file() -> std::path::PathBuf {
    let mut text = String::new();
    for i in 0..32u64 {
        let y = (i * 2654435761 % 65536) as f64 / 65536.0;
        text.push_str(&format!("0.0859375 {y}\n"));
    }
    text.push_str("0.11187744140625 0.82513427734375\n0.559356689453125 0.435028076171875\n");
    write_points("vertical-run.txt", &text)
}

#[test]
fn a_stopped_run_after_a_fallback_gives_an_interval_that_holds_d() {
    let file = vertical_run_file();
    let f = file.to_str().unwrap();
    let exact = json(&edisc(&["edge", f, "--engine", "naive", "--json"]));
    let d = rational(&exact["value"]);
    for threads in ["1", "2"] {
        let r = json(&edisc(&[
            "edge",
            f,
            "--time-limit",
            "0",
            "--json",
            "--threads",
            threads,
        ]));
        assert_eq!(r["search"]["sweep_fallback"], true, "{r}");
        if r["exact"] == true {
            assert_eq!(rational(&r["value"]), d);
        } else {
            let (lo, up) = (rational(&r["lower"]), rational(&r["upper"]));
            assert!(lo <= d && d <= up, "{d} not in [{lo}, {up}]");
        }
    }
}

#[test]
fn a_lower_bound_above_d_is_refuted_not_answered_as_exact() {
    let file = write_points(
        "close-pair.txt",
        "0.41460407597137994 0.49175481636980695\n0.4146040759713811 0.4917548163698059\n",
    );
    let f = file.to_str().unwrap();
    let d = rational(&json(&edisc(&["edge", f, "--engine", "naive", "--json"]))["value"]);
    let t = "58188845633969139057380784786845/81129638414606681695789005144064";
    let proof = file.with_extension("proof");
    let out = edisc(&[
        "edge",
        f,
        "--json",
        "--lower-bound",
        t,
        "--proof",
        proof.to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(3));
    let r: serde_json::Value = serde_json::from_slice(&out.stdout).expect("JSON on stdout");
    assert_eq!(r["exact"], false);
    assert_eq!(r["below_lower_bound"], true);
    let (lo, up, t) = (
        rational(&r["lower"]),
        rational(&r["upper"]),
        t.parse::<BigRational>().unwrap(),
    );
    assert!(
        lo <= d && d <= up && up <= t,
        "{d} not in [{lo}, {up}], or above {t}"
    );
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("is above the edge discrepancy") && err.contains("no proof was written"),
        "{err}"
    );
    assert!(!proof.exists(), "a proof was written for a missed bound");
    // The text report says it too, with the same exit code.
    let out = edisc(&["edge", f, "--lower-bound", "3/4", "-q"]);
    assert_eq!(out.status.code(), Some(3));
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(
        text.contains("D >= ") && text.contains("below --lower-bound: D in ["),
        "{text}"
    );
    // At D the run is exact (exit 0), with no mention of the bound.
    let at = json(&edisc(&[
        "edge",
        f,
        "--json",
        "--lower-bound",
        &d.to_string(),
    ]));
    assert_eq!(at["exact"], true);
    assert_eq!(rational(&at["value"]), d);
    assert!(at.get("below_lower_bound").is_none());
}

#[test]
fn a_shard_below_the_bound_exits_zero_and_the_merge_is_exact() {
    let file = points_file(400);
    let f = file.to_str().unwrap();
    let single = json(&edisc(&["edge", f, "--json"]));
    let value = single["value"].as_str().unwrap().to_string();
    let mut paths = Vec::new();
    let mut below = 0;
    for i in 0..4 {
        let out = edisc(&[
            "edge",
            f,
            "--json",
            "--lower-bound",
            &value,
            "--shard",
            &format!("{i}/4"),
        ]);
        let r = json(&out);
        if r["below_lower_bound"] == true {
            below += 1;
            assert_eq!(r["exact"], false);
            assert!(rational(&r["upper"]) <= rational(&single["value"]));
        }
        let path = file.with_extension(format!("shard-lb-{i}.json"));
        std::fs::write(&path, &out.stdout).unwrap();
        paths.push(path);
    }
    assert!(below >= 1, "every shard holds the maximum?");
    let args: Vec<&str> = std::iter::once("merge")
        .chain(paths.iter().map(|p| p.to_str().unwrap()))
        .collect();
    let merged = json(&edisc(&args));
    assert_eq!(merged["exact"], true);
    assert_eq!(merged["value"], single["value"]);
    assert_eq!(merged["certificate"], single["certificate"]);
}

/// The files of `edge --shard i/k --json` of `f` for every `i`, with `extra` arguments.
fn shard_files(f: &str, k: usize, extra: &[&str], tag: &str) -> Vec<std::path::PathBuf> {
    let mut paths = Vec::new();
    for i in 0..k {
        let shard = format!("{i}/{k}");
        let mut args = vec!["edge", f, "--json", "--shard", &shard];
        args.extend_from_slice(extra);
        let out = edisc(&args);
        json(&out);
        let path = std::path::PathBuf::from(format!("{f}.{tag}-{i}-of-{k}.json"));
        std::fs::write(&path, &out.stdout).unwrap();
        paths.push(path);
    }
    paths
}

/// Merges `edge --shard i/k --json` of `f` for every `i`, with `extra` arguments.
fn merged_shards(f: &str, k: usize, extra: &[&str], tag: &str) -> serde_json::Value {
    let paths = shard_files(f, k, extra, tag);
    let args: Vec<&str> = std::iter::once("merge")
        .chain(paths.iter().map(|p| p.to_str().unwrap()))
        .collect();
    json(&edisc(&args))
}

#[test]
fn on_inputs_that_give_up_every_shard_split_merges_into_the_single_runs_certificate() {
    // Points on the two midlines, and points on one vertical: the search gives up for the
    // sweep in the single run or in some shards.
    let mut midlines = String::new();
    for k in 0..40u32 {
        let t = f64::from(k * 13 % 40) / 39.0;
        midlines.push_str(&format!("0.5 {t}\n{t} 0.5\n"));
    }
    let files = [write_points("midlines.txt", &midlines), vertical_run_file()];
    for file in &files {
        let f = file.to_str().unwrap();
        let single = json(&edisc(&["edge", f, "--json"]));
        let sweep = json(&edisc(&["edge", f, "--json", "--engine", "sweep"]));
        assert_eq!(single["certificate"], sweep["certificate"], "{f}");
        for k in [2, 4, 8] {
            let merged = merged_shards(f, k, &["--threads", "1"], "split");
            assert_eq!(merged["exact"], true, "{f}, {k} shards");
            assert_eq!(merged["value"], single["value"], "{f}, {k} shards");
            assert_eq!(
                merged["certificate"], single["certificate"],
                "{f}, {k} shards"
            );
        }
        // Shards that disagree on giving up (from other versions) are refused.
        if file == &files[1] {
            let one = shard_files(f, 2, &[], "mixed");
            let mut v: serde_json::Value =
                serde_json::from_str(&std::fs::read_to_string(&one[1]).unwrap()).unwrap();
            assert_eq!(
                v["search"]["sweep_fallback"], true,
                "the vertical run gives up"
            );
            v["search"]["sweep_fallback"] = false.into();
            std::fs::write(&one[1], v.to_string()).unwrap();
            let args = ["merge", one[0].to_str().unwrap(), one[1].to_str().unwrap()];
            let out = edisc(&args);
            assert_eq!(out.status.code(), Some(2));
            assert!(String::from_utf8_lossy(&out.stderr).contains("gave up for the sweep but"));
        }
        // With the exact value as every shard's lower bound, too.
        let value = single["value"].as_str().unwrap().to_string();
        let merged = merged_shards(f, 4, &["--lower-bound", &value], "lb");
        assert_eq!(merged["certificate"], single["certificate"], "{f}, bound");
    }
}

/// `EDISC_SIMD` chooses the classification kernel: the JSON names the one that ran, every
/// kernel gives the same value, certificate and counters, and a name that is no kernel is
/// refused with a message naming the variable, before any work.
#[test]
fn the_classification_kernel_is_chosen_by_edisc_simd_and_changes_nothing_else() {
    let file = points_file(500);
    let f = file.to_str().unwrap();
    let run = |simd: &str| {
        let out = common::run(
            &["edge", f, "--json", "--threads", "1"],
            "",
            &[("EDISC_SIMD", simd)],
        );
        json(&out)
    };
    let scalar = run("scalar");
    assert_eq!(scalar["search"]["kernel"], "scalar");
    let auto = run("auto");
    let kernel = auto["search"]["kernel"]
        .as_str()
        .expect("a kernel name")
        .to_string();
    assert!(["scalar", "avx2"].contains(&kernel.as_str()), "{kernel}");
    for key in ["value", "certificate", "points_hash"] {
        assert_eq!(auto[key], scalar[key], "{key}");
    }
    let strip = |v: &serde_json::Value| {
        let mut s = v["search"].clone();
        s.as_object_mut().unwrap().remove("kernel");
        s
    };
    assert_eq!(strip(&auto), strip(&scalar));
    let bad = common::run(&["edge", f], "", &[("EDISC_SIMD", "sse9")]);
    assert!(!bad.status.success());
    let err = String::from_utf8_lossy(&bad.stderr);
    assert!(
        err.contains("EDISC_SIMD") && err.contains("auto, scalar or avx2"),
        "{err}"
    );
    assert!(bad.stdout.is_empty());
}
