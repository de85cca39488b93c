//! The `sheepdog` command line: output schemas, the `step` cross-check contract, and clean errors.
#![cfg(not(target_arch = "wasm32"))]

use std::io::Write;
use std::process::{Command, Output, Stdio};

use serde_json::Value;

fn sheepdog(args: &[&str], stdin: Option<&str>) -> Output {
    let mut child = Command::new(env!("CARGO_BIN_EXE_sheepdog"))
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut pipe = child.stdin.take().unwrap();
    pipe.write_all(stdin.unwrap_or("").as_bytes()).unwrap();
    drop(pipe);
    child.wait_with_output().unwrap()
}

fn json_of(out: &Output) -> Value {
    assert!(
        out.status.success(),
        "stderr: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).unwrap()
}

fn assert_clean_error(out: &Output, needle: &str) {
    assert_eq!(
        out.status.code(),
        Some(2),
        "stdout: {}",
        String::from_utf8_lossy(&out.stdout)
    );
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains(needle),
        "stderr {err:?} should mention {needle:?}"
    );
    assert!(!err.contains("panicked"), "no panic trace: {err}");
}

#[test]
fn simulate_json_has_the_documented_fields() {
    let v = json_of(&sheepdog(
        &[
            "simulate", "--method", "fat", "--n", "10", "--rho", "0.001", "--seed", "6", "--json",
        ],
        None,
    ));
    assert_eq!(v["success"], true);
    assert_eq!(v["steps"], 115);
    assert!(v["distance"].as_f64().unwrap() > 0.0);
    let v = json_of(&sheepdog(
        &[
            "simulate",
            "--method",
            "proposed",
            "--operator",
            "reverse",
            "--seed",
            "1",
            "--json",
        ],
        None,
    ));
    assert_eq!(v["method"], "proposed");
    assert_eq!(v["operator"], "reverse");
    assert_eq!(v["planned_order"].as_array().unwrap().len(), 20);
    assert_eq!(v["joins"].as_array().unwrap().len(), 20);
    assert!(v["route_cost"].as_f64().unwrap() < v["initial_route_cost"].as_f64().unwrap());
}

