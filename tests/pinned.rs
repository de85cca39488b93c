//! Pinned runs: fixed seeds whose outcome is written down, so any change in the dynamics shows.
//!
//! The numbers are the literal model's (`--model paper`) at Table 1, produced by
//! `sheepdog simulate --method fat --n 10 --rho 0.001 --seed S --json` and
//! `sheepdog simulate --method proposed --operator reverse --n 20 --rho 0.0012 --seed S --json`.
#![cfg(not(target_arch = "wasm32"))]

use sheepdog::guidance::{Method, ProposedOptions};
use sheepdog::params::Params;
use sheepdog::route::{Operator, Solver};
use sheepdog::{Outcome, World};

fn assert_close(got: f64, want: f64) {
    assert!((got - want).abs() <= 1e-9 * want, "{got} vs pinned {want}");
}

#[test]
fn fat_pinned_successes_and_a_censored_run() {
    let p = Params::with_flock(10, 0.001);
    for (seed, steps, distance) in [
        (2, 540, 3146.0324207601057),
        (3, 310, 1709.428542481823),
        (6, 115, 614.7392896385371),
    ] {
        let mut w = World::fat(p.clone(), seed).unwrap();
        let s = w.run();
        assert!(s.success, "seed {seed}");
        assert_eq!(
            w.outcome(),
            Outcome::Success { k_end: steps },
            "seed {seed}"
        );
        assert_close(s.distance, distance);
    }
    let mut w = World::fat(p, 1).unwrap();
    let s = w.run();
    assert_eq!(w.outcome(), Outcome::Censored);
    assert_eq!(s.steps, 10_000);
    assert_close(s.distance, 81122.94897863535);
}

#[test]
fn proposed_reverse_pinned_on_the_papers_case() {
    let p = Params::with_flock(20, 0.0012);
    let method = Method::Proposed {
        solver: Solver::paper(Operator::Reverse),
        options: ProposedOptions::default(),
    };
    for (seed, steps, distance, w_route) in [
        (1, 253, 913.9421278223489, 419.0056905364557),
        (2, 400, 1485.064117522256, 467.883015520087),
        (3, 530, 1939.926632909948, 503.28451803992175),
    ] {
        let mut w = World::new(p.clone(), &method, seed).unwrap();
        let s = w.run();
        assert!(s.success, "seed {seed}");
        assert_eq!(s.steps, steps, "seed {seed}");
        assert_close(s.distance, distance);
        assert_close(w.plan().unwrap().cost, w_route);
    }
}
