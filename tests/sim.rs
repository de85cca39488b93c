//! Integration and property tests of the model (section 2): determinism, neighbour search, finiteness, J and
//! censoring. (The pinned runs that show any change in the dynamics are in `tests/pinned.rs` and, shared with the
//! browser tests, `tests/common/pinned.rs`.)
#![cfg(not(target_arch = "wasm32"))]

use glam::DVec2;
use proptest::prelude::*;
use sheepdog::guidance::{Fat, Guidance};
use sheepdog::params::{Alignment, ModelOptions, Params};
use sheepdog::sim::flock::SheepLaw;
use sheepdog::sim::grid::{NeighbourGrid, SearchMode};
use sheepdog::sim::{Flock, FlockDynamics};
use sheepdog::{Outcome, World};

/// FNV-1a over the bit patterns of every sheep and dog coordinate after every step.
fn trajectory_hash(params: &Params, seed: u64, steps: u32) -> u64 {
    let mut w = World::fat(params.clone(), seed).unwrap();
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    let mut eat = |x: f64| {
        for b in x.to_bits().to_le_bytes() {
            h = (h ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3);
        }
    };
    for _ in 0..steps {
        w.step();
        for p in w.sheep() {
            eat(p.x);
            eat(p.y);
        }
        eat(w.dog().x);
        eat(w.dog().y);
    }
    h
}

#[test]
fn same_seed_same_trajectory_different_seed_different() {
    let p = Params::with_flock(30, 0.001);
    let a = trajectory_hash(&p, 11, 300);
    assert_eq!(a, trajectory_hash(&p, 11, 300));
    assert_ne!(a, trajectory_hash(&p, 12, 300));
}

#[test]
fn grid_and_all_pairs_give_the_same_trajectory() {
    // The flock is big enough for the automatic search to use the grid.
    let p = Params::with_flock(400, 0.001);
    let flock = sheepdog::sim::place(&p, 4).unwrap();
    let mut a = flock.clone();
    let mut b = flock;
    let mut da = FlockDynamics::with_search(&p, SearchMode::AllPairs);
    let mut db = FlockDynamics::with_search(&p, SearchMode::Grid);
    for _ in 0..50 {
        da.step(&mut a, Some(p.dog_start));
        db.step(&mut b, Some(p.dog_start));
    }
    assert_eq!(a, b);
}

fn arb_flock(max_n: usize, spread: f64) -> impl Strategy<Value = (Vec<DVec2>, Vec<DVec2>)> {
    (1..max_n).prop_flat_map(move |n| {
        (
            prop::collection::vec(
                (-spread..spread, -spread..spread).prop_map(|(x, y)| DVec2::new(x, y)),
                n,
            ),
            prop::collection::vec(
                (-3.0..3.0f64, -3.0..3.0f64).prop_map(|(x, y)| DVec2::new(x, y)),
                n,
            ),
        )
    })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 64, ..ProptestConfig::default() })]

    /// The grid's Boids terms equal the all-pairs loop's on random flocks (to 1e-12; in fact bit for bit).
    #[test]
    fn grid_forces_equal_all_pairs((pos, prev) in arb_flock(300, 150.0), radius in 0.5..40.0f64, raw in any::<bool>()) {
        let params = Params { interaction_radius: radius, ..Params::default() };
        let mut law = SheepLaw::from_params(&params);
        if raw { law.alignment = Alignment::Raw; }
        let (mut a, mut b) = (Vec::new(), Vec::new());
        NeighbourGrid::new(SearchMode::AllPairs).boids_terms(&law, &pos, &prev, &mut a);
        NeighbourGrid::new(SearchMode::Grid).boids_terms(&law, &pos, &prev, &mut b);
        for (x, y) in a.iter().zip(&b) {
            prop_assert_eq!(x.neighbours, y.neighbours);
            for (u, v) in [(x.separation, y.separation), (x.alignment, y.alignment), (x.cohesion, y.cohesion)] {
                prop_assert!((u - v).length() <= 1e-12 * (1.0 + u.length()));
            }
        }
        prop_assert_eq!(a, b);
    }

    /// Random valid parameters and flocks: 1,000 steps, every coordinate stays finite.
    #[test]
    fn long_runs_stay_finite(
        (pos, prev) in arb_flock(40, 120.0),
        ks in (0.0..300.0f64, 0.0..2.0f64, 0.0..5.0f64, 0.0..1500.0f64),
        kd in (0.0..30.0f64, 0.0..3000.0f64, 0.0..10.0f64),
        radius in 0.0..50.0f64,
        dog in (-150.0..150.0f64, -150.0..150.0f64),
        raw in any::<bool>(),
        cap in prop::option::of(0.1..50.0f64),
    ) {
        let model = ModelOptions { alignment: if raw { Alignment::Raw } else { Alignment::Unit }, step_cap: cap, ..ModelOptions::paper() };
        let params = Params {
            n: pos.len(),
            k_separation: ks.0, k_alignment: ks.1, k_cohesion: ks.2, k_flight: ks.3,
            k_attraction: kd.0, k_repulsion: kd.1, k_goal_repulsion: kd.2,
            interaction_radius: radius, dog_start: DVec2::new(dog.0, dog.1), max_steps: 1000, model,
            ..Params::default()
        };
        let mut w = World::from_flock(params, Flock { positions: pos, velocities: prev }, Guidance::Fat(Fat)).unwrap();
        for _ in 0..1000 {
            w.force_step();
            prop_assert!(w.sheep().iter().all(|p| p.is_finite()), "sheep at step {}", w.k());
            prop_assert!(w.dog().is_finite(), "dog at step {}", w.k());
            prop_assert!(w.distance().is_finite());
        }
    }
}

#[test]
fn every_step_moves_the_dog_by_the_fat_law() {
    // J is the sum of the dog's step lengths (eq. 9), recomputed from the trail.
    let mut w = World::fat(Params::default(), 3).unwrap();
    w.advance(200);
    let trail = w.dog_trail();
    let j: f64 = trail.windows(2).map(|s| (s[1] - s[0]).length()).sum();
    assert!((j - w.distance()).abs() <= 1e-9 * j.max(1.0));
    assert_eq!(trail.len() as u32, w.k() + 1);
    assert_eq!(w.distance_trail().len(), trail.len());
}

#[test]
fn n_10000_runs() {
    let p = Params::with_flock(10_000, 0.001);
    let mut w = World::fat(p, 1).unwrap();
    w.advance(3);
    assert_eq!(w.k(), 3);
    assert!(w.sheep().iter().all(|x| x.is_finite()));
}

#[test]
fn censoring_is_a_failure_not_an_error() {
    let p = Params {
        max_steps: 20,
        ..Params::with_flock(30, 0.0006)
    };
    let mut w = World::fat(p, 1).unwrap();
    let s = w.run();
    assert_eq!(w.outcome(), Outcome::Censored);
    assert!(!s.success);
    assert_eq!(s.steps, 20);
}
