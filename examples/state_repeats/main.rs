//! Does a censored run of the paper sweep ever come back to a state it has been in, bit for bit? If it did, the
//! rest of the run would be a replay of known steps (issue 14, item 4: skip the flock's work, keep J's additions).
//!
//! ```sh
//! cargo run --release --example state_repeats -- --trials 10    # the README's figures
//! ```
//!
//! Runs the jobs of the paper sweep (`--model paper`, N ∈ {10 … 50} × ρ ∈ {6 … 14} × 10⁻⁴, FAT and the proposed
//! method with Reverse, Exchange and Jump, base seed 1) for the first `--trials` trials of each cell, and keeps
//! every state of each run: the bits of every sheep's position x_i\[k\] and previous velocity v_i\[k − 1\] and of the
//! dog's position. A repeat is a state equal to an earlier one of the same run in every bit (a hash only finds
//! the candidates). The guidance's own state is not compared: without a repeat of the flock and the dog there is
//! no repeat of the whole state. Prints, for the censored runs, how many repeat and the sheep's mean speed at T.
//!
//! Every number is a function of the seeds.

use std::collections::HashMap;
use std::hash::{DefaultHasher, Hash, Hasher};

use clap::Parser;
use rayon::prelude::*;
use sheepdog::experiment::grid::{Config, Shard, Sweep};
use sheepdog::World;

/// Whether censored runs of the paper sweep revisit a state.
#[derive(Debug, Parser)]
struct Args {
    /// Trials per cell (the first ones of the sweep's 100).
    #[arg(long, default_value_t = 10)]
    trials: u32,
}

/// The bits of the state that determines the flock's and the dog's next step.
fn state_bits(world: &World) -> Vec<u64> {
    let flock = world.flock();
    flock
        .positions
        .iter()
        .chain(&flock.velocities)
        .chain(std::iter::once(&world.dog()))
        .flat_map(|p| [p.x.to_bits(), p.y.to_bits()])
        .collect()
}

/// What one censored run showed: whether a state came back (its first step and period), and the mean ‖v_i‖ at T.
struct Censored {
    repeat: Option<(u32, u32)>,
    mean_speed: f64,
}

/// Runs one job to its end; `None` if it succeeded.
fn probe(world: &mut World) -> Option<Censored> {
    let mut seen: HashMap<u64, Vec<(u32, Vec<u64>)>> = HashMap::new();
    let mut repeat = None;
    loop {
        let bits = state_bits(world);
        let mut h = DefaultHasher::new();
        bits.hash(&mut h);
        let candidates = seen.entry(h.finish()).or_default();
        if repeat.is_none() {
            if let Some((k, _)) = candidates.iter().find(|(_, b)| *b == bits) {
                repeat = Some((*k, world.k() - k));
            }
        }
        candidates.push((world.k(), bits));
        if !world.step() {
            break;
        }
    }
    if world.summary().success {
        return None;
    }
    let v = &world.flock().velocities;
    let mean_speed = v.iter().map(|v| v.length()).sum::<f64>() / v.len() as f64;
    Some(Censored { repeat, mean_speed })
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args = Args::parse();
    let sweep = Sweep::paper(Config::default());
    let sweep = Sweep::new(
        *sweep.config(),
        sweep.ns().to_vec(),
        sweep.rhos().to_vec(),
        sweep.methods().to_vec(),
        args.trials,
    )?;
    let config = *sweep.config();
    let jobs = sweep.jobs(Shard::WHOLE);
    let censored: Vec<Censored> = jobs
        .par_iter()
        .map(|job| {
            let params = config.params(job.cell.n, job.cell.rho);
            let mut world = World::new(params, &config.method(&job.method), job.seed)?;
            Ok(probe(&mut world))
        })
        .collect::<sheepdog::Result<Vec<_>>>()?
        .into_iter()
        .flatten()
        .collect();
    let repeats: Vec<(u32, u32)> = censored.iter().filter_map(|c| c.repeat).collect();
    let mut speeds: Vec<f64> = censored.iter().map(|c| c.mean_speed).collect();
    speeds.sort_by(f64::total_cmp);
    println!(
        "{} runs, {} censored; {} of those revisit a state {:?} (first step, period)",
        jobs.len(),
        censored.len(),
        repeats.len(),
        repeats
    );
    if let (Some(lo), Some(hi)) = (speeds.first(), speeds.last()) {
        println!(
            "mean sheep speed at T in the censored runs: {lo:.3} … {hi:.3} (median {:.3})",
            speeds[speeds.len() / 2]
        );
    }
    Ok(())
}
