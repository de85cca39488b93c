//! A first look at the proposed method for several dogs (issue 25 item 3, docs/several-dogs.md): successes, mean
//! k_end and mean Σ J_j / max J_j over the successes, for one dog's proposed method, FAT under both target rules
//! and the team's proposed method under both split objectives and both `home` rules, M = 1..=4.
//!
//! ```sh
//! cargo run --release --example team_first_look -- --n 30 --seeds 50            # the docs' paper rows
//! cargo run --release --example team_first_look -- --n 30 --seeds 30 --model lab
//! ```
//!
//! Seeds 1..=`--seeds`, ρ = `--rho` (0.001), RLS Reverse with 10 000 iterations; printed as Markdown rows
//! `| N | M | method | successes | mean k_end | mean Σ J_j | mean max J_j |`. Not a measurement (item 4's sweep is):
//! every number is a function of the seeds.

use clap::Parser;
use rayon::prelude::*;
use sheepdog::guidance::{Method, ProposedOptions, TeamHome};
use sheepdog::params::{FatDogs, ModelOptions, Params};
use sheepdog::route::{Solver, SplitObjective};
use sheepdog::{Choice, World};

#[derive(Parser)]
struct Args {
    /// N, the number of sheep.
    #[arg(long, default_value_t = 30)]
    n: usize,
    /// ρ, the density.
    #[arg(long, default_value_t = 0.001)]
    rho: f64,
    /// Seeds 1..=SEEDS.
    #[arg(long, default_value_t = 50)]
    seeds: u64,
    /// The model reading (a preset name).
    #[arg(long, default_value = "paper")]
    model: String,
}

/// The runs' variants: a name, the method and FAT's target rule.
fn variants() -> Vec<(String, Method, FatDogs)> {
    let mut v = vec![
        ("fat-shared".to_string(), Method::Fat, FatDogs::Shared),
        (
            "fat-partitioned".to_string(),
            Method::Fat,
            FatDogs::Partitioned,
        ),
    ];
    for &split in SplitObjective::ALL {
        for &home in TeamHome::ALL {
            let options = ProposedOptions {
                split,
                home,
                ..ProposedOptions::default()
            };
            let method = Method::Proposed {
                solver: Solver::default(),
                options,
            };
            v.push((format!("proposed {split}/{home}"), method, FatDogs::Shared));
        }
    }
    v
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let a = Args::parse();
    let model = ModelOptions::from_name(&a.model)?;
    println!("| N | M | method | successes | mean k_end | mean Σ J_j | mean max J_j |");
    println!("|---|---|---|---|---|---|---|");
    for m in 1..=4 {
        for (name, method, fat_dogs) in variants() {
            // One dog: FAT and the proposed method once (the team options change nothing).
            let once = ["fat-shared", "proposed makespan/help"];
            if m == 1 && !once.contains(&name.as_str()) {
                continue;
            }
            let params = Params {
                dogs: m,
                fat_dogs,
                model,
                ..Params::with_flock(a.n, a.rho)
            };
            let runs: Vec<(bool, u32, f64, f64)> = (1..=a.seeds)
                .into_par_iter()
                .map(|seed| {
                    let mut w = World::new(params.clone(), &method, seed).expect("valid settings");
                    let s = w.run();
                    (s.success, s.steps, s.distance, w.dogs().max_distance())
                })
                .collect();
            let ok: Vec<_> = runs.iter().filter(|r| r.0).collect();
            let mean = |f: fn(&(bool, u32, f64, f64)) -> f64| {
                if ok.is_empty() {
                    "-".to_string()
                } else {
                    format!(
                        "{:.0}",
                        ok.iter().map(|r| f(r)).sum::<f64>() / ok.len() as f64
                    )
                }
            };
            println!(
                "| {} | {m} | {name} | {}/{} | {} | {} | {} |",
                a.n,
                ok.len(),
                a.seeds,
                mean(|r| f64::from(r.1)),
                mean(|r| r.2),
                mean(|r| r.3)
            );
        }
    }
    Ok(())
}
