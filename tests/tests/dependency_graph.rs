//! The product's dependency graph: the Python module links neither clap nor the CLI crate, and
//! neither front end links the research crate or its LP solvers (`cargo tree`, normal
//! dependencies, on the lock file).

use std::process::Command;

/// The packages in `cargo tree -p PACKAGE -e normal`, one name per entry.
fn tree(package: &str) -> Vec<String> {
    let out = Command::new(env!("CARGO"))
        .args([
            "tree",
            "--offline",
            "--locked",
            "-e",
            "normal",
            "--prefix",
            "none",
        ])
        .args(["--format", "{p}", "-p", package])
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("cargo runs");
    assert!(
        out.status.success(),
        "cargo tree -p {package}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8_lossy(&out.stdout)
        .lines()
        .filter_map(|l| l.split_whitespace().next().map(str::to_string))
        .collect()
}

fn assert_without(package: &str, banned: &[&str]) {
    let names = tree(package);
    assert!(names.iter().any(|n| n == package), "{names:?}");
    for b in banned {
        assert!(
            !names.iter().any(|n| n == b),
            "{package} depends on {b}: {names:?}"
        );
    }
}

#[test]
fn the_python_module_links_the_run_layer_and_no_front_end() {
    assert_without(
        "edisc-py",
        &[
            "clap",
            "edisc-cli",
            "record-search",
            "clarabel",
            "microlp",
            "plotters",
            "indicatif",
        ],
    );
    assert!(tree("edisc-py").iter().any(|n| n == "edisc"));
}

#[test]
fn the_library_and_the_cli_do_not_link_the_research_crate() {
    assert_without(
        "edisc",
        &[
            "clap",
            "record-search",
            "clarabel",
            "microlp",
            "plotters",
            "indicatif",
        ],
    );
    assert_without("edisc-cli", &["record-search", "clarabel", "microlp"]);
    // The names are read right: the CLI does link its parser.
    assert!(tree("edisc-cli").iter().any(|n| n == "clap"));
}
