//! Simulations and route designs through the bindings: their views and snapshots against the core, and the pinned
//! native runs.

use super::*;

#[wasm_bindgen_test]
fn create_step_and_read_views() {
    let mut sim = Simulation::fat(paper_params(), SEED).unwrap();
    assert_eq!((sim.k(), sim.n(), sim.sheep_len()), (0, 20, 40));
    assert_eq!(sim.method(), "fat");
    assert_eq!(sim.trail_len(), 2);
    assert_eq!(sim.distance_trail_len(), 1);
    assert_eq!(sim.target(), -1);
    assert!(sim.running());
    assert_eq!(sim.outcome(), Outcome::Running);
    // The sheep view is the core's flock, bit for bit.
    let core = World::fat(Params::default(), 7).unwrap();
    let view = f64_view(sim.sheep_ptr(), sim.sheep_len());
    for (i, p) in core.sheep().iter().enumerate() {
        assert_eq!(view[2 * i].to_bits(), p.x.to_bits());
        assert_eq!(view[2 * i + 1].to_bits(), p.y.to_bits());
        let at = sim.sheep_position(i as u32).unwrap();
        assert_eq!((at[0], at[1]), (p.x, p.y));
    }
    assert!(sim.step());
    assert!(sim.advance(9));
    assert_eq!(sim.k(), 10);
    assert!(sim.target() >= 0);
    // x_d[0..=10] and J[0..=10]; the trail ends at the dog, J at the distance, and J[0] = 0.
    let trail = f64_view(sim.trail_ptr(), sim.trail_len());
    assert_eq!(trail.len(), 22);
    assert_eq!((trail[0], trail[1]), (-30.0, 50.0));
    assert_eq!((trail[20], trail[21]), (sim.dog_x(), sim.dog_y()));
    let j = f64_view(sim.distance_trail_ptr(), sim.distance_trail_len());
    assert_eq!(j.len(), 11);
    assert_eq!(j[0], 0.0);
    assert_eq!(j[10], sim.distance());
    assert!(j.windows(2).all(|w| w[1] >= w[0]));
    // The trail pointer is stable (reserved for T + 1 points).
    let ptr = sim.trail_ptr();
    sim.advance(100);
    assert_eq!(sim.trail_ptr(), ptr);
    assert_eq!(sim.trail_capacity(), 10_001);
    assert_eq!(sim.phase(), Phase::Fat);
    assert_eq!(wasm::phase_names()[sim.phase() as usize], "fat");
    assert_eq!(sim.order_len(), 0);
    assert_eq!(sim.gathered_len(), 0);
    assert_eq!(sim.destination(), -1);
}

#[wasm_bindgen_test]
fn route_design_improves_and_hands_over() {
    let mut d = RouteDesign::new(paper_params(), rls("reverse", 10_000), SEED).unwrap();
    assert_eq!((d.n(), d.iteration(), d.budget()), (20, 0.0, 10_000.0));
    assert_eq!(d.cost(), d.initial_cost());
    assert_eq!(d.trace_len(), 1);
    assert_eq!(d.solver_name(), "reverse");
    fails_on(
        Simulation::from_design(&d, JsValue::UNDEFINED),
        None,
        "invalid input: the route design has not finished",
    );
    let mut last = d.cost();
    while d.step(333) {
        assert!(
            d.cost() <= last * (1.0 + 1e-12),
            "RLS never accepts a worse order"
        );
        last = d.cost();
    }
    assert!(d.done());
    assert_eq!(d.iteration(), 10_000.0);
    assert!(
        d.cost() < 0.6 * d.initial_cost(),
        "W fell: {} → {}",
        d.initial_cost(),
        d.cost()
    );
    assert!(d.accepted() > 0.0);
    let trace = f64_view(d.trace_ptr(), d.trace_len());
    assert_eq!(trace.len(), 10_001);
    assert_eq!(trace[0], d.initial_cost());
    assert!(trace.windows(2).all(|w| w[1] <= w[0]));
    let mut order = u32_view(d.order_ptr(), d.order_len());
    order.sort_unstable();
    assert_eq!(
        order,
        (0..20).collect::<Vec<u32>>(),
        "the route is a permutation"
    );

    let mut sim = Simulation::from_design(&d, JsValue::UNDEFINED).unwrap();
    assert_eq!(sim.method(), "proposed");
    assert_eq!(
        u32_view(sim.order_ptr(), sim.order_len()),
        u32_view(d.order_ptr(), d.order_len())
    );
    assert_eq!(sim.route_cost().to_bits(), d.cost().to_bits());
    assert_eq!(sim.phase(), Phase::Approach);
    sim.finish();
    assert_eq!(sim.gathered_len(), 20);
    assert!(sim.is_gathered(0).unwrap());
    assert_eq!(sim.outcome(), Outcome::Success);
    assert_eq!(summary_field(&sim, "outcome"), "success");
}

