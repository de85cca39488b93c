//! Bad flags, choices, help text and malformed input: one clean line and the right exit code.

use super::*;

#[test]
fn bad_flags_are_one_line_and_exit_2() {
    let dir = TempDir::new("bad-flags");
    let out = dir.path("runs.csv");
    let bad_json = dir.file("bad.json", b"{\"n\": ");
    let unknown_field = dir.file("unknown.json", br#"{"K_s9": 1}"#);
    let missing = dir.path("missing.json");
    for (args, needle) in [
        (&["simulate", "--n", "0"][..], "invalid n = 0"),
        (&["simulate", "--n", "-1"], "'--n <N>'"),
        (&["simulate", "--n", "2.5"], "'--n <N>'"),
        (&["simulate", "--rho", "-1"], "invalid density = -1"),
        (&["simulate", "--rho", "abc"], "'--rho <RHO>'"),
        (&["simulate", "--rho", "nan"], "invalid density = NaN"),
        (&["simulate", "--rho", "inf"], "invalid density = inf"),
        (
            &["simulate", "--seed", "18446744073709551616"],
            "'--seed <SEED>'",
        ),
        (&["simulate", "--seed", "-1"], "'--seed <SEED>'"),
        (&["simulate", "--max-steps", "0"], "invalid max_steps = 0"),
        (&["simulate", "--step-cap", "0"], "invalid step_cap = 0"),
        (&["simulate", "--step-cap", "nan"], "invalid step_cap = NaN"),
        (&["simulate", "--step-cap", "-3"], "invalid step_cap = -3"),
        (
            &["simulate", "--step-cap", "wide"],
            "'--step-cap <LEN|none>'",
        ),
        (
            &["simulate", "--settle-with-dog", "maybe"],
            "'--settle-with-dog <BOOL>'",
        ),
        (
            &["simulate", "--distance-floor", "0"],
            "invalid distance_floor = 0",
        ),
        (
            &["simulate", "--distance-floor", "-3"],
            "invalid distance_floor = -3",
        ),
        (
            &["simulate", "--distance-floor", "nan"],
            "invalid distance_floor = NaN",
        ),
        (
            &["compare", "--distance-floor", "inf"],
            "invalid distance_floor = inf",
        ),
        (
            &["simulate", "--distance-floor", "near"],
            "'--distance-floor <D|none>'",
        ),
        (
            &["simulate", "--alignment-sign", "0"],
            "invalid alignment_sign = 0",
        ),
        (
            &["simulate", "--alignment-sign", "-2"],
            "invalid alignment_sign = -2",
        ),
        (
            &["compare", "--alignment-sign", "nan"],
            "invalid alignment_sign = NaN",
        ),
        (
            &["simulate", "--alignment-sign", "minus"],
            "'--alignment-sign <1|-1>'",
        ),
        (
            &["simulate", "--flight-range", "0"],
            "invalid flight_range = 0",
        ),
        (
            &["sweep", "--out", &out, "--distance-floor", "0"],
            "invalid distance_floor = 0",
        ),
        (
            &["sweep", "--out", &out, "--alignment-sign", "0.5"],
            "invalid alignment_sign = 0.5",
        ),
        (
            &["sweep", "--out", &out, "--flight-range", "-20"],
            "invalid flight_range = -20",
        ),
        (&["simulate", "--params", &missing], "cannot read"),
        (&["simulate", "--params", &bad_json], "invalid JSON"),
        (&["simulate", "--params", &unknown_field], "K_s9"),
        (
            &["simulate", "--iterations", "100000001"],
            "'--iterations <ITERATIONS>'",
        ),
        (
            &[
                "simulate",
                "--method",
                "proposed",
                "--operator",
                "exact",
                "--n",
                "40",
            ],
            "Held–Karp",
        ),
        (&["placement", "--n", "20001"], "invalid n = 20001"),
        (
            &["route", "--iterations", "100000001"],
            "'--iterations <ITERATIONS>'",
        ),
        (
            &["route", "--restarts", "10000001"],
            "'--restarts <RESTARTS>'",
        ),
        (
            &["route", "--from-placement", "--n", "20001"],
            "invalid n = 20001",
        ),
        (
            &["compare", "--iterations", "5000000000"],
            "'--iterations <ITERATIONS>'",
        ),
        (
            &["sweep", "--out", &out, "--shard", "0/3"],
            "invalid shard \"0/3\"",
        ),
        (
            &["sweep", "--out", &out, "--shard", "4/3"],
            "invalid shard \"4/3\"",
        ),
        (&["sweep", "--out", &out, "--trials", "0"], "trials"),
        (&["sweep", "--out", &out, "--n", "0"], "invalid n = 0"),
        (
            &["sweep", "--out", &out, "--rho", "nan"],
            "invalid density = NaN",
        ),
        (
            &["sweep", "--out", &out, "--iterations", "100000001"],
            "'--iterations <ITERATIONS>'",
        ),
        (
            &["sweep", "--out", &dir.path("no/such/dir/runs.csv")],
            "cannot",
        ),
        (
            &["figures", "--out", &dir.path("figures"), "--rho", "nan"],
            "invalid density = NaN",
        ),
        (
            &["figures", "--out", &dir.path("figures"), "--rho", "-1"],
            "invalid density = -1",
        ),
        (&["frobnicate"], "frobnicate"),
    ] {
        assert_clean_error(&sheepdog(args, ""), needle);
    }
    assert!(!std::path::Path::new(&out).exists(), "no sweep ran");
}

#[test]
fn bad_choices_get_the_core_message() {
    use sheepdog::choice::parse;
    use sheepdog::guidance::{MethodKind, NearestScope, SwitchRule};
    use sheepdog::params::{Alignment, ModelPreset};
    use sheepdog::route::{Operator, Solver, SolverKind};

    fn message<T: sheepdog::Choice + std::fmt::Debug>() -> String {
        parse::<T>("nope").unwrap_err().to_string()
    }
    let dir = TempDir::new("bad-choices");
    let runs = dir.path("runs.csv");
    let report = dir.path("report");
    for (args, needle) in [
        (
            &["simulate", "--model", "nope"][..],
            message::<ModelPreset>(),
        ),
        (&["simulate", "--alignment", "nope"], message::<Alignment>()),
        (&["simulate", "--method", "nope"], message::<MethodKind>()),
        (&["simulate", "--operator", "nope"], message::<Solver>()),
        (&["simulate", "--switch", "nope"], message::<SwitchRule>()),
        (
            &["simulate", "--nearest", "nope"],
            message::<NearestScope>(),
        ),
        (&["placement", "--model", "nope"], message::<ModelPreset>()),
        (&["route", "--operator", "nope"], message::<Operator>()),
        (&["route", "--solver", "nope"], message::<SolverKind>()),
        (
            &["compare", "--operators", "reverse,nope"],
            message::<Solver>(),
        ),
        (
            &["sweep", "--out", &runs, "--model", "nope"],
            message::<ModelPreset>(),
        ),
        (
            &["sweep", "--out", &runs, "--switch", "nope"],
            message::<SwitchRule>(),
        ),
        (
            &["figures", "--out", &report, "--nearest", "nope"],
            message::<NearestScope>(),
        ),
        (
            &["report", "--out", &report, &runs, "--model", "nope"],
            message::<ModelPreset>(),
        ),
        (
            &["report", "--out", &report, &runs, "--switch", "nope"],
            message::<SwitchRule>(),
        ),
        (
            &["report", "--out", &report, &runs, "--nearest", "nope"],
            message::<NearestScope>(),
        ),
    ] {
        assert_clean_error(&sheepdog(args, ""), &needle);
    }
}

#[test]
fn help_lists_every_choice_with_its_meaning() {
    use sheepdog::guidance::{MethodKind, NearestScope, SwitchRule};
    use sheepdog::params::{Alignment, ModelPreset};
    use sheepdog::route::{Operator, Solver, SolverKind};
    use sheepdog::Choice;

    fn names<T: Choice>() -> Vec<&'static str> {
        T::names().collect()
    }
    let model = [names::<ModelPreset>(), names::<Alignment>()].concat();
    let proposed = [names::<SwitchRule>(), names::<NearestScope>()].concat();
    for (command, choices) in [
        (
            "simulate",
            [
                &model[..],
                &proposed,
                &names::<MethodKind>(),
                &names::<Solver>(),
            ]
            .concat(),
        ),
        ("placement", model.clone()),
        (
            "route",
            [&model[..], &names::<SolverKind>(), &names::<Operator>()].concat(),
        ),
        (
            "compare",
            [&model[..], &proposed, &names::<Solver>()].concat(),
        ),
        ("sweep", [&names::<ModelPreset>()[..], &proposed].concat()),
        ("report", [&names::<ModelPreset>()[..], &proposed].concat()),
        ("figures", [&names::<ModelPreset>()[..], &proposed].concat()),
    ] {
        let out = sheepdog(&[command, "--help"], "");
        assert!(out.status.success());
        let help = String::from_utf8(out.stdout).unwrap();
        for name in choices {
            // clap's long help lists each possible value with its one-line help: "- name: help".
            assert!(
                help.lines()
                    .any(|l| l.trim_start().starts_with(&format!("- {name}: "))),
                "{command} --help explains {name}:\n{help}"
            );
        }
    }
}

