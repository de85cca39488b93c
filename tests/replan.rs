//! The re-planning method (the paper's future work) on real runs: a trigger that never fires is the proposed
//! method bit for bit; a run is a pure function of (parameters, method, seed); the invariants of Algorithm 1 hold
//! across re-plans; bad triggers are clear errors; the dog's random start.
#![cfg(not(target_arch = "wasm32"))]

use sheepdog::guidance::{
    Method, MethodKind, ProposedOptions, ReplanCause, ReplanFrom, ReplanOptions, SwitchRule,
};
use sheepdog::params::{DogStart, ModelOptions, ModelPreset, Params};
use sheepdog::route::{Operator, Solver};
use sheepdog::{Choice, Error, RouteDesign, World};

#[path = "common/cli.rs"]
mod cli;
use cli::{assert_clean_error, json_of, sheepdog};

// Only the pinned re-planning runs are used here.
#[allow(dead_code)]
#[path = "common/pinned.rs"]
mod pinned;

fn params(n: usize, rho: f64, model: ModelPreset) -> Params {
    Params {
        model: ModelOptions::preset(model),
        ..Params::with_flock(n, rho)
    }
}

fn replan(solver: Solver, options: ProposedOptions, replan: ReplanOptions) -> Method {
    Method::Replan {
        solver,
        options,
        replan,
    }
}

fn rls(operator: Operator, iterations: u32) -> Solver {
    Solver::Rls {
        operator,
        iterations,
    }
}

/// Runs to the end and returns the world.
fn run(params: &Params, method: &Method, seed: u64) -> World {
    let mut w = World::new(params.clone(), method, seed).unwrap();
    w.run();
    w
}

/// Asserts two finished runs are the same run, bit for bit.
fn assert_same_run(a: &World, b: &World, what: &str) {
    assert_eq!(a.summary(), b.summary(), "{what}");
    assert_eq!(a.dog_trail(), b.dog_trail(), "{what}");
    assert_eq!(a.distance_trail(), b.distance_trail(), "{what}");
    assert_eq!(a.flock(), b.flock(), "{what}");
    assert_eq!(a.order(), b.order(), "{what}");
    let (pa, pb) = (
        a.guidance().proposed().unwrap(),
        b.guidance().proposed().unwrap(),
    );
    assert_eq!(pa.joins(), pb.joins(), "{what}");
}

#[test]
fn a_trigger_that_never_fires_is_the_proposed_method_bit_for_bit() {
    let never = [
        ReplanOptions::NEVER,
        // K = T: due at k ≥ T, after the last step.
        ReplanOptions {
            every: Some(10_000),
            ..ReplanOptions::NEVER
        },
        // No sheep moves 10⁹.
        ReplanOptions {
            drift: Some(1e9),
            from: ReplanFrom::Destination,
            ..ReplanOptions::NEVER
        },
        ReplanOptions {
            every: Some(10_000),
            drift: Some(1e9),
            from: ReplanFrom::Dog,
        },
    ];
    let cases = [
        (
            ModelPreset::Paper,
            rls(Operator::Reverse, 10_000),
            SwitchRule::AllJoined,
        ),
        (
            ModelPreset::Paper,
            rls(Operator::Jump, 2_000),
            SwitchRule::Pseudocode,
        ),
        (
            ModelPreset::RawCapped,
            rls(Operator::Exchange, 3_000),
            SwitchRule::AllJoined,
        ),
        (
            ModelPreset::RawCapped,
            Solver::TwoOpt { restarts: 20 },
            SwitchRule::AllJoined,
        ),
    ];
    for (model, solver, switch) in cases {
        let p = params(20, 0.0012, model);
        let options = ProposedOptions {
            switch,
            ..Default::default()
        };
        for seed in [1, 2, 7] {
            let proposed = run(&p, &Method::Proposed { solver, options }, seed);
            for triggers in never {
                let what = format!("{model} {solver:?} {switch} seed {seed} {triggers:?}");
                let w = run(&p, &replan(solver, options, triggers), seed);
                assert_same_run(&w, &proposed, &what);
                assert!(w.replans().is_empty(), "{what}");
                assert_eq!(w.guidance().kind(), MethodKind::Replan);
            }
        }
    }
}