#[wasm_bindgen_test]
fn bindings_equal_core_and_pinned_native() {
    for Pinned {
        operator,
        success,
        steps,
        distance,
        route_cost: cost,
    } in PINNED
    {
        let method = if operator.is_some() {
            "proposed"
        } else {
            "fat"
        };
        // Through the bindings, the page's way: animate the design, then herd.
        let mut sim = match operator {
            Some(op) => {
                let mut d = RouteDesign::new(paper_params(), rls(op, 10_000), SEED).unwrap();
                while d.step(1234) {}
                Simulation::from_design(&d, JsValue::UNDEFINED).unwrap()
            }
            None => Simulation::fat(paper_params(), SEED).unwrap(),
        };
        sim.finish();
        let label = format!("{method} {operator:?}");
        assert_eq!(summary_field(&sim, "success"), success, "{label}");
        assert_eq!(
            summary_field(&sim, "steps").as_f64(),
            Some(f64::from(steps)),
            "{label}"
        );
        assert_eq!(sim.k(), steps, "{label}");
        assert_eq!(
            sim.distance().to_bits(),
            distance.to_bits(),
            "{label}: J = {:?}",
            sim.distance()
        );
        match cost {
            Some(w) => assert_eq!(
                sim.route_cost().to_bits(),
                w.to_bits(),
                "{label}: W = {:?}",
                sim.route_cost()
            ),
            None => assert!(sim.route_cost().is_nan()),
        }
        // The core in this same wasm module, in one call.
        let m = match operator {
            Some(op) => Method::Proposed {
                solver: Solver::paper(op.parse::<Operator>().unwrap()),
                options: ProposedOptions::default(),
            },
            None => Method::Fat,
        };
        let core = World::new(Params::default(), &m, 7).unwrap().run();
        assert_eq!(
            (core.success, core.steps, core.distance.to_bits()),
            (success, steps, distance.to_bits()),
            "{label}"
        );
        // And the bindings' one-call constructor.
        let js_method = match operator {
            Some(op) => obj(&[("method", "proposed".into()), ("solver", rls(op, 10_000))]),
            None => obj(&[("method", "fat".into())]),
        };
        let mut direct = Simulation::new(paper_params(), js_method, SEED).unwrap();
        direct.finish();
        assert_eq!(direct.distance().to_bits(), distance.to_bits(), "{label}");
    }
}