#[test]
fn route_plans_and_rejects_bad_input() {
    const DOG: DVec2 = DVec2::new(-30.0, 50.0);
    let route = |args: &[&str], stdin: &str| sheepdog(&[&["route"], args].concat(), stdin);
    let doc = r#"{"start": [-30, 50], "goal": [0, 0], "sheep": [[10, 10], [20, -5], [-15, 30], [40, 40], [0, 5]]}"#;
    let v = json_of(&route(&["--solver", "exact"], doc));
    let order: Vec<usize> = serde_json::from_value(v["order"].clone()).unwrap();
    let sheep = [
        [10.0, 10.0],
        [20.0, -5.0],
        [-15.0, 30.0],
        [40.0, 40.0],
        [0.0, 5.0],
    ]
    .map(|[x, y]| DVec2::new(x, y));
    let p = RouteProblem::new(DOG, &sheep, DVec2::ZERO).unwrap();
    assert_eq!(v["cost"].as_f64().unwrap(), p.cost(&order));
    assert_eq!(v["cost"].as_f64().unwrap(), held_karp(&p).unwrap().1);

    for args in [
        ["--solver", "rls"],
        ["--operator", "jump"],
        ["--solver", "two-opt"],
    ] {
        let v = json_of(&route(&args, doc));
        assert!(v["cost"].as_f64().unwrap() <= v["initial_cost"].as_f64().unwrap());
    }

    // A generated, settled flock, with the per-iteration trace.
    let dir = TempDir::new("route-trace");
    let trace = dir.path("trace.csv");
    let v = json_of(&route(
        &[
            "--from-placement",
            "--n",
            "12",
            "--seed",
            "3",
            "--iterations",
            "500",
            "--trace",
            &trace,
        ],
        "",
    ));
    let sheep: Vec<DVec2> = serde_json::from_value(v["sheep"].clone()).unwrap();
    assert_eq!(sheep.len(), 12);
    let p = RouteProblem::new(DOG, &sheep, DVec2::ZERO).unwrap();
    let order: Vec<usize> = serde_json::from_value(v["order"].clone()).unwrap();
    assert_eq!(v["cost"].as_f64().unwrap(), p.cost(&order));
    let csv = std::fs::read_to_string(&trace).unwrap();
    let rows: Vec<&str> = csv.lines().collect();
    assert_eq!(rows.len(), 502);
    assert_eq!(rows[0], "iteration,cost");
    assert_eq!(
        rows[1].split(',').nth(1).unwrap().parse::<f64>().unwrap(),
        v["initial_cost"].as_f64().unwrap()
    );
    // The trace is the running W of the O(1) deltas; "cost" is a full recomputation: equal to rounding.
    let last: f64 = rows[501].strip_prefix("500,").unwrap().parse().unwrap();
    assert!((last - v["cost"].as_f64().unwrap()).abs() <= 1e-9 * last);

    let too_many = format!(
        r#"{{"start": [0, 0], "goal": [0, 0], "sheep": {:?}}}"#,
        [[1.0, 2.0]; 21]
    );
    for (args, input, needle) in [
        (
            &[][..],
            r#"{"start": [0, 0], "goal": [0, 0], "sheep": []}"#,
            "invalid n = 0",
        ),
        (
            &[][..],
            r#"{"start": [0, 0], "sheep": [[1, 1]]}"#,
            "missing field `goal`",
        ),
        (
            &[][..],
            r#"{"start": [0, 0], "goal": [0], "sheep": [[1, 1]]}"#,
            "invalid JSON",
        ),
        (
            &[][..],
            r#"{"start": [0, 0], "goal": [0, 0], "sheep": [[1e999, 1]]}"#,
            "invalid JSON",
        ),
        (&[][..], "not json", "invalid JSON"),
        (&["--operator", "swap"][..], doc, "invalid operator = swap"),
        (&["--solver", "exact"][..], &too_many, "Held–Karp"),
    ] {
        assert_clean_error(&route(args, input), needle);
    }
}