#[test]
fn re_planning_runs_are_a_function_of_params_method_and_seed() {
    let p = params(20, 0.0012, ModelPreset::Paper);
    let m = replan(
        rls(Operator::Reverse, 10_000),
        ProposedOptions::default(),
        ReplanOptions::recommended(),
    );
    let a = run(&p, &m, 7);
    let b = run(&p, &m, 7);
    assert_same_run(&a, &b, "same seed");
    assert_eq!(a.replans(), b.replans());
    assert!(!a.replans().is_empty(), "seed 7 re-plans");
    // Stepped in pieces, cloned mid-run: the same run.
    let mut c = World::new(p.clone(), &m, 7).unwrap();
    c.advance(100);
    let mut d = c.clone();
    c.run();
    d.run();
    assert_same_run(&c, &a, "stepped");
    assert_same_run(&d, &a, "cloned at k = 100");
    assert_eq!(d.replans(), a.replans());
    // The page's two stages: a design stepped in batches, then the re-planning world.
    let mut design = RouteDesign::new(p.clone(), rls(Operator::Reverse, 10_000), 7).unwrap();
    assert!(design
        .to_replanning_world(ProposedOptions::default(), ReplanOptions::recommended())
        .is_err());
    while !design.step(999).done {}
    let mut paged = design
        .to_replanning_world(ProposedOptions::default(), ReplanOptions::recommended())
        .unwrap();
    paged.run();
    assert_same_run(&paged, &a, "design, then world");
    assert_eq!(paged.replans(), a.replans());
    // Another seed is another run; re-planning never moves the flock or the first plan.
    let other = run(&p, &m, 8);
    assert_ne!(other.dog_trail(), a.dog_trail());
    let proposed = World::new(
        p,
        &Method::Proposed {
            solver: rls(Operator::Reverse, 10_000),
            options: ProposedOptions::default(),
        },
        7,
    )
    .unwrap();
    let fresh = World::new(params(20, 0.0012, ModelPreset::Paper), &m, 7).unwrap();
    assert_eq!(fresh.flock(), proposed.flock());
    assert_eq!(fresh.plan(), proposed.plan());
}

#[test]
fn the_invariants_of_algorithm_1_hold_across_re_plans() {
    for (model, from) in [
        (ModelPreset::Paper, ReplanFrom::Dog),
        (ModelPreset::Paper, ReplanFrom::Destination),
        (ModelPreset::RawCapped, ReplanFrom::Dog),
    ] {
        let p = params(30, 0.0008, model);
        let triggers = ReplanOptions {
            every: Some(40),
            drift: Some(15.0),
            from,
        };
        let m = replan(
            rls(Operator::Reverse, 3_000),
            ProposedOptions::default(),
            triggers,
        );
        for seed in [3, 4] {
            let mut w = World::new(p.clone(), &m, seed).unwrap();
            let mut seen_replans = 0;
            loop {
                let k = w.k();
                let going = w.step();
                let pro = w.guidance().proposed().unwrap();
                let mut sorted = pro.order().to_vec();
                sorted.sort_unstable();
                assert_eq!(sorted, (0..30).collect::<Vec<_>>(), "π stays a permutation");
                assert_eq!(
                    pro.gathered(),
                    &pro.order()[..pro.gathered().len()],
                    "I is a prefix of π"
                );
                for r in &w.replans()[seen_replans..] {
                    assert_eq!(r.step, k, "a re-plan happens inside the step from k");
                    assert_eq!(&r.order[..], pro.order(), "the record holds the new π");
                    assert!(r.solved_cost.is_finite() && r.current_cost.is_finite());
                    assert_eq!(r.adopted, r.solved_cost < r.current_cost);
                    if from == ReplanFrom::Destination {
                        assert!(pro.order().len() - pro.gathered().len() >= 3);
                    }
                }
                seen_replans = w.replans().len();
                if !going {
                    break;
                }
            }
            let steps: Vec<u32> = w.replans().iter().map(|r| r.step).collect();
            assert!(steps.windows(2).all(|s| s[0] < s[1]), "{steps:?}");
            // With K = 40 the plan is never older than 40 steps while a re-plan can happen: until fewer than two
            // sheep are left to re-order (after N − 1 joins from the dog, N − 2 from the destination) or the run
            // ends.
            let last_window_join = match from {
                ReplanFrom::Dog => 28,
                ReplanFrom::Destination => 27,
            };
            let window_end = w
                .guidance()
                .proposed()
                .unwrap()
                .joins()
                .get(last_window_join)
                .map_or(w.k(), |j| j.step);
            let mut last = 0;
            for r in w.replans() {
                assert!(r.step - last <= 40, "{model} {from} seed {seed}: {steps:?}");
                if r.cause == ReplanCause::Every {
                    assert_eq!(r.step - last, 40);
                }
                last = r.step;
            }
            assert!(
                window_end - last <= 40,
                "{model} {from} seed {seed}: {steps:?}, window ends at {window_end}"
            );
        }
    }
}

