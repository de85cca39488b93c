//! The proposed method for several dogs (issue 25 item 3): `routes` in `simulate --json`, `--split` and
//! `--home`, the proposed rows of `compare`, and every bad input.

use super::*;

fn simulate(extra: &[&str]) -> Value {
    let mut args = vec![
        "simulate",
        "--n",
        "12",
        "--rho",
        "0.002",
        "--seed",
        "2",
        "--method",
        "proposed",
        "--iterations",
        "2000",
        "--json",
    ];
    args.extend_from_slice(extra);
    json_of(&sheepdog(&args, ""))
}

fn routes(v: &Value) -> Vec<Vec<usize>> {
    serde_json::from_value(v["routes"].clone()).expect("routes: a list of lists of sheep")
}

#[test]
fn one_dog_reports_its_route_and_ignores_the_team_options() {
    let v = simulate(&[]);
    assert_eq!(
        routes(&v),
        [serde_json::from_value::<Vec<usize>>(v["planned_order"].clone()).unwrap()]
    );
    for k in ["split", "route_costs", "dog_joins"] {
        assert!(v.get(k).is_none(), "{k}");
    }
    // With one dog --split and --home are accepted and change nothing.
    for extra in [
        &["--split", "sum"][..],
        &["--home", "rest", "--dogs", "1"],
        &["--split", "makespan", "--home", "help"],
    ] {
        assert_eq!(simulate(extra), v, "{extra:?}");
    }
    // FAT has no route.
    let fat = json_of(&sheepdog(&["simulate", "--n", "5", "--json"], ""));
    assert!(fat["routes"].is_null());
}

#[test]
fn several_dogs_split_the_sheep() {
    for m in ["2", "3", "4"] {
        for split in ["makespan", "sum"] {
            let v = simulate(&["--dogs", m, "--split", split]);
            let r = routes(&v);
            let m: usize = m.parse().unwrap();
            assert_eq!(r.len(), m);
            let mut all: Vec<usize> = r.concat();
            all.sort_unstable();
            assert_eq!(all, (0..12).collect::<Vec<_>>(), "disjoint and covering");
            assert_eq!(v["split"], split);
            assert!(v["planned_order"].is_null() && v["final_order"].is_null());
            let w: Vec<f64> = serde_json::from_value(v["route_costs"].clone()).unwrap();
            assert_eq!(w.len(), m);
            let value = if split == "sum" {
                w[1..].iter().fold(w[0], |s, x| s + x)
            } else {
                w.iter().copied().fold(0.0, f64::max)
            };
            assert_eq!(v["route_cost"].as_f64(), Some(value));
            assert!(v["route_cost"].as_f64() <= v["initial_route_cost"].as_f64());
            // Each dog's joins are its own sheep.
            let joins = v["dog_joins"].as_array().unwrap();
            for (j, dog) in joins.iter().enumerate() {
                for join in dog.as_array().unwrap() {
                    assert!(r[j].contains(&(join["sheep"].as_u64().unwrap() as usize)));
                }
            }
        }
    }
    // The same seed, the same run; the exact split is at least as short.
    let a = simulate(&["--dogs", "2"]);
    assert_eq!(a, simulate(&["--dogs", "2"]));
    let eight = |operator: &str| {
        let args = [
            "simulate",
            "--n",
            "8",
            "--rho",
            "0.002",
            "--seed",
            "2",
            "--method",
            "proposed",
            "--operator",
            operator,
            "--dogs",
            "3",
            "--json",
        ];
        json_of(&sheepdog(&args, ""))
    };
    let (exact, rls) = (eight("exact"), eight("reverse"));
    assert!(exact["route_cost"].as_f64().unwrap() <= rls["route_cost"].as_f64().unwrap() + 1e-9);
    // The text output names the split.
    let text = sheepdog(
        &[
            "simulate", "--n", "12", "--method", "proposed", "--dogs", "2", "--split", "sum",
        ],
        "",
    );
    assert!(text.status.success());
    let out = String::from_utf8(text.stdout).unwrap();
    assert!(out.contains("routes     sum = "), "{out}");
}

#[test]
fn compare_with_several_dogs_has_the_proposed_rows() {
    let out = sheepdog(
        &[
            "compare",
            "--n",
            "10",
            "--rho",
            "0.002",
            "--seed",
            "2",
            "--dogs",
            "2",
            "--iterations",
            "1000",
            "--json",
        ],
        "",
    );
    let rows = json_of(&out);
    let rows = rows.as_array().unwrap();
    let kinds: Vec<(&str, Option<&str>)> = rows
        .iter()
        .map(|r| (r["method"].as_str().unwrap(), r["operator"].as_str()))
        .collect();
    // FAT under both rules, then each RLS operator of the default list (two-opt left out).
    assert_eq!(
        kinds,
        [
            ("fat", None),
            ("fat", None),
            ("proposed", Some("reverse")),
            ("proposed", Some("exchange")),
            ("proposed", Some("jump")),
        ]
    );
    for r in &rows[2..] {
        assert_eq!(r["split"], "makespan");
        assert_eq!(r["routes"].as_array().unwrap().len(), 2);
        assert!(r.get("fat_dogs").is_none());
    }
    assert_eq!(rows[1]["fat_dogs"], "partitioned");
}

#[test]
fn bad_team_input_is_a_clean_error() {
    let dir = TempDir::new("split-errors");
    let trace = dir.path("t.csv");
    for (args, needle) in [
        (
            &["simulate", "--split", "max", "--trace", &trace][..],
            "split",
        ),
        (&["simulate", "--home", "sleep", "--trace", &trace], "home"),
        (&["compare", "--split", "longest"], "split"),
        (
            &[
                "simulate",
                "--n",
                "11",
                "--dogs",
                "2",
                "--method",
                "proposed",
                "--operator",
                "exact",
                "--trace",
                &trace,
            ],
            "invalid solver = exact",
        ),
        (
            &[
                "simulate",
                "--dogs",
                "2",
                "--method",
                "proposed",
                "--operator",
                "two-opt",
                "--trace",
                &trace,
            ],
            "several dogs",
        ),
        (
            &["compare", "--dogs", "2", "--operators", "reverse,two-opt"],
            "invalid solver = two-opt",
        ),
        (&["compare", "--dogs", "2", "--replan"], "invalid dogs = 2"),
    ] {
        assert_clean_error(&sheepdog(args, ""), needle);
    }
    assert!(!std::path::Path::new(&trace).exists(), "nothing written");
    let help = sheepdog(&["simulate", "--help"], "");
    let help = String::from_utf8(help.stdout).unwrap();
    assert!(help.contains("--split") && help.contains("--home"));
    assert!(help.contains("With one dog it is accepted and changes nothing"));
}
