#![cfg(not(target_arch = "wasm32"))]
//! Route design (section 3.1): W(π), the O(1) deltas, RLS, Held–Karp, 2-opt + Or-opt, determinism, and the
//! branch and bound that certifies the references of the route-quality study
//! (`cargo run --release --example route_quality`).

use glam::DVec2;
use proptest::prelude::*;
use sheepdog::rng::{derive_seed, stream, Stream};
use sheepdog::route::{
    held_karp, improve, plan, Move, Operator, Progress, RouteProblem, RouteSearch, Solver,
    DEFAULT_RESTARTS,
};
use sheepdog::Choice;

const DOG: DVec2 = DVec2::new(-30.0, 50.0);

/// N sheep uniform on the disk of eq. 27 at density ρ (the crate's own placement, without settling), the dog at
/// Table 1's x_d[0].
fn disk_instance(n: usize, rho: f64, seed: u64) -> RouteProblem {
    let params = sheepdog::Params::with_flock(n, rho);
    let sheep = sheepdog::sim::placement::scatter(&params, &mut stream(seed, Stream::Placement));
    RouteProblem::new(params.dog_start, &sheep, params.goal).unwrap()
}

fn brute_force(p: &RouteProblem) -> f64 {
    // Heap's algorithm over all N! orders.
    let n = p.n_sheep();
    let mut a: Vec<usize> = (0..n).collect();
    let mut c = vec![0usize; n];
    let mut best = p.cost(&a);
    let mut i = 0;
    while i < n {
        if c[i] < i {
            if i % 2 == 0 {
                a.swap(0, i);
            } else {
                a.swap(c[i], i);
            }
            best = best.min(p.cost(&a));
            c[i] += 1;
            i = 0;
        } else {
            c[i] = 0;
            i += 1;
        }
    }
    best
}

#[test]
fn cost_on_hand_made_instances() {
    // Dog at the origin, three sheep on a unit square's corners, goal at (2, 0).
    let sheep = [
        DVec2::new(0.0, 1.0),
        DVec2::new(1.0, 1.0),
        DVec2::new(1.0, 0.0),
    ];
    let p = RouteProblem::new(DVec2::ZERO, &sheep, DVec2::new(2.0, 0.0)).unwrap();
    assert_eq!(p.cost(&[0, 1, 2]), 4.0);
    assert_eq!(p.cost(&[2, 1, 0]), 3.0 + 5f64.sqrt());
    // 3-4-5 triangles: dog (0,0) → (3,4) → (6,0) → goal (6,8).
    let p = RouteProblem::new(
        DVec2::ZERO,
        &[DVec2::new(6.0, 0.0), DVec2::new(3.0, 4.0)],
        DVec2::new(6.0, 8.0),
    )
    .unwrap();
    assert_eq!(p.cost(&[1, 0]), 5.0 + 5.0 + 8.0);
    assert_eq!(p.cost(&[0, 1]), 6.0 + 5.0 + 5.0);
    assert_eq!(held_karp(&p).unwrap(), (vec![0, 1], 16.0));
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    /// The O(1) delta of every move type equals the change in a full recomputation, along random walks of
    /// moves on random tours.
    #[test]
    fn deltas_equal_full_recomputation(
        pts in prop::collection::vec((-500.0..500.0f64, -500.0..500.0f64), 2..40),
        seed in any::<u64>(),
        moves in prop::collection::vec((any::<prop::sample::Index>(), any::<prop::sample::Index>(), 0u8..3), 1..30),
    ) {
        let sheep: Vec<DVec2> = pts.iter().map(|&(x, y)| DVec2::new(x, y)).collect();
        let p = RouteProblem::new(DOG, &sheep, DVec2::new(3.0, -7.0)).unwrap();
        let n = p.n_sheep();
        let mut order = plan(&p, &Solver::Rls { operator: Operator::Reverse, iterations: 0 }, seed).unwrap().order;
        for (a, b, kind) in moves {
            let i = a.index(n);
            let mut j = b.index(n - 1);
            if j >= i {
                j += 1;
            }
            let mv = [Move::Exchange(i, j), Move::Jump(i, j), Move::Reverse(i, j)][kind as usize];
            let before = p.cost(&order);
            let delta = p.delta(&p.tour(&order), mv);
            mv.apply(&mut order);
            let after = p.cost(&order);
            prop_assert!((before + delta - after).abs() <= 1e-9 * before, "{:?}: {} + {} vs {}", mv, before, delta, after);
            prop_assert!(p.check_order(&order).is_ok());
        }
    }
}

