//! Criterion benchmarks of the model: one step at several N, and whole FAT runs. Fixed seeds.
//!
//! `cargo bench --bench sim`

use criterion::{criterion_group, criterion_main, BatchSize, BenchmarkId, Criterion, Throughput};
use sheepdog::params::Params;
use sheepdog::{StepTerms, World};

/// One step of a real FAT run at k = 21 (seed 7, ρ = 0.001). Each timed step gets a fresh clone whose first,
/// untimed step has reserved the trails, so the timed step allocates nothing, as in a run.
fn one_step(c: &mut Criterion) {
    let mut g = c.benchmark_group("step");
    for n in [10usize, 50, 1_000, 2_000, 10_000, 20_000] {
        let mut base = World::fat(Params::with_flock(n, 0.001), 7).unwrap();
        base.advance(20);
        g.throughput(Throughput::Elements(n as u64));
        g.bench_with_input(BenchmarkId::from_parameter(n), &base, |b, base| {
            b.iter_batched_ref(
                || {
                    let mut w = base.clone();
                    w.force_step();
                    w
                },
                |w| w.force_step(),
                BatchSize::SmallInput,
            )
        });
    }
    g.finish();
}

/// The terms of the next step (`StepTerms::compute`, what the page calls once per frame with the force overlay or
/// the inspector on) at k = 21 of the same runs, with warm buffers; next to `step` at the same N it is the
/// overlay's cost.
fn step_terms(c: &mut Criterion) {
    let mut g = c.benchmark_group("step_terms");
    for n in [2_000usize, 20_000] {
        let mut world = World::fat(Params::with_flock(n, 0.001), 7).unwrap();
        world.advance(20);
        let mut terms = StepTerms::new();
        terms.compute(&world);
        g.throughput(Throughput::Elements(n as u64));
        g.bench_with_input(BenchmarkId::from_parameter(n), &world, |b, world| {
            b.iter(|| terms.compute(world))
        });
    }
    g.finish();
}

fn whole_run(c: &mut Criterion) {
    let mut g = c.benchmark_group("fat_run");
    g.sample_size(10);
    for n in [20usize, 50] {
        let p = Params::with_flock(n, 0.0012);
        g.bench_with_input(BenchmarkId::from_parameter(n), &p, |b, p| {
            b.iter(|| World::fat(p.clone(), 1).unwrap().run())
        });
    }
    g.finish();
}

criterion_group!(benches, one_step, step_terms, whole_run);
criterion_main!(benches);