#[test]
fn simulate_writes_a_trace() {
    let dir = std::env::temp_dir().join(format!("sheepdog-trace-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let csv = dir.join("t.csv");
    let out = sheepdog(
        &[
            "simulate",
            "--n",
            "10",
            "--rho",
            "0.001",
            "--seed",
            "6",
            "--trace",
            csv.to_str().unwrap(),
        ],
        None,
    );
    assert!(out.status.success());
    let text = std::fs::read_to_string(&csv).unwrap();
    let mut lines = text.lines();
    assert_eq!(lines.next(), Some("k,agent,x,y,phase"));
    // k = 0 ..= 115, one dog row and 10 sheep rows each.
    assert_eq!(text.lines().count(), 1 + 116 * 11);
    let json = dir.join("t.json");
    let out = sheepdog(
        &[
            "simulate",
            "--n",
            "10",
            "--rho",
            "0.001",
            "--seed",
            "6",
            "--trace",
            json.to_str().unwrap(),
        ],
        None,
    );
    assert!(out.status.success());
    let v: Value = serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    assert_eq!(v["dog"].as_array().unwrap().len(), 116);
    let _ = std::fs::remove_dir_all(dir);
}

#[test]
fn placement_prints_the_settled_flock() {
    let v = json_of(&sheepdog(
        &["placement", "--n", "15", "--rho", "0.001", "--seed", "3"],
        None,
    ));
    assert_eq!(v["sheep"].as_array().unwrap().len(), 15);
    assert_eq!(v["dog"], serde_json::json!([-30.0, 50.0]));
    assert!(
        (v["initial_radius"].as_f64().unwrap() - (15.0 / (std::f64::consts::PI * 0.001)).sqrt())
            .abs()
            < 1e-12
    );
}

#[test]
fn step_is_one_synchronous_fat_step() {
    // One sheep 10 below the dog, no neighbours: it flees 500/10² = 5; the dog runs FAT on the state at k.
    let v = json_of(&sheepdog(
        &["step"],
        Some(r#"{"sheep": [[-30, 40]], "dog": [-30, 50]}"#),
    ));
    assert_eq!(v["sheep"], serde_json::json!([[-30.0, 35.0]]));
    assert_eq!(v["velocity"], serde_json::json!([[0.0, -5.0]]));
    let u = (-30.0f64 / 3400f64.sqrt(), 50.0 / 3400f64.sqrt());
    let dog = v["dog"].as_array().unwrap();
    assert!((dog[0].as_f64().unwrap() - (-30.0 + 4.5 * u.0)).abs() < 1e-12);
    assert!((dog[1].as_f64().unwrap() - (50.0 + 4.5 * u.1)).abs() < 1e-12);
    // Overrides and previous velocities are honoured; numbers round-trip at full precision.
    let input = r#"{"sheep": [[0, 0], [3, 4]], "prev_velocity": [[1, 0], [0, 1]], "dog": [100, 100],
                   "params": {"k_flight": 0, "K_d1": 1, "model": {"alignment": "raw"}}}"#;
    let v = json_of(&sheepdog(&["step"], Some(input)));
    let vel = v["velocity"][0].as_array().unwrap();
    // sheep 0: -100*(3,4)/125 + 0.5*(0,1) + 2*(0.6,0.8) = (-2.4+1.2, -3.2+0.5+1.6)
    assert!((vel[0].as_f64().unwrap() - (-1.2)).abs() < 1e-12);
    assert!((vel[1].as_f64().unwrap() - (-1.1)).abs() < 1e-12);
}

#[test]
fn compare_rows_share_one_flock() {
    let v = json_of(&sheepdog(
        &[
            "compare",
            "--n",
            "12",
            "--rho",
            "0.001",
            "--seed",
            "2",
            "--operators",
            "reverse,exact",
            "--json",
        ],
        None,
    ));
    let rows = v.as_array().unwrap();
    assert_eq!(rows.len(), 3);
    assert_eq!(rows[0]["method"], "fat");
    assert!(rows[0]["route_cost"].is_null());
    for key in [
        "method",
        "operator",
        "success",
        "steps",
        "distance",
        "route_cost",
    ] {
        assert!(rows[1].get(key).is_some(), "{key}");
    }
    // The exact optimum is never worse than RLS on the same flock.
    assert!(
        rows[2]["route_cost"].as_f64().unwrap() <= rows[1]["route_cost"].as_f64().unwrap() + 1e-9
    );
}

#[test]
fn bad_input_is_one_line_and_exit_2() {
    assert_clean_error(&sheepdog(&["simulate", "--n", "0"], None), "n");
    assert_clean_error(&sheepdog(&["simulate", "--rho", "-1"], None), "density");
    assert_clean_error(&sheepdog(&["simulate", "--rho", "abc"], None), "rho");
    assert_clean_error(
        &sheepdog(
            &["simulate", "--method", "proposed", "--operator", "nope"],
            None,
        ),
        "solver",
    );
    assert_clean_error(
        &sheepdog(
            &[
                "simulate",
                "--method",
                "proposed",
                "--operator",
                "exact",
                "--n",
                "40",
            ],
            None,
        ),
        "Held–Karp",
    );
    assert_clean_error(
        &sheepdog(&["simulate", "--step-cap", "-3"], None),
        "step_cap",
    );
    assert_clean_error(&sheepdog(&["step"], Some("not json")), "invalid JSON");
    assert_clean_error(
        &sheepdog(&["step"], Some(r#"{"sheep": [], "dog": [0, 0]}"#)),
        "empty",
    );
    assert_clean_error(
        &sheepdog(
            &["step"],
            Some(r#"{"sheep": [[0, 0]], "dog": [0, 0], "params": {"K_s9": 1}}"#),
        ),
        "K_s9",
    );
    assert_clean_error(
        &sheepdog(
            &["step"],
            Some(r#"{"sheep": [[0, 0]], "prev_velocity": [], "dog": [0, 0]}"#),
        ),
        "velocities",
    );
    assert_clean_error(
        &sheepdog(&["step", "/nonexistent/state.json"], None),
        "cannot read",
    );
    assert_clean_error(&sheepdog(&["frobnicate"], None), "frobnicate");
    let out = sheepdog(&["simulate", "--n", "0"], None);
    assert_eq!(
        String::from_utf8_lossy(&out.stderr).trim().lines().count(),
        1
    );
}
