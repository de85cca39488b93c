//! Running the `sheepdog` binary from a test: with a given stdin, or with a reader that closes stdout early.
//! Included by the integration tests that spawn the CLI (`#[path = "common/cli.rs"] mod cli;`).

#![allow(dead_code)]

use std::io::{Read, Write};
use std::process::{Child, Command, Output, Stdio};

fn spawn(args: &[&str], stdin: &str) -> Child {
    let mut child = Command::new(env!("CARGO_BIN_EXE_sheepdog"))
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("the sheepdog binary starts");
    // The child may exit (bad flags) before reading its input, closing the pipe: not an error here.
    let _ = child
        .stdin
        .take()
        .expect("stdin is piped")
        .write_all(stdin.as_bytes());
    child
}

/// Runs `sheepdog ARGS` with `stdin` as its input; waits for it and returns its output.
pub fn sheepdog(args: &[&str], stdin: &str) -> Output {
    spawn(args, stdin)
        .wait_with_output()
        .expect("the sheepdog binary runs")
}

/// Runs `sheepdog ARGS` as `sheepdog ARGS | head -c BYTES` would: reads the first `bytes` bytes of its
/// stdout (none: the reader closes at once), closes the pipe, and returns how the process ended (stdout empty).
pub fn sheepdog_head(args: &[&str], stdin: &str, bytes: usize) -> Output {
    let mut child = spawn(args, stdin);
    let mut stdout = child.stdout.take().expect("stdout is piped");
    let mut head = vec![0; bytes];
    stdout
        .read_exact(&mut head)
        .unwrap_or_else(|e| panic!("sheepdog {args:?} prints at least {bytes} bytes: {e}"));
    drop(stdout);
    child.wait_with_output().expect("the sheepdog binary runs")
}

/// The stdout of a successful run, parsed as JSON.
pub fn json_of(out: &Output) -> serde_json::Value {
    assert!(
        out.status.success(),
        "stderr: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).expect("stdout is one JSON document")
}

/// Asserts a clean failure: exit code 2, nothing on stdout, and exactly one line on stderr mentioning `needle`
/// (no panic trace).
pub fn assert_clean_error(out: &Output, needle: &str) {
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(
        out.status.code(),
        Some(2),
        "stdout: {}, stderr: {err}",
        String::from_utf8_lossy(&out.stdout)
    );
    assert!(
        err.contains(needle),
        "stderr {err:?} should mention {needle:?}"
    );
    assert!(!err.contains("panicked"), "no panic trace: {err}");
    assert_eq!(err.trim_end().lines().count(), 1, "one line: {err}");
    assert!(out.stdout.is_empty(), "nothing on stdout");
}