#[test]
fn rls_never_increases_w_and_its_running_w_is_exact() {
    for &op in Operator::ALL {
        for seed in 0..5 {
            let p = disk_instance(30, 0.001, seed);
            let mut s = RouteSearch::new(p, Solver::paper(op), seed).unwrap();
            s.record_trace(true);
            let mut last = s.initial_cost();
            while !s.progress().done {
                let pr = s.step(997);
                assert!(pr.current_cost <= last);
                assert!(pr.accepted <= pr.iteration);
                last = pr.current_cost;
                let full = s.problem().cost(s.order());
                assert!((full - pr.current_cost).abs() <= 1e-9 * full);
            }
            let t = s.trace();
            assert_eq!(t.len(), 10_001);
            assert_eq!(t[0], s.initial_cost());
            assert!(t.windows(2).all(|w| w[1] <= w[0]), "{op}: W increased");
        }
    }
}

#[test]
fn rls_accepts_equal_cost_moves() {
    // Two groups of coincident sheep: swapping two sheep of the same group leaves W exactly unchanged.
    let mut sheep = vec![DVec2::new(10.0, 10.0); 4];
    sheep.extend([DVec2::new(-20.0, 5.0); 4]);
    let p = RouteProblem::new(DOG, &sheep, DVec2::ZERO).unwrap();
    let mut s = RouteSearch::new(
        p,
        Solver::Rls {
            operator: Operator::Exchange,
            iterations: 20_000,
        },
        3,
    )
    .unwrap();
    let first = s.step(10_000);
    let second = s.step(10_000);
    // Converged, a proposal is a tie (a same-group swap: 24 of the 56 ordered pairs) or worse; ties are taken.
    assert_eq!(first.current_cost, second.current_cost);
    let accepted = second.accepted - first.accepted;
    assert!(
        (4000..4600).contains(&accepted),
        "accepted {accepted} of 10 000 (expected about 4286)"
    );
    // All sheep on one spot: every single move is a tie, and every one is accepted.
    let p = RouteProblem::new(DOG, &[DVec2::new(7.0, 7.0); 9], DVec2::ZERO).unwrap();
    for &op in Operator::ALL {
        let pr = RouteSearch::new(
            p.clone(),
            Solver::Rls {
                operator: op,
                iterations: 1000,
            },
            1,
        )
        .unwrap()
        .finish();
        assert_eq!((pr.accepted, pr.iteration), (1000, 1000));
    }
}

#[test]
fn held_karp_equals_brute_force() {
    for n in 1..=8 {
        for seed in 0..if n == 8 { 3 } else { 6 } {
            let p = disk_instance(n, 0.001, derive_seed(seed, &[n as u64]));
            let (order, w) = held_karp(&p).unwrap();
            p.check_order(&order).unwrap();
            assert_eq!(w, p.cost(&order));
            let bf = brute_force(&p);
            assert!(
                (w - bf).abs() <= 1e-9 * bf,
                "N = {n}: Held–Karp {w} vs brute force {bf}"
            );
        }
    }
}

#[test]
fn exact_beyond_its_limit_is_a_clear_error() {
    let p = disk_instance(21, 0.001, 1);
    let e = plan(&p, &Solver::Exact, 1).unwrap_err();
    assert_eq!(e.field(), Some("solver"));
    assert!(e.to_string().contains("N ≤ 20"), "{e}");
}

#[test]
fn two_opt_reaches_the_optimum_on_small_instances_and_never_beats_it() {
    let (mut at_opt_descent, mut at_opt_ils, mut total) = (0, 0, 0);
    for n in [6, 9, 12, 14] {
        for seed in 0..15 {
            let p = disk_instance(n, 0.001, derive_seed(seed, &[n as u64, 7]));
            let (_, opt) = held_karp(&p).unwrap();
            let tol = 1e-9 * opt;
            let descent = plan(&p, &Solver::TwoOpt { restarts: 0 }, seed).unwrap();
            let ils = plan(
                &p,
                &Solver::TwoOpt {
                    restarts: DEFAULT_RESTARTS,
                },
                seed,
            )
            .unwrap();
            for pl in [&descent, &ils] {
                p.check_order(&pl.order).unwrap();
                assert!(
                    pl.cost >= opt - tol,
                    "N = {n}: {} below the optimum {opt}",
                    pl.cost
                );
            }
            at_opt_descent += usize::from(descent.cost <= opt + tol);
            at_opt_ils += usize::from(ils.cost <= opt + tol);
            total += 1;
        }
    }
    assert!(
        at_opt_descent * 2 >= total,
        "one descent at the optimum on {at_opt_descent}/{total}"
    );
    assert!(
        at_opt_ils * 100 >= total * 95,
        "restarted at the optimum on {at_opt_ils}/{total}"
    );
}