#[wasm_bindgen_test]
fn simulation_snapshot_equals_the_core() {
    assert!(SimulationSlot::ALL
        .iter()
        .enumerate()
        .all(|(i, &s)| s as usize == i));
    let mut fat = Simulation::fat(paper_params(), SEED).unwrap();
    let mut core = World::fat(Params::default(), 7).unwrap();
    assert_snapshot(&fat, &core);
    let ptr = fat.snapshot_ptr();
    fat.step();
    core.step();
    assert_snapshot(&fat, &core);
    fat.advance(37);
    core.advance(37);
    assert_snapshot(&fat, &core);
    fat.finish();
    core.run();
    assert_snapshot(&fat, &core);
    assert_eq!(
        fat.snapshot_ptr(),
        ptr,
        "one snapshot for the object's life"
    );
    assert_eq!(
        f64_view(fat.snapshot_ptr(), fat.snapshot_len())[SimulationSlot::Outcome as usize],
        f64::from(Outcome::Censored as u8)
    );

    let mut d = RouteDesign::new(paper_params(), rls("jump", 10_000), SEED).unwrap();
    d.finish();
    let mut sim = Simulation::from_design(&d, JsValue::UNDEFINED).unwrap();
    let method = Method::Proposed {
        solver: Solver::Rls {
            operator: Operator::Jump,
            iterations: 10_000,
        },
        options: ProposedOptions::default(),
    };
    let mut core = World::new(Params::default(), &method, 7).unwrap();
    assert_snapshot(&sim, &core);
    // Through every phase of the proposed method, a step at a time.
    let mut seen = Vec::new();
    while sim.step() {
        core.step();
        assert_snapshot(&sim, &core);
        if seen.last() != Some(&sim.phase()) {
            seen.push(sim.phase());
        }
    }
    core.step();
    assert_snapshot(&sim, &core);
    assert_eq!(seen, [Phase::Approach, Phase::Gather, Phase::Drive]);
    let snap = f64_view(sim.snapshot_ptr(), sim.snapshot_len());
    assert_eq!(
        snap[SimulationSlot::Outcome as usize],
        f64::from(Outcome::Success as u8)
    );
    assert_eq!(snap[SimulationSlot::GatheredLen as usize], 20.0);
}

/// Several dogs under FAT (issue 25): every dog's row and trail, J per dog, and the summary's team fields equal
/// the core's stepped alongside, under both target rules and both combinations of the flight term.
#[wasm_bindgen_test]
fn several_dogs_snapshot_equals_the_core() {
    for (fat_dogs, combine) in [("shared", "sum"), ("partitioned", "mean")] {
        let js = obj(&[
            ("n", 30.into()),
            ("density", 0.001.into()),
            ("dogs", 3.into()),
            ("fat_dogs", fat_dogs.into()),
            ("flight_combine", combine.into()),
        ]);
        let mut sim = Simulation::fat(js, "3").unwrap();
        let params: Params = serde_json::from_value(serde_json::json!({
            "n": 30, "density": 0.001, "dogs": 3, "fat_dogs": fat_dogs, "flight_combine": combine
        }))
        .unwrap();
        let mut core = World::fat(params, 3).unwrap();
        assert_snapshot(&sim, &core);
        sim.step();
        core.step();
        assert_snapshot(&sim, &core);
        sim.advance(150);
        core.advance(150);
        assert_snapshot(&sim, &core);
        sim.finish();
        core.run();
        assert_snapshot(&sim, &core);
        let s = sim.summary().unwrap();
        assert_eq!(get(&s, "dogs").as_f64(), Some(3.0));
        assert_eq!(get(&s, "fat_dogs").as_string().as_deref(), Some(fat_dogs));
        assert_eq!(
            get(&s, "flight_combine").as_string().as_deref(),
            Some(combine)
        );
        let distances: Vec<f64> = Array::from(&get(&s, "dog_distances"))
            .iter()
            .map(|v| v.as_f64().unwrap())
            .collect();
        assert_eq!(bits_of(&distances), bits_of(core.dogs().distances()));
        assert_eq!(
            get(&s, "max_distance").as_f64().map(f64::to_bits),
            Some(core.dogs().max_distance().to_bits())
        );
    }
}

