//! `sheepdog simulate`, `placement`, `step` and `compare`: output schemas and the `step` cross-check contract.

use super::*;

#[test]
fn simulate_json_has_the_documented_fields() {
    let v = json_of(&sheepdog(
        &[
            "simulate", "--method", "fat", "--n", "10", "--rho", "0.001", "--seed", "6", "--json",
        ],
        "",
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
        "",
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
        "",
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
        "",
    );
    assert!(out.status.success());
    let v: Value = serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    assert_eq!(v["dog"].as_array().unwrap().len(), 116);
    let _ = std::fs::remove_dir_all(dir);
}

#[test]
fn placement_prints_the_settled_flock_as_step_input() {
    let v = json_of(&sheepdog(
        &["placement", "--n", "2000", "--rho", "0.001", "--seed", "3"],
        "",
    ));
    assert_eq!(
        keys(&v),
        ["dog", "origin", "params", "prev_velocity", "sheep"]
    );
    assert_eq!(keys(&v["origin"]), ["initial_radius", "seed"]);
    assert_eq!(v["origin"]["seed"], 3);
    assert_eq!(v["dog"], serde_json::json!([-30.0, 50.0]));
    let params: Params = serde_json::from_value(v["params"].clone()).unwrap();
    assert_eq!(params, Params::with_flock(2000, 0.001));
    assert_eq!(
        v["origin"]["initial_radius"].as_f64().unwrap(),
        params.initial_radius()
    );
    // Every number exactly: x_i[0] and v_i[−1] of the core's placement, bit for bit.
    let flock = sheepdog::sim::place(&params, 3).unwrap();
    assert_eq!(bits(&vec2s(&v["sheep"])), bits(&flock.positions));
    assert_eq!(bits(&vec2s(&v["prev_velocity"])), bits(&flock.velocities));
}

#[test]
fn step_reads_every_number_exactly() {
    // With every sheep gain 0 the sheep stay put, so `step` prints back exactly the positions it read: here the
    // core's settled flock, printed by serde_json (shortest round-trip form).
    let params = Params::with_flock(2000, 0.001);
    let flock = sheepdog::sim::place(&params, 5).unwrap();
    let state = serde_json::json!({
        "sheep": flock.positions,
        "prev_velocity": flock.velocities,
        "dog": params.dog_start,
        "params": {"K_s1": 0, "K_s2": 0, "K_s3": 0, "K_s4": 0},
    });
    let out = json_of(&sheepdog(&["step"], &state.to_string()));
    assert_eq!(bits(&vec2s(&out["sheep"])), bits(&flock.positions));
}

#[test]
fn placement_into_step_terms_is_the_core_at_k0() {
    // `sheepdog placement --n 20 --rho 0.0012 --seed 7 | sheepdog step --terms` shows what the page's inspector
    // shows at k = 0 of a FAT run of seed 7: the core's StepTerms of that world, number for number.
    let placement = sheepdog(
        &["placement", "--n", "20", "--rho", "0.0012", "--seed", "7"],
        "",
    );
    assert!(placement.status.success());
    let out = json_of(&sheepdog(
        &["step", "--terms"],
        std::str::from_utf8(&placement.stdout).unwrap(),
    ));
    assert_eq!(keys(&out), ["dog", "sheep", "terms", "velocity"]);
    let t = &out["terms"];
    assert_eq!(
        keys(t),
        [
            "alignment",
            "cohesion",
            "dog",
            "flight",
            "neighbours",
            "separation"
        ]
    );
    assert_eq!(
        keys(&t["dog"]),
        ["attraction", "nearest", "push", "repulsion", "target"]
    );

    let mut world = World::fat(Params::with_flock(20, 0.0012), 7).unwrap();
    let mut terms = StepTerms::new();
    terms.compute(&world);
    let sheep = terms.sheep();
    for &term in SheepTerm::ALL {
        let cli = vec2s(&t[term.name()]);
        assert_eq!(cli.len(), 20);
        let core: Vec<DVec2> = sheep.column(term).collect();
        assert_eq!(bits(&cli), bits(&core), "{term}");
    }
    let counts: Vec<u32> = t["neighbours"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| u32::try_from(c.as_u64().unwrap()).unwrap())
        .collect();
    assert_eq!(counts, sheep.neighbour_counts());
    let dog = terms.dog();
    for &term in DogTerm::ALL {
        assert_eq!(
            bits(&[vec2(&t["dog"][term.name()])]),
            bits(&[dog.term(term)]),
            "{term}"
        );
    }
    let command = terms.command().unwrap();
    assert_eq!(t["dog"]["target"], command.target);
    assert_eq!(t["dog"]["nearest"], command.nearest);
    // And the state it printed is the world's at k = 1.
    world.step();
    assert_eq!(bits(&vec2s(&out["sheep"])), bits(world.sheep()));
    assert_eq!(
        bits(&vec2s(&out["velocity"])),
        bits(&world.flock().velocities)
    );
    assert_eq!(bits(&[vec2(&out["dog"])]), bits(&[world.dog()]));
    // Without --terms, only the state.
    let plain = json_of(&sheepdog(
        &["step"],
        std::str::from_utf8(&placement.stdout).unwrap(),
    ));
    assert_eq!(keys(&plain), ["dog", "sheep", "velocity"]);
    assert_eq!(plain["sheep"], out["sheep"]);
}

#[test]
fn step_terms_by_hand() {
    // One sheep 10 below the dog: flight −(0,10)/10³ = (0, −0.01); the dog: attraction (0,−1), repulsion
    // (0,10)/10³, push unit((−30,50)); target and nearest are sheep 0.
    let v = json_of(&sheepdog(
        &["step", "--terms"],
        r#"{"sheep": [[-30, 40]], "dog": [-30, 50]}"#,
    ));
    let t = &v["terms"];
    assert_eq!(t["flight"], serde_json::json!([[0.0, -0.01]]));
    assert_eq!(t["separation"], serde_json::json!([[0.0, 0.0]]));
    assert_eq!(t["neighbours"], serde_json::json!([0]));
    assert_eq!(t["dog"]["attraction"], serde_json::json!([0.0, -1.0]));
    assert_eq!(t["dog"]["repulsion"], serde_json::json!([0.0, 0.01]));
    let u = DVec2::new(-30.0, 50.0).normalize();
    assert!((vec2(&t["dog"]["push"]) - u).length() < 1e-15);
    assert_eq!(
        (&t["dog"]["target"], &t["dog"]["nearest"]),
        (&serde_json::json!(0), &serde_json::json!(0))
    );
}

#[test]
fn step_is_one_synchronous_fat_step() {
    // One sheep 10 below the dog, no neighbours: it flees 500/10² = 5; the dog runs FAT on the state at k.
    let v = json_of(&sheepdog(
        &["step"],
        r#"{"sheep": [[-30, 40]], "dog": [-30, 50]}"#,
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
    let v = json_of(&sheepdog(&["step"], input));
    let vel = v["velocity"][0].as_array().unwrap();
    // sheep 0: -100*(3,4)/125 + 0.5*(0,1) + 2*(0.6,0.8) = (-2.4+1.2, -3.2+0.5+1.6)
    assert!((vel[0].as_f64().unwrap() - (-1.2)).abs() < 1e-12);
    assert!((vel[1].as_f64().unwrap() - (-1.1)).abs() < 1e-12);
}

#[test]
fn step_honours_the_floor_and_the_sign_in_params_model() {
    // Sheep 0 at the origin, sheep 1 at (2, 0) moving (0, 3), the dog at (0, 1).
    let state = |model: &str| {
        format!(
            r#"{{"sheep": [[0, 0], [2, 0]], "prev_velocity": [[0, 0], [0, 3]], "dog": [0, 1],
                "params": {{"model": {model}}}}}"#
        )
    };
    let v0 = |model: &str| vec2s(&json_of(&sheepdog(&["step"], &state(model)))["velocity"])[0];
    // Literal: 100·(−(1,0)/4) + 0.5·(0,1) + 2·(1,0) + 500·(−(0,1)/1) = (−23, −499.5).
    let literal = v0("{}");
    assert!(
        (literal - DVec2::new(-23.0, -499.5)).length() < 1e-12,
        "{literal}"
    );
    // Floor 3 and sign −1: 100·(−(1,0)/9) + 0.5·(0,−1) + 2·(1,0) + 500·(−(0,1)/9).
    let lab = DVec2::new(-100.0 / 9.0 + 2.0, -0.5 - 500.0 / 9.0);
    let both = v0(r#"{"distance_floor": 3, "alignment_sign": -1}"#);
    assert!((both - lab).length() < 1e-12, "{both}");
    assert_eq!(
        bits(&[both]),
        bits(&[v0(r#"{"distance_floor": 3.0, "alignment_sign": -1.0}"#)])
    );
    // Each alone.
    let floor = v0(r#"{"distance_floor": 3}"#);
    assert!((floor - DVec2::new(-100.0 / 9.0 + 2.0, 0.5 - 500.0 / 9.0)).length() < 1e-12);
    let sign = v0(r#"{"alignment_sign": -1}"#);
    assert!((sign - DVec2::new(-23.0, -500.5)).length() < 1e-12);
    // With a flight range of 1 the dog at distance 1 is outside the open disk: no flight.
    let ranged = v0(r#"{"distance_floor": 3, "alignment_sign": -1, "flight_range": 1}"#);
    assert!((ranged - DVec2::new(-100.0 / 9.0 + 2.0, -0.5)).length() < 1e-12);
    for (model, needle) in [
        (r#"{"alignment_sign": 0}"#, "alignment_sign"),
        (r#"{"distance_floor": -3}"#, "distance_floor"),
        (r#"{"flight_range": 0}"#, "flight_range"),
    ] {
        assert_clean_error(&sheepdog(&["step"], &state(model)), needle);
    }
}

#[test]
fn model_flags_combine_and_name_the_reading() {
    let run = |extra: &[&str]| {
        let mut args = vec![
            "simulate", "--n", "10", "--rho", "0.001", "--seed", "3", "--json",
        ];
        args.extend_from_slice(extra);
        json_of(&sheepdog(&args, ""))
    };
    // The flags build the lab preset exactly: the same run, named lab.
    let lab = run(&["--model", "lab"]);
    let flags = run(&["--distance-floor", "3", "--alignment-sign", "-1"]);
    assert_eq!(flags["model"], "lab");
    assert_eq!(lab, flags);
    // Combined with the older options, and a reading with no preset gets its full name.
    let v = run(&[
        "--model",
        "lab",
        "--flight-range",
        "20",
        "--alignment",
        "raw",
        "--step-cap",
        "10",
    ]);
    assert_eq!(v["model"], "raw-capped+floor=3+sign=-1+range=20");
    let v = run(&["--model", "lab", "--alignment-sign", "1"]);
    assert_eq!(v["model"], "paper+floor=3");
    let v = run(&["--alignment-sign", "-1", "--distance-floor", "none"]);
    assert_eq!(v["model"], "paper+sign=-1");
    // A sweep writes the reading into its model column, and report reads it back.
    let dir = TempDir::new("model-flags");
    let out = dir.path("runs.csv");
    let sweep = sheepdog(
        &[
            "sweep",
            "--n",
            "10",
            "--rho",
            "0.001",
            "--methods",
            "fat",
            "--trials",
            "2",
            "--quiet",
            "--model",
            "lab",
            "--flight-range",
            "20",
            "--out",
            &out,
        ],
        "",
    );
    assert!(
        sweep.status.success(),
        "{}",
        String::from_utf8_lossy(&sweep.stderr)
    );
    let csv = std::fs::read_to_string(&out).unwrap();
    let rows: Vec<&str> = csv.lines().skip(1).collect();
    assert_eq!(rows.len(), 2);
    assert!(
        rows.iter()
            .all(|r| r.starts_with("lab+range=20,all-joined,")),
        "{csv}"
    );
    let report = sheepdog(
        &[
            "report",
            &out,
            "--out",
            &dir.path("report"),
            "--model",
            "lab+range=20",
        ],
        "",
    );
    assert!(
        report.status.success(),
        "{}",
        String::from_utf8_lossy(&report.stderr)
    );
    let index = std::fs::read_to_string(dir.path("report/README.md")).unwrap();
    assert!(index.contains("lab+range=20"), "{index}");
    // The same trial of a sweep and of simulate is the same run.
    let seed: u64 = rows[0].split(',').nth(17).unwrap().parse().unwrap();
    let k_end: u32 = rows[0].split(',').nth(19).unwrap().parse().unwrap();
    let sim = json_of(&sheepdog(
        &[
            "simulate",
            "--n",
            "10",
            "--rho",
            "0.001",
            "--model",
            "lab",
            "--flight-range",
            "20",
            "--seed",
            &seed.to_string(),
            "--json",
        ],
        "",
    ));
    assert_eq!(sim["steps"], k_end);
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
        "",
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
fn step_terms_honour_the_dog_options_in_params_model() {
    // issue 27. The dog at (0, −10), sheep 0 at the origin (the goal), sheep 1 at (10, 0): FAT targets sheep 1.
    let state = |model: &str| {
        format!(
            r#"{{"sheep": [[0, 0], [10, 0]], "dog": [0, -10], "params": {{"model": {model}}}}}"#
        )
    };
    let dog = |model: &str| {
        json_of(&sheepdog(&["step", "--terms"], &state(model)))["terms"]["dog"].clone()
    };
    // The offset 2 aims at (12, 0); the range 60 averages (0, −10)/10³ and (−10, −10)/200^1.5.
    let v = dog(r#"{"dog_offset": 2, "dog_repulsion_range": 60}"#);
    let aim = DVec2::new(12.0, 10.0) / 244f64.sqrt();
    assert!((vec2(&v["attraction"]) - aim).length() < 1e-12, "{v}");
    let mean = (DVec2::new(0.0, -0.01) + DVec2::new(-10.0, -10.0) / 200f64.powf(1.5)) / 2.0;
    assert!((vec2(&v["repulsion"]) - mean).length() < 1e-12, "{v}");
    // Off: eq. 12 at the sheep, eq. 13 from the nearest sheep (sheep 0).
    let v = dog("{}");
    assert!((vec2(&v["attraction"]) - DVec2::new(1.0, 1.0) / 2f64.sqrt()).length() < 1e-12);
    assert!((vec2(&v["repulsion"]) - DVec2::new(0.0, -0.01)).length() < 1e-12);
    // A range no sheep is within: no repulsion.
    let v = dog(r#"{"dog_repulsion_range": 5}"#);
    assert_eq!(vec2(&v["repulsion"]), DVec2::ZERO);
    for (model, needle) in [
        (r#"{"dog_offset": 0}"#, "dog_offset"),
        (r#"{"dog_repulsion_range": -60}"#, "dog_repulsion_range"),
    ] {
        assert_clean_error(&sheepdog(&["step"], &state(model)), needle);
    }
    // The flags build the preset: the same run, named lab-dog; one convention alone is named by its change.
    let run = |extra: &[&str]| {
        let mut args = vec![
            "simulate", "--n", "10", "--rho", "0.001", "--seed", "3", "--json",
        ];
        args.extend_from_slice(extra);
        json_of(&sheepdog(&args, ""))
    };
    let flags = run(&[
        "--model",
        "lab",
        "--dog-offset",
        "2",
        "--dog-repulsion-range",
        "60",
    ]);
    assert_eq!(flags["model"], "lab-dog");
    assert_eq!(run(&["--model", "lab-dog"]), flags);
    let v = run(&["--model", "lab-dog", "--dog-offset", "none"]);
    assert_eq!(v["model"], "lab+dog-repulsion-range=60");
    let dir = TempDir::new("dog-flags");
    let out = dir.path("runs.csv");
    for (args, needle) in [
        (
            &["simulate", "--dog-offset", "0"][..],
            "invalid dog_offset = 0",
        ),
        (
            &["simulate", "--dog-offset", "inf"],
            "invalid dog_offset = inf",
        ),
        (
            &["simulate", "--dog-offset", "two"],
            "'--dog-offset <D|none>'",
        ),
        (
            &["simulate", "--dog-repulsion-range", "nan"],
            "invalid dog_repulsion_range = NaN",
        ),
        (
            &[
                "sweep",
                "--out",
                "unused.csv",
                "--dog-repulsion-range",
                "-60",
            ],
            "invalid dog_repulsion_range = -60",
        ),
    ] {
        assert_clean_error(&sheepdog(args, ""), needle);
    }
    assert!(!std::path::Path::new(&out).exists(), "no sweep ran");
}

/// `--method strombom` (issue 26): a deterministic run, its parameters by name, `step --terms` with its mode, a
/// compare row; a parameter that is not positive and finite, an unknown one, or `--strombom` without the method
/// is a clean error (exit code 2) naming it.
#[test]
fn strombom_runs_and_refuses_bad_parameters() {
    let args = [
        "simulate", "--method", "strombom", "--n", "10", "--rho", "0.001", "--model", "lab",
        "--json",
    ];
    let a = json_of(&sheepdog(&args, ""));
    assert_eq!(a, json_of(&sheepdog(&args, "")));
    assert_eq!(a["method"], "strombom");
    assert_eq!(a["phase"], "strombom");
    assert!(a["distance"].as_f64().unwrap() > 0.0);
    let mut slower = args.to_vec();
    slower.extend(["--strombom", r#"{"speed": 3.1}"#]);
    let b = json_of(&sheepdog(&slower, ""));
    assert_ne!(a["distance"], b["distance"]);
    let state =
        String::from_utf8(sheepdog(&["placement", "--n", "5", "--seed", "2"], "").stdout).unwrap();
    let t = json_of(&sheepdog(
        &["step", "--method", "strombom", "--terms"],
        &state,
    ));
    let s = &t["terms"]["dog"]["strombom"];
    assert!(s["mode"] == "collect" || s["mode"] == "drive", "{s}");
    assert!(s["cohesion_radius"].as_f64().unwrap() > 0.0);
    assert_eq!(s["target_point"].as_array().unwrap().len(), 2);
    let rows = json_of(&sheepdog(
        &[
            "compare",
            "--n",
            "10",
            "--operators",
            "reverse",
            "--with-strombom",
            "--json",
        ],
        "",
    ));
    assert_eq!(
        rows.as_array().unwrap().last().unwrap()["method"],
        "strombom"
    );
    for (json, needle) in [
        (r#"{"r_a": 0}"#, "r_a"),
        (r#"{"speed": -6.2}"#, "speed"),
        (r#"{"stop_factor": 1e10}"#, "stop_factor"),
        (r#"{"sped": 1}"#, "sped"),
        ("nope", "--strombom"),
    ] {
        let out = sheepdog(
            &["simulate", "--method", "strombom", "--strombom", json],
            "",
        );
        assert_clean_error(&out, needle);
    }
    let out = sheepdog(&["simulate", "--method", "fat", "--strombom", "{}"], "");
    assert_clean_error(&out, "--strombom applies only to --method strombom");
}
