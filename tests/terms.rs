//! The terms of the next step ([`StepTerms`]) against the step itself: at every k of real runs, the velocities,
//! the command, the phase and the join test that `StepTerms::compute` reports for the state at k are bit for bit
//! what `World::step` then does — for FAT and for the proposed method in each phase, under every model reading
//! and every option of the proposed method. Also: computing the terms allocates nothing once warm, and a route
//! design stepped one RLS iteration at a time is the same design.
#![cfg(not(target_arch = "wasm32"))]

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::collections::HashSet;

use glam::DVec2;
use sheepdog::guidance::{
    Fat, Guidance, JoinKind, Method, NearestScope, Phase, ProposedOptions, ReplanFrom,
    ReplanOptions, SwitchRule,
};
use sheepdog::params::{ModelOptions, ModelPreset, Params};
use sheepdog::route::{Operator, Solver};
use sheepdog::sim::terms::{DogTerm, SheepTerm};
use sheepdog::{Choice, Flock, Outcome, RouteDesign, StepTerms, World};

/// Counts the allocations of the current thread (tests run in parallel threads).
struct CountingAllocator;

thread_local! {
    static ALLOCATIONS: Cell<u64> = const { Cell::new(0) };
}

// SAFETY: every call is forwarded to the system allocator unchanged; the counter is a const-initialised
// thread-local `Cell` without a destructor, so touching it never allocates.
unsafe impl GlobalAlloc for CountingAllocator {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        ALLOCATIONS.with(|a| a.set(a.get() + 1));
        System.alloc(layout)
    }

    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        System.dealloc(ptr, layout);
    }

    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        ALLOCATIONS.with(|a| a.set(a.get() + 1));
        System.realloc(ptr, layout, new_size)
    }
}

#[global_allocator]
static GLOBAL: CountingAllocator = CountingAllocator;

fn allocations() -> u64 {
    ALLOCATIONS.with(Cell::get)
}

fn bits(v: DVec2) -> [u64; 2] {
    v.to_array().map(f64::to_bits)
}

/// What a checked run went through.
#[derive(Default)]
struct Seen {
    phases: HashSet<&'static str>,
    /// Join tests that passed, by kind.
    captures: u32,
    gathers: u32,
    /// Steps whose join moved the push point to the next destination before the dog moved.
    look_aheads: u32,
    steps: u32,
    /// Re-plans (and those adopted) of a re-planning run.
    replans: u32,
    adopted: u32,
}

/// Steps `world` up to `max` times; before each step computes the terms of the state at k and checks that the
/// step does exactly what they say.
fn check_run(mut world: World, max: u32) -> Seen {
    let mut terms = StepTerms::new();
    let mut seen = Seen::default();
    let n = world.sheep().len();
    for _ in 0..max {
        if world.outcome() != Outcome::Running {
            break;
        }
        terms.compute(&world);
        let k = world.k();
        assert_eq!(terms.k(), Some(k));
        let x = world.sheep().to_vec();
        let dog = world.dog();
        let joins = world.guidance().proposed().map_or(0, |p| p.joins().len());
        let replans = world.replans().len();
        let decision = *terms.decision().unwrap();
        world.step();
        if let Some(r) = world.replans().get(replans) {
            assert_eq!(r.step, k);
            seen.replans += 1;
            seen.adopted += u32::from(r.adopted);
        }

        let sheep = terms.sheep();
        assert_eq!(sheep.len(), n);
        for (i, (&v, &xi)) in sheep.velocities().iter().zip(&x).enumerate() {
            assert_eq!(bits(world.flock().velocities[i]), bits(v), "v_{i}[{k}]");
            assert_eq!(bits(world.sheep()[i]), bits(xi + v), "x_{i}[{}]", k + 1);
        }
        let vd = terms.dog().velocity;
        assert_eq!(bits(world.dog_velocity()), bits(vd), "v_d[{k}]");
        assert_eq!(bits(world.dog()), bits(dog + vd));
        assert_eq!(world.last_command(), terms.command(), "command at k = {k}");
        assert_eq!(Some(world.phase()), terms.phase(), "phase at k = {k}");
        seen.phases.insert(world.phase().name());
        seen.steps += 1;

        if let Some(p) = world.guidance().proposed() {
            assert_eq!(decision.nu, Some(p.nu()));
            assert_eq!(decision.destination, p.destination_sheep());
            let joined = p.joins().len() - joins;
            match decision.join {
                Some(t) if t.passed => {
                    assert_eq!(joined, 1, "the reported test passed at k = {k}");
                    let j = p.joins().last().unwrap();
                    assert_eq!((j.sheep, j.step), (t.candidate, k));
                    match t.kind {
                        JoinKind::Capture => {
                            seen.captures += 1;
                            assert_eq!(t.distance, x[t.candidate].distance(dog));
                            assert!(t.distance <= t.radius);
                        }
                        JoinKind::Gather => {
                            seen.gathers += 1;
                            assert!(t.distance <= t.radius);
                        }
                    }
                    // The command already aims at the next destination (or drives), not at the sheep joining.
                    if decision.phase == Phase::Gather {
                        assert_ne!(decision.destination, Some(t.candidate));
                        assert_eq!(
                            decision.command.push_point,
                            x[decision.destination.unwrap()]
                        );
                        seen.look_aheads += 1;
                    }
                }
                Some(t) => {
                    assert_eq!(joined, 0, "the reported test failed at k = {k}");
                    assert!(t.distance >= t.radius);
                    if t.kind == JoinKind::Gather {
                        // The distance is the maximum over I, attained by `farthest`.
                        let dest = x[t.candidate];
                        let max = p
                            .gathered()
                            .iter()
                            .map(|&i| x[i].distance(dest))
                            .fold(0.0, f64::max);
                        assert_eq!(t.distance, max);
                        assert_eq!(x[t.farthest].distance(dest), max);
                    }
                }
                None => assert_eq!(joined, 0),
            }
        } else {
            assert_eq!((decision.nu, decision.join), (None, None));
        }
    }
    seen
}

