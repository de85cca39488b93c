//! Native half of the native/wasm parity check: the constants pinned in `tests/web/` (which the browser test
//! asserts through the wasm bindings) must also be what the native build computes, bit for bit. If the model
//! changes on purpose, update `PINNED` in both files (the failure message prints the new values).

#![cfg(not(target_arch = "wasm32"))]

use sheepdog::guidance::{Method, ProposedOptions, ReplanOptions, StrombomOptions};
use sheepdog::params::DogStart;
use sheepdog::route::{Operator, Solver};
use sheepdog::{Choice, Params, RouteDesign, World};

#[path = "common/pinned.rs"]
mod pinned;
use pinned::{Pinned, PinnedReplan, PINNED, PINNED_REPLAN, PINNED_STROMBOM, SEED};

fn method(operator: Option<&str>) -> Method {
    match operator {
        Some(op) => Method::Proposed {
            solver: Solver::paper(op.parse::<Operator>().unwrap()),
            options: ProposedOptions::default(),
        },
        None => Method::Fat,
    }
}

#[test]
fn native_results_equal_the_constants_pinned_for_wasm() {
    for Pinned {
        operator,
        success,
        steps,
        distance,
        route_cost: cost,
    } in PINNED
    {
        let name = if operator.is_some() {
            "proposed"
        } else {
            "fat"
        };
        let mut world = World::new(Params::default(), &method(operator), SEED).unwrap();
        let s = world.run();
        let got = (s.success, s.steps, s.distance, world.plan().map(|p| p.cost));
        assert_eq!(
            (s.success, s.steps, s.distance.to_bits(), got.3.map(f64::to_bits)),
            (success, steps, distance.to_bits(), cost.map(f64::to_bits)),
            "{name} {operator:?}: native gives {got:?}; update PINNED here and in tests/web/ if the change is intended"
        );
    }
}

/// The re-planning runs pinned for wasm, natively: in one call, and the page's way (the design stepped in
/// batches, then the re-planning world).
#[test]
fn native_re_planning_equals_the_constants_pinned_for_wasm() {
    for PinnedReplan {
        random_start,
        dog_start,
        success,
        steps,
        distance,
        route_cost,
        replan_steps,
    } in PINNED_REPLAN
    {
        let params = Params {
            dog_start_mode: if random_start {
                DogStart::Random
            } else {
                DogStart::Fixed
            },
            ..Params::default()
        };
        let solver = Solver::paper(Operator::Reverse);
        let m = Method::Replan {
            solver,
            options: ProposedOptions::default(),
            replan: ReplanOptions::recommended(),
        };
        let mut direct = World::new(params.clone(), &m, SEED).unwrap();
        let mut design = RouteDesign::new(params, solver, SEED).unwrap();
        while !design.step(997).done {}
        let mut paged = design
            .to_replanning_world(ProposedOptions::default(), ReplanOptions::recommended())
            .unwrap();
        for w in [&mut direct, &mut paged] {
            let start = w.dog();
            let s = w.run();
            let got: Vec<u32> = w.replans().iter().map(|r| r.step).collect();
            assert_eq!(
                (
                    [start.x.to_bits(), start.y.to_bits()],
                    s.success,
                    s.steps,
                    s.distance.to_bits(),
                    w.plan().unwrap().cost.to_bits(),
                    &got[..]
                ),
                (
                    dog_start.map(f64::to_bits),
                    success,
                    steps,
                    distance.to_bits(),
                    route_cost.to_bits(),
                    replan_steps
                ),
                "random start {random_start}: native gives {start:?} {s:?} W {:?} re-plans {got:?}; update \
                 PINNED_REPLAN if the change is intended",
                w.plan().unwrap().cost
            );
        }
    }
}

/// The page's path — the route design stepped in frame-sized batches, then turned into the world — is the same
/// run as `World::new` (what the CLI does).
#[test]
fn stepped_design_then_herding_equals_one_call() {
    let params = Params::default();
    for &op in Operator::ALL {
        let mut design = RouteDesign::new(params.clone(), Solver::paper(op), SEED).unwrap();
        design.record_trace(true);
        while !design.step(97).done {}
        let mut paged = design.to_world(ProposedOptions::default()).unwrap();
        let mut direct = World::new(params.clone(), &method(Some(op.name())), SEED).unwrap();
        let (a, b) = (paged.run(), direct.run());
        assert_eq!(
            (a.success, a.steps, a.distance.to_bits()),
            (b.success, b.steps, b.distance.to_bits()),
            "{op}"
        );
        assert_eq!(paged.plan(), direct.plan(), "{op}");
    }
}

