//! Criterion benchmarks of the model: one step at several N, and whole FAT runs. Fixed seeds.
//!
//! `cargo bench --bench sim`

use std::hint::black_box;
use std::time::{Duration, Instant};

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion, Throughput};
use sheepdog::params::Params;
use sheepdog::sim::World;

/// Steps a real FAT trajectory (from k = 20 on, chunks of at most 200 steps, each chunk from a fresh clone whose
/// first, untimed step reserves the trail), so a "step" is the mean over a run's early steps, with no allocation.
fn one_step(c: &mut Criterion) {
    let mut g = c.benchmark_group("step");
    for n in [10usize, 50, 1_000, 10_000] {
        let mut base = World::fat(Params::with_flock(n, 0.001), 7).unwrap();
        base.advance(20);
        g.throughput(Throughput::Elements(n as u64));
        g.bench_with_input(BenchmarkId::from_parameter(n), &base, |b, base| {
            b.iter_custom(|iters| {
                let mut total = Duration::ZERO;
                let mut left = iters;
                while left > 0 {
                    let chunk = left.min(200);
                    let mut w = base.clone();
                    w.force_step();
                    let start = Instant::now();
                    for _ in 0..chunk {
                        black_box(w.force_step());
                    }
                    total += start.elapsed();
                    left -= chunk;
                }
                total
            })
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