#[test]
fn improve_is_a_local_optimum_no_worse_than_its_start() {
    let p = disk_instance(60, 0.001, 5);
    let mut order: Vec<usize> = (0..60).rev().collect();
    let w0 = p.cost(&order);
    let w = improve(&p, &mut order).unwrap();
    p.check_order(&order).unwrap();
    assert!(w < w0);
    assert_eq!(w, p.cost(&order));
    assert!(improve(&p, &mut [0, 1]).is_err());
}

fn run_recorded(solver: Solver, seed: u64, batch: u64) -> (Vec<usize>, Vec<u64>, Progress) {
    let p = disk_instance(25, 0.0012, 11);
    let mut s = RouteSearch::new(p, solver, seed).unwrap();
    s.record_trace(true);
    let mut pr = s.progress();
    while !pr.done {
        pr = s.step(batch);
    }
    (
        s.order().to_vec(),
        s.trace().iter().map(|w| w.to_bits()).collect(),
        pr,
    )
}

#[test]
fn same_seed_same_order_and_trace() {
    for solver in [
        Solver::paper(Operator::Exchange),
        Solver::paper(Operator::Jump),
        Solver::paper(Operator::Reverse),
        Solver::TwoOpt { restarts: 50 },
    ] {
        let a = run_recorded(solver, 9, 10_000);
        // Batching does not change anything either.
        let b = run_recorded(solver, 9, 37);
        assert_eq!(a.0, b.0, "{solver}");
        assert_eq!(a.1, b.1, "{solver}");
        assert_eq!(a.2, b.2, "{solver}");
        let c = run_recorded(solver, 10, 10_000);
        assert_ne!(a.1, c.1, "{solver}: another seed, another trace");
    }
}

#[test]
fn reverse_beats_exchange_on_average() {
    // The paper's ranking (Reverse 459 < Jump 532 < Exchange 739 on its one example), over 20 placements.
    let mut mean = [0.0; 3];
    for seed in 0..20 {
        let p = disk_instance(20, 0.0012, derive_seed(seed, &[20]));
        for (k, op) in [Operator::Reverse, Operator::Jump, Operator::Exchange]
            .into_iter()
            .enumerate()
        {
            mean[k] += plan(&p, &Solver::paper(op), seed).unwrap().cost / 20.0;
        }
    }
    assert!(
        mean[0] < mean[1] && mean[1] < mean[2],
        "Reverse, Jump, Exchange means: {mean:?}"
    );
}

/// The branch and bound of the route-quality study (`examples/route_quality/`), which certifies its N = 50
/// references.
#[path = "../examples/route_quality/certify.rs"]
mod certify;

#[test]
fn certificate_agrees_with_held_karp() {
    for seed in 0..6 {
        let p = disk_instance(11, 0.001, derive_seed(seed, &[11, 3]));
        let (_, opt) = held_karp(&p).unwrap();
        // From the optimum itself (a proof) and from a 5 % worse bound (it must find the optimum).
        for ub in [opt, opt * 1.05] {
            let cert = certify::optimum(&p, ub, 100_000);
            let found = cert.optimum.expect("within the node limit");
            assert!(
                (found - opt).abs() <= 1e-9 * opt,
                "seed {seed}, ub {ub}: {found} vs {opt}"
            );
            assert!(cert.nodes >= 1);
            assert!(
                cert.root_bound <= opt * (1.0 + 1e-9),
                "the root bound {} is a lower bound of {opt}",
                cert.root_bound
            );
        }
    }
    // Out of nodes, it proves nothing.
    let p = disk_instance(11, 0.001, 1);
    let opt = held_karp(&p).unwrap().1;
    assert_eq!(certify::optimum(&p, opt, 0).optimum, None);
}