#[test]
fn bad_triggers_are_errors_naming_their_field() {
    let p = params(10, 0.001, ModelPreset::Paper);
    let cases: [(ReplanOptions, &str); 6] = [
        (
            ReplanOptions {
                every: Some(0),
                ..ReplanOptions::NEVER
            },
            "replan_every",
        ),
        (
            ReplanOptions {
                every: Some(10_001),
                ..ReplanOptions::NEVER
            },
            "replan_every",
        ),
        (
            ReplanOptions {
                drift: Some(f64::NAN),
                ..ReplanOptions::NEVER
            },
            "replan_drift",
        ),
        (
            ReplanOptions {
                drift: Some(-3.0),
                ..ReplanOptions::NEVER
            },
            "replan_drift",
        ),
        (
            ReplanOptions {
                drift: Some(0.0),
                ..ReplanOptions::NEVER
            },
            "replan_drift",
        ),
        (
            ReplanOptions {
                drift: Some(f64::INFINITY),
                ..ReplanOptions::NEVER
            },
            "replan_drift",
        ),
    ];
    for (triggers, field) in cases {
        let m = replan(
            rls(Operator::Reverse, 100),
            ProposedOptions::default(),
            triggers,
        );
        match World::new(p.clone(), &m, 1) {
            Err(e @ Error::OutOfRange { .. }) => {
                assert_eq!(e.field(), Some(field), "{triggers:?}");
                assert!(e.to_string().contains(field), "{e}");
            }
            other => panic!("{triggers:?}: expected an error on {field}, got {other:?}"),
        }
    }
    // K beyond a shorter T.
    let short = Params { max_steps: 50, ..p };
    let m = replan(
        rls(Operator::Reverse, 100),
        ProposedOptions::default(),
        ReplanOptions {
            every: Some(51),
            ..ReplanOptions::NEVER
        },
    );
    let e = World::new(short, &m, 1).unwrap_err();
    assert!(e.to_string().contains("1..=50"), "{e}");
}

