//! The trigger study of the re-planning method: which triggers (every K steps, drift D, the path from the dog or
//! from the provisional destination) to make the default, measured against the proposed method it extends.
//!
//! ```sh
//! cargo run --release --example replan_triggers            # 30 trials a cell, base seed 2
//! cargo run --release --example replan_triggers -- --trials 15   # the table of docs/results.md
//! ```
//!
//! For each model reading (`--models`, default `paper,raw-capped`) and each trigger setting, the re-planning
//! method with RLS Reverse (10 000 iterations) runs on the cells `--n` × `--rho` (default N ∈ {20, 30, 40, 50} ×
//! ρ ∈ {6, 10, 14} × 10⁻⁴, where the proposed method's success varies most), `--trials` trials a cell, next to
//! the proposed method with Reverse on the same trials. The trials use the sweep's seeds
//! (`trial_seed(base, N, ρ, t)`) with the base seed `--seed`, 2 by default: **not** the base seed 1 of the
//! committed sweeps, so the defaults are chosen on flocks the sweep's verdict is not measured on. Printed, as
//! Markdown, per reading and setting, trial by trial against the proposed method ([`sheepdog::experiment::paired`]):
//! successes, gains and losses with the sign test, the mean paired J ratio and the ratio of means over the
//! trials both succeed in, and the mean number of re-plans per run.
//!
//! Every number is a function of the seeds.

use clap::Parser;
use rayon::prelude::*;
use sheepdog::experiment::grid::{Config, Shard, Sweep, SweepMethod};
use sheepdog::experiment::paired::compare;
use sheepdog::experiment::RunRow;
use sheepdog::guidance::{ReplanFrom, ReplanOptions};
use sheepdog::params::{ModelOptions, ModelPreset};
use sheepdog::route::{Operator, Solver};
use sheepdog::World;

/// Which triggers the re-planning method should use by default.
#[derive(Debug, Parser)]
struct Args {
    /// Trials per cell.
    #[arg(long, default_value_t = 30)]
    trials: u32,
    /// The base seed of the trial seeds (the committed sweeps use 1).
    #[arg(long, default_value_t = 2)]
    seed: u64,
    /// N values.
    #[arg(long, value_delimiter = ',', default_value = "20,30,40,50")]
    n: Vec<usize>,
    /// ρ values.
    #[arg(long, value_delimiter = ',', default_value = "0.0006,0.001,0.0014")]
    rho: Vec<f64>,
    /// Model readings.
    #[arg(long, value_delimiter = ',', default_value = "paper,raw-capped")]
    models: Vec<ModelPreset>,
}

/// The settings studied: each trigger alone over a range, both together, and the path from the destination.
fn settings() -> Vec<(String, ReplanOptions)> {
    let dog = ReplanOptions {
        from: ReplanFrom::Dog,
        ..ReplanOptions::NEVER
    };
    let mut out = Vec::new();
    for k in [25, 50, 100, 200, 400] {
        out.push((
            format!("every {k}"),
            ReplanOptions {
                every: Some(k),
                ..dog
            },
        ));
    }
    for d in [5.0, 10.0, 20.0, 40.0, 80.0] {
        out.push((
            format!("drift {d}"),
            ReplanOptions {
                drift: Some(d),
                ..dog
            },
        ));
    }
    out.push((
        "every 100 + drift 20".into(),
        ReplanOptions {
            from: ReplanFrom::Dog,
            ..ReplanOptions::recommended()
        },
    ));
    for (name, o) in out.clone() {
        if matches!(
            name.as_str(),
            "every 50" | "drift 20" | "every 100 + drift 20"
        ) {
            let name = if name == "every 100 + drift 20" {
                "every 100 + drift 20, from the destination (default)".to_string()
            } else {
                format!("{name}, from the destination")
            };
            out.push((
                name,
                ReplanOptions {
                    from: ReplanFrom::Destination,
                    ..o
                },
            ));
        }
    }
    out
}

/// Runs every job of `sweep`: the rows and the mean number of re-plans per run.
fn run(sweep: &Sweep) -> (Vec<RunRow>, f64) {
    let config = sweep.config();
    let runs: Vec<(RunRow, usize)> = sweep
        .jobs(Shard::WHOLE)
        .par_iter()
        .map(|job| {
            let params = config.params(job.cell.n, job.cell.rho);
            let mut world = World::new(params, &config.method(&job.method), job.seed)
                .expect("the study's settings are valid");
            let summary = world.run();
            let row = RunRow::from_run(
                config,
                job,
                &summary,
                world.dogs().max_distance(),
                world.plan(),
            );
            (row, world.replans().len())
        })
        .collect();
    let replans = runs.iter().map(|(_, r)| *r as f64).sum::<f64>() / runs.len().max(1) as f64;
    (runs.into_iter().map(|(row, _)| row).collect(), replans)
}

fn sweep(args: &Args, config: Config, method: SweepMethod) -> Sweep {
    Sweep::new(
        config,
        args.n.clone(),
        args.rho.clone(),
        vec![method],
        args.trials,
    )
    .unwrap_or_else(|e| {
        eprintln!("replan_triggers: {e}");
        std::process::exit(2);
    })
}

fn main() {
    let args = Args::parse();
    let reverse = Solver::paper(Operator::Reverse);
    let (proposed, replan) = (SweepMethod::Proposed(reverse), SweepMethod::Replan(reverse));
    println!(
        "Re-planning (Reverse) against the proposed method (Reverse), trial by trial: N ∈ {:?} × ρ ∈ {:?}, {} \
         trials a cell, base seed {}.\n",
        args.n, args.rho, args.trials, args.seed
    );
    for &model in &args.models {
        let base = Config {
            model: ModelOptions::preset(model),
            base_seed: args.seed,
            ..Config::default()
        };
        let (baseline, _) = run(&sweep(&args, base, proposed));
        let ok = baseline.iter().filter(|r| r.success).count();
        println!(
            "**{model}** (the proposed method succeeds in {ok} of {} trials)\n",
            baseline.len()
        );
        println!(
            "| triggers | successes re-planning / proposed | gains / losses | sign test p | pairs | mean paired J \
             ratio | ratio of means | re-plans per run |\n|---|---|---|---|---|---|---|---|"
        );
        for (name, replan_options) in settings() {
            let config = Config {
                replan: replan_options,
                ..base
            };
            let (mut rows, replans) = run(&sweep(&args, config, replan));
            rows.extend(baseline.iter().cloned());
            let c = compare(&rows, replan, proposed).expect("the same trials");
            let a = c.all;
            let f3 = |x: Option<f64>| x.map_or("—".to_string(), |v| format!("{v:.3}"));
            let p = a.success_p().map_or("—".to_string(), |p| format!("{p:.2}"));
            println!(
                "| {name} | {} / {} | {} / {} | {p} | {} | {} | {} | {replans:.1} |",
                a.method_successes,
                a.baseline_successes,
                a.gains,
                a.losses,
                a.pairs,
                f3(a.paired_ratio),
                f3(a.ratio_of_means())
            );
        }
        println!();
    }
}