fn proposed(operator: Operator, options: ProposedOptions) -> Method {
    Method::Proposed {
        solver: Solver::paper(operator),
        options,
    }
}

fn with_model(params: &Params, preset: ModelPreset) -> Params {
    Params {
        model: ModelOptions::preset(preset),
        ..params.clone()
    }
}

#[test]
fn fat_terms_are_the_step_under_every_model_reading() {
    for &preset in ModelPreset::ALL {
        // N = 20 (all-pairs search) and N = 150 (the grid).
        for (n, steps) in [(20, 400), (150, 40)] {
            let params = with_model(&Params::with_flock(n, 0.0012), preset);
            let seen = check_run(World::fat(params, 7).unwrap(), steps);
            assert_eq!(seen.phases, HashSet::from(["fat"]));
        }
    }
}

#[test]
fn proposed_terms_are_the_step_in_every_phase() {
    // The pinned run (N = 20, ρ = 0.0012, seed 7, Reverse) succeeds in 534 steps through all three phases.
    let params = Params::with_flock(20, 0.0012);
    for switch in [SwitchRule::AllJoined, SwitchRule::Pseudocode] {
        for nearest in [NearestScope::Gathered, NearestScope::All] {
            let options = ProposedOptions {
                switch,
                nearest,
                ..ProposedOptions::default()
            };
            let world =
                World::new(params.clone(), &proposed(Operator::Reverse, options), 7).unwrap();
            let seen = check_run(world, 10_000);
            assert_eq!(
                seen.phases,
                HashSet::from(["approach", "gather", "drive"]),
                "{options:?}"
            );
            assert_eq!(seen.captures, 1, "{options:?}");
            if switch == SwitchRule::AllJoined {
                assert_eq!(seen.gathers, 19, "{options:?}");
            } else {
                // The dog drives once 19 have joined; π_20 may still join while it drives.
                assert!((18..=19).contains(&seen.gathers), "{options:?}");
            }
            assert!(seen.look_aheads >= 17, "{options:?}: {}", seen.look_aheads);
        }
    }
}

#[test]
fn proposed_terms_are_the_step_under_every_model_reading() {
    let params = Params {
        max_steps: 1500,
        ..Params::with_flock(15, 0.001)
    };
    for &preset in ModelPreset::ALL {
        for op in [Operator::Jump, Operator::Exchange] {
            let method = proposed(op, ProposedOptions::default());
            let world = World::new(with_model(&params, preset), &method, 3).unwrap();
            let seen = check_run(world, 1500);
            assert!(seen.phases.contains("gather"), "{preset} {op}");
            assert!(seen.captures == 1 && seen.gathers > 0, "{preset} {op}");
        }
    }
}

