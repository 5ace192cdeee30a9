//! What the end-to-end tests share: running the `edisc` binary with a standard input.

#![allow(dead_code)] // each test crate uses the helpers it needs

use std::io::Write;
use std::process::{Child, Command, Output, Stdio};
use std::time::Duration;

/// Runs `edisc ARGS` with `stdin` on its standard input and `env` set. A command that exits
/// before reading its input (a refused flag) may break the pipe: that is not an error here.
pub fn run(args: &[&str], stdin: &str, env: &[(&str, &str)]) -> Output {
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_edisc"));
    cmd.args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped());
    for (k, v) in env {
        cmd.env(k, v);
    }
    let mut child = cmd.spawn().expect("the binary runs");
    let _ = child.stdin.take().unwrap().write_all(stdin.as_bytes());
    child.wait_with_output().unwrap()
}

/// Runs `edisc ARGS` with `stdin` on its standard input.
pub fn edisc(args: &[&str], stdin: &str) -> Output {
    run(args, stdin, &[])
}

/// Bytes of output as text.
pub fn text(b: &[u8]) -> String {
    String::from_utf8_lossy(b).into_owned()
}

/// Waits `after`, then interrupts `child` as Ctrl-C would (`kill -INT`).
pub fn interrupt(child: &Child, after: Duration) {
    std::thread::sleep(after);
    let killed = Command::new("kill")
        .args(["-INT", &child.id().to_string()])
        .status()
        .unwrap();
    assert!(killed.success());
}