/// The proposed method with several dogs (the route split): every dog's route through its row, as the core's.
#[wasm_bindgen_test]
fn several_dogs_proposed_routes_equal_the_core() {
    let js = obj(&[
        ("n", 20.into()),
        ("density", 0.0012.into()),
        ("dogs", 2.into()),
    ]);
    let method = obj(&[
        ("method", "proposed".into()),
        ("solver", rls("reverse", 2000)),
    ]);
    let mut sim = Simulation::new(js, method, SEED).unwrap();
    let params = Params {
        dogs: 2,
        ..Params::default()
    };
    let core_method = Method::Proposed {
        solver: Solver::Rls {
            operator: Operator::Reverse,
            iterations: 2000,
        },
        options: ProposedOptions::default(),
    };
    let mut core = World::new(params, &core_method, 7).unwrap();
    assert_eq!(core.route_count(), 2);
    assert_snapshot(&sim, &core);
    sim.advance(100);
    core.advance(100);
    assert_snapshot(&sim, &core);
    let s = sim.summary().unwrap();
    let routes = Array::from(&get(&s, "routes"));
    assert_eq!(routes.length(), 2);
    let mut all: Vec<u32> = routes
        .iter()
        .flat_map(|r| {
            Array::from(&r)
                .iter()
                .map(|v| v.as_f64().unwrap() as u32)
                .collect::<Vec<_>>()
        })
        .collect();
    all.sort_unstable();
    assert_eq!(
        all,
        (0..20).collect::<Vec<_>>(),
        "the routes cover every sheep once"
    );
}

#[wasm_bindgen_test]
fn design_snapshot_and_kept_w_equal_the_core() {
    assert!(DesignSlot::ALL
        .iter()
        .enumerate()
        .all(|(i, &s)| s as usize == i));
    let rls_3000 = |operator| Solver::Rls {
        operator,
        iterations: 3000,
    };
    let solvers = [
        (rls("exchange", 3000), rls_3000(Operator::Exchange)),
        (rls("reverse", 3000), rls_3000(Operator::Reverse)),
        (
            obj(&[("solver", "two-opt".into()), ("restarts", 40.into())]),
            Solver::TwoOpt { restarts: 40 },
        ),
        (obj(&[("solver", "exact".into())]), Solver::Exact),
    ];
    for (js, solver) in solvers {
        let params = Params::with_flock(12, 0.0012);
        let js_params = obj(&[("n", 12.into()), ("density", 0.0012.into())]);
        let mut d = RouteDesign::new(js_params, js, SEED).unwrap();
        let mut core = sheepdog::RouteDesign::new(params, solver, 7).unwrap();
        core.record_trace(true);
        assert_design_snapshot(&d, &core);
        // Batches of changing size, as the page's adaptive chunks.
        for batch in [1, 2, 7, 50, 300, 1, 1000, 5000].into_iter().cycle() {
            let going = d.step(batch);
            core.step(u64::from(batch));
            assert_design_snapshot(&d, &core);
            if !going {
                break;
            }
        }
        assert!(d.done(), "{solver:?}");
    }
}

/// The re-planning method (default triggers) and the random dog start through the bindings' one-call
/// constructor: the runs pinned natively in `tests/common/pinned.rs`, bit for bit.
/// The re-plans of a simulation read as the page reads them: the count and the steps' `Uint32Array` through the
/// snapshot, the order followed now through its view.
fn replans_seen(sim: &Simulation) -> (Vec<u32>, f64, Vec<u32>) {
    let snap = f64_view(sim.snapshot_ptr(), sim.snapshot_len());
    let count = snap[SimulationSlot::Replans as usize] as usize;
    let ptr = snap[SimulationSlot::ReplanStepsPtr as usize] as usize as *const usize;
    let steps = u32_view(ptr, count);
    let order = u32_view(sim.order_ptr(), sim.order_len());
    (steps, snap[SimulationSlot::RouteVersion as usize], order)
}