#[test]
fn a_random_dog_start_is_drawn_per_seed_and_shared_by_every_method() {
    let fixed = params(20, 0.0012, ModelPreset::Paper);
    let random = Params {
        dog_start_mode: DogStart::Random,
        ..fixed.clone()
    };
    let methods = [
        Method::Fat,
        Method::Proposed {
            solver: rls(Operator::Reverse, 1000),
            options: ProposedOptions::default(),
        },
        replan(
            rls(Operator::Reverse, 1000),
            ProposedOptions::default(),
            ReplanOptions::recommended(),
        ),
    ];
    let worlds: Vec<World> = methods
        .iter()
        .map(|m| World::new(random.clone(), m, 5).unwrap())
        .collect();
    let start = worlds[0].dog();
    assert_ne!(start, fixed.dog_start);
    assert!(start.length() <= random.initial_radius());
    for w in &worlds {
        assert_eq!(w.dog(), start, "every method starts from the same dog");
        assert_eq!(
            w.params().dog_start,
            start,
            "the world reports the drawn start"
        );
        assert_eq!(w.flock(), worlds[0].flock(), "and the same flock");
        assert_eq!(w.dog_trail()[0], start);
    }
    let design = RouteDesign::new(random.clone(), rls(Operator::Reverse, 1000), 5).unwrap();
    assert_eq!(
        design.search().problem().point(0),
        start,
        "the route starts at the drawn dog"
    );
    assert_ne!(
        World::new(random.clone(), &Method::Fat, 6).unwrap().dog(),
        start
    );
    // The default is Table 1's fixed start.
    assert_eq!(
        World::new(fixed, &Method::Fat, 5).unwrap().dog(),
        glam::DVec2::new(-30.0, 50.0)
    );
    // A world's params run again give the same run.
    let again = World::new(worlds[2].params().clone(), &methods[2], 5).unwrap();
    assert_eq!(again.dog(), start);
    assert_eq!(again.flock(), worlds[2].flock());
}

#[test]
fn pinned_re_planning_run() {
    // `sheepdog simulate --method replan --n 20 --rho 0.0012 --seed 7 --json` (K = 100, D = 20, from the destination).
    let p = params(20, 0.0012, ModelPreset::Paper);
    let m = replan(
        rls(Operator::Reverse, 10_000),
        ProposedOptions::default(),
        ReplanOptions::recommended(),
    );
    let w = run(&p, &m, 7);
    let s = w.summary();
    assert!(s.success);
    assert_eq!(s.steps, PINNED_STEPS);
    assert_eq!(s.distance, PINNED_DISTANCE);
    let steps: Vec<u32> = w.replans().iter().map(|r| r.step).collect();
    assert_eq!(steps, PINNED_REPLAN_STEPS);
}

const PINNED_STEPS: u32 = pinned::PINNED_REPLAN[0].steps;
const PINNED_DISTANCE: f64 = pinned::PINNED_REPLAN[0].distance;
const PINNED_REPLAN_STEPS: &[u32] = pinned::PINNED_REPLAN[0].replan_steps;