#[test]
fn replanning_terms_are_the_step_across_re_plans() {
    // A step that re-plans re-orders the route after its join test and before its command: the terms show the
    // command of the re-planned order.
    let params = Params::with_flock(20, 0.0012);
    let triggers = [
        (Some(25), None, ReplanFrom::Dog),
        (None, Some(5.0), ReplanFrom::Destination),
        (Some(60), Some(10.0), ReplanFrom::Dog),
    ];
    // lab-dog: its averaged repulsion ranges over I, which a re-plan's look-ahead must see as the step does.
    for preset in [
        ModelPreset::Paper,
        ModelPreset::RawCapped,
        ModelPreset::LabDog,
    ] {
        for (every, drift, from) in triggers {
            let method = Method::Replan {
                solver: Solver::paper(Operator::Reverse).with_iterations(2000),
                options: ProposedOptions::default(),
                replan: ReplanOptions { every, drift, from },
            };
            let world = World::new(with_model(&params, preset), &method, 7).unwrap();
            let seen = check_run(world, 3000);
            assert!(
                seen.phases.contains("gather"),
                "{preset} {every:?} {drift:?}"
            );
            assert!(
                seen.replans > 0 && seen.adopted > 0,
                "{preset} {every:?} {drift:?}: {} re-plans, {} adopted",
                seen.replans,
                seen.adopted
            );
        }
    }
}

#[test]
fn a_finished_run_shows_the_forced_step() {
    // Success at k = 0 (the flock starts in the goal): `step` does nothing, `force_step` moves by the terms.
    let flock = Flock::at_rest(vec![
        DVec2::new(1.0, 1.0),
        DVec2::new(2.0, -1.5),
        DVec2::new(-3.0, 0.5),
    ]);
    let mut world = World::from_flock(Params::default(), flock, Guidance::Fat(Fat)).unwrap();
    assert!(matches!(world.outcome(), Outcome::Success { k_end: 0 }));
    let mut terms = StepTerms::new();
    terms.compute(&world);
    let x = world.sheep().to_vec();
    assert!(!world.step());
    assert_eq!(world.sheep(), x.as_slice());
    world.force_step();
    for (i, &v) in terms.sheep().velocities().iter().enumerate() {
        assert_eq!(bits(world.sheep()[i]), bits(x[i] + v));
    }
    assert_eq!(bits(world.dog_velocity()), bits(terms.dog().velocity));
}

#[test]
fn neighbours_and_equations_of_a_real_flock() {
    let world = World::fat(Params::with_flock(200, 0.0012), 4).unwrap();
    let mut terms = StepTerms::new();
    terms.compute(&world);
    let counts = terms.sheep().neighbour_counts().to_vec();
    let r = world.params().interaction_radius;
    for (i, &count) in counts.iter().enumerate() {
        let list = terms.neighbours_of(&world, i).unwrap().to_vec();
        assert_eq!(list.len(), count as usize, "sheep {i}");
        for &j in &list {
            assert!(world.sheep()[j as usize].distance(world.sheep()[i]) <= r);
        }
        assert_eq!(terms.neighbour_list(), list.as_slice());
    }
    assert!(
        counts.iter().any(|&c| c > 3),
        "a settled flock has neighbours"
    );
    let e = terms.neighbours_of(&world, 200).unwrap_err();
    assert_eq!(e.field(), Some("sheep"));
    assert_eq!(
        terms.dog_equation(DogTerm::Push),
        14,
        "FAT pushes from the goal"
    );
    // The weighted terms are the unweighted ones times Table 1's gains.
    let law = terms.sheep().law().unwrap();
    for &t in SheepTerm::ALL {
        assert_eq!(
            terms.sheep().weighted_term(17, t),
            t.gain(law) * terms.sheep().term(17, t)
        );
    }
}

#[test]
fn the_push_term_is_eq_26_in_the_gather() {
    let params = Params::with_flock(20, 0.0012);
    let method = proposed(Operator::Reverse, ProposedOptions::default());
    let mut world = World::new(params, &method, 7).unwrap();
    let mut terms = StepTerms::new();
    let mut saw = HashSet::new();
    while world.step() {
        terms.compute(&world);
        let eq = terms.dog_equation(DogTerm::Push);
        assert_eq!(eq == 26, terms.phase() == Some(Phase::Gather));
        if eq == 26 {
            let dest = terms.decision().unwrap().destination.unwrap();
            assert_eq!(terms.command().unwrap().push_point, world.sheep()[dest]);
        }
        saw.insert(eq);
    }
    assert_eq!(saw, HashSet::from([14, 26]));
}