/// The re-planning method with the fixed and the random dog start, three ways through the bindings (the one-call
/// constructor, the page's stepped design, a plan made elsewhere): each the pinned native run bit for bit
/// (trajectory end, k_end, J, W, the step of every re-plan), and the core's in this module (its order after
/// every re-plan, how many changed it, and the dog's whole trail).
#[wasm_bindgen_test]
fn re_planning_and_the_random_start_equal_the_pinned_native_runs() {
    for p in PINNED_REPLAN {
        let start = if p.random_start { "random" } else { "fixed" };
        let params = || {
            obj(&[
                ("n", 20.into()),
                ("density", 0.0012.into()),
                ("dog_start_mode", start.into()),
            ])
        };
        let method = obj(&[
            ("method", "replan".into()),
            ("solver", rls("reverse", 10_000)),
        ]);
        let direct = Simulation::new(params(), method, SEED).unwrap();
        let mut design = RouteDesign::new(params(), rls("reverse", 10_000), SEED).unwrap();
        while design.step(1234) {}
        let paged =
            Simulation::replanning_from_design(&design, JsValue::UNDEFINED, JsValue::UNDEFINED)
                .unwrap();
        let plan = wasm::plan_route(params(), rls("reverse", 10_000), SEED).unwrap();
        let fresh = RouteDesign::new(params(), rls("reverse", 10_000), SEED).unwrap();
        let replan = obj(&[
            ("every", 100.into()),
            ("drift", 20.into()),
            ("from", "destination".into()),
        ]);
        let planned =
            Simulation::replanning_from_plan(&fresh, plan, JsValue::UNDEFINED, replan).unwrap();
        let core_params = Params {
            dog_start_mode: start.parse().unwrap(),
            ..Params::default()
        };
        let m = Method::Replan {
            solver: Solver::paper(Operator::Reverse),
            options: ProposedOptions::default(),
            replan: guidance::ReplanOptions::recommended(),
        };
        let mut core = World::new(core_params.clone(), &m, 7).unwrap();
        for (way, mut sim) in [("new", direct), ("design", paged), ("plan", planned)] {
            let label = format!("{start} via {way}");
            assert_eq!(sim.method(), "replan", "{label}");
            assert_eq!(
                (sim.dog_x().to_bits(), sim.dog_y().to_bits()),
                (p.dog_start[0].to_bits(), p.dog_start[1].to_bits()),
                "{label}"
            );
            assert_eq!(get(&sim.replan_options().unwrap(), "every"), 100, "{label}");
            assert_eq!(replans_seen(&sim).0, Vec::<u32>::new(), "{label}");
            // Stepped in uneven batches, the snapshot checked after each against the same run in the core, the
            // re-plans seen as they come.
            let mut mirror = World::new(core_params.clone(), &m, 7).unwrap();
            let mut seen = 0;
            loop {
                let going = sim.advance(37);
                mirror.advance(37);
                assert_snapshot(&sim, &mirror);
                if !going {
                    break;
                }
                let (steps, version, order) = replans_seen(&sim);
                assert!(steps.len() >= seen, "{label}");
                seen = steps.len();
                assert_eq!(
                    steps[..],
                    p.replan_steps[..seen],
                    "{label} at k = {}",
                    sim.k()
                );
                assert!(version <= seen as f64, "{label}");
                let mut sorted = order.clone();
                sorted.sort_unstable();
                assert_eq!(
                    sorted,
                    (0..20).collect::<Vec<u32>>(),
                    "{label}: a permutation"
                );
            }
            assert_eq!(summary_field(&sim, "success"), p.success, "{label}");
            assert_eq!(sim.k(), p.steps, "{label}");
            assert_eq!(
                sim.distance().to_bits(),
                p.distance.to_bits(),
                "{label}: J = {:?}",
                sim.distance()
            );
            assert_eq!(
                sim.route_cost().to_bits(),
                p.route_cost.to_bits(),
                "{label}"
            );
            let (steps, version, order) = replans_seen(&sim);
            assert_eq!(steps, p.replan_steps, "{label}");
            assert_eq!(
                summary_field(&sim, "replans").as_f64(),
                Some(p.replan_steps.len() as f64),
                "{label}"
            );
            // The same as the core's run in this module, order and trail bit for bit.
            if way == "new" {
                core.run();
            }
            let adopted = core.replans().iter().filter(|r| r.adopted).count();
            assert!(adopted > 0, "{label}: some re-plan changed the order");
            assert_eq!(version, adopted as f64, "{label}");
            let core_order: Vec<u32> = core.order().unwrap().iter().map(|&i| i as u32).collect();
            assert_eq!(order, core_order, "{label}");
            assert_eq!(
                bits_of(&f64_view(sim.trail_ptr(), sim.trail_len())),
                bits_of(&flat(core.dog_trail())),
                "{label}: the dog's trail"
            );
            let replanner = core.guidance().proposed().unwrap().replanner().unwrap();
            assert_eq!(
                bits_of(&f64_view(
                    sim.planned_positions_ptr(),
                    sim.planned_positions_len()
                )),
                bits_of(&flat(replanner.planned_positions())),
                "{label}: the positions the order was last planned on"
            );
            let last = core.replans().len() as u32 - 1;
            let r = sim.replan(last).unwrap();
            let core_last = core.replans().last().unwrap();
            assert_eq!(get(&r, "step"), core_last.step, "{label}");
            assert_eq!(get(&r, "cause"), core_last.cause.name(), "{label}");
            assert_eq!(get(&r, "adopted"), core_last.adopted, "{label}");
            assert_eq!(
                get(&r, "solved_cost").as_f64().map(f64::to_bits),
                Some(core_last.solved_cost.to_bits()),
                "{label}"
            );
            fails_on(sim.replan(last + 1), Some("index"), "invalid index");
        }
    }
}