#[test]
fn the_cli_runs_and_reports_re_planning() {
    let base = ["--n", "20", "--rho", "0.0012", "--seed", "7", "--json"];
    let v = json_of(&sheepdog(
        &[&["simulate", "--method", "replan"], &base[..]].concat(),
        "",
    ));
    assert_eq!(v["method"], "replan");
    assert_eq!(v["operator"], "reverse");
    assert_eq!(v["replan"]["every"], 100);
    assert_eq!(v["replan"]["drift"], 20.0);
    assert_eq!(v["replan"]["from"], "destination");
    let steps: Vec<u64> = v["replan_steps"]
        .as_array()
        .unwrap()
        .iter()
        .map(|s| s.as_u64().unwrap())
        .collect();
    assert_eq!(v["replan_count"].as_u64().unwrap() as usize, steps.len());
    assert_eq!(
        steps,
        PINNED_REPLAN_STEPS
            .iter()
            .map(|&s| u64::from(s))
            .collect::<Vec<_>>()
    );
    assert_eq!(v["replans"][0]["step"], 37);
    assert_eq!(v["replans"][0]["order"].as_array().unwrap().len(), 20);
    assert_eq!(v["steps"], PINNED_STEPS);
    assert_eq!(v["dog_start_mode"], "fixed");
    assert_eq!(v["dog_start"], serde_json::json!([-30.0, 50.0]));
    // Only the given trigger is on.
    let v = json_of(&sheepdog(
        &[
            &["simulate", "--method", "replan", "--replan-every", "50"],
            &base[..],
        ]
        .concat(),
        "",
    ));
    assert_eq!(v["replan"]["drift"], serde_json::Value::Null);
    assert!(v["replan_steps"]
        .as_array()
        .unwrap()
        .iter()
        .all(|s| s.as_u64().unwrap() % 50 == 0));
    // Proposed rows carry no re-planning fields.
    let v = json_of(&sheepdog(
        &[&["simulate", "--method", "proposed"], &base[..]].concat(),
        "",
    ));
    assert_eq!(v["replan_count"], serde_json::Value::Null);
    // compare: FAT, proposed, and with --replan the re-planning rows, on one flock.
    let rows = json_of(&sheepdog(
        &[
            "compare",
            "--n",
            "20",
            "--seed",
            "7",
            "--operators",
            "reverse",
            "--replan",
            "--json",
        ],
        "",
    ));
    let rows = rows.as_array().unwrap();
    let methods: Vec<&str> = rows.iter().map(|r| r["method"].as_str().unwrap()).collect();
    assert_eq!(methods, ["fat", "proposed", "replan"]);
    assert_eq!(rows[2]["steps"], PINNED_STEPS);
    assert_eq!(rows[2]["replan_count"], PINNED_REPLAN_STEPS.len());
    assert_eq!(
        rows[1]["route_cost"], rows[2]["route_cost"],
        "the same first plan"
    );
    // A random dog start.
    let v = json_of(&sheepdog(
        &[&["simulate", "--dog-start", "random"], &base[..]].concat(),
        "",
    ));
    assert_eq!(v["dog_start_mode"], "random");
    assert_ne!(v["dog_start"], serde_json::json!([-30.0, 50.0]));
}

