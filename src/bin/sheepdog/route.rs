//! `route`: plan the order in which the dog visits the sheep (section 3.1) and print it as JSON.

use std::fmt::Write as _;
use std::path::PathBuf;

use clap::{Args, ValueEnum};
use glam::DVec2;
use serde::{Deserialize, Serialize};
use sheepdog::route::{
    Operator, RouteProblem, RouteSearch, Solver, DEFAULT_ITERATIONS, DEFAULT_RESTARTS,
};
use sheepdog::sim::place;

use crate::io::{choice, parse_json, read_input, write_file, ParamArgs};

/// The solver families of `--solver`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum SolverKind {
    /// The paper's Randomized Local Search with `--operator` for `--iterations`.
    Rls,
    /// Held–Karp: the proven optimum (N ≤ 20).
    Exact,
    /// 2-opt + Or-opt with `--restarts` kicked restarts (any N).
    TwoOpt,
}

/// `sheepdog route`.
#[derive(Debug, Args)]
pub struct RouteArgs {
    /// The instance, {"start": [x, y], "goal": [x, y], "sheep": [[x, y], …]}, from FILE or stdin (absent or -).
    #[arg(value_name = "FILE", conflicts_with = "from_placement")]
    input: Option<PathBuf>,
    /// Plan on a generated, settled flock (placement + settling, as `placement`) instead of an input file;
    /// its dog start and goal are the parameters' x_d[0] and x_g.
    #[arg(long)]
    from_placement: bool,
    /// The flock parameters (used with --from-placement only).
    #[command(flatten)]
    params: ParamArgs,
    /// The solver.
    #[arg(long, value_enum, default_value_t = SolverKind::Rls)]
    solver: SolverKind,
    /// The RLS mutation operator: reverse a segment, exchange two sheep, or jump one sheep elsewhere.
    #[arg(long, default_value_t = Operator::Reverse, value_parser = choice::<Operator>())]
    operator: Operator,
    /// RLS iterations.
    #[arg(long, default_value_t = DEFAULT_ITERATIONS)]
    iterations: u32,
    /// Kicked restarts of the two-opt solver.
    #[arg(long, default_value_t = DEFAULT_RESTARTS)]
    restarts: u32,
    /// The seed: the placement (with --from-placement) and the route search draw their own streams from it.
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Write W per iteration (RLS: the running W of the O(1) deltas) or the best W per round (two-opt) to
    /// FILE as CSV `iteration,cost`, from iteration 0 (the initial order).
    #[arg(long, value_name = "FILE")]
    trace: Option<PathBuf>,
}

/// The input document.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct Instance {
    start: DVec2,
    goal: DVec2,
    sheep: Vec<DVec2>,
}

/// The printed result.
#[derive(Debug, Serialize)]
struct RouteReport {
    /// 0-based indices into "sheep".
    order: Vec<usize>,
    /// W(order).
    cost: f64,
    /// W of the random initial order.
    initial_cost: f64,
    /// The generated instance (with --from-placement only).
    #[serde(skip_serializing_if = "Option::is_none")]
    start: Option<DVec2>,
    #[serde(skip_serializing_if = "Option::is_none")]
    goal: Option<DVec2>,
    #[serde(skip_serializing_if = "Option::is_none")]
    sheep: Option<Vec<DVec2>>,
}

impl RouteArgs {
    fn solver(&self) -> Solver {
        match self.solver {
            SolverKind::Rls => Solver::Rls {
                operator: self.operator,
                iterations: self.iterations,
            },
            SolverKind::Exact => Solver::Exact,
            SolverKind::TwoOpt => Solver::TwoOpt {
                restarts: self.restarts,
            },
        }
    }

    fn instance(&self) -> Result<(Instance, bool), String> {
        if self.from_placement {
            let params = self.params.params()?;
            let flock = place(&params, self.seed).map_err(|e| e.to_string())?;
            Ok((
                Instance {
                    start: params.dog_start,
                    goal: params.goal,
                    sheep: flock.positions,
                },
                true,
            ))
        } else {
            let source = match &self.input {
                Some(p) if p.as_os_str() != "-" => p.display().to_string(),
                _ => "stdin".to_string(),
            };
            Ok((
                parse_json(&read_input(self.input.as_deref())?, &source)?,
                false,
            ))
        }
    }
}

/// Runs `route`: prints {"order", "cost", "initial_cost"} (plus the instance with --from-placement).
pub fn run(args: RouteArgs) -> Result<(), String> {
    let (instance, generated) = args.instance()?;
    let problem = RouteProblem::new(instance.start, &instance.sheep, instance.goal)
        .map_err(|e| e.to_string())?;
    let mut search =
        RouteSearch::new(problem, args.solver(), args.seed).map_err(|e| e.to_string())?;
    search.record_trace(args.trace.is_some());
    search.finish();
    if let Some(path) = &args.trace {
        let mut csv = String::from("iteration,cost\n");
        for (k, w) in search.trace().iter().enumerate() {
            let _ = writeln!(csv, "{k},{w}");
        }
        write_file(path, &csv)?;
    }
    let plan = search.plan();
    let report = RouteReport {
        order: plan.order,
        cost: plan.cost,
        initial_cost: plan.initial_cost,
        start: generated.then_some(instance.start),
        goal: generated.then_some(instance.goal),
        sheep: generated.then_some(instance.sheep),
    };
    println!(
        "{}",
        serde_json::to_string(&report).map_err(|e| e.to_string())?
    );
    Ok(())
}