#[test]
fn step_rejects_malformed_states() {
    for (input, needle) in [
        ("not json", "invalid JSON"),
        ("", "invalid JSON"),
        (r#"{"sheep": [], "dog": [0, 0]}"#, "empty"),
        (r#"{"sheep": [[0, 0]]}"#, "missing field `dog`"),
        (r#"{"sheep": [[0]], "dog": [0, 0]}"#, "invalid JSON"),
        (r#"{"sheep": [[0, 0]], "dog": [0, 0, 0]}"#, "invalid JSON"),
        (r#"{"sheep": [[0, "1"]], "dog": [0, 0]}"#, "invalid JSON"),
        (r#"{"sheep": [[1e999, 0]], "dog": [0, 0]}"#, "invalid JSON"),
        (r#"{"sheep": [[1e300, 0]], "dog": [0, 0]}"#, "invalid"),
        (
            r#"{"sheep": [[0, 0]], "dog": [0, 0], "wind": 3}"#,
            "unknown field `wind`",
        ),
        (
            r#"{"sheep": [[0, 0]], "dog": [0, 0], "params": {"K_s9": 1}}"#,
            "K_s9",
        ),
        (
            r#"{"sheep": [[0, 0]], "dog": [0, 0], "params": {"r_s": -1}}"#,
            "invalid",
        ),
        (
            r#"{"sheep": [[0, 0]], "prev_velocity": [], "dog": [0, 0]}"#,
            "velocities",
        ),
        (
            r#"{"sheep": [[0, 0]], "dog": [0, 0], "origin": {"seed": 1, "radius": 3}}"#,
            "unknown field `radius`",
        ),
        (
            r#"{"sheep": [[0, 0]], "dog": [0, 0], "origin": {"seed": -1, "initial_radius": 3}}"#,
            "invalid JSON",
        ),
    ] {
        assert_clean_error(&sheepdog(&["step"], input), needle);
        assert_clean_error(&sheepdog(&["step", "--terms"], input), needle);
    }
    assert_clean_error(
        &sheepdog(&["step", "/nonexistent/state.json"], ""),
        "cannot read",
    );
}

#[test]
fn report_rejects_what_is_not_a_runs_csv() {
    let dir = TempDir::new("report");
    let out = dir.path("report");
    let text = dir.file("notes.txt", b"a,b\n1,2\n");
    let binary = dir.file("binary.csv", &[0xff, 0xfe, 0x00, 0x01, b'\n', 0x80]);
    let empty = dir.file("empty.csv", b"");
    let old_header = "model,switch,nearest,max_steps,iterations,base_seed,n,rho,method,trial,seed,success,k_end,distance,route_cost,initial_route_cost\n";
    let header = sheepdog::experiment::record::header_line();
    let short_row = dir.file(
        "short.csv",
        format!("{header}paper,all-joined\n").as_bytes(),
    );
    let old = dir.file(
        "old.csv",
        format!("{old_header}paper,all-joined,gathered,10000,10000,1,10,0.001,fat,0,11,true,300,100,,\n")
            .as_bytes(),
    );
    for (input, needle) in [
        (dir.path("missing.csv"), "cannot read"),
        (text, "not a runs CSV"),
        (binary, "binary.csv"),
        (short_row, "short.csv:2: 2 fields, expected 26"),
        (empty, "no rows"),
        (
            old,
            "old.csv:1: a runs CSV without the producer columns version and config_hash",
        ),
    ] {
        assert_clean_error(&sheepdog(&["report", "--out", &out, &input], ""), needle);
    }
}