#[test]
fn computing_terms_allocates_nothing_once_warm() {
    // Warm = the buffers have held this N once. (The neighbour search's candidate list also grows, to the largest
    // neighbourhood met so far, exactly as in a step; a second call on the same state meets no larger one.)
    for (n, method) in [
        (2000, Method::Fat),
        (
            300,
            Method::Proposed {
                solver: Solver::paper(Operator::Reverse).with_iterations(500),
                options: ProposedOptions::default(),
            },
        ),
    ] {
        let mut world = World::new(Params::with_flock(n, 0.0012), &method, 7).unwrap();
        let mut terms = StepTerms::new();
        for k in 0..5 {
            terms.compute(&world);
            let _ = terms.neighbours_of(&world, k).unwrap();
            let before = allocations();
            terms.compute(&world);
            let _ = terms.neighbours_of(&world, k).unwrap();
            assert_eq!(allocations(), before, "N = {n}, k = {}", world.k());
            world.step();
        }
    }
}

#[test]
fn a_design_stepped_one_move_at_a_time_is_world_new() {
    let params = Params::with_flock(12, 0.001);
    for &op in Operator::ALL {
        let solver = Solver::Rls {
            operator: op,
            iterations: 700,
        };
        let mut design = RouteDesign::new(params.clone(), solver, 9).unwrap();
        design.record_trace(true);
        let mut kept = 0;
        let mut rejected = 0;
        while let Some(s) = design.step_one() {
            let c = s.candidate.unwrap();
            if c.kept {
                kept += 1;
            } else {
                rejected += 1;
            }
            assert_eq!(s.progress.accepted, kept);
            // And a batch now and then: still the same search.
            if s.progress.iteration == 350 {
                let p = design.step(50);
                kept = p.accepted;
            }
        }
        assert!(kept > 0 && rejected > 0);
        let options = ProposedOptions::default();
        let mut batch = RouteDesign::new(params.clone(), solver, 9).unwrap();
        batch.record_trace(true);
        batch.finish();
        assert_eq!(design.search().trace(), batch.search().trace());
        assert_eq!(design.search().state(), batch.search().state());
        let mut direct =
            World::new(params.clone(), &Method::Proposed { solver, options }, 9).unwrap();
        let mut stepped = design.into_world(options).unwrap();
        assert_eq!(stepped.plan(), direct.plan());
        assert_eq!(stepped.run(), direct.run());
    }
}

#[test]
fn step_one_of_a_warm_search_allocates_nothing() {
    let mut design = RouteDesign::new(Params::with_flock(50, 0.001), Solver::default(), 2).unwrap();
    design.step_one();
    let before = allocations();
    for _ in 0..200 {
        design.step_one().unwrap();
    }
    assert_eq!(allocations(), before);
}

/// The route split's RLS (several dogs) evaluates and applies its moves without allocating, trace included.
#[test]
fn a_warm_split_search_allocates_nothing() {
    use sheepdog::route::{SplitObjective, SplitSearch, TeamProblem};
    let sheep: Vec<DVec2> = (0..40)
        .map(|k| {
            DVec2::new(
                f64::from(k * 37 % 23) * 5.0,
                f64::from(k * 53 % 19) * 7.0 - 40.0,
            )
        })
        .collect();
    let starts = [
        DVec2::new(-30.0, 50.0),
        DVec2::new(30.0, -50.0),
        DVec2::new(50.0, 30.0),
    ];
    let problem = TeamProblem::new(&starts, &sheep, DVec2::ZERO).unwrap();
    for &op in Operator::ALL {
        for objective in SplitObjective::ALL {
            let mut search = SplitSearch::new(problem.clone(), op, 3000, *objective, 1);
            search.record_trace(true);
            search.step(1);
            let before = allocations();
            let p = search.step(2000);
            assert_eq!(allocations(), before, "{op} {objective}");
            assert!(p.accepted > 0);
        }
    }
}

/// Several dogs (issue 25): at every k, each dog's terms and command and every sheep's velocity are what the step
/// then does, under both FAT rules and both flight combinations and every model reading; stepping and computing
/// the terms allocate nothing once warm.
#[test]
fn team_terms_are_the_step_and_allocate_nothing() {
    use sheepdog::params::{FatDogs, FlightCombine};
    for &preset in ModelPreset::ALL {
        for (m, fat_dogs, flight_combine) in [
            (2, FatDogs::Shared, FlightCombine::Sum),
            (3, FatDogs::Partitioned, FlightCombine::Mean),
            (8, FatDogs::Partitioned, FlightCombine::Sum),
        ] {
            let params = Params {
                dogs: m,
                fat_dogs,
                flight_combine,
                ..with_model(&Params::with_flock(40, 0.001), preset)
            };
            let world = World::new(params, &Method::Fat, 5).unwrap();
            assert_eq!(world.dogs().len(), m);
            check_team_run(world, 60, &format!("{preset}, M = {m}"));
        }
    }
}

