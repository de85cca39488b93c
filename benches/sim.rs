//! Criterion benchmarks of the model: one step at several N, and whole FAT runs. Fixed seeds.
//!
//! `cargo bench --bench sim`

use criterion::{criterion_group, criterion_main, BatchSize, BenchmarkId, Criterion, Throughput};
use sheepdog::params::Params;
use sheepdog::World;

/// One step of a real FAT run at k = 21 (seed 7, ρ = 0.001). Each timed step gets a fresh clone whose first,
/// untimed step has reserved the trails, so the timed step allocates nothing, as in a run.
fn one_step(c: &mut Criterion) {
    let mut g = c.benchmark_group("step");
    for n in [10usize, 50, 1_000, 10_000] {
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

criterion_group!(benches, one_step, whole_run);
criterion_main!(benches);