#[wasm_bindgen_test]
fn views_survive_memory_growth() {
    let sim = Simulation::fat(paper_params(), SEED).unwrap();
    let before = f64_view(sim.sheep_ptr(), sim.sheep_len());
    let snapshot = f64_view(sim.snapshot_ptr(), sim.snapshot_len());
    let old = buffer();
    // A 2000-sheep route problem holds a 2002² distance matrix (32 MB), and a block larger than the whole
    // current memory must grow it whatever earlier tests left behind.
    let big = RouteDesign::new(obj(&[("n", 2000.into())]), rls("reverse", 100), SEED).unwrap();
    let block = vec![1u8; old.byte_length() as usize + (1 << 20)];
    assert_eq!(
        old.byte_length(),
        0,
        "growth detaches the old buffer: views must be rebuilt"
    );
    assert_eq!(
        f64_view(sim.sheep_ptr(), sim.sheep_len()),
        before,
        "same pointer, new buffer, same data"
    );
    assert_eq!(f64_view(sim.snapshot_ptr(), sim.snapshot_len()), snapshot);
    assert_eq!(big.sheep_len(), 4000);
    assert_eq!(block[block.len() - 1], 1);
}

/// A route planned elsewhere (`plan_route`, what a worker runs) and handed to a design that never ran is the
/// CLI's run; a plan of another flock, or of the wrong shape, is refused.
#[wasm_bindgen_test]
fn simulation_from_a_plan_made_elsewhere_is_the_cli_run() {
    let params = obj(&[("n", 12.into()), ("density", 0.0012.into())]);
    let exact = obj(&[("solver", "exact".into())]);
    let design = RouteDesign::new(params.clone(), exact.clone(), SEED).unwrap();
    let plan = wasm::plan_route(params.clone(), exact.clone(), SEED).unwrap();
    let mut sim = Simulation::from_plan(&design, plan.clone(), JsValue::UNDEFINED).unwrap();
    assert_eq!(design.iteration(), 0.0, "the design itself did not run");
    sim.finish();
    let method = obj(&[("method", "proposed".into()), ("solver", exact.clone())]);
    let mut cli = Simulation::new(params.clone(), method, SEED).unwrap();
    cli.finish();
    for field in [
        "success",
        "steps",
        "distance",
        "route_cost",
        "route_initial_cost",
    ] {
        assert_eq!(
            summary_field(&sim, field),
            summary_field(&cli, field),
            "{field}"
        );
    }
    let other = wasm::plan_route(params.clone(), exact, "8").unwrap();
    fails_on(
        Simulation::from_plan(&design, other, JsValue::UNDEFINED),
        None,
        "invalid input: the plan was not made for this route design",
    );
    Reflect::delete_property(&plan.clone().into(), &"cost".into()).unwrap();
    fails_on(
        Simulation::from_plan(&design, plan, JsValue::UNDEFINED),
        Some("plan"),
        "invalid plan",
    );
}
