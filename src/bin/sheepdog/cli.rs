//! Argument parsing and dispatch. Each subcommand lives in its own module beside this one.

use clap::{Parser, Subcommand};

use crate::{route, simulate, sweep};

/// Route design in a sheepdog system: simulate, plan routes and run the paper's experiments.
#[derive(Debug, Parser)]
#[command(name = "sheepdog", version, about, long_about = None)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Run one guided simulation and print success, steps and the dog's distance J.
    Simulate(simulate::SimulateArgs),
    /// Print the settled initial flock (placement + settling) as JSON.
    Placement(simulate::PlacementArgs),
    /// Advance one state (JSON from a file or stdin) by one synchronous step under plain FAT.
    Step(simulate::StepArgs),
    /// Run FAT and the proposed method (each route solver) on the same settled flock, one row each.
    Compare(simulate::CompareArgs),
    /// Plan the order in which the dog visits the sheep (section 3.1) and print it as JSON.
    Route(route::RouteArgs),
    /// Run the N × ρ sweep of section 4 into a runs CSV (parallel, resumable, shardable).
    Sweep(sweep::SweepArgs),
    /// Summarise runs CSVs: summary.csv, heatmaps (Figures 12, 13), Table 2 and the claims.
    Report(sweep::ReportArgs),
    /// Write the single-case figures of section 4.2 (routes, convergence, trajectories).
    Figures(sweep::FiguresArgs),
}

/// Parses the arguments, runs the subcommand and returns the process exit code.
pub fn main() -> i32 {
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) if !e.use_stderr() => {
            // --help and --version.
            let _ = e.print();
            return 0;
        }
        Err(e) => {
            // One line: clap's first line ("error: …"), without the usage block.
            let text = e.render().to_string();
            let first = text
                .lines()
                .find(|l| !l.trim().is_empty())
                .unwrap_or("error: invalid arguments");
            eprintln!(
                "sheepdog: {} (see sheepdog --help)",
                first.trim_start_matches("error: ").trim()
            );
            return 2;
        }
    };
    let result = match cli.command {
        Command::Simulate(a) => simulate::simulate(a),
        Command::Placement(a) => simulate::placement(a),
        Command::Step(a) => simulate::step(a),
        Command::Route(a) => route::run(a),
        Command::Compare(a) => simulate::compare(a),
        Command::Sweep(a) => sweep::sweep(a),
        Command::Report(a) => sweep::report(a),
        Command::Figures(a) => sweep::figures(a),
    };
    match result {
        Ok(()) => 0,
        Err(msg) => {
            eprintln!("sheepdog: error: {msg}");
            2
        }
    }
}
