//! Several dogs (issue 25, items 1–2): `--dogs`, `--flight-combine`, `--fat-dogs`, the JSON fields and every bad
//! input; one dog is the paper's run, bit for bit.

use super::*;

fn simulate(extra: &[&str]) -> Value {
    let mut args = vec![
        "simulate", "--n", "10", "--rho", "0.001", "--seed", "6", "--json",
    ];
    args.extend_from_slice(extra);
    json_of(&sheepdog(&args, ""))
}

#[test]
fn one_dog_reports_its_distance_and_ignores_the_team_options() {
    let v = simulate(&[]);
    assert_eq!(
        (v["success"].as_bool(), v["steps"].as_u64()),
        (Some(true), Some(115))
    );
    assert_eq!(v["dogs"], 1);
    assert_eq!(v["dog_distances"], serde_json::json!([v["distance"]]));
    assert_eq!(v["max_distance"], v["distance"]);
    // No several-dog fields for one dog.
    for k in ["dog_starts", "flight_combine", "fat_dogs"] {
        assert!(v.get(k).is_none(), "{k}");
    }
    // With one dog --flight-combine and --fat-dogs are accepted and change nothing.
    for extra in [
        &["--dogs", "1"][..],
        &["--flight-combine", "mean", "--fat-dogs", "partitioned"],
        &[
            "--dogs",
            "1",
            "--flight-combine",
            "mean",
            "--fat-dogs",
            "partitioned",
        ],
    ] {
        assert_eq!(simulate(extra), v, "{extra:?}");
    }
}

#[test]
fn several_dogs_report_each_dogs_distance() {
    for rule in ["shared", "partitioned"] {
        for combine in ["sum", "mean"] {
            let v = simulate(&[
                "--dogs",
                "3",
                "--fat-dogs",
                rule,
                "--flight-combine",
                combine,
            ]);
            assert_eq!(v["dogs"], 3);
            assert_eq!(
                (v["fat_dogs"].as_str(), v["flight_combine"].as_str()),
                (Some(rule), Some(combine))
            );
            let each: Vec<f64> = v["dog_distances"]
                .as_array()
                .unwrap()
                .iter()
                .map(|j| j.as_f64().unwrap())
                .collect();
            assert_eq!(each.len(), 3);
            let sum = each[1..].iter().fold(each[0], |s, j| s + j);
            assert_eq!(v["distance"].as_f64(), Some(sum));
            assert_eq!(
                v["max_distance"].as_f64(),
                Some(each.iter().copied().fold(0.0, f64::max))
            );
            let starts = vec2s(&v["dog_starts"]);
            assert_eq!(starts[0], DVec2::new(-30.0, 50.0));
            assert_eq!(vec2(&v["dog_start"]), starts[0]);
            // The fixed starts: one circle about the goal.
            for s in &starts {
                assert!((s.length() - starts[0].length()).abs() < 1e-12);
            }
        }
    }
    // Random starts: dog 1 draws what it draws alone.
    let alone = simulate(&["--dog-start", "random"]);
    let team = simulate(&["--dog-start", "random", "--dogs", "2"]);
    assert_eq!(vec2s(&team["dog_starts"])[0], vec2(&alone["dog_start"]));
}

#[test]
fn compare_with_several_dogs_compares_the_fat_rules() {
    let rows = json_of(&sheepdog(
        &[
            "compare", "--n", "10", "--rho", "0.001", "--seed", "6", "--dogs", "2", "--json",
        ],
        "",
    ));
    let rows = rows.as_array().unwrap();
    // FAT under both rules, then the proposed rows (tests/cli/split.rs).
    assert_eq!(rows.len(), 5);
    assert_eq!(
        (rows[0]["fat_dogs"].as_str(), rows[1]["fat_dogs"].as_str()),
        (Some("shared"), Some("partitioned"))
    );
    assert!(rows[..2]
        .iter()
        .all(|r| r["method"] == "fat" && r["dog_distances"].as_array().unwrap().len() == 2));
    assert!(rows[2..].iter().all(|r| r["method"] == "proposed"));
}

#[test]
fn step_takes_dogs_and_gives_each_dogs_terms() {
    let sheep = serde_json::json!([[1.0, 2.0], [5.0, 5.0], [-20.0, 3.0]]);
    // One dog as `dogs`: the same step as `dog`.
    let one = json_of(&sheepdog(
        &["step", "--terms"],
        &serde_json::json!({"sheep": sheep, "dog": [-30.0, 50.0]}).to_string(),
    ));
    let listed = json_of(&sheepdog(
        &["step", "--terms"],
        &serde_json::json!({"sheep": sheep, "dogs": [[-30.0, 50.0]]}).to_string(),
    ));
    assert_eq!(keys(&one), ["dog", "sheep", "terms", "velocity"]);
    assert_eq!(keys(&listed), ["dogs", "sheep", "terms", "velocity"]);
    assert_eq!(one["sheep"], listed["sheep"]);
    assert_eq!(serde_json::json!([one["dog"]]), listed["dogs"]);
    assert_eq!(
        serde_json::json!([one["terms"]["dog"]]),
        listed["terms"]["dogs"]
    );
    assert_eq!(one["terms"]["flight"], listed["terms"]["flight"]);
    // Two dogs, partitioned: each its own target; the flight is the sum of both dogs' eq. 7 terms.
    let state = serde_json::json!({
        "sheep": sheep,
        "dogs": [[30.0, 30.0], [-40.0, 0.0]],
        "params": {"fat_dogs": "partitioned"},
    });
    let two = json_of(&sheepdog(&["step", "--terms"], &state.to_string()));
    let dogs = two["terms"]["dogs"].as_array().unwrap();
    assert_eq!(dogs.len(), 2);
    assert_eq!(
        (dogs[0]["target"].as_u64(), dogs[1]["target"].as_u64()),
        (Some(1), Some(2))
    );
    assert_eq!(vec2s(&two["dogs"]).len(), 2);
    let flight = vec2s(&two["terms"]["flight"]);
    let law = sheepdog::sim::flock::SheepLaw::from_params(&Params::default());
    for (x, f) in vec2s(&sheep).iter().zip(&flight) {
        let expected =
            law.flight(*x, DVec2::new(30.0, 30.0)) + law.flight(*x, DVec2::new(-40.0, 0.0));
        assert_eq!(
            f.to_array().map(f64::to_bits),
            expected.to_array().map(f64::to_bits)
        );
    }
}