/// The invariant the bindings' kept W relies on (`sheepdog::wasm::RouteDesign` recomputes W only when the
/// accepted count moved): whatever the solver and the batch sizes, the reported order changes only with an
/// accepted move, round or solve, and the recomputed W of the plan is that of the reported order.
#[test]
fn the_reported_order_changes_only_with_the_accepted_count() {
    let params = Params::with_flock(30, 0.0012);
    let solvers = [
        Solver::paper(Operator::Exchange),
        Solver::paper(Operator::Jump),
        Solver::paper(Operator::Reverse),
        Solver::TwoOpt { restarts: 300 },
        Solver::Exact,
    ];
    for solver in solvers {
        let params = if solver == Solver::Exact {
            Params::with_flock(12, 0.0012)
        } else {
            params.clone()
        };
        let mut design = RouteDesign::new(params, solver, SEED).unwrap();
        let (mut order, mut accepted) = (design.search().order().to_vec(), 0);
        for batch in [1, 3, 10, 1, 50, 200, 7].into_iter().cycle() {
            let progress = design.step(batch);
            let search = design.search();
            if progress.accepted == accepted {
                assert_eq!(
                    search.order(),
                    order,
                    "{solver:?}: the order moved without an accepted move"
                );
            }
            assert_eq!(
                search.plan().cost.to_bits(),
                search.problem().cost(search.order()).to_bits(),
                "{solver:?}"
            );
            (order, accepted) = (search.order().to_vec(), progress.accepted);
            if progress.done {
                break;
            }
        }
    }
}

/// The producer identity is the same on both targets: the pinned `config_hash` of each reading, and the bytes of
/// a tiny sweep's runs CSV (which `tests/web/` writes in the browser).
#[test]
fn config_hashes_and_a_runs_csv_equal_the_constants_pinned_for_wasm() {
    use pinned::{paper_config, tiny_sweep_csv, CONFIG_HASHES, TINY_SWEEP_CSV_DIGEST};
    use sheepdog::experiment::identity::fnv1a64;
    for (model, hash) in CONFIG_HASHES {
        let got = paper_config(model).hash();
        assert_eq!(
            got.0, hash,
            "{model}: config_hash {got}; update CONFIG_HASHES in tests/common/pinned.rs only if the settings \
             changed on purpose (and regenerate www/figures/*/runs.csv)"
        );
    }
    let csv = tiny_sweep_csv();
    assert_eq!(
        fnv1a64(csv.as_bytes()),
        TINY_SWEEP_CSV_DIGEST,
        "the tiny sweep's CSV changed:\n{csv}"
    );
    // Without the team's columns (one dog: 1, empty, empty, max_distance = distance) it is the CSV of before.
    for l in csv.lines().skip(1) {
        let f: Vec<&str> = l.split(',').collect();
        assert_eq!((f[12], f[13], f[15]), ("1", "", ""), "{l}");
        assert_eq!(f[21], f[20], "{l}");
    }
    let one_dog = sheepdog::experiment::record::to_one_dog_layout(&csv);
    assert!(one_dog.starts_with(sheepdog::experiment::record::HEADER_ONE_DOG));
    assert_eq!(
        fnv1a64(one_dog.as_bytes()),
        pinned::TINY_SWEEP_ONE_DOG_LAYOUT_DIGEST,
        "the tiny sweep's runs changed:\n{csv}"
    );
}

/// The page's off-thread planning: a plan made on another copy of the design (as a Web Worker makes it), handed
/// to the design that never ran, gives the CLI's run bit for bit; a plan of another flock is refused.
#[test]
fn a_plan_made_elsewhere_gives_the_cli_run() {
    // N = 14 keeps Held–Karp quick in the test profile.
    let params = Params::with_flock(14, 0.0012);
    let options = ProposedOptions::default();
    let solvers = [
        Solver::Exact,
        Solver::TwoOpt { restarts: 40 },
        Solver::paper(Operator::Reverse),
    ];
    for solver in solvers {
        let design = RouteDesign::new(params.clone(), solver, SEED).unwrap();
        let mut elsewhere = RouteDesign::new(params.clone(), solver, SEED).unwrap();
        elsewhere.finish();
        let plan = elsewhere.search().plan();
        let mut paged = design.to_world_with(plan.clone(), options).unwrap();
        let mut cli =
            World::new(params.clone(), &Method::Proposed { solver, options }, SEED).unwrap();
        let (a, b) = (paged.run(), cli.run());
        assert_eq!(
            (a.success, a.steps, a.distance.to_bits()),
            (b.success, b.steps, b.distance.to_bits()),
            "{solver}"
        );
        assert_eq!(paged.plan(), cli.plan());

        // Refused: another seed's plan, a reordered plan with the old W, a sheep twice.
        let mut other = RouteDesign::new(params.clone(), solver, SEED + 1).unwrap();
        other.finish();
        assert!(design
            .to_world_with(other.search().plan(), options)
            .is_err());
        let mut swapped = plan.clone();
        swapped.order.swap(0, 1);
        assert!(design.to_world_with(swapped, options).is_err());
        let mut twice = plan.clone();
        twice.order[1] = twice.order[0];
        assert!(design.to_world_with(twice, options).is_err());
    }
}

/// Strömbom's dog pinned for wasm, natively: the same run, and the same run twice (deterministic).
#[test]
fn native_strombom_equals_the_constant_pinned_for_wasm() {
    let m = Method::Strombom {
        options: StrombomOptions::default(),
    };
    let p = PINNED_STROMBOM;
    for _ in 0..2 {
        let s = World::new(Params::default(), &m, SEED).unwrap().run();
        assert_eq!(
            (s.success, s.steps, s.distance.to_bits()),
            (p.success, p.steps, p.distance.to_bits()),
            "strombom: native gives {s:?}; update PINNED_STROMBOM in tests/common/pinned.rs if intended"
        );
    }
}
