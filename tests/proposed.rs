//! The proposed guidance (section 3.2) on real runs: phase order, joins, Operation B, same flock as FAT.
#![cfg(not(target_arch = "wasm32"))]

use sheepdog::guidance::{Method, NearestScope, Phase, ProposedOptions, SwitchRule};
use sheepdog::params::Params;
use sheepdog::route::{Operator, Solver};
use sheepdog::{Outcome, World};

fn proposed(operator: Operator, options: ProposedOptions) -> Method {
    Method::Proposed {
        solver: Solver::paper(operator),
        options,
    }
}

fn phase_rank(p: Phase) -> u8 {
    match p {
        Phase::Approach => 0,
        Phase::Gather => 1,
        Phase::Drive => 2,
        Phase::Fat | Phase::Strombom => panic!("a proposed run never reports the {p} phase"),
    }
}

/// Steps a run to the end, checking the invariants of Algorithm 1 after every step.
fn check_invariants(params: &Params, method: &Method, seed: u64) -> World {
    let mut w = World::new(params.clone(), method, seed).unwrap();
    let n = params.n;
    let all_joined_rule = matches!(method, Method::Proposed { options, .. } if options.switch == SwitchRule::AllJoined);
    let mut last_rank = 0;
    let mut last_len = 0;
    loop {
        let going = w.step();
        let p = w.guidance().proposed().unwrap();
        let rank = phase_rank(w.phase());
        assert!(rank >= last_rank, "phases happen in order");
        last_rank = rank;
        let gathered = p.gathered();
        assert!(
            gathered.len() >= last_len && gathered.len() <= last_len + 1,
            "I only grows, one sheep at a time"
        );
        last_len = gathered.len();
        // I is a prefix of the planned order, with no repeats.
        assert_eq!(gathered, &p.order()[..gathered.len()]);
        let mut seen = vec![false; n];
        for &s in gathered {
            assert!(
                !std::mem::replace(&mut seen[s], true),
                "sheep {s} joined twice"
            );
        }
        if all_joined_rule && w.phase() == Phase::Drive {
            assert_eq!(
                gathered.len(),
                n,
                "Operation B only once I holds every sheep"
            );
        }
        if !going {
            break;
        }
    }
    w
}

#[test]
fn algorithm_1_invariants_and_success_on_the_papers_case() {
    let params = Params::with_flock(20, 0.0012);
    for op in [Operator::Reverse, Operator::Jump, Operator::Exchange] {
        for seed in [1, 2, 3] {
            let w = check_invariants(&params, &proposed(op, ProposedOptions::default()), seed);
            let p = w.guidance().proposed().unwrap();
            if op == Operator::Reverse {
                // Pinned: Reverse succeeds on these seeds (Jump seed 2 is censored, for instance).
                assert!(
                    matches!(w.outcome(), Outcome::Success { .. }),
                    "{op:?} seed {seed}: {:?}",
                    w.outcome()
                );
            }
            if w.phase() == Phase::Drive {
                assert_eq!(p.joins().len(), 20, "each sheep joined once");
            }
            let steps: Vec<u32> = p.joins().iter().map(|j| j.step).collect();
            assert!(
                steps.windows(2).all(|s| s[0] < s[1]),
                "joins happen at increasing steps"
            );
        }
    }
}

#[test]
fn the_named_options_keep_the_invariants() {
    let params = Params::with_flock(20, 0.0012);
    for options in [
        ProposedOptions {
            switch: SwitchRule::Pseudocode,
            nearest: NearestScope::Gathered,
            ..ProposedOptions::default()
        },
        ProposedOptions {
            switch: SwitchRule::AllJoined,
            nearest: NearestScope::All,
            ..ProposedOptions::default()
        },
    ] {
        check_invariants(&params, &proposed(Operator::Reverse, options), 1);
    }
}

#[test]
fn fat_and_proposed_start_from_the_same_flock() {
    let params = Params::with_flock(30, 0.001);
    let fat = World::new(params.clone(), &Method::Fat, 9).unwrap();
    for op in [Operator::Reverse, Operator::Exchange] {
        let pro = World::new(params.clone(), &proposed(op, ProposedOptions::default()), 9).unwrap();
        assert_eq!(fat.flock(), pro.flock());
        assert_eq!(fat.dog(), pro.dog());
    }
    let exact = Method::Proposed {
        solver: Solver::Exact,
        options: ProposedOptions::default(),
    };
    let small = Params::with_flock(12, 0.001);
    assert_eq!(
        World::new(small.clone(), &exact, 9).unwrap().flock(),
        World::new(small, &Method::Fat, 9).unwrap().flock()
    );
}

#[test]
fn a_run_that_cannot_finish_is_censored_not_an_error() {
    let params = Params {
        max_steps: 30,
        ..Params::with_flock(20, 0.0012)
    };
    let mut w = World::new(
        params,
        &proposed(Operator::Reverse, ProposedOptions::default()),
        1,
    )
    .unwrap();
    let s = w.run();
    assert_eq!(w.outcome(), Outcome::Censored);
    assert!(!s.success);
    assert_eq!(s.steps, 30);
}

#[test]
fn solver_limits_are_errors_not_panics() {
    let exact = Method::Proposed {
        solver: Solver::Exact,
        options: ProposedOptions::default(),
    };
    assert!(World::new(Params::with_flock(200, 0.001), &exact, 1).is_err());
}