#[test]
fn the_cli_refuses_bad_triggers_with_one_line() {
    let replan = |flags: &[&'static str]| [&["simulate", "--method", "replan"][..], flags].concat();
    for (args, needle) in [
        (replan(&["--replan-every", "0"]), "--replan-every"),
        (replan(&["--replan-every", "-5"]), "--replan-every"),
        (replan(&["--replan-every", "ten"]), "--replan-every"),
        (replan(&["--replan-every", "10001"]), "replan_every"),
        (
            replan(&["--max-steps", "30", "--replan-every", "31"]),
            "1..=30",
        ),
        (replan(&["--replan-drift", "nan"]), "--replan-drift"),
        (replan(&["--replan-drift", "-1"]), "replan_drift"),
        (replan(&["--replan-drift", "0"]), "replan_drift"),
        (replan(&["--replan-drift", "inf"]), "replan_drift"),
        (replan(&["--replan-from", "goal"]), "replan_from"),
        (
            vec!["simulate", "--method", "proposed", "--replan-every", "10"],
            "re-planning method only",
        ),
        (
            vec!["simulate", "--replan-drift", "10"],
            "re-planning method only",
        ),
        (vec!["compare", "--replan-every", "0"], "--replan-every"),
        (
            vec!["simulate", "--dog-start", "anywhere"],
            "dog_start_mode",
        ),
    ] {
        assert_clean_error(&sheepdog(&args, ""), needle);
    }
}

#[test]
fn the_sweep_records_the_triggers_and_the_dog_start_and_the_report_compares_trial_by_trial() {
    let dir = std::env::temp_dir().join(format!("sheepdog-replan-sweep-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let csv = dir.join("runs.csv");
    let _ = std::fs::remove_file(&csv);
    let sweep = |extra: &[&str], out: &str| {
        let mut args = vec![
            "sweep",
            "--n",
            "10,20",
            "--rho",
            "0.001",
            "--trials",
            "3",
            "--iterations",
            "500",
            "--quiet",
            "--out",
            out,
        ];
        args.extend_from_slice(extra);
        sheepdog(&args, "")
    };
    let out = sweep(
        &[
            "--methods",
            "fat,reverse,replan-reverse",
            "--replan-drift",
            "15",
            "--dog-start",
            "random",
        ],
        csv.to_str().unwrap(),
    );
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = std::fs::read_to_string(&csv).unwrap();
    let rows = sheepdog::experiment::record::read_rows_from(text.as_bytes(), "runs").unwrap();
    assert_eq!(rows.len(), 2 * 3 * 3);
    assert!(
        text.contains(",1,random,,15,destination,10,0.001,1,,replan-reverse,,0,"),
        "{text}"
    );
    for r in &rows {
        assert_eq!(r.config.dog_start, DogStart::Random);
        assert_eq!(r.config.replan.drift, Some(15.0));
        assert_eq!(r.config.replan.every, None, "only the given trigger is on");
    }
    // The row of a replan-reverse run is the run `simulate` makes with the same settings and seed.
    let row = rows
        .iter()
        .find(|r| r.method.name() == "replan-reverse")
        .unwrap();
    let p = Params {
        dog_start_mode: DogStart::Random,
        ..params(row.n, row.rho, ModelPreset::Paper)
    };
    let m = replan(
        rls(Operator::Reverse, 500),
        ProposedOptions::default(),
        ReplanOptions {
            drift: Some(15.0),
            // The CLI's default path start.
            from: ReplanFrom::Destination,
            ..ReplanOptions::NEVER
        },
    );
    let w = run(&p, &m, row.seed);
    assert_eq!(
        (w.summary().steps, w.summary().distance),
        (row.k_end, row.distance)
    );
    // Without a replan-* method the triggers are recorded as off, and a trigger flag is refused.
    let plain = sweep(&["--methods", "fat,reverse"], "/dev/stdout");
    assert!(String::from_utf8_lossy(&plain.stdout).contains(",1,fixed,,,dog,10,"));
    assert_clean_error(
        &sweep(
            &["--methods", "reverse", "--replan-every", "50"],
            "/dev/stdout",
        ),
        "no replan-* method",
    );
    assert_clean_error(
        &sweep(
            &["--methods", "replan-reverse", "--replan-every", "0"],
            "/dev/stdout",
        ),
        "--replan-every",
    );
    assert_clean_error(
        &sweep(
            &[
                "--methods",
                "replan-reverse",
                "--max-steps",
                "40",
                "--replan-every",
                "41",
            ],
            "/dev/stdout",
        ),
        "replan_every",
    );
    // The report adds the re-planning claims: against the proposed method and against FAT, with counts.
    let report = dir.join("report");
    let out = sheepdog(
        &[
            "report",
            csv.to_str().unwrap(),
            "--out",
            report.to_str().unwrap(),
        ],
        "",
    );
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let claims = std::fs::read_to_string(report.join("claims.md")).unwrap();
    assert!(
        claims.contains("## R. Re-planning while herding"),
        "{claims}"
    );
    assert!(claims.contains("### replan-reverse against reverse"));
    assert!(claims.contains("### replan-reverse against fat"));
    assert!(
        claims.contains("| all | 6 |"),
        "six paired trials over the grid: {claims}"
    );
    let svg = std::fs::read_to_string(report.join("heatmap_replan.svg")).unwrap();
    assert!(svg.starts_with("<svg") && svg.contains("success: re-planning (Reverse) − FAT"));
    let index = std::fs::read_to_string(report.join("README.md")).unwrap();
    assert!(index.contains("[heatmap_replan.svg](heatmap_replan.svg)"));
    assert!(index.contains("R1. replan-reverse succeeds more often than reverse"));
    assert!(index.contains("R2. J(replan-reverse) < J(reverse) on the same flocks"));
    assert!(
        index.contains("dog start random, re-planning every off / drift 15 / from destination"),
        "{index}"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}
