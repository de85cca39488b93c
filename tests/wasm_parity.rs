//! Native half of the native/wasm parity check: the constants pinned in `tests/web.rs` (which the browser test
//! asserts through the wasm bindings) must also be what the native build computes, bit for bit. If the model
//! changes on purpose, update `PINNED` in both files (the failure message prints the new values).

#![cfg(not(target_arch = "wasm32"))]

use sheepdog::guidance::{Method, ProposedOptions};
use sheepdog::route::{Operator, Plan, RouteProblem, RouteSearch, Solver};
use sheepdog::sim::place;
use sheepdog::{Params, World};

/// One pinned run: N = 20, ρ = 0.0012, seed 7, the rest Table 1.
struct Pinned {
    /// `fat`, or the proposed method's RLS operator.
    operator: Option<&'static str>,
    success: bool,
    steps: u32,
    /// J, compared bit for bit.
    distance: f64,
    /// W of the planned route, bit for bit (proposed only).
    route_cost: Option<f64>,
}

/// Identical to `PINNED` in `tests/web.rs`.
const PINNED: [Pinned; 3] = [
    Pinned {
        operator: Some("reverse"),
        success: true,
        steps: 534,
        distance: 1886.063176405976,
        route_cost: Some(473.27359483722626),
    },
    Pinned {
        operator: Some("jump"),
        success: true,
        steps: 396,
        distance: 1491.9020530693404,
        route_cost: Some(486.34285213441365),
    },
    Pinned {
        operator: None,
        success: false,
        steps: 10000,
        distance: 81280.87781758231,
        route_cost: None,
    },
];
const SEED: u64 = 7;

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
            "{name} {operator:?}: native gives {got:?}; update PINNED here and in tests/web.rs if the change is intended"
        );
    }
}

/// The page's path — the route search stepped in frame-sized batches, then `World::with_plan` — is the same
/// run as `World::new` (what the CLI does).
#[test]
fn stepped_design_then_herding_equals_one_call() {
    let params = Params::default();
    for op in Operator::ALL {
        let flock = place(&params, SEED).unwrap();
        let problem = RouteProblem::new(params.dog_start, &flock.positions, params.goal).unwrap();
        let mut search = RouteSearch::new(problem.clone(), Solver::paper(op), SEED).unwrap();
        search.record_trace(true);
        while !search.step(97).done {}
        let order = search.order().to_vec();
        let plan = Plan {
            cost: problem.cost(&order),
            order,
            initial_cost: search.initial_cost(),
            initial_order: search.initial_order().to_vec(),
        };
        let mut paged =
            World::with_plan(params.clone(), flock, plan, ProposedOptions::default()).unwrap();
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
