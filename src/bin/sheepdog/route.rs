//! `route`: plan the order in which the dog visits the sheep (section 3.1) and print it as JSON.

use std::io::Write;
use std::path::PathBuf;

use clap::Args;
use glam::DVec2;
use serde::{Deserialize, Serialize};
use sheepdog::route::{
    Operator, RouteProblem, RouteSearch, Solver, SolverKind, DEFAULT_ITERATIONS, DEFAULT_RESTARTS,
    MAX_RESTARTS,
};
use sheepdog::sim::place;

use crate::io::{
    self, choice, input_name, iterations, parse_json, read_input, CliResult, ParamArgs,
};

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
    #[arg(long, default_value_t = SolverKind::Rls, value_parser = choice::<SolverKind>())]
    solver: SolverKind,
    /// The RLS mutation operator.
    #[arg(long, default_value_t = Operator::Reverse, value_parser = choice::<Operator>())]
    operator: Operator,
    /// RLS iterations.
    #[arg(long, default_value_t = DEFAULT_ITERATIONS, value_parser = iterations())]
    iterations: u32,
    /// Kicked restarts of the two-opt solver.
    #[arg(
        long,
        default_value_t = DEFAULT_RESTARTS,
        value_parser = clap::value_parser!(u32).range(..=i64::from(MAX_RESTARTS))
    )]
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
    /// W(order) (eq. 17).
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

    /// The instance to plan on, and whether it was generated.
    fn instance(&self) -> CliResult<(Instance, bool)> {
        if self.from_placement {
            let params = self.params.params()?;
            let flock = place(&params, self.seed)?;
            let instance = Instance {
                start: sheepdog::sim::dog_start(&params, self.seed),
                goal: params.goal,
                sheep: flock.positions,
            };
            return Ok((instance, true));
        }
        let input = self.input.as_deref();
        let instance = parse_json(&read_input(input)?, &input_name(input))?;
        Ok((instance, false))
    }
}

/// Writes `costs` as CSV `iteration,cost`.
fn write_costs(out: impl Write, costs: &[f64]) -> csv::Result<()> {
    let mut csv = csv::Writer::from_writer(out);
    csv.write_record(["iteration", "cost"])?;
    for (k, w) in costs.iter().enumerate() {
        csv.write_record([k.to_string(), w.to_string()])?;
    }
    csv.flush()?;
    Ok(())
}

/// Runs `route`: prints {"order", "cost", "initial_cost"} (plus the instance with --from-placement).
pub fn run(args: RouteArgs) -> CliResult {
    let (instance, generated) = args.instance()?;
    let problem = RouteProblem::new(instance.start, &instance.sheep, instance.goal)?;
    let mut search = RouteSearch::new(problem, args.solver(), args.seed)?;
    search.record_trace(args.trace.is_some());
    search.finish();
    if let Some(path) = &args.trace {
        io::write_with(path, |out| write_costs(out, search.trace()))?;
    }
    let plan = search.plan();
    io::print_json(&RouteReport {
        order: plan.order,
        cost: plan.cost,
        initial_cost: plan.initial_cost,
        start: generated.then_some(instance.start),
        goal: generated.then_some(instance.goal),
        sheep: generated.then_some(instance.sheep),
    })
}