/// Steps a world of several dogs up to `max` times, checking at every k that each dog's terms and command and
/// every sheep's velocity are what the step then does, and that stepping and computing the terms allocate
/// nothing once warm. Returns the world.
fn check_team_run(mut world: World, max: u32, label: &str) -> World {
    let m = world.dogs().len();
    let mut terms = StepTerms::new();
    for k in 0..max {
        if world.outcome() != Outcome::Running {
            break;
        }
        terms.compute(&world);
        let before = allocations();
        terms.compute(&world);
        let dogs = *world.dogs();
        let x = world.sheep().to_vec();
        let warm = k > 0;
        let counted = allocations();
        world.step();
        if warm {
            assert_eq!(
                allocations(),
                counted,
                "a step allocates ({label}, k = {k})"
            );
        }
        assert_eq!(counted - before, 1, "only the copy of the sheep allocates");
        assert_eq!(terms.dogs().len(), m);
        assert_eq!(world.last_commands(), terms.commands(), "{label}, k = {k}");
        for (j, t) in terms.dogs().iter().enumerate() {
            assert_eq!(bits(world.dogs().velocities()[j]), bits(t.velocity));
            assert_eq!(
                bits(world.dogs().positions()[j]),
                bits(dogs.positions()[j] + t.velocity)
            );
            assert_eq!(
                world.dogs().distances()[j].to_bits(),
                (dogs.distances()[j] + t.velocity.length()).to_bits()
            );
        }
        for (i, &v) in terms.sheep().velocities().iter().enumerate() {
            assert_eq!(bits(world.flock().velocities[i]), bits(v), "v_{i}[{k}]");
            assert_eq!(bits(world.sheep()[i]), bits(x[i] + v));
        }
        assert_eq!(world.distance(), world.dogs().total_distance());
    }
    world
}

/// The proposed method for several dogs (issue 25 item 3): the terms are the step in every phase of every dog,
/// while it helps and while it rests, under both split objectives, and nothing allocates once warm.
#[test]
fn team_proposed_terms_are_the_step() {
    use sheepdog::guidance::TeamHome;
    use sheepdog::route::SplitObjective;
    let mut phases = std::collections::HashSet::new();
    let mut rested = false;
    for (m, split, home, seed) in [
        (2, SplitObjective::Makespan, TeamHome::Help, 1),
        (3, SplitObjective::Sum, TeamHome::Help, 2),
        (3, SplitObjective::Makespan, TeamHome::Rest, 3),
        (4, SplitObjective::Sum, TeamHome::Rest, 4),
    ] {
        let params = Params {
            dogs: m,
            ..Params::with_flock(12, 0.002)
        };
        let options = ProposedOptions {
            split,
            home,
            ..ProposedOptions::default()
        };
        let solver = Solver::Rls {
            operator: Operator::Reverse,
            iterations: 2000,
        };
        let world = World::new(params, &Method::Proposed { solver, options }, seed).unwrap();
        let label = format!("M = {m}, {split}, {home}");
        // Follow each dog's phase through the run (the helper steps it; here the phases are sampled after).
        let mut w = world.clone();
        while w.step() {
            let t = w.guidance().team().unwrap();
            for j in 0..m {
                if let Some(d) = t.dog(j) {
                    phases.insert(d.phase());
                }
            }
            rested |= w.resting().iter().any(|&r| r);
        }
        let done = check_team_run(world, u32::MAX, &label);
        assert_eq!(done.summary(), w.summary(), "{label}");
    }
    for p in [Phase::Approach, Phase::Gather, Phase::Drive] {
        assert!(phases.contains(&p), "{p:?} never seen");
    }
    assert!(rested, "no dog ever rested");
}

/// With one dog, `flight_combine` and `fat_dogs` change nothing: the run is the default one bit for bit.
#[test]
fn one_dog_ignores_the_team_options() {
    use sheepdog::params::{FatDogs, FlightCombine};
    for &preset in ModelPreset::ALL {
        let base = with_model(&Params::with_flock(20, 0.001), preset);
        let mut plain = World::new(base.clone(), &Method::Fat, 3).unwrap();
        let mut optioned = World::new(
            Params {
                flight_combine: FlightCombine::Mean,
                fat_dogs: FatDogs::Partitioned,
                ..base
            },
            &Method::Fat,
            3,
        )
        .unwrap();
        assert_eq!(plain.run(), optioned.run());
        assert_eq!(plain.dog_trail(), optioned.dog_trail());
        assert_eq!(plain.sheep(), optioned.sheep());
    }
}
