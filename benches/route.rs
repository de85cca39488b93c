//! Route-design benchmarks (criterion): RLS per operator, Held–Karp, and the restarted 2-opt + Or-opt.
//!
//! `cargo bench --bench route -- --warm-up-time 1 --measurement-time 3` (`plan_large` alone:
//! `cargo bench --bench route -- plan_large`)

use criterion::{criterion_group, criterion_main, BatchSize, BenchmarkId, Criterion};
use sheepdog::rng::{stream, Stream};
use sheepdog::route::{held_karp, improve, plan, Operator, Rls, RouteProblem, Solver};
use sheepdog::Choice;

/// N sheep uniform on the disk of eq. 27 at density ρ (the crate's own placement, without settling), the dog at
/// Table 1's x_d[0].
fn instance(n: usize, rho: f64, seed: u64) -> RouteProblem {
    let params = sheepdog::Params::with_flock(n, rho);
    let sheep = sheepdog::sim::placement::scatter(&params, &mut stream(seed, Stream::Placement));
    RouteProblem::new(params.dog_start, &sheep, params.goal).unwrap()
}

fn rls(c: &mut Criterion) {
    let mut g = c.benchmark_group("rls_10k");
    for n in [20, 50] {
        let p = instance(n, 0.001, 7);
        for op in [Operator::Reverse, Operator::Jump, Operator::Exchange] {
            let start = Rls::new(p.clone(), op, 10_000, 7);
            g.bench_with_input(BenchmarkId::new(op.name(), n), &start, |b, start| {
                b.iter_batched(
                    || start.clone(),
                    |mut r| r.step(10_000),
                    BatchSize::SmallInput,
                )
            });
        }
    }
    g.finish();
}

fn exact(c: &mut Criterion) {
    let mut g = c.benchmark_group("held_karp");
    g.sample_size(10);
    for n in [12, 16, 20] {
        let p = instance(n, 0.001, 3);
        g.bench_with_input(BenchmarkId::from_parameter(n), &p, |b, p| {
            b.iter(|| held_karp(p).unwrap())
        });
    }
    g.finish();
}

fn local(c: &mut Criterion) {
    let mut g = c.benchmark_group("two_opt_n50");
    let p = instance(50, 0.001, 5);
    g.bench_function("descent", |b| {
        let order: Vec<usize> = (0..50).collect();
        b.iter_batched(
            || order.clone(),
            |mut o| improve(&p, &mut o).unwrap(),
            BatchSize::SmallInput,
        )
    });
    for restarts in [1000, 2000] {
        g.bench_with_input(
            BenchmarkId::new("restarts", restarts),
            &restarts,
            |b, &restarts| b.iter(|| plan(&p, &Solver::TwoOpt { restarts }, 5).unwrap()),
        );
    }
    g.finish();
}

/// The proposed method's route at scale: 10 000 RLS iterations (Reverse) and two-opt with its default restarts,
/// each from building the instance (matrix up to `MATRIX_MAX_N` sheep, distances on the fly beyond).
fn large(c: &mut Criterion) {
    let mut g = c.benchmark_group("plan_large");
    g.sample_size(10);
    for n in [1_000usize, 5_000, 20_000] {
        let params = sheepdog::Params::with_flock(n, 0.001);
        let sheep = sheepdog::sim::placement::scatter(&params, &mut stream(7, Stream::Placement));
        let build = || RouteProblem::new(params.dog_start, &sheep, params.goal).unwrap();
        g.bench_with_input(BenchmarkId::new("rls_reverse_10k", n), &n, |b, _| {
            b.iter(|| plan(&build(), &Solver::paper(Operator::Reverse), 7).unwrap())
        });
        g.bench_with_input(BenchmarkId::new("two_opt_default", n), &n, |b, _| {
            b.iter(|| plan(&build(), &Solver::TwoOpt { restarts: 2000 }, 7).unwrap())
        });
    }
    g.finish();
}

criterion_group!(benches, rls, exact, local, large);
criterion_main!(benches);