#[test]
fn bad_team_input_names_the_field_and_writes_nothing() {
    let dir = TempDir::new("dogs-bad");
    let trace = dir.path("trace.json");
    for (args, needle) in [
        (
            &["simulate", "--dogs", "0"][..],
            "dogs must be an integer in 1..=8",
        ),
        (
            &["simulate", "--dogs", "9"],
            "dogs must be an integer in 1..=8",
        ),
        (&["simulate", "--dogs", "two"], "'--dogs <M>'"),
        (&["simulate", "--flight-combine", "avg"], "flight_combine"),
        (&["simulate", "--fat-dogs", "each"], "fat_dogs"),
        (&["compare", "--dogs", "0"], "dogs"),
        (
            &[
                "simulate", "--dogs", "2", "--method", "replan", "--trace", &trace,
            ],
            "invalid dogs = 2: must be 1 with this method",
        ),
        (
            &[
                "simulate", "--dogs", "2", "--method", "strombom", "--trace", &trace,
            ],
            "invalid dogs = 2",
        ),
    ] {
        assert_clean_error(&sheepdog(args, ""), needle);
    }
    assert!(!std::path::Path::new(&trace).exists(), "nothing written");
    for (text, needle) in [
        ("12", "invalid dogs = 12"),
        ("-1", "invalid dogs = -1"),
        ("2.5", "invalid dogs = 2.5"),
        ("\"two\"", "expected dogs, an integer in 1..=8"),
    ] {
        let params = dir.file("p.json", format!(r#"{{"dogs": {text}}}"#).as_bytes());
        assert_clean_error(&sheepdog(&["simulate", "--params", &params], ""), needle);
    }
    let nine: Vec<[f64; 2]> = (0..9).map(|j| [f64::from(j), 0.0]).collect();
    for (state, needle) in [
        (
            serde_json::json!({"sheep": [[1, 2]], "dog": [0, 0], "dogs": [[1, 1]]}),
            "both `dog` and `dogs`",
        ),
        (
            serde_json::json!({"sheep": [[1, 2]], "dogs": [[1, 1], [2]]}),
            "dogs[1] = [2]: expected a point",
        ),
        (
            serde_json::json!({"sheep": [[1, 2]], "dogs": [1, 2]}),
            "dogs[0] = 1: expected a point",
        ),
        (
            serde_json::json!({"sheep": [[1, 2]], "dogs": []}),
            "invalid dogs = 0",
        ),
        (
            serde_json::json!({"sheep": [[1, 2]], "dogs": nine}),
            "invalid dogs = 9",
        ),
        (
            serde_json::json!({"sheep": [[1, 2]]}),
            "missing field `dog`",
        ),
        (
            serde_json::json!({"sheep": [[1, 2]], "dogs": [[1, 1], [1e300, 0]]}),
            "dogs",
        ),
    ] {
        assert_clean_error(&sheepdog(&["step"], &state.to_string()), needle);
    }
}

#[test]
fn help_says_the_team_options_change_nothing_for_one_dog() {
    let out = sheepdog(&["simulate", "--help"], "");
    let help = String::from_utf8_lossy(&out.stdout);
    for flag in ["--dogs <M>", "--flight-combine", "--fat-dogs"] {
        assert!(help.contains(flag), "{flag}");
    }
    assert!(
        help.matches("With one dog it is accepted and changes nothing")
            .count()
            >= 2,
        "{help}"
    );
}

#[test]
fn the_trace_holds_every_dog() {
    let dir = TempDir::new("dogs-trace");
    let (csv, json) = (dir.path("t.csv"), dir.path("t.json"));
    for path in [&csv, &json] {
        let v = json_of(&sheepdog(
            &[
                "simulate", "--n", "5", "--rho", "0.001", "--seed", "2", "--dogs", "3", "--json",
                "--trace", path,
            ],
            "",
        ));
        assert_eq!(v["dogs"], 3);
    }
    let text = std::fs::read_to_string(&csv).unwrap();
    let frame0: Vec<&str> = text.lines().skip(1).take(4).collect();
    assert!(frame0[0].starts_with("0,dog1,-30,50,"), "{frame0:?}");
    assert!(frame0[1].starts_with("0,dog2,") && frame0[2].starts_with("0,dog3,"));
    assert!(frame0[3].starts_with("0,0,"));
    let t: Value = serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    assert!(t.get("dog").is_none());
    let frames = t["dogs"].as_array().unwrap();
    assert_eq!(frames.len(), t["sheep"].as_array().unwrap().len());
    assert!(frames.iter().all(|f| f.as_array().unwrap().len() == 3));
}
