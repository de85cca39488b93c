//! The proposed method for several dogs (issue 25 item 3, docs/several-dogs.md), end to end: pinned team runs
//! (so a change to the split or to the team's guidance shows), the CLI's numbers, and the route split of a real
//! flock against the exact split.
//!
//! Produced by `sheepdog simulate --n 20 --rho 0.0012 --seed 7 --dogs M --method proposed --split S --json`.

#![cfg(not(target_arch = "wasm32"))]

use sheepdog::guidance::{Method, ProposedOptions};
use sheepdog::route::{exact_split, SplitObjective, TeamProblem};
use sheepdog::sim::{place, placement::dog_starts};
use sheepdog::{Params, World};

const SEED: u64 = 7;

/// One pinned team run: N = 20, ρ = 0.0012, seed 7, Reverse with 10 000 iterations, the rest Table 1.
struct PinnedTeam {
    dogs: usize,
    split: SplitObjective,
    success: bool,
    steps: u32,
    /// Σ_j J_j, bit for bit.
    distance: f64,
    /// The planned objective (the makespan or the sum), bit for bit.
    cost: f64,
    /// The number of sheep of each dog's route.
    sizes: &'static [usize],
}

const PINNED_TEAM: [PinnedTeam; 4] = [
    PinnedTeam {
        dogs: 2,
        split: SplitObjective::Makespan,
        success: true,
        steps: 249,
        distance: 1693.8110660175264,
        cost: 366.40144393963953,
        sizes: &[13, 7],
    },
    PinnedTeam {
        dogs: 2,
        split: SplitObjective::Sum,
        success: true,
        steps: 213,
        distance: 1956.7655823850962,
        cost: 538.2248403860962,
        sizes: &[20, 0],
    },
    PinnedTeam {
        dogs: 3,
        split: SplitObjective::Makespan,
        success: true,
        steps: 1844,
        distance: 32806.79202546225,
        cost: 279.6643616076075,
        sizes: &[4, 8, 8],
    },
    PinnedTeam {
        dogs: 3,
        split: SplitObjective::Sum,
        success: true,
        steps: 170,
        distance: 2896.900454849553,
        cost: 495.9599174649177,
        sizes: &[0, 0, 20],
    },
];

fn params(dogs: usize) -> Params {
    Params {
        dogs,
        ..Params::with_flock(20, 0.0012)
    }
}

fn proposed(split: SplitObjective) -> Method {
    Method::Proposed {
        solver: sheepdog::route::Solver::default(),
        options: ProposedOptions {
            split,
            ..ProposedOptions::default()
        },
    }
}

#[test]
fn pinned_team_runs() {
    for p in &PINNED_TEAM {
        let mut world = World::new(params(p.dogs), &proposed(p.split), SEED).unwrap();
        let s = world.run();
        let plan = world.team_plan().unwrap();
        let sizes: Vec<usize> = plan.routes.iter().map(Vec::len).collect();
        assert_eq!(
            (
                s.success,
                s.steps,
                s.distance.to_bits(),
                plan.cost.to_bits(),
                &sizes[..]
            ),
            (
                p.success,
                p.steps,
                p.distance.to_bits(),
                p.cost.to_bits(),
                p.sizes
            ),
            "M = {}, {}: got {s:?}, cost {}, sizes {sizes:?}",
            p.dogs,
            p.split,
            plan.cost
        );
        assert_eq!(world.route_count(), p.dogs);
    }
}

/// On a real settled flock small enough to enumerate, RLS's split is never better than the exact split.
#[test]
fn rls_on_a_flock_is_never_better_than_the_exact_split() {
    for dogs in [2, 3] {
        let params = Params {
            dogs,
            ..Params::with_flock(8, 0.002)
        };
        for seed in 1..4 {
            let flock = place(&params, seed).unwrap();
            let starts = dog_starts(&params, seed).unwrap();
            let problem =
                TeamProblem::new(starts.positions(), &flock.positions, params.goal).unwrap();
            for split in [SplitObjective::Makespan, SplitObjective::Sum] {
                let (_, best) = exact_split(&problem, split).unwrap();
                let world = World::new(params.clone(), &proposed(split), seed).unwrap();
                let plan = world.team_plan().unwrap();
                assert!(
                    plan.cost >= best.value(split) * (1.0 - 1e-12),
                    "M = {dogs}, seed {seed}, {split}"
                );
            }
        }
    }
}
