#![cfg(not(target_arch = "wasm32"))]
//! Route design (section 3.1): W(π), the O(1) deltas, RLS, Held–Karp, 2-opt + Or-opt, determinism, and
//! (ignored by default) the route-quality study: how often each solver reaches the optimum on settled flocks.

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

#[test]
fn certificate_agrees_with_held_karp() {
    // The branch and bound that certifies the N = 50 references, checked against Held–Karp.
    for seed in 0..6 {
        let p = disk_instance(11, 0.001, derive_seed(seed, &[11, 3]));
        let (_, opt) = held_karp(&p).unwrap();
        for ub in [opt, opt * 1.05] {
            let (found, _) = certify::optimum(&p, ub, 100_000);
            let found = found.expect("within the node limit");
            assert!(
                (found - opt).abs() <= 1e-9 * opt,
                "seed {seed}, ub {ub}: {found} vs {opt}"
            );
        }
    }
}

/// The route-quality study (how often each solver reaches the optimal W): `cargo test --release --test route -- --ignored --nocapture`.
///
/// For each N: settled placements (`sim::placement::place`) at ρ = 0.001, seeds 0..; the reference is Held–Karp
/// for N ≤ 20, and for N = 50 the best of 8 two-opt runs of 5000 restarts, certified optimal by the branch and
/// bound of [`certify`] where it finishes (within 100 000 nodes). Knobs (environment): `PLACEMENTS` (default
/// 50), `FIRST_SEED` (0), `STUDY_N` (`10,20,50`), `VERBOSE` (per-instance branch-and-bound statistics).
#[test]
#[ignore]
fn route_quality_study() {
    let placements: u64 = std::env::var("PLACEMENTS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(50);
    let sizes: Vec<usize> = std::env::var("STUDY_N")
        .map(|s| s.split(',').map(|x| x.trim().parse().unwrap()).collect())
        .unwrap_or_else(|_| vec![10, 20, 50]);
    let first: u64 = std::env::var("FIRST_SEED")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(0);
    let ops = [Operator::Reverse, Operator::Jump, Operator::Exchange];
    let two_opt = [100u32, 1000, DEFAULT_RESTARTS];
    let stats = |mut v: Vec<f64>| {
        v.sort_by(f64::total_cmp);
        let mean = v.iter().sum::<f64>() / v.len() as f64;
        let p95 = v[((v.len() as f64 * 0.95).ceil() as usize).min(v.len()) - 1];
        (mean, p95)
    };
    println!("W / W_ref after 10 000 RLS iterations, {placements} settled placements at rho = 0.001 (seeds {first}..)");
    println!(
        "| N | reference | Reverse mean / p95 | Jump mean / p95 | Exchange mean / p95 | two-opt at ref: {} |",
        two_opt.map(|r| format!("{r} restarts")).join(", ")
    );
    for &n in &sizes {
        let mut ratios = vec![Vec::new(); 3];
        let mut hits = [0usize; 3];
        let (mut certified, mut bnb_nodes) = (0, 0);
        for seed in first..first + placements {
            let params = sheepdog::Params::with_flock(n, 0.001);
            let flock = sheepdog::sim::placement::place(&params, seed).unwrap();
            let p = RouteProblem::new(params.dog_start, &flock.positions, params.goal).unwrap();
            let reference = if n <= 20 {
                held_karp(&p).unwrap().1
            } else {
                let best = (0..8)
                    .map(|k| {
                        plan(
                            &p,
                            &Solver::TwoOpt { restarts: 5000 },
                            derive_seed(seed, &[k, 99]),
                        )
                        .unwrap()
                        .cost
                    })
                    .fold(f64::INFINITY, f64::min);
                let (opt, nodes) = certify::optimum(&p, best, 100_000);
                bnb_nodes += nodes;
                if std::env::var("VERBOSE").is_ok() {
                    println!("seed {seed}: {nodes} B&B nodes");
                }
                match opt {
                    Some(opt) if opt >= best * (1.0 - 1e-9) => certified += 1,
                    Some(opt) => panic!(
                        "seed {seed}: branch and bound found {opt} below the reference {best}"
                    ),
                    None => println!("seed {seed}: not certified within 100 000 nodes"),
                }
                best
            };
            for (k, &op) in ops.iter().enumerate() {
                ratios[k].push(plan(&p, &Solver::paper(op), seed).unwrap().cost / reference);
            }
            for (k, &restarts) in two_opt.iter().enumerate() {
                let w = plan(&p, &Solver::TwoOpt { restarts }, seed).unwrap().cost;
                assert!(
                    w >= reference * (1.0 - 1e-9),
                    "N = {n}, seed {seed}: {w} below the reference {reference}"
                );
                hits[k] += usize::from(w <= reference * (1.0 + 1e-9));
            }
        }
        let s: Vec<(f64, f64)> = ratios.into_iter().map(stats).collect();
        let reference = if n <= 20 {
            "Held–Karp".to_string()
        } else {
            format!(
                "best of 8 x two-opt(5000), {certified}/{placements} certified ({bnb_nodes} B&B nodes)"
            )
        };
        println!(
            "| {n} | {reference} | {:.3} / {:.3} | {:.3} / {:.3} | {:.3} / {:.3} | {} |",
            s[0].0,
            s[0].1,
            s[1].0,
            s[1].1,
            s[2].0,
            s[2].1,
            (0..3)
                .map(|k| format!("{}/{placements}", hits[k]))
                .collect::<Vec<_>>()
                .join(", ")
        );
    }

    println!("\nThe paper's example setting, N = 20, rho = 0.0012 (paper: initial 1619, Reverse 459, Jump 532, Exchange 739):");
    let mut sums = [0.0; 5];
    for seed in 0..placements {
        let params = sheepdog::Params::with_flock(20, 0.0012);
        let flock = sheepdog::sim::placement::place(&params, seed).unwrap();
        let p = RouteProblem::new(params.dog_start, &flock.positions, params.goal).unwrap();
        let plans: Vec<_> = ops
            .iter()
            .map(|&op| plan(&p, &Solver::paper(op), seed).unwrap())
            .collect();
        sums[0] += plans[0].initial_cost;
        for k in 0..3 {
            sums[k + 1] += plans[k].cost;
        }
        sums[4] += held_karp(&p).unwrap().1;
    }
    let m = sums.map(|s| s / placements as f64);
    println!(
        "mean over {placements}: initial {:.1}, Reverse {:.1}, Jump {:.1}, Exchange {:.1}, optimum {:.1}",
        m[0], m[1], m[2], m[3], m[4]
    );
}

/// A certificate for the N = 50 reference of the quality study: branch and bound with Held–Karp 1-tree bounds
/// (Lagrangian relaxation, subgradient ascent; ternary edge branching after Volgenant & Jonker). The path is the
/// Hamiltonian cycle through the fixed zero-cost edge goal–start.
mod certify {
    use sheepdog::route::RouteProblem;

    const BIG: f64 = 1e7;

    struct Bnb {
        m: usize,
        c: Vec<f64>,
        fix: Vec<i8>,
        ub: f64,
        tol: f64,
        nodes: usize,
        limit: usize,
    }

    struct Tree {
        value: f64,
        deg: Vec<u32>,
        edges: Vec<(usize, usize)>,
        feasible: bool,
    }

    impl Bnb {
        fn w(&self, pi: &[f64], i: usize, j: usize) -> f64 {
            match self.fix[i * self.m + j] {
                1 => self.c[i * self.m + j] + pi[i] + pi[j] - BIG,
                -1 => f64::INFINITY,
                _ => self.c[i * self.m + j] + pi[i] + pi[j],
            }
        }

        /// The minimum 1-tree (node 0 special) under the penalties `pi` and the fixings.
        fn one_tree(&self, pi: &[f64]) -> Tree {
            let m = self.m;
            let mut deg = vec![0u32; m];
            let mut edges = Vec::with_capacity(m);
            let mut in_tree = vec![false; m];
            let mut best = vec![f64::INFINITY; m];
            let mut parent = vec![usize::MAX; m];
            let mut value = 0.0;
            let mut forced = 0;
            in_tree[1] = true;
            for j in 2..m {
                best[j] = self.w(pi, 1, j);
                parent[j] = 1;
            }
            for _ in 2..m {
                let mut v = usize::MAX;
                for j in 2..m {
                    if !in_tree[j] && (v == usize::MAX || best[j] < best[v]) {
                        v = j;
                    }
                }
                if !best[v].is_finite() {
                    return Tree {
                        value,
                        deg,
                        edges,
                        feasible: false,
                    };
                }
                in_tree[v] = true;
                value += best[v];
                forced += usize::from(self.fix[v * m + parent[v]] == 1);
                edges.push((parent[v], v));
                deg[v] += 1;
                deg[parent[v]] += 1;
                for j in 2..m {
                    if !in_tree[j] {
                        let x = self.w(pi, v, j);
                        if x < best[j] {
                            best[j] = x;
                            parent[j] = v;
                        }
                    }
                }
            }
            // Node 0's two cheapest edges.
            let mut two = [(f64::INFINITY, 0usize); 2];
            for j in 1..m {
                let x = self.w(pi, 0, j);
                if x < two[0].0 {
                    two[1] = two[0];
                    two[0] = (x, j);
                } else if x < two[1].0 {
                    two[1] = (x, j);
                }
            }
            for (x, j) in two {
                if !x.is_finite() {
                    return Tree {
                        value,
                        deg,
                        edges,
                        feasible: false,
                    };
                }
                value += x;
                forced += usize::from(self.fix[j] == 1);
                edges.push((0, j));
                deg[0] += 1;
                deg[j] += 1;
            }
            let total_forced = self.fix.iter().filter(|&&f| f == 1).count() / 2;
            // Every fixed edge must be in the tree, or the fixings are contradictory.
            let feasible = forced == total_forced;
            let value = value + BIG * forced as f64 - 2.0 * pi.iter().sum::<f64>();
            Tree {
                value,
                deg,
                edges,
                feasible,
            }
        }

        /// Subgradient ascent from `pi`; the best bound and its tree.
        fn bound(&mut self, pi: &mut Vec<f64>, iterations: usize) -> Tree {
            let mut best: Option<(Tree, Vec<f64>)> = None;
            let mut lambda = 2.0;
            let mut stall = 0;
            let patience = if iterations >= 1000 { 50 } else { 10 };
            for _ in 0..iterations {
                let t = self.one_tree(pi);
                if !t.feasible {
                    return t;
                }
                if t.deg.iter().all(|&d| d == 2) {
                    return t; // a tour: the bound is its length
                }
                if best.as_ref().map_or(true, |(b, _)| t.value > b.value) {
                    best = Some((
                        Tree {
                            value: t.value,
                            deg: t.deg.clone(),
                            edges: t.edges.clone(),
                            feasible: true,
                        },
                        pi.clone(),
                    ));
                    stall = 0;
                } else {
                    stall += 1;
                    if stall >= patience {
                        lambda /= 2.0;
                        stall = 0;
                    }
                }
                if t.value >= self.ub - self.tol || lambda < 1e-5 {
                    break;
                }
                let g2: f64 = t
                    .deg
                    .iter()
                    .map(|&d| (d as f64 - 2.0) * (d as f64 - 2.0))
                    .sum();
                let step = lambda * (self.ub - t.value) / g2;
                for (x, &d) in pi.iter_mut().zip(&t.deg) {
                    *x += step * (d as f64 - 2.0);
                }
            }
            let (t, p) = best.unwrap();
            *pi = p;
            t
        }

        fn set(&mut self, a: usize, b: usize, v: i8) {
            self.fix[a * self.m + b] = v;
            self.fix[b * self.m + a] = v;
        }

        /// Applies the fixings, propagating "two included edges at a node exclude the rest"; false if
        /// contradictory (three included edges at a node, or a cycle of included edges short of a tour).
        fn apply(&mut self, fixes: &[(usize, usize, i8)]) -> bool {
            let m = self.m;
            for &(a, b, v) in fixes {
                if self.fix[a * m + b] != 0 && self.fix[a * m + b] != v {
                    return false;
                }
                self.set(a, b, v);
            }
            for x in 0..m {
                let inc = (0..m).filter(|&y| self.fix[x * m + y] == 1).count();
                if inc > 2 {
                    return false;
                }
                if inc == 2 {
                    for y in 0..m {
                        if y != x && self.fix[x * m + y] == 0 {
                            self.set(x, y, -1);
                        }
                    }
                }
            }
            // No cycle among the included edges unless it is the whole tour.
            let mut seen = vec![false; m];
            for s in 0..m {
                if seen[s] {
                    continue;
                }
                let (mut prev, mut cur, mut len) = (usize::MAX, s, 0);
                seen[s] = true;
                loop {
                    let next =
                        (0..m).find(|&y| y != prev && y != cur && self.fix[cur * m + y] == 1);
                    match next {
                        Some(n) if n == s => return len + 1 == m,
                        Some(n) if seen[n] => break,
                        Some(n) => {
                            seen[n] = true;
                            prev = cur;
                            cur = n;
                            len += 1;
                        }
                        None => break,
                    }
                }
            }
            true
        }

        /// Reduced-cost elimination: excludes every free edge whose forced inclusion in the 1-tree `t` (under
        /// `pi`) would already lift the bound to `ub`.
        fn eliminate(&mut self, t: &Tree, pi: &[f64]) {
            let m = self.m;
            let mut adj: Vec<Vec<(usize, f64)>> = vec![Vec::new(); m];
            let mut zero: Vec<f64> = Vec::new();
            for &(a, b) in &t.edges {
                let w = if self.fix[a * m + b] == 1 {
                    f64::NEG_INFINITY
                } else {
                    self.w(pi, a, b)
                };
                if a == 0 {
                    zero.push(w);
                } else {
                    adj[a].push((b, w));
                    adj[b].push((a, w));
                }
            }
            let zero_max = zero.iter().copied().fold(f64::NEG_INFINITY, f64::max);
            let mut maxw = vec![f64::NEG_INFINITY; m];
            let mut stack = Vec::with_capacity(m);
            for r in 1..m {
                maxw.iter_mut().for_each(|x| *x = f64::NEG_INFINITY);
                let mut seen = vec![false; m];
                seen[r] = true;
                stack.push(r);
                while let Some(x) = stack.pop() {
                    for &(y, w) in &adj[x] {
                        if !seen[y] {
                            seen[y] = true;
                            maxw[y] = maxw[x].max(w);
                            stack.push(y);
                        }
                    }
                }
                for (j, &mw) in maxw.iter().enumerate().skip(r + 1) {
                    if self.fix[r * m + j] == 0
                        && mw.is_finite()
                        && t.value + self.w(pi, r, j) - mw >= self.ub - self.tol
                    {
                        self.set(r, j, -1);
                    }
                }
            }
            if zero_max.is_finite() {
                for j in 1..m {
                    if self.fix[j] == 0
                        && t.value + self.w(pi, 0, j) - zero_max >= self.ub - self.tol
                    {
                        self.set(0, j, -1);
                    }
                }
            }
        }

        fn search(&mut self, mut pi: Vec<f64>, iterations: usize) -> bool {
            self.nodes += 1;
            if self.nodes > self.limit {
                return false;
            }
            let t = self.bound(&mut pi, iterations);
            if self.nodes == 1 && std::env::var("VERBOSE").is_ok() {
                println!(
                    "root bound {} vs ub {} (gap {:.4} %)",
                    t.value,
                    self.ub,
                    100.0 * (self.ub - t.value) / self.ub
                );
            }
            if !t.feasible || t.value >= self.ub - self.tol {
                return true;
            }
            if t.deg.iter().all(|&d| d == 2) {
                let m = self.m;
                let path: f64 = t.edges.iter().map(|&(a, b)| self.c[a * m + b]).sum();
                self.ub = self.ub.min(path);
                return true;
            }
            self.eliminate(&t, &pi);
            let m = self.m;
            let v = (0..m)
                .max_by_key(|&x| (t.deg[x], std::cmp::Reverse(x)))
                .unwrap();
            let free: Vec<usize> = t
                .edges
                .iter()
                .filter_map(|&(a, b)| {
                    if a == v {
                        Some(b)
                    } else if b == v {
                        Some(a)
                    } else {
                        None
                    }
                })
                .filter(|&y| self.fix[v * m + y] == 0)
                .collect();
            let included = (0..m).filter(|&y| self.fix[v * m + y] == 1).count();
            let (e1, e2) = (free[0], free[1]);
            let mut children: Vec<Vec<(usize, usize, i8)>> = vec![vec![(v, e1, -1)]];
            if included == 0 {
                children.push(vec![(v, e1, 1), (v, e2, -1)]);
                children.push(vec![(v, e1, 1), (v, e2, 1)]);
            } else {
                children.push(vec![(v, e1, 1)]);
            }
            for fixes in children {
                let saved = self.fix.clone();
                if self.apply(&fixes) && !self.search(pi.clone(), 60) {
                    return false;
                }
                self.fix = saved;
            }
            true
        }
    }

    /// The optimum W if no path is shorter than `ub` by more than 1e-9 relative (then `ub` is optimal), or a
    /// shorter one found on the way; `None` if the search needed more than `limit` branch-and-bound nodes.
    /// Also returns the number of nodes.
    pub fn optimum(p: &RouteProblem, ub: f64, limit: usize) -> (Option<f64>, usize) {
        let m = p.n_nodes();
        let mut c: Vec<f64> = (0..m * m)
            .map(|x| p.dist((x / m) as u32, (x % m) as u32))
            .collect();
        c[m - 1] = 0.0;
        c[(m - 1) * m] = 0.0;
        let mut b = Bnb {
            m,
            c,
            fix: vec![0; m * m],
            ub,
            tol: 1e-9 * ub,
            nodes: 0,
            limit,
        };
        for i in 0..m {
            b.fix[i * m + i] = -1;
        }
        b.set(0, m - 1, 1);
        let ok = b.search(vec![0.0; m], 5000);
        (ok.then_some(b.ub), b.nodes)
    }
}
